//! Secs. 5.2–5.3: idealised stress–strain laws of ductile materials
//! (Eqs. (5.2)–(5.4)), the tensile and impact test characteristics
//! (Eqs. (5.5)–(5.7)) and the creep of viscoelastic bodies (Fig. 5.5, Eq. (5.8)).

use super::{finite, non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use thiserror::Error;

/// Why a material calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MaterialError {
    Param(#[from] ParamError),
    AboveYield { sigma: f64, sigma_y: f64 },
    PowerBelowElastic { eps_power: f64, eps_y: f64 },
    HardeningAboveElastic { e_pl: f64, e: f64 },
    PowerExponentBelowOne { m: f64 },
    Shorter { lu: f64, l0: f64 },
    Wider { su: f64, s0: f64 },
    PronyLengths { c: usize, tau: usize },
    NotRepresentable,
}

impl Fault for MaterialError {
    fn input(&self) -> Option<&'static str> {
        match self {
            MaterialError::Param(p) => Some(p.input()),
            MaterialError::AboveYield { .. } => Some("sigma"),
            MaterialError::PowerBelowElastic { .. } => Some("K"),
            MaterialError::HardeningAboveElastic { .. } => Some("E_pl"),
            MaterialError::PowerExponentBelowOne { .. } => Some("m"),
            MaterialError::Shorter { .. } => Some("Lu"),
            MaterialError::Wider { .. } => Some("Su"),
            MaterialError::PronyLengths { .. } => Some("tau_list"),
            MaterialError::NotRepresentable => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            MaterialError::Param(p) => p.message(),
            MaterialError::AboveYield { sigma, sigma_y } => {
                message!(key::ABOVE_YIELD, *sigma, *sigma_y)
            }
            MaterialError::PowerBelowElastic { eps_power, eps_y } => {
                message!(key::POWER_BELOW_ELASTIC, *eps_power, *eps_y)
            }
            MaterialError::HardeningAboveElastic { e_pl, e } => {
                message!(key::HARDENING_ABOVE_ELASTIC, *e_pl, *e)
            }
            MaterialError::PowerExponentBelowOne { m } => {
                message!(key::POWER_EXPONENT_BELOW_ONE, *m)
            }
            MaterialError::Shorter { lu, l0 } => message!(key::SHORTER, *lu, *l0),
            MaterialError::Wider { su, s0 } => message!(key::WIDER, *su, *s0),
            MaterialError::PronyLengths { c, tau } => {
                message!(key::PRONY_LENGTHS, *c, *tau)
            }
            MaterialError::NotRepresentable => Message::key(crate::physics::key::NOT_REPRESENTABLE),
        }
    }
}

display_as_message!(MaterialError);

/// The stress unit of the power law's constant K: ε = K (σ/1 MPa)^m.
pub const POWER_LAW_STRESS_UNIT: f64 = 1e6;

/// An idealised tensile stress–strain law (Fig. 5.2), stresses in Pa.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Law {
    /// (5.2): ε = σ/E, then ε = ε_Y + (σ − σ_Y)/E' with the hardening modulus E'.
    Bilinear { e: f64, sigma_y: f64, e_pl: f64 },
    /// (5.3): ε = σ/E, then ε = K σ^m (σ in MPa). Where K σ_Y^m exceeds
    /// ε_Y the strain runs along a yield plateau at σ_Y up to K σ_Y^m.
    Power {
        e: f64,
        sigma_y: f64,
        k: f64,
        m: f64,
    },
    /// (5.4): ε = σ/E, then σ = σ_Y (no hardening).
    Ideal { e: f64, sigma_y: f64 },
}

/// A point of the diagram and the work done on the material up to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StressStrainPoint {
    pub sigma: f64,
    pub eps: f64,
    /// Strain at the yield stress σ_Y/E.
    pub eps_y: f64,
    /// Strain-energy density ∫σ dε up to the point, J/m³ (the area under the curve).
    pub w: f64,
    /// The part recovered on elastic unloading, σ²/(2E), J/m³.
    pub w_el: f64,
    /// The part dissipated in plastic flow, w − w_el, J/m³.
    pub w_pl: f64,
}

