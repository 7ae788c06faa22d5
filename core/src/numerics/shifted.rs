//! Solves of (s I − A) x = b for one real matrix A at many complex shifts
//! s (a frequency response), and of a complex tridiagonal system.
//!
//! A dense complex LU at each shift costs O(m³) per shift. Here A is reduced
//! once to upper Hessenberg form by orthogonal similarity, A = Q H Qᵀ
//! (Householder reflections, O(m³) once), so that
//!
//!   (s I − A)⁻¹ b = Q (s I − H)⁻¹ Qᵀ b,
//!
//! and s I − H, upper Hessenberg, is solved by Gaussian elimination with
//! partial pivoting between neighbouring rows in O(m²) per shift. The
//! reduction is backward stable; the elimination is the one LAPACK's
//! Hessenberg solvers use (as stable as partial pivoting in practice).
//!
//! A symmetric matrix reduces to tridiagonal form the same way
//! ([`tridiagonal`], with the symmetric rank-2 update), which the network
//! calculator hands to the tridiagonal eigensolver. These Householder
//! reductions replace nalgebra's `Hessenberg` and `SymmetricEigen`, which
//! shipped 2 KB (gzip) more, past the size budget of issue #28.

use nalgebra::{Complex, DMatrix};

/// A complex number of f64.
pub type C64 = Complex<f64>;

const ZERO: C64 = C64::new(0.0, 0.0);

/// A real square matrix A reduced to Hessenberg form, for solves at many shifts.
#[derive(Debug, Clone)]
pub struct ShiftedHessenberg {
    m: usize,
    /// H row by row, each from its subdiagonal entry (column i − 1; row 0
    /// from column 0) to the last column.
    rows: Vec<f64>,
    /// Where each row of `rows` starts.
    starts: Vec<usize>,
    /// The orthogonal Q of A = Q H Qᵀ.
    q: DMatrix<f64>,
}

/// The Householder vector v (‖v‖ = 1) of I − 2vvᵀ that maps `x` onto
/// α e₁, and α; `None` when `x` is zero already.
fn reflection(x: &[f64]) -> Option<(Vec<f64>, f64)> {
    let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    if norm == 0.0 {
        return None;
    }
    let alpha = if x[0] > 0.0 { -norm } else { norm };
    let mut v = x.to_vec();
    v[0] -= alpha;
    let length = v.iter().map(|v| v * v).sum::<f64>().sqrt();
    if length == 0.0 {
        return None;
    }
    v.iter_mut().for_each(|e| *e /= length);
    Some((v, alpha))
}

/// x −= 2 (v·x) v, on slices.
fn reflect(x: &mut [f64], v: &[f64]) {
    let dot: f64 = v.iter().zip(x.iter()).map(|(v, x)| v * x).sum();
    for (x, v) in x.iter_mut().zip(v) {
        *x -= 2.0 * dot * v;
    }
}

/// Q = H₀ H₁ … of the reflections (k, v), each acting on rows k + 1…, built
/// from the last one back (column-major, m × m).
fn accumulate(m: usize, reflections: &[(usize, Vec<f64>)]) -> DMatrix<f64> {
    let mut q = DMatrix::identity(m, m);
    let data = q.as_mut_slice();
    for (k, v) in reflections.iter().rev() {
        for column in data.chunks_exact_mut(m).skip(k + 1) {
            reflect(&mut column[k + 1..], v);
        }
    }
    q
}

/// Householder reduction of a square `a` to upper Hessenberg form H with
/// A = Q H Qᵀ, Q orthogonal (Golub & Van Loan, Alg. 7.4.2): for each column
/// k the reflection I − 2vvᵀ that zeroes it below the subdiagonal, applied
/// from both sides. Returns (Q, H); entries below the subdiagonal of H are
/// exactly zero. (10/3) m³ + (4/3) m³ operations.
pub fn hessenberg(mut a: DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let m = a.nrows();
    let mut reflections: Vec<(usize, Vec<f64>)> = Vec::new();
    let data = a.as_mut_slice();
    let mut w = vec![0.0; m];
    for k in 0..m.saturating_sub(2) {
        let Some((v, alpha)) = reflection(&data[k * m + k + 1..(k + 1) * m]) else {
            continue;
        };
        // From the left, on rows k + 1…: each column less 2 (v·column) v.
        for column in data.chunks_exact_mut(m).skip(k) {
            reflect(&mut column[k + 1..], &v);
        }
        // From the right, on columns k + 1…: A −= 2 (A v) vᵀ.
        w.iter_mut().for_each(|e| *e = 0.0);
        for (column, v) in data.chunks_exact(m).skip(k + 1).zip(&v) {
            for (w, a) in w.iter_mut().zip(column) {
                *w += a * v;
            }
        }
        for (column, v) in data.chunks_exact_mut(m).skip(k + 1).zip(&v) {
            for (a, w) in column.iter_mut().zip(&w) {
                *a -= 2.0 * w * v;
            }
        }
        let column = &mut data[k * m..(k + 1) * m];
        column[k + 1] = alpha;
        column[k + 2..].iter_mut().for_each(|e| *e = 0.0);
        reflections.push((k, v));
    }
    (accumulate(m, &reflections), a)
}

