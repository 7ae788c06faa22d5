//! Sec. 6.8: hydraulic shock absorber of constant deceleration, Eqs.
//! (6.26)–(6.36). The piston (area S_p) presses oil through an orifice whose
//! area S(x) the piston closes as it moves; with the turbulent loss
//! p = ξ ρ v_k²/2 and v_k = v S_p/S (Eqs. (6.26)–(6.28)) the braking force on
//! the body is
//!
//!   F = p S_p = ξ ρ S_p³ v² / (2 S²).
//!
//! Sign convention (errata B5): a_b, F_b and p are positive magnitudes, so
//! (6.31) reads m a_b = p S_p (the book prints −p S_p).
//!
//! Off design (decision D6): with the profile S = S0 √(1 − x/x_b) a body of
//! mass m′ obeys m′ v dv/dx = −m v²/(2 x_b (1 − x/x_b)), whose solution is
//! v = v0′ (1 − x/x_b)^k with k = m/(2m′).

use super::{positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use thiserror::Error;

/// Why a damper calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DamperError {
    Param(#[from] ParamError),
    PositionOutsideStroke { value: f64 },
}

impl Fault for DamperError {
    fn input(&self) -> Option<&'static str> {
        match self {
            DamperError::Param(p) => Some(p.input()),
            DamperError::PositionOutsideStroke { .. } => Some("x_rel"),
        }
    }

    fn message(&self) -> Message {
        match self {
            DamperError::Param(p) => p.message(),
            DamperError::PositionOutsideStroke { value } => {
                message!(key::DAMPER_POSITION_OUTSIDE_STROKE, *value)
            }
        }
    }
}

display_as_message!(DamperError);

/// A damper designed for mass m and impact velocity v0 over the stroke x_b:
/// loss factor ξ, oil density ρ [kg/m³], piston area S_p [m²].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Damper {
    pub xi: f64,
    pub rho: f64,
    pub s_p: f64,
    pub m: f64,
    pub x_b: f64,
    pub v0: f64,
}

/// The design values. Public ids in brackets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Design {
    /// Constant deceleration v0²/(2 x_b), m/s² [`a_b`], Eq. (6.34).
    pub a_b: f64,
    /// Braking force m a_b, N [`F_b`], Eq. (6.31) with B5.
    pub f_b: f64,
    /// Oil pressure F_b/S_p, Pa [`p`].
    pub p: f64,
    /// Orifice area at the start, √(ξ ρ S_p³ x_b/m), m² [`S0`], Eq. (6.33).
    pub s0: f64,
    /// Stopping time v0/a_b = 2 x_b/v0, s [`t_b`].
    pub t_b: f64,
    /// Dissipated energy ½ m v0², J [`W`], Eq. (6.35).
    pub w: f64,
}

/// A real body (mass m′, velocity v0′) in the designed damper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OffDesign {
    pub m_real: f64,
    pub v0_real: f64,
    /// k = m/(2 m′) in v = v0′ (1 − x/x_b)^k [`velocity_exponent`].
    pub exponent: f64,
    /// Force at the first instant, m v0′²/(2 x_b), N [`F_initial_real`].
    pub f_initial: f64,
    /// Time to reach x_b, s [`t_b_real`]; none when the body never gets
    /// there (m′ ≤ m/2: the velocity falls too fast, the time diverges).
    pub t_b: Option<f64>,
}

impl Damper {
    pub fn new(
        xi: f64,
        rho: f64,
        s_p: f64,
        m: f64,
        x_b: f64,
        v0: f64,
    ) -> Result<Self, DamperError> {
        Ok(Damper {
            xi: positive("xi", xi)?,
            rho: positive("rho", rho)?,
            s_p: positive("S_p", s_p)?,
            m: positive("m", m)?,
            x_b: positive("x_b", x_b)?,
            v0: positive("v0", v0)?,
        })
    }

    pub fn design(&self) -> Design {
        let a_b = self.v0 * self.v0 / (2.0 * self.x_b);
        let f_b = self.m * a_b;
        Design {
            a_b,
            f_b,
            p: f_b / self.s_p,
            s0: self.s0(),
            t_b: 2.0 * self.x_b / self.v0,
            w: 0.5 * self.m * self.v0 * self.v0,
        }
    }

