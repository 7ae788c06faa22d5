//! Principal branch W₀ of the Lambert W function, the solution w ≥ −1 of
//! w·eʷ = x for x ≥ −1/e.
//!
//! Away from the branch point the root is polished by Halley's method: on
//! w·eʷ − x for moderate x and on w + ln w − ln x for x ≥ 3 (no overflow of
//! eʷ, well conditioned for huge x). Near the branch point x = −1/e the
//! natural variable is p = √(2(1 + e x)): 1 + W₀ ≈ p there, and computing it
//! as W₀(x) + 1 from a rounded x would lose half of the digits. There the
//! root of φ(w) = 1 − (1 − w)eʷ = p²/2 for w = 1 + W₀ is polished instead,
//! with φ summed as a series so that it has full relative accuracy as w → 0.

/// e split into the nearest double and the remainder, so that 1 + e·x can be
/// formed without losing the digits that matter near x = −1/e.
const E_HI: f64 = std::f64::consts::E;
const E_LO: f64 = 1.445_646_891_729_250_2e-16;

/// Below this p the branch-point series (error < 1e-20 relative) is used as it is.
const P_SERIES: f64 = 1e-3;

/// Principal branch W₀(x): the w ≥ −1 with w·eʷ = x.
///
/// Defined for −1/e ≤ x < ∞. The double nearest −1/e lies 1.2·10⁻¹⁷ below it,
/// so arguments that undershoot −1/e by rounding only (1 + e x ≥ −4ε) give −1.
/// Returns `None` below that, for NaN and for infinite x. Relative accuracy is
/// a few ε (≈1e-15) everywhere; at x = −1/e it is limited only by the rounding
/// of x itself.
pub fn lambert_w0(x: f64) -> Option<f64> {
    if !x.is_finite() {
        return None;
    }
    if x == 0.0 {
        return Some(0.0);
    }
    let q = E_HI.mul_add(x, 1.0) + E_LO * x;
    if q < -4.0 * f64::EPSILON {
        return None;
    }
    if q <= 0.5 {
        let p = (2.0 * q.max(0.0)).sqrt();
        return Some(p * branch_ratio(p) - 1.0);
    }
    if x >= 3.0 {
        return Some(w0_from_ln(x.ln()));
    }
    Some(w0_halley(x))
}

/// W₀(x) for −0.19 < x < 3 by Halley on w·eʷ − x, started from Winitzki's
/// approximation (within a few per cent there).
fn w0_halley(x: f64) -> f64 {
    let l = x.ln_1p();
    let mut w = l * (1.0 - l.ln_1p() / (2.0 + l));
    for _ in 0..20 {
        let ew = w.exp();
        let f = w * ew - x;
        let wp1 = w + 1.0;
        let dw = f / (ew * wp1 - (w + 2.0) * f / (2.0 * wp1));
        w -= dw;
        if dw.abs() <= 4.0 * f64::EPSILON * w.abs() {
            break;
        }
    }
    w
}

/// (1 + W₀(x)) / p for x = (p²/2 − 1)/e, i.e. p = √(2(1 + e x)) ≥ 0 measures
/// the distance from the branch point.
///
/// This is the form in which W₀ appears when a length that vanishes at the
/// branch point is scaled by p (the stopping distance with quadratic damping,
/// Sec. 4.5). It equals 1 at p = 0 (1 − p/3 + 11p²/72 − …) and behaves like
/// ln(p²/2)/p for large p; full relative accuracy for every finite p ≥ 0.
/// Returns `None` for negative, NaN or infinite p.
pub fn lambert_w0_branch_ratio(p: f64) -> Option<f64> {
    if !(p.is_finite() && p >= 0.0) {
        return None;
    }
    Some(branch_ratio(p))
}

fn branch_ratio(p: f64) -> f64 {
    if p < P_SERIES {
        // Branch-point series of 1 + W₀ divided by p (Corless et al. 1996).
        return 1.0
            + p * (-1.0 / 3.0
                + p * (11.0 / 72.0
                    + p * (-43.0 / 540.0 + p * (769.0 / 17280.0 + p * (-221.0 / 8505.0)))));
    }
    if p > 1.0 {
        // 1 + W₀ ≥ 0.77 here: no cancellation. p²/2 overflows beyond 1.9e154,
        // so go through ln x = ln(p²/2 − 1) − 1 there.
        let half_p2 = 0.5 * p * p;
        let ln_x = if half_p2.is_finite() {
            (half_p2 - 1.0).ln() - 1.0
        } else {
            2.0 * p.ln() - std::f64::consts::LN_2 - 1.0
        };
        let w = if ln_x >= 3f64.ln() {
            w0_from_ln(ln_x)
        } else {
            w0_halley((half_p2 - 1.0) / E_HI)
        };
        return (1.0 + w) / p;
    }
    // 1e-3 ≤ p ≤ 1: Halley on φ(w) = q with w = 1 + W₀ ∈ [0.001, 0.77].
    let q = 0.5 * p * p;
    let mut w = p
        * (1.0
            + p * (-1.0 / 3.0 + p * (11.0 / 72.0 + p * (-43.0 / 540.0 + p * (769.0 / 17280.0)))));
    for _ in 0..20 {
        let ew = w.exp();
        let r = phi(w) - q;
        let d1 = w * ew;
        let d2 = (1.0 + w) * ew;
        let dw = r / (d1 - r * d2 / (2.0 * d1));
        w -= dw;
        if dw.abs() <= 4.0 * f64::EPSILON * w {
            break;
        }
    }
    w / p
}

/// φ(w) = 1 − (1 − w)eʷ = Σ_{n≥2} (n − 1) wⁿ/n!, summed directly for
/// 0 ≤ w ≤ 1 where the closed form cancels (φ ≈ w²/2).
fn phi(w: f64) -> f64 {
    let mut term = w; // wⁿ/n! at n = 1
    let mut sum = 0.0;
    for n in 2..40 {
        term *= w / n as f64;
        let t = (n - 1) as f64 * term;
        sum += t;
        if t <= 1e-17 * sum {
            break;
        }
    }
    sum
}

/// W₀(x) for x ≥ 3 given ln x: Halley on g(w) = w + ln w − ln x, which stays
/// well scaled even where x itself would overflow.
fn w0_from_ln(ln_x: f64) -> f64 {
    let l2 = ln_x.ln();
    let mut w = ln_x - l2 + l2 / ln_x;
    for _ in 0..20 {
        let g = w + w.ln() - ln_x;
        let g1 = 1.0 + 1.0 / w;
        let g2 = -1.0 / (w * w);
        let dw = g / (g1 - g * g2 / (2.0 * g1));
        w -= dw;
        if dw.abs() <= 4.0 * f64::EPSILON * w {
            break;
        }
    }
    w
}