impl Law {
    /// Checks the constants.
    pub fn validated(self) -> Result<Law, MaterialError> {
        match self {
            Law::Bilinear { e, sigma_y, e_pl } => {
                positive("E", e)?;
                positive("sigma_Y", sigma_y)?;
                positive("E_pl", e_pl)?;
                // A plastic strain cannot shrink as the load grows: the
                // curve beyond yield must be less steep than the elastic line.
                if e_pl >= e {
                    return Err(MaterialError::HardeningAboveElastic { e_pl, e });
                }
            }
            Law::Power { e, sigma_y, k, m } => {
                positive("E", e)?;
                positive("sigma_Y", sigma_y)?;
                positive("K", k)?;
                positive("m", m)?;
                // dε/dσ = K m σ^(m−1) falls with σ for m < 1, so beyond some
                // stress the curve would be steeper than the elastic line.
                if m < 1.0 {
                    return Err(MaterialError::PowerExponentBelowOne { m });
                }
                let eps_power = k * (sigma_y / POWER_LAW_STRESS_UNIT).powf(m);
                let eps_y = sigma_y / e;
                if eps_power.is_nan() || eps_power < eps_y * (1.0 - 1e-9) {
                    return Err(MaterialError::PowerBelowElastic { eps_power, eps_y });
                }
            }
            Law::Ideal { e, sigma_y } => {
                positive("E", e)?;
                positive("sigma_Y", sigma_y)?;
            }
        }
        Ok(self)
    }

    pub fn e(&self) -> f64 {
        match *self {
            Law::Bilinear { e, .. } | Law::Power { e, .. } | Law::Ideal { e, .. } => e,
        }
    }

    pub fn sigma_y(&self) -> f64 {
        match *self {
            Law::Bilinear { sigma_y, .. }
            | Law::Power { sigma_y, .. }
            | Law::Ideal { sigma_y, .. } => sigma_y,
        }
    }

    pub fn eps_y(&self) -> f64 {
        self.sigma_y() / self.e()
    }

    /// End of the yield plateau of the power law, K σ_Y^m (= ε_Y without one).
    fn eps_plateau(&self) -> f64 {
        match *self {
            Law::Power { sigma_y, k, m, .. } => k * (sigma_y / POWER_LAW_STRESS_UNIT).powf(m),
            _ => self.eps_y(),
        }
    }

    /// The strain at the stress σ ≥ 0; the ideal material has none above σ_Y.
    pub fn strain(&self, sigma: f64) -> Result<f64, MaterialError> {
        let sigma = non_negative("sigma", sigma)?;
        let sigma_y = self.sigma_y();
        if sigma <= sigma_y {
            return Ok(sigma / self.e());
        }
        match *self {
            Law::Bilinear { e_pl, .. } => Ok(self.eps_y() + (sigma - sigma_y) / e_pl),
            Law::Power { k, m, .. } => Ok(finite(
                "sigma",
                k * (sigma / POWER_LAW_STRESS_UNIT).powf(m),
            )?),
            Law::Ideal { .. } => Err(MaterialError::AboveYield { sigma, sigma_y }),
        }
    }

    /// The stress at the strain ε ≥ 0.
    pub fn stress(&self, eps: f64) -> f64 {
        let eps_y = self.eps_y();
        if eps <= eps_y {
            return self.e() * eps;
        }
        match *self {
            Law::Bilinear { sigma_y, e_pl, .. } => sigma_y + e_pl * (eps - eps_y),
            Law::Power { sigma_y, k, m, .. } => {
                if eps <= self.eps_plateau() {
                    sigma_y
                } else {
                    POWER_LAW_STRESS_UNIT * (eps / k).powf(1.0 / m)
                }
            }
            Law::Ideal { sigma_y, .. } => sigma_y,
        }
    }

    /// The strain-energy density ∫₀^ε σ dε, closed forms, J/m³.
    pub fn energy(&self, eps: f64) -> f64 {
        let (eps_y, sigma_y) = (self.eps_y(), self.sigma_y());
        if eps <= eps_y {
            return 0.5 * self.e() * eps * eps;
        }
        let elastic = 0.5 * sigma_y * eps_y;
        match *self {
            Law::Bilinear { .. } => elastic + 0.5 * (sigma_y + self.stress(eps)) * (eps - eps_y),
            Law::Ideal { .. } => elastic + sigma_y * (eps - eps_y),
            Law::Power { k, m, .. } => {
                let plateau_end = self.eps_plateau();
                if eps <= plateau_end {
                    return elastic + sigma_y * (eps - eps_y);
                }
                // ∫σ dε with dε = K m σ^(m−1) dσ (σ in MPa).
                let s = self.stress(eps) / POWER_LAW_STRESS_UNIT;
                let s_y = sigma_y / POWER_LAW_STRESS_UNIT;
                elastic
                    + sigma_y * (plateau_end - eps_y)
                    + POWER_LAW_STRESS_UNIT * k * m / (m + 1.0)
                        * (s.powf(m + 1.0) - s_y.powf(m + 1.0))
            }
        }
    }

