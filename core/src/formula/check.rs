//! What is wrong with a calculator's formulas, found without evaluating
//! them: names, functions, options, the results a formula says it gives,
//! and dimensions. The tests run this over every calculator; the page never
//! does.

use super::parse::parse;
use super::{local_unit, Condition, Entry, Expr, Formula, Func, Op, Test};
use crate::model::{Calculator, InputKind, OutputKind};
use crate::units::Quantity;

/// Exponents of kg, m, s, A, K, mol, cd.
pub type Dims = [f64; 7];

const ONE: Dims = [0.0; 7];

/// The dimension of a quantity.
pub fn dims_of(q: Quantity) -> Dims {
    match q.dims() {
        Some(d) => d.0.map(f64::from),
        // Pa·√m and m/N^(2/3), the two with fractional exponents.
        None if q == Quantity::StressIntensity => [1.0, -0.5, -2.0, 0.0, 0.0, 0.0, 0.0],
        None => [-2.0 / 3.0, 1.0 / 3.0, 4.0 / 3.0, 0.0, 0.0, 0.0, 0.0],
    }
}

fn same(a: &Dims, b: &Dims) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
}

fn scaled(d: &Dims, p: f64) -> Dims {
    d.map(|x| x * p)
}

fn times(a: &Dims, b: &Dims, sign: f64) -> Dims {
    let mut out = *a;
    for (o, y) in out.iter_mut().zip(b) {
        *o += sign * y;
    }
    out
}

/// What a name of one entry is, without values.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    /// An input or result (of this dimension; `None` for a word or choice).
    Id(Option<Dims>),
    /// A local of the entry, of the dimension its definition has.
    Local(Option<Dims>),
    Constant(Dims),
    /// No value.
    Unknown,
}

struct Names<'c> {
    calc: &'c Calculator,
    /// The entry's locals: name (with `$` replaced) and dimension, where known.
    locals: Vec<(String, Option<Dims>)>,
    member: Option<&'static str>,
}

impl Names<'_> {
    fn id(&self, name: &str) -> String {
        match self.member {
            Some(word) => name.replace('$', word),
            None => name.to_string(),
        }
    }

    fn global(&self, name: &str) -> Kind {
        if let Some(o) = self.calc.outputs.iter().find(|o| o.id == name) {
            return Kind::Id(match o.kind {
                OutputKind::Number { quantity, .. } | OutputKind::List { quantity, .. } => {
                    Some(dims_of(quantity))
                }
                OutputKind::Count => Some(ONE),
                OutputKind::Text => None,
            });
        }
        if let Some(i) = self.calc.inputs.iter().find(|i| i.id == name) {
            return Kind::Id(i.quantity().map(dims_of));
        }
        if let Some((_, _, quantity)) = super::constant(name) {
            return Kind::Constant(dims_of(quantity));
        }
        Kind::Unknown
    }

    fn kind(&self, name: &str) -> Kind {
        let id = self.id(name);
        match self.locals.iter().find(|(n, _)| *n == id) {
            Some((_, d)) => Kind::Local(*d),
            None => self.global(&id),
        }
    }

    fn is_list(&self, name: &str) -> bool {
        let id = self.id(name);
        self.calc
            .inputs
            .iter()
            .any(|i| i.id == id && matches!(i.kind, InputKind::List { .. }))
            || self
                .calc
                .outputs
                .iter()
                .any(|o| o.id == id && matches!(o.kind, OutputKind::List { .. }))
    }

    /// The local `formula` defines.
    fn defines(&self, formula: &Formula) -> Option<&'static str> {
        let name = formula.sides[0].as_name()?;
        (formula.reason.is_none() && self.global(&self.id(name)) == Kind::Unknown).then_some(name)
    }

    /// The dimension of `e`: `Ok(None)` where it contains a name of no
    /// known dimension; `Err` says what does not fit.
    fn dims(&self, e: &Expr) -> Result<Option<Dims>, String> {
        Ok(Some(match e {
            // Zero has every dimension (max(v, 0), … = 0).
            Expr::Number(text) if crate::decimal::parse(text) == Some(0.0) => return Ok(None),
            Expr::Number(_) => ONE,
            Expr::Name(n) | Expr::Symbol(n) => match self.kind(n) {
                Kind::Id(Some(d)) | Kind::Constant(d) | Kind::Local(Some(d)) => d,
                Kind::Id(None) => return Err(format!("{n} is not a number")),
                Kind::Local(None) | Kind::Unknown => return Ok(None),
            },
            Expr::Neg(a) => return self.dims(a),
            Expr::Binary(op, a, b) => {
                let (da, db) = (self.dims(a)?, self.dims(b)?);
                match op {
                    Op::Add | Op::Sub => {
                        return match (da, db) {
                            (Some(x), Some(y)) if !same(&x, &y) => Err(format!(
                                "the terms of a sum differ in dimension: {x:?} and {y:?}"
                            )),
                            (Some(x), _) | (_, Some(x)) => Ok(Some(x)),
                            _ => Ok(None),
                        };
                    }
                    Op::Mul => match (da, db) {
                        (Some(x), Some(y)) => times(&x, &y, 1.0),
                        _ => return Ok(None),
                    },
                    Op::Frac | Op::Slash => match (da, db) {
                        (Some(x), Some(y)) => times(&x, &y, -1.0),
                        _ => return Ok(None),
                    },
                    Op::Pow => {
                        if let Some(y) = db {
                            if !same(&y, &ONE) {
                                return Err("an exponent with a dimension".into());
                            }
                        }
                        let Some(x) = da else { return Ok(None) };
                        if same(&x, &ONE) {
                            ONE
                        } else {
                            match constant_value(b) {
                                Some(p) => scaled(&x, p),
                                None => return Err("a dimension raised to a variable power".into()),
                            }
                        }
                    }
                }
            }
            Expr::Apply(name, args) => {
                if !self.is_list(name) {
                    // The value of a curve.
                    return Ok(None);
                }
                if args.len() != 1 {
                    return Err(format!("{name}(i) takes one index"));
                }
                match self.kind(name) {
                    Kind::Id(d) => return Ok(d),
                    _ => return Ok(None),
                }
            }
            Expr::Call(func, args) => {
                let (fewest, most) = func.arity();
                if args.len() < fewest || args.len() > most {
                    return Err(format!(
                        "{} takes {fewest} to {most} arguments",
                        func.name()
                    ));
                }
                let d: Vec<Option<Dims>> = args
                    .iter()
                    .map(|a| self.dims(a))
                    .collect::<Result<_, _>>()?;
                let pure = |d: &Option<Dims>| -> Result<(), String> {
                    match d {
                        Some(x) if !same(x, &ONE) => Err(format!(
                            "the argument of {} is not a pure number: {x:?}",
                            func.name()
                        )),
                        _ => Ok(()),
                    }
                };
                match func {
                    Func::Sqrt => match d[0] {
                        Some(x) => scaled(&x, 0.5),
                        None => return Ok(None),
                    },
                    Func::Abs | Func::Sum => return Ok(d[0]),
                    Func::Len => ONE,
                    Func::Min | Func::Max | Func::Atan2 => {
                        let known: Vec<Dims> = d.iter().flatten().copied().collect();
                        if known.windows(2).any(|w| !same(&w[0], &w[1])) {
                            return Err(format!(
                                "the arguments of {} differ in dimension",
                                func.name()
                            ));
                        }
                        if *func == Func::Atan2 {
                            ONE
                        } else {
                            return Ok(known.first().copied());
                        }
                    }
                    Func::Int => match (d[0], d[1]) {
                        (Some(f), Some(x)) => times(&f, &x, 1.0),
                        _ => return Ok(None),
                    },
                    _ => {
                        pure(&d[0])?;
                        ONE
                    }
                }
            }
        }))
    }
}

