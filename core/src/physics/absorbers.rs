//! Secs. 6.4–6.5 and industrial practice: cellular materials, tube
//! absorbers, and the energy balance used to size a shock absorber.

use super::{in_range, non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use std::f64::consts::PI;
use thiserror::Error;

/// Why an absorber calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AbsorberError {
    Param(#[from] ParamError),
    DensityOrder { rho_star: f64, rho: f64 },
    ShortList { count: usize },
    DensificationBeforeYield { eps_y: f64, eps_d: f64 },
    NoMotion,
    NotWholeCount(f64),
}

impl Fault for AbsorberError {
    fn input(&self) -> Option<&'static str> {
        match self {
            AbsorberError::Param(p) => Some(p.input()),
            AbsorberError::DensityOrder { .. } => Some("rho_star"),
            AbsorberError::ShortList { .. } => Some("F_list"),
            AbsorberError::DensificationBeforeYield { .. } => Some("eps_d"),
            AbsorberError::NoMotion => None,
            AbsorberError::NotWholeCount(_) => Some("count"),
        }
    }

    fn message(&self) -> Message {
        match self {
            AbsorberError::Param(p) => p.message(),
            AbsorberError::DensityOrder { rho_star, rho } => {
                message!(key::DENSITY_ORDER, *rho_star, *rho)
            }
            AbsorberError::ShortList { count } => message!(key::SHORT_LIST, *count),
            AbsorberError::DensificationBeforeYield { eps_y, eps_d } => {
                message!(key::DENSIFICATION_BEFORE_YIELD, *eps_y, *eps_d)
            }
            AbsorberError::NoMotion => Message::key(key::NO_MOTION),
            AbsorberError::NotWholeCount(count) => message!(key::WHOLE_COUNT, *count),
        }
    }
}

display_as_message!(AbsorberError);

// ---------------------------------------------------------------------------
// 6.4 Cellular materials
// ---------------------------------------------------------------------------

/// Relative density r = ρ*/ρ from the two densities (Sec. 6.4).
pub fn relative_density(rho_star: f64, rho: f64) -> Result<f64, AbsorberError> {
    let (rho_star, rho) = (positive("rho_star", rho_star)?, positive("rho", rho)?);
    if rho_star > rho {
        return Err(AbsorberError::DensityOrder { rho_star, rho });
    }
    Ok(rho_star / rho)
}

/// A layer of cellular material. Public ids in brackets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cellular {
    /// Relative density ρ*/ρ [`r`].
    pub r: f64,
    /// Porosity 1 − r [`porosity`].
    pub porosity: f64,
    /// k = π²/(12 c) of (6.14) for a wall strip [`k`].
    pub k: f64,
    /// Elastic buckling stress of a wall, k E (t/L)², Pa [`sigma_cr`], Eqs. (6.13)–(6.14).
    pub sigma_cr: f64,
    /// Plateau force σ_pl·A, N [`F_plateau`].
    pub f_plateau: f64,
    /// Strain at the end of the elastic region, σ_pl/E*.
    pub eps_y: f64,
    /// Energy per unit volume up to densification, σ_pl (ε_d − ε_y/2), J/m³ [`w_volume`].
    pub w_volume: f64,
    /// Layer thickness that takes the energy before densification, m [`thickness`].
    pub thickness: f64,
    /// Stroke used, ε_d × thickness, m [`stroke`].
    pub stroke: f64,
}

/// Inputs of [`cellular`]: relative density r, wall thickness t and length L,
/// modulus E of the wall material, end constant c = K² of (6.13) (errata A7:
/// 1/4 for clamped ends), plateau stress σ_pl, modulus E* of the cellular
/// layer, densification strain ε_d, loaded area A, energy to absorb.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellularInputs {
    pub r: f64,
    pub t: f64,
    pub l: f64,
    pub e: f64,
    pub c: f64,
    pub sigma_pl: f64,
    pub e_star: f64,
    pub eps_d: f64,
    pub area: f64,
    pub energy: f64,
}

