//! Stopping a moving body by a resisting element (Chapter 4, Sec. 4.1–4.6).
//!
//! A body of mass m [kg] hits the element at t = 0 with speed v0 [m/s] at
//! x = 0; x [m] is the compression, positive in the direction of impact. The
//! element resists with a total force F(x, ẋ) [N], so m ẍ = −F. The stroke
//! ends at the stop t_b, the first instant with ẋ = 0, at x_b = x(t_b).
//!
//! Cases and their public ids (`Resistance::id`):
//! - `constant-force`: F = F_t (Eqs. 4.1–4.11);
//! - `spring`: F = k x (4.12–4.23);
//! - `spring-friction`: F = k x + F_t sgn ẋ (4.31–4.40, corrected, errata A1);
//! - `spring-viscous`: F = k x + b ẋ (4.41–4.53);
//! - `spring-quadratic`: F = k x + ½ m R ẋ|ẋ| (4.54–4.60, corrected, A2/B13).
//!
//! Result ids map to snake_case fields of [`Stopping`]: `t_b`, `x_b`,
//! `f_max`, `a_max`, `e_kin`, `w_dis`, `e_el`, `cfe`, `rebounds`, `omega`,
//! `N` → `n`, `zeta`, `regime`, `omega_d`, `f_damper_initial`, `t_b_book`,
//! `x_b_book`, and for the return stroke `t_sep`, `x_sep`, `v_sep`.
//!
//! Return stroke. The element is taken as massless and able only to push
//! (the body is not attached to it). While they move together the contact
//! force equals the element force F, so the body separates when F falls to
//! zero on the way back, and then flies off at constant speed. For the bare
//! spring that is at x = 0. With a damper it is earlier (x_sep > 0), because
//! friction or the damper then resists the return and F = k x − (damper
//! force) vanishes before the spring is relaxed; the element then creeps or
//! stays behind the body. Friction is taken with static = kinetic = F_t
//! (errata D3): the body springs back only if k x_b > F_t.

use thiserror::Error;

use super::{in_range, non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use crate::numerics::lambert_w::lambert_w0_branch_ratio;
use crate::numerics::ode::{self, Direction, OdeError, Solution};
use crate::numerics::roots::brent;

/// Errors of this module.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StoppingError {
    Param(#[from] ParamError),
    ForceNotAboveFriction { f_allow: f64, f_t: f64 },
    ForceNotAboveDamperStart { f_allow: f64, f_start: f64 },
    FrictionStopsSooner { x_allow: f64, x_friction: f64 },
    DamperStopsSooner { x_allow: f64, x_damper: f64 },
    NoDesign { input: &'static str },
    OutOfRange,
    Integration(#[from] OdeError),
    NoStop { tau_max: f64 },
    DampingTooStrong { rho: f64, max: f64 },
    TooManySamples { n: usize, max: usize },
}

impl Fault for StoppingError {
    fn input(&self) -> Option<&'static str> {
        match self {
            StoppingError::Param(e) => Some(e.input()),
            StoppingError::ForceNotAboveFriction { .. }
            | StoppingError::ForceNotAboveDamperStart { .. } => Some("F_allow"),
            StoppingError::FrictionStopsSooner { .. } | StoppingError::DamperStopsSooner { .. } => {
                Some("x_allow")
            }
            StoppingError::NoDesign { input } => Some(input),
            StoppingError::DampingTooStrong { .. } => Some("R"),
            StoppingError::OutOfRange
            | StoppingError::Integration(_)
            | StoppingError::NoStop { .. }
            | StoppingError::TooManySamples { .. } => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            StoppingError::Param(e) => e.message(),
            StoppingError::ForceNotAboveFriction { f_allow, f_t } => {
                message!(key::FORCE_NOT_ABOVE_FRICTION, *f_allow, *f_t)
            }
            StoppingError::ForceNotAboveDamperStart { f_allow, f_start } => {
                message!(key::FORCE_NOT_ABOVE_DAMPER_START, *f_allow, *f_start)
            }
            StoppingError::FrictionStopsSooner {
                x_allow,
                x_friction,
            } => message!(key::FRICTION_STOPS_SOONER, *x_friction, *x_allow),
            StoppingError::DamperStopsSooner { x_allow, x_damper } => {
                message!(key::DAMPER_STOPS_SOONER, *x_damper, *x_allow)
            }
            StoppingError::NoDesign { .. } => Message::key(key::NO_DESIGN),
            StoppingError::OutOfRange => Message::key(crate::physics::key::OUT_OF_RANGE),
            StoppingError::Integration(e) => message!(key::INTEGRATION, e.message()),
            StoppingError::NoStop { tau_max } => message!(key::NO_STOP, *tau_max),
            StoppingError::DampingTooStrong { rho, max } => {
                message!(key::DAMPING_TOO_STRONG, *rho, *max)
            }
            StoppingError::TooManySamples { n, max } => {
                message!(key::TOO_MANY_SAMPLES, *n, *max)
            }
        }
    }
}

display_as_message!(StoppingError);

/// The resisting element. Forces in N, stiffness in N/m, b in N·s/m, R in 1/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Resistance {
    /// Constant force F_t > 0 (friction brake, crushing honeycomb…).
    ConstantForce { f_t: f64 },
    /// Linear spring k > 0.
    Spring { k: f64 },
    /// Spring k > 0 with a friction damper of constant force F_t ≥ 0.
    SpringFriction { k: f64, f_t: f64 },
    /// Spring k > 0 with a viscous damper b ≥ 0 (force b ẋ).
    SpringViscous { k: f64, b: f64 },
    /// Spring k > 0 with a quadratic damper: force ½ m R ẋ|ẋ|, R ≥ 0.
    SpringQuadratic { k: f64, r: f64 },
}

impl Resistance {
    /// Public choice id of the case.
    pub fn id(&self) -> &'static str {
        match self {
            Resistance::ConstantForce { .. } => "constant-force",
            Resistance::Spring { .. } => "spring",
            Resistance::SpringFriction { .. } => "spring-friction",
            Resistance::SpringViscous { .. } => "spring-viscous",
            Resistance::SpringQuadratic { .. } => "spring-quadratic",
        }
    }
}

/// Damping regime of a viscously damped oscillator (Secs. 4.4 and 7.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// N < ω, subcritical: Eq. (4.45); oscillation with a decaying amplitude (7.9).
    Under,
    /// N = ω: Eq. (4.49).
    Critical,
    /// N > ω, supercritical: Eq. (4.51); creeping return, no oscillation.
    Over,
}

