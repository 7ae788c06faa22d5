//! Chapter 3: stress waves. Wave speeds (3.3), (3.10)–(3.12), the bar struck
//! by a rigid mass (Secs. 3.1–3.2, corrected per errata A4 and decision D7),
//! and the hydraulic shock (3.13)–(3.14).
//!
//! Sign convention of the bar: x runs from the struck end (x = 0) to the far
//! end (x = L); stress σ is positive in compression (the book's (3.1), see
//! errata B12), particle velocity v positive towards the far end. By
//! d'Alembert σ(x,t) = f(t − x/c) + g(t + x/c) and ρ c v = f − g.

use super::{finite, non_negative, positive, Fault, ParamError};
use crate::message::{display_as_message, message, Message};
use thiserror::Error;

/// Why a stress-wave calculation cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum WaveError {
    Param(#[from] ParamError),
    WindowTooLong { max: usize },
    NotRepresentable,
}

/// Ok if every value is a finite number (extreme inputs can overflow).
fn representable(values: &[f64]) -> Result<(), WaveError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(WaveError::NotRepresentable)
    }
}

impl Fault for WaveError {
    fn input(&self) -> Option<&'static str> {
        match self {
            WaveError::Param(p) => Some(p.input()),
            WaveError::WindowTooLong { .. } => Some("window"),
            WaveError::NotRepresentable => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            WaveError::Param(p) => p.message(),
            WaveError::WindowTooLong { max } => message!(key::WINDOW, *max),
            WaveError::NotRepresentable => Message::key(crate::physics::key::NOT_REPRESENTABLE),
        }
    }
}

display_as_message!(WaveError);

/// Speed of longitudinal waves in a thin bar, Eq. (3.3): c = √(E/ρ).
pub fn bar_wave_speed(e: f64, rho: f64) -> Result<f64, ParamError> {
    Ok((positive("E", e)? / positive("rho", rho)?).sqrt())
}

/// Ratio of the longitudinal wave speed in an unbounded body to that in a thin
/// bar, from Eqs. (3.10) and (3.3): c₁/c = √((1 − μ)/((1 + μ)(1 − 2μ))).
/// Grows without bound as μ → 0.5 (incompressible).
pub fn c1_over_c(mu: f64) -> Result<f64, ParamError> {
    poisson(mu)?;
    Ok(((1.0 - mu) / ((1.0 + mu) * (1.0 - 2.0 * mu))).sqrt())
}

/// A Poisson ratio of an isotropic material: −1 < μ < 0.5 (negative for
/// auxetic foams and lattices), where bulk and shear moduli are positive.
fn poisson(mu: f64) -> Result<f64, ParamError> {
    finite("mu", mu)?;
    if mu > -1.0 && mu < 0.5 {
        Ok(mu)
    } else {
        Err(ParamError::OutOfRange {
            name: "mu",
            value: mu,
            min: -1.0,
            max: 0.5,
        })
    }
}

/// The wave speeds of Secs. 3.1, 3.3 and 3.4 for one material and a bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveSpeeds {
    /// Thin bar, Eq. (3.3), m/s.
    pub c: f64,
    /// Longitudinal wave in a three-dimensional body, Eq. (3.10), m/s.
    pub c1: f64,
    pub c1_over_c: f64,
    /// Transverse (shear) wave, Eq. (3.11), m/s.
    pub c2: f64,
    /// Modulus of rigidity used for c₂, Pa.
    pub g: f64,
    /// Plastic wave with linear hardening, Eq. (3.12), m/s.
    pub c_pl: f64,
    /// Stress at the first instant of an impact by a massive body, Eq. (3.4), Pa.
    pub sigma0: f64,
    /// L/c, Eq. (3.5), s.
    pub transit_time: f64,
    /// 2L/c, s.
    pub round_trip_time: f64,
}

