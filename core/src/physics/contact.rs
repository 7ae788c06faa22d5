//! Sec. 5.9: a ball hits a brittle beam supported at both ends, at mid-span.
//! The impact energy is taken up quasi-statically by bending of the beam and
//! by Hertz contact deformation (Eqs. (5.28)–(5.38)).
//!
//! y in (5.31) is the mutual approach of the two bodies (errata C4); the
//! tensile stress (5.33) at the edge of the contact uses the Poisson ratio
//! of the beam, the body being damaged (decision D8).

use super::{finite, in_range, non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use crate::numerics::roots::{brent, RootError};
use std::f64::consts::PI;
use thiserror::Error;

/// Why a ball-on-beam calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ContactError {
    Param(#[from] ParamError),
    NotRepresentable,
    NoCompliance,
    Root(RootError),
}

impl Fault for ContactError {
    fn input(&self) -> Option<&'static str> {
        match self {
            ContactError::Param(p) => Some(p.input()),
            ContactError::NoCompliance => Some("C_cont"),
            ContactError::Root(_) | ContactError::NotRepresentable => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            ContactError::Param(p) => p.message(),
            ContactError::NotRepresentable => Message::key(crate::physics::key::NOT_REPRESENTABLE),
            ContactError::NoCompliance => Message::key(key::NO_COMPLIANCE),
            ContactError::Root(e) => message!(key::ROOT, e.message()),
        }
    }
}

display_as_message!(ContactError);

/// Bending compliance of a simply supported beam under a central force,
/// C0 = l³/(48 E J), m/N (Eq. (5.28)).
pub fn bending_compliance(e: f64, j: f64, l: f64) -> f64 {
    l.powi(3) / (48.0 * e * j)
}

/// Equivalent radius 1/R_e = 1/R1 + 1/R2 (Eq. (5.32)); `None` is a plane.
pub fn equivalent_radius(r1: f64, r2: Option<f64>) -> f64 {
    match r2 {
        Some(r2) => 1.0 / (1.0 / r1 + 1.0 / r2),
        None => r1,
    }
}

/// Equivalent modulus 1/E_e = (1 − μ1²)/E1 + (1 − μ2²)/E2, Pa (Eq. (5.32)).
pub fn equivalent_modulus(e1: f64, mu1: f64, e2: f64, mu2: f64) -> f64 {
    1.0 / ((1.0 - mu1 * mu1) / e1 + (1.0 - mu2 * mu2) / e2)
}

/// Hertz contact compliance C_cont = (9/(16 R_e E_e²))^(1/3), so that the
/// mutual approach is y = C_cont F^(2/3), m/N^(2/3) (Eq. (5.31)).
pub fn contact_compliance(r_e: f64, e_e: f64) -> f64 {
    (9.0 / (16.0 * r_e * e_e * e_e)).cbrt()
}

/// Strain energy of bending plus contact at the force F,
/// E_pot = ½ C0 F² + (2/5) C_cont F^(5/3), J (Eq. (5.36)).
pub fn stored_energy(c0: f64, c_cont: f64, f: f64) -> f64 {
    0.5 * c0 * f * f + 0.4 * c_cont * f.powf(5.0 / 3.0)
}

