//! Sec. 7.12 in full: natural frequencies, modes and the steady response to
//! a harmonic force of any network of masses, springs and dampers.

use std::f64::consts::{PI, TAU};

use crate::message::{message, Label, MessageArg};
use crate::model::{
    Bound, CalcError, Calculator, Computed, Input, OutValue, Output, Preset, Values,
};
use crate::numerics::shifted::C64;
use crate::physics::network::{
    drives, force_mass, lag, parse_plotted, Damping, Method, Network, NetworkModes,
};
use crate::plot::{Axis, Cursor, Marker, Plot, Series};
use crate::units::{measure, subscript, Quantity};

/// Frequencies of the response curves, beside the natural frequencies in range.
const GRID_POINTS: usize = 400;
/// Natural frequencies added to the grid, at most (the lowest in range).
const GRID_NATURAL: usize = 50;
/// The state-space solver costs (2n)² per frequency: above this many masses
/// its curves take fewer frequencies, GRID_POINTS (STATE_SPACE_FULL/n)²,
/// at least STATE_SPACE_MIN_POINTS: a constant cost per edit (the case
/// `network/200 masses, dampers` of tools/bench.mjs).
const STATE_SPACE_FULL: usize = 60;
const STATE_SPACE_MIN_POINTS: usize = 100;
/// On logarithmic axes, amplitudes are drawn down to this fraction of the
/// largest: a deep antiresonance would otherwise stretch the axis over
/// many decades.
const LOG_FLOOR: f64 = 1e-5;
/// Networks up to this many masses have every mass drawn by default.
const SHOWN_MAX: usize = 50;
/// Curves of this many masses at most carry a legend entry each.
const LABELLED: usize = 8;
/// Modes drawn in the shape plot.
const PLOTTED_MODES: usize = 4;
/// Networks up to this many masses get the table of mass-normalised shapes.
const TABLE_MASSES: usize = 20;
/// Modes listed in that table.
const TABLE_MODES: usize = 6;
/// Natural frequencies marked by a line in the response plots, at most.
const MARKED_FREQUENCIES: usize = 30;
/// Above the largest amplitude away from undamped resonances, curves are cut
/// at this multiple of it.
const CAP: f64 = 12.0;

