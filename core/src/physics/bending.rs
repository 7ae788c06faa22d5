//! Sec. 5.5: elastic and plastic section moduli (Table 5.1, extended) and
//! elastic–plastic bending of a rectangular beam of ideal elastic–plastic
//! material with the same yield stress in tension and compression
//! (Figs. 5.7–5.9, Eqs. (5.9)–(5.14)).

use super::{finite, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use std::f64::consts::PI;
use thiserror::Error;

/// Why a section or a bending state cannot be computed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BendingError {
    Param(#[from] ParamError),
    BoreTooLarge { d: f64, outer: f64 },
    WebTooWide { t_w: f64, b: f64 },
    FlangesTooThick { t_f: f64, h: f64 },
    NotRepresentable,
}

impl Fault for BendingError {
    fn input(&self) -> Option<&'static str> {
        match self {
            BendingError::Param(p) => Some(p.input()),
            BendingError::BoreTooLarge { .. } => Some("d"),
            BendingError::WebTooWide { .. } => Some("t_w"),
            BendingError::FlangesTooThick { .. } => Some("t_f"),
            BendingError::NotRepresentable => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            BendingError::Param(p) => p.message(),
            BendingError::BoreTooLarge { d, outer } => message!(key::BORE, *d, *outer),
            BendingError::WebTooWide { t_w, b } => message!(key::WEB, *t_w, *b),
            BendingError::FlangesTooThick { t_f, h } => message!(key::FLANGES, *t_f, *h),
            BendingError::NotRepresentable => Message::key(crate::physics::key::NOT_REPRESENTABLE),
        }
    }
}

display_as_message!(BendingError);

/// A cross-section symmetric about its neutral axis (bending about the
/// horizontal axis, z measured upwards from it), dimensions in m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Section {
    Rectangle {
        b: f64,
        h: f64,
    },
    Circle {
        d: f64,
    },
    /// Outer diameter `d_out`, bore `d_in` (0 ≤ d_in < d_out).
    Tube {
        d_out: f64,
        d_in: f64,
    },
    /// Symmetric I-profile: flange width `b`, total height `h`, flange
    /// thickness `t_f`, web thickness `t_w`.
    IBeam {
        b: f64,
        h: f64,
        t_f: f64,
        t_w: f64,
    },
}

/// Elastic and plastic properties of a section (Table 5.1, extended).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionProperties {
    /// Area S, m².
    pub area: f64,
    /// Second moment of area about the neutral axis J, m⁴.
    pub j: f64,
    /// Elastic section modulus Z = J/z_max, m³ (M_K = σ_Y Z, (5.10)).
    pub z: f64,
    /// Plastic section modulus Z_pl = ∫|z| dS, m³ (M_M = σ_Y Z_pl, (5.13)).
    pub z_pl: f64,
    /// Half the height, the distance of the outer fibre, m.
    pub z_max: f64,
}

impl SectionProperties {
    /// Z_pl/Z = M_M/M_K, the reserve beyond first yield.
    pub fn ratio(&self) -> f64 {
        self.z_pl / self.z
    }
}

impl Section {
    /// Checks the dimensions.
    pub fn validated(self) -> Result<Section, BendingError> {
        match self {
            Section::Rectangle { b, h } => {
                positive("b", b)?;
                positive("h", h)?;
            }
            Section::Circle { d } => {
                positive("D", d)?;
            }
            Section::Tube { d_out, d_in } => {
                positive("D", d_out)?;
                super::non_negative("d", d_in)?;
                if d_in >= d_out {
                    return Err(BendingError::BoreTooLarge {
                        d: d_in,
                        outer: d_out,
                    });
                }
            }
            Section::IBeam { b, h, t_f, t_w } => {
                positive("B", b)?;
                positive("H", h)?;
                positive("t_f", t_f)?;
                positive("t_w", t_w)?;
                if t_w > b {
                    return Err(BendingError::WebTooWide { t_w, b });
                }
                if 2.0 * t_f >= h {
                    return Err(BendingError::FlangesTooThick { t_f, h });
                }
            }
        }
        let p = self.properties();
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if [p.area, p.j, p.z, p.z_pl].into_iter().all(ok) && p.ratio().is_finite() {
            Ok(self)
        } else {
            Err(BendingError::NotRepresentable)
        }
    }

