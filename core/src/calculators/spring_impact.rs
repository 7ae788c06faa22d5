//! Sec. 2.7: impact of a rigid body on a linear spring.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::spring_impact::spring_impact;
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity, STANDARD_GRAVITY};

const VERTICAL: &[&str] = &["vertical"];

pub static CALCULATOR: Calculator = Calculator {
    id: "spring-impact",
    chapter: 2,
    section: "2.7",
    formulas: r#"
(2.30) F_max = sqrt(2*E_kin*k) = v0*sqrt(m*k) when direction = horizontal
(2.32) a_max = F_max//m = v0*sqrt(k//m) when direction = horizontal
(4.20) x_b = v0//omega when direction = horizontal; omega = sqrt(k//m)
(4.19) t_b = pi/(2*omega) when direction = horizontal
()     [direction = vertical] "falling:" x_b = x_s + sqrt(x_s^2 + (v_contact//omega)^2); x_s[mm] = m*g//k
       ; v_contact = sqrt(v0^2 + 2*g*h)
()     [direction = vertical] "falling:" a_max = k*x_b//m - g; n_max = F_max//(m*g_n)
"#,
    inputs: &[
        Input::number("m", "m", Quantity::Mass, "1000", "kg").positive(),
        Input::number("v0", "v₀", Quantity::Velocity, "10", "km/h").non_negative(),
        Input::number("k", "k", Quantity::Stiffness, "500", "N/mm").positive(),
        Input::choice("direction", &["horizontal", "vertical"], "horizontal"),
        Input::number("h", "h", Quantity::Length, "0", "m")
            .non_negative()
            .when("direction", VERTICAL),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²")
            .positive()
            .when("direction", VERTICAL),
    ],
    outputs: &[
        Output::number("F_max", "F_max", Quantity::Force, "kN"),
        Output::number("a_max", "a_max", Quantity::Acceleration, "m/s²"),
        Output::number("a_max_g", "a_max/g", Quantity::Dimensionless, ""),
        Output::number("n_max", "n_max", Quantity::Dimensionless, ""),
        Output::number("x_b", "x_b", Quantity::Length, "mm"),
        Output::number("t_b", "t_b", Quantity::Time, "ms"),
        Output::number("omega", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::number("E_kin", "E_kin", Quantity::Energy, "J"),
        Output::number("CFE", "CFE", Quantity::Dimensionless, ""),
        Output::number("v_contact", "v", Quantity::Velocity, "m/s"),
        Output::number("t_contact", "t_c", Quantity::Time, "ms"),
    ],
    plots: &["displacement", "force"],
    presets: &[
        Preset {
            id: "bumper-10kmh",
            values: "m=1000&v0=10 km/h&k=500 N/mm",
        },
        Preset {
            id: "bumper-soft",
            values: "m=1000&v0=10 km/h&k=50 N/mm",
        },
        Preset {
            id: "bumper-50kmh",
            values: "m=1000&v0=50 km/h&k=500 N/mm",
        },
        Preset {
            id: "drop",
            values: "m=10&v0=0&k=20 N/mm&direction=vertical&h=0.5",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let vertical = values.choice("direction")? == "vertical";
    let (h, g) = if vertical {
        (values.num("h")?, values.num("g")?)
    } else {
        // No gravity acts on a horizontal impact.
        (0.0, 0.0)
    };
    let r = spring_impact(
        values.num("m")?,
        values.num("v0")?,
        values.num("k")?,
        h,
        vertical,
        g,
    )?;

    let mut out = Computed::default();
    out.num("F_max", r.f_max)
        .num("a_max", r.a_max)
        // "Multiples of g" is a_max in the unit g, standard gravity g_n, on
        // any planet: the gravity input only drives the fall.
        .num("a_max_g", r.a_max / STANDARD_GRAVITY)
        .num("x_b", r.x_b)
        .num("t_b", r.t_b)
        .num("omega", r.omega)
        .num("E_kin", r.e_kin)
        .num("CFE", r.cfe);
    if vertical {
        // A falling body's deceleration is (k x − m g)/m, but what loads it
        // and its fixings (and what an accelerometer on it reads) is the
        // spring force: in multiples of its weight, a drop test's g-load.
        out.num("n_max", r.f_max / (values.num("m")? * STANDARD_GRAVITY))
            .num("v_contact", r.v_contact);
    }
    out.num("t_contact", r.t_contact);
    if let (Some(x), Some(f)) = (r.book_x_b, r.book_f_max) {
        out.note(
            key::NOTE_BOOK_VERTICAL,
            vec![
                measure(x, Quantity::Length, "mm"),
                measure(f, Quantity::Force, "kN"),
                measure(r.x_b, Quantity::Length, "mm"),
            ],
        );
    }

    if !values.wants_plots() {
        return Ok(out);
    }
    // The course up to the stop (solid) and the rebound until the body leaves the spring (dashed).
    let n = 160;
    let course = |t0: f64, t1: f64| -> Result<Vec<(f64, f64, f64)>, CalcError> {
        (0..=n)
            .map(|i| {
                let t = t0 + (t1 - t0) * i as f64 / n as f64;
                r.state_at(t)
                    .map(|(x, _, _, f)| (t, x, f))
                    .map_err(CalcError::from)
            })
            .collect()
    };
    let stroke = course(0.0, r.t_b)?;
    let rebound = course(r.t_b, r.t_contact)?;
    let pick = |points: &[(f64, f64, f64)], force: bool| -> Vec<(f64, f64)> {
        points
            .iter()
            .map(|&(t, x, f)| (t, if force { f } else { x }))
            .collect()
    };
    let stop_label = Label::key(crate::plot::key::LEGEND_STOP);
    out.plots.push(Plot {
        id: "displacement",
        x: Axis::new("t", Quantity::Time),
        y: Axis::new("x", Quantity::Length),
        series: vec![
            Series::new("x(t)", pick(&stroke, false), 0),
            Series::new(Label::key(key::LEGEND_REBOUND), pick(&rebound, false), 0).dashed(),
        ],
        markers: vec![Marker {
            x: r.t_b,
            y: r.x_b,
            label: stop_label.clone(),
        }],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    out.plots.push(Plot {
        id: "force",
        x: Axis::new("t", Quantity::Time),
        y: Axis::new("F", Quantity::Force),
        series: vec![
            Series::new("F(t)", pick(&stroke, true), 1),
            Series::new(Label::key(key::LEGEND_REBOUND), pick(&rebound, true), 1).dashed(),
        ],
        markers: vec![Marker {
            x: r.t_b,
            y: r.f_max,
            label: stop_label,
        }],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_REBOUND = "legend.rebound",
        NOTE_BOOK_VERTICAL = "spring-impact.note.book_vertical",
    }
}