impl Regime {
    /// Public id: `under`, `critical`, `over`.
    pub fn id(&self) -> &'static str {
        match self {
            Regime::Under => "under",
            Regime::Critical => "critical",
            Regime::Over => "over",
        }
    }
}

/// The body's state at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Time since impact [s].
    pub t: f64,
    /// Position of the body [m] (= compression while in contact).
    pub x: f64,
    /// Velocity [m/s], positive in the impact direction.
    pub v: f64,
    /// Acceleration [m/s²] (negative while braking).
    pub a: f64,
    /// Force of the element on the body [N], positive against the impact
    /// direction (= −m a); zero after a stop or separation.
    pub force: f64,
}

/// The worked-out stopping event. Construct with [`stop`].
#[derive(Debug, Clone, PartialEq)]
pub struct Stopping {
    /// The element.
    pub resistance: Resistance,
    /// Mass [kg].
    pub m: f64,
    /// Impact speed [m/s].
    pub v0: f64,
    /// Stopping time [s]: first ẋ = 0.
    pub t_b: f64,
    /// Stopping distance [m] = largest compression.
    pub x_b: f64,
    /// Largest total resisting force on [0, t_b] [N]: Eqs. (4.22) spring,
    /// k x_b + F_t with friction (corrected 4.38), closed forms for the dampers.
    pub f_max: f64,
    /// Largest deceleration f_max/m [m/s²].
    pub a_max: f64,
    /// Kinetic energy ½ m v0² [J].
    pub e_kin: f64,
    /// Energy dissipated in the element up to the stop [J], W_dis of Eq. (4.39).
    pub w_dis: f64,
    /// Elastic energy in the spring at the stop ½ k x_b² [J], E_el of Eq. (4.39).
    pub e_el: f64,
    /// Crash force efficiency (E_kin/x_b)/F_max, Eq. (4.11): mean over peak force.
    pub cfe: f64,
    /// Whether the body is pushed back after the stop.
    pub rebounds: bool,
    /// Time the body leaves the element on the way back [s].
    pub t_sep: Option<f64>,
    /// Position where it leaves [m].
    pub x_sep: Option<f64>,
    /// Velocity with which it leaves [m/s] (negative).
    pub v_sep: Option<f64>,
    /// Natural circular frequency √(k/m) [rad/s] (spring cases).
    pub omega: Option<f64>,
    /// Viscous: "frequency" of damping N = b/(2m) [1/s] (id `N`).
    pub n: Option<f64>,
    /// Viscous: relative damping δ = N/ω (id `zeta`; the book writes δ).
    pub zeta: Option<f64>,
    /// Viscous: damping regime.
    pub regime: Option<Regime>,
    /// Viscous, subcritical only: damped frequency ω₁ = √(ω² − N²), Eq. (4.46).
    pub omega_d: Option<f64>,
    /// Damper force at impact [N]: b v0 (viscous), ½ m R v0² (quadratic).
    pub f_damper_initial: Option<f64>,
    /// The book's printed stopping time where it differs (friction: (4.37)).
    pub t_b_book: Option<f64>,
    /// The book's printed stopping distance where it differs
    /// (friction: (4.38); quadratic: (4.60)).
    pub x_b_book: Option<f64>,
    motion: Motion,
}

/// What `state_at` needs for each case.
#[derive(Debug, Clone, PartialEq)]
enum Motion {
    Constant {
        decel: f64,
    },
    Spring {
        omega: f64,
    },
    Friction {
        omega: f64,
        x_e: f64,
    },
    Viscous(Viscous),
    /// Integrated in τ = ω t, η = x/x_b, u = v/v0 (all of order one even
    /// for strong damping, where x_b ≪ v0/ω): with ξ_b = x_b ω/v0 and
    /// ρ = R v0/ω, η' = u/ξ_b, u' = −ξ_b η − (ρ/2) u|u|.
    Quadratic {
        omega: f64,
        r: f64,
        forward: Solution<2>,
        back: Solution<2>,
    },
}