    /// Width of the section at height z above the neutral axis (0 outside).
    pub fn width_at(&self, z: f64) -> f64 {
        let z = z.abs();
        let chord = |d: f64| {
            let r = 0.5 * d;
            if z < r {
                2.0 * (r * r - z * z).sqrt()
            } else {
                0.0
            }
        };
        match *self {
            Section::Rectangle { b, h } => {
                if z <= 0.5 * h {
                    b
                } else {
                    0.0
                }
            }
            Section::Circle { d } => chord(d),
            Section::Tube { d_out, d_in } => chord(d_out) - chord(d_in),
            Section::IBeam { b, h, t_f, t_w } => {
                if z > 0.5 * h {
                    0.0
                } else if z > 0.5 * h - t_f {
                    b
                } else {
                    t_w
                }
            }
        }
    }

    /// Closed forms of S, J, Z and Z_pl.
    pub fn properties(&self) -> SectionProperties {
        let (area, j, z_pl, z_max) = match *self {
            Section::Rectangle { b, h } => (b * h, b * h.powi(3) / 12.0, b * h * h / 4.0, 0.5 * h),
            // Z_pl = D³/6 (Table 5.1 writes d³/6 with D declared, errata B15).
            Section::Circle { d } => (
                PI * d * d / 4.0,
                PI * d.powi(4) / 64.0,
                d.powi(3) / 6.0,
                0.5 * d,
            ),
            Section::Tube { d_out, d_in } => (
                PI * (d_out * d_out - d_in * d_in) / 4.0,
                PI * (d_out.powi(4) - d_in.powi(4)) / 64.0,
                (d_out.powi(3) - d_in.powi(3)) / 6.0,
                0.5 * d_out,
            ),
            Section::IBeam { b, h, t_f, t_w } => {
                let hw = h - 2.0 * t_f;
                (
                    2.0 * b * t_f + hw * t_w,
                    (b * h.powi(3) - (b - t_w) * hw.powi(3)) / 12.0,
                    b * t_f * (h - t_f) + t_w * hw * hw / 4.0,
                    0.5 * h,
                )
            }
        };
        SectionProperties {
            area,
            j,
            z: j / z_max,
            z_pl,
            z_max,
        }
    }

    /// The outline to scale (closed polygons, m): the outer boundary and, for
    /// a tube, the bore.
    pub fn outline(&self) -> Vec<Vec<(f64, f64)>> {
        let circle = |d: f64| -> Vec<(f64, f64)> {
            (0..=96)
                .map(|i| {
                    let a = 2.0 * PI * i as f64 / 96.0;
                    (0.5 * d * a.cos(), 0.5 * d * a.sin())
                })
                .collect()
        };
        match *self {
            Section::Rectangle { b, h } => {
                let (x, y) = (0.5 * b, 0.5 * h);
                vec![vec![(-x, -y), (x, -y), (x, y), (-x, y), (-x, -y)]]
            }
            Section::Circle { d } => vec![circle(d)],
            Section::Tube { d_out, d_in } => {
                if d_in > 0.0 {
                    vec![circle(d_out), circle(d_in)]
                } else {
                    vec![circle(d_out)]
                }
            }
            Section::IBeam { b, h, t_f, t_w } => {
                let (x, y, w, f) = (0.5 * b, 0.5 * h, 0.5 * t_w, 0.5 * h - t_f);
                vec![vec![
                    (-x, -y),
                    (x, -y),
                    (x, -f),
                    (w, -f),
                    (w, f),
                    (x, f),
                    (x, y),
                    (-x, y),
                    (-x, f),
                    (-w, f),
                    (-w, -f),
                    (-x, -f),
                    (-x, -y),
                ]]
            }
        }
    }
}

/// How far the rectangle of Fig. 5.8 has yielded.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BendingState {
    /// M ≤ M_K: elastic throughout (Fig. 5.8-I, II).
    Elastic,
    /// M_K < M < M_M: an elastic core |z| < z_e (Fig. 5.8-III).
    ElasticPlastic,
    /// M ≥ M_M: fully plastic, a plastic hinge; the beam collapses (Fig. 5.8-IV).
    PlasticHinge,
}

/// Elastic–plastic bending of a rectangular beam b × h of yield stress σ_Y
/// on the span l, loaded at mid-span (Figs. 5.7–5.9).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlasticBeam {
    pub b: f64,
    pub h: f64,
    pub sigma_y: f64,
    pub l: f64,
    pub section: SectionProperties,
    /// First yield at the surface M_K = σ_Y b h²/6, N·m (5.10).
    pub m_k: f64,
    /// Fully plastic (ultimate) moment M_M = σ_Y b h²/4, N·m (5.12).
    pub m_m: f64,
}

