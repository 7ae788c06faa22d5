//! The formula panel as text: each entry of a calculator's formulas
//! ([`impacts_core::formula`]) as MathML, symbolically, and its working, the
//! same formulas with the current values put in, in the units the reader
//! chose and the page's number format, ending with each result as the
//! results table shows it.

use impacts_core::formula::eval::{Context, Source, Verdict};
use impacts_core::formula::parse::parse;
use impacts_core::formula::{Cmp, Condition, Entry, Expr, Formula, Func, ItemKind, Op, Test};
use impacts_core::model::{Calculator, OutputKind};
use impacts_core::units::Unit;

use super::{field_number, list_separator, localise, number, output_with_unit, text, DIGITS};
use crate::i18n::lookup;

/// A calculator's formula entries. Its source is checked by the tests, so
/// it always parses; were it not to, the panel would show none.
pub fn entries(calc: &Calculator) -> Vec<Entry> {
    match parse(calc.formulas) {
        Ok(entries) => entries,
        Err(error) => {
            debug_assert!(false, "{}: formulas do not parse: {error:?}", calc.id);
            Vec::new()
        }
    }
}

/// The units the reader chose: the symbol of each input's field and of each
/// result, in the description's order.
pub struct Units<'a> {
    pub inputs: &'a [&'static str],
    pub outputs: &'a [&'static str],
}

/// One line of the working.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// The result whose value the line ends with (its `data-working`).
    pub result: Option<&'static str>,
    /// The line as the inside of a `<math>` element.
    pub mathml: String,
}

/// The working of one entry: its lines, and notes on how results that no
/// formula gives are obtained.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Working {
    pub lines: Vec<Line>,
    pub notes: Vec<String>,
}

impl Working {
    /// As HTML: a `div` per line (with `data-working` where it gives a
    /// result), a `p` per note.
    pub fn html(&self) -> String {
        let mut out = String::new();
        for line in &self.lines {
            out.push_str("<div class=\"working-line\"");
            if let Some(id) = line.result {
                out.push_str(" data-working=\"");
                out.push_str(id);
                out.push('"');
            }
            out.push_str("><math>");
            out.push_str(&line.mathml);
            out.push_str("</math></div>");
        }
        for note in &self.notes {
            out.push_str("<p class=\"working-note\">");
            escape_into(&mut out, note);
            out.push_str("</p>");
        }
        out
    }
}

/// The entry as the panel shows it: the inside of its `<math>` element.
pub fn mathml(calc: &'static Calculator, entry: &Entry) -> String {
    let mut w = Writer::new(calc, None);
    for (n, item) in entry.items.iter().enumerate() {
        if n > 0 {
            w.push(if item.comma {
                "<mo>,</mo><mspace width=\"1em\"/>"
            } else {
                "<mspace width=\"0.5em\"/>"
            });
        }
        match &item.kind {
            ItemKind::Text(word) => w.text(word),
            ItemKind::Formula(f) => w.formula(f),
        }
    }
    w.out
}

/// The working of `entry` with the values and results of `cx`.
pub fn working(cx: &mut Context, entry: &Entry, units: &Units) -> Working {
    let mut working = Working::default();
    if cx.enter(entry) != Ok(true) {
        return working;
    }
    for formula in entry.formulas() {
        let members: Vec<Option<&'static str>> = if formula.family.is_empty() {
            vec![None]
        } else {
            formula.family.iter().copied().map(Some).collect()
        };
        for member in members {
            cx.set_member(member);
            match cx.verdict(formula) {
                Verdict::Sides(_) => {
                    let mut w = Writer::new(cx.calc, Some((cx, units)));
                    let result = w.worked(formula);
                    working.lines.push(Line {
                        result,
                        mathml: w.out,
                    });
                    if uses(formula, Func::W0) {
                        note(&mut working, text(key::FORMULA_LAMBERT_W));
                    }
                }
                Verdict::NotEvaluable => not_evaluable(cx, formula, units, &mut working),
                Verdict::Skipped | Verdict::Missing(_) => {}
            }
        }
        cx.set_member(None);
    }
    working
}

fn note(working: &mut Working, note: String) {
    if !working.notes.contains(&note) {
        working.notes.push(note);
    }
}