    /// Eq. (6.33).
    pub fn s0(&self) -> f64 {
        (self.xi * self.rho * self.s_p.powi(3) * self.x_b / self.m).sqrt()
    }

    /// The orifice area at x, S0 √(1 − x/x_b), Eq. (6.32); zero beyond x_b.
    pub fn orifice(&self, x: f64) -> f64 {
        self.s0() * (1.0 - x / self.x_b).max(0.0).sqrt()
    }

    /// The velocity of the oil in the orifice, v_k = v S_p/S (6.27), of the
    /// designed body: v and S both fall as √(1 − x/x_b), so v_k = v0 S_p/S0
    /// all along the stroke, and (6.26) gives the constant pressure
    /// p = ξ ρ v_k²/2.
    pub fn orifice_velocity(&self) -> f64 {
        self.v0 * self.s_p / self.s0()
    }

    /// The force the oil exerts on a piston moving at v where the orifice is S,
    /// Eqs. (6.26)–(6.28) and (6.31).
    pub fn force(&self, v: f64, s: f64) -> f64 {
        self.xi * self.rho * self.s_p.powi(3) * v * v / (2.0 * s * s)
    }

    pub fn off_design(&self, m_real: f64, v0_real: f64) -> Result<OffDesign, DamperError> {
        let m_real = positive("m_real", m_real)?;
        let v0_real = positive("v0_real", v0_real)?;
        let exponent = self.m / (2.0 * m_real);
        Ok(OffDesign {
            m_real,
            v0_real,
            exponent,
            f_initial: self.m * v0_real * v0_real / (2.0 * self.x_b),
            t_b: (exponent < 1.0).then(|| self.x_b / (v0_real * (1.0 - exponent))),
        })
    }
}

impl OffDesign {
    /// Velocity at the relative position u = x/x_b (0 ≤ u ≤ 1).
    pub fn velocity(&self, u: f64) -> f64 {
        self.v0_real * (1.0 - u).max(0.0).powf(self.exponent)
    }

    /// The oil's velocity in the orifice at u, v_k = v S_p/S (6.27) with
    /// v = v0′ (1 − u)^k and S = S0 √(1 − u): (v0′ S_p/S0)(1 − u)^(k − 1/2),
    /// growing towards the end of the stroke when m′ > m.
    pub fn orifice_velocity(&self, damper: &Damper, u: f64) -> f64 {
        self.v0_real * damper.s_p / damper.s0() * (1.0 - u).powf(self.exponent - 0.5)
    }

    /// Braking force at u: m v²/(2 x_b (1 − u)) = F_initial (1 − u)^(2k − 1);
    /// unbounded towards u = 1 when m′ > m.
    pub fn force(&self, u: f64) -> f64 {
        self.f_initial * (1.0 - u).powf(2.0 * self.exponent - 1.0)
    }

    /// Time to reach u (< 1) from the first contact: ∫ dx/v.
    pub fn time_to(&self, x_b: f64, u: f64) -> f64 {
        let k = self.exponent;
        let scale = x_b / self.v0_real;
        if (k - 1.0).abs() < 1e-12 {
            -scale * (-u).ln_1p()
        } else {
            // (1 − (1−u)^(1−k))/(1−k), written to stay accurate for small u.
            -scale * ((1.0 - k) * (-u).ln_1p()).exp_m1() / (1.0 - k)
        }
    }

    /// Whether the braking force grows without bound towards the end of the
    /// stroke (m′ > m, decision D6).
    pub fn force_unbounded(&self) -> bool {
        self.exponent < 0.5
    }
}

/// The relative positions x/x_b of a list, each from the start of the stroke
/// up to (not including) its end, where the ideal force may be unbounded.
pub fn check_positions(x_rel: &[f64]) -> Result<(), DamperError> {
    match x_rel.iter().find(|u| !(**u >= 0.0 && **u < 1.0)) {
        Some(&value) => Err(DamperError::PositionOutsideStroke { value }),
        None => Ok(()),
    }
}

/// Mean power of the damper, energy per cycle over the cycle time, W, Eq. (6.36).
pub fn mean_power(energy_per_cycle: f64, cycle_time: f64) -> Result<f64, DamperError> {
    Ok(energy_per_cycle / positive("t_cycle", cycle_time)?)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        DAMPER_POSITION_OUTSIDE_STROKE = "error.damper.position_outside_stroke",
    }
}
