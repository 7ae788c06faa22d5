//! Sec. 7.12: natural frequencies and mode shapes of a chain of masses and
//! springs, M ÿ + K y = 0 (7.80 without force), solved as the generalised
//! eigenproblem K φ = ω² M φ.
//!
//! The mass matrix of a lumped chain is diagonal, M = L Lᵀ with L = diag(√mᵢ)
//! (its Cholesky factor), so A = L⁻¹ K L⁻ᵀ is symmetric with the same
//! eigenvalues ω², and φ = L⁻ᵀ u are the mass-normalised modes (φᵀ M φ = 1).
//! K of a chain is tridiagonal, and so is A: it is solved in O(n²) work
//! ([`symmetric_tridiagonal_eigen`]), where a dense solver spends O(n³): for
//! 200 masses nalgebra's `SymmetricEigen` took 55 ms of a 67 ms input in the
//! browser.

use nalgebra::DMatrix;
use thiserror::Error;

use super::{Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use crate::numerics::tridiagonal::symmetric_tridiagonal_eigen;

/// Largest chain this calculator solves.
pub const MAX_DOF: usize = 500;

/// Errors of this module.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModesError {
    Param(#[from] ParamError),
    SpringCount { masses: usize, springs: usize },
    TooMany { masses: usize },
    BadItem { list: &'static str, index: usize },
    Empty,
    OutOfRange,
}

impl Fault for ModesError {
    fn input(&self) -> Option<&'static str> {
        match self {
            ModesError::Param(e) => Some(e.input()),
            ModesError::SpringCount { .. } => Some("springs"),
            ModesError::TooMany { .. } | ModesError::Empty => Some("masses"),
            ModesError::BadItem { list, .. } => Some(list),
            ModesError::OutOfRange => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            ModesError::Param(e) => e.message(),
            ModesError::SpringCount { masses, springs } => {
                message!(key::SPRING_COUNT, *masses, *springs, masses + 1)
            }
            ModesError::TooMany { masses } => message!(key::TOO_MANY, *masses, MAX_DOF),
            ModesError::BadItem { list, index } => message!(key::BAD_ITEM, *list, *index),
            ModesError::Empty => Message::key(key::EMPTY),
            ModesError::OutOfRange => Message::key(crate::physics::key::OUT_OF_RANGE),
        }
    }
}

display_as_message!(ModesError);

/// How the chain's far end is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ends {
    /// Last mass free (as many springs as masses).
    FixedFree,
    /// Last mass joined to a second wall (one spring more).
    FixedFixed,
}

/// Natural frequencies (ascending) and mass-normalised mode shapes.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    pub ends: Ends,
    /// ωⱼ, rad/s, ascending.
    pub omegas: Vec<f64>,
    /// φⱼ with φⱼᵀ M φⱼ = 1 (kg^(−1/2)), largest component positive; `shapes[j][i]` is mass i in mode j.
    pub shapes: Vec<Vec<f64>>,
}

impl Modes {
    /// Mode j scaled to max |component| = 1 (decision D10).
    pub fn unit_shape(&self, j: usize) -> Vec<f64> {
        let s = &self.shapes[j];
        let max = s.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        s.iter().map(|v| v / max).collect()
    }
}

/// The stiffness matrix of the chain: spring 1 joins mass 1 to the wall,
/// spring i + 1 joins mass i to mass i + 1, an (n + 1)-th spring joins mass n
/// to a second wall.
pub fn stiffness_matrix(n: usize, springs: &[f64]) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            springs[i] + springs.get(i + 1).copied().unwrap_or(0.0)
        } else if j == i + 1 || i == j + 1 {
            -springs[i.max(j)]
        } else {
            0.0
        }
    })
}

