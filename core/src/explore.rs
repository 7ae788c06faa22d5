//! Parametric sweeps, for every calculator alike: one numeric input runs
//! over a range while the others stay as they are, and chosen numeric
//! results are collected from the calculator's pure `compute`. No web types.

use crate::form::{validate, FieldState};
use crate::message::Message;
use crate::model::{Calculator, InputKind, OutValue, OutputKind, Values};

/// Points of a sweep (the issue asks for about 200).
pub const POINTS: usize = 200;

/// How the swept values are spaced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    Linear,
    Log,
}

impl Scale {
    /// The URL word (`lin`, `log`).
    pub fn word(self) -> &'static str {
        match self {
            Scale::Linear => "lin",
            Scale::Log => "log",
        }
    }

    pub fn from_word(word: &str) -> Option<Scale> {
        match word {
            "lin" => Some(Scale::Linear),
            "log" => Some(Scale::Log),
            _ => None,
        }
    }
}

/// Why a range cannot be swept.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RangeError {
    /// An end is not a finite number.
    NotFinite,
    /// Both ends are the same value.
    Empty,
    /// A logarithmic range must lie above zero.
    NotPositive,
}

impl RangeError {
    /// What is wrong with the range.
    pub fn message(self) -> Message {
        Message::key(match self {
            RangeError::NotFinite => key::SWEEP_ERROR_NOT_FINITE,
            RangeError::Empty => key::SWEEP_ERROR_EMPTY,
            RangeError::NotPositive => key::SWEEP_ERROR_LOG_POSITIVE,
        })
    }
}

/// `n` values from `from` to `to` (both included, in that order), evenly
/// spaced or evenly spaced in their logarithm.
pub fn spacing(from: f64, to: f64, n: usize, scale: Scale) -> Result<Vec<f64>, RangeError> {
    if !from.is_finite() || !to.is_finite() {
        return Err(RangeError::NotFinite);
    }
    if from == to {
        return Err(RangeError::Empty);
    }
    if scale == Scale::Log && (from <= 0.0 || to <= 0.0) {
        return Err(RangeError::NotPositive);
    }
    let n = n.max(2);
    let at = |i: usize| i as f64 / (n - 1) as f64;
    Ok(match scale {
        Scale::Linear => (0..n).map(|i| from + (to - from) * at(i)).collect(),
        Scale::Log => {
            let (a, b) = (from.ln(), to.ln());
            (0..n).map(|i| (a + (b - a) * at(i)).exp()).collect()
        }
    })
}

/// The inputs that can be swept: plain numbers.
pub fn sweepable_inputs(calc: &Calculator) -> impl Iterator<Item = &'static crate::model::Input> {
    calc.inputs
        .iter()
        .filter(|i| matches!(i.kind, InputKind::Number { .. }))
}

/// The results that can be plotted against an input: numbers and counts.
pub fn plottable_outputs(calc: &Calculator) -> impl Iterator<Item = &'static crate::model::Output> {
    calc.outputs
        .iter()
        .filter(|o| matches!(o.kind, OutputKind::Number { .. } | OutputKind::Count))
}

/// Where the inputs that compute stop being valid.
#[derive(Debug, Clone, PartialEq)]
pub enum Limit {
    /// No valid point below `x`.
    Below { x: f64, message: Message },
    /// No valid point above `x`.
    Above { x: f64, message: Message },
    /// No valid point strictly between `from` and `to`.
    Between {
        from: f64,
        to: f64,
        message: Message,
    },
    /// No point of the range computes.
    Everywhere { message: Message },
}

/// One result along the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub output: &'static str,
    /// (input, result) in SI, only where the result exists and is finite.
    pub points: Vec<(f64, f64)>,
}

/// A computed sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub input: &'static str,
    pub curves: Vec<Curve>,
    pub limits: Vec<Limit>,
}

/// Sweeps input `input` over `xs` (SI, in order) with the other inputs
/// `values`, collecting the results `outputs`. A point is left out where
/// the value breaks the field's bounds or `compute` fails (the message is
/// kept for the limits), and a result is left out where it is absent or
/// not finite. `None` if `input` is not a numeric input of `calc`.
pub fn sweep(
    calc: &Calculator,
    values: &Values,
    input: &str,
    xs: &[f64],
    outputs: &[&'static str],
) -> Option<Sweep> {
    let field = sweepable_inputs(calc).find(|i| i.id == input)?;
    let mut curves: Vec<Curve> = outputs
        .iter()
        .map(|o| Curve {
            output: o,
            points: Vec::new(),
        })
        .collect();
    // Per point: None if it computed, else the reason.
    let mut failures: Vec<Option<Message>> = Vec::with_capacity(xs.len());
    let mut values = values.clone();
    let unit = field.quantity().map(|q| q.si_unit().symbol).unwrap_or("");
    for &x in xs {
        let state = FieldState {
            text: crate::decimal::shortest_scientific(x),
            unit,
            massive: false,
        };
        let outcome = validate(field, &state).and_then(|value| {
            values.insert(field.id, value);
            (calc.compute)(&values).map_err(|e| e.message.clone())
        });
        match outcome {
            Ok(computed) => {
                failures.push(None);
                for curve in &mut curves {
                    let y = match computed.value(curve.output) {
                        Some(OutValue::Number(y)) => *y,
                        _ => continue,
                    };
                    if y.is_finite() {
                        curve.points.push((x, y));
                    }
                }
            }
            Err(message) => failures.push(Some(message)),
        }
    }
    Some(Sweep {
        input: field.id,
        curves,
        limits: limits(xs, &failures),
    })
}

/// The ends of the valid ranges: failing points before the first valid one,
/// after the last one, and failing runs in between.
fn limits(xs: &[f64], failures: &[Option<Message>]) -> Vec<Limit> {
    let valid: Vec<usize> = (0..xs.len()).filter(|&i| failures[i].is_none()).collect();
    let (Some(&first), Some(&last)) = (valid.first(), valid.last()) else {
        return failures
            .iter()
            .flatten()
            .next()
            .map(|message| {
                vec![Limit::Everywhere {
                    message: message.clone(),
                }]
            })
            .unwrap_or_default();
    };
    let increasing = xs.len() < 2 || xs[xs.len() - 1] > xs[0];
    let mut out = Vec::new();
    let (start, end) = (failures[..first].last(), failures.get(last + 1));
    let before = |x: f64, message: &Message| {
        if increasing {
            Limit::Below {
                x,
                message: message.clone(),
            }
        } else {
            Limit::Above {
                x,
                message: message.clone(),
            }
        }
    };
    let after = |x: f64, message: &Message| {
        if increasing {
            Limit::Above {
                x,
                message: message.clone(),
            }
        } else {
            Limit::Below {
                x,
                message: message.clone(),
            }
        }
    };
    if let Some(Some(message)) = start {
        out.push(before(xs[first], message));
    }
    for pair in valid.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if b > a + 1 {
            if let Some(message) = &failures[a + 1] {
                let (from, to) = if increasing {
                    (xs[a], xs[b])
                } else {
                    (xs[b], xs[a])
                };
                out.push(Limit::Between {
                    from,
                    to,
                    message: message.clone(),
                });
            }
        }
    }
    if let Some(Some(message)) = end {
        out.push(after(xs[last], message));
    }
    out
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        SWEEP_ERROR_EMPTY = "sweep.error.empty",
        SWEEP_ERROR_LOG_POSITIVE = "sweep.error.log_positive",
        SWEEP_ERROR_NOT_FINITE = "sweep.error.not_finite",
    }
}