pub fn cellular(i: CellularInputs) -> Result<Cellular, AbsorberError> {
    let r = in_range("rho_rel", i.r, 0.0, 1.0)?;
    let t = positive("t", i.t)?;
    let l = positive("L", i.l)?;
    let e = positive("E", i.e)?;
    let c = positive("c", i.c)?;
    let sigma_pl = positive("sigma_pl", i.sigma_pl)?;
    let e_star = positive("E_star", i.e_star)?;
    let eps_d = in_range("eps_d", i.eps_d, 0.0, 1.0)?;
    let area = positive("A", i.area)?;
    let energy = positive("E_abs", i.energy)?;
    let eps_y = sigma_pl / e_star;
    if eps_y >= eps_d {
        return Err(AbsorberError::DensificationBeforeYield { eps_y, eps_d });
    }
    let k = PI * PI / (12.0 * c);
    let w_volume = sigma_pl * (eps_d - 0.5 * eps_y);
    let thickness = energy / (area * w_volume);
    Ok(Cellular {
        r,
        porosity: 1.0 - r,
        k,
        sigma_cr: k * e * (t / l).powi(2),
        f_plateau: sigma_pl * area,
        eps_y,
        w_volume,
        thickness,
        stroke: eps_d * thickness,
    })
}

impl Cellular {
    /// The idealised three-region curve of Fig. 6.6: linear up to σ_pl at
    /// ε_y, the plateau up to ε_d, then densification, where the stress
    /// rises as σ_pl ((1 − ε_d)/(1 − ε))³ towards full compaction.
    pub fn stress(&self, sigma_pl: f64, eps_d: f64, eps: f64) -> f64 {
        if eps <= self.eps_y {
            sigma_pl * eps / self.eps_y
        } else if eps <= eps_d {
            sigma_pl
        } else {
            sigma_pl * ((1.0 - eps_d) / (1.0 - eps)).powi(3)
        }
    }
}

// ---------------------------------------------------------------------------
// 6.5 Tearing and inversion of tubes
// ---------------------------------------------------------------------------

/// Work of a tube absorber. Public ids in brackets.
#[derive(Debug, Clone, PartialEq)]
pub struct Tube {
    /// W = F x, J [`W`], Eqs. (6.15)–(6.16).
    pub w: f64,
    /// Specific energy absorption W/m, J/kg [`SEA`].
    pub sea: f64,
}

/// A force–stroke record at equal stroke steps over the stroke x.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceRecord {
    /// Work by the trapezoidal rule, J [`W_list`].
    pub w: f64,
    /// Mean force W/x, N [`F_mean_list`].
    pub f_mean: f64,
    /// Peak force, N [`F_peak_list`].
    pub f_peak: f64,
    /// Crush force efficiency F_mean/F_peak [`CFE`].
    pub cfe: f64,
    /// The record as (stroke, force) points.
    pub points: Vec<(f64, f64)>,
}

pub fn tube(force: f64, stroke: f64, mass: f64) -> Result<Tube, AbsorberError> {
    let w = positive("F", force)? * positive("x", stroke)?;
    Ok(Tube {
        w,
        sea: w / positive("m_abs", mass)?,
    })
}

/// Work, mean and peak force of forces measured at equal steps from 0 to x
/// (the first value at zero stroke).
pub fn force_record(forces: &[f64], stroke: f64) -> Result<ForceRecord, AbsorberError> {
    let stroke = positive("x", stroke)?;
    if forces.len() < 2 {
        return Err(AbsorberError::ShortList {
            count: forces.len(),
        });
    }
    for f in forces {
        non_negative("F_list", *f)?;
    }
    let step = stroke / (forces.len() - 1) as f64;
    let w: f64 = forces.windows(2).map(|p| 0.5 * (p[0] + p[1]) * step).sum();
    let f_peak = forces.iter().copied().fold(0.0, f64::max);
    let f_mean = w / stroke;
    positive("F_list", f_peak)?;
    Ok(ForceRecord {
        w,
        f_mean,
        f_peak,
        cfe: f_mean / f_peak,
        points: forces
            .iter()
            .enumerate()
            .map(|(i, f)| (i as f64 * step, *f))
            .collect(),
    })
}

// ---------------------------------------------------------------------------
// Sizing an industrial shock absorber
// ---------------------------------------------------------------------------

/// How the load moves into the absorber.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// Mass m at velocity v, pushed on by a propelling force F.
    Horizontal { m: f64, v: f64, f: f64 },
    /// Mass m falling from height h (v = √(2 g h)), gravity and F pushing on.
    FreeFall { m: f64, h: f64, f: f64, g: f64 },
    /// Mass m sliding without friction down a slope of angle α from a height
    /// h, pushed on by m g sin α and F.
    Inclined {
        m: f64,
        h: f64,
        angle: f64,
        f: f64,
        g: f64,
    },
    /// A body of moment of inertia J turning at ω, driven by a torque T,
    /// striking the absorber at radius R.
    Rotating {
        j: f64,
        omega: f64,
        torque: f64,
        radius: f64,
    },
}

