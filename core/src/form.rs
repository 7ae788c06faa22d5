//! The state of a calculator's fields and its URL form, without web types:
//! raw text as typed → validated [`Value`]s, and query string ↔ field state.

use crate::message::{message, Key, Message, MessageArg};
use crate::model::{
    Bound, CalcError, Calculator, Computed, Input, InputKind, OutValue, Value, Values,
};
use crate::units::{
    format_plain, measure, parse_quantity, parse_quantity_with, split_number_text, DecimalMark,
    Quantity, Unit,
};

/// What a person has entered in one field.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldState {
    /// The text exactly as typed (never rewritten while typing).
    pub text: String,
    /// The display unit symbol a bare number is read in.
    pub unit: &'static str,
    /// The "massive (∞)" toggle.
    pub massive: bool,
}

impl FieldState {
    pub fn default_for(input: &Input) -> Self {
        match &input.kind {
            InputKind::Number { default, .. } | InputKind::List { default, .. } => FieldState {
                text: default.to_string(),
                unit: input.default_unit().map_or("", |u| u.symbol),
                massive: false,
            },
            InputKind::Choice { default, .. } | InputKind::Text { default, .. } => FieldState {
                text: default.to_string(),
                unit: "",
                massive: false,
            },
        }
    }
}

/// Text of the literal `inf` that selects the massive toggle in URLs.
pub const MASSIVE: &str = "inf";

fn unit_of(input: &Input, symbol: &str) -> Unit {
    let quantity = input.quantity().unwrap_or(Quantity::Dimensionless);
    quantity.unit_or_si(symbol)
}

/// Reads a field state from a URL value (`10km/h`, `0.5`, `inf`, `series`,
/// `12,8,5`). A bare number is SI. `Err` carries a notice for the page.
pub fn from_query_value(input: &Input, raw: &str) -> Result<FieldState, Message> {
    let raw = raw.trim();
    let fallback = || message!(key::NOTICE_BAD_VALUE, input.id, raw.to_string());
    match &input.kind {
        InputKind::Number {
            quantity, massive, ..
        } => {
            if raw.eq_ignore_ascii_case(MASSIVE) || raw == "∞" {
                return if *massive {
                    Ok(FieldState {
                        massive: true,
                        ..FieldState::default_for(input)
                    })
                } else {
                    Err(fallback())
                };
            }
            let si_unit = quantity.si_unit();
            parse_quantity(raw, *quantity, si_unit).map_err(|_| fallback())?;
            Ok(split_text_and_unit(raw, *quantity, si_unit))
        }
        InputKind::List { quantity, .. } => {
            let state = FieldState {
                text: raw.to_string(),
                unit: quantity.si_unit().symbol,
                massive: false,
            };
            validate(input, &state)
                .map(|_| state)
                .map_err(|_| fallback())
        }
        InputKind::Choice { options, .. } => options
            .iter()
            .find(|o| **o == raw)
            .map(|o| FieldState {
                text: o.to_string(),
                unit: "",
                massive: false,
            })
            .ok_or_else(fallback),
        InputKind::Text { .. } => {
            let state = FieldState {
                text: raw.to_string(),
                unit: "",
                massive: false,
            };
            validate(input, &state)
                .map(|_| state)
                .map_err(|_| fallback())
        }
    }
}

/// `10km/h` → text `10`, unit `km/h`; a bare number keeps `default_unit`.
fn split_text_and_unit(raw: &str, quantity: Quantity, default_unit: Unit) -> FieldState {
    if let Some((number, unit_text)) = split_number_text(raw) {
        if let Some(unit) = quantity
            .find_unit(&unit_text)
            .filter(|_| !unit_text.is_empty())
        {
            return FieldState {
                text: number,
                unit: unit.symbol,
                massive: false,
            };
        }
    }
    FieldState {
        text: raw.to_string(),
        unit: default_unit.symbol,
        massive: false,
    }
}