fn uses(formula: &Formula, func: Func) -> bool {
    let mut found = false;
    for side in &formula.sides {
        side.visit(&mut |e| found |= matches!(e, Expr::Call(f, _) if *f == func));
    }
    found
}

/// A formula that cannot be evaluated: the values it takes, and each result
/// it gives; the note says how the calculator obtains them.
fn not_evaluable(cx: &Context, formula: &Formula, units: &Units, working: &mut Working) {
    let Some(reason) = &formula.reason else {
        return;
    };
    if let Some(condition) = &formula.condition {
        if cx.holds(condition) != Ok(true) {
            return;
        }
    }
    let mut taken: Vec<&'static str> = Vec::new();
    for side in &formula.sides {
        side.visit(&mut |e| {
            if let Some(name) = e.as_name() {
                let has_value = !matches!(cx.source(name), Source::Constant(..) | Source::Unknown)
                    && cx.value(name).is_some();
                if has_value && !taken.contains(&name) && !reason.gives.contains(&name) {
                    taken.push(name);
                }
            }
        });
    }
    let mut takes = Writer::new(cx.calc, Some((cx, units)));
    for (n, name) in taken.iter().enumerate() {
        if n > 0 {
            takes.push("<mo>,</mo><mspace width=\"0.5em\"/>");
        }
        takes.symbol_of(name);
        takes.push("<mo>=</mo>");
        takes.value_of(name);
    }
    let mut gave = false;
    for id in &reason.gives {
        let Some(output) = cx.calc.outputs.iter().find(|o| o.id == *id) else {
            continue;
        };
        let Some(value) = cx.computed.value(id) else {
            continue;
        };
        let mut w = Writer::new(cx.calc, Some((cx, units)));
        w.push(&takes.out);
        if !takes.out.is_empty() {
            w.push("<mspace width=\"1em\"/><mo>⇒</mo><mspace width=\"1em\"/>");
        }
        w.symbol(output.symbol);
        w.push("<mo>=</mo>");
        w.quantity_text(&output_with_unit(
            cx.calc,
            output,
            value,
            units.output(cx.calc, id),
        ));
        working.lines.push(Line {
            result: Some(output.id),
            mathml: w.out,
        });
        gave = true;
    }
    if !gave && !takes.out.is_empty() {
        working.lines.push(Line {
            result: None,
            mathml: takes.out,
        });
    }
    note(working, text(reason.method.key()));
}

impl Units<'_> {
    fn output(&self, calc: &Calculator, id: &str) -> &'static str {
        calc.outputs
            .iter()
            .position(|o| o.id == id)
            .and_then(|n| self.outputs.get(n).copied())
            .unwrap_or("")
    }

    fn input(&self, calc: &Calculator, id: &str) -> &'static str {
        calc.inputs
            .iter()
            .position(|i| i.id == id)
            .and_then(|n| self.inputs.get(n).copied())
            .unwrap_or("")
    }
}

/// How tightly an expression binds, for parentheses: a sum, a negation, a
/// product, a fraction, a value with a unit, an atom.
const SUM: u8 = 2;
const NEG: u8 = 3;
const PRODUCT: u8 = 4;
const FRACTION: u8 = 6;
const QUANTITY: u8 = 7;
const ATOM: u8 = 10;

/// Greek letters by their names, for the names of locals.
const GREEK: [(&str, &str); 30] = [
    ("alpha", "α"),
    ("beta", "β"),
    ("gamma", "γ"),
    ("delta", "δ"),
    ("epsilon", "ε"),
    ("zeta", "ζ"),
    ("eta", "η"),
    ("theta", "θ"),
    ("kappa", "κ"),
    ("lambda", "λ"),
    ("mu", "μ"),
    ("nu", "ν"),
    ("xi", "ξ"),
    ("rho", "ρ"),
    ("sigma", "σ"),
    ("tau", "τ"),
    ("phi", "φ"),
    ("chi", "χ"),
    ("psi", "ψ"),
    ("omega", "ω"),
    ("Gamma", "Γ"),
    ("Delta", "Δ"),
    ("Theta", "Θ"),
    ("Lambda", "Λ"),
    ("Xi", "Ξ"),
    ("Pi", "Π"),
    ("Sigma", "Σ"),
    ("Phi", "Φ"),
    ("Psi", "Ψ"),
    ("Omega", "Ω"),
];

