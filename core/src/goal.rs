//! Design by target, for every calculator alike: the values of one numeric
//! input at which a numeric result meets a target (equals it, or stays at
//! most or at least at it) within a range of that input, the other inputs
//! as they are. No web types; the calculator's pure `compute` is asked for
//! its results only (no plots).
//!
//! Method: the range is sampled ([`explore::POINTS`] points, logarithmically
//! spaced where it spans more than a decade), every sign change of
//! result − target between neighbouring samples is bracketed and refined by
//! Brent's method to a relative [`RTOL`] in the input, and the refined point
//! is checked for continuity: where the result jumps across the target (a
//! step, a pole) there is no root, and the jump is reported instead. Points
//! where the inputs are refused or the result is absent are skipped, and a
//! change of side across them is reported as a gap, never as a root.

use crate::explore::{self, limits, spacing, Limit, RangeError, Scale};
use crate::form::validate_number;
use crate::message::{message, Message, MessageArg};
use crate::model::{Bound, Calculator, Input, InputKind, OutValue, Output, OutputKind, Values};
use crate::numerics::roots::brent;
use crate::units::{measure, parse_quantity_with, DecimalMark, Quantity};

/// Relative tolerance of a refined value of the input.
pub const RTOL: f64 = 1e-10;

/// The default range spans this factor below and above the current value.
pub const SPAN: f64 = 10.0;

/// A change of the result across the refined point larger than this share
/// of its change across the bracket is a jump, not a root: at a root of a
/// continuous result the change shrinks with the bracket (to about 1e-8 of
/// it here), across a jump it stays.
const JUMP: f64 = 1e-3;

/// What the result must do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Requirement {
    /// Equal the target: every value of the input that gives it.
    Equals,
    /// Stay at or below the target: the intervals of the input where it does.
    AtMost,
    /// Stay at or above the target.
    AtLeast,
}

impl Requirement {
    /// The URL word (`eq`, `le`, `ge`).
    pub fn word(self) -> &'static str {
        match self {
            Requirement::Equals => "eq",
            Requirement::AtMost => "le",
            Requirement::AtLeast => "ge",
        }
    }

    pub fn from_word(word: &str) -> Option<Requirement> {
        match word {
            "eq" => Some(Requirement::Equals),
            "le" => Some(Requirement::AtMost),
            "ge" => Some(Requirement::AtLeast),
            _ => None,
        }
    }

    /// The relation as written between a result and its target.
    pub fn sign(self) -> &'static str {
        match self {
            Requirement::Equals => "=",
            Requirement::AtMost => "≤",
            Requirement::AtLeast => "≥",
        }
    }

    /// Which side of the target `g` = result − target lies on: `true` on
    /// the side that breaks an inequality (above for at most, below for at
    /// least; above for equals). The target itself is on the other side, so
    /// that a result exactly at the target meets an inequality.
    fn beyond(self, g: f64) -> bool {
        match self {
            Requirement::Equals | Requirement::AtMost => g > 0.0,
            Requirement::AtLeast => g < 0.0,
        }
    }
}

/// A search: result `output` must meet `requirement` with `target` (SI)
/// as input `input` changes.
#[derive(Clone, Copy)]
pub struct Goal {
    pub output: &'static Output,
    pub requirement: Requirement,
    pub target: f64,
    pub input: &'static Input,
}

/// The results a target can be set for: plain numbers.
pub fn targetable_outputs(calc: &Calculator) -> impl Iterator<Item = &'static Output> {
    calc.outputs
        .iter()
        .filter(|o| matches!(o.kind, OutputKind::Number { .. }))
}

/// Result `id` of `calc`, if a target can be set for it; else why not.
pub fn output_of(calc: &Calculator, id: &str) -> Result<&'static Output, Message> {
    match calc.outputs.iter().find(|o| o.id == id) {
        None => Err(message!(key::GOAL_ERROR_OUTPUT_UNKNOWN, id.to_string())),
        Some(o) if matches!(o.kind, OutputKind::Number { .. }) => Ok(o),
        Some(o) => Err(message!(key::GOAL_ERROR_OUTPUT_KIND, o.symbol)),
    }
}

/// Input `id` of `calc`, if it can be varied; else why not.
pub fn input_of(calc: &Calculator, id: &str) -> Result<&'static Input, Message> {
    match calc.inputs.iter().find(|i| i.id == id) {
        None => Err(message!(key::GOAL_ERROR_INPUT_UNKNOWN, id.to_string())),
        Some(i) if matches!(i.kind, InputKind::Number { .. }) => Ok(i),
        Some(i) => Err(message!(key::GOAL_ERROR_INPUT_KIND, i.id)),
    }
}