/// Reads a preset's text (a number in the field's default unit unless it
/// carries its own, or an option id) into a field state.
pub fn from_preset_value(input: &Input, raw: &str) -> FieldState {
    match &input.kind {
        InputKind::Number {
            quantity, massive, ..
        } => {
            if *massive && raw == MASSIVE {
                return FieldState {
                    massive: true,
                    ..FieldState::default_for(input)
                };
            }
            let unit = input.default_unit().unwrap_or_else(|| quantity.si_unit());
            split_text_and_unit(raw, *quantity, unit)
        }
        _ => FieldState {
            text: raw.to_string(),
            ..FieldState::default_for(input)
        },
    }
}

/// The URL form of a field: what [`from_query_value`] reads back to the
/// same value.
pub fn to_query_value(input: &Input, state: &FieldState) -> String {
    to_query_value_with(input, state, DecimalMark::Point)
}

/// [`to_query_value`] of text typed with `mark`: the link is always
/// written with a decimal point and comma-separated lists.
pub fn to_query_value_with(input: &Input, state: &FieldState, mark: DecimalMark) -> String {
    match &input.kind {
        InputKind::Number { quantity, .. } => {
            if state.massive {
                MASSIVE.to_string()
            } else {
                quantity_query_value(*quantity, &state.text, state.unit, mark)
            }
        }
        InputKind::List { .. } => match validate_with(input, state, mark) {
            Ok(Value::List(values)) => values
                .iter()
                .map(|v| format_plain(*v))
                .collect::<Vec<_>>()
                .join(","),
            _ => state.text.trim().to_string(),
        },
        InputKind::Choice { .. } => state.text.clone(),
        InputKind::Text { numbers: true, .. } => link_form(&state.text, mark)
            .filter(|entry| !entry.is_empty())
            .collect::<Vec<_>>()
            .join(","),
        InputKind::Text { .. } => state.text.trim().to_string(),
    }
}

/// The URL form of a quantity typed as `text` (with the decimal mark
/// `mark`), a bare number read in the unit with symbol `unit`: a bare number
/// is written with that unit (a bare number in a link is SI); any other text
/// (with its own unit, or not a number) as typed, with a decimal point.
pub fn quantity_query_value(
    quantity: Quantity,
    text: &str,
    unit: &str,
    mark: DecimalMark,
) -> String {
    let text = text.trim();
    let text = match mark {
        DecimalMark::Point => text.to_string(),
        DecimalMark::Comma => text.replacen(',', ".", 1),
    };
    let bare_number = split_number_text(&text).is_some_and(|(_, rest)| rest.is_empty());
    if bare_number && unit != quantity.si_unit().symbol {
        // `3.7` in `1/mm` is written `3.7/mm`: `3.71/mm` would
        // read as 3.71 per millimetre.
        let unit = unit.strip_prefix('1').unwrap_or(unit);
        format!("{text}{unit}")
    } else {
        text
    }
}

/// The entries of a text of numbers typed with `mark`, trimmed, each with
/// a decimal point (the form of a link and of `compute`).
fn link_form(text: &str, mark: DecimalMark) -> impl Iterator<Item = String> + '_ {
    text.split(mark.list_separators()).map(move |entry| {
        let entry = entry.trim();
        match mark {
            DecimalMark::Point => entry.to_string(),
            DecimalMark::Comma => entry.replace(',', "."),
        }
    })
}

/// Is the URL form of `state` the default one (so it can be left out)?
pub fn is_default(input: &Input, state: &FieldState) -> bool {
    *state == FieldState::default_for(input)
}

/// The items of a typed list: separated by `;`, and also by `,` where the
/// decimal mark is a point.
pub fn list_items(text: &str, mark: DecimalMark) -> impl Iterator<Item = &str> {
    text.split(mark.list_separators())
        .map(str::trim)
        .filter(|s| !s.is_empty())
}

/// Checks an SI value of `quantity` against the bounds; the message states
/// the bound in the field's display unit.
fn check_bounds(
    value: f64,
    min: Bound,
    max: Bound,
    quantity: Quantity,
    unit: Unit,
) -> Result<f64, Message> {
    let bound = |key: Key, bound: f64| message!(key, measure(bound, quantity, unit.symbol));
    match min {
        Bound::Inclusive(m) if value < m => {
            return Err(if m == 0.0 {
                Message::key(key::ERROR_NEGATIVE)
            } else {
                bound(key::ERROR_MIN_INCLUSIVE, m)
            })
        }
        Bound::Exclusive(m) if value <= m => {
            return Err(if m == 0.0 {
                Message::key(key::ERROR_NOT_POSITIVE)
            } else {
                bound(key::ERROR_MIN_EXCLUSIVE, m)
            })
        }
        _ => {}
    }
    match max {
        Bound::Inclusive(m) if value > m => Err(bound(key::ERROR_MAX_INCLUSIVE, m)),
        Bound::Exclusive(m) if value >= m => Err(bound(key::ERROR_MAX_EXCLUSIVE, m)),
        _ => Ok(value),
    }
}

