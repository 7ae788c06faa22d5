//! Springs in series and in parallel, and a series pair in which one spring
//! has a limited stroke (Sec. 4.2, "Several springs in series",
//! Eqs. 4.24–4.30, corrected per errata A8).
//!
//! Stiffness k in N/m, compliance C = 1/k in m/N, compression x in m,
//! force F in N, energy E in J.

use thiserror::Error;

use super::{non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};

/// Errors of this module.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpringsError {
    Param(#[from] ParamError),
    Empty,
    BadStiffness { index: usize, value: f64 },
    OutOfRange { input: Option<&'static str> },
}

impl Fault for SpringsError {
    fn input(&self) -> Option<&'static str> {
        match self {
            SpringsError::Param(e) => Some(e.input()),
            SpringsError::Empty | SpringsError::BadStiffness { .. } => Some("k_list"),
            SpringsError::OutOfRange { input } => *input,
        }
    }

    fn message(&self) -> Message {
        match self {
            SpringsError::Param(e) => e.message(),
            SpringsError::Empty => Message::key(key::EMPTY),
            SpringsError::BadStiffness { index, value } => {
                message!(key::BAD_STIFFNESS, *index, *value)
            }
            SpringsError::OutOfRange { .. } => Message::key(crate::physics::key::OUT_OF_RANGE),
        }
    }
}

display_as_message!(SpringsError);

/// How springs are connected.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arrangement {
    /// Same force in each, compressions add: compliances add.
    Series,
    /// Same compression, forces add: stiffnesses add.
    Parallel,
}

/// Resultant of several springs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Combined {
    /// Stiffness [N/m].
    pub k: f64,
    /// Compliance 1/k [m/N].
    pub c: f64,
}

/// Resultant stiffness and compliance of springs k_j > 0 [N/m] (input id
/// `k_list`). Series: C = Σ 1/k_j, k = 1/C, Eqs. (4.24)–(4.25); parallel:
/// k = Σ k_j, Eq. (4.30).
pub fn combine(stiffnesses: &[f64], arrangement: Arrangement) -> Result<Combined, SpringsError> {
    if stiffnesses.is_empty() {
        return Err(SpringsError::Empty);
    }
    for (i, &k) in stiffnesses.iter().enumerate() {
        if !(k.is_finite() && k > 0.0) {
            return Err(SpringsError::BadStiffness {
                index: i + 1,
                value: k,
            });
        }
    }
    let (k, c) = match arrangement {
        Arrangement::Series => {
            let c: f64 = stiffnesses.iter().map(|k| 1.0 / k).sum();
            (1.0 / c, c)
        }
        Arrangement::Parallel => {
            let k: f64 = stiffnesses.iter().sum();
            (k, 1.0 / k)
        }
    };
    if [k, c].iter().all(|v| v.is_finite() && *v > 0.0) {
        Ok(Combined { k, c })
    } else {
        Err(SpringsError::OutOfRange {
            input: Some("k_list"),
        })
    }
}

/// Two springs in series, spring 1 bottoming out after its own stroke δ₁.
///
/// Up to the knee both act, with k = k₁k₂/(k₁ + k₂); beyond it only k₂.
/// The knee force is F_δ1 = k₁δ₁, Eq. (4.26), and the total compression
/// there is x_knee = F_δ1·C = δ₁(1 + k₁/k₂). The book's (4.27) prints
/// δ = F_δ1/C, which has units N²/m (errata A8), and it labels the knee δ₁
/// where (4.28)–(4.29) and Fig. 4.8 need this total compression x_knee.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitedSeries {
    /// Stiffness of the limited spring [N/m].
    pub k1: f64,
    /// Stiffness of the other spring [N/m].
    pub k2: f64,
    /// Stroke of spring 1 [m].
    pub delta1: f64,
    /// Series stiffness before the knee [N/m], Eq. (4.25).
    pub k_series: f64,
    /// Force at the knee k₁δ₁ [N], Eq. (4.26).
    pub f_knee: f64,
    /// Total compression at the knee δ₁(1 + k₁/k₂) [m], (4.27) corrected.
    pub x_knee: f64,
    /// Energy stored at the knee ½ F_δ1 x_knee [J], the first term of Eq. (4.29).
    pub e_knee: f64,
}

