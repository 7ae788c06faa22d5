//! The dimension of a unit or a quantity: the exponents of the seven SI base
//! units. One type for the unit table, the unit-expression parser, the
//! quantities and the dimensional analysis of chapter 8.

use std::ops::{Index, IndexMut};

/// Exponents of the SI base units kg, m, s, A, K, mol, cd, in that order
/// ([`Dimension::BASE_SYMBOLS`]): N is `Dimension::new(1, 1, -2, 0, 0, 0, 0)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Dimension(pub [i32; 7]);

impl Dimension {
    /// Symbols of the SI base units, in the order of the exponents.
    pub const BASE_SYMBOLS: [&'static str; 7] = ["kg", "m", "s", "A", "K", "mol", "cd"];

    /// The dimension one: a pure number, a ratio, an angle.
    pub const NONE: Dimension = Dimension([0; 7]);

    /// The exponents of kg, m, s, A, K, mol, cd.
    pub const fn new(kg: i32, m: i32, s: i32, a: i32, k: i32, mol: i32, cd: i32) -> Dimension {
        Dimension([kg, m, s, a, k, mol, cd])
    }

    /// The dimension of a product.
    pub fn times(self, other: Dimension) -> Dimension {
        Dimension(std::array::from_fn(|b| self.0[b] + other.0[b]))
    }

    /// The dimension of a quotient.
    pub fn over(self, other: Dimension) -> Dimension {
        Dimension(std::array::from_fn(|b| self.0[b] - other.0[b]))
    }

    /// The dimension of a power.
    pub fn powi(self, power: i32) -> Dimension {
        Dimension(self.0.map(|e| e * power))
    }
}

/// The exponent of base unit `b` (an index into [`Dimension::BASE_SYMBOLS`]).
impl Index<usize> for Dimension {
    type Output = i32;
    fn index(&self, b: usize) -> &i32 {
        &self.0[b]
    }
}

impl IndexMut<usize> for Dimension {
    fn index_mut(&mut self, b: usize) -> &mut i32 {
        &mut self.0[b]
    }
}
