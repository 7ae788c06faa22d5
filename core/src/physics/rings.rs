//! Secs. 6.1–6.2: rings loaded by n equally spaced radial forces, and
//! zig-zag bars, as energy absorbers by plastic hinges.
//!
//! Ring: φ0 = π/n is the half angle between two forces; A is a section under
//! a force, B the section midway. Elastic moments from sector statics
//! (hoop force N_B = F/(2 sin φ0)) and the compatibility condition ∫M dθ = 0,
//! Eqs. (6.1)–(6.3) and (6.10); positive M_A as in the book.
//!
//! Corrections (errata A6, A10, decision D9): the collapse load needs
//! M_A − M_B = 2 M_pl with M_A − M_B = N_B R (1 − cos φ0), so
//! F_collapse = (4 M_pl/R)·cot(π/2n), not the book's (4 M_pl/R)/sin(π/n)
//! (6.11) except for n = 2; the flattening work of the 4-hinge mechanism is
//! 2π M_pl, not the book's 4 M_pl (6.9); the plane-strain factor for long
//! tubes is 2/√3 (von Mises), not 4/3.

use super::{in_range, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use std::f64::consts::PI;
use thiserror::Error;

/// Why a ring or zig-zag calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RingError {
    Param(#[from] ParamError),
    ModuliOrder { z: f64, z_pl: f64 },
    NotWholeNumber(f64),
}

impl Fault for RingError {
    fn input(&self) -> Option<&'static str> {
        match self {
            RingError::Param(p) => Some(p.input()),
            RingError::ModuliOrder { .. } => Some("Z_pl"),
            RingError::NotWholeNumber(_) => Some("n"),
        }
    }

    fn message(&self) -> Message {
        match self {
            RingError::Param(p) => p.message(),
            RingError::ModuliOrder { z, z_pl } => message!(key::MODULI_ORDER, *z, *z_pl),
            RingError::NotWholeNumber(n) => message!(key::WHOLE_NUMBER, *n),
        }
    }
}

display_as_message!(RingError);

/// The plane-strain constraint factor 2/√3 (von Mises) for long tubes (D9).
pub const PLANE_STRAIN_FACTOR: f64 = 1.154_700_538_379_251_5;
/// The factor the book's REMARK in 6.1 gives instead.
pub const PLANE_STRAIN_FACTOR_BOOK: f64 = 4.0 / 3.0;

/// A cross-section of the ring or bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Section {
    /// Width b (along the ring axis) and thickness h (in the force direction).
    Rectangle { b: f64, h: f64 },
    /// Round wire of diameter d.
    Round { d: f64 },
    /// Elastic and plastic section moduli given directly.
    Moduli { z: f64, z_pl: f64 },
}

impl Section {
    /// (Z, Z_pl), m³: bh²/6 and bh²/4, πd³/32 and d³/6 (Sec. 6.1, Table 5.1).
    pub fn moduli(&self) -> Result<(f64, f64), RingError> {
        Ok(match *self {
            Section::Rectangle { b, h } => {
                let (b, h) = (positive("b", b)?, positive("h", h)?);
                (b * h * h / 6.0, b * h * h / 4.0)
            }
            Section::Round { d } => {
                let d = positive("d", d)?;
                (PI * d.powi(3) / 32.0, d.powi(3) / 6.0)
            }
            Section::Moduli { z, z_pl } => {
                let (z, z_pl) = (positive("Z", z)?, positive("Z_pl", z_pl)?);
                // A plastic modulus below the elastic one is no real section.
                if z_pl < z {
                    return Err(RingError::ModuliOrder { z, z_pl });
                }
                (z, z_pl)
            }
        })
    }
}

