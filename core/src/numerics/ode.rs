//! Adaptive Dormand–Prince 5(4) integrator (Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, the DOPRI5 scheme) for y' = f(t, y) with y ∈ ℝᴺ.
//!
//! - Error control per component: |err_i| ≤ atol + rtol·max(|y_i|, |y_new,i|)
//!   in the RMS norm, with Hairer's PI step-size controller.
//! - Dense output: the standard 4th-order continuous extension of DOPRI5.
//!   Accepted steps can be kept, so the solution can be sampled anywhere later
//!   at the cost of one polynomial evaluation.
//! - Event location: integration stops where a user function g(t, y) crosses
//!   zero in a chosen direction; the crossing is located on the dense output
//!   by Brent's method to machine precision in t (the result is then as
//!   accurate as the dense output, ≈ the tolerance).
//!
//! Forward integration only (t_end > t0).

use thiserror::Error;

use crate::message::{display_as_message, message, Message};

use super::roots::brent;

/// Tolerances and limits of one integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Relative tolerance (> 0).
    pub rtol: f64,
    /// Absolute tolerance (> 0), in the units of y.
    pub atol: f64,
    /// First step; `None` estimates it from f (Hairer's `hinit`).
    pub h_init: Option<f64>,
    /// Largest step allowed (also bounds how far apart two sign changes of
    /// the event function may be and still be seen).
    pub h_max: f64,
    /// Accepted + rejected steps before giving up.
    pub max_steps: usize,
    /// Keep the dense-output polynomials of all accepted steps.
    pub keep_steps: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-10,
            atol: 1e-12,
            h_init: None,
            h_max: f64::INFINITY,
            max_steps: 100_000,
            keep_steps: true,
        }
    }
}

/// Direction of a zero crossing of the event function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// From negative to non-negative.
    Rising,
    /// From positive to non-positive.
    Falling,
    /// Either way.
    Either,
}

impl Direction {
    fn crossed(self, before: f64, after: f64) -> bool {
        let rising = before < 0.0 && after >= 0.0;
        let falling = before > 0.0 && after <= 0.0;
        match self {
            Direction::Rising => rising,
            Direction::Falling => falling,
            Direction::Either => rising || falling,
        }
    }
}

/// Why an integration failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OdeError {
    /// A setting out of its range (its name).
    InvalidOptions(&'static str),
    StepTooSmall {
        t: f64,
    },
    TooManySteps {
        t: f64,
        max_steps: usize,
    },
    NonFinite {
        t: f64,
    },
}

impl OdeError {
    /// What went wrong, as a key of the language tables and its arguments.
    pub fn message(&self) -> Message {
        match *self {
            OdeError::InvalidOptions(setting) => message!(key::INVALID_OPTIONS, setting),
            OdeError::StepTooSmall { t } => message!(key::STEP_TOO_SMALL, t),
            OdeError::TooManySteps { t, max_steps } => {
                message!(key::TOO_MANY_STEPS, max_steps, t)
            }
            OdeError::NonFinite { t } => message!(key::NON_FINITE, t),
        }
    }
}

display_as_message!(OdeError);

/// One accepted step [t, t + h] with its dense-output polynomial.
#[derive(Debug, Clone, PartialEq)]
pub struct DenseStep<const N: usize> {
    t: f64,
    h: f64,
    r: [[f64; N]; 5],
}

impl<const N: usize> DenseStep<N> {
    /// Start of the step.
    pub fn t_start(&self) -> f64 {
        self.t
    }

    /// End of the step.
    pub fn t_end(&self) -> f64 {
        self.t + self.h
    }

    /// The continuous extension y(t) (4th order, exact at both ends).
    pub fn eval(&self, t: f64) -> [f64; N] {
        let s = (t - self.t) / self.h;
        let s1 = 1.0 - s;
        let r = &self.r;
        let mut y = [0.0; N];
        for i in 0..N {
            y[i] = r[0][i] + s * (r[1][i] + s1 * (r[2][i] + s * (r[3][i] + s1 * r[4][i])));
        }
        y
    }
}

/// Result of an integration.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution<const N: usize> {
    /// Where the integration ended: t_end, or the event time.
    pub t: f64,
    /// State at `t`.
    pub y: [f64; N],
    /// True if the integration ended at an event.
    pub event: bool,
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Evaluations of f.
    pub evaluations: usize,
    t0: f64,
    y0: [f64; N],
    steps: Vec<DenseStep<N>>,
}

impl<const N: usize> Solution<N> {
    /// Start of the integration.
    pub fn t_start(&self) -> f64 {
        self.t0
    }

    /// The kept steps (empty unless `Options::keep_steps`).
    pub fn steps(&self) -> &[DenseStep<N>] {
        &self.steps
    }

    /// y(t) from the dense output for t in [t_start, t]; `None` outside, or
    /// inside if the steps were not kept.
    pub fn sample(&self, t: f64) -> Option<[f64; N]> {
        if t == self.t0 {
            return Some(self.y0);
        }
        if t == self.t {
            return Some(self.y);
        }
        if !(t > self.t0 && t < self.t) {
            return None;
        }
        let i = self.steps.partition_point(|s| s.t <= t);
        self.steps.get(i.checked_sub(1)?).map(|s| s.eval(t))
    }
}