/// Works out how the body is stopped: t_b, x_b, peak force, energies and
/// the data to evaluate the motion at any time.
///
/// - Constant force, Eqs. (4.5)–(4.9): v = v0 − (F_t/m) t,
///   x = v0 t − F_t t²/(2m), t_b = m v0/F_t, x_b = m v0²/(2F_t), F_max = F_t.
/// - Spring, Eqs. (4.16)–(4.23): x = (v0/ω) sin ωt, v = v0 cos ωt,
///   a = −v0 ω sin ωt (the book's (4.18) drops the minus, errata B1),
///   t_b = π/(2ω), x_b = v0/ω, F_max = v0 √(mk).
/// - Spring + friction: the book's (4.35) violates x(0) = 0 and its
///   (4.37) t_b = π/(2ω), (4.38) x_b = v0/ω − F_t/k are the frictionless
///   time and a wrong distance (errata A1; reported as `t_b_book`,
///   `x_b_book`). Correct: x = (v0/ω) sin ωt − (F_t/k)(1 − cos ωt),
///   t_b = atan(m ω v0/F_t)/ω, x_b = (√(F_t² + k m v0²) − F_t)/k, the root of
///   the energy balance (4.39)–(4.40) ½ m v0² = F_t x_b + ½ k x_b².
///   F_max = k x_b + F_t. With static = kinetic friction (errata D3) the
///   body rebounds only if k x_b > F_t; F_t = 0 is the bare spring.
/// - Spring + viscous damper, Eqs. (4.42)–(4.53), N = b/(2m):
///   under x = (v0/ω₁) e^{−Nt} sin ω₁t, t_b = atan2(ω₁, N)/ω₁;
///   critical x = v0 t e^{−Nt}, t_b = 1/N;
///   over x = (v0/α) e^{−Nt} sinh αt, α = √(N² − ω²), t_b = atanh(α/N)/α.
///   The force k x + b ẋ starts at b v0; it has an interior maximum at
///   t = 3t_b − π/ω₁ when δ < ½, otherwise it only falls: F_max is the
///   largest of these candidates and k x_b.
/// - Spring + quadratic damper, (4.54) read as ẍ + ½ R ẋ|ẋ| + ω² x = 0
///   (errata B13: the printed ½ R ẋ² holds only for ẋ > 0). The book's
///   (4.57)–(4.60) carry wrong signs;
///   (4.60) x_b = R v0²/(2ω²) grows with R and vanishes for R → 0 (errata
///   A2; reported as `x_b_book`). With z = ẋ², dz/dx + R z = −2ω² x gives
///   z(x) = (v0² − 2ω²/R²) e^{−Rx} + (2ω²/R²)(1 − Rx), and z(x_b) = 0 gives
///   x_b = [1 + W₀((β − 1)/e)]/R, β = R² v0²/(2ω²), evaluated through
///   W₀'s branch-point form so that R → 0 tends to v0/ω without
///   cancellation. The force along the stroke is
///   F(x) = (m ω²/R)[1 + (β − 1) e^{−Rx}], monotone, so
///   F_max = max(½ m R v0², k x_b). The time course (t_b, x(t)) is
///   integrated numerically, as the book says (DOPRI5 at rtol 1e-12 in
///   scaled variables; t_b to ≈1e-12 relative for moderate damping. For
///   ρ = R v0/ω ≫ 1 the stop time is ill-conditioned, since the
///   deceleration at the stop is only k x_b/m, and the error grows to ≈6e-9
///   at ρ = 1e7; ρ is limited to `RHO_MAX`).
///
/// Energies: W_dis = F_t x_b for constant force and friction; for the
/// dampers W_dis = E_kin − ½ k x_b² (work–energy theorem).
pub fn stop(m: f64, v0: f64, resistance: Resistance) -> Result<Stopping, StoppingError> {
    let m = positive("m", m)?;
    let v0 = positive("v0", v0)?;
    let e_kin = 0.5 * m * v0 * v0;
    let mut s = Stopping {
        resistance,
        m,
        v0,
        t_b: 0.0,
        x_b: 0.0,
        f_max: 0.0,
        a_max: 0.0,
        e_kin,
        w_dis: 0.0,
        e_el: 0.0,
        cfe: 0.0,
        rebounds: true,
        t_sep: None,
        x_sep: None,
        v_sep: None,
        omega: None,
        n: None,
        zeta: None,
        regime: None,
        omega_d: None,
        f_damper_initial: None,
        t_b_book: None,
        x_b_book: None,
        motion: Motion::Spring { omega: 0.0 },
    };
    match resistance {
        Resistance::ConstantForce { f_t } => {
            let f_t = positive("F_t", f_t)?;
            let decel = f_t / m;
            s.t_b = v0 / decel;
            s.x_b = 0.5 * v0 * v0 / decel;
            s.f_max = f_t;
            s.w_dis = f_t * s.x_b;
            s.rebounds = false;
            s.motion = Motion::Constant { decel };
        }
        Resistance::Spring { k } => {
            let k = positive("k", k)?;
            let omega = (k / m).sqrt();
            s.omega = Some(omega);
            s.t_b = std::f64::consts::FRAC_PI_2 / omega;
            s.x_b = v0 / omega;
            s.f_max = k * s.x_b;
            s.e_el = 0.5 * k * s.x_b * s.x_b;
            s.t_sep = Some(2.0 * s.t_b);
            s.x_sep = Some(0.0);
            s.v_sep = Some(-v0);
            s.motion = Motion::Spring { omega };
        }
        Resistance::SpringFriction { k, f_t } => {
            let k = positive("k", k)?;
            let f_t = non_negative("F_t", f_t)?;
            let omega = (k / m).sqrt();
            let x_e = f_t / k;
            s.omega = Some(omega);
            s.t_b = (m * omega * v0).atan2(f_t) / omega;
            // (√(F_t² + k m v0²) − F_t)/k, rationalised against cancellation.
            s.x_b = m * v0 * v0 / (f_t + f_t.hypot(v0 * (k * m).sqrt()));
            s.f_max = k * s.x_b + f_t;
            s.w_dis = f_t * s.x_b;
            s.e_el = 0.5 * k * s.x_b * s.x_b;
            s.rebounds = k * s.x_b > f_t;
            if s.rebounds {
                // Contact force k x − F_t vanishes at x_e, a quarter period after the stop.
                s.t_sep = Some(s.t_b + std::f64::consts::FRAC_PI_2 / omega);
                s.x_sep = Some(x_e);
                s.v_sep = Some(-omega * (s.x_b - x_e));
            }
            s.t_b_book = Some(std::f64::consts::FRAC_PI_2 / omega);
            s.x_b_book = Some(v0 / omega - x_e);
            s.motion = Motion::Friction { omega, x_e };
        }
        Resistance::SpringViscous { k, b } => {
            let k = positive("k", k)?;
            let b = non_negative("b", b)?;
            let vis = Viscous::new(m, k, b, v0);
            s.omega = Some(vis.omega);
            s.n = Some(vis.n);
            s.zeta = Some(vis.n / vis.omega);
            s.regime = Some(vis.regime());
            if let ViscousKind::Under { wd } = vis.kind {
                s.omega_d = Some(wd);
            }
            s.f_damper_initial = Some(b * v0);
            s.t_b = vis.t_b();
            s.x_b = vis.x(s.t_b);
            s.f_max = vis.f_max(m, k, s.t_b, s.x_b);
            s.e_el = 0.5 * k * s.x_b * s.x_b;
            s.w_dis = e_kin - s.e_el;
            // The contact force k x + b ẋ = −m ẍ vanishes where ẍ = 0: at 2 t_b in every regime.
            let t_sep = 2.0 * s.t_b;
            s.t_sep = Some(t_sep);
            s.x_sep = Some(vis.x(t_sep));
            s.v_sep = Some(vis.v(t_sep));
            s.motion = Motion::Viscous(vis);
        }
        Resistance::SpringQuadratic { k, r } => {
            let k = positive("k", k)?;
            let r = non_negative("R", r)?;
            let omega = (k / m).sqrt();
            let rho = r * v0 / omega;
            if !(rho.is_finite() && omega > 0.0) {
                return Err(StoppingError::OutOfRange);
            }
            if rho > RHO_MAX {
                return Err(StoppingError::DampingTooStrong { rho, max: RHO_MAX });
            }
            let xi_b = lambert_w0_branch_ratio(rho).ok_or(StoppingError::OutOfRange)?; // x_b ω/v0
            s.omega = Some(omega);
            s.x_b = v0 / omega * xi_b;
            s.e_el = 0.5 * k * s.x_b * s.x_b;
            s.w_dis = e_kin - s.e_el;
            s.f_damper_initial = Some(0.5 * m * r * v0 * v0);
            s.f_max = (0.5 * m * r * v0 * v0).max(k * s.x_b);
            s.x_b_book = Some(r * v0 * v0 / (2.0 * omega * omega));
            // Return stroke: the contact force k x − ½ m R ẋ² vanishes at
            // x_sep = x_b − ln(1 + R x_b)/R, with ẋ² = 2ω² x_sep/R there.
            let y = rho * xi_b; // R x_b
            let psi = ln1p_defect(y); // (1 − ln(1+y)/y)/y
            let eta_sep = y * psi; // x_sep/x_b
            s.x_sep = Some(s.x_b * eta_sep);
            s.v_sep = Some(-v0 * xi_b * (2.0 * psi).sqrt());

            let rhs = move |_: f64, y: &[f64; 2]| {
                [y[1] / xi_b, -xi_b * y[0] - 0.5 * rho * y[1] * y[1].abs()]
            };
            let opts = ode::Options {
                rtol: 1e-12,
                atol: 1e-14,
                ..ode::Options::default()
            };
            let forward = ode::solve_until(
                rhs,
                0.0,
                [0.0, 1.0],
                TAU_MAX,
                &opts,
                |_, y| y[1],
                Direction::Falling,
            )?;
            if !forward.event {
                return Err(StoppingError::NoStop { tau_max: TAU_MAX });
            }
            let tau_b = forward.t;
            let back = ode::solve_until(
                rhs,
                tau_b,
                [1.0, 0.0],
                tau_b + TAU_MAX,
                &opts,
                move |_, y| y[0] - eta_sep,
                Direction::Falling,
            )?;
            if !back.event {
                return Err(StoppingError::NoStop {
                    tau_max: tau_b + TAU_MAX,
                });
            }
            s.t_b = tau_b / omega;
            s.t_sep = Some(back.t / omega);
            s.motion = Motion::Quadratic {
                omega,
                r,
                forward,
                back,
            };
        }
    }
    s.a_max = s.f_max / m;
    s.cfe = (e_kin / s.x_b) / s.f_max;
    let fields = [
        s.t_b, s.x_b, s.f_max, s.a_max, s.e_kin, s.w_dis, s.e_el, s.cfe,
    ];
    let optional = [
        s.t_sep,
        s.x_sep,
        s.v_sep,
        s.omega,
        s.n,
        s.zeta,
        s.omega_d,
        s.f_damper_initial,
        s.t_b_book,
        s.x_b_book,
    ];
    let all_finite = fields
        .iter()
        .chain(optional.iter().flatten())
        .all(|v| v.is_finite());
    if !all_finite || s.t_b <= 0.0 || s.x_b <= 0.0 {
        return Err(StoppingError::OutOfRange);
    }
    Ok(s)
}

