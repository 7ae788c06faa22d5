//! Secs. 5.7–5.8: stress concentration at notches (Eqs. (5.20)–(5.21)) and
//! linear elastic fracture mechanics of a crack (Eqs. (5.22)–(5.27)).

use super::{finite, in_range, positive, reaches, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use thiserror::Error;

/// Why a notch or crack calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FractureError {
    Param(#[from] ParamError),
    AlphaBelowOne(f64),
    NotRepresentable,
}

impl Fault for FractureError {
    fn input(&self) -> Option<&'static str> {
        match self {
            FractureError::Param(p) => Some(p.input()),
            FractureError::AlphaBelowOne(_) => Some("alpha"),
            FractureError::NotRepresentable => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            FractureError::Param(p) => p.message(),
            FractureError::AlphaBelowOne(alpha) => message!(key::ALPHA, *alpha),
            FractureError::NotRepresentable => Message::key(crate::physics::key::NOT_REPRESENTABLE),
        }
    }
}

display_as_message!(FractureError);

/// A notch of stress concentration factor α under the nominal stress σ_nom
/// in a brittle material of strength σ_p.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Notch {
    /// Largest stress at the notch root α σ_nom (5.20), Pa.
    pub sigma_max: f64,
    /// Nominal stress at which the brittle part fails, σ_p/α (5.21), Pa.
    pub sigma_nom_fail: f64,
}

/// (5.20)–(5.21); α ≥ 1 (a notch never lowers the peak stress).
pub fn notch(alpha: f64, sigma_nom: f64, sigma_p: f64) -> Result<Notch, FractureError> {
    let alpha = positive("alpha", alpha)?;
    if alpha < 1.0 {
        return Err(FractureError::AlphaBelowOne(alpha));
    }
    let sigma_nom = super::non_negative("sigma_nom", sigma_nom)?;
    let sigma_p = positive("sigma_p", sigma_p)?;
    let n = Notch {
        sigma_max: alpha * sigma_nom,
        sigma_nom_fail: sigma_p / alpha,
    };
    if n.sigma_max.is_finite() && n.sigma_nom_fail > 0.0 {
        Ok(n)
    } else {
        Err(FractureError::NotRepresentable)
    }
}

/// A body with a crack of length l under the nominal stress σ (mode I).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crack {
    /// Stress intensity factor K_I = σ Y sqrt(l) (5.22), Pa·√m.
    pub k_i: f64,
    /// Fast fracture: K_I ≥ K_C (5.23).
    pub fails: bool,
    /// K_C/K_I.
    pub safety_factor: f64,
    /// Nominal stress that makes this crack grow, K_C/(Y sqrt(l)) (5.24), Pa.
    pub sigma_cr: f64,
    /// Crack length that grows under this stress, (K_C/(Y σ))² (5.25), m.
    pub l_cr: f64,
    /// Energy release rate K_I² (1 − ν²)/E, plane strain (5.27), J/m².
    pub g_i: f64,
    /// Its critical value K_C² (1 − ν²)/E, J/m².
    pub g_c: f64,
}

/// (5.22)–(5.27) for fracture toughness K_C (Pa·√m), shape factor Y, nominal
/// stress σ (Pa), crack length l (m), modulus E (Pa) and Poisson ratio ν.
pub fn crack(
    k_c: f64,
    y: f64,
    sigma: f64,
    l: f64,
    e: f64,
    nu: f64,
) -> Result<Crack, FractureError> {
    let k_c = positive("K_C", k_c)?;
    let y = positive("Y", y)?;
    let sigma = positive("sigma", sigma)?;
    let l = positive("l", l)?;
    let e = positive("E", e)?;
    let nu = in_range("nu", nu, 0.0, 0.5)?;
    let k_i = sigma * y * l.sqrt();
    let plane_strain = (1.0 - nu * nu) / e;
    let c = Crack {
        k_i,
        fails: reaches(k_i, k_c),
        safety_factor: k_c / k_i,
        sigma_cr: k_c / (y * l.sqrt()),
        l_cr: (k_c / (y * sigma)).powi(2),
        g_i: k_i * k_i * plane_strain,
        g_c: k_c * k_c * plane_strain,
    };
    for v in [c.k_i, c.safety_factor, c.sigma_cr, c.l_cr, c.g_i, c.g_c] {
        finite("sigma", v)?;
        if v <= 0.0 {
            return Err(FractureError::NotRepresentable);
        }
    }
    Ok(c)
}

/// The fracture toughness of a fracture energy Γ = G_C (J/m²), by (5.27)
/// solved for K: K_C = √(Γ E/(1 − ν²)) (plane strain), Pa·√m.
pub fn toughness_of_energy(gamma: f64, e: f64, nu: f64) -> Result<f64, FractureError> {
    let gamma = positive("Gamma", gamma)?;
    let e = positive("E", e)?;
    let nu = in_range("nu", nu, 0.0, 0.5)?;
    let k_c = (gamma * e / (1.0 - nu * nu)).sqrt();
    finite("Gamma", k_c)?;
    Ok(k_c)
}

/// The energy balance of a brittle body hit with the energy W (Sec. 5.8
/// after (5.27)): it can break through the cross-section S left at the
/// crack only if W exceeds the work Γ·S of making that much crack; the
/// energy makes at most W/Γ of new crack area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Breakage {
    /// Γ S, J.
    pub w_fracture: f64,
    /// W > Γ S: the energy suffices to break the body through (necessary,
    /// not sufficient: the crack must also run, (5.26)).
    pub through: bool,
    /// W/Γ, the largest crack area the impact can make, m².
    pub area_max: f64,
}

/// The check of Sec. 5.8 for fracture energy Γ (J/m²), remaining area S
/// (m²) and impact energy W (J).
pub fn breakage(gamma: f64, area: f64, energy: f64) -> Result<Breakage, FractureError> {
    let gamma = positive("Gamma", gamma)?;
    let area = positive("S", area)?;
    let energy = positive("W_imp", energy)?;
    let w_fracture = gamma * area;
    let area_max = energy / gamma;
    if !(w_fracture.is_finite() && area_max.is_finite()) || w_fracture <= 0.0 {
        return Err(FractureError::NotRepresentable);
    }
    Ok(Breakage {
        w_fracture,
        through: energy > w_fracture,
        area_max,
    })
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        ALPHA = "error.fracture.alpha",
    }
}