    /// The point at the strain ε ≥ 0.
    pub fn at_strain(&self, eps: f64) -> Result<StressStrainPoint, MaterialError> {
        let eps = non_negative("eps", eps)?;
        let sigma = self.stress(eps);
        let w = self.energy(eps);
        let w_el = (0.5 * sigma * sigma / self.e()).min(w);
        let p = StressStrainPoint {
            sigma,
            eps,
            eps_y: self.eps_y(),
            w,
            w_el,
            w_pl: (w - w_el).max(0.0),
        };
        if [p.sigma, p.w, p.w_el, p.w_pl, p.eps_y]
            .iter()
            .all(|v| v.is_finite())
        {
            Ok(p)
        } else {
            Err(MaterialError::NotRepresentable)
        }
    }

    /// The point at the stress σ ≥ 0 (on the power law's plateau: its start).
    pub fn at_stress(&self, sigma: f64) -> Result<StressStrainPoint, MaterialError> {
        let eps = self.strain(sigma)?;
        let mut p = self.at_strain(eps)?;
        p.sigma = sigma;
        Ok(p)
    }
}

/// Tensile and impact test characteristics (Eqs. (5.5)–(5.7)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaterialTests {
    /// Ductility A = (L_u − L0)/L0 (5.5).
    pub a: f64,
    /// Contraction Z = (S0 − S_u)/S0 (5.6).
    pub z: f64,
    /// Notch toughness KC = K/S0 of the notched section, J/m² (5.7).
    pub kc: f64,
}

/// (5.5)–(5.7) from the measured lengths, areas, impact work and notch area.
pub fn material_tests(
    l0: f64,
    lu: f64,
    s0: f64,
    su: f64,
    k: f64,
    s_notch: f64,
) -> Result<MaterialTests, MaterialError> {
    let l0 = positive("L0", l0)?;
    let lu = positive("Lu", lu)?;
    let s0 = positive("S0", s0)?;
    let su = non_negative("Su", su)?;
    let k = non_negative("K", k)?;
    let s_notch = positive("S_notch", s_notch)?;
    if lu < l0 {
        return Err(MaterialError::Shorter { lu, l0 });
    }
    if su > s0 {
        return Err(MaterialError::Wider { su, s0 });
    }
    let t = MaterialTests {
        a: (lu - l0) / l0,
        z: (s0 - su) / s0,
        kc: k / s_notch,
    };
    if [t.a, t.z, t.kc].iter().all(|v| v.is_finite()) {
        Ok(t)
    } else {
        Err(MaterialError::NotRepresentable)
    }
}

/// Ductility demanded for common steel structures in 5.2: A5 ≥ 15 %.
pub const DUCTILITY_DEMANDED: f64 = 0.15;
/// Strength over yield demanded in 5.2: σ_p at least 20 % above σ_Y.
pub const STRENGTH_RATIO_DEMANDED: f64 = 1.2;

/// A linear viscoelastic body (Fig. 5.5), moduli in Pa, viscosities in Pa·s.
#[derive(Debug, Clone, PartialEq)]
pub enum Viscoelastic {
    /// Spring E and dashpot η in series.
    Maxwell { e: f64, eta: f64 },
    /// Spring E and dashpot η in parallel.
    KelvinVoigt { e: f64, eta: f64 },
    /// Standard linear solid: spring E in series with a Kelvin–Voigt body (E2, η).
    Sls { e: f64, e2: f64, eta: f64 },
    /// A creep series after (5.8): instantaneous compliance C0 and retarded
    /// compliances C_j with retardation times τ_j, 1/Pa and s.
    Prony { c0: f64, terms: Vec<(f64, f64)> },
}