/// A ring of mean radius R under n radial forces. Public ids in brackets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ring {
    pub n: usize,
    pub r: f64,
    /// M_A/(F R) = ½(1/φ0 − cot φ0) [`cA`], Eqs. (6.2), (6.10a).
    pub c_a: f64,
    /// M_B/(F R) = ½(1/φ0 − 1/sin φ0) [`cB`], Eqs. (6.3), (6.10b).
    pub c_b: f64,
    /// Elastic section modulus, m³.
    pub z: f64,
    /// Plastic section modulus, m³.
    pub z_pl: f64,
    /// Yield strength, Pa.
    pub sigma_y: f64,
    /// σ_Y times the plane-strain factor where it applies (plastic moments).
    pub sigma_y_plastic: f64,
    /// The same with the book's factor 4/3 (its REMARK in 6.1), for the
    /// book's formulas.
    pub sigma_y_plastic_book: f64,
}

impl Ring {
    pub fn new(
        n: f64,
        r: f64,
        section: Section,
        sigma_y: f64,
        plane_strain: bool,
    ) -> Result<Self, RingError> {
        let n = in_range("n", n, 2.0, 12.0)?;
        if n.fract() != 0.0 {
            return Err(RingError::NotWholeNumber(n));
        }
        let n = n as usize;
        let r = positive("R", r)?;
        let sigma_y = positive("sigma_Y", sigma_y)?;
        let (z, z_pl) = section.moduli()?;
        let phi0 = PI / n as f64;
        Ok(Ring {
            n,
            r,
            c_a: 0.5 * (1.0 / phi0 - 1.0 / phi0.tan()),
            c_b: 0.5 * (1.0 / phi0 - 1.0 / phi0.sin()),
            z,
            z_pl,
            sigma_y,
            sigma_y_plastic: if plane_strain {
                sigma_y * PLANE_STRAIN_FACTOR
            } else {
                sigma_y
            },
            sigma_y_plastic_book: if plane_strain {
                sigma_y * PLANE_STRAIN_FACTOR_BOOK
            } else {
                sigma_y
            },
        })
    }

    /// Half the angle between two neighbouring forces, π/n.
    pub fn phi0(&self) -> f64 {
        PI / self.n as f64
    }

    /// Elastic bending moment at angle ψ from a midway section B
    /// (|ψ| ≤ φ0): ½ F R (1/φ0 − cos ψ/sin φ0); for n = 2 this is (6.1).
    pub fn moment_from_b(&self, force: f64, psi: f64) -> f64 {
        let phi0 = self.phi0();
        0.5 * force * self.r * (1.0 / phi0 - psi.cos() / phi0.sin())
    }

    /// Elastic bending moment at angle φ measured from a force, any φ.
    pub fn moment(&self, force: f64, phi: f64) -> f64 {
        let period = 2.0 * self.phi0();
        let from_force = phi.rem_euclid(period);
        self.moment_from_b(force, from_force - self.phi0())
    }

    /// Normal (hoop) force in section B, F/(2 sin φ0), N.
    pub fn hoop_force_b(&self, force: f64) -> f64 {
        force / (2.0 * self.phi0().sin())
    }

    /// Fully plastic moment σ_Y Z_pl, N·m, Eq. (6.7) (with the plane-strain factor if chosen).
    pub fn m_pl(&self) -> f64 {
        self.sigma_y_plastic * self.z_pl
    }

    /// The plastic moment as the book takes it (4/3 in plane strain), N·m.
    fn m_pl_book(&self) -> f64 {
        self.sigma_y_plastic_book * self.z_pl
    }

    /// Force at first yield, σ_Y Z/(c_A R), N; π σ_Y Z/R for n = 2, Eq. (6.5).
    pub fn f_yield(&self) -> f64 {
        self.sigma_y * self.z / (self.c_a * self.r)
    }

    /// Force at the first plastic hinge (at A), M_pl/(c_A R), N; Eq. (6.6) for n = 2.
    pub fn f_first_hinge(&self) -> f64 {
        self.m_pl() / (self.c_a * self.r)
    }

    /// Collapse load (4 M_pl/R)·cot(π/2n), N (corrected (6.11), errata A6).
    pub fn f_collapse(&self) -> f64 {
        4.0 * self.m_pl() / self.r / (0.5 * self.phi0()).tan()
    }