/// Wave speeds of a material (E, ρ, Poisson ratio μ, modulus of rigidity G —
/// `None` takes E/(2(1 + μ)) —, hardening modulus E_pl), the stress
/// σ₀ = v₀ √(Eρ) of an impact at v₀ (3.4) and the transit times of a bar of
/// length L.
pub fn wave_speeds(
    e: f64,
    rho: f64,
    mu: f64,
    g: Option<f64>,
    e_pl: f64,
    v0: f64,
    l: f64,
) -> Result<WaveSpeeds, WaveError> {
    let c = bar_wave_speed(e, rho)?;
    let ratio = c1_over_c(mu)?;
    let g = match g {
        Some(g) => positive("G", g)?,
        None => e / (2.0 * (1.0 + mu)),
    };
    let e_pl = non_negative("E_pl", e_pl)?;
    let v0 = non_negative("v0", v0)?;
    let l = positive("L", l)?;
    let speeds = WaveSpeeds {
        c,
        c1: ratio * c,
        c1_over_c: ratio,
        c2: (g / rho).sqrt(),
        g,
        c_pl: (e_pl / rho).sqrt(),
        sigma0: v0 * (e * rho).sqrt(),
        transit_time: l / c,
        round_trip_time: 2.0 * l / c,
    };
    let w = &speeds;
    representable(&[
        w.c,
        w.c1,
        w.c2,
        w.c_pl,
        w.sigma0,
        w.transit_time,
        w.round_trip_time,
    ])?;
    Ok(speeds)
}

/// How the far end of the bar (x = L) is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FarEnd {
    /// On a rigid wall: waves come back with the same sign (Fig. 3.1).
    Fixed,
    /// Free: waves come back with the opposite sign (compression as tension).
    Free,
}

impl FarEnd {
    /// Reflection factor r: g(t) = r · f(t − 2L/c).
    fn reflection(self) -> f64 {
        match self {
            FarEnd::Fixed => 1.0,
            FarEnd::Free => -1.0,
        }
    }
}

/// Most round trips 2L/c a window may hold.
pub const MAX_ROUND_TRIPS: usize = 400;
/// Round trips followed beyond the window to find the end of the contact.
const CONTACT_SEARCH: usize = 4000;

/// A polynomial in u ∈ [0, 1] (coefficients of u⁰, u¹, …).
#[derive(Debug, Clone, PartialEq)]
struct Poly(Vec<f64>);

impl Poly {
    fn at(&self, u: f64) -> f64 {
        self.0.iter().rev().fold(0.0, |acc, c| acc * u + c)
    }

    fn add(&self, other: &Poly, factor: f64) -> Poly {
        let n = self.0.len().max(other.0.len());
        Poly(
            (0..n)
                .map(|k| {
                    self.0.get(k).copied().unwrap_or(0.0)
                        + factor * other.0.get(k).copied().unwrap_or(0.0)
                })
                .collect(),
        )
    }

    /// The next interval's P from this one: P′ₙ = r (P′ₙ₋₁ − 2a Pₙ₋₁), Pₙ(0) = start.
    fn next(&self, r: f64, a: f64, start: f64) -> Poly {
        let mut next = vec![start];
        for k in 1..=self.0.len() {
            let derivative = if k < self.0.len() {
                k as f64 * self.0[k]
            } else {
                0.0
            };
            // Coefficient of u^(k−1) in r (P′ − 2a P), integrated to u^k / k.
            next.push(r * (derivative - 2.0 * a * self.0[k - 1]) / k as f64);
        }
        // Terms below the last bits of the sum change no value: dropping them
        // keeps the degree small for heavy strikers (tiny αT) over long contacts.
        let scale: f64 = next.iter().map(|c| c.abs()).sum();
        while scale.is_finite()
            && next.len() > 1
            && next.last().is_some_and(|c| c.abs() <= 1e-18 * scale)
        {
            next.pop();
        }
        Poly(next)
    }
}

/// Where the contact between striker and bar ends.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Separation {
    /// Index n of the interval [nT, (n+1)T) it falls in.
    interval: usize,
    /// Position in that interval, u = (t − nT)/T ∈ [0, 1).
    u: f64,
}