/// Largest ρ = R v0/ω of the quadratic case. The integration cost grows
/// like ln ρ (≈2000 steps, a few tenths of a millisecond, at the limit);
/// beyond it x_b < 1e-10·v0/ω.
pub const RHO_MAX: f64 = 1e12;

/// Largest number of states `course` returns.
pub const MAX_SAMPLES: usize = 1_000_000;

/// Bound on ω·t for the numerical stroke; the stop comes before ω t ≈ 2
/// even for extreme damping.
const TAU_MAX: f64 = 100.0;

impl Stopping {
    /// The state at time t ≥ 0 [s] (input id `t`).
    ///
    /// Up to t_b the braking stroke; then, if the body rebounds, the return
    /// stroke until it separates at t_sep (friction reversed, closed form;
    /// viscous: the same closed forms, valid for any sign of ẋ; quadratic:
    /// dense output of the integration), and after that flight at v_sep with
    /// zero force. Without rebound the body stays at x_b, at rest.
    pub fn state_at(&self, t: f64) -> Result<State, StoppingError> {
        let t = non_negative("t", t)?;
        let st = self.state(t);
        // Only the free flight can leave the range, for absurdly large t.
        if [st.x, st.v, st.a, st.force].iter().all(|v| v.is_finite()) {
            Ok(st)
        } else {
            Err(StoppingError::OutOfRange)
        }
    }

    /// `n` states at uniform times 0 … t_end [s] (both included; input id
    /// `t`) for plots; at most `MAX_SAMPLES`.
    pub fn course(&self, t_end: f64, n: usize) -> Result<Vec<State>, StoppingError> {
        let t_end = non_negative("t", t_end)?;
        if n > MAX_SAMPLES {
            return Err(StoppingError::TooManySamples {
                n,
                max: MAX_SAMPLES,
            });
        }
        let step = if n > 1 { t_end / (n - 1) as f64 } else { 0.0 };
        (0..n).map(|i| self.state_at(step * i as f64)).collect()
    }

    /// The state at the stop: (t_b, x_b, v = 0) with the force just before it.
    pub fn stop_state(&self) -> State {
        let force = match self.resistance {
            Resistance::ConstantForce { f_t } => f_t,
            Resistance::SpringFriction { k, f_t } => k * self.x_b + f_t,
            Resistance::Spring { k }
            | Resistance::SpringViscous { k, .. }
            | Resistance::SpringQuadratic { k, .. } => k * self.x_b,
        };
        State {
            t: self.t_b,
            x: self.x_b,
            v: 0.0,
            a: -force / self.m,
            force,
        }
    }

    /// Speed on the braking stroke at compression 0 ≤ x ≤ x_b [m]; `None`
    /// outside (or for NaN).
    ///
    /// - Constant force, Eq. (4.10) corrected (errata B4): v² = v0² − 2(F_t/m) x.
    /// - Spring: v² = v0² − ω² x²; friction: v² = v0² − ω² x² − 2(F_t/m) x,
    ///   written as ω²(x_b − x)(x_b + x + 2F_t/k) so it stays accurate near x_b.
    /// - Quadratic: z(x) of A2 (see [`stop`]); with z(x_b) = 0 it is rewritten
    ///   as z = 2ω²(x_b − x)[x_b − (1 − R x_b)(x_b − x) φ(R(x_b − x))],
    ///   φ(d) = (eᵈ − 1 − d)/d², which has no cancellation for small R nor
    ///   near x_b. (The book's (4.59) v = v0 √(1 − 2ω² x/(R v0²)) is wrong.)
    /// - Viscous: no closed v(x); x(t) is inverted on [0, t_b] by Brent's method.
    pub fn v_of_x(&self, x: f64) -> Option<f64> {
        if !(x >= 0.0 && x <= self.x_b) {
            return None;
        }
        let d = self.x_b - x;
        let v2 = match &self.motion {
            Motion::Constant { decel } => 2.0 * decel * d,
            Motion::Spring { omega } => omega * omega * d * (self.x_b + x),
            Motion::Friction { omega, x_e } => omega * omega * d * (self.x_b + x + 2.0 * x_e),
            Motion::Quadratic { omega, r, .. } => {
                let yb = r * self.x_b;
                2.0 * omega * omega * d * (self.x_b - (1.0 - yb) * d * expm1_defect(r * d))
            }
            Motion::Viscous(vis) => {
                if x == 0.0 {
                    return Some(self.v0);
                }
                if d == 0.0 {
                    return Some(0.0);
                }
                let t = brent(|t| vis.x(t) - x, 0.0, self.t_b, 0.0, 200).ok()?;
                return Some(vis.v(t).max(0.0));
            }
        };
        Some(v2.max(0.0).sqrt())
    }

