//! Sec. 2.7: impact of a rigid body on a linear spring.

use crate::calculators::with_unit;
use crate::model::{Bound, CalcError, Calculator, Computed, Condition, Equation, Input, InputKind, Output, OutputKind, Preset, Values};
use crate::physics::spring_impact::spring_impact;
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::{Quantity, G_UNIT};

const VERTICAL: Condition = Condition { input: "direction", any_of: &["vertical"] };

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
    ],
    inputs: &[
        Input { id: "m", symbol: "m", kind: InputKind::Number { quantity: Quantity::Mass, default: "1000", unit: "kg", min: Bound::Exclusive(0.0), max: Bound::None, massive: false }, when: None },
        Input { id: "v0", symbol: "v₀", kind: InputKind::Number { quantity: Quantity::Velocity, default: "10", unit: "km/h", min: Bound::Inclusive(0.0), max: Bound::None, massive: false }, when: None },
        Input { id: "k", symbol: "k", kind: InputKind::Number { quantity: Quantity::Stiffness, default: "500", unit: "N/mm", min: Bound::Exclusive(0.0), max: Bound::None, massive: false }, when: None },
        Input { id: "direction", symbol: "", kind: InputKind::Choice { options: &["horizontal", "vertical"], default: "horizontal" }, when: None },
        Input { id: "h", symbol: "h", kind: InputKind::Number { quantity: Quantity::Length, default: "0", unit: "m", min: Bound::Inclusive(0.0), max: Bound::None, massive: false }, when: Some(VERTICAL) },
        Input { id: "g", symbol: "g", kind: InputKind::Number { quantity: Quantity::Acceleration, default: "9.81", unit: "m/s²", min: Bound::Exclusive(0.0), max: Bound::None, massive: false }, when: Some(VERTICAL) },
    ],
    outputs: &[
        Output { id: "F_max", symbol: "F_max", kind: OutputKind::Number { quantity: Quantity::Force, unit: "kN" } },
        Output { id: "a_max", symbol: "a_max", kind: OutputKind::Number { quantity: Quantity::Acceleration, unit: "m/s²" } },
        Output { id: "a_max_g", symbol: "a_max/g", kind: OutputKind::Number { quantity: Quantity::Dimensionless, unit: "" } },
        Output { id: "x_b", symbol: "x_b", kind: OutputKind::Number { quantity: Quantity::Length, unit: "mm" } },
        Output { id: "t_b", symbol: "t_b", kind: OutputKind::Number { quantity: Quantity::Time, unit: "ms" } },
        Output { id: "omega", symbol: "ω", kind: OutputKind::Number { quantity: Quantity::AngularFrequency, unit: "rad/s" } },
        Output { id: "E_kin", symbol: "E_kin", kind: OutputKind::Number { quantity: Quantity::Energy, unit: "J" } },
        Output { id: "CFE", symbol: "CFE", kind: OutputKind::Number { quantity: Quantity::Dimensionless, unit: "" } },
        Output { id: "v_contact", symbol: "v", kind: OutputKind::Number { quantity: Quantity::Velocity, unit: "m/s" } },
        Output { id: "t_contact", symbol: "t_c", kind: OutputKind::Number { quantity: Quantity::Time, unit: "ms" } },
    ],
    plots: &["displacement", "force"],
    presets: &[
        Preset { id: "bumper-10kmh", values: &[("m", "1000"), ("v0", "10 km/h"), ("k", "500 N/mm")] },
        Preset { id: "bumper-soft", values: &[("m", "1000"), ("v0", "10 km/h"), ("k", "50 N/mm")] },
        Preset { id: "bumper-50kmh", values: &[("m", "1000"), ("v0", "50 km/h"), ("k", "500 N/mm")] },
        Preset { id: "drop", values: &[("m", "10"), ("v0", "0"), ("k", "20 N/mm"), ("direction", "vertical"), ("h", "0.5")] },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let vertical = values.choice("direction")? == "vertical";
    let (h, g) = if vertical { (values.num("h")?, values.num("g")?) } else { (0.0, G_UNIT) };
    let r = spring_impact(values.num("m")?, values.num("v0")?, values.num("k")?, h, vertical, g)?;

    let mut out = Computed::default();
    out.num("F_max", r.f_max)
        .num("a_max", r.a_max)
        .num("a_max_g", r.a_max / G_UNIT)
        .num("x_b", r.x_b)
        .num("t_b", r.t_b)
        .num("omega", r.omega)
        .num("E_kin", r.e_kin)
        .num("CFE", r.cfe);
    if vertical {
        out.num("v_contact", r.v_contact);
    }
    out.num("t_contact", r.t_contact);
    if let (Some(x), Some(f)) = (r.book_x_b, r.book_f_max) {
        out.note(
            "spring-impact.note.book_vertical",
            vec![with_unit(x, Quantity::Length, "mm"), with_unit(f, Quantity::Force, "kN"), with_unit(r.x_b, Quantity::Length, "mm")],
        );
    }

    // The course up to the stop (solid) and the rebound until the body leaves the spring (dashed).
    let n = 160;
    let course = |t0: f64, t1: f64| -> Result<Vec<(f64, f64, f64)>, CalcError> {
        (0..=n)
            .map(|i| {
                let t = t0 + (t1 - t0) * i as f64 / n as f64;
                r.state_at(t).map(|(x, _, _, f)| (t, x, f)).map_err(CalcError::from)
            })
            .collect()
    };
    let stroke = course(0.0, r.t_b)?;
    let rebound = course(r.t_b, r.t_contact)?;
    let pick = |points: &[(f64, f64, f64)], force: bool| -> Vec<(f64, f64)> {
        points.iter().map(|&(t, x, f)| (t, if force { f } else { x })).collect()
    };
    let stop_label = crate::i18n::t("legend.stop").to_string();
    out.plots.push(Plot {
        id: "displacement",
        x: Axis::new("t", Quantity::Time),
        y: Axis::new("x", Quantity::Length),
        series: vec![
            Series::new("x(t)", pick(&stroke, false), 0),
            Series::new("legend.rebound", pick(&rebound, false), 0).dashed(),
        ],
        markers: vec![Marker { x: r.t_b, y: r.x_b, label: stop_label.clone() }],
        cursor: None,
    });
    out.plots.push(Plot {
        id: "force",
        x: Axis::new("t", Quantity::Time),
        y: Axis::new("F", Quantity::Force),
        series: vec![
            Series::new("F(t)", pick(&stroke, true), 1),
            Series::new("legend.rebound", pick(&rebound, true), 1).dashed(),
        ],
        markers: vec![Marker { x: r.t_b, y: r.f_max, label: stop_label }],
        cursor: None,
    });
    Ok(out)
}