/// A bar struck at one end by a rigid mass M (or a massive body) at v₀: the
/// exact piecewise closed-form solution by d'Alembert (Secs. 3.1–3.2,
/// Eqs. (3.4), (3.6)–(3.9) with errata A4, decision D7).
///
/// While the striker touches the bar, V(t) = v(0,t) and M dV/dt = −S σ(0,t).
/// On each interval [nT, (n+1)T), T = 2L/c, this is the linear ODE
/// f′ + α f = r (f′(t − T) − α f(t − T)) for the outgoing wave f, with
/// α = Sρc/M and r = ±1 from the far end; its solution is
/// f(nT + uT) = e^(−αTu) Pₙ(u) with a polynomial Pₙ of degree n. Before the
/// first reflection this is σ = σ₀ e^(−αt), the corrected (3.9). Contact ends
/// when σ(0,t) would become tensile; the struck end is free afterwards (the
/// striker is assumed not to hit again).
#[derive(Debug, Clone, PartialEq)]
pub struct BarImpact {
    /// Wave speed, Eq. (3.3), m/s.
    pub c: f64,
    /// Impedance per area ρc, Pa·s/m.
    pub impedance: f64,
    /// Stress at the first instant ρ c v₀, Eq. (3.4), Pa.
    pub sigma0: f64,
    /// Round-trip time 2L/c, s.
    pub t_round: f64,
    /// Decay rate Sρc/M of the corrected (3.9), 1/s (0 for M = ∞).
    pub alpha: f64,
    /// Bar mass over striker mass ρSL/M (0 for M = ∞).
    pub mass_ratio: f64,
    /// When the contact ends (first zero of σ(0,t)), s; `None` if it lasts
    /// beyond the search (always for M = ∞ on a fixed end).
    pub t_contact: Option<f64>,
    /// Striker velocity when it leaves the bar, m/s.
    pub v_mass_end: Option<f64>,
    /// Largest compressive stress at the struck end (right-hand limit) and
    /// when it occurs, (Pa, s); `None` when the contact does not end.
    pub peak: Option<(f64, f64)>,
    /// Fixed far end: the largest stress in the bar, at the wall, where the
    /// wave arrives doubled, σ(L, t) = 2 f(t − L/c), Pa; `None` for a free
    /// far end or where the contact does not end.
    pub wall_peak: Option<f64>,
    /// Static-spring estimate v₀ √(E M/(S L)), Pa (`None` for M = ∞).
    pub sigma_quasistatic: Option<f64>,
    /// Static-spring contact time π √(M L/(E S)), s (`None` for M = ∞).
    pub t_quasistatic: Option<f64>,
    /// The time window the solution is tabulated for, s.
    pub window: f64,
    pub end: FarEnd,
    pub length: f64,
    pub area: f64,
    pub modulus: f64,
    pub v0: f64,
    /// Striker mass, kg (`None` = massive).
    pub mass: Option<f64>,
    /// αT.
    a: f64,
    r: f64,
    intervals: usize,
    /// Pₙ for the intervals of the window (while in contact).
    polys: Vec<Poly>,
    separation: Option<Separation>,
}