/// The quantity of a numeric result.
pub fn quantity_of(output: &Output) -> Quantity {
    match output.kind {
        OutputKind::Number { quantity, .. } | OutputKind::List { quantity, .. } => quantity,
        OutputKind::Text | OutputKind::Count => Quantity::Dimensionless,
    }
}

/// The target typed as `text` (a number, in the unit with symbol `unit`
/// unless it carries its own) for result `output`, in SI; else the message
/// (not a number, a unit of another quantity).
pub fn target_of(
    output: &Output,
    text: &str,
    unit: &str,
    mark: DecimalMark,
) -> Result<f64, Message> {
    let quantity = quantity_of(output);
    if text.trim().is_empty() {
        return Err(Message::key(key::GOAL_ERROR_NO_TARGET));
    }
    parse_quantity_with(text, quantity, quantity.unit_or_si(unit), mark)
        .map_err(|e| message!(key::GOAL_ERROR_TARGET, MessageArg::sentence(e.message())))
}

/// The default range of `input` around its current value `current` (SI):
/// from a tenth to ten times it ([`SPAN`]), within the input's bounds. Zero,
/// or no current value: 0 to ten display units, within the bounds (or
/// −10 to 10 where negative values are valid).
pub fn default_range(input: &Input, current: Option<f64>) -> (f64, f64) {
    let (min, max, unit) = match &input.kind {
        InputKind::Number {
            min,
            max,
            quantity,
            unit,
            ..
        } => (*min, *max, quantity.unit_or_si(unit)),
        _ => (Bound::None, Bound::None, Quantity::Dimensionless.si_unit()),
    };
    let ten = unit.to_si(10.0);
    let (from, to) = match current.filter(|x| x.is_finite() && *x != 0.0) {
        Some(x) => {
            let (a, b) = (x / SPAN, x * SPAN);
            (a.min(b), a.max(b))
        }
        None if matches!(min, Bound::None) || bound_value(min) < 0.0 => (-ten, ten),
        None => (0.0, ten),
    };
    let inside = |x: f64, bound: Bound, below: bool| -> f64 {
        let (limit, exclusive) = match bound {
            Bound::None => return x,
            Bound::Inclusive(b) => (b, false),
            Bound::Exclusive(b) => (b, true),
        };
        let outside = if below { x < limit } else { x > limit };
        if outside || (exclusive && x == limit) {
            // Just inside an exclusive bound: a millionth of the span away.
            let nudge = if exclusive {
                1e-6 * (to - from).abs().max(limit.abs())
            } else {
                0.0
            };
            if below {
                limit + nudge
            } else {
                limit - nudge
            }
        } else {
            x
        }
    };
    (inside(from, min, true), inside(to, max, false))
}

fn bound_value(bound: Bound) -> f64 {
    match bound {
        Bound::None => f64::NEG_INFINITY,
        Bound::Inclusive(b) | Bound::Exclusive(b) => b,
    }
}

/// The spacing a range gets unless one is asked for: logarithmic where it
/// lies above zero and spans more than a decade, else linear.
pub fn auto_scale(from: f64, to: f64) -> Scale {
    let (lo, hi) = (from.min(to), from.max(to));
    if lo > 0.0 && hi > 10.0 * lo {
        Scale::Log
    } else {
        Scale::Linear
    }
}

/// The samples of a range, ascending, its ends exactly as given.
pub fn samples(from: f64, to: f64, scale: Scale) -> Result<Vec<f64>, RangeError> {
    let mut xs = spacing(from, to, explore::POINTS, scale)?;
    let n = xs.len() - 1;
    (xs[0], xs[n]) = (from, to);
    if from > to {
        xs.reverse();
    }
    Ok(xs)
}

/// Where the result jumps across the target: no value there meets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jump {
    /// Where (SI), to the tolerance of the refinement.
    pub x: f64,
    /// The result just below and just above `x`.
    pub before: f64,
    pub after: f64,
}

