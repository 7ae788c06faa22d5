//! Chapter 2 of the book: collisions of mass points (Secs. 2.2–2.6), the
//! coefficient of restitution and its drop test, oblique impact, and the
//! three worked problems (forging, pile driving, ballistic pendulum).
//!
//! Sign convention: all velocities lie on one axis (the line of impact) and
//! are positive in the direction in which body 1 moves towards body 2.

use super::{finite, in_range, non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use std::f64::consts::PI;
use thiserror::Error;

/// Why a chapter-2 calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CollisionError {
    Param(#[from] ParamError),
    NotApproaching { v10: f64, v20: f64 },
    TooMuchDissipation { w: f64, available: f64 },
    ReboundAboveDrop { h0: f64, hf: f64 },
    SwingTooHigh { h: f64, r: f64 },
    SwingTooWide { d: f64, r: f64 },
    Separating { v1n: f64, v2n: f64 },
    NotRepresentable,
}

impl Fault for CollisionError {
    /// `Separating` depends on all four velocity inputs together, and
    /// `NotRepresentable` on their magnitudes, so neither names one input.
    fn input(&self) -> Option<&'static str> {
        match self {
            CollisionError::Param(p) => Some(p.input()),
            CollisionError::NotApproaching { .. } => Some("v10"),
            CollisionError::TooMuchDissipation { .. } => Some("W"),
            CollisionError::ReboundAboveDrop { .. } => Some("hf"),
            CollisionError::SwingTooHigh { .. } => Some("h"),
            CollisionError::SwingTooWide { .. } => Some("d"),
            CollisionError::Separating { .. } | CollisionError::NotRepresentable => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            CollisionError::Param(p) => p.message(),
            CollisionError::NotApproaching { v10, v20 } => {
                message!(key::NOT_APPROACHING, *v10, *v20)
            }
            CollisionError::TooMuchDissipation { w, available } => {
                message!(key::TOO_MUCH_DISSIPATION, *w, *available)
            }
            CollisionError::ReboundAboveDrop { h0, hf } => {
                message!(key::REBOUND_ABOVE_DROP, *hf, *h0)
            }
            CollisionError::SwingTooHigh { h, r } => {
                message!(key::SWING_TOO_HIGH, *h, *r)
            }
            CollisionError::SwingTooWide { d, r } => {
                message!(key::SWING_TOO_WIDE, *d, *r)
            }
            CollisionError::Separating { v1n, v2n } => {
                message!(key::SEPARATING, *v1n, *v2n)
            }
            CollisionError::NotRepresentable => {
                Message::key(crate::physics::key::NOT_REPRESENTABLE)
            }
        }
    }
}

display_as_message!(CollisionError);

/// Body 2 of a collision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Partner {
    /// Mass in kg (input "m2").
    Finite(f64),
    /// An explicitly infinite mass (errata D12): a wall, the ground, an anvil
    /// on a rigid base. Its velocity does not change.
    Massive,
}

/// How lossy the impact is, given one of two equivalent ways.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Loss {
    /// Coefficient of restitution e ∈ [0, 1], Eq. (2.13) (input "e").
    Restitution(f64),
    /// Energy W dissipated at the impact, J, Eq. (2.9) (input "W").
    Dissipated(f64),
}

/// Result of a direct central collision. Public ids: `vc`, `v1f`, `v2f`,
/// `Ekin0` = `ekin0`, `Ekinf` = `ekinf`, `W` = `w`, `reduced_mass`, `e`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Collision {
    /// Common velocity at the end of compression, m/s, Eq. (2.2).
    pub vc: f64,
    /// Velocity of body 1 after the impact, m/s, Eq. (2.20).
    pub v1f: f64,
    /// Velocity of body 2 after the impact, m/s, Eq. (2.21).
    pub v2f: f64,
    /// Kinetic energy before the impact, J, Eq. (2.3).
    pub ekin0: f64,
    /// Kinetic energy after the impact, J.
    pub ekinf: f64,
    /// Energy dissipated at the impact, J, Eq. (2.18).
    pub w: f64,
    /// μ = m1 m2/(m1 + m2), kg; m1 for a massive partner.
    pub reduced_mass: f64,
    /// Coefficient of restitution (given, or from W by Eq. (2.17)).
    pub e: f64,
    /// True for a massive partner: `ekin0` and `ekinf` are then measured in
    /// the frame of body 2, because its lab-frame kinetic energy is infinite.
    pub energies_relative_to_body2: bool,
}