impl Viscoelastic {
    /// A Prony series from the two lists, which must be of equal length.
    pub fn prony(c0: f64, c: &[f64], tau: &[f64]) -> Result<Self, MaterialError> {
        if c.len() != tau.len() {
            return Err(MaterialError::PronyLengths {
                c: c.len(),
                tau: tau.len(),
            });
        }
        Ok(Viscoelastic::Prony {
            c0,
            terms: c.iter().copied().zip(tau.iter().copied()).collect(),
        })
    }

    /// Checks the constants.
    pub fn validated(self) -> Result<Self, MaterialError> {
        match &self {
            Viscoelastic::Maxwell { e, eta } | Viscoelastic::KelvinVoigt { e, eta } => {
                positive("E", *e)?;
                positive("eta", *eta)?;
            }
            Viscoelastic::Sls { e, e2, eta } => {
                positive("E", *e)?;
                positive("E2", *e2)?;
                positive("eta", *eta)?;
            }
            Viscoelastic::Prony { c0, terms } => {
                non_negative("C0", *c0)?;
                for &(c, tau) in terms {
                    positive("C_list", c)?;
                    positive("tau_list", tau)?;
                }
            }
        }
        Ok(self)
    }

    /// Creep compliance J(t) = ε(t)/σ0 under a stress step σ0 at t = 0, 1/Pa;
    /// 0 before the step.
    ///
    /// Maxwell 1/E + t/η; Kelvin–Voigt (1 − e^(−t/τ))/E, τ = η/E;
    /// SLS 1/E + (1 − e^(−t/τ))/E2, τ = η/E2; Prony C0 + Σ C_j (1 − e^(−t/τ_j)).
    /// The book writes (5.8) as C0' + Σ C_j' e^(−t/τ_j): the same series with
    /// C0' = C0 + Σ C_j and C_j' = −C_j (τ_j are retardation times, errata B17).
    pub fn compliance(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let retarded = |c: f64, tau: f64| -c * (-t / tau).exp_m1();
        match self {
            Viscoelastic::Maxwell { e, eta } => 1.0 / e + t / eta,
            Viscoelastic::KelvinVoigt { e, eta } => retarded(1.0 / e, eta / e),
            Viscoelastic::Sls { e, e2, eta } => 1.0 / e + retarded(1.0 / e2, eta / e2),
            Viscoelastic::Prony { c0, terms } => {
                c0 + terms.iter().map(|&(c, tau)| retarded(c, tau)).sum::<f64>()
            }
        }
    }

    /// J(0⁺): the instantaneous response.
    pub fn instantaneous(&self) -> f64 {
        self.compliance(0.0)
    }

    /// J(∞), or `None` for the Maxwell body, which flows without limit.
    pub fn long_time(&self) -> Option<f64> {
        match self {
            Viscoelastic::Maxwell { .. } => None,
            Viscoelastic::KelvinVoigt { e, .. } => Some(1.0 / e),
            Viscoelastic::Sls { e, e2, .. } => Some(1.0 / e + 1.0 / e2),
            Viscoelastic::Prony { c0, terms } => Some(c0 + terms.iter().map(|t| t.0).sum::<f64>()),
        }
    }

    /// The characteristic times: retardation times of the Kelvin–Voigt
    /// elements, or the Maxwell body's relaxation time η/E.
    pub fn times(&self) -> Vec<f64> {
        match self {
            Viscoelastic::Maxwell { e, eta } | Viscoelastic::KelvinVoigt { e, eta } => {
                vec![eta / e]
            }
            Viscoelastic::Sls { e2, eta, .. } => vec![eta / e2],
            Viscoelastic::Prony { terms, .. } => terms.iter().map(|t| t.1).collect(),
        }
    }

    /// Strain at time t under σ0 applied at t = 0 and removed at t_hold
    /// (Boltzmann superposition): σ0 [J(t) − J(t − t_hold)].
    pub fn creep_recovery(&self, sigma0: f64, t_hold: f64, t: f64) -> f64 {
        sigma0 * (self.compliance(t) - self.compliance(t - t_hold))
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        ABOVE_YIELD = "error.materials.above_yield",
        HARDENING_ABOVE_ELASTIC = "error.materials.hardening_above_elastic",
        POWER_BELOW_ELASTIC = "error.materials.power_below_elastic",
        POWER_EXPONENT_BELOW_ONE = "error.materials.power_exponent_below_one",
        PRONY_LENGTHS = "error.materials.prony_lengths",
        SHORTER = "error.materials.shorter",
        WIDER = "error.materials.wider",
    }
}