/// Householder reduction of a symmetric `a` to tridiagonal form,
/// A = Q T Qᵀ (Golub & Van Loan, Alg. 8.3.1): each reflection applied as
/// the symmetric rank-2 update A −= v wᵀ + w vᵀ, (4/3) n³ operations.
/// Returns Q, the diagonal of T and its off-diagonal.
pub fn tridiagonal(mut a: DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>, Vec<f64>) {
    let n = a.nrows();
    let mut reflections: Vec<(usize, Vec<f64>)> = Vec::new();
    let data = a.as_mut_slice();
    let mut off = vec![0.0; n.saturating_sub(1)];
    for k in 0..n.saturating_sub(1) {
        let x = &data[k * n + k + 1..(k + 1) * n];
        if k + 2 == n {
            off[k] = x[0];
            break;
        }
        let Some((v, alpha)) = reflection(x) else {
            off[k] = 0.0;
            continue;
        };
        off[k] = alpha;
        // On the trailing block B (rows and columns k + 1…): p = 2 B v,
        // w = p − (vᵀp) v, B −= v wᵀ + w vᵀ.
        let size = n - k - 1;
        let mut p = vec![0.0; size];
        for (c, v) in v.iter().enumerate() {
            let column = &data[(k + 1 + c) * n + k + 1..(k + 2 + c) * n];
            for (p, b) in p.iter_mut().zip(column) {
                *p += 2.0 * b * v;
            }
        }
        let vp: f64 = v.iter().zip(&p).map(|(v, p)| v * p).sum();
        let w: Vec<f64> = p.iter().zip(&v).map(|(p, v)| p - vp * v).collect();
        for c in 0..size {
            let column = &mut data[(k + 1 + c) * n + k + 1..(k + 2 + c) * n];
            let (vc, wc) = (v[c], w[c]);
            for ((b, v), w) in column.iter_mut().zip(&v).zip(&w) {
                *b -= v * wc + w * vc;
            }
        }
        reflections.push((k, v));
    }
    let diag = (0..n).map(|i| data[i * n + i]).collect();
    (accumulate(n, &reflections), diag, off)
}

impl ShiftedHessenberg {
    /// Reduces `a` (square).
    pub fn new(a: DMatrix<f64>) -> ShiftedHessenberg {
        let m = a.nrows();
        let (q, h) = hessenberg(a);
        let mut rows = Vec::with_capacity(m * (m + 3) / 2);
        let mut starts = Vec::with_capacity(m);
        for i in 0..m {
            starts.push(rows.len());
            rows.extend((i.saturating_sub(1)..m).map(|j| h[(i, j)]));
        }
        ShiftedHessenberg { m, rows, starts, q }
    }

    /// Qᵀ b, the right-hand side in the reduced basis.
    pub fn project(&self, b: &[f64]) -> Vec<f64> {
        (0..self.m)
            .map(|j| self.q.column(j).iter().zip(b).map(|(q, b)| q * b).sum())
            .collect()
    }

    /// Row `r` of Q (to take a solution back: x_r = Σ_j Q_rj w_j).
    pub fn q_row(&self, r: usize) -> Vec<f64> {
        self.q.row(r).iter().copied().collect()
    }

