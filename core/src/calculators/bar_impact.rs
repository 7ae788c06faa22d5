//! Secs. 3.1–3.2: a bar struck at one end by a rigid mass, the exact wave
//! solution (the staircase of Fig. 3.2 and its finite-mass version), the
//! stress along the bar, the x–t diagram and the book's criterion.

use crate::message::{message, Label};
use crate::model::{Bound, CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::waves::{bar_impact, BarImpact, FarEnd, MAX_ROUND_TRIPS};
use crate::plot::{Animation, Axis, Cursor, Marker, Plot, Series};
use crate::units::{measure, Quantity};

const FREE: &[&str] = &["free"];

pub static CALCULATOR: Calculator = Calculator {
    id: "bar-impact",
    chapter: 3,
    section: "3.1–3.2",
    formulas: r#"
(3.4)  sigma0 = v0*sqrt(E*rho) = rho*c*v0
(3.6)  M*V' = -S*sigma(0, t) ! implicit
(3.9)  sigma_at = sigma0*exp(-alpha*t) if t < T; alpha = S*rho*c/M
()     sigma(x, t) = f(t - x//c) + r*f(t + x//c - T) ! plot; T = 2*L//c
       ; r = 1 when end = fixed; r = -1 when end = free
()     f(n*T + tau) = exp(-alpha*tau)*P_n(tau) ! plot; `P′_n` = r*(`P′_n−1` - 2*alpha*`P_n−1`) ! plot
()     [M = inf and end = fixed] "fixed end:" sigma(0, t) = (2*n + 1)*sigma0 ! plot
()     [end = fixed and M != inf] "quasistatic:" sigma_quasistatic = v0*sqrt(E*M/(S*L))
       ; t_quasistatic = pi*sqrt(M*L/(E*S))
"#,
    inputs: &[
        Input::number("E", "E", Quantity::Pressure, "210", "GPa").positive(),
        Input::number("rho", "ρ", Quantity::Density, "7850", "kg/m³").positive(),
        Input::number("S", "S", Quantity::Area, "1", "cm²").positive(),
        Input::number("L", "L", Quantity::Length, "1", "m").positive(),
        Input::number("M", "M", Quantity::Mass, "3.925", "kg")
            .positive()
            .or_massive(),
        Input::number("v0", "v₀", Quantity::Velocity, "1", "m/s").positive(),
        Input::choice("end", &["fixed", "free"], "fixed"),
        Input::number("R_t", "R_t", Quantity::Pressure, "20", "MPa")
            .positive()
            .when("end", FREE),
        Input::number("window", "n", Quantity::Count, "6", "")
            .bounds(Bound::Inclusive(1.0), Bound::Inclusive(400.0)),
        Input::number("t", "t", Quantity::Time, "0.25", "ms").non_negative(),
    ],
    outputs: &[
        Output::number("c", "c", Quantity::Velocity, "m/s"),
        Output::number("sigma0", "σ_0", Quantity::Pressure, "MPa"),
        Output::number("T", "T", Quantity::Time, "µs"),
        Output::number("alpha", "α", Quantity::Rate, "1/s"),
        Output::number("mass_ratio", "ρSL/M", Quantity::Dimensionless, ""),
        Output::number("sigma_max", "σ_max", Quantity::Pressure, "MPa"),
        Output::number("sigma_max_ratio", "σ_max/σ_0", Quantity::Dimensionless, ""),
        Output::number("t_max", "t_max", Quantity::Time, "µs"),
        Output::number("sigma_max_wall", "σ_max,L", Quantity::Pressure, "MPa"),
        Output::number("t_contact", "t_c", Quantity::Time, "µs"),
        Output::number("v_mass_end", "V_end", Quantity::Velocity, "m/s"),
        Output::number("sigma_quasistatic", "σ_qs", Quantity::Pressure, "MPa"),
        Output::number("t_quasistatic", "t_qs", Quantity::Time, "µs"),
        Output::text("verdict", ""),
        Output::number("tension_max", "σ_t,max", Quantity::Pressure, "MPa"),
        Output::text("spalling", ""),
        Output::number("spall_thickness", "d", Quantity::Length, "mm"),
        Output::number("sigma_at", "σ(0,t)", Quantity::Pressure, "MPa"),
        Output::number("v_mass_at", "V(t)", Quantity::Velocity, "m/s"),
    ],
    plots: &["staircase", "profile", "x-t"],
    presets: &[
        Preset {
            id: "a4-example",
            values: "E=210 GPa&rho=7850&S=1 cm²&L=1&M=3.925&v0=1&end=fixed&window=6&t=0.25 ms",
        },
        Preset {
            id: "massive",
            values: "E=210 GPa&rho=7850&S=1 cm²&L=1&M=inf&v0=1&end=fixed&window=5&t=0.5 ms",
        },
        Preset {
            id: "heavy",
            values: "E=210 GPa&rho=7850&S=1 cm²&L=1&M=39.25&v0=1&end=fixed&window=14&t=2 ms",
        },
        Preset {
            id: "light",
            values: "E=210 GPa&rho=7850&S=1 cm²&L=1&M=0.3925&v0=1&end=fixed&window=3&t=0.1 ms",
        },
        Preset {
            id: "concrete-spall",
            values:
                "E=44 GPa&rho=1950&S=100 cm²&L=1&M=10&v0=2&end=free&R_t=3 MPa&window=3&t=0.3 ms",
        },
    ],
    compute,
};

/// Samples of one interval's position u ∈ [0, 1]: even steps plus steps on
/// the decay scale 1/(αT), so a short pulse of a light striker is resolved.
fn interval_samples(a: f64) -> Vec<f64> {
    let mut us: Vec<f64> = (0..=24).map(|i| f64::from(i) / 24.0).collect();
    if a > 1.0 {
        us.extend([0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0].map(|k| k / a));
    }
    us.retain(|u| (0.0..=1.0).contains(u));
    us.sort_by(f64::total_cmp);
    us.dedup();
    us
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let e = values.num("E")?;
    let rho = values.num("rho")?;
    let length = values.num("L")?;
    let end = if values.choice("end")? == "free" {
        FarEnd::Free
    } else {
        FarEnd::Fixed
    };
    let c = crate::physics::waves::bar_wave_speed(e, rho)?;
    let t_round = 2.0 * length / c;
    let round_trips = values.num("window")?;
    let (area, mass, v0) = (
        values.num("S")?,
        values.num_or_massive("M")?,
        values.num("v0")?,
    );
    let follow = |window: f64| bar_impact(e, rho, area, length, mass, v0, end, window);
    let bar = follow(round_trips * t_round)?;
    let probe = values.num("t")?;
    // A probe past the plotted round trips reads waves followed as far as it
    // (the end of the window, written to 12 digits, may read a hair beyond).
    let beyond = probe > bar.window * (1.0 + 1e-9);
    let probed = if beyond {
        let far = follow(probe).map_err(|_| {
            CalcError::new(
                Some("t"),
                message!(
                    key::ERROR_WAVES_PROBE_BEYOND_WINDOW,
                    measure(probe, Quantity::Time, "ms"),
                    measure(MAX_ROUND_TRIPS as f64 * t_round, Quantity::Time, "ms"),
                    MAX_ROUND_TRIPS
                ),
            )
        })?;
        Some(far)
    } else {
        None
    };
    let at = probed.as_ref().unwrap_or(&bar);

    let mut out = Computed::default();
    out.num("c", bar.c)
        .num("sigma0", bar.sigma0)
        .num("T", bar.t_round)
        .num("alpha", bar.alpha)
        .num("mass_ratio", bar.mass_ratio);
    // Where the stress grows without bound (M = ∞ on a fixed end) or the
    // contact outlasts the followed round trips, these results have no value.
    match bar.peak {
        Some((sigma, t)) => {
            out.num("sigma_max", sigma)
                .num("sigma_max_ratio", sigma / bar.sigma0)
                .num("t_max", t);
            if let Some(wall) = bar.wall_peak {
                out.num("sigma_max_wall", wall);
            }
        }
        None => {
            out.absent("sigma_max")
                .absent("sigma_max_ratio")
                .absent("t_max");
        }
    }
    match (bar.t_contact, bar.v_mass_end) {
        (Some(t_c), Some(v)) => {
            out.num("t_contact", t_c).num("v_mass_end", v);
        }
        _ => {
            out.absent("t_contact").absent("v_mass_end");
        }
    }
    if end == FarEnd::Fixed {
        if let (Some(s), Some(t)) = (bar.sigma_quasistatic, bar.t_quasistatic) {
            out.num("sigma_quasistatic", s).num("t_quasistatic", t);
        }
        if let Some(ok) = bar.quasistatic_acceptable() {
            out.word("verdict", if ok { "quasistatic" } else { "wave" });
        }
    }
    if let Some(tension) = bar.tension_max() {
        out.num("tension_max", tension);
        let spall = bar.spall(values.num("R_t")?)?;
        out.word("spalling", if spall.is_some() { "spalls" } else { "holds" });
        if let Some((d, _)) = spall {
            out.num("spall_thickness", d);
        }
    }
    out.num("sigma_at", at.struck_end_stress(probe))
        .num("v_mass_at", at.striker_velocity(probe));

    notes(&bar, &mut out);
    if beyond {
        out.note(
            key::NOTE_PROBE_BEYOND_WINDOW,
            vec![
                measure(probe, Quantity::Time, "ms"),
                measure(bar.window, Quantity::Time, "ms"),
            ],
        );
    }
    if !values.wants_plots() {
        return Ok(out);
    }
    out.plots.push(staircase(&bar, probe));
    out.plots.push(profile(at, probe));
    out.plots.push(lagrange(&bar, probe));
    Ok(out)
}

fn notes(bar: &BarImpact, out: &mut Computed) {
    let stress = |v: f64| measure(v, Quantity::Pressure, "MPa");
    if let Some(m) = bar.mass {
        // The printed exponent √(Eρ/m₁), m₁ = M/S, is not dimensionless (errata A4).
        let printed = (bar.modulus * bar.impedance / bar.c * bar.area / m).sqrt();
        out.note(
            key::NOTE_A4,
            vec![
                measure(printed, Quantity::Rate, "1/s"),
                measure(bar.alpha, Quantity::Rate, "1/s"),
                stress(bar.sigma0 * (-printed * bar.t_round * 0.5).exp()),
                stress(bar.sigma0 * (-bar.alpha * bar.t_round * 0.5).exp()),
            ],
        );
        // The heavy-striker limit says nothing of a striker lighter than the bar.
        if bar.end == FarEnd::Fixed && bar.mass_ratio <= 1.0 {
            let heavy = bar.sigma0 * (1.0 + (1.0 / bar.mass_ratio).sqrt());
            out.note(key::NOTE_HEAVY_LIMIT, vec![stress(heavy)]);
        }
    }
    match (bar.mass, bar.end, bar.t_contact) {
        (None, FarEnd::Fixed, _) => {
            out.note(key::NOTE_UNBOUNDED, vec![]);
        }
        (Some(_), FarEnd::Fixed, None) => {
            out.note(key::NOTE_LONG_CONTACT, vec![]);
        }
        (_, FarEnd::Free, _) => {
            out.note(key::NOTE_FREE_END, vec![]);
        }
        _ => {}
    }
    if let (Some(t_c), true) = (bar.t_contact, bar.t_contact.is_some_and(|t| t > bar.window)) {
        out.note(
            key::NOTE_BEYOND_WINDOW,
            vec![measure(t_c, Quantity::Time, "ms")],
        );
    }
}

/// σ(0,t)/σ₀ against t: the exact course, the massive striker's staircase and
/// the quasistatic course (Fig. 3.2), reflections and the contact end marked.
fn staircase(bar: &BarImpact, probe: f64) -> Plot {
    let t_round = bar.t_round;
    let window = bar.window;
    let s0 = bar.sigma0;
    let intervals = bar.intervals();
    let us = interval_samples(bar.alpha * t_round);
    let mut exact = Vec::with_capacity(intervals * (us.len() + 2));
    let separation = bar.t_contact.unwrap_or(f64::INFINITY);
    for n in 0..intervals {
        for &u in &us {
            let t = (n as f64 + u) * t_round;
            if t > window {
                break;
            }
            if t >= separation && exact.last().is_some_and(|&(tp, _)| tp < separation) {
                // The drop to zero at the separation, from its left-hand limit.
                let k = (separation / t_round).floor();
                let u_c = separation / t_round - k;
                let left = if u_c > 0.0 {
                    bar.local_stress(k as usize, u_c * (1.0 - 1e-12))
                } else {
                    bar.local_stress((k as usize).saturating_sub(1), 1.0)
                };
                exact.push((separation, left / s0));
                exact.push((separation, 0.0));
            }
            exact.push((t, bar.local_stress(n, u) / s0));
        }
    }
    if exact.last().is_some_and(|&(t, _)| t < window) {
        exact.push((window, bar.struck_end_stress(window) / s0));
    }

    let mut series = vec![Series::new(Label::key(key::LEGEND_EXACT), exact, 0).strong()];
    // The massive striker's staircase and the quasistatic course for comparison.
    let stair = |n: usize| match bar.end {
        FarEnd::Fixed => (2 * n + 1) as f64,
        FarEnd::Free => {
            if n == 0 {
                1.0
            } else {
                0.0
            }
        }
    };
    if bar.mass.is_some() {
        // Up to a step above this striker's peak: higher steps would only squash the exact course.
        let ceiling = bar
            .peak
            .map_or(f64::INFINITY, |(p, _)| 1.5 * p / s0)
            .max(3.0);
        let mut points = Vec::with_capacity(2 * intervals);
        for n in (0..intervals).take_while(|&n| stair(n) <= ceiling) {
            let t0 = n as f64 * t_round;
            let t1 = ((n + 1) as f64 * t_round).min(window);
            points.push((t0, stair(n)));
            points.push((t1, stair(n)));
        }
        series.push(
            Series::new(Label::key(key::LEGEND_MASSIVE), points, 5)
                .dashed()
                .faint(),
        );
    }
    if bar.end == FarEnd::Fixed {
        let course: Vec<(f64, f64)> = match (bar.sigma_quasistatic, bar.t_quasistatic) {
            (Some(s_qs), Some(t_qs)) => {
                let until = t_qs.min(window);
                let mut points = crate::plot::sample(0.0, until, 160, |t| {
                    s_qs * (std::f64::consts::PI * t / t_qs).sin() / s0
                });
                if until < window {
                    points.push((window, 0.0));
                }
                points
            }
            _ => vec![(0.0, 0.0), (window, 2.0 * window / t_round)],
        };
        series.push(Series::new(Label::key(key::LEGEND_QUASISTATIC), course, 2).dashed());
    }

    let mut markers: Vec<Marker> = (1..intervals)
        .map(|n| n as f64 * t_round)
        .filter(|&t| t < separation && t <= window)
        .enumerate()
        .map(|(i, t)| Marker {
            x: t,
            // Just after the reflection arrives: t/T at exactly n·T may round
            // to just below n.
            y: bar.struck_end_stress(t + 1e-9 * t_round) / s0,
            label: if i < 3 {
                format!("{}L/c", 2 * (i + 1)).into()
            } else {
                Label::default()
            },
        })
        .collect();
    if let Some(t_c) = bar.t_contact.filter(|&t| t <= window) {
        markers.push(Marker {
            x: t_c,
            y: 0.0,
            label: Label::key(key::LEGEND_CONTACT_END),
        });
    }
    markers.push(Marker {
        x: probe,
        y: bar.struck_end_stress(probe) / s0,
        label: "t".into(),
    });
    Plot {
        series,
        markers,
        cursor: Some(Cursor {
            x: probe,
            input: "t",
        }),
        ..Plot::new(
            "staircase",
            Axis::new("t", Quantity::Time),
            Axis::new("σ(0,t)/σ₀", Quantity::Dimensionless),
        )
    }
}

/// σ(x) along the bar at the probe time: compression and tension in their
/// own colours, the striker drawn at the struck end.
fn profile(bar: &BarImpact, probe: f64) -> Plot {
    let length = bar.length;
    let n = 240;
    let mut xs: Vec<f64> = (0..=n)
        .map(|i| length * f64::from(i) / f64::from(n))
        .collect();
    // The wave front is a jump: sample both of its sides.
    let phase = probe.rem_euclid(bar.t_round);
    let front = if phase <= 0.5 * bar.t_round {
        bar.c * phase
    } else {
        bar.c * (bar.t_round - phase)
    };
    let eps = 1e-9 * length;
    xs.extend(
        [front - eps, front + eps]
            .iter()
            .filter(|x| (0.0..=length).contains(*x)),
    );
    xs.sort_by(f64::total_cmp);
    let points: Vec<(f64, f64)> = xs.iter().map(|&x| (x, bar.stress(x, probe))).collect();

    // Split into runs of one sign, closing each at its zero crossing.
    let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for (i, &(x, s)) in points.iter().enumerate() {
        let tension = s < 0.0;
        match runs.last_mut() {
            Some((t, run)) if *t == tension => run.push((x, s)),
            _ => {
                if let (Some((_, run)), Some(&(x0, s0))) =
                    (runs.last_mut(), i.checked_sub(1).map(|k| &points[k]))
                {
                    let x_zero = if s != s0 {
                        x0 + (x - x0) * s0 / (s0 - s)
                    } else {
                        x
                    };
                    run.push((x_zero, 0.0));
                    runs.push((tension, vec![(x_zero, 0.0), (x, s)]));
                } else {
                    runs.push((tension, vec![(x, s)]));
                }
            }
        }
    }
    let (mut labelled_c, mut labelled_t) = (false, false);
    let mut series: Vec<Series> = runs
        .into_iter()
        .filter(|(_, run)| run.len() > 1)
        .map(|(tension, run)| {
            let seen = if tension {
                &mut labelled_t
            } else {
                &mut labelled_c
            };
            let label = if *seen {
                Label::default()
            } else if tension {
                Label::key(key::LEGEND_TENSION)
            } else {
                Label::key(key::LEGEND_COMPRESSION)
            };
            *seen = true;
            Series::new(label, run, if tension { 1 } else { 0 }).strong()
        })
        .collect();

    // The striker: a block as tall as the stress range of the whole window, so
    // the axis keeps still while the animation runs; a gap once it has left.
    let bound = bar.stress_bound();
    let (top, bottom) = match bar.end {
        FarEnd::Fixed => (bound, -0.25 * bound),
        FarEnd::Free => (bound, -bound),
    };
    let width = 0.12 * length;
    let gap = if bar.t_contact.is_some_and(|t| probe >= t) {
        0.04 * length
    } else {
        0.0
    };
    let (x1, x0) = (-gap, -gap - width);
    let half = 0.2 * top;
    series.push(Series::new(
        Label::key(key::LEGEND_STRIKER),
        vec![
            (x0, -half),
            (x1, -half),
            (x1, half),
            (x0, half),
            (x0, -half),
        ],
        5,
    ));
    // Faint lines at the extremes of the window hold the scale still.
    for y in [top, bottom] {
        series.push(
            Series::new("", vec![(0.0, y), (length, y)], 5)
                .faint()
                .dashed(),
        );
    }
    if bar.end == FarEnd::Fixed {
        // The wall at the fixed end, hatched.
        let h = 0.04 * length;
        let hatch: Vec<(f64, f64)> = (0..=8)
            .flat_map(|i| {
                let y = bottom + (top - bottom) * f64::from(i) / 8.0;
                [(length, y), (length + h, y - 0.1 * (top - bottom))]
            })
            .collect();
        series.push(Series::new("", hatch, 5).faint());
    }
    Plot {
        series,
        markers: vec![],
        animation: Some(Animation {
            input: "t",
            from: 0.0,
            to: bar.window,
            at: probe,
            duration: 2.0 + 0.5 * bar.intervals() as f64,
        }),
        ..Plot::new(
            "profile",
            Axis::new("x", Quantity::Length),
            Axis::new("σ(x)", Quantity::Pressure),
        )
    }
}

/// The x–t (Lagrange) diagram: the wave front running to and fro, the
/// characteristic that leaves when the contact ends, and the probe time.
fn lagrange(bar: &BarImpact, probe: f64) -> Plot {
    let (length, half, window) = (bar.length, 0.5 * bar.t_round, bar.window);
    let zigzag = |start: f64| -> Vec<(f64, f64)> {
        let mut points = vec![(0.0, start)];
        let mut t = start;
        let mut at_far = false;
        while t < window {
            let next = t + half;
            let (x_from, x_to) = if at_far { (length, 0.0) } else { (0.0, length) };
            if next > window {
                let x = x_from + (x_to - x_from) * (window - t) / half;
                points.push((x, window));
            } else {
                points.push((x_to, next));
            }
            at_far = !at_far;
            t = next;
        }
        points
    };
    let mut series = vec![Series::new(Label::key(key::LEGEND_FRONT), zigzag(0.0), 0).strong()];
    let mut markers = Vec::new();
    if let Some(t_c) = bar.t_contact.filter(|&t| t < window) {
        if (t_c / bar.t_round).fract() > 1e-9 {
            series.push(Series::new(Label::key(key::LEGEND_RELEASE), zigzag(t_c), 1).dashed());
        }
        markers.push(Marker {
            x: 0.0,
            y: t_c,
            label: Label::key(key::LEGEND_CONTACT_END),
        });
    }
    series.push(Series::new("t", vec![(0.0, probe), (length, probe)], 5).dashed());
    Plot {
        series,
        markers,
        ..Plot::new(
            "x-t",
            Axis::new("x", Quantity::Length),
            Axis::new("t", Quantity::Time),
        )
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        ERROR_WAVES_PROBE_BEYOND_WINDOW = "error.waves.probe_beyond_window",
        LEGEND_COMPRESSION = "bar-impact.legend.compression",
        LEGEND_CONTACT_END = "bar-impact.legend.contact_end",
        LEGEND_EXACT = "bar-impact.legend.exact",
        LEGEND_FRONT = "bar-impact.legend.front",
        LEGEND_MASSIVE = "bar-impact.legend.massive",
        LEGEND_QUASISTATIC = "bar-impact.legend.quasistatic",
        LEGEND_RELEASE = "bar-impact.legend.release",
        LEGEND_STRIKER = "bar-impact.legend.striker",
        LEGEND_TENSION = "bar-impact.legend.tension",
        NOTE_A4 = "bar-impact.note.a4",
        NOTE_BEYOND_WINDOW = "bar-impact.note.beyond_window",
        NOTE_FREE_END = "bar-impact.note.free_end",
        NOTE_HEAVY_LIMIT = "bar-impact.note.heavy_limit",
        NOTE_LONG_CONTACT = "bar-impact.note.long_contact",
        NOTE_PROBE_BEYOND_WINDOW = "bar-impact.note.probe_beyond_window",
        NOTE_UNBOUNDED = "bar-impact.note.unbounded",
    }
}
