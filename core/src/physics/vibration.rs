//! Chapter 7: vibration of a mass on a spring (free, damped, forced,
//! kinematically excited), beams and shafts, hysteresis and the dynamic
//! absorber. SI units; x is the displacement from the equilibrium position.
//!
//! Conventions (errata B6–B10, decisions D1, D4): the steady state of
//! m ẍ + b ẋ + k x = F0 sin Ωt is x = r sin(Ωt − φ) with the lag
//! φ = atan2(2δη, 1 − η²) ∈ [0, π]; δ (here `zeta`) = N/ω, η = Ω/ω.

use std::f64::consts::{FRAC_1_SQRT_2, PI};

use nalgebra::Complex;
use thiserror::Error;

pub use super::stopping::Regime;
use super::{non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, Message};

/// Errors of this module.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum VibrationError {
    Param(#[from] ParamError),
    OutOfRange,
}

impl Fault for VibrationError {
    fn input(&self) -> Option<&'static str> {
        match self {
            VibrationError::Param(e) => Some(e.input()),
            VibrationError::OutOfRange => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            VibrationError::Param(e) => e.message(),
            VibrationError::OutOfRange => Message::key(crate::physics::key::OUT_OF_RANGE),
        }
    }
}

display_as_message!(VibrationError);

fn checked(values: &[f64]) -> Result<(), VibrationError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(VibrationError::OutOfRange)
    }
}

/// A mass m on a spring k with a viscous damper b: m ẍ + b ẋ + k x = 0 (7.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillator {
    pub m: f64,
    pub k: f64,
    pub b: f64,
}

impl Oscillator {
    /// m > 0, k > 0, b ≥ 0.
    pub fn new(m: f64, k: f64, b: f64) -> Result<Self, VibrationError> {
        let o = Oscillator {
            m: positive("m", m)?,
            k: positive("k", k)?,
            b: non_negative("b", b)?,
        };
        checked(&[o.omega(), o.zeta()])?;
        Ok(o)
    }

    /// Natural circular frequency ω = √(k/m), Eq. (7.3).
    pub fn omega(&self) -> f64 {
        (self.k / self.m).sqrt()
    }

    /// Coefficient of damping N = b/(2m), Eq. (7.8).
    pub fn n(&self) -> f64 {
        self.b / (2.0 * self.m)
    }

    /// Damping ratio δ = N/ω, Eq. (7.11).
    pub fn zeta(&self) -> f64 {
        self.b / (2.0 * (self.k * self.m).sqrt())
    }

    pub fn regime(&self) -> Regime {
        let z = self.zeta();
        // Within 10⁻⁹ of δ = 1 the motion is critical: a damping typed to ten
        // digits can then reach it, and the critical solution differs from
        // the neighbouring ones by about |δ − 1|·(ωt)², far below what is shown.
        if (z - 1.0).abs() <= 1e-9 {
            Regime::Critical
        } else if z < 1.0 {
            Regime::Under
        } else {
            Regime::Over
        }
    }

    /// Damped circular frequency ω₁ = ω √(1 − δ²), Eq. (7.10); `None` unless under-damped.
    pub fn omega_d(&self) -> Option<f64> {
        (self.regime() == Regime::Under).then(|| self.omega() * (1.0 - self.zeta().powi(2)).sqrt())
    }

    /// Logarithmic decrement ln(x_i/x_{i+1}) = 2πN/ω₁ between successive
    /// peaks; `None` unless under-damped.
    pub fn log_dec(&self) -> Option<f64> {
        self.omega_d().map(|w1| 2.0 * PI * self.n() / w1)
    }

    /// Slowest exponential rate of the free motion, 1/s: N up to critical
    /// damping, ω²/(N + √(N² − ω²)) over-damped (the creeping root).
    pub fn decay_rate(&self) -> f64 {
        let (n, w) = (self.n(), self.omega());
        match self.regime() {
            Regime::Over => w * w / (n + (n - w).sqrt() * (n + w).sqrt()),
            Regime::Under | Regime::Critical => n,
        }
    }