    /// w = (s I − H)⁻¹ c for `c` = Qᵀ b ([`ShiftedHessenberg::project`]);
    /// `None` where s I − H is singular (s an eigenvalue of A).
    pub fn solve_projected(&self, s: C64, c: &[f64]) -> Option<Vec<C64>> {
        let m = self.m;
        if m == 0 {
            return Some(Vec::new());
        }
        // The rows of U, row k holding columns k..m, one after another.
        let mut u = vec![ZERO; m * (m + 1) / 2];
        let mut rhs = vec![ZERO; m];
        // The row carried down: row k of s I − H after the eliminations
        // above it, columns k..m at pending[0..].
        let first = &self.rows[..m];
        let mut pending: Vec<C64> = first.iter().map(|&h| C64::new(-h, 0.0)).collect();
        pending[0] += s;
        let mut pending_rhs = C64::new(c[0], 0.0);
        let mut offset = 0;
        for k in 0..m {
            let len = m - k;
            let row = offset;
            offset += len;
            if k + 1 == m {
                u[row] = pending[0];
                rhs[k] = pending_rhs;
                break;
            }
            // Row k + 1 of s I − H from column k (its subdiagonal entry).
            let next = &self.rows[self.starts[k + 1]..self.starts[k + 1] + len];
            let next_rhs = C64::new(c[k + 1], 0.0);
            let below = C64::new(-next[0], 0.0);
            let u_row = &mut u[row..row + len];
            if below.l1_norm() > pending[0].l1_norm() {
                // Row k + 1 is the pivot row; the pending row, less a
                // multiple of it, is carried on.
                u_row[0] = below;
                u_row[1] = C64::new(-next[1], 0.0) + s;
                for (out, h) in u_row[2..].iter_mut().zip(&next[2..]) {
                    *out = C64::new(-h, 0.0);
                }
                let factor = pending[0] / below;
                for j in 1..len {
                    pending[j - 1] = pending[j] - factor * u_row[j];
                }
                rhs[k] = next_rhs;
                pending_rhs -= factor * next_rhs;
            } else {
                if pending[0] == ZERO {
                    return None;
                }
                let factor = below / pending[0];
                u_row.copy_from_slice(&pending[..len]);
                pending[0] = C64::new(-next[1], 0.0) + s - factor * u_row[1];
                for j in 2..len {
                    pending[j - 1] = C64::new(-next[j], 0.0) - factor * u_row[j];
                }
                rhs[k] = pending_rhs;
                pending_rhs = next_rhs - factor * pending_rhs;
            }
        }
        // Back substitution through the rows of U, last first.
        let mut w = vec![ZERO; m];
        let mut offset = u.len();
        for k in (0..m).rev() {
            let len = m - k;
            offset -= len;
            let row = &u[offset..offset + len];
            if row[0] == ZERO {
                return None;
            }
            let known: C64 = row[1..].iter().zip(&w[k + 1..]).map(|(a, x)| a * x).sum();
            w[k] = (rhs[k] - known) / row[0];
        }
        Some(w)
    }
}

