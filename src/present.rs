//! The presenter: the one place where the core's numbers and messages become
//! text, for every surface alike (results on the page, copies as text and
//! Markdown, CSV files, data tables, plot labels, notes, messages, the share
//! dialog, the printout), in the page's language and number format: Czech
//! writes a decimal comma everywhere, and separates list items and CSV
//! fields with `;`.

use impacts_core::form::{list_items, FieldState};
use impacts_core::message::{Key, Label, Message, MessageArg};
use impacts_core::model::{Calculator, Input, InputKind, OutValue, Output, OutputKind};
use impacts_core::units::{
    format_plain, format_sig, has_explicit_unit_with, round_sig, DecimalMark, Quantity, Unit,
};

use crate::i18n::{decimal_mark, latin_case_pair, latin_upper, lookup};

pub mod formula;

/// Significant digits of results wherever they are shown or copied.
pub const DIGITS: usize = 4;

/// The text of `key`.
pub fn text(key: Key) -> String {
    derived(key.as_str())
}

/// The text of `key` with its placeholders filled by `args`.
pub fn text_with(key: Key, args: Vec<MessageArg>) -> String {
    message(&Message::new(key, args))
}

/// The text of a key built from ids (`<calc>.title`, `chapter.5`). A key
/// missing from the table is a defect that the tests catch (they walk every
/// declared and every derived key); the page then shows the key.
pub fn derived(key: &str) -> String {
    match lookup(key) {
        Some(text) => text.to_string(),
        None => {
            debug_assert!(false, "no text for key {key}");
            key.to_string()
        }
    }
}

/// The text of a key made of a calculator's id and a part of it
/// (`<calc>.title`, `<calc>.in.<input>` …).
pub fn calc_text(calc: &Calculator, part: &str) -> String {
    derived(&format!("{}.{part}", calc.id))
}

/// A calculator's title.
pub fn title(calc: &Calculator) -> String {
    calc_text(calc, "title")
}

/// An input's name.
pub fn input_name(calc: &Calculator, input: &Input) -> String {
    calc_text(calc, &format!("in.{}", input.id))
}

/// A result's name.
pub fn output_name(calc: &Calculator, output: &Output) -> String {
    calc_text(calc, &format!("out.{}", output.id))
}

/// The label of option `option` of choice input `input`.
pub fn option_name(calc: &Calculator, input: &Input, option: &str) -> String {
    calc_text(calc, &format!("opt.{}.{option}", input.id))
}

/// A plot's title.
pub fn plot_title(calc: &Calculator, plot_id: &str) -> String {
    calc_text(calc, &format!("plot.{plot_id}"))
}

/// Text in the current number format: the decimal point of every number in
/// `neutral` (as the core writes them, `0.25`, `2.5 × 10⁻³`) becomes the
/// language's decimal mark.
pub fn localise(neutral: &str) -> String {
    match decimal_mark() {
        DecimalMark::Point => neutral.to_string(),
        DecimalMark::Comma => neutral.replace('.', ","),
    }
}

/// `value` to `digits` significant digits (`0.1242`, `1.500 × 10⁻⁶`).
pub fn number(value: f64, digits: usize) -> String {
    localise(&format_sig(value, digits))
}

/// A number as a field shows it: up to 12 significant digits, no float
/// noise (`10`, not `10.000000000000002`).
pub fn field_number(value: f64) -> String {
    localise(&format_plain(value))
}

/// A number for a data file (CSV): every digit that matters.
pub fn data_number(value: f64) -> String {
    field_number(value)
}

/// The separator of the items of a list written out: `;` where the comma is
/// the decimal mark.
pub fn list_separator() -> &'static str {
    match decimal_mark() {
        DecimalMark::Point => ", ",
        DecimalMark::Comma => "; ",
    }
}

/// The separator of the fields of a CSV file (`;` where the comma is the
/// decimal mark, as spreadsheets in such languages expect).
pub fn csv_separator() -> char {
    match decimal_mark() {
        DecimalMark::Point => ',',
        DecimalMark::Comma => ';',
    }
}