    /// Total resisting force on the braking stroke at compression x [N]
    /// (for F–x plots); `None` outside 0 ≤ x ≤ x_b.
    pub fn force_of_x(&self, x: f64) -> Option<f64> {
        let v = self.v_of_x(x)?;
        Some(match self.resistance {
            Resistance::ConstantForce { f_t } => f_t,
            Resistance::Spring { k } => k * x,
            Resistance::SpringFriction { k, f_t } => k * x + f_t,
            Resistance::SpringViscous { k, b } => k * x + b * v,
            Resistance::SpringQuadratic { k, r } => k * x + 0.5 * self.m * r * v * v,
        })
    }

    /// Remaining fraction of the kinetic energy at compression x,
    /// E_kin,v/E_kin,0 = (v/v0)², Eq. (4.62); `None` outside 0 ≤ x ≤ x_b.
    pub fn energy_fraction(&self, x: f64) -> Option<f64> {
        self.v_of_x(x).map(|v| (v / self.v0).powi(2))
    }

    /// Accepted steps of the numerical integration, forward and back (0 for
    /// the closed-form cases): an indicator of the cost of `stop`.
    pub fn integration_steps(&self) -> usize {
        match &self.motion {
            Motion::Quadratic { forward, back, .. } => forward.accepted + back.accepted,
            _ => 0,
        }
    }

    fn state(&self, t: f64) -> State {
        let m = self.m;
        let v0 = self.v0;
        if t > self.t_b && !self.rebounds {
            return State {
                t,
                x: self.x_b,
                v: 0.0,
                a: 0.0,
                force: 0.0,
            };
        }
        if let (Some(t_sep), Some(x_sep), Some(v_sep)) = (self.t_sep, self.x_sep, self.v_sep) {
            if t > t_sep {
                return State {
                    t,
                    x: x_sep + v_sep * (t - t_sep),
                    v: v_sep,
                    a: 0.0,
                    force: 0.0,
                };
            }
        }
        let (x, v, a) = match &self.motion {
            Motion::Constant { decel } => (v0 * t - 0.5 * decel * t * t, v0 - decel * t, -decel),
            Motion::Spring { omega } => {
                let (sn, cs) = (omega * t).sin_cos();
                let x = v0 / omega * sn;
                (x, v0 * cs, -omega * omega * x)
            }
            Motion::Friction { omega, x_e } => {
                let w2 = omega * omega;
                if t <= self.t_b {
                    let (sn, cs) = (omega * t).sin_cos();
                    let half = (0.5 * omega * t).sin();
                    let x = v0 / omega * sn - x_e * 2.0 * half * half;
                    (x, v0 * cs - x_e * omega * sn, -w2 * (x + x_e))
                } else {
                    // Friction now acts in +x: oscillation about x_e.
                    let (sn, cs) = (omega * (t - self.t_b)).sin_cos();
                    let amp = self.x_b - x_e;
                    let x = x_e + amp * cs;
                    (x, -amp * omega * sn, -w2 * (x - x_e))
                }
            }
            Motion::Viscous(vis) => {
                let (x, v) = (vis.x(t), vis.v(t));
                (x, v, -(2.0 * vis.n * v + vis.omega * vis.omega * x))
            }
            Motion::Quadratic {
                omega,
                r,
                forward,
                back,
            } => {
                let tau = omega * t;
                let sol = if tau <= forward.t { forward } else { back };
                let tau = tau.clamp(sol.t_start(), sol.t);
                let y = sol.sample(tau).unwrap_or(sol.y);
                let (x, v) = (y[0] * self.x_b, y[1] * v0);
                let a = -(omega * omega * x) - 0.5 * r * v * v.abs();
                (x, v, a)
            }
        };
        State {
            t,
            x,
            v,
            a,
            force: -m * a,
        }
    }
}

/// The viscous closed forms, Eqs. (4.45)–(4.53), for x(0) = 0, ẋ(0) = v0.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Viscous {
    v0: f64,
    n: f64,
    omega: f64,
    kind: ViscousKind,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum ViscousKind {
    Under {
        wd: f64,
    },
    Critical,
    /// α = √(N² − ω²); λ₁ = −ω²/(N + α) (slow), λ₂ = −(N + α) (fast).
    Over {
        alpha: f64,
        l1: f64,
        l2: f64,
    },
}

/// |δ − 1| below this counts as critical: only rounding separates them, and
/// the sub- and supercritical forms differ from (4.49) by O((δ − 1)) there.
const CRITICAL_BAND: f64 = 1e-12;

impl Viscous {
    fn new(m: f64, k: f64, b: f64, v0: f64) -> Self {
        let n = b / (2.0 * m);
        let omega = (k / m).sqrt();
        let delta = n / omega;
        let kind = if (delta - 1.0).abs() <= CRITICAL_BAND {
            ViscousKind::Critical
        } else if delta < 1.0 {
            ViscousKind::Under {
                wd: ((omega - n) * (omega + n)).sqrt(),
            }
        } else {
            let alpha = ((n - omega) * (n + omega)).sqrt();
            ViscousKind::Over {
                alpha,
                l1: -omega * omega / (n + alpha),
                l2: -(n + alpha),
            }
        };
        Viscous { v0, n, omega, kind }
    }

    fn regime(&self) -> Regime {
        match self.kind {
            ViscousKind::Under { .. } => Regime::Under,
            ViscousKind::Critical => Regime::Critical,
            ViscousKind::Over { .. } => Regime::Over,
        }
    }

