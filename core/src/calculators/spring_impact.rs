//! Sec. 2.7: impact of a rigid body on a linear spring.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Equation, Input, Output, Preset, Values};
use crate::physics::spring_impact::spring_impact;
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity, STANDARD_GRAVITY};

const VERTICAL: &[&str] = &["vertical"];

pub static CALCULATOR: Calculator = Calculator {
    id: "spring-impact",
    chapter: 2,
    section: "2.7",
    equations: &[
        Equation { number: "2.30", mathml: "<msub><mi>F</mi><mtext>max</mtext></msub><mo>=</mo><msqrt><mn>2</mn><msub><mi>E</mi><mtext>kin</mtext></msub><mi>k</mi></msqrt><mo>=</mo><msub><mi>v</mi><mn>0</mn></msub><msqrt><mi>m</mi><mi>k</mi></msqrt>" },
        Equation { number: "2.32", mathml: "<msub><mi>a</mi><mtext>max</mtext></msub><mo>=</mo><msub><mi>F</mi><mtext>max</mtext></msub><mo>/</mo><mi>m</mi><mo>=</mo><msub><mi>v</mi><mn>0</mn></msub><msqrt><mi>k</mi><mo>/</mo><mi>m</mi></msqrt>" },
        Equation { number: "4.20", mathml: "<msub><mi>x</mi><mi>b</mi></msub><mo>=</mo><msub><mi>v</mi><mn>0</mn></msub><mo>/</mo><mi>ω</mi><mo>,</mo><mspace width=\"1em\"/><mi>ω</mi><mo>=</mo><msqrt><mi>k</mi><mo>/</mo><mi>m</mi></msqrt>" },
        Equation { number: "4.19", mathml: "<msub><mi>t</mi><mi>b</mi></msub><mo>=</mo><mfrac><mi>π</mi><mrow><mn>2</mn><mi>ω</mi></mrow></mfrac>" },
        Equation { number: "", mathml: "<mtext>falling:</mtext><mspace width=\"0.5em\"/><msub><mi>x</mi><mi>b</mi></msub><mo>=</mo><msub><mi>x</mi><mi>s</mi></msub><mo>+</mo><msqrt><msubsup><mi>x</mi><mi>s</mi><mn>2</mn></msubsup><mo>+</mo><msup><mrow><mo>(</mo><mi>v</mi><mo>/</mo><mi>ω</mi><mo>)</mo></mrow><mn>2</mn></msup></msqrt><mo>,</mo><mspace width=\"0.5em\"/><msub><mi>x</mi><mi>s</mi></msub><mo>=</mo><mi>m</mi><mi>g</mi><mo>/</mo><mi>k</mi><mo>,</mo><mspace width=\"0.5em\"/><mi>v</mi><mo>=</mo><msqrt><msubsup><mi>v</mi><mn>0</mn><mn>2</mn></msubsup><mo>+</mo><mn>2</mn><mi>g</mi><mi>h</mi></msqrt>" },
        Equation { number: "", mathml: "<mtext>falling:</mtext><mspace width=\"0.5em\"/><msub><mi>a</mi><mtext>max</mtext></msub><mo>=</mo><mi>k</mi><msub><mi>x</mi><mi>b</mi></msub><mo>/</mo><mi>m</mi><mo>−</mo><mi>g</mi><mo>,</mo><mspace width=\"0.5em\"/><msub><mi>n</mi><mtext>max</mtext></msub><mo>=</mo><msub><mi>F</mi><mtext>max</mtext></msub><mo>/</mo><mo>(</mo><mi>m</mi><msub><mi>g</mi><mn>0</mn></msub><mo>)</mo>" },
    ],
    inputs: &[
        Input::number("m", "m", Quantity::Mass, "1000", "kg").positive(),
        Input::number("v0", "v₀", Quantity::Velocity, "10", "km/h").non_negative(),
        Input::number("k", "k", Quantity::Stiffness, "500", "N/mm").positive(),
        Input::choice("direction", &["horizontal", "vertical"], "horizontal"),
        Input::number("h", "h", Quantity::Length, "0", "m").non_negative().when("direction", VERTICAL),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²").positive().when("direction", VERTICAL),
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
        Preset { id: "bumper-10kmh", values: "m=1000&v0=10 km/h&k=500 N/mm" },
        Preset { id: "bumper-soft", values: "m=1000&v0=10 km/h&k=50 N/mm" },
        Preset { id: "bumper-50kmh", values: "m=1000&v0=50 km/h&k=500 N/mm" },
        Preset { id: "drop", values: "m=10&v0=0&k=20 N/mm&direction=vertical&h=0.5" },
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