/// How a unit is shown (`g₀` for standard gravity, `–` for a plain ratio).
pub fn unit_label(unit: &Unit) -> &'static str {
    if unit.label.is_empty() {
        "–"
    } else {
        unit.label
    }
}

/// `si` of `quantity` in the unit with symbol `unit`, as a result reads:
/// four significant digits, then the unit (`62.11 kN`; a ratio has none).
pub fn quantity(si: f64, quantity: Quantity, unit: &str) -> String {
    let unit = quantity.unit_or_si(unit);
    with_unit(number(unit.from_si(si), DIGITS), unit)
}

fn with_unit(number: String, unit: Unit) -> String {
    if unit.label.is_empty() {
        number
    } else {
        format!("{number} {}", unit.label)
    }
}

/// A number in a message: four significant digits, no float noise
/// (0.09645061728395061 → 0.09645, 2 → 2, 0.0005 → 0.0005), whole numbers
/// from 10⁴ on (83 333 → 83333, not a 83330 that reads as exact), and a power
/// of ten where the digits would run long (1234000 → 1.234 × 10⁶, 0.0001234 →
/// 1.234 × 10⁻⁴, 2 × 10⁶).
pub fn message_number(value: f64) -> String {
    let plain = format_plain(round_sig(value, 4));
    let digits = plain.chars().filter(char::is_ascii_digit).count();
    let magnitude = value.abs();
    let whole = (1e4..1e6).contains(&magnitude);
    if plain.contains('e') || (digits > 6 && !whole) {
        let sign = if value < 0.0 { "-" } else { "" };
        let power = format_sig(magnitude, 4);
        let power = match power.split_once(" × ") {
            Some((mantissa, rest)) if mantissa.contains('.') => format!(
                "{} × {rest}",
                mantissa.trim_end_matches('0').trim_end_matches('.')
            ),
            _ => power,
        };
        localise(&format!("{sign}{power}"))
    } else if whole {
        impacts_core::decimal::fixed(value.round(), 0)
    } else {
        localise(&plain)
    }
}

/// One argument of a message as text.
pub fn arg(arg: &MessageArg) -> String {
    match arg {
        MessageArg::Number(value) => message_number(*value),
        MessageArg::Measure { value, unit } => {
            let number = number(*value, DIGITS);
            if unit.is_empty() {
                number
            } else {
                format!("{number} {unit}")
            }
        }
        MessageArg::Count(count) => count.to_string(),
        MessageArg::Name(name) => name.to_string(),
        MessageArg::Text(text) => text.clone(),
        MessageArg::Message(message) => self::message(message),
        MessageArg::Sentence(message) => sentence(message),
        MessageArg::List(items) => items.iter().map(self::arg).collect::<Vec<_>>().join(", "),
    }
}