    /// Time in which the envelope e^{−Nt} halves, ln 2/N; `None` without
    /// damping and where there is no oscillation to have an envelope.
    pub fn half_life(&self) -> Option<f64> {
        (self.b > 0.0 && self.regime() == Regime::Under).then(|| std::f64::consts::LN_2 / self.n())
    }

    /// The free motion from x(0) = x0, ẋ(0) = v0 (exact in every regime).
    pub fn free(&self, x0: f64, v0: f64) -> FreeMotion {
        let n = self.n();
        let w = self.omega();
        let shape = match self.regime() {
            Regime::Under => {
                let w1 = self.omega_d().unwrap_or(w);
                Shape::Under {
                    w1,
                    a: x0,
                    c: (v0 + n * x0) / w1,
                }
            }
            Regime::Critical => Shape::Critical {
                a: x0,
                c: v0 + n * x0,
            },
            Regime::Over => {
                let s = (n - w).sqrt() * (n + w).sqrt();
                // r1 = −N + s computed without cancellation.
                let r1 = -w * w / (n + s);
                let r2 = -n - s;
                Shape::Over {
                    r1,
                    r2,
                    a: (v0 - r2 * x0) / (r1 - r2),
                    c: (r1 * x0 - v0) / (r1 - r2),
                }
            }
        };
        FreeMotion { n, shape }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Shape {
    /// e^{−Nt} (a cos ω₁t + c sin ω₁t)
    Under { w1: f64, a: f64, c: f64 },
    /// e^{−Nt} (a + c t)
    Critical { a: f64, c: f64 },
    /// a e^{r1 t} + c e^{r2 t}
    Over { r1: f64, r2: f64, a: f64, c: f64 },
}

/// Free motion of an oscillator, Eqs. (7.5), (7.9) and the critical and
/// over-damped solutions of (7.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeMotion {
    n: f64,
    shape: Shape,
}

/// e^{(σ + iω)t} as (re, im) at t = t_end·i/n, i = 0…n: one complex
/// multiplication per step from the last, computed afresh every 64 steps,
/// so that the rounding of at most 64 products (about 10⁻¹⁴) is all the
/// error. A curve of 1500 instants then costs about 75 calls of the browser’s
/// exp, cos and sin instead of 4500.
fn exp_on_grid(sigma: f64, omega: f64, t_end: f64, n: usize) -> impl Iterator<Item = (f64, f64)> {
    const FRESH_EVERY: usize = 64;
    let n = n.max(1);
    let exact = move |t: f64| {
        let e = (sigma * t).exp();
        let (sin, cos) = (omega * t).sin_cos();
        (e * cos, e * sin)
    };
    let step = exact(t_end / n as f64);
    let mut z = (1.0, 0.0);
    (0..=n).map(move |i| {
        z = if i % FRESH_EVERY == 0 {
            exact(t_end * i as f64 / n as f64)
        } else {
            (z.0 * step.0 - z.1 * step.1, z.0 * step.1 + z.1 * step.0)
        };
        z
    })
}

/// The instants t_end·i/n, i = 0…n.
fn instants(t_end: f64, n: usize) -> impl Iterator<Item = f64> {
    let n = n.max(1);
    (0..=n).map(move |i| t_end * i as f64 / n as f64)
}

impl FreeMotion {
    /// Displacement x(t), m.
    pub fn x(&self, t: f64) -> f64 {
        match self.shape {
            Shape::Under { w1, a, c } => {
                (-self.n * t).exp() * (a * (w1 * t).cos() + c * (w1 * t).sin())
            }
            Shape::Critical { a, c } => (-self.n * t).exp() * (a + c * t),
            Shape::Over { r1, r2, a, c } => a * (r1 * t).exp() + c * (r2 * t).exp(),
        }
    }