    /// Eqs. (4.45), (4.49), (4.51); the supercritical form is evaluated as
    /// v0 (e^{λ₁t} − e^{λ₂t})/(2α) when α is not small, which avoids the
    /// overflow of sinh and the cancellation in N − α.
    fn x(&self, t: f64) -> f64 {
        let (v0, n) = (self.v0, self.n);
        match self.kind {
            ViscousKind::Under { wd } => v0 / wd * (-n * t).exp() * (wd * t).sin(),
            ViscousKind::Critical => v0 * t * (-n * t).exp(),
            ViscousKind::Over { alpha, l1, l2 } => {
                if alpha < 0.5 * n {
                    v0 * (-n * t).exp() * (alpha * t).sinh() / alpha
                } else {
                    v0 * ((l1 * t).exp_m1() - (l2 * t).exp_m1()) / (2.0 * alpha)
                }
            }
        }
    }

    /// Eqs. (4.50), (4.52) and the subcritical derivative of (4.45).
    fn v(&self, t: f64) -> f64 {
        let (v0, n) = (self.v0, self.n);
        match self.kind {
            ViscousKind::Under { wd } => {
                let (sn, cs) = (wd * t).sin_cos();
                v0 * (-n * t).exp() * (cs - n / wd * sn)
            }
            ViscousKind::Critical => v0 * (-n * t).exp() * (1.0 - n * t),
            ViscousKind::Over { alpha, l1, l2 } => {
                if alpha < 0.5 * n {
                    v0 * (-n * t).exp() * ((alpha * t).cosh() - n / alpha * (alpha * t).sinh())
                } else {
                    v0 * (l1 * (l1 * t).exp() - l2 * (l2 * t).exp()) / (2.0 * alpha)
                }
            }
        }
    }

    /// First ẋ = 0: atan2(ω₁, N)/ω₁, 1/N, atanh(α/N)/α. For α/N ≥ ½ the last
    /// is evaluated as ln((N + α)/ω)/α (the same value; atanh near 1 cancels).
    fn t_b(&self) -> f64 {
        match self.kind {
            ViscousKind::Under { wd } => wd.atan2(self.n) / wd,
            ViscousKind::Critical => 1.0 / self.n,
            ViscousKind::Over { alpha, .. } => {
                if alpha < 0.5 * self.n {
                    (alpha / self.n).atanh() / alpha
                } else {
                    ((self.n + alpha) / self.omega).ln() / alpha
                }
            }
        }
    }

    /// F = k x + b ẋ = −m ẍ. Every derivative of x is a damped sinusoid (or
    /// pair of exponentials) whose zeros are spaced by t_b: ẋ = 0 at t_b,
    /// ẍ = 0 at 2t_b, and the jerk vanishes at 3t_b − π/ω₁, which lies in
    /// (0, t_b) only for δ < ½. So F_max is the largest of b v0, k x_b and,
    /// for δ < ½, F at that instant.
    fn f_max(&self, m: f64, k: f64, t_b: f64, x_b: f64) -> f64 {
        let mut f = (2.0 * m * self.n * self.v0).max(k * x_b);
        if let ViscousKind::Under { wd } = self.kind {
            let t_j = 3.0 * t_b - std::f64::consts::PI / wd;
            if t_j > 0.0 && t_j < t_b {
                f = f.max(k * self.x(t_j) + 2.0 * m * self.n * self.v(t_j));
            }
        }
        f
    }
}

/// (eᵈ − 1 − d)/d², → ½ as d → 0 (series below 0.1, where the closed form cancels).
fn expm1_defect(d: f64) -> f64 {
    if d.abs() < 0.1 {
        let mut term = 0.5; // d^(n−2)/n! at n = 2
        let mut sum = 0.5;
        for n in 3..20 {
            term *= d / n as f64;
            sum += term;
        }
        sum
    } else {
        (d.exp_m1() - d) / (d * d)
    }
}

/// (1 − ln(1 + y)/y)/y = ½ − y/3 + y²/4 − …, → ½ as y → 0.
fn ln1p_defect(y: f64) -> f64 {
    if y < 0.1 {
        let mut sum = 0.0;
        let mut pow = 1.0;
        for j in 0..20 {
            let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
            sum += sign * pow / (j + 2) as f64;
            pow *= y;
        }
        sum
    } else {
        (y - y.ln_1p()) / (y * y)
    }
}

// ---------------------------------------------------------------------------
// Design questions (Sec. 4.1–4.3): the parameter that meets a limit.
// ---------------------------------------------------------------------------

/// Which element is designed, with its fixed parameters; the designed
/// parameter is F_t (constant force) or k (every spring case).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DesignCase {
    ConstantForce,
    Spring,
    /// Friction force F_t ≥ 0 fixed.
    SpringFriction {
        f_t: f64,
    },
    /// Damper constant b ≥ 0 fixed.
    SpringViscous {
        b: f64,
    },
    /// Damping constant R ≥ 0 fixed.
    SpringQuadratic {
        r: f64,
    },
}

/// A designed element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Design {
    /// The complete element, ready for [`stop`].
    pub resistance: Resistance,
    /// Public id of the designed parameter: `F_t` or `k`.
    pub parameter: &'static str,
    /// Its value [N or N/m].
    pub value: f64,
    /// Resulting stopping distance [m].
    pub x_b: f64,
    /// Resulting peak force [N].
    pub f_max: f64,
}