/// Solves the struck bar: modulus E (Pa), density ρ (kg/m³), cross-section
/// S (m²), length L (m), striker mass M (kg; `None` = massive), impact
/// velocity v₀ (m/s), far end, over the time window [0, window] (s).
#[allow(clippy::too_many_arguments)]
pub fn bar_impact(
    e: f64,
    rho: f64,
    area: f64,
    length: f64,
    mass: Option<f64>,
    v0: f64,
    end: FarEnd,
    window: f64,
) -> Result<BarImpact, WaveError> {
    let c = bar_wave_speed(e, rho)?;
    let area = positive("S", area)?;
    let length = positive("L", length)?;
    let mass = mass.map(|m| positive("M", m)).transpose()?;
    let v0 = positive("v0", v0)?;
    let window = positive("window", window)?;
    let impedance = rho * c;
    let sigma0 = impedance * v0;
    let t_round = 2.0 * length / c;
    representable(&[c, sigma0, t_round, window / t_round])?;
    let intervals = (window / t_round).ceil() as usize;
    if intervals > MAX_ROUND_TRIPS {
        return Err(WaveError::WindowTooLong {
            max: MAX_ROUND_TRIPS,
        });
    }
    let (alpha, mass_ratio) = match mass {
        Some(m) => (area * impedance / m, rho * area * length / m),
        None => (0.0, 0.0),
    };
    let a = alpha * t_round;
    representable(&[alpha, mass_ratio, a, area * sigma0])?;
    let r = end.reflection();

    // March interval by interval while in contact: Qₙ = Pₙ + r Pₙ₋₁ is the
    // struck-end stress and Wₙ = Pₙ − r Pₙ₋₁ is ρc·V, both over e^(−a u).
    let mut polys = vec![Poly(vec![sigma0])];
    let mut previous = Poly(vec![0.0]);
    let mut current = Poly(vec![sigma0]);
    let mut separation = None;
    let mut peak = (sigma0, 0.0);
    // The largest outgoing wave f (and, as `refine_peak` keeps it, when it
    // leaves the struck end: only the value is used).
    let mut wave_peak = (sigma0, 0.0);
    let mut v_end = None;
    let last = if mass.is_none() && end == FarEnd::Fixed {
        intervals
    } else {
        intervals.max(CONTACT_SEARCH)
    };
    for n in 0..=last {
        let stress = current.add(&previous, r);
        let velocity = current.add(&previous, -r);
        let local = |u: f64| (-a * u).exp() * stress.at(u);
        let wave = |u: f64| (-a * u).exp() * current.at(u);
        if current.at(0.0) > wave_peak.0 {
            wave_peak = (current.at(0.0), n as f64 * t_round);
        }
        let start = stress.at(0.0);
        if start <= 0.0 {
            separation = Some(Separation {
                interval: n,
                u: 0.0,
            });
            v_end = Some(velocity.at(0.0) / impedance);
            break;
        }
        if start > peak.0 {
            peak = (start, n as f64 * t_round);
        }
        if let Some(u) = first_root(&stress) {
            separation = Some(Separation { interval: n, u });
            v_end = Some((-a * u).exp() * velocity.at(u) / impedance);
            refine_peak(&local, u, n, t_round, &mut peak);
            refine_peak(&wave, u, n, t_round, &mut wave_peak);
            break;
        }
        refine_peak(&local, 1.0, n, t_round, &mut peak);
        refine_peak(&wave, 1.0, n, t_round, &mut wave_peak);
        // Striker velocity is continuous at the next arrival: Pₙ₊₁(0) = ρc V + r Pₙ(0).
        let z_velocity = (-a).exp() * velocity.at(1.0);
        let next = current.next(r, a, z_velocity + r * current.at(0.0));
        previous = std::mem::replace(&mut current, next);
        if n < intervals {
            polys.push(current.clone());
        }
    }
    representable(&[peak.0, v_end.unwrap_or(0.0)])?;
    if polys
        .iter()
        .flat_map(|p| p.0.iter())
        .any(|c| !c.is_finite())
    {
        return Err(WaveError::NotRepresentable);
    }
    let t_contact = separation.map(|s| (s.interval as f64 + s.u) * t_round);
    let (sigma_quasistatic, t_quasistatic) = match mass {
        Some(m) => (
            Some(v0 * (e * m / (area * length)).sqrt()),
            Some(std::f64::consts::PI * (m * length / (e * area)).sqrt()),
        ),
        None => (None, None),
    };
    representable(&[
        sigma_quasistatic.unwrap_or(0.0),
        t_quasistatic.unwrap_or(0.0),
    ])?;
    Ok(BarImpact {
        c,
        impedance,
        sigma0,
        t_round,
        alpha,
        mass_ratio,
        t_contact,
        v_mass_end: v_end,
        peak: separation.map(|_| peak),
        wall_peak: separation
            .filter(|_| end == FarEnd::Fixed)
            .map(|_| 2.0 * wave_peak.0),
        sigma_quasistatic,
        t_quasistatic,
        window,
        end,
        length,
        area,
        modulus: e,
        v0,
        mass,
        a,
        r,
        intervals,
        polys,
        separation,
    })
}

