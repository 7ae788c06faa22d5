//! Sec. 2.7: a rigid body of mass m hits a massless linear spring of
//! stiffness k on a rigid base (F = k x, Eq. (2.26)). The time course is that
//! of Sec. 4.2, Eqs. (4.16)–(4.22).
//!
//! Coordinates: x is the compression of the spring (= displacement of the
//! body, positive in the direction of the impact), v = ẋ, a = ẍ; t = 0 at
//! first contact.

use super::{non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, Message};
use std::f64::consts::{FRAC_PI_2, PI};
use thiserror::Error;

/// Why a spring-impact calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpringImpactError {
    Param(#[from] ParamError),
    NotRepresentable,
}

impl Fault for SpringImpactError {
    fn input(&self) -> Option<&'static str> {
        match self {
            SpringImpactError::Param(p) => Some(p.input()),
            SpringImpactError::NotRepresentable => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            SpringImpactError::Param(p) => p.message(),
            SpringImpactError::NotRepresentable => {
                Message::key(crate::physics::key::NOT_REPRESENTABLE)
            }
        }
    }
}

display_as_message!(SpringImpactError);

/// Result of an impact on a spring. Public ids: `F_max` = `f_max`, `a_max`,
/// `x_b`, `t_b`, `omega`, `E_kin` = `e_kin`, `CFE` = `cfe`, `v_contact`,
/// `t_contact`, `book_x_b`, `book_f_max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringImpact {
    /// Largest spring force k x_b, N (Eq. (2.30) when horizontal).
    pub f_max: f64,
    /// Largest deceleration, m/s² (Eq. (2.32) when horizontal).
    pub a_max: f64,
    /// Largest compression (braking distance), m (Eq. (4.20) when horizontal).
    pub x_b: f64,
    /// Time from contact to the largest compression, s (Eq. (4.19) when horizontal).
    pub t_b: f64,
    /// ω = sqrt(k/m), rad/s.
    pub omega: f64,
    /// Kinetic energy at first contact ½ m v², J (Eq. (2.27)).
    pub e_kin: f64,
    /// Crush force efficiency, mean force over x_b divided by F_max: 0.5 for
    /// any linear spring, whose force grows linearly from 0 to F_max.
    pub cfe: f64,
    /// Speed at first contact, m/s: v0, or sqrt(v0² + 2 g h) when vertical.
    pub v_contact: f64,
    /// Duration of the contact: time from touching the spring to leaving it, s.
    pub t_contact: f64,
    /// Vertical only: x_b the book's way (REMARK of Sec. 2.7), from
    /// ½ m v0² + m g h = ½ k x², which neglects gravity during compression, m.
    pub book_x_b: Option<f64>,
    /// Vertical only: F_max the book's way, k · `book_x_b`, N.
    pub book_f_max: Option<f64>,
    /// Whether the body falls onto the spring under gravity.
    pub vertical: bool,
    /// Static compression m g/k (0 when horizontal), m.
    x_s: f64,
    /// Gravity along x (0 when horizontal), m/s².
    g: f64,
    /// Stiffness, N/m.
    k: f64,
}