/// The element whose peak force equals `f_allow` [N] (input id `F_allow`),
/// and the stopping distance it needs.
///
/// Closed forms: constant force F_t = F_allow, x_b = m v0²/(2F_allow)
/// (Eq. 4.8); spring k = F_allow²/(m v0²), x_b = m v0²/F_allow (4.22–4.23);
/// friction x_b = m v0²/(F_t + F_allow), k = (F_allow − F_t)/x_b from the
/// energy balance (4.39)–(4.40) with k x_b + F_t = F_allow (needs
/// F_allow > F_t). Viscous and quadratic: Brent's method on ln k, bracketed
/// from the stiffness below which the damper's force at impact (b v0 or
/// ½ m R v0²) is the peak, so F_allow must exceed that force.
pub fn design_for_force(
    m: f64,
    v0: f64,
    case: DesignCase,
    f_allow: f64,
) -> Result<Design, StoppingError> {
    let m = positive("m", m)?;
    let v0 = positive("v0", v0)?;
    let f = positive("F_allow", f_allow)?;
    let mv2 = m * v0 * v0;
    match case {
        DesignCase::ConstantForce => finish(Design {
            resistance: Resistance::ConstantForce { f_t: f },
            parameter: "F_t",
            value: f,
            x_b: 0.5 * mv2 / f,
            f_max: f,
        }),
        DesignCase::Spring => finish(Design {
            resistance: Resistance::Spring { k: f * f / mv2 },
            parameter: "k",
            value: f * f / mv2,
            x_b: mv2 / f,
            f_max: f,
        }),
        DesignCase::SpringFriction { f_t } => {
            let f_t = non_negative("F_t", f_t)?;
            if f <= f_t {
                return Err(StoppingError::ForceNotAboveFriction { f_allow: f, f_t });
            }
            let x_b = mv2 / (f_t + f);
            let k = (f - f_t) / x_b;
            finish(Design {
                resistance: Resistance::SpringFriction { k, f_t },
                parameter: "k",
                value: k,
                x_b,
                f_max: f,
            })
        }
        DesignCase::SpringViscous { b } => {
            let b = non_negative("b", b)?;
            if b == 0.0 {
                return design_for_force(m, v0, DesignCase::Spring, f);
            }
            let f_start = b * v0;
            if f <= f_start {
                return Err(StoppingError::ForceNotAboveDamperStart {
                    f_allow: f,
                    f_start,
                });
            }
            // Below k = b²/m (δ ≥ ½) the peak is b v0 whatever k is.
            let k = solve_k(b * b / m, Grow::Up, "F_allow", |k| {
                let vis = Viscous::new(m, k, b, v0);
                let t_b = vis.t_b();
                vis.f_max(m, k, t_b, vis.x(t_b)) - f
            })?;
            design_viscous(m, v0, k, b)
        }
        DesignCase::SpringQuadratic { r } => {
            let r = non_negative("R", r)?;
            if r == 0.0 {
                return design_for_force(m, v0, DesignCase::Spring, f);
            }
            let f_start = 0.5 * m * r * v0 * v0;
            if f <= f_start {
                return Err(StoppingError::ForceNotAboveDamperStart {
                    f_allow: f,
                    f_start,
                });
            }
            // β = 1 at k = m R² v0²/2; for smaller k the peak is ½ m R v0².
            let k = solve_k(0.5 * m * (r * v0).powi(2), Grow::Up, "F_allow", |k| {
                quadratic_peak(m, v0, k, r).map_or(f64::NAN, |(_, f_max)| f_max - f)
            })?;
            design_quadratic(m, v0, k, r)
        }
    }
}

/// The element that stops the body exactly within `x_allow` [m] (input id
/// `x_allow`), and its peak force.
///
/// Closed forms: constant force F_t = m v0²/(2 x_allow) (Eq. 4.8); spring
/// k = m v0²/x_allow² (4.20); friction k = (m v0² − 2F_t x_allow)/x_allow²
/// from (4.39)–(4.40), impossible if F_t x_allow ≥ ½ m v0² (friction alone
/// stops the body sooner). Viscous: x_b falls with k from m v0/b (the damper
/// alone, reached only asymptotically) to 0, so x_allow < m v0/b is needed;
/// quadratic: x_b falls from ∞ to 0. Both by Brent's method on ln k,
/// bracketed below the undamped k = m v0²/x_allow² (damping only shortens
/// the stroke).
pub fn design_for_distance(
    m: f64,
    v0: f64,
    case: DesignCase,
    x_allow: f64,
) -> Result<Design, StoppingError> {
    let m = positive("m", m)?;
    let v0 = positive("v0", v0)?;
    let x = positive("x_allow", x_allow)?;
    let mv2 = m * v0 * v0;
    let k_spring = mv2 / (x * x);
    match case {
        DesignCase::ConstantForce => {
            let f_t = 0.5 * mv2 / x;
            finish(Design {
                resistance: Resistance::ConstantForce { f_t },
                parameter: "F_t",
                value: f_t,
                x_b: x,
                f_max: f_t,
            })
        }
        DesignCase::Spring => finish(Design {
            resistance: Resistance::Spring { k: k_spring },
            parameter: "k",
            value: k_spring,
            x_b: x,
            f_max: k_spring * x,
        }),
        DesignCase::SpringFriction { f_t } => {
            let f_t = non_negative("F_t", f_t)?;
            if f_t * x >= 0.5 * mv2 {
                return Err(StoppingError::FrictionStopsSooner {
                    x_allow: x,
                    x_friction: 0.5 * mv2 / f_t,
                });
            }
            let k = (mv2 - 2.0 * f_t * x) / (x * x);
            finish(Design {
                resistance: Resistance::SpringFriction { k, f_t },
                parameter: "k",
                value: k,
                x_b: x,
                f_max: k * x + f_t,
            })
        }
        DesignCase::SpringViscous { b } => {
            let b = non_negative("b", b)?;
            if b == 0.0 {
                return design_for_distance(m, v0, DesignCase::Spring, x);
            }
            let x_damper = m * v0 / b;
            if x >= x_damper {
                return Err(StoppingError::DamperStopsSooner {
                    x_allow: x,
                    x_damper,
                });
            }
            let k = solve_k(k_spring, Grow::Down, "x_allow", |k| {
                let vis = Viscous::new(m, k, b, v0);
                vis.x(vis.t_b()) - x
            })?;
            design_viscous(m, v0, k, b)
        }
        DesignCase::SpringQuadratic { r } => {
            let r = non_negative("R", r)?;
            if r == 0.0 {
                return design_for_distance(m, v0, DesignCase::Spring, x);
            }
            let k = solve_k(k_spring, Grow::Down, "x_allow", |k| {
                quadratic_peak(m, v0, k, r).map_or(f64::NAN, |(x_b, _)| x_b - x)
            })?;
            design_quadratic(m, v0, k, r)
        }
    }
}

/// x_b and F_max of the quadratic case in closed form (see [`stop`]).
fn quadratic_peak(m: f64, v0: f64, k: f64, r: f64) -> Option<(f64, f64)> {
    let omega = (k / m).sqrt();
    let x_b = v0 / omega * lambert_w0_branch_ratio(r * v0 / omega)?;
    Some((x_b, (0.5 * m * r * v0 * v0).max(k * x_b)))
}

/// The designed viscous element with its x_b and F_max from the closed forms.
fn design_viscous(m: f64, v0: f64, k: f64, b: f64) -> Result<Design, StoppingError> {
    let vis = Viscous::new(m, k, b, v0);
    let t_b = vis.t_b();
    let x_b = vis.x(t_b);
    let f_max = vis.f_max(m, k, t_b, x_b);
    finish(Design {
        resistance: Resistance::SpringViscous { k, b },
        parameter: "k",
        value: k,
        x_b,
        f_max,
    })
}

