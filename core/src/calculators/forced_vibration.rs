//! Secs. 7.3–7.4: forced vibration of a damped oscillator, the resonance,
//! phase and transmissibility curves, and the motion from rest.

use std::f64::consts::{PI, SQRT_2};

use crate::message::{message, Key, Label};
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::vibration::{
    eta_peak, phase_lag, xi, xi_max, xi_r, Forced, ForcedMotion, Oscillator,
};
use crate::plot::{on_grid, Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity};

/// The damping ratios of the book's Figs. 7.5, 7.6 and 7.8.
pub(crate) const FAMILY: [f64; 7] = [0.0, 0.1, 0.2, 0.3, 0.5, 0.707, 1.0];

/// Points per family curve.
const CURVE_POINTS: usize = 1000;

pub static CALCULATOR: Calculator = Calculator {
    id: "forced-vibration",
    chapter: 7,
    section: "7.3–7.4",
    formulas: r#"
(7.12)       m*x'' + b*x' + k*x = F0*sin(Omega*t) ! implicit
(7.20, 7.11) eta = Omega//omega; zeta = N//omega = b/(2*sqrt(k*m))
(7.24)       [b > 0] xi = r/r_st = 1/sqrt((1 - eta^2)^2 + (2*zeta*eta)^2); r_st = F0//k
(7.25*)      [b > 0] x = r*sin(Omega*t - phi) ! plot; phi = atan2(2*zeta*eta, 1 - eta^2)
(7.30–7.31)  eta_peak = sqrt(1 - 2*zeta^2) when zeta < 0.7071067811865476
             ; xi_max = 1/(2*zeta*sqrt(1 - zeta^2))
             when zeta > 0 and zeta < 0.7071067811865476 "(δ < 1/√2)"
(7.37–7.39)  [b > 0] xi_R = R0/F0 = sqrt(1 + (2*eta*zeta)^2)/sqrt((1 - eta^2)^2 + (2*eta*zeta)^2)
(7.28–7.29)  "δ = 0, Ω = ω:" x_p = -a_p/(2*omega)*t*cos(omega*t) ! plot; a_p[m/s²] = F0//m
(7.15, 7.21) [b > 0] x = x_h + x_p = C*exp(-N*t)*sin(omega_d*t + phi0) + r*sin(Omega*t - phi) ! plot
             ; x_h0[mm] = x0 + r*sin(phi); v_h0[m/s] = v0 - r*Omega*cos(phi)
             ; C = sqrt(x_h0^2 + ((v_h0 + N*x_h0)/omega_d)^2); phi0 = atan2(omega_d*x_h0, v_h0 + N*x_h0)
(7.60)       [b > 0] dissipated_per_cycle = pi*F0*r*sin(phi)
"#,
    inputs: &[
        Input::number("m", "m", Quantity::Mass, "100", "kg").positive(),
        Input::number("k", "k", Quantity::Stiffness, "100", "kN/m").positive(),
        Input::number("b", "b", Quantity::Damping, "632.5", "N·s/m").non_negative(),
        Input::number("F0", "F₀", Quantity::Force, "1", "kN").positive(),
        Input::number("Omega", "Ω", Quantity::AngularFrequency, "30", "rad/s").positive(),
        Input::number("x0", "x₀", Quantity::Length, "0", "mm"),
        Input::number("v0", "v₀", Quantity::Velocity, "0", "m/s"),
        Input::choice("axes", &["lin", "log"], "lin"),
    ],
    outputs: &[
        Output::number("omega", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::number("f_n", "f", Quantity::Frequency, "Hz"),
        Output::number("N", "N", Quantity::Rate, "1/s"),
        Output::number("zeta", "δ", Quantity::Dimensionless, ""),
        Output::number("eta", "η", Quantity::Dimensionless, ""),
        Output::number("r_st", "r_st", Quantity::Length, "mm"),
        Output::number("xi", "ξ", Quantity::Dimensionless, ""),
        Output::number("r", "r", Quantity::Length, "mm"),
        Output::number("phi", "φ", Quantity::Angle, "rad"),
        Output::number("phi_deg", "φ [°]", Quantity::Dimensionless, ""),
        Output::number("xi_R", "ξ_R", Quantity::Dimensionless, ""),
        Output::number("R0", "R₀", Quantity::Force, "N"),
        Output::number("phi_R", "φ_R", Quantity::Angle, "deg"),
        Output::number("omega_d", "ω₁", Quantity::AngularFrequency, "rad/s"),
        Output::number("eta_peak", "η_p", Quantity::Dimensionless, ""),
        Output::number("xi_max", "ξ_max", Quantity::Dimensionless, ""),
        Output::number("dissipated_per_cycle", "W", Quantity::Energy, "J"),
        Output::number("C", "C", Quantity::Length, "mm"),
        Output::number("phi0", "φ₀", Quantity::Angle, "deg"),
    ],
    plots: &["resonance", "phase", "transmissibility", "response"],
    presets: &[
        Preset {
            id: "resonance-undamped",
            values: "m=100&k=100 kN/m&b=0&F0=1 kN&Omega=31.6227766 rad/s",
        },
        Preset {
            id: "resonance-damped",
            values: "m=100&k=100 kN/m&b=632.5&F0=1 kN&Omega=31.6227766 rad/s",
        },
        Preset {
            id: "isolation",
            values: "m=100&k=100 kN/m&b=632.5&F0=1 kN&Omega=94.87 rad/s",
        },
        Preset {
            id: "heavy-damping",
            values: "m=100&k=100 kN/m&b=4473&F0=1 kN&Omega=30 rad/s",
        },
    ],
    compute,
};

/// The tuning grid of the family curves: linear 0…η_max, or logarithmic.
pub(crate) fn eta_grid(log: bool, eta_now: f64) -> Vec<f64> {
    let n = CURVE_POINTS - 1;
    if log {
        let (lo, hi) = (
            (0.1f64).min(eta_now / 2.0).ln(),
            (10.0f64).max(eta_now * 2.0).ln(),
        );
        // A geometric progression: one multiplication per point instead of
        // a call of exp (its rounding, 10⁻¹³ at the end, is far below a pixel).
        let ratio = ((hi - lo) / n as f64).exp();
        std::iter::successors(Some(lo.exp()), |eta| Some(eta * ratio))
            .take(n + 1)
            .collect()
    } else {
        let hi = (3.0f64).max(eta_now * 1.25);
        (0..=n).map(|i| hi * i as f64 / n as f64).collect()
    }
}

/// Curves that run to infinity at resonance, split where |value| exceeds
/// `cap` so that no line runs across the gap; the first part carries the label.
pub(crate) fn clipped_series(
    label: Label,
    grid: &[f64],
    f: impl Fn(f64) -> f64,
    cap: f64,
    color: usize,
    strong: bool,
) -> Vec<Series> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for &x in grid {
        let y = f(x);
        if y.is_finite() && y.abs() <= cap {
            if let Some(run) = runs.last_mut() {
                run.push((x, y));
            }
        } else if runs.last().is_some_and(|r| !r.is_empty()) {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| !r.is_empty());
    runs.into_iter()
        .enumerate()
        .map(|(n, points)| {
            let s = Series::new(
                if n == 0 {
                    label.clone()
                } else {
                    Label::default()
                },
                points,
                color,
            );
            if strong {
                s.strong()
            } else {
                s.faint()
            }
        })
        .collect()
}

/// The family of curves `f(η, δ)` for the book's δ and the current one,
/// the current drawn strong (and added if it is not a member).
pub(crate) fn family(
    grid: &[f64],
    zeta_now: f64,
    cap: f64,
    f: impl Fn(f64, f64) -> f64,
) -> Vec<Series> {
    let is_member = FAMILY.iter().any(|z| (z - zeta_now).abs() < 5e-4);
    let mut series = Vec::new();
    for (n, &z) in FAMILY.iter().enumerate() {
        let strong = is_member && (z - zeta_now).abs() < 5e-4;
        let label = Label::Text(message!(
            crate::plot::key::LEGEND_EQUALS,
            "δ",
            if strong { zeta_now } else { z }
        ));
        series.extend(clipped_series(
            label,
            grid,
            |e| f(e, if strong { zeta_now } else { z }),
            cap,
            n,
            strong,
        ));
    }
    if !is_member {
        let label = Label::Text(message!(crate::plot::key::LEGEND_EQUALS, "δ", zeta_now));
        series.extend(clipped_series(
            label,
            grid,
            |e| f(e, zeta_now),
            cap,
            FAMILY.len(),
            true,
        ));
    }
    series
}

/// Top of the amplitude plots: the family's scale, raised to show the
/// current curve's peak and the operating point.
pub(crate) fn amplitude_cap(zeta: f64, value_now: f64) -> f64 {
    let mut cap = 6.0f64;
    if let Some(peak) = xi_max(zeta) {
        cap = cap.max(1.15 * peak);
    }
    if value_now.is_finite() {
        cap = cap.max(1.15 * value_now);
    }
    cap.min(1e4)
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let osc = Oscillator::new(values.num("m")?, values.num("k")?, values.num("b")?)?;
    let forced = Forced::new(osc, values.num("F0")?, values.num("Omega")?)?;
    let log = values.choice("axes")? == "log";
    let (w, zeta, eta) = (osc.omega(), osc.zeta(), forced.eta());

    let mut out = Computed::default();
    out.num("omega", w)
        .num("f_n", w / (2.0 * PI))
        .num("N", osc.n())
        .num("zeta", zeta)
        .num("eta", eta)
        .num("r_st", forced.r_st());
    let phi = forced.phi();
    if forced.unbounded() {
        out.note(
            key::NOTE_UNBOUNDED,
            vec![measure(
                forced.resonant_growth(1.0),
                Quantity::Velocity,
                "mm/s",
            )],
        );
    } else {
        out.num("xi", forced.xi())
            .num("r", forced.r())
            .num("phi", phi)
            .num("phi_deg", phi.to_degrees())
            .num("xi_R", forced.xi_r())
            .num("R0", forced.r0())
            .num("phi_R", forced.phi_r());
    }
    if let Some(w1) = osc.omega_d() {
        out.num("omega_d", w1);
    }
    match eta_peak(zeta) {
        Some(p) => {
            out.num("eta_peak", p);
            if let Some(x) = xi_max(zeta) {
                out.num("xi_max", x);
            }
        }
        None => {
            out.note(key::NOTE_NO_PEAK, vec![]);
        }
    }
    if !forced.unbounded() {
        out.num("dissipated_per_cycle", forced.dissipated_per_cycle());
    }
    let (x0, v0) = (values.num("x0")?, values.num("v0")?);
    let motion = forced.from_start(x0, v0);
    if let (Some(c), Some(phi0)) = (motion.transient.amplitude(), motion.transient.phase()) {
        out.num("C", c).num("phi0", phi0);
    }
    if zeta > 0.0 && eta > 1.0 {
        let printed = (2.0 * zeta * eta / (1.0 - eta * eta)).atan();
        out.note(
            key::NOTE_BOOK_PHASE,
            vec![
                measure(printed, Quantity::Angle, "deg"),
                measure(phi, Quantity::Angle, "deg"),
            ],
        );
    }

    if !values.wants_plots() {
        return finite_results(out);
    }
    let grid = eta_grid(log, eta);
    let unbounded = forced.unbounded();
    let operating = |y: f64, label: Key| -> Vec<Marker> {
        (y.is_finite() && !unbounded)
            .then(|| Marker {
                x: eta,
                y,
                label: Label::key(label),
            })
            .into_iter()
            .collect()
    };
    let xi_now = xi(eta, zeta);
    out.plots.push(Plot {
        series: family(&grid, zeta, amplitude_cap(zeta, xi_now), xi),
        markers: operating(xi_now, crate::plot::key::LEGEND_CURRENT),
        x_log: log,
        y_log: log,
        ..Plot::new(
            "resonance",
            Axis::new("η", Quantity::Dimensionless),
            Axis::new("ξ", Quantity::Dimensionless),
        )
    });
    out.plots.push(Plot {
        series: family(&grid, zeta, f64::INFINITY, phase_lag),
        markers: operating(phi, crate::plot::key::LEGEND_CURRENT),
        x_log: log,
        ..Plot::new(
            "phase",
            Axis::new("η", Quantity::Dimensionless),
            Axis::new("φ", Quantity::Angle),
        )
    });
    let xr_now = xi_r(eta, zeta);
    let mut markers = operating(xr_now, crate::plot::key::LEGEND_CURRENT);
    markers.push(Marker {
        x: SQRT_2,
        y: 1.0,
        label: "η = √2".into(),
    });
    out.plots.push(Plot {
        series: family(&grid, zeta, amplitude_cap(zeta, xr_now), xi_r),
        markers,
        x_log: log,
        y_log: log,
        ..Plot::new(
            "transmissibility",
            Axis::new("η", Quantity::Dimensionless),
            Axis::new("ξ_R", Quantity::Dimensionless),
        )
    });
    out.plots.push(response_plot(&forced, &motion));
    finite_results(out)
}

/// Points of the time response, at least; and at least this many per period
/// of the force, up to a limit, so that a fast force is not aliased.
const RESPONSE_POINTS: usize = 1500;
const POINTS_PER_FORCE_PERIOD: f64 = 12.0;
const MAX_RESPONSE_POINTS: usize = 6_000;

/// x(t) from x0, v0 with the steady state, or the linear growth at undamped
/// resonance (Figs. 7.4, 7.7; (7.21)).
fn response_plot(forced: &Forced, motion: &ForcedMotion) -> Plot {
    let osc = forced.osc;
    let slow = osc.omega().min(forced.big_omega);
    let period = 2.0 * PI / slow;
    let n = osc.decay_rate();
    let t_end = if n > 0.0 {
        (5.0 / n).clamp(8.0 * period, 40.0 * period)
    } else {
        20.0 * period
    };
    let force_periods = t_end * forced.big_omega / (2.0 * PI);
    let points = ((POINTS_PER_FORCE_PERIOD * force_periods) as usize)
        .clamp(RESPONSE_POINTS, MAX_RESPONSE_POINTS);
    let steady = motion.steady.x_on_grid(t_end, points);
    let x: Vec<f64> = motion
        .transient
        .x_on_grid(t_end, points)
        .iter()
        .zip(&steady)
        .map(|(transient, steady)| transient + steady)
        .collect();
    let (x, steady) = (on_grid(0.0, t_end, &x), on_grid(0.0, t_end, &steady));
    let mut series = vec![Series::new("x(t)", x, 0).strong()];
    if forced.unbounded() {
        let growth = forced.resonant_growth(1.0);
        let envelope = |sign: f64| [(0.0, 0.0), (t_end, sign * growth * t_end)].to_vec();
        series.push(Series::new(Label::key(key::LEGEND_GROWTH), envelope(1.0), 1).dashed());
        series.push(Series::new("", envelope(-1.0), 1).dashed());
    } else {
        series.push(
            Series::new(Label::key(key::LEGEND_STEADY), steady, 1)
                .dashed()
                .faint(),
        );
    }
    Plot {
        series,
        ..Plot::new(
            "response",
            Axis::new("t", Quantity::Time),
            Axis::new("x", Quantity::Length),
        )
    }
}

/// The results if every number in them is finite; otherwise the inputs are
/// too extreme for floating point and the page says so instead of showing
/// NaN. Non-finite plot points are dropped (a clipped curve may lose them).
pub(crate) fn finite_results(mut out: Computed) -> Result<Computed, CalcError> {
    let finite = out.values.iter().all(|(_, v)| match v {
        crate::model::OutValue::Number(x) => x.is_finite(),
        crate::model::OutValue::List(xs) => xs.iter().all(|x| x.is_finite()),
        _ => true,
    });
    for plot in &mut out.plots {
        for s in &mut plot.series {
            s.points.retain(|(x, y)| x.is_finite() && y.is_finite());
        }
        plot.series.retain(|s| !s.points.is_empty());
        plot.markers.retain(|m| m.x.is_finite() && m.y.is_finite());
        for f in &mut plot.fills {
            f.points.retain(|(x, y)| x.is_finite() && y.is_finite());
        }
    }
    let drawable = out
        .plots
        .iter()
        .all(|p| p.series.iter().any(|s| s.points.len() > 1));
    if finite && drawable {
        Ok(out)
    } else {
        Err(crate::physics::vibration::VibrationError::OutOfRange.into())
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_GROWTH = "forced-vibration.legend.growth",
        LEGEND_STEADY = "forced-vibration.legend.steady",
        NOTE_BOOK_PHASE = "forced-vibration.note.book_phase",
        NOTE_NO_PEAK = "forced-vibration.note.no_peak",
        NOTE_UNBOUNDED = "forced-vibration.note.unbounded",
    }
}