/// The peak force F at which all the impact energy is stored,
/// E_imp = ½ C0 F² + (2/5) C_cont F^(5/3) (Eqs. (5.36), (5.38)).
///
/// The right side grows monotonically from 0, so the root is unique. It is
/// bracketed by the smaller of the two one-term solutions, sqrt(2E/C0) and
/// (5E/(2 C_cont))^(3/5), and found by Brent's method on F/F_hi ∈ [0, 1] (so
/// that the tolerance is relative). Either compliance may be zero, not both.
pub fn peak_force(e_imp: f64, c0: f64, c_cont: f64) -> Result<f64, ContactError> {
    let e_imp = positive("E_imp", e_imp)?;
    let c0 = non_negative("C0", c0)?;
    let c_cont = non_negative("C_cont", c_cont)?;
    let bend_only = (c0 > 0.0).then(|| (2.0 * e_imp / c0).sqrt());
    let cont_only = (c_cont > 0.0).then(|| (2.5 * e_imp / c_cont).powf(0.6));
    let f_hi = match (bend_only, cont_only) {
        (Some(a), Some(b)) => a.min(b),
        (Some(a), None) | (None, Some(a)) => return finite("E_imp", a).map_err(Into::into),
        (None, None) => return Err(ContactError::NoCompliance),
    };
    let f_hi = finite("E_imp", f_hi)?;
    let excess = |x: f64| stored_energy(c0, c_cont, x * f_hi) / e_imp - 1.0;
    // When one term dwarfs the other, f_hi is the root to rounding and the
    // excess there may come out a hair below zero.
    if excess(1.0) <= 0.0 {
        return Ok(f_hi);
    }
    let x = brent(excess, 0.0, 1.0, 0.0, 200).map_err(ContactError::Root)?;
    Ok(x * f_hi)
}

/// Hertz contact of a sphere on the beam at the force F (Eqs. (5.33)–(5.34)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzContact {
    /// Radius of the contact circle a = (3 F R_e/(4 E_e))^(1/3), m.
    pub a: f64,
    /// Largest pressure p0 = 3F/(2πa²) = (1/π)(6 F E_e²/R_e²)^(1/3), Pa (5.34).
    pub p0: f64,
    /// Tensile stress at the edge of the contact ((1 − 2μ)/3) p0, Pa (5.33).
    pub sigma_cont: f64,
}

/// The contact at force F ≥ 0 with equivalent radius R_e and modulus E_e,
/// μ the Poisson ratio of the body being damaged (decision D8).
pub fn hertz(f: f64, r_e: f64, e_e: f64, mu: f64) -> HertzContact {
    let a = (0.75 * f * r_e / e_e).cbrt();
    let p0 = (6.0 * f * e_e * e_e / (r_e * r_e)).cbrt() / PI;
    HertzContact {
        a,
        p0,
        sigma_cont: (1.0 - 2.0 * mu) / 3.0 * p0,
    }
}

/// The ball and the beam of Fig. 5.15, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallBeam {
    /// Ball mass, kg.
    pub m: f64,
    /// Impact velocity, m/s.
    pub v0: f64,
    /// Radius of curvature of the ball at the contact, m.
    pub r_ball: f64,
    pub e_ball: f64,
    pub mu_ball: f64,
    pub e_beam: f64,
    pub mu_beam: f64,
    /// Beam width, thickness (in the direction of the impact) and span, m.
    pub b: f64,
    pub t: f64,
    pub l: f64,
    /// Whether the beam bends during the impact (quasi-statically) or only
    /// the contact takes the energy (a tiny, fast particle, Example 2).
    pub bending: bool,
    /// Acceleration of gravity for the ball's weight, the static load it is
    /// compared with, m/s².
    pub g: f64,
}

/// Everything Sec. 5.9 computes for one impact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallBeamImpact {
    pub e_imp: f64,
    /// Bending compliance used in the balance (0 when bending is neglected), m/N.
    pub c0: f64,
    /// Bending compliance of the beam (5.28), whether used or not, m/N.
    pub c0_beam: f64,
    pub c_cont: f64,
    pub r_e: f64,
    pub e_e: f64,
    /// Section modulus b t²/6, m³.
    pub z: f64,
    /// Peak force, N.
    pub f: f64,
    /// Bending stress F l/(4Z) at mid-span, opposite the impact, Pa (5.29).
    pub sigma_bend: f64,
    pub contact: HertzContact,
    pub u_bend: f64,
    pub u_cont: f64,
    pub y_bend: f64,
    pub y_cont: f64,
    /// The ball's weight m g resting on the beam, N.
    pub f_static: f64,
    pub sigma_bend_static: f64,
    pub sigma_cont_static: f64,
}