fn greek(word: &str) -> &str {
    GREEK
        .iter()
        .find(|(name, _)| *name == word)
        .map_or(word, |(_, letter)| letter)
}

/// The symbol of a local or of a variable without a value, as descriptions
/// write symbols: Greek letters for their names, `$` of a family left out.
fn local_symbol(name: &str) -> String {
    let name = name
        .trim_end_matches('\'')
        .replace("_$", "")
        .replace('$', "");
    match name.split_once('_') {
        Some((base, sub)) => format!("{}_{}", greek(base), greek(sub)),
        None => greek(&name).to_string(),
    }
}

/// An input's value as a field shows it, with a minus sign.
fn as_given(value: f64) -> String {
    field_number(value).replace('-', "−")
}

fn escape_into(out: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
}

fn is_subscript_digit(c: char) -> bool {
    ('₀'..='₉').contains(&c)
}

/// The tokens of a subscript (`1f`, `kin,0`, `max`): digits as numbers,
/// letters as identifiers, commas as operators.
fn subscript_tokens(sub: &str) -> String {
    let mut tokens: Vec<String> = Vec::new();
    let mut rest = sub;
    while let Some(c) = rest.chars().next() {
        let kind = |c: char| {
            if c.is_ascii_digit() || is_subscript_digit(c) {
                0
            } else if c == ',' {
                1
            } else {
                2
            }
        };
        let k = kind(c);
        let n = if k == 1 {
            1
        } else {
            rest.find(|d: char| kind(d) != k).unwrap_or(rest.len())
        };
        let run = &rest[..n];
        let mut token = String::new();
        match k {
            0 => {
                token.push_str("<mn>");
                for d in run.chars() {
                    token.push(if is_subscript_digit(d) {
                        char::from_u32(d as u32 - '₀' as u32 + '0' as u32).unwrap_or(d)
                    } else {
                        d
                    });
                }
                token.push_str("</mn>");
            }
            1 => token.push_str("<mo>,</mo>"),
            _ => {
                token.push_str("<mi>");
                escape_into(&mut token, run);
                token.push_str("</mi>");
            }
        }
        tokens.push(token);
        rest = &rest[n..];
    }
    if tokens.len() == 1 {
        tokens.remove(0)
    } else {
        format!("<mrow>{}</mrow>", tokens.concat())
    }
}

/// A symbol as descriptions write it (`F_max`, `v₁₀`, `E_kin,0`, `x(t)`,
/// `W/E_kin,0`) as MathML: its base and, apart, its subscript (for a power,
/// which takes both into one `msubsup`), and what follows them.
struct SymbolParts {
    base: String,
    sub: Option<String>,
    tail: String,
}

fn symbol_parts(symbol: &str) -> SymbolParts {
    let (main, tail) = match symbol.find('(') {
        Some(n) => (&symbol[..n], &symbol[n..]),
        None => (symbol, ""),
    };
    let split = main
        .char_indices()
        .find(|(n, c)| *c == '_' || (*n > 0 && is_subscript_digit(*c)))
        .map(|(n, _)| n);
    let (base, sub) = match split {
        Some(n) => {
            let sub = &main[n..];
            (&main[..n], Some(sub.strip_prefix('_').unwrap_or(sub)))
        }
        None => (main, None),
    };
    let mut base_ml = String::new();
    // A difference sign before a symbol is upright, on its own.
    let base = match base.strip_prefix('Δ').filter(|rest| !rest.is_empty()) {
        Some(rest) => {
            base_ml.push_str("<mi mathvariant=\"normal\">Δ</mi>");
            rest
        }
        None => base,
    };
    base_ml.push_str("<mi>");
    escape_into(&mut base_ml, base);
    base_ml.push_str("</mi>");
    let mut tail_ml = String::new();
    for c in tail.chars() {
        match c {
            '(' | ')' | ',' => {
                tail_ml.push_str("<mo>");
                tail_ml.push(c);
                tail_ml.push_str("</mo>");
            }
            c => {
                tail_ml.push_str("<mi>");
                escape_into(&mut tail_ml, &c.to_string());
                tail_ml.push_str("</mi>");
            }
        }
    }
    SymbolParts {
        base: base_ml,
        sub: sub.filter(|s| !s.is_empty()).map(subscript_tokens),
        tail: tail_ml,
    }
}