/// The sizing balance. Public ids in brackets; `*_each` per absorber.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sizing {
    /// Impact velocity at the absorber, m/s [`v_impact`].
    pub v: f64,
    /// Mass the absorber feels from inertia alone: m, or J/R², kg.
    pub m_inertia: f64,
    /// Force that keeps pushing during the stroke, N [`F_drive`].
    pub f_drive: f64,
    /// Kinetic energy ½ m v² (or ½ J ω²), J [`E_kin`].
    pub e_kin: f64,
    /// Drive work over the stroke F_drive·s, J [`E_drive`].
    pub e_drive: f64,
    /// E_kin + E_drive per cycle, J [`E_total`].
    pub e_total: f64,
    /// Energy per hour, J [`E_hour`].
    pub e_hour: f64,
    /// Mean heat load, energy per cycle times cycles per second, W [`P_mean`].
    pub p_mean: f64,
    /// Effective mass 2 E_total/v², kg [`m_eff`].
    pub m_eff: f64,
    /// Peak force E_total/(η s), N [`F_peak`].
    pub f_peak: f64,
    /// Peak deceleration (F_peak − F_drive)/m_inertia, m/s² [`a_max`].
    pub a_max: f64,
    /// Stopping time at a constant force, 2 s/v, s [`t_stop`].
    pub t_stop: f64,
}

/// Sizes an absorber of stroke s working `cycle_rate` cycles per second, with the
/// force efficiency η = mean force / peak force of its characteristic.
///
/// Energy balance over the stroke: the absorber must take the kinetic energy
/// at contact and the work the drive (propelling force, gravity, torque) does
/// while the body travels the stroke s; a characteristic of efficiency η
/// carries that energy at a peak force E/(η s).
pub fn size(
    motion: Motion,
    stroke: f64,
    cycle_rate: f64,
    efficiency: f64,
) -> Result<Sizing, AbsorberError> {
    let s = positive("s", stroke)?;
    let cycle_rate = non_negative("cycles", cycle_rate)?;
    let eta = in_range("eta", efficiency, 0.0, 1.0)?;
    positive("eta", eta)?;
    let (v, m_inertia, f_drive, e_kin) = match motion {
        Motion::Horizontal { m, v, f } => {
            let (m, v) = (positive("m", m)?, non_negative("v", v)?);
            (v, m, non_negative("F", f)?, 0.5 * m * v * v)
        }
        Motion::FreeFall { m, h, f, g } => {
            let (m, h, g) = (positive("m", m)?, non_negative("h", h)?, positive("g", g)?);
            (
                (2.0 * g * h).sqrt(),
                m,
                m * g + non_negative("F", f)?,
                m * g * h,
            )
        }
        Motion::Inclined { m, h, angle, f, g } => {
            let (m, h, g) = (positive("m", m)?, non_negative("h", h)?, positive("g", g)?);
            let angle = in_range("angle", angle, 0.0, PI / 2.0)?;
            let drive = m * g * angle.sin() + non_negative("F", f)?;
            ((2.0 * g * h).sqrt(), m, drive, m * g * h)
        }
        Motion::Rotating {
            j,
            omega,
            torque,
            radius,
        } => {
            let (j, omega) = (positive("J", j)?, non_negative("omega", omega)?);
            let radius = positive("R", radius)?;
            let torque = non_negative("T", torque)?;
            (
                omega * radius,
                j / (radius * radius),
                torque / radius,
                0.5 * j * omega * omega,
            )
        }
    };
    if v <= 0.0 {
        return Err(AbsorberError::NoMotion);
    }
    let e_drive = f_drive * s;
    let e_total = e_kin + e_drive;
    let p_mean = e_total * cycle_rate;
    let f_peak = e_total / (eta * s);
    Ok(Sizing {
        v,
        m_inertia,
        f_drive,
        e_kin,
        e_drive,
        e_total,
        e_hour: p_mean * 3600.0,
        p_mean,
        m_eff: 2.0 * e_total / (v * v),
        f_peak,
        a_max: (f_peak - f_drive) / m_inertia,
        t_stop: 2.0 * s / v,
    })
}

/// The number of absorbers sharing the load in parallel: a whole number from 1 to 100.
pub fn absorber_count(count: f64) -> Result<f64, AbsorberError> {
    let count = in_range("count", count, 1.0, 100.0)?;
    if count.fract() != 0.0 {
        return Err(AbsorberError::NotWholeCount(count));
    }
    Ok(count)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        DENSIFICATION_BEFORE_YIELD = "error.absorber.densification_before_yield",
        DENSITY_ORDER = "error.absorber.density_order",
        NO_MOTION = "error.absorber.no_motion",
        SHORT_LIST = "error.absorber.short_list",
        WHOLE_COUNT = "error.absorber.whole_count",
    }
}