/// Validates the SI value `si` of numeric input `input` against its bounds:
/// what [`validate`] gives for that value typed in the SI unit, without
/// writing and reading it (a sweep or a search tries hundreds of values).
pub fn validate_number(input: &Input, si: f64) -> Result<Value, Message> {
    match &input.kind {
        InputKind::Number {
            quantity, min, max, ..
        } if si.is_finite() => {
            check_bounds(si, *min, *max, *quantity, quantity.si_unit()).map(Value::Number)
        }
        _ => validate(
            input,
            &FieldState {
                text: crate::decimal::shortest_scientific(si),
                unit: input.quantity().map_or("", |q| q.si_unit().symbol),
                massive: false,
            },
        ),
    }
}

/// Validates one field: the value, or the message for the field's alert.
pub fn validate(input: &Input, state: &FieldState) -> Result<Value, Message> {
    validate_with(input, state, DecimalMark::Point)
}

/// [`validate`] of text typed with the decimal mark `mark`.
pub fn validate_with(
    input: &Input,
    state: &FieldState,
    mark: DecimalMark,
) -> Result<Value, Message> {
    match &input.kind {
        InputKind::Number {
            quantity,
            min,
            max,
            massive,
            ..
        } => {
            if state.massive && *massive {
                return Ok(Value::Massive);
            }
            let unit = unit_of(input, state.unit);
            let si =
                parse_quantity_with(&state.text, *quantity, unit, mark).map_err(|e| e.message())?;
            check_bounds(si, *min, *max, *quantity, unit).map(Value::Number)
        }
        InputKind::List { quantity, min, .. } => {
            let unit = unit_of(input, state.unit);
            // Unlike `list_items`, an empty item is an error ("500,,200" is
            // not two values), but a separator just typed at the end is not.
            let mut items: Vec<&str> = state
                .text
                .split(mark.list_separators())
                .map(str::trim)
                .collect();
            if items.last() == Some(&"") {
                items.pop();
            }
            if items.iter().all(|item| item.is_empty()) {
                return Err(Message::key(key::ERROR_EMPTY_LIST));
            }
            items
                .iter()
                .enumerate()
                .map(|(n, item)| {
                    parse_quantity_with(item, *quantity, unit, mark)
                        .map_err(|e| e.message())
                        .and_then(|v| check_bounds(v, *min, Bound::None, *quantity, unit))
                        .map_err(|m| message!(key::ERROR_LIST_ITEM, n + 1, MessageArg::sentence(m)))
                })
                .collect::<Result<Vec<_>, _>>()
                .map(Value::List)
        }
        InputKind::Choice { options, .. } => options
            .iter()
            .find(|o| **o == state.text)
            .map(|o| Value::Choice(o))
            .ok_or_else(|| Message::key(key::ERROR_CHOICE)),
        InputKind::Text {
            optional, numbers, ..
        } => {
            let text = state.text.trim();
            if text.is_empty() && !optional {
                Err(Message::key(key::ERROR_EMPTY_TEXT))
            } else if *numbers {
                // Empty entries stay, so that entries keep the numbers of
                // their rows in messages.
                Ok(Value::Text(
                    link_form(text, mark).collect::<Vec<_>>().join(","),
                ))
            } else {
                Ok(Value::Text(text.to_string()))
            }
        }
    }
}

/// Is `input` needed with the current choices?
pub fn is_active(calc: &Calculator, input: &Input, states: &[FieldState]) -> bool {
    match &input.when {
        None => true,
        Some(condition) => calc
            .inputs
            .iter()
            .position(|i| i.id == condition.input)
            .is_some_and(|n| condition.any_of.contains(&states[n].text.as_str())),
    }
}