/// The first sign change of p on (0, 1), found on a grid and refined by bisection.
fn first_root(p: &Poly) -> Option<f64> {
    let steps = 64;
    let mut lo = 0.0;
    let mut f_lo = p.at(0.0);
    for i in 1..=steps {
        let hi = i as f64 / steps as f64;
        let f_hi = p.at(hi);
        if f_hi <= 0.0 && f_lo > 0.0 {
            let (mut a, mut b) = (lo, hi);
            for _ in 0..80 {
                let mid = 0.5 * (a + b);
                if p.at(mid) > 0.0 {
                    a = mid;
                } else {
                    b = mid;
                }
            }
            // A root at the very end of the interval belongs to the next one.
            return (b < 1.0).then_some(b);
        }
        lo = hi;
        f_lo = f_hi;
    }
    None
}

/// Raises `peak` to an interior maximum of `local` on (0, until) of interval
/// n, if the stress rises inside the interval (it falls for most strikers).
fn refine_peak(
    local: &dyn Fn(f64) -> f64,
    until: f64,
    n: usize,
    t_round: f64,
    peak: &mut (f64, f64),
) {
    let steps = 24;
    let (best_i, best) = (1..steps)
        .map(|i| (i, local(until * i as f64 / steps as f64)))
        .fold(
            (0, f64::NEG_INFINITY),
            |acc, x| if x.1 > acc.1 { x } else { acc },
        );
    if best <= peak.0 {
        return;
    }
    // Golden-section search between the neighbours of the best sample.
    let (mut lo, mut hi) = (
        until * (best_i - 1) as f64 / steps as f64,
        until * (best_i + 1) as f64 / steps as f64,
    );
    let golden = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..60 {
        let m1 = hi - golden * (hi - lo);
        let m2 = lo + golden * (hi - lo);
        if local(m1) < local(m2) {
            lo = m1;
        } else {
            hi = m2;
        }
    }
    let u = 0.5 * (lo + hi);
    *peak = (local(u).max(best), (n as f64 + u) * t_round);
}

impl BarImpact {
    /// Whether the striker still touches the bar at local position u of interval n.
    fn in_contact(&self, n: usize, u: f64) -> bool {
        self.separation
            .is_none_or(|s| n < s.interval || (n == s.interval && u < s.u))
    }

    /// The outgoing wave f(s) (Pa), from its closed form while in contact and
    /// by reflection at the free struck end, f(s) = −r f(s − T), after it.
    /// Within the window only.
    pub fn outgoing(&self, s: f64) -> f64 {
        if s < 0.0 {
            return 0.0;
        }
        let (n, u) = self.split(s);
        if self.in_contact(n, u) {
            return self
                .polys
                .get(n)
                .map_or(0.0, |p| (-self.a * u).exp() * p.at(u));
        }
        let t_c = self.t_contact.unwrap_or(f64::INFINITY);
        let steps = ((s - t_c) / self.t_round).floor() + 1.0;
        let earlier = s - steps * self.t_round;
        let sign = if (-self.r) < 0.0 && steps as u64 % 2 == 1 {
            -1.0
        } else {
            1.0
        };
        if earlier < 0.0 {
            return 0.0;
        }
        let (n, u) = self.split(earlier);
        sign * self
            .polys
            .get(n)
            .map_or(0.0, |p| (-self.a * u).exp() * p.at(u))
    }

    fn split(&self, s: f64) -> (usize, f64) {
        let q = s / self.t_round;
        let n = q.floor();
        (n as usize, q - n)
    }

    /// Stress σ(x,t) (Pa, compression positive) at distance x from the struck end.
    pub fn stress(&self, x: f64, t: f64) -> f64 {
        let tau = x / self.c;
        self.outgoing(t - tau) + self.r * self.outgoing(t + tau - self.t_round)
    }

