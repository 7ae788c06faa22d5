//! Eigenvalues and eigenvectors of a real symmetric tridiagonal matrix in
//! O(n²) work.
//!
//! A dense symmetric solver first reduces the matrix to tridiagonal form by
//! Householder reflections and then accumulates every QR rotation into the
//! eigenvectors: O(n³) either way, and for a matrix that is tridiagonal
//! already (a chain of masses and springs) the first step is wasted work.
//! Here:
//! - the eigenvalues come from the implicit QL iteration with Wilkinson
//!   shifts on the two diagonals alone (each rotation O(1));
//! - each eigenvector comes from inverse iteration, a tridiagonal solve with
//!   partial pivoting (O(n)); eigenvalues closer than 10⁻³ ‖T‖ form a
//!   cluster, whose vectors are kept orthogonal by modified Gram–Schmidt
//!   (as LAPACK's `dstein`).
//!
//! Eigenvalues are accurate to a few ε ‖T‖, as with a dense solver; vectors of
//! different clusters are orthogonal to about n ε ‖T‖ / 10⁻³ ‖T‖.

use nalgebra::{DMatrix, DVector};
use thiserror::Error;

/// Why the decomposition failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum EigenError {
    #[error("the matrix has entries that are not finite numbers")]
    NotFinite,
    #[error("the eigenvalue iteration did not converge in {iterations} steps")]
    NoConvergence { iterations: usize },
}

/// Eigenvalues (ascending) and orthonormal eigenvectors (the columns, in the
/// same order).
#[derive(Debug, Clone, PartialEq)]
pub struct Eigen {
    pub values: Vec<f64>,
    pub vectors: DMatrix<f64>,
}

/// QL steps allowed per eigenvalue; two or three are usual.
const MAX_STEPS: usize = 60;
/// Inverse-iteration steps allowed per vector before it is accepted as it is.
const MAX_SOLVES: usize = 5;
/// Eigenvalues nearer than this fraction of ‖T‖ are one cluster.
const CLUSTER: f64 = 1e-3;

/// √(a² + b²) without overflow or underflow, from the one instruction `sqrt`.
fn hypot(a: f64, b: f64) -> f64 {
    let (a, b) = (a.abs(), b.abs());
    let (big, small) = if a > b { (a, b) } else { (b, a) };
    if big == 0.0 {
        return 0.0;
    }
    let ratio = small / big;
    big * (1.0 + ratio * ratio).sqrt()
}

/// The eigenvalues (unsorted) of the matrix with diagonal `diag` and
/// off-diagonal `off` (`off[i]` joins rows i and i + 1), by implicit QL steps
/// with the shift from the leading 2 × 2 block of the active one (Wilkinson).
fn eigenvalues(diag: &[f64], off: &[f64]) -> Result<Vec<f64>, EigenError> {
    let n = diag.len();
    let mut d = diag.to_vec();
    // e[i] joins i and i + 1; e[n − 1] = 0 closes the matrix.
    let mut e: Vec<f64> = off.iter().copied().chain([0.0]).take(n).collect();
    for l in 0..n {
        let mut steps = 0;
        loop {
            // The first negligible off-diagonal entry at or after l splits
            // off the block l..=m.
            let mut m = l;
            while m + 1 < n && e[m].abs() > f64::EPSILON * (d[m].abs() + d[m + 1].abs()) {
                m += 1;
            }
            if m == l {
                break;
            }
            steps += 1;
            if steps > MAX_STEPS {
                return Err(EigenError::NoConvergence { iterations: steps });
            }
            // Shift: the eigenvalue of the leading 2 × 2 block nearer d[l].
            let g = (d[l + 1] - d[l]) / (2.0 * e[l]);
            let r = hypot(g, 1.0);
            let mut g = d[m] - d[l] + e[l] / (g + r.copysign(g));
            let (mut s, mut c, mut p) = (1.0, 1.0, 0.0);
            let mut deflated = false;
            // Chase the bulge from the bottom of the block up to row l.
            for i in (l..m).rev() {
                let f = s * e[i];
                let b = c * e[i];
                let r = hypot(f, g);
                e[i + 1] = r;
                if r == 0.0 {
                    // An exact zero split the block: start again above it.
                    d[i + 1] -= p;
                    e[m] = 0.0;
                    deflated = true;
                    break;
                }
                s = f / r;
                c = g / r;
                let h = d[i + 1] - p;
                let r = (d[i] - h) * s + 2.0 * c * b;
                p = s * r;
                d[i + 1] = h + p;
                g = c * r - b;
            }
            if deflated {
                continue;
            }
            d[l] -= p;
            e[l] = g;
            e[m] = 0.0;
        }
    }
    Ok(d)
}

/// One row of the LU factors of (T − λ I), Gaussian elimination with row
/// swaps: U's three diagonals and L's multiplier.
#[derive(Clone, Copy, Default)]
struct LuRow {
    u0: f64,
    u1: f64,
    u2: f64,
    multiplier: f64,
    swapped: bool,
}

/// (T − λ I) factored, for repeated solves.
struct ShiftedLu {
    rows: Vec<LuRow>,
    /// Pivots smaller than this are taken as this (with their sign): T − λI is
    /// singular to working precision when λ is an eigenvalue.
    tiny: f64,
}