    /// x(t) at t = t_end·i/n, i = 0…n, m (as [`FreeMotion::x`], for a plot).
    pub fn x_on_grid(&self, t_end: f64, n: usize) -> Vec<f64> {
        match self.shape {
            Shape::Under { w1, a, c } => exp_on_grid(-self.n, w1, t_end, n)
                .map(|(cos, sin)| a * cos + c * sin)
                .collect(),
            Shape::Critical { a, c } => exp_on_grid(-self.n, 0.0, t_end, n)
                .zip(instants(t_end, n))
                .map(|((e, _), t)| e * (a + c * t))
                .collect(),
            Shape::Over { r1, r2, a, c } => exp_on_grid(r1, 0.0, t_end, n)
                .zip(exp_on_grid(r2, 0.0, t_end, n))
                .map(|((e1, _), (e2, _))| a * e1 + c * e2)
                .collect(),
        }
    }

    /// Velocity ẋ(t), m/s.
    pub fn v(&self, t: f64) -> f64 {
        let e = (-self.n * t).exp();
        match self.shape {
            Shape::Under { w1, a, c } => {
                let (s, co) = (w1 * t).sin_cos();
                e * ((c * w1 - self.n * a) * co - (a * w1 + self.n * c) * s)
            }
            Shape::Critical { a, c } => e * (c - self.n * (a + c * t)),
            Shape::Over { r1, r2, a, c } => a * r1 * (r1 * t).exp() + c * r2 * (r2 * t).exp(),
        }
    }

    /// Amplitude C of x = C e^{−Nt} sin(ω₁t + φ₀), Eqs. (7.5), (7.9); `None` unless oscillating.
    pub fn amplitude(&self) -> Option<f64> {
        match self.shape {
            Shape::Under { a, c, .. } => Some(a.hypot(c)),
            _ => None,
        }
    }

    /// Phase φ₀ of x = C e^{−Nt} sin(ω₁t + φ₀), rad in (−π, π]; `None` unless oscillating.
    pub fn phase(&self) -> Option<f64> {
        match self.shape {
            Shape::Under { a, c, .. } => Some(a.atan2(c)),
            _ => None,
        }
    }

    /// The decay envelope C e^{−Nt}; `None` unless oscillating.
    pub fn envelope(&self, t: f64) -> Option<f64> {
        self.amplitude().map(|c| c * (-self.n * t).exp())
    }
}

/// Undamped free vibration with the spring's own mass: one third of the
/// spring mass m_s is added to m (remark in 7.1, the Rayleigh result for a
/// helical spring). Returns the oscillator.
pub fn with_spring_mass(m: f64, k: f64, m_s: f64) -> Result<Oscillator, VibrationError> {
    let m_s = non_negative("m_s", m_s)?;
    let m = positive("m", m)?;
    Oscillator::new(m + m_s / 3.0, k, 0.0)
}

/// Relative amplitude ξ = r/r_st, Eq. (7.24) (infinite at η = 1 without damping).
pub fn xi(eta: f64, zeta: f64) -> f64 {
    1.0 / ((1.0 - eta * eta).powi(2) + (2.0 * zeta * eta).powi(2)).sqrt()
}

/// Phase lag of the response behind the force, φ = atan2(2δη, 1 − η²) ∈ [0, π]
/// (Eq. (7.25) corrected, errata B6, decision D1). Undamped: 0 below, π above
/// resonance, π/2 at η = 1.
pub fn phase_lag(eta: f64, zeta: f64) -> f64 {
    if zeta == 0.0 {
        return match eta.partial_cmp(&1.0) {
            Some(std::cmp::Ordering::Less) => 0.0,
            Some(std::cmp::Ordering::Equal) => PI / 2.0,
            _ => PI,
        };
    }
    (2.0 * zeta * eta).atan2(1.0 - eta * eta)
}

/// Transmissibility ξ_R = R0/F0, Eq. (7.39); also the absolute
/// transmissibility of kinematic excitation (decision D4).
pub fn xi_r(eta: f64, zeta: f64) -> f64 {
    (1.0 + (2.0 * zeta * eta).powi(2)).sqrt() * xi(eta, zeta)
}

/// Tuning at the peak of the resonance curve, η_p = √(1 − 2δ²), Eq. (7.30);
/// `None` for δ ≥ 1/√2 (no peak).
pub fn eta_peak(zeta: f64) -> Option<f64> {
    (zeta < FRAC_1_SQRT_2).then(|| (1.0 - 2.0 * zeta * zeta).sqrt())
}

/// Height of the peak, ξ_max = 1/(2δ√(1 − δ²)), Eq. (7.31); `None` without a
/// peak or without damping (infinite).
pub fn xi_max(zeta: f64) -> Option<f64> {
    (zeta > 0.0 && zeta < FRAC_1_SQRT_2).then(|| 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt()))
}