/// Direct central collision of two mass points, Eqs. (2.2), (2.5), (2.6),
/// (2.8)–(2.13), (2.17), (2.18), (2.20), (2.21).
///
/// With M = m1 + m2, Δv = v10 − v20 and μ = m1 m2/M (kg, m/s):
/// vc = (m1 v10 + m2 v20)/M, v1f = vc − (m2/M) e Δv, v2f = vc + (m1/M) e Δv,
/// W = ½ μ Δv² (1 − e²). For e = 1 these are (2.5)–(2.6) (which print v1, v2
/// for v10, v20, errata B3); for e = 0 the bodies move on together at vc and
/// W is the loss (2.8). Given `Loss::Dissipated(W)`, e = sqrt(1 − W/(½ μ Δv²)),
/// which is (2.17) rearranged.
///
/// Body 1 is behind body 2 and must catch it up: v10 > v20. Mass points, no
/// rotation, a short impact during which no external force acts.
///
/// A massive partner keeps v20; μ = m1, and the energies are reported relative
/// to body 2: ekin0 = ½ m1 Δv², ekinf = ½ m1 (v1f − v20)².
pub fn collide(
    m1: f64,
    m2: Partner,
    v10: f64,
    v20: f64,
    loss: Loss,
) -> Result<Collision, CollisionError> {
    let m1 = positive("m1", m1)?;
    let m2 = match m2 {
        Partner::Finite(m) => Some(positive("m2", m)?),
        Partner::Massive => None,
    };
    let v10 = finite("v10", v10)?;
    let v20 = finite("v20", v20)?;
    let loss = match loss {
        Loss::Restitution(e) => Loss::Restitution(in_range("e", e, 0.0, 1.0)?),
        Loss::Dissipated(w) => Loss::Dissipated(non_negative("W", w)?),
    };
    if v10 <= v20 {
        return Err(CollisionError::NotApproaching { v10, v20 });
    }
    let dv = v10 - v20;
    // Mass fractions m1/M and m2/M, written so that they stay in [0, 1] even
    // where m1 + m2 or m1·m2 would overflow or underflow.
    let (f1, f2) = match m2 {
        Some(m2) => (1.0 / (1.0 + m2 / m1), 1.0 / (1.0 + m1 / m2)),
        None => (0.0, 1.0),
    };
    let reduced_mass = m1 * f2;
    let available = 0.5 * reduced_mass * dv * dv;
    let e = match loss {
        Loss::Restitution(e) => e,
        // Nothing dissipated is an elastic impact, also where `available`
        // underflows to 0.
        Loss::Dissipated(0.0) => 1.0,
        Loss::Dissipated(w) if w > available => {
            return Err(CollisionError::TooMuchDissipation { w, available })
        }
        Loss::Dissipated(w) => (1.0 - w / available).max(0.0).sqrt(),
    };
    let vc = f1 * v10 + f2 * v20;
    let v1f = vc - f2 * dv * e;
    let v2f = vc + f1 * dv * e;
    let w = available * (1.0 - e * e);
    let (ekin0, ekinf) = match m2 {
        Some(m2) => (
            0.5 * m1 * v10 * v10 + 0.5 * m2 * v20 * v20,
            0.5 * m1 * v1f * v1f + 0.5 * m2 * v2f * v2f,
        ),
        None => (available, 0.5 * m1 * (v1f - v20) * (v1f - v20)),
    };
    let c = Collision {
        vc,
        v1f,
        v2f,
        ekin0,
        ekinf,
        w,
        reduced_mass,
        e,
        energies_relative_to_body2: m2.is_none(),
    };
    representable(&[vc, v1f, v2f, ekin0, ekinf, w, reduced_mass, e, available])?;
    Ok(c)
}

/// Result of the drop test. Public ids: `e`, `dissipated_fraction`,
/// `v_impact`, `v_rebound`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DropTest {
    /// Coefficient of restitution e = sqrt(hf/h0), Eq. (2.14).
    pub e: f64,
    /// W/E_kin,0 = 1 − e², Eq. (2.19).
    pub dissipated_fraction: f64,
    /// Impact speed sqrt(2 g h0), m/s.
    pub v_impact: f64,
    /// Rebound speed sqrt(2 g hf), m/s.
    pub v_rebound: f64,
}