impl ShiftedLu {
    fn new(diag: &[f64], off: &[f64], lambda: f64, tiny: f64) -> ShiftedLu {
        let mut rows: Vec<LuRow> = diag
            .iter()
            .zip(off.iter().copied().chain([0.0]))
            .map(|(d, e)| LuRow {
                u0: d - lambda,
                u1: e,
                ..LuRow::default()
            })
            .collect();
        for (i, &below) in off.iter().enumerate() {
            let (done, rest) = rows.split_at_mut(i + 1);
            let (row, next) = (&mut done[i], &mut rest[0]);
            if below.abs() > row.u0.abs() {
                // Row i + 1 becomes the pivot row; row i, less a multiple of
                // it, goes below.
                let factor = row.u0 / below;
                let (next_u0, next_u1) = (next.u0, next.u1);
                next.u0 = row.u1 - factor * next_u0;
                next.u1 = -factor * next_u1;
                *row = LuRow {
                    u0: below,
                    u1: next_u0,
                    u2: next_u1,
                    multiplier: factor,
                    swapped: true,
                };
            } else {
                let factor = if row.u0 == 0.0 { 0.0 } else { below / row.u0 };
                next.u0 -= factor * row.u1;
                row.multiplier = factor;
            }
        }
        ShiftedLu { rows, tiny }
    }

    /// Overwrites `b` with (T − λ I)⁻¹ b.
    fn solve(&self, b: &mut [f64]) {
        let n = b.len();
        for (i, row) in self.rows.iter().enumerate().take(n.saturating_sub(1)) {
            if row.swapped {
                b.swap(i, i + 1);
            }
            b[i + 1] -= row.multiplier * b[i];
        }
        let (mut after, mut after2) = (0.0, 0.0);
        for (row, x) in self.rows.iter().zip(b.iter_mut()).rev() {
            let pivot = if row.u0.abs() < self.tiny {
                self.tiny.copysign(row.u0)
            } else {
                row.u0
            };
            let v = (*x - row.u1 * after - row.u2 * after2) / pivot;
            *x = v;
            after2 = after;
            after = v;
        }
    }
}

/// A fixed start vector with no special symmetry (a chain's modes are
/// symmetric or antisymmetric, so a constant one could miss half of them).
fn start_vector(n: usize) -> DVector<f64> {
    let mut state: u32 = 0x9e37_79b9;
    DVector::from_fn(n, |_, _| {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        f64::from(state) / f64::from(u32::MAX) * 2.0 - 1.0
    })
}

/// Eigen-decomposition of the symmetric tridiagonal matrix with diagonal
/// `diag` (length n) and off-diagonal `off` (length n − 1).
pub fn symmetric_tridiagonal_eigen(diag: &[f64], off: &[f64]) -> Result<Eigen, EigenError> {
    let n = diag.len();
    assert_eq!(off.len(), n.saturating_sub(1), "off-diagonal length");
    if diag.iter().chain(off).any(|v| !v.is_finite()) {
        return Err(EigenError::NotFinite);
    }
    let mut values = eigenvalues(diag, off)?;
    values.sort_by(f64::total_cmp);
    let norm = (0..n)
        .map(|i| {
            diag[i].abs()
                + off.get(i).map_or(0.0, |v| v.abs())
                + i.checked_sub(1).map_or(0.0, |j| off[j].abs())
        })
        .fold(0.0, f64::max);
    let mut vectors = DMatrix::zeros(n, n);
    if norm == 0.0 {
        vectors.fill_with_identity();
        return Ok(Eigen { values, vectors });
    }
    let eps = f64::EPSILON;
    // dstein's scaling: a start vector this small grows to about 1 when the
    // shift is an eigenvalue to working precision, so nothing overflows.
    let start_scale = n as f64 * norm * eps;
    let accepted = (0.1 / n as f64).sqrt();
    let mut cluster_start = 0;
    let mut previous_shift = f64::NEG_INFINITY;
    for j in 0..n {
        let lambda = values[j];
        if j > 0 && lambda - values[j - 1] > CLUSTER * norm {
            cluster_start = j;
        }
        // Equal shifts would give equal vectors before orthogonalisation.
        let shift = lambda.max(previous_shift + 10.0 * eps * lambda.abs().max(norm * eps));
        previous_shift = shift;
        let lu = ShiftedLu::new(diag, off, shift, eps * norm);
        let mut b = start_vector(n);
        let mut extra = 0;
        for _ in 0..MAX_SOLVES {
            b *= start_scale / b.lp_norm(1);
            lu.solve(b.as_mut_slice());
            for k in cluster_start..j {
                let earlier = vectors.column(k);
                let along = earlier.dot(&b);
                b.axpy(-along, &earlier, 1.0);
            }
            // Converged once the solve has grown the tiny start vector to
            // about one; one more solve after that, for accuracy.
            if b.amax() >= accepted {
                extra += 1;
                if extra > 1 {
                    break;
                }
            }
        }
        let length = b.norm();
        b /= length;
        vectors.set_column(j, &b);
    }
    Ok(Eigen { values, vectors })
}