/// What a search found, every list ascending in the input (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// The result at the samples where it exists: (input, result).
    pub points: Vec<(f64, f64)>,
    /// Where the result equals the target (for an inequality: where the
    /// intervals begin or end inside the range).
    pub roots: Vec<f64>,
    /// For at most / at least: the intervals where the requirement holds.
    pub intervals: Vec<(f64, f64)>,
    /// Where the result jumps across the target.
    pub jumps: Vec<Jump>,
    /// Between neighbouring samples that lie on either side of the target
    /// with points between them that give no result: no root is reported
    /// there.
    pub gaps: Vec<(f64, f64)>,
    /// The least and the greatest result over the samples: (input, result).
    pub least: Option<(f64, f64)>,
    pub greatest: Option<(f64, f64)>,
    /// Where the inputs stop computing, as the sweep reports it.
    pub limits: Vec<Limit>,
    /// How many times `compute` ran.
    pub evaluations: usize,
}

/// The side of the target a continuous result crosses at, or not.
enum Crossing {
    Root(f64),
    Jump(Jump),
    /// No result somewhere inside the bracket.
    Gap,
}

/// Searches the samples `xs` (SI, ascending, from [`samples`]) of
/// `goal.input` with the other inputs `values`.
pub fn search(calc: &Calculator, values: &Values, goal: &Goal, xs: &[f64]) -> Found {
    let mut values = values.clone().results_only();
    let mut evaluations = 0usize;
    let field = goal.input;
    let output = goal.output.id;
    // The result at x, NaN where it is absent; Err where nothing computes.
    let mut result = |x: f64| -> Result<f64, Message> {
        evaluations += 1;
        let value = validate_number(field, x)?;
        values.insert(field.id, value);
        let computed = (calc.compute)(&values).map_err(|e| e.message.clone())?;
        Ok(match computed.value(output) {
            Some(OutValue::Number(y)) if y.is_finite() => *y,
            _ => f64::NAN,
        })
    };
    let mut failures = Vec::with_capacity(xs.len());
    let mut ys = Vec::with_capacity(xs.len());
    for &x in xs {
        match result(x) {
            Ok(y) => {
                failures.push(None);
                ys.push(y);
            }
            Err(message) => {
                failures.push(Some(message));
                ys.push(f64::NAN);
            }
        }
    }
    let target = goal.target;
    let requirement = goal.requirement;
    let mut g = |x: f64| result(x).map_or(f64::NAN, |y| y - target);

    let valid: Vec<usize> = (0..xs.len()).filter(|&i| ys[i].is_finite()).collect();
    let mut found = Found {
        points: valid.iter().map(|&i| (xs[i], ys[i])).collect(),
        roots: Vec::new(),
        intervals: Vec::new(),
        jumps: Vec::new(),
        gaps: Vec::new(),
        least: None,
        greatest: None,
        limits: limits(xs, &failures),
        evaluations: 0,
    };
    for &(x, y) in &found.points {
        if found.least.is_none_or(|(_, low)| y < low) {
            found.least = Some((x, y));
        }
        if found.greatest.is_none_or(|(_, high)| y > high) {
            found.greatest = Some((x, y));
        }
    }
    let inequality = requirement != Requirement::Equals;
    let holds = |y: f64| !requirement.beyond(y - target);
    // The start of the interval being walked through (inequalities).
    let mut start = valid
        .first()
        .map(|&i| xs[i])
        .filter(|_| holds(ys[valid[0]]));
    for pair in valid.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let (xa, xb) = (xs[a], xs[b]);
        let (ga, gb) = (ys[a] - target, ys[b] - target);
        let adjacent = b == a + 1;
        if requirement.beyond(ga) == requirement.beyond(gb) {
            // No change of side; a gap still breaks an interval.
            if inequality && !adjacent && holds(ys[a]) {
                found.intervals.push((start.unwrap_or(xa), xa));
                start = Some(xb);
            }
            continue;
        }
        let crossing = if adjacent {
            refine(&mut g, xa, xb, ga, gb)
        } else {
            Crossing::Gap
        };
        // Where the side changes: the root or the jump, or for a gap the
        // last sample on the side that holds.
        let at = match crossing {
            Crossing::Root(x) => {
                found.roots.push(x);
                Some(x)
            }
            Crossing::Jump(jump) => {
                found.jumps.push(Jump {
                    before: jump.before + target,
                    after: jump.after + target,
                    ..jump
                });
                Some(jump.x)
            }
            Crossing::Gap => {
                found.gaps.push((xa, xb));
                None
            }
        };
        if inequality {
            if holds(ys[a]) {
                found
                    .intervals
                    .push((start.unwrap_or(xa), at.unwrap_or(xa)));
                start = None;
            } else {
                start = Some(at.unwrap_or(xb));
            }
        }
    }
    if let (true, Some(from), Some(&last)) = (inequality, start, valid.last()) {
        found.intervals.push((from, xs[last]));
    }
    found.evaluations = evaluations;
    found
}

