//! Sec. 6.7: a closed gas cushion of constant contact area S and initial
//! height H0 compressed by δ, with a polytropic change p Vⁿ = p0 V0ⁿ
//! (Eqs. (6.17)–(6.25)).
//!
//! Corrections (errata A5, decision D5): the energy stored in the gas is the
//! work done on it, −∫ p dV, which is positive in compression; the book's
//! (6.24) has the opposite sign. With an ambient pressure p_amb behind the
//! body only p − p_amb brakes it, so the work taken from the body is
//! W_body = E_gas − p_amb·S·δ.

use super::{in_range, non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use crate::numerics::roots::brent;
use thiserror::Error;

/// Why a gas-cushion calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GasCushionError {
    Param(#[from] ParamError),
    CompressionTooLarge { delta: f64, h0: f64 },
    EnergyOutOfReach { energy: f64 },
}

impl Fault for GasCushionError {
    fn input(&self) -> Option<&'static str> {
        match self {
            GasCushionError::Param(p) => Some(p.input()),
            GasCushionError::CompressionTooLarge { .. } => Some("delta"),
            GasCushionError::EnergyOutOfReach { .. } => Some("E"),
        }
    }

    fn message(&self) -> Message {
        match self {
            GasCushionError::Param(p) => p.message(),
            GasCushionError::CompressionTooLarge { delta, h0 } => {
                message!(key::GAS_COMPRESSION_TOO_LARGE, *delta, *h0)
            }
            GasCushionError::EnergyOutOfReach { energy } => {
                message!(key::GAS_ENERGY_OUT_OF_REACH, *energy)
            }
        }
    }
}

display_as_message!(GasCushionError);

/// The cushion: p0 [Pa], H0 [m], S [m²], polytropic exponent n, and the
/// ambient pressure p_amb [Pa] acting behind the body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cushion {
    pub p0: f64,
    pub h0: f64,
    pub s: f64,
    pub n: f64,
    pub p_amb: f64,
}

/// The state at one compression δ. Public ids in brackets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CushionState {
    /// Compression δ, m [`delta`].
    pub delta: f64,
    /// Gas pressure, Pa [`p`], Eq. (6.19).
    pub p: f64,
    /// Pressure increase p − p0, Pa [`dp`], Eq. (6.23).
    pub dp: f64,
    /// p/p0 [`p_ratio`].
    pub p_ratio: f64,
    /// Braking force (p − p_amb)·S, N [`F`], Eq. (6.20) with D5.
    pub force: f64,
    /// Gas volume S (H0 − δ), m³ [`V`].
    pub v: f64,
    /// Energy stored in the gas, −∫ p dV, J [`E_gas`], corrected (6.24).
    pub e_gas: f64,
    /// Work taken from the body, E_gas − p_amb S δ, J [`W_body`].
    pub w_body: f64,
    /// The book's printed (6.24), p0 V0/(n−1)·[1 − (p/p0)^((n−1)/n)], J
    /// [`E_book`]; none for n = 1, where it is 0/0.
    pub e_book: Option<f64>,
}

/// Exponents this close to 1 use the isothermal (ln) form: the general form
/// loses digits to cancellation there.
const ISOTHERMAL_BAND: f64 = 1e-9;

impl Cushion {
    pub fn new(p0: f64, h0: f64, s: f64, n: f64, p_amb: f64) -> Result<Self, GasCushionError> {
        Ok(Cushion {
            p0: positive("p0", p0)?,
            h0: positive("H0", h0)?,
            s: positive("S", s)?,
            n: in_range("n", n, 1.0, 1.67)?,
            p_amb: non_negative("p_amb", p_amb)?,
        })
    }

    /// Initial volume S·H0, m³, Eq. (6.25).
    pub fn v0(&self) -> f64 {
        self.s * self.h0
    }

    /// Energy stored in the gas at compression δ (corrected (6.24), errata A5):
    /// p0 V0/(n−1)·[(V0/V)^(n−1) − 1], and p0 V0 ln(V0/V) for n = 1.
    pub fn e_gas(&self, delta: f64) -> f64 {
        // ln(V0/V) = −ln(1 − δ/H0), accurate for small δ as well.
        let log_ratio = -(-delta / self.h0).ln_1p();
        let e = self.n - 1.0;
        if e.abs() < ISOTHERMAL_BAND {
            self.p0 * self.v0() * log_ratio
        } else {
            self.p0 * self.v0() * (e * log_ratio).exp_m1() / e
        }
    }

    /// Work taken from the body, E_gas − p_amb S δ (decision D5).
    pub fn w_body(&self, delta: f64) -> f64 {
        self.e_gas(delta) - self.p_amb * self.s * delta
    }

    /// Gas pressure at compression δ, Eq. (6.19).
    pub fn pressure(&self, delta: f64) -> f64 {
        self.p0 * (1.0 - delta / self.h0).powf(-self.n)
    }

    /// Everything at compression δ (0 ≤ δ < H0).
    pub fn at(&self, delta: f64) -> Result<CushionState, GasCushionError> {
        non_negative("delta", delta)?;
        if delta >= self.h0 {
            return Err(GasCushionError::CompressionTooLarge { delta, h0: self.h0 });
        }
        let p = self.pressure(delta);
        let p_ratio = p / self.p0;
        let e = self.n - 1.0;
        let e_book = (e.abs() >= ISOTHERMAL_BAND)
            .then(|| self.p0 * self.v0() / e * (1.0 - p_ratio.powf(e / self.n)));
        Ok(CushionState {
            delta,
            p,
            dp: p - self.p0,
            p_ratio,
            force: (p - self.p_amb) * self.s,
            v: self.s * (self.h0 - delta),
            e_gas: self.e_gas(delta),
            w_body: self.w_body(delta),
            e_book,
        })
    }

    /// The compression at which the body has given up the work `energy`
    /// (W_body = energy), and the state there.
    ///
    /// W_body falls while p < p_amb and then rises without bound towards
    /// δ = H0, so the root is searched beyond the point where p = p_amb.
    pub fn for_energy(&self, energy: f64) -> Result<CushionState, GasCushionError> {
        positive("E", energy)?;
        let rising_from = if self.p_amb > self.p0 {
            self.h0 * (1.0 - (self.p0 / self.p_amb).powf(1.0 / self.n))
        } else {
            0.0
        };
        let near_end = self.h0 * (1.0 - 1e-12);
        let out_of_reach = GasCushionError::EnergyOutOfReach { energy };
        if self.w_body(near_end) <= energy {
            return Err(out_of_reach);
        }
        let delta = brent(|d| self.w_body(d) - energy, rising_from, near_end, 0.0, 200)
            .map_err(|_| out_of_reach)?;
        self.at(delta)
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        GAS_COMPRESSION_TOO_LARGE = "error.gas.compression_too_large",
        GAS_ENERGY_OUT_OF_REACH = "error.gas.energy_out_of_reach",
    }
}