/// MathML of a symbol, with a superscript if `power` is given.
fn symbol_mathml(out: &mut String, symbol: &str, power: Option<&str>) {
    // A ratio of symbols (`W/E_kin,0`) is shown as it is written.
    if symbol.contains('/') {
        let had_power = power.is_some();
        if had_power {
            out.push_str("<msup><mrow><mo>(</mo>");
        }
        for (n, part) in symbol.split('/').enumerate() {
            if n > 0 {
                out.push_str("<mo>/</mo>");
            }
            symbol_mathml(out, part, None);
        }
        if let Some(p) = power {
            out.push_str("<mo>)</mo></mrow>");
            out.push_str(p);
            out.push_str("</msup>");
        }
        return;
    }
    let parts = symbol_parts(symbol);
    let base = if parts.base.matches("<mi").count() > 1 {
        format!("<mrow>{}</mrow>", parts.base)
    } else {
        parts.base
    };
    match (parts.sub, power, parts.tail.is_empty()) {
        (Some(sub), Some(p), true) => {
            out.push_str("<msubsup>");
            out.push_str(&base);
            out.push_str(&sub);
            out.push_str(p);
            out.push_str("</msubsup>");
        }
        (sub, power, _) => {
            if power.is_some() {
                out.push_str("<msup><mrow>");
            }
            match sub {
                Some(sub) => {
                    out.push_str("<msub>");
                    out.push_str(&base);
                    out.push_str(&sub);
                    out.push_str("</msub>");
                }
                None => out.push_str(&base),
            }
            out.push_str(&parts.tail);
            if let Some(p) = power {
                out.push_str("</mrow>");
                out.push_str(p);
                out.push_str("</msup>");
            }
        }
    }
}

/// Writes formulas as MathML, with symbols (the panel) or with values (the
/// working).
struct Writer<'c, 'v> {
    calc: &'static Calculator,
    values: Option<(&'c Context<'v>, &'c Units<'c>)>,
    out: String,
    /// Each name's value as shown, once written: choosing the brackets
    /// around a value reads it too, and writing a number asks the browser.
    shown: std::cell::RefCell<Vec<(&'static str, Option<String>)>>,
}

impl<'c, 'v> Writer<'c, 'v> {
    fn new(calc: &'static Calculator, values: Option<(&'c Context<'v>, &'c Units<'c>)>) -> Self {
        Writer {
            calc,
            values,
            out: String::new(),
            shown: Default::default(),
        }
    }

    fn push(&mut self, s: &str) {
        self.out.push_str(s);
    }

    /// A word, in the page's language.
    fn text(&mut self, word: &str) {
        self.push("<mtext>");
        let shown = lookup(&format!("math.{word}")).unwrap_or(word);
        escape_into(&mut self.out, shown);
        self.push("</mtext>");
    }