/// Coefficient of restitution from a ball dropped from h0 onto a massive base
/// that rebounds to hf (m; g in m/s²), Eqs. (2.14), (2.19).
///
/// e = |v1f/v10| = sqrt(hf/h0), with v10 = sqrt(2 g h0), v1f = sqrt(2 g hf)
/// (speeds, as magnitudes). Air drag is neglected.
pub fn restitution_from_drop(h0: f64, hf: f64, g: f64) -> Result<DropTest, CollisionError> {
    let h0 = positive("h0", h0)?;
    let hf = non_negative("hf", hf)?;
    let g = positive("g", g)?;
    if hf > h0 {
        return Err(CollisionError::ReboundAboveDrop { h0, hf });
    }
    let ratio = hf / h0;
    let d = DropTest {
        e: ratio.sqrt(),
        dissipated_fraction: 1.0 - ratio,
        v_impact: (2.0 * g * h0).sqrt(),
        v_rebound: (2.0 * g * hf).sqrt(),
    };
    representable(&[d.v_impact, d.v_rebound])?;
    Ok(d)
}

/// One row of Table 2.1 (the book prints it as "Table 1", errata C3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestitutionMaterial {
    /// Stable kebab-case id, e.g. `"quenched-steel"`.
    pub id: &'static str,
    /// Material or pair of materials, as in the book.
    pub material: &'static str,
    /// Kind of bodies tested, as in the book.
    pub body: &'static str,
    /// Coefficient of restitution.
    pub e: f64,
}

/// Table 2.1: coefficients of restitution of various materials [5, 7]. The
/// book warns that they are for orientation only: e also depends on the
/// surfaces and on the impact velocity.
#[rustfmt::skip]
pub const RESTITUTION_TABLE: &[RestitutionMaterial] = &[
    RestitutionMaterial { id: "quenched-steel", material: "quenched steel", body: "bearing balls", e: 0.98 },
    RestitutionMaterial { id: "glass-glass", material: "glass – glass", body: "ball and massive plate", e: 0.94 },
    RestitutionMaterial { id: "structural-steel", material: "structural steel", body: "ball and massive plate", e: 0.93 },
    RestitutionMaterial { id: "ivory", material: "ivory", body: "billiard balls", e: 0.82 },
    RestitutionMaterial { id: "rubber-marble", material: "rubber – marble", body: "rubber ball, massive plate", e: 0.82 },
    RestitutionMaterial { id: "cast-iron", material: "cast iron", body: "balls", e: 0.68 },
    RestitutionMaterial { id: "wood-elm", material: "wood (elm)", body: "balls", e: 0.60 },
    RestitutionMaterial { id: "bell-bronze", material: "bell bronze", body: "balls", e: 0.59 },
    RestitutionMaterial { id: "lead", material: "lead", body: "balls", e: 0.20 },
    RestitutionMaterial { id: "clay", material: "clay", body: "balls", e: 0.17 },
];

/// Result of an oblique impact, components in the (n, t) axes, m/s; angles in
/// rad, in (−π, π]; `w` in J. Public ids equal the field names, with `W` = `w`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oblique {
    pub v1n0: f64,
    pub v1t0: f64,
    pub v2n0: f64,
    pub v2t0: f64,
    pub v1n_f: f64,
    pub v1t_f: f64,
    pub v2n_f: f64,
    pub v2t_f: f64,
    /// Speed of body 1 after the impact.
    pub v1f: f64,
    /// Speed of body 2 after the impact.
    pub v2f: f64,
    /// Direction of body 1 after the impact, from n (0 if it stops).
    pub theta1f: f64,
    /// Direction of body 2 after the impact, from n (0 if it stops).
    pub theta2f: f64,
    /// Energy dissipated, ½ μ (v1n0 − v2n0)² (1 − e²), Eq. (2.18).
    pub w: f64,
}