/// Impact of a body of mass m (kg) at v0 (m/s) on a spring of stiffness k
/// (N/m), Secs. 2.7 and 4.2, Eqs. (2.26)–(2.32), (4.16)–(4.22).
///
/// Horizontal (`vertical == false`, the book's case; h and g are ignored):
/// x(t) = (v0/ω) sin ωt, ω = sqrt(k/m); x_b = v0/ω (4.20),
/// t_b = π/(2ω) (4.19; the book's text cites (4.18), errata C1),
/// F_max = v0 sqrt(m k) (2.30), a_max = v0 sqrt(k/m) (2.32). v0 > 0.
///
/// Vertical: the body falls h ≥ 0 (m) onto the spring, arriving at
/// v = sqrt(v0² + 2 g h) (v0 ≥ 0 downwards, g in m/s²), and gravity keeps
/// acting while the spring is compressed: m ẍ = m g − k x, x(0) = 0, ẋ(0) = v.
/// With x_s = m g/k and A = sqrt(x_s² + (v/ω)²):
/// x(t) = x_s (1 − cos ωt) + (v/ω) sin ωt = x_s + A sin(ωt − φ),
/// φ = atan2(x_s, v/ω), so x_b = x_s + A, t_b = (π/2 + φ)/ω, F_max = k x_b,
/// a_max = k x_b/m − g = ω² A. (v = 0 gives the suddenly applied load:
/// x_b = 2 m g/k, t_b = π/ω.) The book's REMARK only adds m g h to the
/// energy and so neglects the further work m g x_b; its values are returned
/// in `book_x_b` and `book_f_max` for comparison.
///
/// Spring massless, body rigid, no losses.
pub fn spring_impact(
    m: f64,
    v0: f64,
    k: f64,
    h: f64,
    vertical: bool,
    g: f64,
) -> Result<SpringImpact, SpringImpactError> {
    let m = positive("m", m)?;
    let k = positive("k", k)?;
    let (v, g) = if vertical {
        let v0 = non_negative("v0", v0)?;
        let h = non_negative("h", h)?;
        let g = positive("g", g)?;
        ((v0 * v0 + 2.0 * g * h).sqrt(), g)
    } else {
        // Without gravity a body at rest never compresses the spring.
        (positive("v0", v0)?, 0.0)
    };
    let omega = (k / m).sqrt();
    let x_s = m * g / k;
    let x_v = v / omega;
    let amp = x_s.hypot(x_v);
    let phi = x_s.atan2(x_v);
    let x_b = x_s + amp;
    let book_x_b = vertical.then_some(x_v);
    let s = SpringImpact {
        f_max: k * x_b,
        a_max: omega * omega * amp,
        x_b,
        t_b: (FRAC_PI_2 + phi) / omega,
        omega,
        e_kin: 0.5 * m * v * v,
        cfe: 0.5,
        v_contact: v,
        // x returns to 0 where sin(ωt − φ) = −sin φ, i.e. ωt = π + 2φ.
        t_contact: (PI + 2.0 * phi) / omega,
        book_x_b,
        book_f_max: book_x_b.map(|x| k * x),
        vertical,
        x_s,
        g,
        k,
    };
    let book = [s.book_x_b.unwrap_or(0.0), s.book_f_max.unwrap_or(0.0)];
    // x_b = 0 means v underflowed: the state would be 0/0 downstream.
    if ![
        s.f_max,
        s.a_max,
        s.x_b,
        s.t_b,
        s.omega,
        s.e_kin,
        s.t_contact,
        x_s,
        book[0],
        book[1],
    ]
    .iter()
    .all(|v| v.is_finite())
        || s.x_b <= 0.0
    {
        return Err(SpringImpactError::NotRepresentable);
    }
    Ok(s)
}

impl SpringImpact {
    /// State (x [m], v [m/s], a [m/s²], spring force [N]) at time t ≥ 0 s
    /// (input "t") after first contact.
    ///
    /// Until the body leaves the spring (t ≤ `t_contact`) this is the exact
    /// solution above; past t_b it rebounds along the same curve and leaves
    /// at x = 0 with the contact speed reversed. After leaving the force is 0:
    /// horizontally the body moves away at constant speed (x < 0); vertically
    /// it flies up and falls back under gravity, hits the spring again at the
    /// same speed, and the whole cycle repeats (no losses).
    pub fn state_at(&self, t: f64) -> Result<(f64, f64, f64, f64), SpringImpactError> {
        let t = non_negative("t", t)?;
        let v = self.v_contact;
        let tau = if self.vertical {
            t.rem_euclid(self.t_contact + 2.0 * v / self.g)
        } else {
            t
        };
        let state = if tau <= self.t_contact {
            let w = self.omega;
            let (sin, cos) = (w * tau).sin_cos();
            let x = self.x_s * (1.0 - cos) + v / w * sin;
            let xd = self.x_s * w * sin + v * cos;
            let xdd = self.x_s * w * w * cos - v * w * sin;
            // Rounding can leave x a hair below 0 right at separation.
            (x, xd, xdd, (self.k * x).max(0.0))
        } else {
            let s = tau - self.t_contact;
            (-v * s + 0.5 * self.g * s * s, -v + self.g * s, self.g, 0.0)
        };
        if [state.0, state.1, state.2, state.3]
            .iter()
            .all(|v| v.is_finite())
        {
            Ok(state)
        } else {
            Err(SpringImpactError::NotRepresentable)
        }
    }
}
