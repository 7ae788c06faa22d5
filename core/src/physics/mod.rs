//! Pure physics of the book, one module per topic. No web or UI types here:
//! every function takes and returns plain SI `f64` values and reports bad
//! parameters as typed errors that carry their values. An error's message
//! is data ([`Message`]: a key `error.*` of the language tables and its
//! arguments), which the UI writes out in the current language.

pub mod collision;
pub mod spring_impact;
pub mod springs;
pub mod stopping;
// Chapter 3
pub mod waves;

// Chapter 5
pub mod bending;
pub mod buckling;
pub mod contact;
pub mod fracture;
pub mod materials;

// Chapter 6
pub mod absorbers;
pub mod gas_cushion;
pub mod hydraulic_damper;
pub mod rings;

// Chapter 7
pub mod modes;
pub mod vibration;

// Chapter 8
pub mod dimensional;
pub mod similarity;

use thiserror::Error;

use crate::message::{display_as_message, message, Message};

/// A parameter that a physics function cannot work with.
///
/// `name` is the public input id of the parameter (`"m1"`, `"k"`, …), so the
/// UI can show the message next to the right field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParamError {
    NotFinite {
        name: &'static str,
    },
    NotPositive {
        name: &'static str,
        value: f64,
    },
    Negative {
        name: &'static str,
        value: f64,
    },
    OutOfRange {
        name: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
}

impl ParamError {
    /// The public input id at fault.
    pub fn input(&self) -> &'static str {
        match self {
            ParamError::NotFinite { name }
            | ParamError::NotPositive { name, .. }
            | ParamError::Negative { name, .. }
            | ParamError::OutOfRange { name, .. } => name,
        }
    }
}

/// Errors of every physics module implement this, so the UI can place the
/// message next to the input that caused it (or above the results if none)
/// and write it in the current language. Not a subtrait of `Error`: the
/// page reaches errors through `&dyn Fault`, whose table then carries
/// neither `Display` nor `Debug` (nor the float formatting they call).
pub trait Fault {
    /// The public input id that the error is about, if it is about one.
    fn input(&self) -> Option<&'static str>;

    /// What is wrong, as a key of the language tables and its arguments.
    fn message(&self) -> Message;
}

impl Fault for ParamError {
    fn input(&self) -> Option<&'static str> {
        Some(ParamError::input(self))
    }

    fn message(&self) -> Message {
        match *self {
            ParamError::NotFinite { name } => message!(key::PARAM_NOT_FINITE, name),
            ParamError::NotPositive { name, value } => {
                message!(key::PARAM_NOT_POSITIVE, name, value)
            }
            ParamError::Negative { name, value } => message!(key::PARAM_NEGATIVE, name, value),
            ParamError::OutOfRange {
                name,
                value,
                min,
                max,
            } => message!(key::PARAM_OUT_OF_RANGE, name, min, max, value),
        }
    }
}

display_as_message!(ParamError);

/// `value` if it is finite and > 0.
pub fn positive(name: &'static str, value: f64) -> Result<f64, ParamError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ParamError::NotPositive { name, value })
    }
}

/// `value` if it is finite and ≥ 0.
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, ParamError> {
    finite(name, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(ParamError::Negative { name, value })
    }
}

/// `value` if it is finite and within `[min, max]`.
pub fn in_range(name: &'static str, value: f64, min: f64, max: f64) -> Result<f64, ParamError> {
    finite(name, value)?;
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(ParamError::OutOfRange {
            name,
            value,
            min,
            max,
        })
    }
}

/// `value` if it is finite.
pub fn finite(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParamError::NotFinite { name })
    }
}

/// Whether `value` reaches `limit` (value ≥ limit > 0), counting as equal
/// what differs only by the rounding of floating point: a test elongation of
/// exactly 15 % computes as (46 − 40)/40 = 0.149999….
pub fn reaches(value: f64, limit: f64) -> bool {
    value >= limit * (1.0 - 1e-12)
}

/// Standard gravity used by the book, m/s².
pub const G_STANDARD: f64 = 9.81;

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOT_REPRESENTABLE = "error.not_representable",
        OUT_OF_RANGE = "error.out_of_range",
        PARAM_NEGATIVE = "error.param.negative",
        PARAM_NOT_FINITE = "error.param.not_finite",
        PARAM_NOT_POSITIVE = "error.param.not_positive",
        PARAM_OUT_OF_RANGE = "error.param.out_of_range",
    }
}