/// Integrates y' = f(t, y) from (t0, y0) to t_end.
pub fn solve<const N: usize, F>(
    f: F,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    options: &Options,
) -> Result<Solution<N>, OdeError>
where
    F: FnMut(f64, &[f64; N]) -> [f64; N],
{
    let mut f = f;
    run(&mut f, t0, y0, t_end, options, None)
}

/// Integrates y' = f(t, y) from (t0, y0) until g(t, y) crosses zero in
/// `direction`, or until `t_max` (then `Solution::event` is false).
///
/// A zero of g at t0 itself is not an event. Two crossings within one step
/// cancel and are missed; bound the step with `Options::h_max` if g can
/// oscillate faster than the solution.
pub fn solve_until<const N: usize, F, G>(
    f: F,
    t0: f64,
    y0: [f64; N],
    t_max: f64,
    options: &Options,
    g: G,
    direction: Direction,
) -> Result<Solution<N>, OdeError>
where
    F: FnMut(f64, &[f64; N]) -> [f64; N],
    G: FnMut(f64, &[f64; N]) -> f64,
{
    let (mut f, mut g) = (f, g);
    run(&mut f, t0, y0, t_max, options, Some((&mut g, direction)))
}

// Dormand–Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Difference of the 5th- and 4th-order weights (error estimate).
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Shampine's continuous extension as used in DOPRI5).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;
// Step-size controller (Hairer's defaults).
const SAFE: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;
const EXPO1: f64 = 0.2 - BETA * 0.75;

/// y + h Σ aⱼ kⱼ.
fn combo<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *y;
    for i in 0..N {
        let mut s = 0.0;
        for (a, k) in terms {
            s += a * k[i];
        }
        out[i] += h * s;
    }
    out
}

fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// The right-hand side f(t, y) as the integrator calls it.
type Rhs<'a, const N: usize> = &'a mut dyn FnMut(f64, &[f64; N]) -> [f64; N];

/// The event function g(t, y) as the integrator calls it.
type EventFn<'a, const N: usize> = &'a mut dyn FnMut(f64, &[f64; N]) -> f64;

