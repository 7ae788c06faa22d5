//! Bracketing root finder (Brent's method).

use thiserror::Error;

use crate::message::{display_as_message, message, Message};

/// Why a root could not be found.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RootError {
    NotBracketed { a: f64, b: f64 },
    NonFinite { x: f64 },
    NoConvergence { iterations: usize },
}

impl RootError {
    /// What went wrong, as a key of the language tables and its arguments.
    pub fn message(&self) -> Message {
        match *self {
            RootError::NotBracketed { a, b } => message!(key::NOT_BRACKETED, a, b),
            RootError::NonFinite { x } => message!(key::NON_FINITE, x),
            RootError::NoConvergence { iterations } => {
                message!(key::NO_CONVERGENCE, iterations)
            }
        }
    }
}

display_as_message!(RootError);

/// A root of `f` in `[a, b]` by Brent's method (inverse quadratic
/// interpolation safeguarded by bisection, R. P. Brent 1973).
///
/// Needs `f(a)` and `f(b)` of opposite sign (or one of them zero). Converges
/// until the bracket is narrower than `xtol + 4 ε |x|`, so `xtol = 0` gives
/// the root to machine precision. Never evaluates `f` outside `[a, b]`.
pub fn brent<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    xtol: f64,
    max_iter: usize,
) -> Result<f64, RootError> {
    let (mut a, mut b) = (a, b);
    let mut fa = f(a);
    let mut fb = f(b);
    if !fa.is_finite() {
        return Err(RootError::NonFinite { x: a });
    }
    if !fb.is_finite() {
        return Err(RootError::NonFinite { x: b });
    }
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if (fa > 0.0) == (fb > 0.0) {
        return Err(RootError::NotBracketed { a, b });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..max_iter {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * xtol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * xm * s, 1.0 - s)
            } else {
                let q = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b);
        if !fb.is_finite() {
            return Err(RootError::NonFinite { x: b });
        }
    }
    Err(RootError::NoConvergence {
        iterations: max_iter,
    })
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NON_FINITE = "error.root.non_finite",
        NOT_BRACKETED = "error.root.not_bracketed",
        NO_CONVERGENCE = "error.root.no_convergence",
    }
}