/// Forced vibration m ẍ + b ẋ + k x = F0 sin Ωt, Eq. (7.12).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forced {
    pub osc: Oscillator,
    pub f0: f64,
    pub big_omega: f64,
}

impl Forced {
    /// F0 > 0, Ω ≥ 0.
    pub fn new(osc: Oscillator, f0: f64, big_omega: f64) -> Result<Self, VibrationError> {
        Ok(Forced {
            osc,
            f0: positive("F0", f0)?,
            big_omega: non_negative("Omega", big_omega)?,
        })
    }

    /// Tuning η = Ω/ω, Eq. (7.20).
    pub fn eta(&self) -> f64 {
        self.big_omega / self.osc.omega()
    }

    /// Static deflection r_st = F0/k, Eq. (7.23).
    pub fn r_st(&self) -> f64 {
        self.f0 / self.osc.k
    }

    /// Undamped resonance: the amplitude grows without bound (7.28). Within
    /// |η − 1| < 1e-6 (e.g. Ω typed to 7 digits) the steady amplitude
    /// r_st/|1 − η²| would exceed 10⁵ r_st and only be reached after 10⁶
    /// periods, so the motion is the resonant growth of (7.28).
    pub fn unbounded(&self) -> bool {
        self.osc.b == 0.0 && (self.eta() - 1.0).abs() < 1e-6
    }

    /// ξ, Eq. (7.24).
    pub fn xi(&self) -> f64 {
        xi(self.eta(), self.osc.zeta())
    }

    /// Steady amplitude r = ξ r_st, Eq. (7.18).
    pub fn r(&self) -> f64 {
        self.xi() * self.r_st()
    }

    /// Lag φ ∈ [0, π] (7.25 corrected).
    pub fn phi(&self) -> f64 {
        phase_lag(self.eta(), self.osc.zeta())
    }

    /// ξ_R, Eq. (7.39).
    pub fn xi_r(&self) -> f64 {
        xi_r(self.eta(), self.osc.zeta())
    }

    /// Amplitude of the force into the foundation R0 = F0 ξ_R, Eq. (7.37).
    pub fn r0(&self) -> f64 {
        self.f0 * self.xi_r()
    }

    /// Lag of the transmitted force R = k x + b ẋ behind the exciting force,
    /// φ − arctan(2δη) (errata B7: (7.36) omits the response phase).
    pub fn phi_r(&self) -> f64 {
        self.phi() - (2.0 * self.osc.zeta() * self.eta()).atan()
    }

    /// Work dissipated per cycle in the steady state, W = π F0 r sin φ, Eq. (7.60).
    pub fn dissipated_per_cycle(&self) -> f64 {
        PI * self.f0 * self.r() * self.phi().sin()
    }

    /// Steady state x_p(t) = r sin(Ωt − φ); at undamped resonance the
    /// particular solution −(a_p/2ω) t cos ωt of (7.28)–(7.29).
    pub fn steady(&self, t: f64) -> f64 {
        self.steady_state().x(t)
    }

    /// The steady state with its amplitude and lag worked out once, for
    /// evaluating it at many instants.
    pub fn steady_state(&self) -> SteadyState {
        if self.unbounded() {
            SteadyState::Resonant {
                growth: self.resonant_growth(1.0),
                omega: self.osc.omega(),
            }
        } else {
            SteadyState::Harmonic {
                r: self.r(),
                phi: self.phi(),
                big_omega: self.big_omega,
            }
        }
    }