/// Solves the complex tridiagonal system T x = b, T with subdiagonal
/// `lower` (T[i + 1][i]), diagonal `diag` and superdiagonal `upper`
/// (T[i][i + 1]), by Gaussian elimination with partial pivoting (LAPACK's
/// `zgtsv`); `None` where T is singular.
pub fn solve_tridiagonal(
    lower: &[C64],
    diag: &[C64],
    upper: &[C64],
    b: &[C64],
) -> Option<Vec<C64>> {
    let n = diag.len();
    let mut d = diag.to_vec();
    let mut du = upper.to_vec();
    du.push(ZERO);
    // A second superdiagonal appears where rows are swapped.
    let mut du2 = vec![ZERO; n];
    let mut x = b.to_vec();
    for i in 0..n.saturating_sub(1) {
        let sub = lower[i];
        if sub.l1_norm() > d[i].l1_norm() {
            // Swap rows i and i + 1, then eliminate.
            let factor = d[i] / sub;
            d[i] = sub;
            let (row_d, row_du) = (d[i + 1], du[i + 1]);
            d[i + 1] = du[i] - factor * row_d;
            du2[i] = row_du;
            du[i + 1] = -factor * row_du;
            du[i] = row_d;
            x.swap(i, i + 1);
            x[i + 1] = x[i + 1] - factor * x[i];
        } else {
            if d[i] == ZERO {
                return None;
            }
            let factor = sub / d[i];
            d[i + 1] -= factor * du[i];
            x[i + 1] = x[i + 1] - factor * x[i];
        }
    }
    for i in (0..n).rev() {
        if d[i] == ZERO {
            return None;
        }
        let mut v = x[i];
        if i + 1 < n {
            v -= du[i] * x[i + 1];
        }
        if i + 2 < n {
            v -= du2[i] * x[i + 2];
        }
        x[i] = v / d[i];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    fn pseudo_random(n: usize, seed: u64) -> Vec<f64> {
        let mut state = seed;
        (0..n)
            .map(|_| {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                ((state >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
            })
            .collect()
    }

    #[test]
    fn shifted_solves_match_a_dense_complex_lu() {
        for m in [1, 2, 3, 7, 40] {
            let a = DMatrix::from_vec(m, m, pseudo_random(m * m, m as u64));
            let b = pseudo_random(m, 99);
            let solver = ShiftedHessenberg::new(a.clone());
            let c = solver.project(&b);
            for s in [C64::new(0.0, 0.3), C64::new(0.2, -1.7), C64::new(0.0, 11.0)] {
                let w = solver.solve_projected(s, &c).unwrap();
                let x: Vec<C64> = (0..m)
                    .map(|r| solver.q_row(r).iter().zip(&w).map(|(q, w)| w * q).sum())
                    .collect();
                let dense = DMatrix::from_fn(m, m, |i, j| {
                    C64::new(-a[(i, j)], 0.0) + if i == j { s } else { ZERO }
                });
                let rhs = DVector::from_iterator(m, b.iter().map(|&v| C64::new(v, 0.0)));
                let reference = dense.lu().solve(&rhs).unwrap();
                let scale = reference.iter().map(|v| v.norm()).fold(0.0, f64::max);
                for (x, r) in x.iter().zip(reference.iter()) {
                    assert!(
                        (x - r).norm() <= 1e-11 * scale,
                        "m = {m}, s = {s}: {x} vs {r}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_reduction_is_an_orthogonal_similarity() {
        for m in [1, 2, 3, 8, 30] {
            let a = DMatrix::from_vec(m, m, pseudo_random(m * m, 5 + m as u64));
            let (q, h) = hessenberg(a.clone());
            let scale = a.norm();
            assert!((&q * q.transpose() - DMatrix::identity(m, m)).norm() < 1e-13 * m as f64);
            assert!((&q * &h * q.transpose() - &a).norm() < 1e-13 * scale);
            for j in 0..m {
                for i in j + 2..m {
                    assert_eq!(h[(i, j)], 0.0);
                }
            }
            // A symmetric matrix to tridiagonal form.
            let s = &a + a.transpose();
            let (q, diag, off) = tridiagonal(s.clone());
            let t = DMatrix::from_fn(m, m, |i, j| match j as isize - i as isize {
                0 => diag[i],
                1 => off[i],
                -1 => off[j],
                _ => 0.0,
            });
            assert!((&q * q.transpose() - DMatrix::identity(m, m)).norm() < 1e-13 * m as f64);
            assert!(
                (&q * &t * q.transpose() - &s).norm() < 1e-13 * s.norm(),
                "m = {m}"
            );
        }
    }

    #[test]
    fn a_shift_at_an_eigenvalue_is_singular() {
        // diag(1, 2) has the eigenvalue 2 exactly.
        let solver =
            ShiftedHessenberg::new(DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 2.0])));
        let c = solver.project(&[1.0, 1.0]);
        assert!(solver.solve_projected(C64::new(2.0, 0.0), &c).is_none());
    }

    #[test]
    fn tridiagonal_solves_match_a_dense_complex_lu() {
        for n in [1, 2, 5, 30] {
            let re = pseudo_random(3 * n, n as u64 + 7);
            let im = pseudo_random(3 * n, n as u64 + 8);
            let c = |k: usize| C64::new(re[k], im[k]);
            let diag: Vec<C64> = (0..n).map(|i| c(i) * 0.1).collect();
            let lower: Vec<C64> = (0..n - 1).map(|i| c(n + i)).collect();
            let upper: Vec<C64> = (0..n - 1).map(|i| c(2 * n + i)).collect();
            let b: Vec<C64> = (0..n).map(|i| c(i) + C64::new(1.0, 0.0)).collect();
            let x = solve_tridiagonal(&lower, &diag, &upper, &b).unwrap();
            let dense = DMatrix::from_fn(n, n, |i, j| match j as isize - i as isize {
                0 => diag[i],
                1 => upper[i],
                -1 => lower[j],
                _ => ZERO,
            });
            let reference = dense.lu().solve(&DVector::from_vec(b.clone())).unwrap();
            let scale = reference.iter().map(|v| v.norm()).fold(0.0, f64::max);
            for (x, r) in x.iter().zip(reference.iter()) {
                assert!((x - r).norm() <= 1e-12 * scale, "n = {n}: {x} vs {r}");
            }
        }
        let zero = [ZERO; 2];
        assert!(solve_tridiagonal(&[ZERO], &zero, &[ZERO], &zero).is_none());
    }
}
