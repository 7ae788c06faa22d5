//! Sec. 5.6: Euler buckling of a straight bar under an axial force
//! (Eqs. (5.15)–(5.19)), with the end factors of errata A7.

use super::{finite, non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, Message};
use crate::numerics::roots::brent;
use std::f64::consts::PI;
use thiserror::Error;

/// Why a buckling calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BucklingError {
    Param(#[from] ParamError),
}

impl Fault for BucklingError {
    fn input(&self) -> Option<&'static str> {
        match self {
            BucklingError::Param(p) => Some(p.input()),
        }
    }

    fn message(&self) -> Message {
        match self {
            BucklingError::Param(p) => p.message(),
        }
    }
}

display_as_message!(BucklingError);

/// How the ends of the bar are held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ends {
    PinnedPinned,
    ClampedClamped,
    /// A cantilever: one end clamped, the other free.
    ClampedFree,
    ClampedPinned,
}

/// The first positive root of tan x = x (in (π, 3π/2)), the buckling
/// condition of a clamped–pinned bar, βl = 4.4934…
pub fn clamped_pinned_root() -> f64 {
    // sin x − x cos x has the roots of tan x = x and no poles.
    brent(|x| x.sin() - x * x.cos(), PI + 1e-9, 1.5 * PI, 0.0, 200)
        .expect("sin x − x cos x changes sign on (π, 3π/2)")
}

impl Ends {
    /// The effective-length factor K, l0 = K l: 1, 0.5, 2, and π/4.4934 =
    /// 0.6992 for clamped–pinned (not the rounded 0.7). The book's (6.13)
    /// "c = 4 if both ends are clamped" belongs to the cantilever (errata A7).
    pub fn factor(self) -> f64 {
        match self {
            Ends::PinnedPinned => 1.0,
            Ends::ClampedClamped => 0.5,
            Ends::ClampedFree => 2.0,
            Ends::ClampedPinned => PI / clamped_pinned_root(),
        }
    }
}

/// The critical state of a bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Buckling {
    /// Effective-length factor K.
    pub k: f64,
    /// Effective length l0 = K l, m.
    pub l0: f64,
    /// Critical force π² E J/l0², N (5.18).
    pub f_cr: f64,
    /// Critical stress F_cr/S = π² E/λ², Pa (5.19).
    pub sigma_cr: f64,
    /// Radius of gyration i = sqrt(J/S), m.
    pub i: f64,
    /// Slenderness λ = l0/i.
    pub slenderness: f64,
}

/// Euler buckling of a bar of modulus E (Pa), second moment J (m⁴), area S
/// (m²) and length l (m) with the given ends (5.18)–(5.19).
pub fn euler(e: f64, j: f64, s: f64, l: f64, ends: Ends) -> Result<Buckling, BucklingError> {
    let e = positive("E", e)?;
    let j = positive("J", j)?;
    let s = positive("S", s)?;
    let l = positive("l", l)?;
    let k = ends.factor();
    let l0 = k * l;
    let i = (j / s).sqrt();
    let f_cr = PI * PI * e * j / (l0 * l0);
    let b = Buckling {
        k,
        l0,
        f_cr: finite("E", f_cr)?,
        sigma_cr: finite("E", f_cr / s)?,
        i: finite("J", i)?,
        slenderness: finite("l", l0 / i)?,
    };
    positive("E", b.f_cr)?;
    Ok(b)
}

/// The slenderness below which the Euler stress would exceed the yield
/// stress, λ_lim = π sqrt(E/σ_Y): Euler holds only for λ > λ_lim.
pub fn limit_slenderness(e: f64, sigma_y: f64) -> f64 {
    PI * (e / sigma_y).sqrt()
}

impl Ends {
    /// The largest bending moment of the buckled shape over F times its
    /// largest deflection, M_max/(F w_max) = max|w''|/(β² max|w|) with
    /// β² = F/(E J). Pinned–pinned (a half sine) and the cantilever (a
    /// quarter cosine) take their moment F·w_max where the deflection is
    /// largest, as (5.16) assumes; clamped–clamped, w = (d/2)(1 − cos 2πx/l),
    /// has half of it, at the ends and in the middle; clamped–pinned,
    /// w ∝ βl(1 − cos βx) − βx + sin βx, has √(1 + (βl)²)/(2π) = 0.7326.
    pub fn moment_factor(self) -> f64 {
        match self {
            Ends::PinnedPinned | Ends::ClampedFree => 1.0,
            Ends::ClampedClamped => 0.5,
            Ends::ClampedPinned => {
                let beta_l = clamped_pinned_root();
                (1.0 + beta_l * beta_l).sqrt() / (2.0 * PI)
            }
        }
    }
}

/// Largest stress in a bar with these ends, buckled to the largest lateral
/// deflection d under the force F: the uniform compression F/S (5.15) plus
/// the bending c F d/Z, Pa, with c = [`Ends::moment_factor`] (1 for the
/// pinned bar of (5.16); for a round pinned bar of diameter D this is
/// σ_tl (1 + 8 d/D) (5.17)).
pub fn deflected_stress(f: f64, s: f64, z: f64, d: f64, ends: Ends) -> Result<f64, ParamError> {
    let d = non_negative("d", d)?;
    let z = positive("Z", z)?;
    finite("d", f / s + ends.moment_factor() * f * d / z)
}