    /// Growth of the amplitude at undamped resonance, a_p t/(2ω), Eq. (7.29).
    pub fn resonant_growth(&self, t: f64) -> f64 {
        self.f0 / self.osc.m / (2.0 * self.osc.omega()) * t
    }

    /// The motion from rest, x(0) = ẋ(0) = 0 ([`Forced::from_start`]).
    pub fn from_rest(&self) -> ForcedMotion {
        self.from_start(0.0, 0.0)
    }

    /// The motion from x(0) = x0, ẋ(0) = v0, Eqs. (7.15) and (7.21): the
    /// steady state x_p plus the free motion x_h of (7.16) that makes up the
    /// difference at the start, x_h(0) = x0 − x_p(0), ẋ_h(0) = v0 − ẋ_p(0);
    /// exact in every regime of damping.
    pub fn from_start(&self, x0: f64, v0: f64) -> ForcedMotion {
        let steady = self.steady_state();
        let (x_p0, v_p0) = steady.start();
        ForcedMotion {
            steady,
            transient: self.osc.free(x0 - x_p0, v0 - v_p0),
        }
    }
}

/// The steady state of a forced oscillator, Eqs. (7.18), (7.25) and (7.28).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SteadyState {
    /// r sin(Ωt − φ)
    Harmonic { r: f64, phi: f64, big_omega: f64 },
    /// −(a_p/2ω) t cos ωt at undamped resonance; `growth` = a_p/2ω, m/s.
    Resonant { growth: f64, omega: f64 },
}

impl SteadyState {
    /// Displacement x_p(t), m.
    pub fn x(&self, t: f64) -> f64 {
        match *self {
            SteadyState::Harmonic { r, phi, big_omega } => r * (big_omega * t - phi).sin(),
            SteadyState::Resonant { growth, omega } => -growth * t * (omega * t).cos(),
        }
    }

    /// x_p(t) at t = t_end·i/n, i = 0…n, m (as [`SteadyState::x`], for a plot).
    pub fn x_on_grid(&self, t_end: f64, n: usize) -> Vec<f64> {
        match *self {
            SteadyState::Harmonic { r, phi, big_omega } => {
                let (sin_phi, cos_phi) = phi.sin_cos();
                exp_on_grid(0.0, big_omega, t_end, n)
                    .map(|(cos, sin)| r * (sin * cos_phi - cos * sin_phi))
                    .collect()
            }
            SteadyState::Resonant { growth, omega } => exp_on_grid(0.0, omega, t_end, n)
                .zip(instants(t_end, n))
                .map(|((cos, _), t)| -growth * t * cos)
                .collect(),
        }
    }

    /// x_p(0), m, and ẋ_p(0), m/s.
    fn start(&self) -> (f64, f64) {
        match *self {
            SteadyState::Harmonic { r, phi, big_omega } => {
                (-r * phi.sin(), r * big_omega * phi.cos())
            }
            SteadyState::Resonant { growth, .. } => (0.0, -growth),
        }
    }
}

/// Motion of a forced oscillator from a start: steady state plus transient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcedMotion {
    pub steady: SteadyState,
    /// The free motion that starts at x0 − x_p(0), v0 − ẋ_p(0).
    pub transient: FreeMotion,
}

impl ForcedMotion {
    /// Displacement x(t), m.
    pub fn x(&self, t: f64) -> f64 {
        self.steady.x(t) + self.transient.x(t)
    }
}

/// Vehicle on a wavy road (Sec. 7.5, decision D4): a body m on a spring k and
/// damper b whose lower end follows y1 = a sin Ωt, Ω = πv/L (7.41).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Road {
    pub osc: Oscillator,
    /// Road amplitude (half the peak-to-peak height), m.
    pub a: f64,
    /// Half wavelength, m.
    pub l: f64,
    /// Speed, m/s.
    pub v: f64,
}