    /// Text with numbers and units as one token (`62.11 kN`).
    fn quantity_text(&mut self, shown: &str) {
        let is_number = shown
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '.' | ',' | '−'));
        self.push(if is_number { "<mn>" } else { "<mtext>" });
        escape_into(&mut self.out, shown);
        self.push(if is_number { "</mn>" } else { "</mtext>" });
    }

    /// The symbol a name is shown with.
    fn symbol_name(&self, name: &'static str) -> std::borrow::Cow<'static, str> {
        let calc = self.calc;
        let id = match self.values {
            Some((cx, _)) => cx.member_name(name),
            None => std::borrow::Cow::Borrowed(name),
        };
        if let Some(o) = calc.outputs.iter().find(|o| o.id == id) {
            return o.symbol.into();
        }
        if let Some(i) = calc.inputs.iter().find(|i| i.id == id) {
            return i.symbol.into();
        }
        if let Some((_, symbol, _)) = impacts_core::formula::constant(&id) {
            return symbol.into();
        }
        local_symbol(name).into()
    }

    fn symbol(&mut self, symbol: &str) {
        symbol_mathml(&mut self.out, symbol, None);
    }

    /// A name as a symbol, with the dots of a derivative.
    fn symbol_of(&mut self, name: &'static str) {
        self.symbol_powered(name, None);
    }

    fn symbol_powered(&mut self, name: &'static str, power: Option<&str>) {
        let primes = name.len() - name.trim_end_matches('\'').len();
        let symbol = self.symbol_name(name);
        if primes == 0 {
            symbol_mathml(&mut self.out, &symbol, power);
            return;
        }
        let dots = if primes == 1 { "˙" } else { "¨" };
        let mut dotted = String::from("<mover accent=\"true\">");
        symbol_mathml(&mut dotted, &symbol, None);
        dotted.push_str("<mo>");
        dotted.push_str(dots);
        dotted.push_str("</mo></mover>");
        match power {
            Some(p) => {
                self.push("<msup>");
                self.push(&dotted);
                self.push(p);
                self.push("</msup>");
            }
            None => self.push(&dotted),
        }
    }

    /// The shown value of a name (in the working).
    fn shown_value(&self, name: &'static str) -> Option<String> {
        self.values?;
        if let Some((_, shown)) = self.shown.borrow().iter().find(|(n, _)| *n == name) {
            return shown.clone();
        }
        let shown = self.written_value(name);
        self.shown.borrow_mut().push((name, shown.clone()));
        shown
    }

    /// [`Self::shown_value`] written anew.
    fn written_value(&self, name: &'static str) -> Option<String> {
        let (cx, units) = self.values?;
        let si = cx.value(name)?;
        Some(match cx.source(name) {
            Source::Output(o) => match o.kind {
                OutputKind::Number { quantity, .. } | OutputKind::List { quantity, .. } => {
                    super::quantity(si, quantity, units.output(self.calc, o.id))
                }
                OutputKind::Count => field_number(si),
                OutputKind::Text => number(si, DIGITS),
            },
            // An input as the reader gave it, in the field's unit.
            Source::Input(i) => match i.quantity() {
                _ if si.is_infinite() => "∞".to_string(),
                Some(q) => {
                    let unit = q.unit_or_si(units.input(self.calc, i.id));
                    super::with_unit(as_given(unit.from_si(si)), unit)
                }
                None => as_given(si),
            },
            Source::Local(Some(unit)) => {
                let unit: Option<Unit> =
                    impacts_core::formula::local_unit(unit).map(|(_, unit)| unit);
                match unit {
                    Some(u) if !u.label.is_empty() => {
                        format!("{} {}", number(u.from_si(si), DIGITS), u.label)
                    }
                    _ => number(si, DIGITS),
                }
            }
            Source::Constant(..) => match impacts_core::formula::constant(&cx.member_name(name)) {
                Some((_, _, q)) => super::quantity(si, q, ""),
                None => number(si, DIGITS),
            },
            Source::Local(None) | Source::Unknown => number(si, DIGITS),
        })
    }

    fn value_of(&mut self, name: &'static str) {
        match self.shown_value(name) {
            Some(shown) => self.quantity_text(&shown),
            None => self.symbol_of(name),
        }
    }

    /// Whether `name` is put in as a value here (not π, not a curve's variable).
    fn substitutes(&self, name: &'static str) -> bool {
        match self.values {
            Some((cx, _)) => match cx.source(name) {
                Source::Unknown => false,
                // π stays π.
                Source::Constant(..) if name == "pi" => false,
                _ => cx.value(name).is_some(),
            },
            None => false,
        }
    }

    fn level(&self, e: &Expr) -> u8 {
        match e {
            Expr::Binary(Op::Add | Op::Sub, ..) => SUM,
            Expr::Neg(_) => NEG,
            Expr::Binary(Op::Mul | Op::Slash, ..) => PRODUCT,
            Expr::Binary(Op::Frac, ..) => FRACTION,
            Expr::Call(Func::Sum, _) if self.values.is_some() => SUM,
            Expr::Name(n) | Expr::Symbol(n) if self.substitutes(n) => {
                let shown = self.shown_value(n).unwrap_or_default();
                if shown.starts_with('−') || shown.starts_with('-') {
                    NEG
                } else if shown.contains(' ') {
                    QUANTITY
                } else {
                    ATOM
                }
            }
            Expr::Name(n) | Expr::Symbol(n) if self.symbol_name(n).contains('/') => PRODUCT,
            Expr::Apply(..) if self.values.is_some() => QUANTITY,
            _ => ATOM,
        }
    }

    /// `e`, in parentheses if it binds less tightly than `at_least`.
    fn operand(&mut self, e: &Expr, at_least: u8) {
        if self.level(e) < at_least {
            self.push("<mrow><mo>(</mo>");
            self.expr(e);
            self.push("<mo>)</mo></mrow>");
        } else {
            self.expr(e);
        }
    }

    fn expr(&mut self, e: &Expr) {
        match e {
            Expr::Number(text) => {
                self.push("<mn>");
                self.push(&localise(text));
                self.push("</mn>");
            }
            Expr::Name(name) | Expr::Symbol(name) => {
                if self.substitutes(name) {
                    self.value_of(name);
                } else {
                    self.symbol_of(name);
                }
            }
            Expr::Neg(a) => {
                self.push("<mo>−</mo>");
                self.operand(a, PRODUCT);
            }
            Expr::Binary(op, a, b) => self.binary(*op, a, b),
            Expr::Call(func, args) => self.call(*func, args),
            Expr::Apply(name, args) => self.apply(name, args),
        }
    }

    fn binary(&mut self, op: Op, a: &Expr, b: &Expr) {
        match op {
            Op::Add | Op::Sub => {
                self.operand(a, SUM);
                self.push(if op == Op::Add {
                    "<mo>+</mo>"
                } else {
                    "<mo>−</mo>"
                });
                self.operand(b, PRODUCT);
            }
            Op::Mul => {
                self.operand(a, NEG);
                // Juxtaposed symbols multiply; a dot where digits would meet,
                // and between every value of the working.
                let dot = self.values.is_some() || self.starts_with_digit(b);
                self.push(if dot {
                    "<mo>·</mo>"
                } else {
                    "<mo>&#x2062;</mo>"
                });
                self.operand(b, PRODUCT);
            }
            Op::Slash => {
                self.operand(a, NEG);
                self.push("<mo>/</mo>");
                self.operand(b, FRACTION);
            }
            Op::Frac => {
                self.push("<mfrac><mrow>");
                self.expr(a);
                self.push("</mrow><mrow>");
                self.expr(b);
                self.push("</mrow></mfrac>");
            }
            Op::Pow => {
                let mut exponent = Writer::new(self.calc, self.values);
                exponent.expr(b);
                let exponent = format!("<mrow>{}</mrow>", exponent.out);
                match a {
                    Expr::Name(n) | Expr::Symbol(n) if !self.substitutes(n) => {
                        self.symbol_powered(n, Some(&exponent));
                    }
                    _ => {
                        self.push("<msup>");
                        if self.level(a) < ATOM {
                            self.push("<mrow><mo>(</mo>");
                            self.expr(a);
                            self.push("<mo>)</mo></mrow>");
                        } else {
                            self.push("<mrow>");
                            self.expr(a);
                            self.push("</mrow>");
                        }
                        self.push(&exponent);
                        self.push("</msup>");
                    }
                }
            }
        }
    }

    fn starts_with_digit(&self, e: &Expr) -> bool {
        match e {
            Expr::Number(_) => true,
            Expr::Binary(Op::Mul | Op::Slash | Op::Pow, a, _) => self.starts_with_digit(a),
            _ => false,
        }
    }

    fn arguments(&mut self, args: &[Expr]) {
        self.push("<mrow><mo>(</mo>");
        for (n, a) in args.iter().enumerate() {
            if n > 0 {
                self.push("<mo>");
                self.push(list_separator().trim());
                self.push("</mo>");
            }
            self.expr(a);
        }
        self.push("<mo>)</mo></mrow>");
    }

    /// Whether a function's argument reads without parentheses (sin ωt).
    fn bare_argument(&self, e: &Expr) -> bool {
        match e {
            Expr::Number(_) => true,
            Expr::Name(n) | Expr::Symbol(n) => {
                self.level(e) == ATOM && !self.symbol_name(n).contains('/')
            }
            Expr::Binary(Op::Mul, a, b) => {
                self.values.is_none() && self.bare_argument(a) && self.bare_argument(b)
            }
            _ => false,
        }
    }

    fn call(&mut self, func: Func, args: &[Expr]) {
        let named = |name: &str| format!("<mi>{name}</mi><mo>&#x2061;</mo>");
        match func {
            Func::Sqrt => {
                self.push("<msqrt>");
                self.expr(&args[0]);
                self.push("</msqrt>");
            }
            Func::Exp if args[0] == Expr::Number("1") => self.push("<mi>e</mi>"),
            Func::Exp => {
                self.push("<msup><mi>e</mi><mrow>");
                self.expr(&args[0]);
                self.push("</mrow></msup>");
            }
            Func::Abs => {
                self.push("<mrow><mo>|</mo>");
                self.expr(&args[0]);
                self.push("<mo>|</mo></mrow>");
            }
            Func::W0 => {
                self.push("<msub><mi>W</mi><mn>0</mn></msub>");
                self.arguments(args);
            }
            Func::Min | Func::Max | Func::Atan2 | Func::Len => {
                let name = match func {
                    Func::Min => "min",
                    Func::Max => "max",
                    Func::Len => "n",
                    _ => "arctan2",
                };
                self.push(&named(name));
                self.arguments(args);
            }
            Func::Sum => match self.values {
                Some((cx, units)) => self.expanded_sum(cx, units, &args[0]),
                None => {
                    self.push("<mo>∑</mo>");
                    self.operand(&args[0], PRODUCT);
                }
            },
            Func::Int => {
                self.push("<mrow><msubsup><mo>∫</mo><mrow>");
                self.expr(&args[2]);
                self.push("</mrow><mrow>");
                self.expr(&args[3]);
                self.push("</mrow></msubsup>");
                self.operand(&args[0], PRODUCT);
                self.push("<mo>&#x2062;</mo><mi>d</mi>");
                self.expr(&args[1]);
                self.push("</mrow>");
            }
            _ => {
                let name = match func {
                    Func::Ln => "ln",
                    Func::Sin => "sin",
                    Func::Cos => "cos",
                    Func::Tan => "tan",
                    Func::Cot => "cot",
                    Func::Asin => "arcsin",
                    Func::Acos => "arccos",
                    Func::Atan => "arctan",
                    Func::Sinh => "sinh",
                    Func::Cosh => "cosh",
                    _ => "tanh",
                };
                self.push(&named(name));
                if self.bare_argument(&args[0]) {
                    self.expr(&args[0]);
                } else {
                    self.arguments(args);
                }
            }
        }
    }

    /// A sum over list items, written out term by term.
    fn expanded_sum(&mut self, cx: &Context, units: &Units, e: &Expr) {
        let n = cx.length(e).unwrap_or(0);
        self.push("<mrow>");
        for i in 0..n {
            if i > 0 {
                self.push("<mo>+</mo>");
            }
            let item = cx.at_item(i);
            let mut w = Writer::new(self.calc, Some((&item, units)));
            w.operand(e, PRODUCT);
            self.push(&w.out);
        }
        self.push("</mrow>");
    }

    fn apply(&mut self, name: &'static str, args: &[Expr]) {
        let output = self.calc.outputs.iter().find(|o| o.id == name);
        let list = self.values.and_then(|(cx, _)| cx.list(name)).is_some()
            || self.calc.inputs.iter().any(|i| {
                i.id == name && matches!(i.kind, impacts_core::model::InputKind::List { .. })
            })
            || output.is_some_and(|o| matches!(o.kind, OutputKind::List { .. }));
        if list {
            // An item of a list: its index as the subscript (k₂).
            if let Some((cx, units)) = self.values {
                if let Some(v) = cx.eval(&Expr::Apply(name, args.to_vec())) {
                    let shown = match (cx.source(name), output.map(|o| &o.kind)) {
                        (Source::Output(_), Some(OutputKind::List { quantity, .. })) => {
                            super::quantity(v, *quantity, units.output(self.calc, name))
                        }
                        _ => {
                            let quantity = self
                                .calc
                                .inputs
                                .iter()
                                .find(|i| i.id == name)
                                .and_then(|i| i.quantity());
                            match quantity {
                                Some(q) => {
                                    let unit = q.unit_or_si(units.input(self.calc, name));
                                    super::with_unit(as_given(unit.from_si(v)), unit)
                                }
                                None => as_given(v),
                            }
                        }
                    };
                    self.quantity_text(&shown);
                    return;
                }
            }
            // The letters of the symbol before its subscript or a list's
            // items (`k_i`, `m₁, m₂, …`, `ω (7.79)`).
            let symbol = self.symbol_name(name);
            let letters: String = symbol.chars().take_while(|c| c.is_alphabetic()).collect();
            let base = if letters.is_empty() {
                symbol.to_string()
            } else {
                letters
            };
            self.push("<msub>");
            symbol_mathml(&mut self.out, &base, None);
            let mut index = Writer::new(self.calc, None);
            index.expr(&args[0]);
            self.push(&index.out);
            self.push("</msub>");
            return;
        }
        self.symbol_of(name);
        self.arguments(args);
    }

    fn condition(&mut self, condition: &Condition) {
        for (n, test) in condition.0.iter().enumerate() {
            if n > 0 {
                self.push("<mo>∧</mo>");
            }
            match test {
                Test::Is {
                    name,
                    words,
                    negated,
                } => {
                    self.symbol_of(name);
                    self.push(if *negated {
                        "<mo>≠</mo>"
                    } else {
                        "<mo>=</mo>"
                    });
                    self.push("<mtext>");
                    escape_into(&mut self.out, &words.join(" | "));
                    self.push("</mtext>");
                }
                Test::Compare { left, op, right } => {
                    self.expr(left);
                    self.push("<mo>");
                    self.push(match op {
                        Cmp::Eq => "=",
                        Cmp::Ne => "≠",
                        Cmp::Lt => "&lt;",
                        Cmp::Le => "≤",
                        Cmp::Gt => "&gt;",
                        Cmp::Ge => "≥",
                    });
                    self.push("</mo>");
                    self.expr(right);
                }
            }
        }
    }

    /// A formula as the panel shows it: a shown condition, then its sides.
    fn formula(&mut self, f: &Formula) {
        if let (Some(condition), true) = (&f.condition, f.shown) {
            self.condition(condition);
            self.push("<mo>:</mo><mspace width=\"0.5em\"/>");
        }
        for (n, side) in f.sides.iter().enumerate() {
            if n > 0 {
                self.push("<mo>=</mo>");
            }
            self.expr(side);
        }
    }

    /// A formula worked out: its first side as a symbol, every other side
    /// with values put in (a side that is a bare name stays a symbol), then
    /// the value of the result it gives, as the results show it. Returns
    /// that result's id.
    fn worked(&mut self, f: &Formula) -> Option<&'static str> {
        let (cx, units) = self.values?;
        let bare = |e: &Expr| e.as_name();
        let result = f.sides.iter().filter_map(bare).find(|n| {
            matches!(cx.source(n), Source::Output(o) if matches!(o.kind, OutputKind::Number { .. } | OutputKind::Count))
        });
        let target = result
            .or_else(|| bare(&f.sides[0]).filter(|n| matches!(cx.source(n), Source::Local(_))));
        // A value stated as a number (K = 0.5) is not repeated as the result.
        let stated = |e: &Expr| bare(e).is_some() || matches!(e, Expr::Number(_));
        let sides: Vec<&Expr> = if target.is_some() && f.sides.iter().all(stated) {
            f.sides.iter().filter(|e| bare(e).is_some()).collect()
        } else {
            f.sides.iter().collect()
        };
        for (n, side) in sides.into_iter().enumerate() {
            if n > 0 {
                self.push("<mo>=</mo>");
            }
            match bare(side) {
                Some(name) if target.is_some() => self.symbol_of(name),
                _ => self.expr(side),
            }
        }
        let name = target?;
        self.push("<mo>=</mo>");
        let final_value = match cx.source(name) {
            Source::Output(o) => {
                let id = cx.member_name(o.id);
                let value = cx.computed.value(&id)?;
                output_with_unit(cx.calc, o, value, units.output(cx.calc, &id))
            }
            _ => self.shown_value(name)?,
        };
        self.quantity_text(&final_value);
        result.and_then(|n| match cx.source(n) {
            Source::Output(o) => Some(o.id),
            _ => None,
        })
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        FORMULA_LAMBERT_W = "formula.lambert_w",
    }
}