pub static CALCULATOR: Calculator = Calculator {
    id: "network",
    chapter: 7,
    section: "7.12",
    formulas: r#"
(7.80) M*y'' + B*y' + K*y = F0*e_a*sin(Omega*t) ! implicit
()     K = sum(k*(e_i - e_j)*(e_i - e_j)^T) ! eigen "springs"; B = sum(b*(e_i - e_j)*(e_i - e_j)^T) ! complex "dampers"
       ; e_0 = 0; M = diag(m_i) ! eigen; n = len(masses)
()     K*phi = omega^2*M*phi ! eigen -> rigid, omegas, shapes; M = L*L^T ! eigen
       ; (L^(-1)*K*L^(-T))*u = omega^2*u ! eigen; phi = L^(-T)*u ! eigen; phi^T*M*phi = 1 ! eigen
       ; f_j = omega_j/(2*pi) ! eigen -> f
()     y = Im(`X`*exp(i*Omega*t)) ! plot; (K - Omega^2*M + i*Omega*B)*`X` = F0*e_a ! complex -> X, phase
       ; y_i = abs(X_i)*sin(Omega*t - psi_i) ! plot; psi_i = -arg(X_i) ! complex
()     [damping = rayleigh] B = alpha*M + beta*K ! complex -> alpha, beta
       ; X_i = sum(phi_ij*phi_aj*F0/(omega_j^2 - Omega^2 + 2*i*zeta_j*omega_j*Omega)) ! complex
       ; zeta_j = alpha/(2*omega_j) + beta*omega_j/2 ! eigen -> zetas
"#,
    inputs: &[
        Input::positive_list("masses", "m₁, m₂, …", Quantity::Mass, "1000, 100", "kg"),
        Input::text("springs", "k", "0-1:1000 kN/m, 1-2:100 kN/m").as_rows(&["ends", "value"]).with_numbers(),
        Input::text("dampers", "b", "").as_rows(&["ends", "value"]).with_numbers().optional(),
        Input::number("F0", "F₀", Quantity::Force, "300", "N").positive(),
        Input::number("at", "a", Quantity::Dimensionless, "1", "").bounds(Bound::Inclusive(1.0), Bound::None),
        Input::number("Omega", "Ω", Quantity::AngularFrequency, "31.6227766", "rad/s").non_negative(),
        Input::choice("axes", &["lin", "log"], "lin"),
        Input::choice("range", &["auto", "set"], "auto"),
        Input::number("Omega_from", "Ω_from", Quantity::AngularFrequency, "0", "rad/s").non_negative().when("range", &["set"]),
        Input::number("Omega_to", "Ω_to", Quantity::AngularFrequency, "100", "rad/s").positive().when("range", &["set"]),
        Input::text("plotted", "i", "").with_numbers().optional(),
    ],
    outputs: &[
        Output::count("n", "n"),
        Output::count("rigid", "n₀"),
        Output::list("omegas", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::list("f", "f", Quantity::Frequency, "Hz"),
        Output::text("shapes", "φ"),
        Output::list("X", "|X|", Quantity::Length, "mm"),
        Output::list("phase", "ψ", Quantity::Angle, "deg"),
        Output::text("damping", "B"),
        Output::number("alpha", "α", Quantity::Rate, "1/s"),
        Output::number("beta", "β", Quantity::Time, "s"),
        Output::list("zetas", "ζ", Quantity::Dimensionless, ""),
    ],
    plots: &["response", "phase", "shapes"],
    presets: &[
        Preset { id: "absorber-tuned", values: "masses=1000, 100&springs=0-1:1000 kN/m, 1-2:100 kN/m&dampers=&F0=300&at=1&Omega=31.6227766&axes=lin" },
        Preset { id: "den-hartog", values: "masses=1000, 100&springs=0-1:1000 kN/m, 1-2:82.64 kN/m&dampers=1-2:1061&F0=300&at=1&Omega=28.75&axes=lin" },
        Preset { id: "uniform-3", values: "masses=1, 1, 1&springs=0-1:1000, 1-2:1000, 2-3:1000, 3-0:1000&dampers=&F0=1&at=1&Omega=30&axes=lin" },
        Preset { id: "car", values: "masses=1200, 90, 80&springs=0-2:400 kN/m, 0-3:400 kN/m, 1-2:44 kN/m, 1-3:40 kN/m&dampers=1-2:2.8 kN·s/m, 1-3:2.6 kN·s/m&F0=4 kN&at=2&Omega=8&axes=log" },
        Preset { id: "machine-absorber", values: "masses=400, 1500, 150&springs=0-1:20 MN/m, 1-2:4 MN/m, 2-3:273 kN/m&dampers=1-2:7.7 kN·s/m, 2-3:2.36 kN·s/m&F0=2 kN&at=2&Omega=47&axes=lin" },
        Preset { id: "floor-machines", values: "masses=5000, 800, 1200, 200&springs=0-1:50 MN/m, 1-2:2 MN/m, 1-3:3 MN/m, 3-4:1 MN/m&dampers=1-2:4 kN·s/m, 1-3:6 kN·s/m&F0=1 kN&at=2&Omega=50&axes=log" },
        Preset { id: "rayleigh-3", values: "masses=1, 1, 1&springs=0-1:1000, 1-2:1000, 2-3:1000, 3-0:1000&dampers=0-1:2, 1-2:2, 2-3:2, 3-0:2&F0=1&at=1&Omega=30&axes=lin" },
        Preset { id: "two-wagons", values: "masses=20 t, 30 t&springs=1-2:2 MN/m&dampers=&F0=10 kN&at=1&Omega=10&axes=lin" },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let network = Network::parse(
        values.list("masses")?,
        values.text("springs")?,
        values.text("dampers")?,
    )?;
    let n = network.len();
    let at = force_mass(values.num("at")?, n)?;
    let a = at - 1;
    let f0 = values.num("F0")?;
    let omega = values.num("Omega")?;
    let log = values.choice("axes")? == "log";
    let plotted = parse_plotted(values.text("plotted")?, n)?;
    let modes = network.modes()?;
    let damping = network.damping();
    let c = network.modal_damping(&modes);
    let response = network.response(&modes, at, f0);

    let mut out = Computed::default();
    out.num("n", n as f64).num("rigid", modes.rigid as f64);
    out.values
        .push(("omegas", OutValue::List(modes.omegas.clone())));
    out.values.push((
        "f",
        OutValue::List(modes.omegas.iter().map(|w| w / TAU).collect()),
    ));
    shape_table(&mut out, &modes);
    if modes.rigid > 0 {
        out.note(key::NOTE_RIGID, vec![MessageArg::Count(modes.rigid)]);
    }

    // The steady state at Ω, of every mass.
    let all: Vec<usize> = (0..n).collect();
    match unbounded(&modes, &c, a, omega) {
        Some(j) if modes.omegas[j] == 0.0 => {
            out.absent("X").absent("phase");
            out.note(key::NOTE_STATIC_FREE, vec![]);
        }
        Some(j) => {
            out.absent("X").absent("phase");
            out.note(
                key::NOTE_RESONANCE,
                vec![
                    MessageArg::Count(j + 1),
                    measure(modes.omegas[j], Quantity::AngularFrequency, "rad/s"),
                ],
            );
        }
        None => match response.at(omega, &all) {
            Some(x) => {
                out.values
                    .push(("X", OutValue::List(x.iter().map(|v| v.norm()).collect())));
                out.values.push((
                    "phase",
                    OutValue::List(x.iter().copied().map(lag).collect()),
                ));
            }
            None => {
                out.absent("X").absent("phase");
            }
        },
    }
    match damping {
        Damping::None => {
            out.word("damping", "none");
        }
        Damping::Rayleigh { alpha, beta } => {
            out.word("damping", "rayleigh")
                .num("alpha", alpha)
                .num("beta", beta);
            let zetas: Vec<f64> = modes
                .omegas
                .iter()
                .zip(&c)
                .skip(modes.rigid)
                .map(|(w, c)| c / (2.0 * w))
                .collect();
            out.values.push(("zetas", OutValue::List(zetas)));
            if modes.rigid > 0 {
                out.note(
                    key::NOTE_ZETAS_ELASTIC,
                    vec![MessageArg::Count(modes.rigid + 1)],
                );
            }
        }
        Damping::NotProportional => {
            out.word("damping", "not-proportional");
            out.note(key::NOTE_NOT_PROPORTIONAL, vec![]);
        }
    }

    // The masses drawn: those listed, else all of a small network, else
    // the one the force acts on.
    let shown: Vec<usize> = match plotted {
        Some(list) => list,
        None if n <= SHOWN_MAX => all.clone(),
        None => {
            out.note(
                key::NOTE_SHOWN,
                vec![MessageArg::Count(SHOWN_MAX), MessageArg::Count(at)],
            );
            vec![a]
        }
    };
    let (lo, hi) = plot_range(values, &modes, omega, log)?;
    let points = if response.method() == Method::StateSpace && n > STATE_SPACE_FULL {
        let share = (STATE_SPACE_FULL as f64 / n as f64).powi(2);
        ((GRID_POINTS as f64 * share) as usize).max(STATE_SPACE_MIN_POINTS)
    } else {
        GRID_POINTS
    };
    if points < GRID_POINTS {
        out.note(key::NOTE_FEWER, vec![MessageArg::Count(points)]);
    }
    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    let grid = frequency_grid(lo, hi, log, &modes.omegas, points);
    let curves: Vec<Option<Vec<C64>>> = grid.iter().map(|&w| response.at(w, &shown)).collect();
    let now = match out.value("X") {
        Some(OutValue::List(x)) => Some(x.clone()),
        _ => None,
    };
    let cap = amplitude_cap(&modes, &c, a, &grid, &curves, now.as_deref(), &shown);
    let marked: Vec<f64> = modes
        .omegas
        .iter()
        .copied()
        .filter(|w| *w > lo && *w < hi)
        .take(MARKED_FREQUENCIES)
        .collect();
    response_plots(
        &mut out,
        &grid,
        &curves,
        &shown,
        a,
        cap,
        &marked,
        omega,
        log,
        now.as_deref(),
    );
    shape_plot(&mut out, &modes);
    crate::calculators::forced_vibration::finite_results(out)
}

/// The mode j the force drives at a natural frequency with no damping (Ω
/// within 10⁻⁹ of ωⱼ, or Ω = 0 on a rigid-body mode), where the motion has
/// no steady state; a force at a node of the mode does not drive it.
fn unbounded(modes: &NetworkModes, c: &[f64], a: usize, omega: f64) -> Option<usize> {
    let top = modes.omegas.last().copied().unwrap_or(0.0);
    (0..modes.omegas.len()).find(|&j| {
        let w = modes.omegas[j];
        let undamped = c[j] <= 1e-12 * top;
        drives(&modes.shapes[j], a)
            && if w == 0.0 {
                omega == 0.0
            } else {
                undamped && (omega - w).abs() <= 1e-9 * w
            }
    })
}

/// The frequency range of the response plots: the one set, or one around
/// the natural frequencies and Ω.
fn plot_range(
    values: &Values,
    modes: &NetworkModes,
    omega: f64,
    log: bool,
) -> Result<(f64, f64), CalcError> {
    if values.choice("range")? == "set" {
        let (lo, hi) = (values.num("Omega_from")?, values.num("Omega_to")?);
        if hi <= lo {
            return Err(CalcError::new(
                Some("Omega_to"),
                message!(
                    key::ERROR_RANGE,
                    measure(lo, Quantity::AngularFrequency, "rad/s")
                ),
            ));
        }
        if log && lo <= 0.0 {
            return Err(CalcError::new(
                Some("Omega_from"),
                message!(key::ERROR_LOG_FROM),
            ));
        }
        return Ok((lo, hi));
    }
    let top = modes.omegas.last().copied().unwrap_or(1.0).max(omega);
    if log {
        let lowest = modes
            .omegas
            .iter()
            .copied()
            .find(|w| *w > 0.0)
            .unwrap_or(top);
        let lowest = if omega > 0.0 {
            lowest.min(omega)
        } else {
            lowest
        };
        Ok((lowest / 3.0, 3.0 * top))
    } else {
        Ok((0.0, 1.25 * top))
    }
}

/// `points` frequencies over [lo, hi] (geometric on log axes) and the
/// lowest natural frequencies inside, where the damped peaks lie; ascending.
fn frequency_grid(lo: f64, hi: f64, log: bool, omegas: &[f64], points: usize) -> Vec<f64> {
    let last = (points - 1) as f64;
    let mut grid: Vec<f64> = (0..points)
        .map(|k| {
            let t = k as f64 / last;
            if log {
                lo * (hi / lo).powf(t)
            } else {
                lo + (hi - lo) * t
            }
        })
        .collect();
    grid.extend(
        omegas
            .iter()
            .copied()
            .filter(|w| *w > lo && *w < hi)
            .take(GRID_NATURAL),
    );
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    grid
}

/// Where to cut the amplitude curves: without any undamped mode the force
/// drives, nowhere (every peak is finite and shown); otherwise `CAP` times
/// the largest amplitude farther than 5 % from those modes' frequencies
/// (and, for a rigid-body mode, above a third of the lowest elastic
/// frequency), raised to show the amplitudes at Ω.
fn amplitude_cap(
    modes: &NetworkModes,
    c: &[f64],
    a: usize,
    grid: &[f64],
    curves: &[Option<Vec<C64>>],
    now: Option<&[f64]>,
    shown: &[usize],
) -> f64 {
    let top = modes.omegas.last().copied().unwrap_or(0.0);
    let lowest_elastic = modes.omegas.get(modes.rigid).copied().unwrap_or(top);
    let singular: Vec<f64> = (0..modes.omegas.len())
        .filter(|&j| drives(&modes.shapes[j], a) && (modes.omegas[j] == 0.0 || c[j] <= 1e-12 * top))
        .map(|j| modes.omegas[j])
        .collect();
    if singular.is_empty() {
        return f64::INFINITY;
    }
    let away = |w: f64| {
        singular.iter().all(|&s| {
            if s == 0.0 {
                w > lowest_elastic / 3.0
            } else {
                (w - s).abs() > 0.05 * s
            }
        })
    };
    let reference = grid
        .iter()
        .zip(curves)
        .filter(|(w, _)| away(**w))
        .filter_map(|(_, x)| x.as_ref())
        .flat_map(|x| x.iter().map(|v| v.norm()))
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let at_omega = now.map_or(0.0, |x| shown.iter().map(|&i| x[i]).fold(0.0f64, f64::max));
    if reference > 0.0 {
        (CAP * reference).max(1.2 * at_omega)
    } else {
        f64::INFINITY
    }
}

/// Splits a curve where `cut` says two neighbouring points must not be
/// joined; the first part carries the label.
fn split_series(
    label: Label,
    points: Vec<Option<(f64, f64)>>,
    color: usize,
    cut: impl Fn((f64, f64), (f64, f64)) -> bool,
) -> Vec<Series> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in points {
        match p {
            Some(p) => {
                let joined = runs
                    .last()
                    .and_then(|r| r.last())
                    .is_none_or(|&q| !cut(q, p));
                if !joined {
                    runs.push(Vec::new());
                }
                if let Some(run) = runs.last_mut() {
                    run.push(p);
                }
            }
            None => {
                if runs.last().is_some_and(|r| !r.is_empty()) {
                    runs.push(Vec::new());
                }
            }
        }
    }
    runs.retain(|r| !r.is_empty());
    runs.into_iter()
        .enumerate()
        .map(|(k, points)| {
            Series::new(
                if k == 0 {
                    label.clone()
                } else {
                    Label::default()
                },
                points,
                color,
            )
        })
        .collect()
}

/// Vertical dashed lines at the natural frequencies, from `y0` to `y1`.
fn frequency_lines(marked: &[f64], y0: f64, y1: f64) -> Vec<Series> {
    marked
        .iter()
        .enumerate()
        .map(|(k, &w)| {
            let label = if k == 0 {
                Label::key(key::LEGEND_NATURAL)
            } else {
                Label::default()
            };
            Series::new(label, vec![(w, y0), (w, y1)], 7)
                .dashed()
                .faint()
        })
        .collect()
}

#[allow(clippy::too_many_arguments)]
fn response_plots(
    out: &mut Computed,
    grid: &[f64],
    curves: &[Option<Vec<C64>>],
    shown: &[usize],
    a: usize,
    cap: f64,
    marked: &[f64],
    omega: f64,
    log: bool,
    now: Option<&[f64]>,
) {
    let labelled = shown.len() <= LABELLED;
    let label = |i: usize| {
        if labelled || i == a {
            Label::Text(message!(key::LEGEND_MASS, i + 1))
        } else {
            Label::default()
        }
    };
    let style = |s: Series, i: usize| {
        if i == a {
            s.strong()
        } else if labelled {
            s
        } else {
            s.faint()
        }
    };
    // Amplitudes, cut where they pass the cap (an undamped resonance); on
    // log axes raised to a floor below the largest.
    let largest = curves
        .iter()
        .flatten()
        .flat_map(|x| x.iter().map(|v| v.norm()))
        .filter(|v| *v <= cap)
        .fold(0.0f64, f64::max);
    let floor = if log { LOG_FLOOR * largest } else { 0.0 };
    let mut amplitude = Vec::new();
    let mut phase = Vec::new();
    let (mut low, mut high) = (f64::INFINITY, 0.0f64);
    for (k, &i) in shown.iter().enumerate() {
        let color = i % 7;
        let points: Vec<Option<(f64, f64)>> = grid
            .iter()
            .zip(curves)
            .map(|(&w, x)| {
                let v = x.as_ref()?[k].norm().max(floor);
                (v.is_finite() && v <= cap && (!log || (v > 0.0 && w > 0.0))).then_some((w, v))
            })
            .collect();
        for (_, v) in points.iter().flatten() {
            low = low.min(*v);
            high = high.max(*v);
        }
        amplitude.extend(
            split_series(label(i), points, color, |_, _| false)
                .into_iter()
                .map(|s| style(s, i)),
        );
        // Lags in [0, 2π): a wrap past 2π is a jump of almost 2π, not a
        // line across the plot; the step of an undamped lag (π) is drawn.
        let lags: Vec<Option<(f64, f64)>> = grid
            .iter()
            .zip(curves)
            .map(|(&w, x)| {
                let v = x.as_ref()?[k];
                (v.norm() > 0.0 && (!log || w > 0.0)).then(|| (w, lag(v)))
            })
            .collect();
        phase.extend(
            split_series(label(i), lags, color, |p, q| (p.1 - q.1).abs() > 1.5 * PI)
                .into_iter()
                .map(|s| style(s, i)),
        );
    }
    if high > 0.0 {
        let bottom = if log { low } else { 0.0 };
        amplitude.extend(frequency_lines(marked, bottom, high));
    }
    phase.extend(frequency_lines(marked, 0.0, TAU));
    let markers: Vec<Marker> = now
        .map(|x| {
            vec![Marker {
                x: omega,
                y: x[a],
                label: Label::key(crate::plot::key::LEGEND_CURRENT),
            }]
        })
        .unwrap_or_default()
        .into_iter()
        .filter(|m| m.y <= cap && (!log || (m.x > 0.0 && m.y > 0.0)))
        .collect();
    let cursor = Some(Cursor {
        x: omega,
        input: "Omega",
    });
    out.plots.push(Plot {
        series: amplitude,
        markers,
        cursor: cursor.clone(),
        x_log: log,
        y_log: log,
        ..Plot::new(
            "response",
            Axis::new("Ω", Quantity::AngularFrequency).unit("rad/s"),
            Axis::new("|X|", Quantity::Length),
        )
    });
    out.plots.push(Plot {
        series: phase,
        cursor,
        x_log: log,
        ..Plot::new(
            "phase",
            Axis::new("Ω", Quantity::AngularFrequency).unit("rad/s"),
            Axis::new("ψ", Quantity::Angle),
        )
    });
}

/// The table of mass-normalised mode shapes (rows: masses; columns: the
/// lowest modes), for networks that fit one.
fn shape_table(out: &mut Computed, modes: &NetworkModes) {
    let n = modes.omegas.len();
    if n > TABLE_MASSES {
        out.note(key::NOTE_NO_TABLE, vec![MessageArg::Count(TABLE_MASSES)]);
        return;
    }
    let shown = &modes.shapes[..n.min(TABLE_MODES)];
    let header = std::iter::once(MessageArg::Name("i"))
        .chain((1..=shown.len()).map(|j| MessageArg::Text(format!("φ{}", subscript(j)))));
    let mut table = vec![header.collect::<Vec<_>>()];
    // A node of a mode is exactly zero; the eigensolver leaves rounding
    // noise there, which would read as a value.
    let largest: Vec<f64> = shown
        .iter()
        .map(|shape| shape.iter().fold(0.0f64, |a, v| a.max(v.abs())))
        .collect();
    for i in 0..n {
        let row = std::iter::once(MessageArg::Count(i + 1)).chain(shown.iter().zip(&largest).map(
            |(shape, &max)| {
                MessageArg::ratio(if shape[i].abs() < 1e-12 * max {
                    0.0
                } else {
                    shape[i]
                })
            },
        ));
        table.push(row.collect());
    }
    out.values.push(("shapes", OutValue::Table(table)));
}

/// The lowest modes over the mass numbers, scaled to a largest component of 1.
fn shape_plot(out: &mut Computed, modes: &NetworkModes) {
    let n = modes.omegas.len();
    let series = (0..n.min(PLOTTED_MODES))
        .map(|j| {
            let points = modes
                .unit_shape(j)
                .iter()
                .enumerate()
                .map(|(i, v)| ((i + 1) as f64, *v))
                .collect::<Vec<_>>();
            // One mass: a stem from the axis, which a single point would not show.
            let points = if n == 1 {
                vec![(1.0, 0.0), points[0]]
            } else {
                points
            };
            let label = Label::Text(message!(
                key::LEGEND_MODE,
                j + 1,
                measure(modes.omegas[j], Quantity::AngularFrequency, "rad/s")
            ));
            let s = Series::new(label, points, j);
            if j == 0 {
                s.strong()
            } else {
                s
            }
        })
        .collect();
    out.plots.push(Plot {
        series,
        ..Plot::new(
            "shapes",
            Axis::new("i", Quantity::Dimensionless),
            Axis::new("φ/φ_max", Quantity::Dimensionless),
        )
    });
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        ERROR_LOG_FROM = "network.error.log_from",
        ERROR_RANGE = "network.error.range",
        LEGEND_MASS = "network.legend.mass",
        LEGEND_MODE = "network.legend.mode",
        LEGEND_NATURAL = "network.legend.natural",
        NOTE_FEWER = "network.note.fewer",
        NOTE_NOT_PROPORTIONAL = "network.note.not_proportional",
        NOTE_NO_TABLE = "network.note.no_table",
        NOTE_RESONANCE = "network.note.resonance",
        NOTE_RIGID = "network.note.rigid",
        NOTE_SHOWN = "network.note.shown",
        NOTE_STATIC_FREE = "network.note.static_free",
        NOTE_ZETAS_ELASTIC = "network.note.zetas_elastic",
    }
}