impl Road {
    pub fn new(osc: Oscillator, a: f64, l: f64, v: f64) -> Result<Self, VibrationError> {
        Ok(Road {
            osc,
            a: positive("a", a)?,
            l: positive("L", l)?,
            v: non_negative("v", v)?,
        })
    }

    /// Ω = πv/L, Eq. (7.41).
    pub fn big_omega(&self) -> f64 {
        PI * self.v / self.l
    }

    pub fn eta(&self) -> f64 {
        self.big_omega() / self.osc.omega()
    }

    /// Speed at resonance, v = ωL/π.
    pub fn resonant_speed(&self) -> f64 {
        self.osc.omega() * self.l / PI
    }

    /// Absolute transmissibility y0/a = √(1 + (2δη)²)/√((1 − η²)² + (2δη)²) (D4).
    pub fn t_abs(&self) -> f64 {
        xi_r(self.eta(), self.osc.zeta())
    }

    /// Body amplitude y0 = a T_abs.
    pub fn y0(&self) -> f64 {
        self.a * self.t_abs()
    }

    /// Body amplitude at speed v.
    pub fn y0_at(&self, v: f64) -> f64 {
        let eta = PI * v / self.l / self.osc.omega();
        self.a * xi_r(eta, self.osc.zeta())
    }

    /// The book's undamped signed amplitude a/(1 − η²), Eq. (7.44) (negative:
    /// opposite phase to the road).
    pub fn y0_signed(&self) -> f64 {
        self.a / (1.0 - self.eta().powi(2))
    }

    /// Amplitude of the spring stroke y − y1: a η² ξ.
    pub fn z0(&self) -> f64 {
        let eta = self.eta();
        self.a * eta * eta * xi(eta, self.osc.zeta())
    }

    /// Lag of the body behind the road, atan2(2δη³, 1 − η² + (2δη)²) ∈ [0, π].
    pub fn phi(&self) -> f64 {
        let (eta, z) = (self.eta(), self.osc.zeta());
        if z == 0.0 {
            return phase_lag(eta, 0.0);
        }
        (2.0 * z * eta.powi(3)).atan2(1.0 - eta * eta + (2.0 * z * eta).powi(2))
    }

    /// Amplitude of the body's acceleration Ω² y0.
    pub fn acc0(&self) -> f64 {
        self.big_omega().powi(2) * self.y0()
    }
}

/// Stiffness of a simply supported beam loaded at mid-span, k = 48EJ/l³, Eq. (7.47).
pub fn beam_stiffness(e: f64, j: f64, l: f64) -> Result<f64, VibrationError> {
    let k = 48.0 * positive("E", e)? * positive("J", j)? / positive("l", l)?.powi(3);
    checked(&[k])?;
    Ok(k)
}

/// Shaft with an eccentric disc (Secs. 7.7–7.8): mass m, bending stiffness k,
/// eccentricity e, speed Ω.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shaft {
    pub m: f64,
    pub k: f64,
    pub e: f64,
    pub big_omega: f64,
}

impl Shaft {
    pub fn new(m: f64, k: f64, e: f64, big_omega: f64) -> Result<Self, VibrationError> {
        Ok(Shaft {
            m: positive("m", m)?,
            k: positive("k", k)?,
            e: non_negative("e", e)?,
            big_omega: non_negative("Omega", big_omega)?,
        })
    }

    /// Critical speed Ω_c = √(k/m), Eq. (7.53).
    pub fn critical(&self) -> f64 {
        (self.k / self.m).sqrt()
    }

    /// Deflection δ = e/((ω/Ω)² − 1) = e η²/(1 − η²), Eq. (7.56); infinite at Ω = Ω_c.
    pub fn delta(&self) -> f64 {
        let eta2 = (self.big_omega / self.critical()).powi(2);
        self.e * eta2 / (1.0 - eta2)
    }

    /// Deflection per eccentricity δ/e at tuning η.
    pub fn delta_ratio(eta: f64) -> f64 {
        eta * eta / (1.0 - eta * eta)
    }

