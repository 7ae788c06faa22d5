//! Scrubbing a numeric field: the arrow keys step it by a step that follows
//! its magnitude (Shift: ×10), and a slider under it moves it continuously
//! over a range around its value (logarithmic for positive quantities).

use leptos::prelude::*;

use crate::present::{field_number, text_with};
use impacts_core::form::{validate_with, FieldState};
use impacts_core::model::{Bound, Input, InputKind};
use impacts_core::units::{parse_quantity_with, round_sig, Quantity};

use crate::i18n::decimal_mark;

/// The value of the field in its display unit, if it reads as a number.
fn shown_value(quantity: Quantity, state: &FieldState) -> Option<f64> {
    let unit = quantity.unit_or_si(state.unit);
    parse_quantity_with(&state.text, quantity, unit, decimal_mark())
        .ok()
        .map(|si| unit.from_si(si))
        .filter(|v| v.is_finite())
}

/// A step of about a tenth of the value's decade: 500 → 10, 1.5 → 0.1,
/// 0.03 → 0.001; 0 steps by 0.1. Going down from a power of ten, the
/// next decade's step is used so that 1 → 0.9, not 0.
pub fn step_for(value: f64, up: bool) -> f64 {
    let magnitude = value.abs();
    if magnitude == 0.0 {
        return 0.1;
    }
    let decade = magnitude.log10().floor();
    let at_power = (magnitude / 10f64.powf(decade) - 1.0).abs() < 1e-9;
    let shrinking = (value > 0.0) != up;
    let decade = if at_power && shrinking {
        decade - 1.0
    } else {
        decade
    };
    10f64.powf(decade - 1.0)
}

/// `value` moved by one step (or ten with `coarse`), rounded to the step.
pub fn stepped(value: f64, up: bool, coarse: bool) -> f64 {
    let step = step_for(value, up) * if coarse { 10.0 } else { 1.0 };
    let next = value + if up { step } else { -step };
    round_sig((next / step).round() * step, 12)
}

/// Writes `shown` (in the display unit) into the field if it is valid there.
fn set_shown(input: &Input, state: RwSignal<FieldState>, shown: f64) {
    let next = FieldState {
        text: field_number(shown),
        ..state.get_untracked()
    };
    if validate_with(input, &next, decimal_mark()).is_ok() {
        state.set(next);
    }
}

/// The ArrowUp/ArrowDown handler of a numeric field.
pub fn on_key(
    input: &Input,
    quantity: Quantity,
    state: RwSignal<FieldState>,
    ev: &leptos::ev::KeyboardEvent,
) {
    let up = match ev.key().as_str() {
        "ArrowUp" => true,
        "ArrowDown" => false,
        _ => return,
    };
    if !matches!(input.kind, InputKind::Number { .. }) || state.with_untracked(|s| s.massive) {
        return;
    }
    let Some(value) = state.with_untracked(|s| shown_value(quantity, s)) else {
        return;
    };
    ev.prevent_default();
    set_shown(input, state, stepped(value, up, ev.shift_key()));
}

/// Slider positions (0 … STEPS) across the range.
const STEPS: f64 = 1000.0;

/// Is the quantity positive by nature (its lower bound zero)?
fn positive(input: &Input) -> bool {
    matches!(
        input.kind,
        InputKind::Number {
            min: Bound::Exclusive(m) | Bound::Inclusive(m),
            ..
        } if m == 0.0
    )
}

/// The slider's range around `center` (display unit): ×⅒ … ×10 for a
/// positive value of a positive quantity (logarithmic), else ± a decade.
fn range(center: f64, log: bool) -> (f64, f64) {
    if log && center > 0.0 {
        (center / 10.0, center * 10.0)
    } else {
        let half = if center == 0.0 {
            1.0
        } else {
            center.abs() * 2.0
        };
        (center - half, center + half)
    }
}

fn position(value: f64, (a, b): (f64, f64), log: bool) -> f64 {
    let at = if log {
        (value.ln() - a.ln()) / (b.ln() - a.ln())
    } else {
        (value - a) / (b - a)
    };
    (at.clamp(0.0, 1.0) * STEPS).round()
}

fn value_at(position: f64, (a, b): (f64, f64), log: bool) -> f64 {
    let at = position / STEPS;
    let v = if log {
        (a.ln() + (b.ln() - a.ln()) * at).exp()
    } else {
        a + (b - a) * at
    };
    round_sig(v, 3)
}

/// A slider that scrubs a numeric field over a range around the value it
/// had when the drag began; between drags it rests at that value.
#[component]
pub fn Slider(
    input: &'static Input,
    quantity: Quantity,
    state: RwSignal<FieldState>,
) -> impl IntoView {
    let dragging = StoredValue::new(None::<(f64, f64)>);
    let log_scale = positive(input);
    let current = move || state.with(|s| shown_value(quantity, s));
    let range_now = move || {
        dragging
            .get_value()
            .or_else(|| current().map(|v| range(v, log_scale && v > 0.0)))
    };
    let log_now = move |(a, _): (f64, f64)| log_scale && a > 0.0;
    view! {
        <input
            type="range"
            class="scrub"
            data-scrub=input.id
            min="0"
            max=impacts_core::decimal::fixed(STEPS, 0)
            step="1"
            aria-label=text_with(key::SCRUB_LABEL, vec![input.symbol.into()])
            disabled=move || state.with(|s| s.massive) || current().is_none()
            prop:value=move || {
                let v = current();
                let at = range_now().zip(v).map_or(STEPS / 2.0, |(r, v)| position(v, r, log_now(r)));
                impacts_core::decimal::fixed(at, 0)
            }
            on:input=move |ev| {
                if dragging.get_value().is_none() {
                    dragging.set_value(range_now());
                }
                let (Some(r), Some(p)) = (dragging.get_value(), impacts_core::decimal::parse(&event_target_value(&ev))) else {
                    return;
                };
                set_shown(input, state, value_at(p, r, log_now(r)));
            }
            on:change=move |_| {
                dragging.set_value(None);
                // Re-read the thumb: it rests at the value in the range around it.
                state.update(|_| {});
            }
        />
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        SCRUB_LABEL = "scrub.label",
    }
}

#[cfg(test)]
mod tests {
    use super::{position, range, stepped, value_at};

    #[test]
    fn steps_follow_the_magnitude() {
        assert_eq!(stepped(500.0, true, false), 510.0);
        assert_eq!(stepped(500.0, false, true), 400.0);
        assert_eq!(stepped(1.5, true, false), 1.6);
        assert_eq!(stepped(1.0, false, false), 0.99);
        assert_eq!(stepped(0.03, true, false), 0.031);
        assert_eq!(stepped(0.0, true, false), 0.1);
        assert_eq!(stepped(-2.0, true, false), -1.9);
    }

    #[test]
    fn slider_round_trip() {
        let r = range(50.0, true);
        assert_eq!(r, (5.0, 500.0));
        assert_eq!(position(50.0, r, true), 500.0);
        assert_eq!(value_at(1000.0, r, true), 500.0);
        let lin = range(-2.0, false);
        assert_eq!(value_at(position(-2.0, lin, false), lin, false), -2.0);
    }
}