/// Oblique impact of two smooth bodies, Sec. 2.6.
///
/// Speeds v1, v2 (m/s, ≥ 0) and directions θ1, θ2 (rad) are measured from the
/// contact normal n, the line of centres pointing from body 1 to body 2:
/// velocity_i = v_i (cos θ_i, sin θ_i) in (n, t) axes. The normal components
/// collide as in [`collide`] with restitution e; the tangential components do
/// not change. This assumes smooth bodies: no friction at the contact, hence
/// no tangential impulse and no rotation (the book notes that a tangential
/// force would make the bodies spin and the motion far more complex).
pub fn oblique(
    m1: f64,
    m2: Partner,
    v1: f64,
    theta1: f64,
    v2: f64,
    theta2: f64,
    e: f64,
) -> Result<Oblique, CollisionError> {
    let v1 = non_negative("v1", v1)?;
    let theta1 = finite("theta1", theta1)?;
    let v2 = non_negative("v2", v2)?;
    let theta2 = finite("theta2", theta2)?;
    let (v1n0, v1t0) = (v1 * theta1.cos(), v1 * theta1.sin());
    let (v2n0, v2t0) = (v2 * theta2.cos(), v2 * theta2.sin());
    // Mass and e are checked by `collide`; check them first so that their
    // errors win over the geometric one.
    positive("m1", m1)?;
    if let Partner::Finite(m) = m2 {
        positive("m2", m)?;
    }
    in_range("e", e, 0.0, 1.0)?;
    if v1n0 <= v2n0 {
        return Err(CollisionError::Separating {
            v1n: v1n0,
            v2n: v2n0,
        });
    }
    let normal = collide(m1, m2, v1n0, v2n0, Loss::Restitution(e))?;
    let (v1n_f, v2n_f) = (normal.v1f, normal.v2f);
    let (v1t_f, v2t_f) = (v1t0, v2t0);
    let o = Oblique {
        v1n0,
        v1t0,
        v2n0,
        v2t0,
        v1n_f,
        v1t_f,
        v2n_f,
        v2t_f,
        v1f: v1n_f.hypot(v1t_f),
        v2f: v2n_f.hypot(v2t_f),
        theta1f: direction(v1n_f, v1t_f),
        theta2f: direction(v2n_f, v2t_f),
        w: normal.w,
    };
    representable(&[o.v1f, o.v2f])?;
    Ok(o)
}

/// Angle of (n, t) from the n axis in (−π, π]; 0 for the zero vector.
fn direction(n: f64, t: f64) -> f64 {
    if n == 0.0 && t == 0.0 {
        return 0.0;
    }
    let a = t.atan2(n);
    // atan2 gives −π for a negative-zero t; the half-open range wants π.
    if a == -PI {
        PI
    } else {
        a
    }
}

/// A blow of a hammer on a work piece or pile at rest. Public ids: `E_kin` =
/// `e_kin`, `vc`, `v1f`, `v2f`, `W_deformation` = `w_deformation`, `E_after` =
/// `e_after`, `E_pile` = `e_pile`, `eta_forging`, `eta_pile`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hammer {
    /// Kinetic energy of the hammer before the blow, ½ m1 v10², J.
    pub e_kin: f64,
    /// Common velocity at the end of compression, m/s, Eq. (2.2).
    pub vc: f64,
    /// Hammer velocity after the blow, m/s (negative: it rebounds).
    pub v1f: f64,
    /// Work piece (or pile) velocity after the blow, m/s.
    pub v2f: f64,
    /// Energy dissipated at the blow, ½ μ v10² (1 − e²), J: the useful work
    /// of forging, Eq. (2.22) for e = 0.
    pub w_deformation: f64,
    /// Kinetic energy of hammer and work piece (pile) after the blow,
    /// E_kin − W, J, Eq. (2.9).
    pub e_after: f64,
    /// Energy that drives the pile, J: the pile's own ½ m2 v2f², plus the
    /// hammer's ½ m1 v1f² while it still moves forward (it follows the pile
    /// and hands that energy on in further contacts); a hammer that bounces
    /// back takes its energy away. For e = 0 this is all of `e_after`.
    pub e_pile: f64,
    /// Forging efficiency W/E_kin = m2/(m1 + m2)·(1 − e²).
    pub eta_forging: f64,
    /// Pile-driving efficiency E_pile/E_kin; m1/(m1 + m2) for e = 0, the
    /// book's 1 − (2.22)/E_kin.
    pub eta_pile: f64,
}