/// A message as its table text has it, the placeholders filled in one pass
/// (so that an argument's own text, say a typed `{1}`, stays as it is).
pub fn message(message: &Message) -> String {
    let template = text(message.key);
    let mut out = String::with_capacity(template.len());
    let mut rest = template.as_str();
    while let Some(start) = rest.find('{') {
        out.push_str(&rest[..start]);
        let after = &rest[start + 1..];
        let index = after
            .find('}')
            .and_then(|end| Some((after[..end].parse::<usize>().ok()?, end)));
        match index.and_then(|(n, end)| Some((message.args.get(n)?, end))) {
            Some((value, end)) => {
                out.push_str(&arg(value));
                rest = &after[end + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// A message as a sentence of its own: a leading word capitalised (never a
/// leading symbol such as m or x_allow) and a full stop at the end.
pub fn sentence(message: &Message) -> String {
    let text = self::message(message);
    let first_word = text.split(' ').next().unwrap_or("");
    let is_word = first_word.chars().nth(1).is_some()
        && first_word
            .chars()
            .all(|c| latin_case_pair(c).is_some_and(|(_, lower)| lower == c));
    let mut text = if is_word {
        let mut chars = text.chars();
        chars.next().map_or_else(String::new, |c| {
            std::iter::once(latin_upper(c)).chain(chars).collect()
        })
    } else {
        text
    };
    if !text.ends_with(['.', '!', '?']) {
        text.push('.');
    }
    text
}

/// A label (a curve in a legend, a marked point).
pub fn label(label: &Label) -> String {
    match label {
        Label::Text(message) => self::message(message),
        Label::Symbol(symbol) => symbol.to_string(),
    }
}

/// A result's value as the results table shows it, in the unit with symbol
/// `unit` (without the unit, which the table shows beside it).
pub fn output_value(calc: &Calculator, output: &Output, value: &OutValue, unit: &str) -> String {
    let quantity = match output.kind {
        OutputKind::Number { quantity, .. } | OutputKind::List { quantity, .. } => Some(quantity),
        OutputKind::Text | OutputKind::Count => None,
    };
    let in_unit = |si: f64| match quantity {
        Some(q) => number(q.unit_or_si(unit).from_si(si), DIGITS),
        None => field_number(si),
    };
    match value {
        OutValue::Number(v) => in_unit(*v),
        OutValue::List(vs) => vs
            .iter()
            .map(|v| in_unit(*v))
            .collect::<Vec<_>>()
            .join(list_separator()),
        OutValue::Word(word) => word_text(calc, word),
        OutValue::Bool(yes) => text(if *yes { key::PAGE_YES } else { key::PAGE_NO }),
        OutValue::Text(text) => text.clone(),
        OutValue::Table(rows) => rows
            .iter()
            .map(|row| row.iter().map(arg).collect::<Vec<_>>().join(" "))
            .collect::<Vec<_>>()
            .join(list_separator()),
        OutValue::Absent => text(key::PAGE_NO_RESULT),
    }
}

/// A result's value with its unit, as copies give it (`62.11 kN`).
pub fn output_with_unit(
    calc: &Calculator,
    output: &Output,
    value: &OutValue,
    unit: &str,
) -> String {
    let shown = output_value(calc, output, value, unit);
    match (output.kind, value) {
        (
            OutputKind::Number { quantity, .. } | OutputKind::List { quantity, .. },
            OutValue::Number(_) | OutValue::List(_),
        ) => with_unit(shown, quantity.unit_or_si(unit)),
        _ => shown,
    }
}

/// A word result: its text `<calc>.val.<word>` where the table has one,
/// else the word itself (an id that reads as it is, such as a Π group).
pub fn word_text(calc: &Calculator, word: &str) -> String {
    lookup(&format!("{}.val.{word}", calc.id))
        .unwrap_or(word)
        .to_string()
}

/// An input's value as the reader gave it, with its unit (`3,925 kg`).
pub fn input_value(calc: &Calculator, input: &Input, state: &FieldState) -> String {
    match &input.kind {
        InputKind::Choice { .. } => option_name(calc, input, &state.text),
        InputKind::Text { .. } => state.text.trim().to_string(),
        InputKind::Number { .. } if state.massive => "∞".to_string(),
        InputKind::Number { quantity, .. } | InputKind::List { quantity, .. } => {
            let typed = state.text.trim();
            let unit = quantity.unit_or_si(state.unit);
            let mark = decimal_mark();
            let own_unit = match input.kind {
                InputKind::List { .. } => {
                    list_items(typed, mark).any(|item| has_explicit_unit_with(item, mark))
                }
                _ => has_explicit_unit_with(typed, mark),
            };
            if own_unit || unit.label.is_empty() {
                typed.to_string()
            } else {
                format!("{typed} {}", unit.label)
            }
        }
    }
}

/// An axis as a column heading in SI units: `t [s]`, or the bare symbol of a ratio.
pub fn si_heading(symbol: &str, quantity: Quantity) -> String {
    let unit = quantity.si_unit().symbol;
    if unit.is_empty() {
        symbol.to_string()
    } else {
        format!("{symbol} [{unit}]")
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        EXPORT_CSV = "export.csv",
        PAGE_FIX_INPUTS = "page.fix_inputs",
        PAGE_INPUTS = "page.inputs",
        PAGE_NO = "page.no",
        PAGE_NO_RESULT = "page.no_result",
        PAGE_RESULTS = "page.results",
        PAGE_YES = "page.yes",
        SHARE_COPIED = "share.copied",
        SITE_CHAPTER = "site.chapter",
        SITE_SECTION = "site.section",
        SITE_TITLE = "site.title",
    }
}