/// Solves the chain, Sec. 7.12.
pub fn chain_modes(masses: &[f64], springs: &[f64]) -> Result<Modes, ModesError> {
    let n = masses.len();
    if n == 0 {
        return Err(ModesError::Empty);
    }
    if n > MAX_DOF {
        return Err(ModesError::TooMany { masses: n });
    }
    let ends = match springs.len() {
        s if s == n => Ends::FixedFree,
        s if s == n + 1 => Ends::FixedFixed,
        s => {
            return Err(ModesError::SpringCount {
                masses: n,
                springs: s,
            })
        }
    };
    for (list, values) in [("masses", masses), ("springs", springs)] {
        if let Some(i) = values.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(ModesError::BadItem { list, index: i + 1 });
        }
    }
    let inv_sqrt_m: Vec<f64> = masses.iter().map(|m| 1.0 / m.sqrt()).collect();
    // A = L⁻¹ K L⁻ᵀ: K's diagonal kᵢ + kᵢ₊₁ and off-diagonal −kᵢ₊₁, scaled.
    let diag: Vec<f64> = (0..n)
        .map(|i| (springs[i] + springs.get(i + 1).copied().unwrap_or(0.0)) / masses[i])
        .collect();
    let off: Vec<f64> = (0..n - 1)
        .map(|i| -springs[i + 1] * inv_sqrt_m[i] * inv_sqrt_m[i + 1])
        .collect();
    if diag.iter().chain(&off).any(|v| !v.is_finite()) {
        return Err(ModesError::OutOfRange);
    }
    let eig = symmetric_tridiagonal_eigen(&diag, &off).map_err(|_| ModesError::OutOfRange)?;
    let mut omegas = Vec::with_capacity(n);
    let mut shapes = Vec::with_capacity(n);
    for (j, lambda) in eig.values.iter().enumerate() {
        // K is positive definite (one end is always held), so λ > 0 up to rounding.
        omegas.push(lambda.max(0.0).sqrt());
        shapes.push(mass_normalised_shape(&eig.vectors, j, &inv_sqrt_m));
    }
    if omegas
        .iter()
        .chain(shapes.iter().flatten())
        .any(|v| !v.is_finite())
    {
        return Err(ModesError::OutOfRange);
    }
    Ok(Modes {
        ends,
        omegas,
        shapes,
    })
}

/// Natural frequencies (ω1 ≤ ω2) of a two-mass chain in closed form,
/// Eqs. (7.71)–(7.79): a = (k1 + k2)/m1, b = k2/m1, c = k2/m2; a third
/// spring k3 from mass 2 to a wall (fixed–fixed) adds k3/m2 to c's place on
/// the diagonal, d = (k2 + k3)/m2, so ω⁴ − (a + d)ω² + (ad − bc) = 0
/// ((7.78) when k3 = 0).
pub fn two_mass_closed_form(masses: [f64; 2], springs: &[f64]) -> (f64, f64) {
    let (m1, m2) = (masses[0], masses[1]);
    let (k1, k2) = (springs[0], springs[1]);
    let k3 = springs.get(2).copied().unwrap_or(0.0);
    let a = (k1 + k2) / m1;
    let b = k2 / m1;
    let c = k2 / m2;
    let d = (k2 + k3) / m2;
    let half = (a + d) / 2.0;
    let product = a * d - b * c;
    let hi = half + (half * half - product).max(0.0).sqrt();
    ((product / hi).sqrt(), hi.sqrt())
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        BAD_ITEM = "error.modes.bad_item",
        EMPTY = "error.modes.empty",
        SPRING_COUNT = "error.modes.spring_count",
        TOO_MANY = "error.modes.too_many",
    }
}

/// Column `j` of the eigenvectors `u` of M^(−½) K M^(−½) as a mass-normalised
/// mode shape φ = M^(−½) u, signed so that its entry of largest magnitude is
/// positive (a shape is defined up to its sign; this one makes plots and
/// tables stable).
pub(crate) fn mass_normalised_shape(
    vectors: &DMatrix<f64>,
    j: usize,
    inv_sqrt_m: &[f64],
) -> Vec<f64> {
    let mut phi: Vec<f64> = inv_sqrt_m
        .iter()
        .enumerate()
        .map(|(i, s)| vectors[(i, j)] * s)
        .collect();
    let big = phi
        .iter()
        .copied()
        .fold(0.0f64, |a, v| if v.abs() > a.abs() { v } else { a });
    if big < 0.0 {
        phi.iter_mut().for_each(|v| *v = -*v);
    }
    phi
}