/// The integrator, compiled once per dimension rather than once per pair of
/// closures (the right-hand side and the event are called through `dyn`).
fn run<const N: usize>(
    f: Rhs<'_, N>,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    opt: &Options,
    mut event: Option<(EventFn<'_, N>, Direction)>,
) -> Result<Solution<N>, OdeError> {
    if !(opt.rtol > 0.0 && opt.rtol.is_finite() && opt.atol > 0.0 && opt.atol.is_finite()) {
        return Err(OdeError::InvalidOptions(
            "rtol and atol must be finite and positive",
        ));
    }
    if opt.h_max.is_nan()
        || opt.h_max <= 0.0
        || opt.h_init.is_some_and(|h| !(h > 0.0 && h.is_finite()))
    {
        return Err(OdeError::InvalidOptions(
            "h_init and h_max must be positive",
        ));
    }
    if !(t0.is_finite() && t_end.is_finite() && t_end >= t0) {
        return Err(OdeError::InvalidOptions(
            "t0 and t_end must be finite with t_end ≥ t0",
        ));
    }
    if !all_finite(&y0) {
        return Err(OdeError::NonFinite { t: t0 });
    }
    let mut sol = Solution {
        t: t0,
        y: y0,
        event: false,
        accepted: 0,
        rejected: 0,
        evaluations: 0,
        t0,
        y0,
        steps: Vec::new(),
    };
    if t_end == t0 {
        return Ok(sol);
    }
    let mut g_prev = match event.as_mut() {
        Some((g, _)) => {
            let v = g(t0, &y0);
            if !v.is_finite() {
                return Err(OdeError::NonFinite { t: t0 });
            }
            v
        }
        None => 0.0,
    };
    let mut k1 = f(t0, &y0);
    sol.evaluations += 1;
    if !all_finite(&k1) {
        return Err(OdeError::NonFinite { t: t0 });
    }
    let mut h = match opt.h_init {
        Some(h) => h,
        None => initial_step(f, t0, &y0, &k1, opt, &mut sol.evaluations),
    }
    .min(opt.h_max)
    .min(t_end - t0);
    let (mut t, mut y) = (t0, y0);
    let mut facold: f64 = 1e-4;
    let mut rejected_last = false;
    loop {
        if sol.accepted + sol.rejected >= opt.max_steps {
            return Err(OdeError::TooManySteps {
                t,
                max_steps: opt.max_steps,
            });
        }
        if h.is_nan() || 0.1 * h <= t.abs() * f64::EPSILON {
            return Err(OdeError::StepTooSmall { t });
        }
        let last = t + 1.01 * h >= t_end;
        if last {
            h = t_end - t;
        }
        let y2 = combo(&y, h, &[(A21, &k1)]);
        let k2 = f(t + C2 * h, &y2);
        let y3 = combo(&y, h, &[(A31, &k1), (A32, &k2)]);
        let k3 = f(t + C3 * h, &y3);
        let y4 = combo(&y, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]);
        let k4 = f(t + C4 * h, &y4);
        let y5 = combo(&y, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]);
        let k5 = f(t + C5 * h, &y5);
        let y6 = combo(
            &y,
            h,
            &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
        );
        let t_new = if last { t_end } else { t + h };
        let k6 = f(t_new, &y6);
        let y_new = combo(
            &y,
            h,
            &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
        );
        let k7 = f(t_new, &y_new);
        sol.evaluations += 6;

        let mut err = 0.0;
        for i in 0..N {
            let e =
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            let sk = opt.atol + opt.rtol * y[i].abs().max(y_new[i].abs());
            err += (e / sk) * (e / sk);
        }
        let err = (err / N.max(1) as f64).sqrt();
        // A non-finite stage (NaN/inf) counts as a failed step: shrink and retry.
        let ok = err <= 1.0 && all_finite(&y_new) && all_finite(&k7);
        let fac11 = err.powf(EXPO1);
        if !ok {
            sol.rejected += 1;
            rejected_last = true;
            h /= (1.0 / FAC_MIN).min(fac11 / SAFE);
            continue;
        }

        sol.accepted += 1;
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let dy = y_new[i] - y[i];
            let bspl = h * k1[i] - dy;
            r[0][i] = y[i];
            r[1][i] = dy;
            r[2][i] = bspl;
            r[3][i] = dy - h * k7[i] - bspl;
            r[4][i] =
                h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
        }
        let step = DenseStep { t, h, r };

        if let Some((g, direction)) = event.as_mut() {
            let g_new = g(t_new, &y_new);
            if !g_new.is_finite() {
                return Err(OdeError::NonFinite { t: t_new });
            }
            if direction.crossed(g_prev, g_new) {
                let t_ev = if g_new == 0.0 {
                    t_new
                } else {
                    brent(|s| g(s, &step.eval(s)), t, t_new, 0.0, 200)
                        .map_err(|_| OdeError::NonFinite { t })?
                };
                sol.t = t_ev;
                sol.y = if t_ev == t_new {
                    y_new
                } else {
                    step.eval(t_ev)
                };
                sol.event = true;
                if opt.keep_steps {
                    sol.steps.push(step);
                }
                return Ok(sol);
            }
            g_prev = g_new;
        }
        if opt.keep_steps {
            sol.steps.push(step);
        }
        t = t_new;
        y = y_new;
        k1 = k7;
        if last {
            sol.t = t;
            sol.y = y;
            return Ok(sol);
        }
        let fac = (fac11 / facold.powf(BETA) / SAFE).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
        let mut h_new = h / fac;
        if rejected_last {
            h_new = h_new.min(h);
        }
        rejected_last = false;
        facold = err.max(1e-4);
        h = h_new.min(opt.h_max);
    }
}

/// Hairer's `hinit`: a first step from the size of f and of its change over
/// a trial Euler step. Norms are scaled so that a huge f (a fast initial
/// transient) does not overflow to a zero step.
fn initial_step<const N: usize>(
    f: Rhs<'_, N>,
    t0: f64,
    y0: &[f64; N],
    f0: &[f64; N],
    opt: &Options,
    evaluations: &mut usize,
) -> f64 {
    let sk = |i: usize| opt.atol + opt.rtol * y0[i].abs();
    let nf = norm((0..N).map(|i| f0[i] / sk(i)));
    let ny = norm((0..N).map(|i| y0[i] / sk(i)));
    let mut h = if nf <= 1e-5 || ny <= 1e-5 {
        1e-6
    } else {
        0.01 * (ny / nf)
    };
    h = h.min(opt.h_max);
    let y1 = combo(y0, h, &[(1.0, f0)]);
    let f1 = f(t0 + h, &y1);
    *evaluations += 1;
    // h1 = (0.01/max(|f1 − f0|/h, |f0|))^(1/5), arranged so that no
    // intermediate overflows.
    let nd = norm((0..N).map(|i| (f1[i] - f0[i]) / sk(i)));
    let h1 = if nd.is_nan() || (nd / h).max(nf) <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 * h / nd).powf(0.2).min((0.01 / nf).powf(0.2))
    };
    (100.0 * h).min(h1).min(opt.h_max)
}

/// Euclidean norm without overflow or underflow of the squares.
fn norm(v: impl Iterator<Item = f64> + Clone) -> f64 {
    let scale = v.clone().fold(0.0, |m: f64, x| m.max(x.abs()));
    if scale == 0.0 || !scale.is_finite() {
        return scale;
    }
    scale * v.map(|x| (x / scale).powi(2)).sum::<f64>().sqrt()
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        INVALID_OPTIONS = "error.ode.invalid_options",
        NON_FINITE = "error.ode.non_finite",
        STEP_TOO_SMALL = "error.ode.step_too_small",
        TOO_MANY_STEPS = "error.ode.too_many_steps",
    }
}