    /// Distance of the centroid from the bearing axis y = e + δ = e/(1 − η²).
    pub fn centroid(&self) -> f64 {
        self.e + self.delta()
    }

    /// Force bending the shaft, k δ (= m (e + δ) Ω², Eqs. (7.54)–(7.55)).
    pub fn shaft_force(&self) -> f64 {
        self.k * self.delta()
    }

    /// Unbalance force of a rigid rotor, m e Ω² (centrifugal force, cf. (7.51)).
    pub fn rigid_unbalance(&self) -> f64 {
        self.m * self.e * self.big_omega.powi(2)
    }
}

/// Work of a harmonic force F0 sin ωt per cycle on x0 sin(ωt − φ):
/// W = π F0 x0 sin φ, Eq. (7.60).
pub fn hysteresis_work(f0: f64, x0: f64, phi: f64) -> Result<f64, VibrationError> {
    let phi = super::in_range("phi", phi, 0.0, PI)?;
    // sin φ as sin(π − φ) above π/2, so that φ = 180° (π in f64 lies a hair
    // below the true π) gives no work, not a dust of 10⁻¹⁶.
    let sin = if phi > 0.5 * PI {
        (PI - phi).sin()
    } else {
        phi.sin()
    };
    let w = PI * positive("F0", f0)? * positive("x0", x0)? * sin;
    checked(&[w])?;
    Ok(w)
}

/// Dynamic absorber (Sec. 7.11): body 1 (m1, k1 to the ground) carries
/// body 2 (m2, k2, optional damper b2 between them); force F0 sin Ωt on body 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Absorber {
    pub m1: f64,
    pub k1: f64,
    pub m2: f64,
    pub k2: f64,
    pub b2: f64,
    pub f0: f64,
}

impl Absorber {
    pub fn new(
        m1: f64,
        k1: f64,
        m2: f64,
        k2: f64,
        b2: f64,
        f0: f64,
    ) -> Result<Self, VibrationError> {
        Ok(Absorber {
            m1: positive("m1", m1)?,
            k1: positive("k1", k1)?,
            m2: positive("m2", m2)?,
            k2: positive("k2", k2)?,
            b2: non_negative("b2", b2)?,
            f0: positive("F0", f0)?,
        })
    }

    /// The absorber's own frequency √(k2/m2), where body 1 stands still
    /// without damping, Eq. (7.68) (errata B10).
    pub fn tuned(&self) -> f64 {
        (self.k2 / self.m2).sqrt()
    }

    /// Natural frequencies of the undamped pair, Eq. (7.79) with (7.71).
    pub fn natural(&self) -> (f64, f64) {
        two_dof_frequencies(self.m1, self.k1, self.m2, self.k2)
    }

    /// Static deflection of body 1, F0/k1.
    pub fn a1_static(&self) -> f64 {
        self.f0 / self.k1
    }

    /// Undamped signed amplitudes (A1, A2) at Ω, Eqs. (7.66)–(7.67)
    /// (infinite at a natural frequency).
    pub fn undamped(&self, w: f64) -> (f64, f64) {
        let w2 = w * w;
        let d2 = self.k2 - self.m2 * w2;
        let det = (self.k1 - self.m1 * w2) * d2 - self.k2 * self.m2 * w2;
        (self.f0 * d2 / det, self.f0 * self.k2 / det)
    }

    /// Amplitudes |A1|, |A2| at Ω with the damper b2 (complex steady state).
    pub fn damped(&self, w: f64) -> (f64, f64) {
        let (x1, x2) = self.complex(w);
        (x1.norm(), x2.norm())
    }