/// Problems 1 and 2 of Sec. 2.6, Eq. (2.22): a hammer of mass m1 (kg) hits at
/// v10 (m/s) a body of mass m2 (kg) at rest (the forged piece with the anvil,
/// or the pile), with restitution e.
///
/// The book takes the forging blow as perfectly inelastic (e = 0), where
/// W = E_kin m2/(m1 + m2) (2.22); for e > 0 the rebound returns part of the
/// energy, W = E_kin m2/(m1 + m2)(1 − e²) (2.18). Forging wants m2 ≫ m1, pile
/// driving m1 ≫ m2. The potential energy released while the pile penetrates
/// is neglected (the book's REMARK).
pub fn hammer(m1: f64, m2: f64, v10: f64, e: f64) -> Result<Hammer, CollisionError> {
    let v10 = positive("v10", v10)?;
    let c = collide(m1, Partner::Finite(m2), v10, 0.0, Loss::Restitution(e))?;
    let e_kin = c.ekin0;
    // m2/m1 may overflow to ∞ for extreme masses; `efficiencies` copes.
    let (eta_forging, eta_pile) = efficiencies(m2 / m1, c.e);
    let h = Hammer {
        e_kin,
        vc: c.vc,
        v1f: c.v1f,
        v2f: c.v2f,
        w_deformation: c.w,
        e_after: e_kin - c.w,
        e_pile: e_kin * eta_pile,
        eta_forging,
        eta_pile,
    };
    representable(&[h.e_after, h.e_pile])?;
    Ok(h)
}

/// Impact velocity of a hammer that falls freely from h (m): sqrt(2 g h), m/s.
/// Air drag is neglected; h > 0 because without a fall there is no blow.
pub fn hammer_fall_velocity(h: f64, g: f64) -> Result<f64, CollisionError> {
    let h = positive("h", h)?;
    let g = positive("g", g)?;
    let v = (2.0 * g * h).sqrt();
    representable(&[v])?;
    Ok(v)
}

/// Efficiencies of a blow as functions of the mass ratio r = m2/m1 (input
/// "mass_ratio", ≥ 0) and restitution e, for plotting, Eq. (2.22):
/// eta_forging = r/(1 + r)·(1 − e²) and, with v1f/v10 = (1 − e r)/(1 + r),
/// v2f/v10 = (1 + e)/(1 + r), eta_pile = r(1 + e)²/(1 + r)² + max(0, 1 − e r)²/(1 + r)².
pub fn hammer_efficiencies(mass_ratio: f64, e: f64) -> Result<(f64, f64), CollisionError> {
    let r = non_negative("mass_ratio", mass_ratio)?;
    let e = in_range("e", e, 0.0, 1.0)?;
    Ok(efficiencies(r, e))
}

fn efficiencies(r: f64, e: f64) -> (f64, f64) {
    // r/(1 + r) and 1/(1 + r), written to stay in [0, 1] for r → ∞ and r = 0.
    let share = 1.0 / (1.0 + 1.0 / r);
    let rest = 1.0 / (1.0 + r);
    let eta_forging = share * (1.0 - e * e);
    let hammer_forward = (rest - e * share).max(0.0);
    let eta_pile = share * rest * (1.0 + e) * (1.0 + e) + hammer_forward * hammer_forward;
    (eta_forging, eta_pile)
}

/// How the swing of a ballistic pendulum was measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Swing {
    /// Rise h of the centroid, m (input "h").
    Height(f64),
    /// Horizontal displacement d of the pendulum, m (input "d").
    Horizontal(f64),
}

/// Result of the ballistic pendulum. Public ids: `v10`, `vc`, `d`, `h`,
/// `T` = `period`, `Ekin_bullet` = `ekin_bullet`, `Epot` = `epot`,
/// `W_dissipated` = `w_dissipated`, `dissipated_fraction`,
/// `h_if_no_dissipation`, `t_b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallisticPendulum {
    /// Bullet velocity, m/s, Eq. (2.25).
    pub v10: f64,
    /// Pendulum velocity just after the bullet stopped in it, m/s, (2.24).
    pub vc: f64,
    /// Horizontal displacement of the pendulum, m.
    pub d: f64,
    /// Rise of the centroid, m.
    pub h: f64,
    /// Pendulum period T = 2π sqrt(R/g), s.
    pub period: f64,
    /// Kinetic energy of the bullet ½ m1 v10², J.
    pub ekin_bullet: f64,
    /// Potential energy at the top of the swing (m1 + m2) g h, J.
    pub epot: f64,
    /// Energy dissipated when the bullet stopped, J.
    pub w_dissipated: f64,
    /// w_dissipated/ekin_bullet = m2/(m1 + m2).
    pub dissipated_fraction: f64,
    /// Swing height had nothing been dissipated, h (m1 + m2)/m1, m.
    pub h_if_no_dissipation: f64,
    /// The book's stopping-time estimate 2d/v10, s (loose, see the function).
    pub t_b: f64,
}