/// The designed quadratic element with its x_b and F_max from the closed forms.
fn design_quadratic(m: f64, v0: f64, k: f64, r: f64) -> Result<Design, StoppingError> {
    let (x_b, f_max) = quadratic_peak(m, v0, k, r).ok_or(StoppingError::OutOfRange)?;
    finish(Design {
        resistance: Resistance::SpringQuadratic { k, r },
        parameter: "k",
        value: k,
        x_b,
        f_max,
    })
}

fn finish(d: Design) -> Result<Design, StoppingError> {
    if [d.value, d.x_b, d.f_max]
        .iter()
        .all(|v| v.is_finite() && *v > 0.0)
    {
        Ok(d)
    } else {
        Err(StoppingError::OutOfRange)
    }
}

/// Direction in which to widen the bracket from the starting stiffness.
#[derive(Clone, Copy)]
enum Grow {
    /// g(k_start) < 0 and g grows with k.
    Up,
    /// g(k_start) ≤ 0 and g grows as k falls.
    Down,
}

/// Root of g(k) = 0 on a log scale: widen from `k_start` by factors of 4
/// until the sign changes, then Brent's method in ln k to ~1e-15.
fn solve_k(
    k_start: f64,
    grow: Grow,
    input: &'static str,
    mut g: impl FnMut(f64) -> f64,
) -> Result<f64, StoppingError> {
    let none = StoppingError::NoDesign { input };
    if !(k_start > 1e-300 && k_start < 1e300) {
        return Err(none);
    }
    let mut h = |s: f64| g(s.exp());
    let s0 = k_start.ln();
    let factor = match grow {
        Grow::Up => 4f64.ln(),
        Grow::Down => -(4f64.ln()),
    };
    let mut inner = s0;
    let mut outer = s0 + factor;
    // NaN (no result at that k) also widens the bracket.
    while h(outer).partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        inner = outer;
        outer += factor;
        if outer.abs() > 690.0 {
            return Err(none);
        }
    }
    let (lo, hi) = if inner < outer {
        (inner, outer)
    } else {
        (outer, inner)
    };
    brent(&mut h, lo, hi, 1e-15, 200)
        .map(f64::exp)
        .map_err(|_| none)
}

// ---------------------------------------------------------------------------
// Fig. 4.4: force courses that absorb the same energy within the same stroke.
// ---------------------------------------------------------------------------

/// Force course of Fig. 4.4 (curve letter in brackets).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProfileKind {
    /// (a) constant force E/x_b: CFE 1, the optimum.
    Constant,
    /// (b) falling linearly from 2E/x_b to 0 at x_b: CFE ½.
    Falling,
    /// (c) linear spring rising to 2E/x_b: CFE ½.
    Spring,
    /// (d) rising with x² to 3E/x_b: CFE ⅓.
    Quadratic,
}

impl ProfileKind {
    /// Public id: the curve letter of Fig. 4.4, `a` … `d`.
    pub fn id(&self) -> &'static str {
        match self {
            ProfileKind::Constant => "a",
            ProfileKind::Falling => "b",
            ProfileKind::Spring => "c",
            ProfileKind::Quadratic => "d",
        }
    }
}

/// One force course absorbing E within x_b.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Profile {
    pub kind: ProfileKind,
    /// Peak force [N].
    pub f_max: f64,
    /// Peak deceleration f_max/m [m/s²].
    pub a_max: f64,
    /// Crash force efficiency (E/x_b)/F_max, Eq. (4.11).
    pub cfe: f64,
    x_b: f64,
}

impl Profile {
    /// Force at compression 0 ≤ x ≤ x_b [m] (input id `x`).
    pub fn force_at(&self, x: f64) -> Result<f64, StoppingError> {
        let s = in_range("x", x, 0.0, self.x_b)? / self.x_b;
        Ok(self.f_max
            * match self.kind {
                ProfileKind::Constant => 1.0,
                ProfileKind::Falling => 1.0 - s,
                ProfileKind::Spring => s,
                ProfileKind::Quadratic => s * s,
            })
    }
}

/// The comparison of Fig. 4.4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comparison {
    /// Energy to absorb ½ m v0² [J].
    pub e: f64,
    /// Available stroke [m].
    pub x_b: f64,
    /// Lowest possible peak force E/x_b, reached by constant force [N].
    pub f_opt: f64,
    /// The corresponding deceleration [m/s²].
    pub a_opt: f64,
    /// Courses a–d.
    pub profiles: [Profile; 4],
}

/// Fig. 4.4: for the energy E = ½ m v0² absorbed within x_b [m] (input id
/// `x_b`), the peak forces of the four force courses, each ∫₀^{x_b} F dx = E.
/// Constant force is optimal (Sec. 4.1): any other course has the same mean
/// E/x_b and so a higher peak.
pub fn compare(m: f64, v0: f64, x_b: f64) -> Result<Comparison, StoppingError> {
    let m = positive("m", m)?;
    let v0 = positive("v0", v0)?;
    let x_b = positive("x_b", x_b)?;
    let e = 0.5 * m * v0 * v0;
    let f_opt = e / x_b;
    if !(f_opt.is_finite() && f_opt > 0.0 && (f_opt / m).is_finite()) {
        return Err(StoppingError::OutOfRange);
    }
    let profile = |kind, peak_factor: f64| Profile {
        kind,
        f_max: peak_factor * f_opt,
        a_max: peak_factor * f_opt / m,
        cfe: 1.0 / peak_factor,
        x_b,
    };
    Ok(Comparison {
        e,
        x_b,
        f_opt,
        a_opt: f_opt / m,
        profiles: [
            profile(ProfileKind::Constant, 1.0),
            profile(ProfileKind::Falling, 2.0),
            profile(ProfileKind::Spring, 2.0),
            profile(ProfileKind::Quadratic, 3.0),
        ],
    })
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        DAMPER_STOPS_SOONER = "error.stopping.damper_stops_sooner",
        DAMPING_TOO_STRONG = "error.stopping.damping_too_strong",
        FORCE_NOT_ABOVE_DAMPER_START = "error.stopping.force_not_above_damper_start",
        FORCE_NOT_ABOVE_FRICTION = "error.stopping.force_not_above_friction",
        FRICTION_STOPS_SOONER = "error.stopping.friction_stops_sooner",
        INTEGRATION = "error.stopping.integration",
        NO_DESIGN = "error.stopping.no_design",
        NO_STOP = "error.stopping.no_stop",
        TOO_MANY_SAMPLES = "error.stopping.too_many_samples",
    }
}