    /// Particle velocity v(x,t), m/s, positive towards the far end.
    pub fn velocity(&self, x: f64, t: f64) -> f64 {
        let tau = x / self.c;
        (self.outgoing(t - tau) - self.r * self.outgoing(t + tau - self.t_round)) / self.impedance
    }

    /// Stress at the struck end σ(0,t) (right-hand limit), Pa; 0 after separation.
    pub fn struck_end_stress(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let (n, u) = self.split(t);
        self.local_stress(n, u)
    }

    /// σ(0, (n + u)T) by the closed form of interval n (u = 1 gives the
    /// left-hand limit at the next arrival).
    pub fn local_stress(&self, n: usize, u: f64) -> f64 {
        if !self.in_contact(n, u) {
            return 0.0;
        }
        let Some(p) = self.polys.get(n) else {
            return 0.0;
        };
        let q = match n.checked_sub(1).and_then(|k| self.polys.get(k)) {
            Some(prev) => p.add(prev, self.r),
            None => p.clone(),
        };
        (-self.a * u).exp() * q.at(u)
    }

    /// Striker velocity at time t, m/s (constant after separation).
    pub fn striker_velocity(&self, t: f64) -> f64 {
        let (n, u) = self.split(t.max(0.0));
        if !self.in_contact(n, u) {
            return self.v_mass_end.unwrap_or(self.v0);
        }
        if self.mass.is_none() {
            return self.v0;
        }
        let Some(p) = self.polys.get(n) else {
            return self.v0;
        };
        let w = match n.checked_sub(1).and_then(|k| self.polys.get(k)) {
            Some(prev) => p.add(prev, -self.r),
            None => p.clone(),
        };
        (-self.a * u).exp() * w.at(u) / self.impedance
    }

    /// Number of round trips 2L/c the window covers (rounded up).
    pub fn intervals(&self) -> usize {
        self.intervals
    }

    /// Largest |σ| anywhere in the bar over the window is at most this (Pa):
    /// twice the largest |f|, as σ = f + g with |g| ≤ max |f|.
    pub fn stress_bound(&self) -> f64 {
        let a = self.a;
        let max_f = self
            .polys
            .iter()
            .flat_map(|p| {
                (0..=16).map(move |i| {
                    let u = f64::from(i) / 16.0;
                    ((-a * u).exp() * p.at(u)).abs()
                })
            })
            .fold(self.sigma0, f64::max);
        2.0 * max_f
    }

    /// Whether the book's criterion (end of Sec. 3.5, with Sec. 3.1: an impact
    /// longer than five round trips 2L/c) allows the quasistatic solution.
    /// `None` for M = ∞ (no quasistatic contact time).
    pub fn quasistatic_acceptable(&self) -> Option<bool> {
        self.t_quasistatic.map(|t| t >= 5.0 * self.t_round)
    }

    /// Free far end only: the largest tension anywhere in the bar,
    /// σ₀ (1 − e^(−αT)). The pulse leaving the struck end is σ₀ e^(−αs) for
    /// 0 ≤ s < T; its head comes back as tension −σ₀ and meets its own decayed
    /// tail, so at distance d from the free end the net tension is
    /// σ₀ (1 − e^(−2αd/c)); after the separation at T the same pulse runs to
    /// and fro. A rectangular pulse (M = ∞) gives no tension at all.
    pub fn tension_max(&self) -> Option<f64> {
        (self.end == FarEnd::Free).then(|| self.sigma0 * -(-self.a).exp_m1())
    }

    /// Free far end: where a bar of tensile strength R_t first breaks, as its
    /// distance d from the free end, d = (c/(2α)) ln(σ₀/(σ₀ − R_t)) (m), and
    /// the time (L + d)/c (s). `None` if the tension stays below R_t.
    pub fn spall(&self, r_t: f64) -> Result<Option<(f64, f64)>, ParamError> {
        let r_t = positive("R_t", r_t)?;
        Ok(self
            .tension_max()
            .filter(|&tension| tension > r_t && self.alpha > 0.0)
            .map(|_| {
                let d = self.c / (2.0 * self.alpha) * (self.sigma0 / (self.sigma0 - r_t)).ln();
                (d, (self.length + d) / self.c)
            }))
    }
}