/// Problem 3 of Sec. 2.6: bullet velocity from the swing of a ballistic
/// pendulum, Eqs. (2.24)–(2.25). Bullet m1, pendulum m2 (kg), arm R (m,
/// input "R"), g (m/s²).
///
/// The bullet stops in the pendulum (perfectly inelastic impact), so momentum
/// gives m1 v10 = (m1 + m2) vc (2.24), and the swing converts ½(m1 + m2) vc²
/// into (m1 + m2) g h: v10 = (m1 + m2)/m1 · sqrt(2 g h) (2.25). The bullet is
/// assumed to hit the centroid, the pendulum acts as a point mass, and the
/// bullet stops before the pendulum moves appreciably. Between h and d:
/// d = sqrt(R² − (R − h)²), h = R − sqrt(R² − d²), so h ≤ R and d ≤ R.
///
/// Erratum A3: Comment 2 prints E_kin = 450.0 J, W = 449.509 J and 4.58 m
/// without dissipation; those belong to v10 = 300 m/s. With the book's own
/// 313.5 m/s they are 491.48 J, 490.99 J and 5.005 m, which this returns.
/// Also E_pot/E_kin = m1/(m1 + m2), slightly *less* than a thousandth.
///
/// `t_b` = 2d/v10 is the book's Comment 1 estimate (uniform deceleration over
/// the distance d). It is loose: d is the pendulum's swing, not the bullet's
/// penetration depth. The book also evaluates it with 300 m/s (0.001153 s);
/// with v10 = 313.5 m/s it is 0.001104 s. Either is ≪ T, as the book concludes.
pub fn ballistic_pendulum(
    m1: f64,
    m2: f64,
    r: f64,
    swing: Swing,
    g: f64,
) -> Result<BallisticPendulum, CollisionError> {
    let m1 = positive("m1", m1)?;
    let m2 = positive("m2", m2)?;
    let r = positive("R", r)?;
    let g = positive("g", g)?;
    // Both forms below avoid the cancellation of R − sqrt(R² − d²) for a small
    // swing, which is the usual case.
    let (h, d) = match swing {
        Swing::Height(h) => {
            let h = positive("h", h)?;
            if h > r {
                return Err(CollisionError::SwingTooHigh { h, r });
            }
            (h, (h * (2.0 * r - h)).sqrt())
        }
        Swing::Horizontal(d) => {
            let d = positive("d", d)?;
            if d > r {
                return Err(CollisionError::SwingTooWide { d, r });
            }
            let s = (r - d) * (r + d);
            (d * d / (r + s.sqrt()), d)
        }
    };
    // m1/(m1 + m2) and its complement, overflow-safe.
    let f1 = 1.0 / (1.0 + m2 / m1);
    let f2 = 1.0 / (1.0 + m1 / m2);
    let vc = (2.0 * g * h).sqrt();
    let v10 = vc / f1;
    let ekin_bullet = 0.5 * m1 * v10 * v10;
    let epot = (m1 + m2) * g * h;
    let p = BallisticPendulum {
        v10,
        vc,
        d,
        h,
        period: 2.0 * PI * (r / g).sqrt(),
        ekin_bullet,
        epot,
        w_dissipated: ekin_bullet * f2,
        dissipated_fraction: f2,
        h_if_no_dissipation: h / f1,
        t_b: 2.0 * d / v10,
    };
    representable(&[
        p.v10,
        p.period,
        p.ekin_bullet,
        p.epot,
        p.w_dissipated,
        p.h_if_no_dissipation,
        p.t_b,
    ])?;
    Ok(p)
}

/// Finite inputs can still overflow (or underflow into 0/0) on the way.
fn representable(values: &[f64]) -> Result<(), CollisionError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(CollisionError::NotRepresentable)
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOT_APPROACHING = "error.collision.not_approaching",
        REBOUND_ABOVE_DROP = "error.collision.rebound_above_drop",
        SEPARATING = "error.collision.separating",
        SWING_TOO_HIGH = "error.collision.swing_too_high",
        SWING_TOO_WIDE = "error.collision.swing_too_wide",
        TOO_MUCH_DISSIPATION = "error.collision.too_much_dissipation",
    }
}