/// The state under the moment M, where it exists (M < M_M).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BendingResponse {
    /// Border of the elastic core z_e (5.11); h/2 while elastic, m.
    pub z_e: f64,
    /// Curvature over the curvature at first yield, κ/κ_K = (h/2)/z_e
    /// (M/M_K while elastic).
    pub curvature_ratio: f64,
    /// Residual stress at the surface after unloading, σ_Y − M/Z ≤ 0 (5.14), Pa.
    pub sigma_res_surface: f64,
    /// Residual stress at the border z_e after unloading, σ_Y − M z_e/J (5.14), Pa.
    pub sigma_res_at_ze: f64,
}

impl PlasticBeam {
    pub fn new(b: f64, h: f64, sigma_y: f64, l: f64) -> Result<Self, BendingError> {
        let section = Section::Rectangle { b, h }.validated()?.properties();
        let sigma_y = positive("sigma_Y", sigma_y)?;
        let l = positive("l", l)?;
        let beam = PlasticBeam {
            b,
            h,
            sigma_y,
            l,
            section,
            m_k: sigma_y * section.z,
            m_m: sigma_y * section.z_pl,
        };
        finite("sigma_Y", beam.m_m)?;
        Ok(beam)
    }

    /// Central force of first yield F_K = 4 M_K/l (5.10), N.
    pub fn f_k(&self) -> f64 {
        4.0 * self.m_k / self.l
    }

    /// Central force that forms the plastic hinge F_M = 4 M_M/l, N.
    pub fn f_m(&self) -> f64 {
        4.0 * self.m_m / self.l
    }

    /// The state under M; a moment within rounding of M_M (as typed from
    /// a printed value) counts as reaching it.
    pub fn state(&self, m: f64) -> BendingState {
        if m <= self.m_k {
            BendingState::Elastic
        } else if m < self.m_m * (1.0 - 1e-9) {
            BendingState::ElasticPlastic
        } else {
            BendingState::PlasticHinge
        }
    }

    /// Border of the elastic core under M_K ≤ M ≤ M_M,
    /// z_e = sqrt(3 (h²/4 − M/(σ_Y b))) (5.11); h/2 below M_K.
    pub fn z_e(&self, m: f64) -> f64 {
        if m <= self.m_k {
            0.5 * self.h
        } else {
            (3.0 * (0.25 * self.h * self.h - m / (self.sigma_y * self.b)))
                .max(0.0)
                .sqrt()
        }
    }

    /// The bending stress σ(z) under M (5.9 while elastic; σ_Y outside the
    /// core z_e, linear inside), Pa; z from the neutral axis, tension z > 0.
    /// At M ≥ M_M it is the fully plastic limit ±σ_Y.
    pub fn stress(&self, m: f64, z: f64) -> f64 {
        if m <= self.m_k {
            return m * z / self.section.j;
        }
        let z_e = self.z_e(m);
        if z.abs() >= z_e {
            self.sigma_y * z.signum()
        } else {
            self.sigma_y * z / z_e
        }
    }

    /// The fictive elastic stress M z/J of (5.14), Pa.
    pub fn fictive_stress(&self, m: f64, z: f64) -> f64 {
        m * z / self.section.j
    }

    /// The state under M; `None` at M ≥ M_M, where no equilibrium exists:
    /// the plastic hinge rotates freely and the beam collapses.
    pub fn respond(&self, m: f64) -> Result<Option<BendingResponse>, ParamError> {
        let m = super::non_negative("M", m)?;
        if self.state(m) == BendingState::PlasticHinge {
            return Ok(None);
        }
        let z_e = self.z_e(m);
        let elastic = m <= self.m_k;
        Ok(Some(BendingResponse {
            z_e,
            curvature_ratio: if elastic {
                m / self.m_k
            } else {
                0.5 * self.h / z_e
            },
            sigma_res_surface: if elastic {
                0.0
            } else {
                self.sigma_y - m / self.section.z
            },
            sigma_res_at_ze: if elastic {
                0.0
            } else {
                self.sigma_y - m * z_e / self.section.j
            },
        }))
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        BORE = "error.bending.bore",
        FLANGES = "error.bending.flanges",
        WEB = "error.bending.web",
    }
}