/// The value of an exponent written with numbers only.
fn constant_value(e: &Expr) -> Option<f64> {
    match e {
        Expr::Number(text) => crate::decimal::parse(text),
        Expr::Neg(a) => Some(-constant_value(a)?),
        Expr::Binary(Op::Frac | Op::Slash, a, b) => Some(constant_value(a)? / constant_value(b)?),
        _ => None,
    }
}

/// Every problem of `calc`'s formulas, each a sentence naming the entry.
pub fn problems(calc: &'static Calculator) -> Vec<String> {
    let entries = match parse(calc.formulas) {
        Ok(entries) => entries,
        Err(e) => {
            return vec![format!(
                "{}: line {} of its formulas: expected {} at “{}”",
                calc.id, e.line, e.expected, e.at
            )]
        }
    };
    let mut problems = Vec::new();
    for entry in &entries {
        let mut say =
            |what: String| problems.push(format!("{} ({}): {what}", calc.id, entry.number));
        check_entry(calc, entry, &mut say);
    }
    problems
}

fn check_entry(calc: &'static Calculator, entry: &Entry, say: &mut impl FnMut(String)) {
    let mut names = Names {
        calc,
        locals: Vec::new(),
        member: None,
    };
    if let Some(when) = &entry.when {
        check_condition(&names, when, say);
    }
    // The locals and their dimensions, defined in any order.
    loop {
        let mut changed = false;
        for f in entry.formulas().filter(|f| f.family.is_empty()) {
            let Some(name) = names.defines(f) else {
                continue;
            };
            let dims = names.dims(&f.sides[1]).ok().flatten();
            match names.locals.iter_mut().find(|(n, _)| n == name) {
                Some((_, d)) if d.is_none() && dims.is_some() => {
                    *d = dims;
                    changed = true;
                }
                Some(_) => {}
                None => {
                    names.locals.push((name.to_string(), dims));
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
    for f in entry.formulas() {
        let members: Vec<Option<&'static str>> = if f.family.is_empty() {
            vec![None]
        } else {
            f.family.iter().copied().map(Some).collect()
        };
        let mut uses_dollar = false;
        for side in &f.sides {
            side.visit(&mut |e| uses_dollar |= e.as_name().is_some_and(|n| n.contains('$')));
        }
        if uses_dollar == f.family.is_empty() {
            say("`$` names and `for $ = …` go together".into());
        }
        for member in members {
            names.member = member;
            if member.is_some() {
                if let Some(name) = names.defines(f) {
                    let dims = names.dims(&f.sides[1]).ok().flatten();
                    let id = names.id(name);
                    names.locals.retain(|(n, _)| *n != id);
                    names.locals.push((id, dims));
                }
            }
            check_formula(&names, f, say);
        }
        names.member = None;
    }
}

fn check_condition(names: &Names, condition: &Condition, say: &mut impl FnMut(String)) {
    for test in &condition.0 {
        match test {
            Test::Is { name, words, .. } => {
                let id = names.id(name);
                let calc = names.calc;
                if let Some(input) = calc.inputs.iter().find(|i| i.id == id) {
                    match &input.kind {
                        InputKind::Choice { options, .. } => {
                            for w in words.iter().filter(|w| !options.contains(w)) {
                                say(format!("{id} has no option {w}"));
                            }
                        }
                        InputKind::Number { massive: true, .. } if words == &["inf"] => {}
                        _ => say(format!(
                            "{id} = … tests a choice, or a massive input (`= inf`)"
                        )),
                    }
                } else if !calc
                    .outputs
                    .iter()
                    .any(|o| o.id == id && o.kind == OutputKind::Text)
                {
                    say(format!("{id} is neither a choice input nor a word result"));
                }
            }
            Test::Compare { left, right, .. } => {
                for side in [left, right] {
                    unknown_names(names, side, &mut |n| {
                        say(format!("the condition uses {n}, which has no value"))
                    });
                }
                match (names.dims(left), names.dims(right)) {
                    (Ok(Some(a)), Ok(Some(b))) if !same(&a, &b) => {
                        say("a comparison of two dimensions".into())
                    }
                    (Err(e), _) | (_, Err(e)) => say(e),
                    _ => {}
                }
            }
        }
    }
}

/// Calls `found` with every name of `e` that has no value (a curve counts).
fn unknown_names(names: &Names, e: &Expr, found: &mut impl FnMut(String)) {
    e.visit(&mut |e| match e {
        Expr::Name(n) | Expr::Symbol(n) if names.kind(n) == Kind::Unknown => found(names.id(n)),
        Expr::Apply(n, _) if !names.is_list(n) => found(format!("{n}(…)")),
        Expr::Call(Func::Int, _) => found("an integral".into()),
        _ => {}
    });
}

fn check_formula(names: &Names, f: &Formula, say: &mut impl FnMut(String)) {
    if let Some(condition) = &f.condition {
        check_condition(names, condition, say);
    }
    let mut unknown = Vec::new();
    for side in &f.sides {
        unknown_names(names, side, &mut |n| unknown.push(n));
    }
    match &f.reason {
        None if !unknown.is_empty() => say(format!(
            "{} {} no value: evaluate the formula, or say why it cannot be (`! plot`, `! implicit`, `! ode` …)",
            unknown.join(", "),
            if unknown.len() == 1 { "has" } else { "have" }
        )),
        Some(_) if unknown.is_empty() => say(
            "every name has a value: the formula can be evaluated, so it must be (drop the `!`)"
                .into(),
        ),
        Some(reason) => {
            for id in &reason.gives {
                if !names.calc.outputs.iter().any(|o| o.id == *id) {
                    say(format!("it gives {id}, which is no result"));
                }
            }
        }
        None => {}
    }
    for side in &f.sides {
        side.visit(&mut |e| {
            if let Expr::Call(func, args) = e {
                let (fewest, most) = func.arity();
                if args.len() < fewest || args.len() > most {
                    say(format!(
                        "{} takes {fewest} to {most} arguments",
                        func.name()
                    ));
                }
            }
        });
    }
    let dims: Vec<Option<Dims>> = f
        .sides
        .iter()
        .map(|side| match names.dims(side) {
            Ok(d) => d,
            Err(e) => {
                say(e);
                None
            }
        })
        .collect();
    let known: Vec<Dims> = dims.iter().flatten().copied().collect();
    if known.windows(2).any(|w| !same(&w[0], &w[1])) {
        say(format!("its sides differ in dimension: {dims:?}"));
    }
    if let Some(name) = names.defines(f) {
        let own = names.dims(&f.sides[1]).ok().flatten();
        match (f.unit, own) {
            (Some(symbol), own) => match local_unit(symbol) {
                None => say(format!(
                    "{name}[{symbol}]: no quantity has the unit {symbol}"
                )),
                Some((q, _)) => {
                    if own.is_some_and(|d| !same(&d, &dims_of(q))) {
                        say(format!(
                            "{name}[{symbol}]: {symbol} is not of the dimension of {name}"
                        ));
                    }
                }
            },
            (None, Some(d)) if !same(&d, &ONE) => say(format!(
                "the local {name} has a dimension: say the unit it is shown in ({name}[unit] = …)"
            )),
            _ => {}
        }
    } else if f.unit.is_some() {
        say("only a local's definition states a unit".into());
    }
}