/// The hydraulic shock of Sec. 3.5 at a valve closed in time t_close at the
/// end of a pipe of length L fed by a reservoir of constant pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HydraulicShock {
    /// Speed of sound in the liquid, Eq. (3.13), m/s.
    pub c_h: f64,
    /// Pressure rise of a sudden stop, Eq. (3.14) (Joukowsky), Pa.
    pub p_h: f64,
    /// Time for a wave to run to the reservoir and back, 2L/c_h, s.
    pub t_reflect: f64,
    /// Closure within 2L/c_h: the full p_h develops.
    pub sudden: bool,
    /// Largest pressure rise at the valve, p_h · min(1, 2L/(c_h t_close)), Pa.
    pub p_max: f64,
    /// Initial velocity of the liquid, m/s.
    pub v0: f64,
    pub t_close: f64,
    impedance: f64,
}

/// Hydraulic shock of liquid of bulk modulus K (Pa) and density ρ (kg/m³)
/// stopped from v₀ (m/s) in a pipe of length L (m) by a valve closing in
/// t_close (s; 0 = instantly), Eqs. (3.13)–(3.14).
pub fn hydraulic_shock(
    k: f64,
    rho: f64,
    v0: f64,
    l: f64,
    t_close: f64,
) -> Result<HydraulicShock, WaveError> {
    let k = positive("K", k)?;
    let rho = positive("rho", rho)?;
    let v0 = non_negative("v0", v0)?;
    let l = positive("L_pipe", l)?;
    let t_close = non_negative("t_close", t_close)?;
    let c_h = (k / rho).sqrt();
    let impedance = rho * c_h;
    let p_h = v0 * (rho * k).sqrt();
    let t_reflect = 2.0 * l / c_h;
    let sudden = t_close <= t_reflect;
    let p_max = if sudden {
        p_h
    } else {
        p_h * t_reflect / t_close
    };
    representable(&[c_h, impedance, p_h, t_reflect, p_max, t_close / t_reflect])?;
    Ok(HydraulicShock {
        c_h,
        p_h,
        t_reflect,
        sudden,
        p_max,
        v0,
        t_close,
        impedance,
    })
}

impl HydraulicShock {
    /// Velocity lost at the valve by time t: linear closure, v₀ t/t_close.
    fn stopped(&self, t: f64) -> f64 {
        if t < 0.0 {
            0.0
        } else if t >= self.t_close {
            self.v0
        } else {
            self.v0 * t / self.t_close
        }
    }

    /// Pressure rise at the valve at time t (Pa), frictionless linear waves:
    /// each loss of velocity Δv sends ρ c_h Δv up the pipe, and the reservoir
    /// returns it with the opposite sign after 2L/c_h, so
    /// p(t) = ρ c_h [Δv(t) + 2 Σₖ (−1)ᵏ Δv(t − k·2L/c_h)].
    /// The terms of the closed valve (Δv = v₀) are summed at once, so the cost
    /// grows with t_close/(2L/c_h), not with t.
    pub fn valve_pressure(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let k_last = (t / self.t_reflect).floor();
        // Terms k = 1 … k_full see the valve already shut: Σ (−1)ᵏ v₀ = −v₀ or 0.
        let k_full = if t >= self.t_close {
            ((t - self.t_close) / self.t_reflect).floor().min(k_last)
        } else {
            0.0
        };
        let mut sum = self.stopped(t)
            - if k_full % 2.0 == 1.0 {
                2.0 * self.v0
            } else {
                0.0
            };
        let mut k = k_full + 1.0;
        while k <= k_last {
            let sign = if k % 2.0 == 1.0 { -1.0 } else { 1.0 };
            sum += 2.0 * sign * self.stopped(t - k * self.t_reflect);
            k += 1.0;
        }
        self.impedance * sum
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        WINDOW = "error.waves.window",
    }
}