/// Refines the change of side of `g` between `a` and `b` (where it is `ga`
/// and `gb`): a root where `g` is continuous there, else the jump (with
/// `g`, not the result, either side of it).
fn refine(g: &mut impl FnMut(f64) -> f64, a: f64, b: f64, ga: f64, gb: f64) -> Crossing {
    let xtol = RTOL * a.abs().max(b.abs());
    let Ok(x) = brent(&mut *g, a, b, xtol, 200) else {
        return Crossing::Gap;
    };
    // Either side of the refined point, a little beyond the tolerance.
    let h = 2.0 * xtol + 8.0 * f64::EPSILON * x.abs();
    let (left, right) = ((x - h).max(a), (x + h).min(b));
    let (gl, gr) = (g(left), g(right));
    if !(gl.is_finite() && gr.is_finite()) {
        return Crossing::Gap;
    }
    if (gr - gl).abs() > JUMP * (gb - ga).abs() {
        // Measured from the target: the caller adds it back.
        Crossing::Jump(Jump {
            x,
            before: gl,
            after: gr,
        })
    } else {
        Crossing::Root(x)
    }
}

impl Found {
    /// Did the search find what it was asked for (a value for equals, an
    /// interval for an inequality)?
    pub fn any(&self, requirement: Requirement) -> bool {
        match requirement {
            Requirement::Equals => !self.roots.is_empty(),
            Requirement::AtMost | Requirement::AtLeast => !self.intervals.is_empty(),
        }
    }

    /// Why nothing was found, where nothing was: the least and greatest
    /// result over the range and where they are, with the input shown in
    /// the unit with symbol `input_unit` and the result in `output_unit`;
    /// or why no point of the range computes.
    pub fn nothing_found(
        &self,
        goal: &Goal,
        input_unit: &str,
        output_unit: &str,
    ) -> Option<Message> {
        if self.any(goal.requirement) {
            return None;
        }
        let (Some((x_low, low)), Some((x_high, high))) = (self.least, self.greatest) else {
            let reason = self.limits.iter().find_map(|limit| match limit {
                Limit::Everywhere { message } => Some(message.clone()),
                _ => None,
            });
            return Some(match reason {
                Some(reason) => message!(key::GOAL_NOWHERE, MessageArg::sentence(reason)),
                None => message!(key::GOAL_NO_RESULT, goal.output.symbol),
            });
        };
        let input_quantity = goal.input.quantity().unwrap_or(Quantity::Dimensionless);
        let output_quantity = quantity_of(goal.output);
        let x = |v: f64| measure(v, input_quantity, input_unit);
        let y = |v: f64| measure(v, output_quantity, output_unit);
        Some(message!(
            key::GOAL_NONE,
            goal.input.symbol,
            goal.output.symbol,
            goal.requirement.sign(),
            y(goal.target),
            y(low),
            x(x_low),
            y(high),
            x(x_high)
        ))
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        GOAL_ERROR_INPUT_KIND = "goal.error.input_kind",
        GOAL_ERROR_INPUT_UNKNOWN = "goal.error.input_unknown",
        GOAL_ERROR_NO_TARGET = "goal.error.no_target",
        GOAL_ERROR_OUTPUT_KIND = "goal.error.output_kind",
        GOAL_ERROR_OUTPUT_UNKNOWN = "goal.error.output_unknown",
        GOAL_ERROR_TARGET = "goal.error.target",
        GOAL_NO_RESULT = "goal.no_result",
        GOAL_NONE = "goal.none",
        GOAL_NOWHERE = "goal.nowhere",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requirement_words_round_trip() {
        for r in [
            Requirement::Equals,
            Requirement::AtMost,
            Requirement::AtLeast,
        ] {
            assert_eq!(Requirement::from_word(r.word()), Some(r));
        }
        assert_eq!(Requirement::from_word("lt"), None);
    }

    #[test]
    fn auto_scale_is_logarithmic_beyond_a_decade() {
        assert_eq!(auto_scale(1.0, 100.0), Scale::Log);
        assert_eq!(auto_scale(100.0, 1.0), Scale::Log);
        assert_eq!(auto_scale(1.0, 10.0), Scale::Linear);
        assert_eq!(auto_scale(-1.0, 100.0), Scale::Linear);
        assert_eq!(auto_scale(0.0, 100.0), Scale::Linear);
    }
}