/// The quasi-static impact of Sec. 5.9: E_imp = ½ m v0² (5.37) is stored as
/// bending (5.30) and contact (5.35) energy, Eq. (5.38).
pub fn ball_on_beam(p: &BallBeam) -> Result<BallBeamImpact, ContactError> {
    let m = positive("m", p.m)?;
    let v0 = positive("v0", p.v0)?;
    let r_ball = positive("R_ball", p.r_ball)?;
    let e_ball = positive("E_ball", p.e_ball)?;
    let mu_ball = in_range("mu_ball", p.mu_ball, 0.0, 0.5)?;
    let e_beam = positive("E_beam", p.e_beam)?;
    let mu_beam = in_range("mu_beam", p.mu_beam, 0.0, 0.5)?;
    let b = positive("b", p.b)?;
    let t = positive("t", p.t)?;
    let l = positive("l", p.l)?;
    let j = b * t.powi(3) / 12.0;
    let z = b * t * t / 6.0;
    let c0_beam = bending_compliance(e_beam, j, l);
    let c0 = if p.bending { c0_beam } else { 0.0 };
    let r_e = equivalent_radius(r_ball, None);
    let e_e = equivalent_modulus(e_beam, mu_beam, e_ball, mu_ball);
    let c_cont = contact_compliance(r_e, e_e);
    let e_imp = 0.5 * m * v0 * v0;
    let f = peak_force(e_imp, c0, c_cont)?;
    let f_static = m * positive("g", p.g)?;
    let r = BallBeamImpact {
        e_imp,
        c0,
        c0_beam,
        c_cont,
        r_e,
        e_e,
        z,
        f,
        sigma_bend: f * l / (4.0 * z),
        contact: hertz(f, r_e, e_e, mu_beam),
        u_bend: 0.5 * c0 * f * f,
        u_cont: 0.4 * c_cont * f.powf(5.0 / 3.0),
        y_bend: c0 * f,
        y_cont: c_cont * f.powf(2.0 / 3.0),
        f_static,
        sigma_bend_static: f_static * l / (4.0 * z),
        sigma_cont_static: hertz(f_static, r_e, e_e, mu_beam).sigma_cont,
    };
    let all = [
        r.e_imp,
        r.c0,
        r.c0_beam,
        r.c_cont,
        r.r_e,
        r.e_e,
        r.z,
        r.f,
        r.sigma_bend,
        r.contact.a,
        r.contact.p0,
        r.contact.sigma_cont,
        r.u_bend,
        r.u_cont,
        r.y_bend,
        r.y_cont,
        r.f_static,
        r.sigma_bend_static,
        r.sigma_cont_static,
        r.f / r.f_static,
    ];
    if !all.iter().all(|v| v.is_finite()) || r.f <= 0.0 {
        return Err(ContactError::NotRepresentable);
    }
    Ok(r)
}

/// The largest force and impact energy the beam survives with strength
/// σ_p: the force at which the larger of the bending stress (∝ F) and the
/// contact stress (∝ F^(1/3)) reaches σ_p, and E_pot at that force (the
/// inverse use of (5.36) named in Sec. 5.9). A contact stress factor
/// 1 − 2μ = 0 never cracks the surface.
pub fn allowable(r: &BallBeamImpact, sigma_p: f64) -> Result<(f64, f64), ParamError> {
    let sigma_p = positive("sigma_p", sigma_p)?;
    let by_bending = sigma_p / r.sigma_bend * r.f;
    let by_contact = if r.contact.sigma_cont > 0.0 {
        (sigma_p / r.contact.sigma_cont).powi(3) * r.f
    } else {
        f64::INFINITY
    };
    let f = by_bending.min(by_contact);
    let f = finite("sigma_p", f)?;
    Ok((f, finite("sigma_p", stored_energy(r.c0, r.c_cont, f))?))
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NO_COMPLIANCE = "error.contact.no_compliance",
        ROOT = "error.contact.root",
    }
}