    /// The complex amplitudes X1, X2 of x = Im(X e^{iΩt}) under F0 sin Ωt on
    /// body 1: (7.64)–(7.65) with the damper, Z2 = k2 − m2Ω² + iΩb2,
    /// det = (k1 + k2 − m1Ω² + iΩb2)·Z2 − (k2 + iΩb2)², X1 = F0 Z2/det,
    /// X2 = F0 (k2 + iΩb2)/det (real and (7.66)–(7.67) for b2 = 0).
    pub fn complex(&self, w: f64) -> (Complex<f64>, Complex<f64>) {
        let w2 = w * w;
        let coupling = Complex::new(self.k2, w * self.b2);
        let z2 = Complex::new(self.k2 - self.m2 * w2, w * self.b2);
        let z1 = Complex::new(self.k1 + self.k2 - self.m1 * w2, w * self.b2);
        let det = z1 * z2 - coupling * coupling;
        (z2 * self.f0 / det, coupling * self.f0 / det)
    }

    /// The lags φ1, φ2 of the bodies behind the force, −arg X in [0, 2π)
    /// (as the network calculator's): without damping 0 or π, the sign of
    /// (7.66)–(7.67); body 2 lags by more than π above the second resonance.
    pub fn phases(&self, w: f64) -> (f64, f64) {
        let (x1, x2) = self.complex(w);
        (super::network::lag(x1), super::network::lag(x2))
    }

    /// Mass ratio μ = m2/m1.
    pub fn mu(&self) -> f64 {
        self.m2 / self.m1
    }

    /// Den Hartog's optimum: absorber frequency √(k2/m2) = ω1/(1 + μ) with
    /// ω1 = √(k1/m1), returned as the optimum k2.
    pub fn den_hartog_k2(&self) -> f64 {
        let w = (self.k1 / self.m1).sqrt() / (1.0 + self.mu());
        self.m2 * w * w
    }

    /// Den Hartog's optimum damping ratio ζ = b2/(2 m2 ω1) = √(3μ/(8(1 + μ)³)),
    /// ω1 = √(k1/m1).
    pub fn den_hartog_zeta(&self) -> f64 {
        let mu = self.mu();
        (3.0 * mu / (8.0 * (1.0 + mu).powi(3))).sqrt()
    }

    /// The optimum damper b2 = 2 m2 ω1 ζ_opt.
    pub fn den_hartog_b2(&self) -> f64 {
        2.0 * self.m2 * (self.k1 / self.m1).sqrt() * self.den_hartog_zeta()
    }

    /// Peak |A1| with the optimum tuning and damping, (F0/k1) √(1 + 2/μ).
    pub fn den_hartog_peak(&self) -> f64 {
        self.a1_static() * (1.0 + 2.0 / self.mu()).sqrt()
    }

    /// Frequencies of Den Hartog's two fixed points (where |A1| does not depend on b2),
    /// the roots of η⁴ − 2η²(1 + g² + μg²)/(2 + μ) + 2g²/(2 + μ) = 0 with
    /// η = Ω/ω1, g = ω_a/ω1.
    pub fn fixed_points(&self) -> (f64, f64) {
        let w1 = (self.k1 / self.m1).sqrt();
        let g2 = self.tuned().powi(2) / (w1 * w1);
        let mu = self.mu();
        let p = (1.0 + g2 + mu * g2) / (2.0 + mu);
        let q = 2.0 * g2 / (2.0 + mu);
        let disc = (p * p - q).max(0.0).sqrt();
        // The smaller root without cancellation.
        let hi = p + disc;
        (w1 * (q / hi).sqrt(), w1 * hi.sqrt())
    }
}

/// Natural frequencies (ω1 ≤ ω2) of m1 on k1 to the ground with m2 on k2
/// attached to m1, Eq. (7.79) with a = (k1 + k2)/m1, b = k2/m1, c = k2/m2 (7.71).
pub fn two_dof_frequencies(m1: f64, k1: f64, m2: f64, k2: f64) -> (f64, f64) {
    let a = (k1 + k2) / m1;
    let b = k2 / m1;
    let c = k2 / m2;
    let half = (a + c) / 2.0;
    let disc = (half * half - c * (a - b)).max(0.0).sqrt();
    let hi = half + disc;
    // ω1² = c(a − b)/ω2² avoids the cancellation in half − disc.
    ((c * (a - b) / hi).sqrt(), hi.sqrt())
}
