//! Similarity numbers (Sec. 8.6) and the scale factors of a model test
//! (Sec. 8.2, 8.4, Eq. 8.10).

use thiserror::Error;

use super::{positive, Fault, ParamError};
use crate::message::{display_as_message, Message};

/// Errors of this module.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimilarityError {
    Param(#[from] ParamError),
    OutOfRange,
}

impl Fault for SimilarityError {
    fn input(&self) -> Option<&'static str> {
        match self {
            SimilarityError::Param(e) => Some(e.input()),
            SimilarityError::OutOfRange => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            SimilarityError::Param(e) => e.message(),
            SimilarityError::OutOfRange => Message::key(crate::physics::key::OUT_OF_RANGE),
        }
    }
}

display_as_message!(SimilarityError);

/// The similarity numbers of Sec. 8.6.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Number {
    Reynolds,
    Froude,
    Euler,
    Galilei,
    Nusselt,
    Peclet,
    Prandtl,
    Stokes,
    Fourier,
}

/// The quantities a similarity number is made of (SI); only those the
/// chosen number needs are read.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Quantities {
    /// Characteristic velocity u [m/s].
    pub u: f64,
    /// Characteristic dimension d [m].
    pub d: f64,
    /// Kinematic viscosity ν [m²/s].
    pub nu: f64,
    /// Acceleration of gravity g [m/s²].
    pub g: f64,
    /// Pressure difference Δp [Pa].
    pub dp: f64,
    /// Density ρ [kg/m³].
    pub rho: f64,
    /// Heat-transfer coefficient α [W/(m²·K)].
    pub alpha: f64,
    /// Thermal conductivity λ [W/(m·K)].
    pub lambda: f64,
    /// Thermal diffusivity a [m²/s].
    pub a: f64,
    /// Time τ [s].
    pub tau: f64,
    /// Relaxation time t [s].
    pub t: f64,
}

/// The value of `number` (Sec. 8.6): Re = u·d/ν, Fr = u²/(g·d),
/// Eu = Δp/(ρ·u²), Ga = g·d³/ν², Nu = α·d/λ, Pe = u·d/a, Pr = ν/a,
/// Stk = u·t/d, Fo = a·τ/d².
pub fn value(number: Number, q: &Quantities) -> Result<f64, SimilarityError> {
    use Number::*;
    let p = positive;
    let value = match number {
        Reynolds => p("u", q.u)? * p("d", q.d)? / p("nu", q.nu)?,
        Froude => p("u", q.u)?.powi(2) / (p("g", q.g)? * p("d", q.d)?),
        Euler => super::finite("dp", q.dp)? / (p("rho", q.rho)? * p("u", q.u)?.powi(2)),
        Galilei => p("g", q.g)? * p("d", q.d)?.powi(3) / p("nu", q.nu)?.powi(2),
        Nusselt => p("alpha", q.alpha)? * p("d", q.d)? / p("lambda", q.lambda)?,
        Peclet => p("u", q.u)? * p("d", q.d)? / p("a", q.a)?,
        Prandtl => p("nu", q.nu)? / p("a", q.a)?,
        Stokes => p("u", q.u)? * p("t", q.t)? / p("d", q.d)?,
        Fourier => p("a", q.a)? * p("tau", q.tau)? / p("d", q.d)?.powi(2),
    };
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SimilarityError::OutOfRange)
    }
}

/// The usual regime a value points to, as a short id (texts
/// `similarity.val.<id>`); `None` where the number has no customary
/// thresholds.
pub fn regime(number: Number, value: f64) -> Option<&'static str> {
    use Number::*;
    Some(match number {
        // Pipe flow: laminar below about 2300, fully turbulent above about 4000.
        Reynolds if value < 2300.0 => "laminar",
        Reynolds if value <= 4000.0 => "transitional",
        Reynolds => "turbulent",
        // Open-channel flow, with the book's Fr = u²/(g·d): critical at 1.
        Froude if value < 1.0 => "subcritical",
        Froude if value == 1.0 => "critical",
        Froude => "supercritical",
        Peclet if value < 1.0 => "diffusion",
        Peclet => "advection",
        Prandtl if value < 0.1 => "liquid_metal",
        Prandtl if value < 2.0 => "gas",
        Prandtl if value < 50.0 => "water_like",
        Prandtl => "oil_like",
        Stokes if value < 1.0 => "follows_flow",
        Stokes => "ballistic",
        Fourier if value < 0.2 => "penetrating",
        Fourier => "through",
        Nusselt if value <= 1.0 => "conduction",
        Nusselt => "convection",
        Euler | Galilei => return None,
    })
}

/// What is kept equal between model and prototype (Sec. 8.2, 8.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    /// Same strain rate v/L, Eq. (8.10).
    StrainRate,
    /// Same Froude number u²/(g·L) under the same gravity.
    Froude,
    /// Same Reynolds number u·L/ν in the same fluid.
    Reynolds,
    /// Geometric similarity at the same velocity (replica scaling).
    Geometric,
}

/// Model-to-prototype ratios for the same material (same density and
/// properties) and the same gravity; forces are inertial forces ρ·L²·v²,
/// energies kinetic energies ρ·L³·v².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    pub length: f64,
    pub velocity: f64,
    pub time: f64,
    pub acceleration: f64,
    pub force: f64,
    pub energy: f64,
}

/// The scale factors for model length `l_m` and prototype length `l_p` [m].
pub fn scale(l_p: f64, l_m: f64, law: Law) -> Result<Scale, SimilarityError> {
    let length = positive("L_m", l_m)? / positive("L_p", l_p)?;
    let velocity = match law {
        Law::StrainRate => length,
        Law::Froude => length.sqrt(),
        Law::Reynolds => 1.0 / length,
        Law::Geometric => 1.0,
    };
    let time = length / velocity;
    let scale = Scale {
        length,
        velocity,
        time,
        acceleration: velocity / time,
        force: length.powi(2) * velocity.powi(2),
        energy: length.powi(3) * velocity.powi(2),
    };
    let factors = [
        scale.length,
        scale.velocity,
        scale.time,
        scale.acceleration,
        scale.force,
        scale.energy,
    ];
    if factors.iter().all(|k| k.is_finite() && *k > 0.0) {
        Ok(scale)
    } else {
        Err(SimilarityError::OutOfRange)
    }
}