    /// The book's collapse load (4 M_pl/R)/sin(π/n), N, Eq. (6.11), with its
    /// plastic moment (4/3 in plane strain).
    pub fn f_collapse_book(&self) -> f64 {
        4.0 * self.m_pl_book() / self.r / self.phi0().sin()
    }

    /// Rigid-plastic flattening of the 2n-hinge mechanism: each arc between
    /// a force point A and a midway point B stays rigid (chord
    /// c = 2 R sin(φ0/2)) while the hinges at A and B turn. With β the angle
    /// O–A–B of the triangle of the centre O, A and B, A lies at radius
    /// r_A = c sin(φ0 + β)/sin φ0; every hinge turns by 2 dβ, so virtual work
    /// n F dr_A = 4 n M_pl dβ gives F = 4 M_pl sin φ0 /(c |cos(φ0 + β)|).
    /// Returns (radial displacement R − r_A of each force point, F) from the
    /// collapse load down to the points A meeting at the centre.
    pub fn flattening_curve(&self, samples: usize) -> Vec<(f64, f64)> {
        let phi0 = self.phi0();
        let chord = 2.0 * self.r * (0.5 * phi0).sin();
        let (beta_start, beta_end) = (0.5 * (PI - phi0), PI - phi0);
        (0..=samples)
            .map(|i| {
                let beta = beta_start + (beta_end - beta_start) * i as f64 / samples as f64;
                let r_a = chord * (phi0 + beta).sin() / phi0.sin();
                let force = 4.0 * self.m_pl() * phi0.sin() / (chord * (phi0 + beta).cos().abs());
                (self.r - r_a, force)
            })
            .collect()
    }

    /// Work of the mechanism from the start to the points A at the centre:
    /// 4 n M_pl · (π − φ0)/2; 2π M_pl for n = 2.
    pub fn w_mechanism(&self) -> f64 {
        2.0 * self.n as f64 * self.m_pl() * (PI - self.phi0())
    }

    /// The book's flattening work 4 M_pl, J, Eq. (6.9) (n = 2), with its
    /// plastic moment.
    pub fn w_flatten_book(&self) -> f64 {
        4.0 * self.m_pl_book()
    }
}

/// A zig-zag bar: arm a of the force about the folds, Sec. 6.2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZigZag {
    /// Elastic and plastic section moduli, m³.
    pub z: f64,
    pub z_pl: f64,
    pub sigma_y: f64,
    pub a: f64,
}

impl ZigZag {
    pub fn new(a: f64, section: Section, sigma_y: f64) -> Result<Self, RingError> {
        let (z, z_pl) = section.moduli()?;
        Ok(ZigZag {
            z,
            z_pl,
            sigma_y: positive("sigma_Y", sigma_y)?,
            a: positive("a", a)?,
        })
    }

    /// Moment at the folds, F a, N·m, Eq. (6.12).
    pub fn moment(&self, force: f64) -> f64 {
        force * self.a
    }

    /// Force at first yield, M_Y/a = σ_Y Z/a, N (Eqs. (6.4), (6.12)).
    pub fn f_yield(&self) -> f64 {
        self.sigma_y * self.z / self.a
    }

    /// σ_Y Z_pl, N·m, Eq. (6.7).
    pub fn m_pl(&self) -> f64 {
        self.sigma_y * self.z_pl
    }

    /// Force at which the plastic hinges form, M_pl/a, N.
    pub fn f_hinge(&self) -> f64 {
        self.m_pl() / self.a
    }

    /// The moment the hinges reach at large deformation, M_pl √2, N·m.
    pub fn m_final(&self) -> f64 {
        self.m_pl() * std::f64::consts::SQRT_2
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        MODULI_ORDER = "error.ring.moduli_order",
        WHOLE_NUMBER = "error.ring.whole_number",
    }
}