/// Validates every active field. `Err` lists (input id, message) for each
/// invalid one.
pub fn collect_values(
    calc: &Calculator,
    states: &[FieldState],
) -> Result<Values, Vec<(&'static str, Message)>> {
    collect_values_with(calc, states, DecimalMark::Point)
}

/// [`collect_values`] of text typed with the decimal mark `mark`.
pub fn collect_values_with(
    calc: &Calculator,
    states: &[FieldState],
    mark: DecimalMark,
) -> Result<Values, Vec<(&'static str, Message)>> {
    let mut values = Values::default();
    let mut errors = Vec::new();
    for (input, state) in calc.inputs.iter().zip(states) {
        if !is_active(calc, input, states) {
            continue;
        }
        match validate_with(input, state, mark) {
            Ok(v) => {
                values.insert(input.id, v);
            }
            Err(message) => errors.push((input.id, message)),
        }
    }
    if errors.is_empty() {
        Ok(values)
    } else {
        Err(errors)
    }
}

/// What the current inputs give.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Some inputs are invalid: (input id, message).
    Invalid(Vec<(&'static str, Message)>),
    /// The inputs are valid one by one but the physics rejects them.
    Failed(CalcError),
    Computed(Computed),
}

impl Outcome {
    /// The message to show next to input `id`, if any.
    pub fn error_for(&self, id: &str) -> Option<&Message> {
        match self {
            Outcome::Invalid(errors) => errors.iter().find(|(k, _)| *k == id).map(|(_, m)| m),
            Outcome::Failed(e) if e.input == Some(id) => Some(&e.message),
            _ => None,
        }
    }

    pub fn computed(&self) -> Option<&Computed> {
        match self {
            Outcome::Computed(c) => Some(c),
            _ => None,
        }
    }
}

pub fn evaluate(calc: &Calculator, states: &[FieldState]) -> Outcome {
    evaluate_with(calc, states, DecimalMark::Point)
}

/// [`evaluate`] of text typed with the decimal mark `mark`.
pub fn evaluate_with(calc: &Calculator, states: &[FieldState], mark: DecimalMark) -> Outcome {
    match collect_values_with(calc, states, mark) {
        Err(errors) => Outcome::Invalid(errors),
        Ok(values) => match (calc.compute)(&values) {
            Ok(computed) => Outcome::Computed(only_finite(computed)),
            Err(error) => Outcome::Failed(error),
        },
    }
}

/// The last guard of every calculator against inputs near the limits of
/// floating point: a result that overflowed to ±∞ or NaN shows "—" (no
/// `data-si`), and a plot leaves out such points, so neither reaches the page.
fn only_finite(mut computed: Computed) -> Computed {
    for (_, value) in &mut computed.values {
        let finite = match value {
            OutValue::Number(x) => x.is_finite(),
            OutValue::List(xs) => xs.iter().all(|x| x.is_finite()),
            _ => true,
        };
        if !finite {
            *value = OutValue::Absent;
        }
    }
    for plot in &mut computed.plots {
        for series in &mut plot.series {
            series
                .points
                .retain(|(x, y)| x.is_finite() && y.is_finite());
        }
        for fill in &mut plot.fills {
            fill.points.retain(|(x, y)| x.is_finite() && y.is_finite());
        }
        plot.markers.retain(|m| m.x.is_finite() && m.y.is_finite());
    }
    computed
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        ERROR_CHOICE = "error.choice",
        ERROR_EMPTY_LIST = "error.empty_list",
        ERROR_EMPTY_TEXT = "error.empty_text",
        ERROR_LIST_ITEM = "error.list_item",
        ERROR_MAX_EXCLUSIVE = "error.max_exclusive",
        ERROR_MAX_INCLUSIVE = "error.max_inclusive",
        ERROR_MIN_EXCLUSIVE = "error.min_exclusive",
        ERROR_MIN_INCLUSIVE = "error.min_inclusive",
        ERROR_NEGATIVE = "error.negative",
        ERROR_NOT_POSITIVE = "error.not_positive",
        NOTICE_BAD_VALUE = "notice.bad_value",
    }
}