/// Energy absorbed by a [`LimitedSeries`] and the compression and force it takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Absorbed {
    /// Energy [J].
    pub e: f64,
    /// Total compression [m].
    pub x: f64,
    /// Force at that compression [N].
    pub force: f64,
    /// Whether spring 1 has bottomed out.
    pub beyond_knee: bool,
}

impl LimitedSeries {
    /// Input ids `k1`, `k2`, `delta1`, each > 0.
    pub fn new(k1: f64, k2: f64, delta1: f64) -> Result<Self, SpringsError> {
        let k1 = positive("k1", k1)?;
        let k2 = positive("k2", k2)?;
        let delta1 = positive("delta1", delta1)?;
        let k_series = k1 * (k2 / (k1 + k2));
        let f_knee = k1 * delta1;
        let x_knee = delta1 * (1.0 + k1 / k2);
        let e_knee = 0.5 * f_knee * x_knee;
        let s = LimitedSeries {
            k1,
            k2,
            delta1,
            k_series,
            f_knee,
            x_knee,
            e_knee,
        };
        if [k_series, f_knee, x_knee, e_knee]
            .iter()
            .all(|v| v.is_finite() && *v > 0.0)
        {
            Ok(s)
        } else {
            Err(SpringsError::OutOfRange { input: None })
        }
    }

    /// Force at total compression x ≥ 0 (input id `x`): k x up to the knee,
    /// then F_δ1 + (x − x_knee) k₂, Eq. (4.28).
    pub fn force_at(&self, x: f64) -> Result<f64, SpringsError> {
        let x = non_negative("x", x)?;
        self.checked(if x <= self.x_knee {
            self.k_series * x
        } else {
            self.f_knee + (x - self.x_knee) * self.k2
        })
    }

    /// Energy stored at total compression x ≥ 0 (input id `x`): ½ k x² up to
    /// the knee, then ½ F_δ1 x_knee + ½ (x − x_knee)(F + F_δ1), Eq. (4.29).
    pub fn energy_at(&self, x: f64) -> Result<f64, SpringsError> {
        let x = non_negative("x", x)?;
        self.checked(if x <= self.x_knee {
            0.5 * self.k_series * x * x
        } else {
            let f = self.f_knee + (x - self.x_knee) * self.k2;
            self.e_knee + 0.5 * (x - self.x_knee) * (f + self.f_knee)
        })
    }

    /// The compression that stores energy e ≥ 0 [J] (input id `E`).
    ///
    /// The book says that beyond the knee "no explicit relationship exists"
    /// and suggests tabulating E(x); but both branches are quadratics:
    /// x = √(2E/k) up to E_knee, and beyond it, with d = x − x_knee,
    /// ½ k₂ d² + F_δ1 d = E − E_knee, solved as
    /// d = 2(E − E_knee)/(F_δ1 + √(F_δ1² + 2k₂(E − E_knee))) (no cancellation).
    pub fn compression_for_energy(&self, e: f64) -> Result<Absorbed, SpringsError> {
        let e = non_negative("E", e)?;
        self.absorb(e, Some("E"))
    }

    /// The compression when a body of mass m [kg] hits at v0 [m/s] (input
    /// ids `m`, `v0`) and all of E = ½ m v0² goes into the springs.
    pub fn compression_for_impact(&self, m: f64, v0: f64) -> Result<Absorbed, SpringsError> {
        let m = positive("m", m)?;
        let v0 = non_negative("v0", v0)?;
        self.absorb(0.5 * m * v0 * v0, None)
    }

    fn absorb(&self, e: f64, input: Option<&'static str>) -> Result<Absorbed, SpringsError> {
        let (x, force, beyond_knee) = if e <= self.e_knee {
            let x = (2.0 * e / self.k_series).sqrt();
            (x, self.k_series * x, false)
        } else {
            let de = e - self.e_knee;
            let d = 2.0 * de / (self.f_knee + self.f_knee.hypot((2.0 * self.k2 * de).sqrt()));
            (self.x_knee + d, self.f_knee + self.k2 * d, true)
        };
        if [e, x, force].iter().all(|v| v.is_finite()) {
            Ok(Absorbed {
                e,
                x,
                force,
                beyond_knee,
            })
        } else {
            Err(SpringsError::OutOfRange { input })
        }
    }

    fn checked(&self, v: f64) -> Result<f64, SpringsError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(SpringsError::OutOfRange { input: Some("x") })
        }
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        BAD_STIFFNESS = "error.springs.bad_stiffness",
        EMPTY = "error.springs.empty",
    }
}
