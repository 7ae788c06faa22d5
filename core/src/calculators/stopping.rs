//! Secs. 4.1–4.6: courses of stopping for every kind of resistance.

use crate::message::{Label, MessageArg};
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::stopping::{
    design_for_distance, design_for_force, stop, Design, DesignCase, Resistance, State, Stopping,
};
use crate::physics::Fault;
use crate::plot::{sample, Axis, Cursor, Marker, Plot, Series};
use crate::units::{differ_as_shown, measure, Quantity};

const WITH_FORCE: &[&str] = &["constant-force", "spring-friction"];
const WITH_SPRING: &[&str] = &[
    "spring",
    "spring-friction",
    "spring-viscous",
    "spring-quadratic",
];

pub static CALCULATOR: Calculator = Calculator {
    id: "stopping",
    chapter: 4,
    section: "4.1–4.6",
    formulas: r#"
(4.7–4.8)   [case = constant-force] "constant force:" t_b = m*v0/F_t; x_b = m*v0^2/(2*F_t)
(4.19–4.22) [case = spring] "spring:" t_b = pi/(2*omega); x_b = v0/omega; F_max = v0*sqrt(m*k)
(4.35*)     [case = spring-friction] "spring + friction:" x_at = v0/omega*sin(omega*t) - F_t/k*(1 - cos(omega*t))
            when t <= t_b
(4.37*–4.38*) [case = spring-friction] t_b = 1/omega*atan(m*omega*v0/F_t); x_b = (sqrt(F_t^2 + k*m*v0^2) - F_t)/k
(4.42)      [case = spring-viscous] "viscous:" x'' + 2*N*x' + omega^2*x = 0 ! implicit
            ; N = b/(2*m); zeta = N/omega
(4.45, t_b*) [case = spring-viscous] x_at = v0/omega_d*exp(-N*t)*sin(omega_d*t) when regime = under and t <= t_b
            ; t_b = atan(omega_d//N)/omega_d when regime = under
(4.54*)     [case = spring-quadratic] "quadratic:" x'' + 1/2*R*x'*abs(x') + omega^2*x = 0 ! ode -> t_b
(4.57*–4.60*) [case = spring-quadratic] x'^2 = (v0^2 - 2*omega^2/R^2)*exp(-R*x) + 2*omega^2/R^2*(1 - R*x) ! plot
            ; x_b = (1 + W0((beta - 1)//exp(1)))/R; beta = R^2*v0^2/(2*omega^2)
(4.11)      CFE = (E_kin//x_b)/F_max
(4.62)      `E_kin,v`/`E_kin,0` = (v//v0)^2 ! plot
"#,
    inputs: &[
        Input::choice(
            "case",
            &[
                "constant-force",
                "spring",
                "spring-friction",
                "spring-viscous",
                "spring-quadratic",
            ],
            "spring",
        ),
        Input::number("m", "m", Quantity::Mass, "1000", "kg").positive(),
        Input::number("v0", "v₀", Quantity::Velocity, "10", "km/h").positive(),
        // F_t = 0 is the spring alone in the spring-friction case; the constant-force
        // case's physics rejects it at this field.
        Input::number("F_t", "F_t", Quantity::Force, "20", "kN")
            .non_negative()
            .when("case", WITH_FORCE),
        Input::number("k", "k", Quantity::Stiffness, "500", "N/mm")
            .positive()
            .when("case", WITH_SPRING),
        Input::number("b", "b", Quantity::Damping, "20", "kN·s/m")
            .non_negative()
            .when("case", &["spring-viscous"]),
        Input::number("R", "R", Quantity::InverseLength, "1.5", "1/m")
            .non_negative()
            .when("case", &["spring-quadratic"]),
        Input::number("t", "t", Quantity::Time, "30", "ms").non_negative(),
        Input::choice("limit", &["force", "deceleration"], "force"),
        Input::number("F_allow", "F_allow", Quantity::Force, "50", "kN")
            .positive()
            .when("limit", &["force"]),
        Input::number("a_allow", "a_allow", Quantity::Acceleration, "5", "g")
            .positive()
            .when("limit", &["deceleration"]),
        Input::number("x_allow", "x_allow", Quantity::Length, "150", "mm").positive(),
    ],
    outputs: &[
        Output::number("t_b", "t_b", Quantity::Time, "ms"),
        Output::number("x_b", "x_b", Quantity::Length, "mm"),
        Output::number("F_max", "F_max", Quantity::Force, "kN"),
        Output::number("a_max", "a_max", Quantity::Acceleration, "m/s²"),
        Output::number("E_kin", "E_kin", Quantity::Energy, "J"),
        Output::number("W_dis", "W_dis", Quantity::Energy, "J"),
        Output::number("E_el", "E_el", Quantity::Energy, "J"),
        Output::number("CFE", "CFE", Quantity::Dimensionless, ""),
        Output::text("rebounds", "rebound"),
        Output::number("omega", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::number("N", "N", Quantity::Rate, "1/s"),
        Output::number("zeta", "δ", Quantity::Dimensionless, ""),
        Output::text("regime", "regime"),
        Output::number("omega_d", "ω_1", Quantity::AngularFrequency, "rad/s"),
        Output::number("F_damper_initial", "F_d,0", Quantity::Force, "kN"),
        Output::number("x_b_book", "x_b,book", Quantity::Length, "mm"),
        Output::number("t_b_book", "t_b,book", Quantity::Time, "ms"),
        Output::number("x_at", "x(t)", Quantity::Length, "mm"),
        Output::number("v_at", "v(t)", Quantity::Velocity, "m/s"),
        Output::number("a_at", "a(t)", Quantity::Acceleration, "m/s²"),
        Output::number("F_at", "F(t)", Quantity::Force, "kN"),
        Output::number("F_limit", "F_allow", Quantity::Force, "kN"),
        Output::number("a_allow", "a_allow", Quantity::Acceleration, "m/s²"),
        Output::number("F_t_for_F_allow", "F_t", Quantity::Force, "kN"),
        Output::number("k_for_F_allow", "k", Quantity::Stiffness, "N/mm"),
        Output::number("x_b_for_F_allow", "x_b", Quantity::Length, "mm"),
        Output::number("F_t_for_x_allow", "F_t", Quantity::Force, "kN"),
        Output::number("k_for_x_allow", "k", Quantity::Stiffness, "N/mm"),
        Output::number("F_max_for_x_allow", "F_max", Quantity::Force, "kN"),
    ],
    plots: &["x-t", "v-t", "a-t", "F-t", "F-x", "v-x", "energy"],
    presets: &[
        Preset {
            id: "buffer-stop",
            values:
                "case=constant-force&m=400 t&v0=10 km/h&F_t=1 MN&t=1 s&F_allow=1.5 MN&x_allow=1 m",
        },
        Preset {
            id: "bumper",
            values: "case=spring&m=1000&v0=10 km/h&k=500 N/mm&t=30 ms",
        },
        Preset {
            id: "friction",
            values: "case=spring-friction&m=1000&v0=10 km/h&k=500 N/mm&F_t=20 kN&t=30 ms",
        },
        Preset {
            id: "viscous",
            values: "case=spring-viscous&m=1000&v0=10 km/h&k=500 N/mm&b=30 kN·s/m&t=30 ms",
        },
        Preset {
            id: "quadratic",
            values: "case=spring-quadratic&m=900&v0=4 m/s&k=300 N/mm&R=1.5&t=20 ms",
        },
    ],
    compute,
};

fn resistance(values: &Values) -> Result<(Resistance, DesignCase), CalcError> {
    Ok(match values.choice("case")? {
        "constant-force" => (
            Resistance::ConstantForce {
                f_t: values.num("F_t")?,
            },
            DesignCase::ConstantForce,
        ),
        "spring-friction" => {
            let f_t = values.num("F_t")?;
            (
                Resistance::SpringFriction {
                    k: values.num("k")?,
                    f_t,
                },
                DesignCase::SpringFriction { f_t },
            )
        }
        "spring-viscous" => {
            let b = values.num("b")?;
            (
                Resistance::SpringViscous {
                    k: values.num("k")?,
                    b,
                },
                DesignCase::SpringViscous { b },
            )
        }
        "spring-quadratic" => {
            let r = values.num("R")?;
            (
                Resistance::SpringQuadratic {
                    k: values.num("k")?,
                    r,
                },
                DesignCase::SpringQuadratic { r },
            )
        }
        _ => (
            Resistance::Spring {
                k: values.num("k")?,
            },
            DesignCase::Spring,
        ),
    })
}

/// How far the time plots reach: the stop and a little beyond, the whole
/// return stroke where the body rebounds, and the probe time.
fn time_window(s: &Stopping, probe: f64) -> f64 {
    let natural = if s.rebounds {
        s.t_sep.unwrap_or(3.0 * s.t_b).min(3.0 * s.t_b) * 1.05
    } else {
        1.3 * s.t_b
    };
    natural.max((probe * 1.05).min(20.0 * s.t_b))
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let (m, v0) = (values.num("m")?, values.num("v0")?);
    let (element, design_case) = resistance(values)?;
    let s = stop(m, v0, element)?;
    let probe = values.num("t")?;
    let at = s.state_at(probe)?;

    let mut out = Computed::default();
    out.num("t_b", s.t_b)
        .num("x_b", s.x_b)
        .num("F_max", s.f_max)
        .num("a_max", s.a_max)
        .num("E_kin", s.e_kin)
        .num("W_dis", s.w_dis)
        .num("E_el", s.e_el)
        .num("CFE", s.cfe)
        .flag("rebounds", s.rebounds);
    for (id, value) in [("omega", s.omega), ("N", s.n), ("zeta", s.zeta)] {
        if let Some(v) = value {
            out.num(id, v);
        }
    }
    if let Some(regime) = s.regime {
        out.word("regime", regime.id());
    }
    for (id, value) in [
        ("omega_d", s.omega_d),
        ("F_damper_initial", s.f_damper_initial),
        ("x_b_book", s.x_b_book),
        ("t_b_book", s.t_b_book),
    ] {
        if let Some(v) = value {
            out.num(id, v);
        }
    }
    out.num("x_at", at.x)
        .num("v_at", at.v)
        .num("a_at", at.a)
        .num("F_at", at.force);
    book_notes(&mut out, &s);
    design(&mut out, values, m, v0, design_case)?;
    if !values.wants_plots() {
        return Ok(out);
    }
    plots(&mut out, &s, probe, &at)?;
    Ok(out)
}

fn book_notes(out: &mut Computed, s: &Stopping) {
    let len = |x: f64| measure(x, Quantity::Length, "mm");
    let time = |t: f64| measure(t, Quantity::Time, "ms");
    // The book's value is worth a note only where it differs as shown (with
    // F_t = 0 or b = 0 its solution is the bare spring's, and right).
    let length_differs = |x: f64| differ_as_shown(x, s.x_b, Quantity::Length, "mm");
    match (s.resistance, s.x_b_book, s.t_b_book) {
        (Resistance::SpringFriction { .. }, Some(x), Some(t))
            if length_differs(x) || differ_as_shown(t, s.t_b, Quantity::Time, "ms") =>
        {
            out.note(
                key::NOTE_BOOK_FRICTION,
                vec![len(x), time(t), len(s.x_b), time(s.t_b)],
            );
        }
        (Resistance::SpringQuadratic { .. }, Some(x), _) if length_differs(x) => {
            out.note(key::NOTE_BOOK_QUADRATIC, vec![len(x), len(s.x_b)]);
        }
        _ => {}
    }
    match (s.rebounds, s.v_sep, s.t_sep) {
        (true, Some(v), Some(t)) => {
            out.note(
                key::NOTE_REBOUND,
                vec![measure(-v, Quantity::Velocity, "m/s"), time(t)],
            );
        }
        (false, _, _) if matches!(s.resistance, Resistance::SpringFriction { .. }) => {
            out.note(key::NOTE_STICKS, vec![]);
        }
        _ => {}
    }
}

/// The book's design questions: what element keeps the force, or the
/// stopping distance, within a limit. A limit that cannot be met is a note,
/// not an error, so the stopping course stays visible.
fn design(
    out: &mut Computed,
    values: &Values,
    m: f64,
    v0: f64,
    case: DesignCase,
) -> Result<(), CalcError> {
    // A deceleration limit is a force limit m·a on the body.
    let f_allow = match values.choice("limit")? {
        "deceleration" => m * values.num("a_allow")?,
        _ => values.num("F_allow")?,
    };
    crate::physics::finite("a_allow", f_allow)?;
    let x_allow = values.num("x_allow")?;
    out.num("F_limit", f_allow).num("a_allow", f_allow / m);
    // Each question: its answer, the ids of the designed F_t or k and of the
    // consequence, and the note that says why it cannot be met.
    let questions = [
        (
            design_for_force(m, v0, case, f_allow),
            ["F_t_for_F_allow", "k_for_F_allow", "x_b_for_F_allow"],
            (|d: &Design| d.x_b) as fn(&Design) -> f64,
            key::NOTE_DESIGN_FORCE,
        ),
        (
            design_for_distance(m, v0, case, x_allow),
            ["F_t_for_x_allow", "k_for_x_allow", "F_max_for_x_allow"],
            |d: &Design| d.f_max,
            key::NOTE_DESIGN_DISTANCE,
        ),
    ];
    for (answer, [force_id, stiffness_id, consequence_id], consequence, note) in questions {
        match answer {
            Ok(d) => {
                out.num(
                    if d.parameter == "F_t" {
                        force_id
                    } else {
                        stiffness_id
                    },
                    d.value,
                );
                out.num(consequence_id, consequence(&d));
            }
            Err(e) => {
                out.note(note, vec![MessageArg::sentence(e.message())]);
            }
        }
    }
    Ok(())
}

fn plots(out: &mut Computed, s: &Stopping, probe: f64, at: &State) -> Result<(), CalcError> {
    let t_end = time_window(s, probe);
    let n = 320;
    let course = s.course(t_end, n)?;
    let stop_state = s.stop_state();
    // The braking stroke solid up to the stop, what follows dashed.
    let (mut before, mut after): (Vec<State>, Vec<State>) =
        course.iter().partition(|st| st.t <= s.t_b);
    before.push(stop_state);
    after.insert(0, stop_state);
    let stop_label = Label::key(crate::plot::key::LEGEND_STOP);
    let after_label = Label::key(if s.rebounds {
        key::LEGEND_RETURN
    } else {
        key::LEGEND_AFTER_STOP
    });

    let time_plot = |id: &'static str,
                     symbol: &'static str,
                     quantity: Quantity,
                     color: usize,
                     pick: fn(&State) -> f64| Plot {
        id,
        x: Axis::new("t", Quantity::Time),
        y: Axis::new(symbol, quantity),
        series: vec![
            Series::new(
                format!("{symbol}(t)"),
                before.iter().map(|st| (st.t, pick(st))).collect(),
                color,
            ),
            Series::new(
                after_label.clone(),
                after.iter().map(|st| (st.t, pick(st))).collect(),
                color,
            )
            .dashed(),
        ],
        markers: vec![
            Marker {
                x: s.t_b,
                y: pick(&stop_state),
                label: stop_label.clone(),
            },
            Marker {
                x: probe,
                y: pick(at),
                label: "t".into(),
            },
        ],
        cursor: Some(Cursor {
            x: probe,
            input: "t",
        }),
        equal_aspect: false,
        ..Plot::default()
    };
    out.plots
        .push(time_plot("x-t", "x", Quantity::Length, 0, |st| st.x));
    out.plots
        .push(time_plot("v-t", "v", Quantity::Velocity, 2, |st| st.v));
    out.plots
        .push(time_plot("a-t", "a", Quantity::Acceleration, 4, |st| st.a));
    out.plots
        .push(time_plot("F-t", "F", Quantity::Force, 1, |st| st.force));

    // Over the displacement: the braking stroke from the closed forms, the
    // return stroke (while still in contact) from the course.
    let contact: Vec<&State> = after
        .iter()
        .filter(|st| s.t_sep.is_none_or(|t| st.t <= t))
        .collect();
    let stroke =
        |f: &dyn Fn(f64) -> Option<f64>| sample(0.0, s.x_b, 200, |x| f(x).unwrap_or(f64::NAN));
    let return_series = |pick: fn(&State) -> f64, color: usize| {
        Series::new(
            Label::key(key::LEGEND_RETURN),
            contact.iter().map(|st| (st.x, pick(st))).collect(),
            color,
        )
        .dashed()
    };
    let mut force_series = vec![Series::new("F(x)", stroke(&|x| s.force_of_x(x)), 1)];
    let mut velocity_series = vec![Series::new("v(x)", stroke(&|x| s.v_of_x(x)), 2)];
    if s.rebounds && contact.len() > 1 {
        force_series.push(return_series(|st| st.force, 1));
        velocity_series.push(return_series(|st| st.v, 2));
    }
    let probe_marker = |y: f64| Marker {
        x: at.x,
        y,
        label: "t".into(),
    };
    let on_stroke = probe <= s.t_b;
    out.plots.push(Plot {
        id: "F-x",
        x: Axis::new("x", Quantity::Length),
        y: Axis::new("F", Quantity::Force),
        series: force_series,
        markers: [
            Some(Marker {
                x: s.x_b,
                y: stop_state.force,
                label: stop_label.clone(),
            }),
            on_stroke.then(|| probe_marker(at.force)),
        ]
        .into_iter()
        .flatten()
        .collect(),
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    out.plots.push(Plot {
        id: "v-x",
        x: Axis::new("x", Quantity::Length),
        y: Axis::new("v", Quantity::Velocity),
        series: velocity_series,
        markers: [
            Some(Marker {
                x: s.x_b,
                y: 0.0,
                label: stop_label,
            }),
            on_stroke.then(|| probe_marker(at.v)),
        ]
        .into_iter()
        .flatten()
        .collect(),
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    out.plots.push(Plot {
        id: "energy",
        x: Axis::new("x", Quantity::Length),
        y: Axis::new("(v/v₀)²", Quantity::Dimensionless).unit(""),
        series: vec![Series::new(
            "E_kin/E_kin,0",
            stroke(&|x| s.energy_fraction(x)),
            3,
        )],
        markers: on_stroke
            .then(|| probe_marker((at.v / s.v0).powi(2)))
            .into_iter()
            .collect(),
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    Ok(())
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_AFTER_STOP = "legend.after_stop",
        LEGEND_RETURN = "legend.return",
        NOTE_BOOK_FRICTION = "stopping.note.book_friction",
        NOTE_BOOK_QUADRATIC = "stopping.note.book_quadratic",
        NOTE_DESIGN_DISTANCE = "stopping.note.design_distance",
        NOTE_DESIGN_FORCE = "stopping.note.design_force",
        NOTE_REBOUND = "stopping.note.rebound",
        NOTE_STICKS = "stopping.note.sticks",
    }
}
