//! Helpers shared by the chapter tests (`mod common;` in each); not every
//! test file uses every helper.
#![allow(dead_code)]

use impacts_core::calculators::find;
use impacts_core::form::{evaluate, from_preset_value, FieldState, Outcome};
use impacts_core::message::Message;
use impacts_core::model::{Computed, OutValue};

/// Whether `value` rounds to the printed decimal `printed` (in the same
/// unit): within half a unit of its last digit, plus a hair for binary
/// rounding. The book's examples are checked to the digits it prints.
pub fn rounds_to(value: f64, printed: &str) -> bool {
    let p: f64 = printed.parse().unwrap();
    let decimals = printed.split('.').nth(1).map_or(0, str::len) as i32;
    let half_unit = 0.5 * 10f64.powi(-decimals);
    (value - p).abs() <= half_unit * (1.0 + 1e-9)
}

#[track_caller]
pub fn assert_rounds(value: f64, printed: &str) {
    assert!(
        rounds_to(value, printed),
        "{value} does not round to {printed}"
    );
}

/// Composite Simpson rule with `n` (even) intervals.
pub fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n)
        .map(|i| f(a + h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + f(b) + inner) * h / 3.0
}

/// Evaluates calculator `id` with its defaults, then `values` set (as typed).
#[track_caller]
pub fn run(id: &str, values: &[(&str, &str)]) -> Outcome {
    let calc = find(id).unwrap_or_else(|| panic!("no calculator {id}"));
    let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
    for (input, text) in values {
        let n = calc
            .inputs
            .iter()
            .position(|i| i.id == *input)
            .unwrap_or_else(|| panic!("{id} has no input {input}"));
        states[n] = from_preset_value(&calc.inputs[n], text);
    }
    evaluate(calc, &states)
}

/// The results of [`run`], which must compute.
#[track_caller]
pub fn computed(id: &str, values: &[(&str, &str)]) -> Computed {
    match run(id, values) {
        Outcome::Computed(c) => c,
        other => panic!("{id} {values:?}: {other:?}"),
    }
}

/// The results of one of calculator `id`'s presets.
#[track_caller]
pub fn preset(id: &str, preset: &str) -> Computed {
    let calc = find(id).unwrap_or_else(|| panic!("no calculator {id}"));
    let p = calc
        .presets
        .iter()
        .find(|p| p.id == preset)
        .unwrap_or_else(|| panic!("{id} has no preset {preset}"));
    computed(id, &p.pairs())
}

#[track_caller]
pub fn num(c: &Computed, id: &str) -> f64 {
    match c.value(id) {
        Some(OutValue::Number(v)) => *v,
        other => panic!("{id}: {other:?}"),
    }
}

/// A word or a yes/no result, as text.
#[track_caller]
pub fn word(c: &Computed, id: &str) -> String {
    match c.value(id) {
        Some(OutValue::Word(w)) => w.to_string(),
        Some(OutValue::Bool(b)) => b.to_string(),
        other => panic!("{id}: {other:?}"),
    }
}

/// A message in its language-neutral form, `error.param.negative(m, -5)`:
/// its key and arguments, which is what the core says (the sentences are the
/// web crate's, tested there).
pub fn neutral(message: &Message) -> String {
    message.to_string()
}
