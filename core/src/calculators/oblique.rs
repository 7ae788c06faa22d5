//! Sec. 2.6: oblique impact of two smooth bodies.

use crate::message::Label;
use crate::model::{
    Bound, CalcError, Calculator, Computed, Equation, Input, Output, Preset, Values,
};
use crate::physics::collision::{oblique, Partner};
use crate::plot::{Axis, Plot, Series};
use crate::units::Quantity;

const HALF_TURN: Bound = Bound::Inclusive(std::f64::consts::PI);
const MINUS_HALF_TURN: Bound = Bound::Inclusive(-std::f64::consts::PI);

pub static CALCULATOR: Calculator = Calculator {
    id: "oblique",
    chapter: 2,
    section: "2.6",
    equations: &[
        Equation { number: "", mathml: "<msub><mi>v</mi><mrow><mi>i</mi><mi>n</mi></mrow></msub><mo>=</mo><msub><mi>v</mi><mi>i</mi></msub><mi>cos</mi><msub><mi>θ</mi><mi>i</mi></msub><mo>,</mo><mspace width=\"1em\"/><msub><mi>v</mi><mrow><mi>i</mi><mi>t</mi></mrow></msub><mo>=</mo><msub><mi>v</mi><mi>i</mi></msub><mi>sin</mi><msub><mi>θ</mi><mi>i</mi></msub>" },
        Equation { number: "2.20", mathml: "<msub><mi>v</mi><mrow><mn>1</mn><mi>n</mi><mo>,</mo><mi>f</mi></mrow></msub><mo>=</mo><msub><mi>v</mi><mi>c</mi></msub><mo>−</mo><mfrac><msub><mi>m</mi><mn>2</mn></msub><mrow><msub><mi>m</mi><mn>1</mn></msub><mo>+</mo><msub><mi>m</mi><mn>2</mn></msub></mrow></mfrac><mo>(</mo><msub><mi>v</mi><mrow><mn>1</mn><mi>n</mi></mrow></msub><mo>−</mo><msub><mi>v</mi><mrow><mn>2</mn><mi>n</mi></mrow></msub><mo>)</mo><mi>e</mi>" },
        Equation { number: "", mathml: "<msub><mi>v</mi><mrow><mi>i</mi><mi>t</mi><mo>,</mo><mi>f</mi></mrow></msub><mo>=</mo><msub><mi>v</mi><mrow><mi>i</mi><mi>t</mi></mrow></msub><mspace width=\"1em\"/><mtext>(smooth bodies: the tangential components do not change)</mtext>" },
    ],
    inputs: &[
        Input::number("m1", "m₁", Quantity::Mass, "0.17", "kg").positive(),
        Input::number("m2", "m₂", Quantity::Mass, "0.17", "kg").positive().or_massive(),
        Input::number("v1", "v₁", Quantity::Velocity, "2", "m/s").non_negative(),
        Input::number("theta1", "θ₁", Quantity::Angle, "30", "deg").bounds(MINUS_HALF_TURN, HALF_TURN),
        Input::number("v2", "v₂", Quantity::Velocity, "0", "m/s").non_negative(),
        Input::number("theta2", "θ₂", Quantity::Angle, "0", "deg").bounds(MINUS_HALF_TURN, HALF_TURN),
        Input::number("e", "e", Quantity::Dimensionless, "0.82", "").bounds(Bound::Inclusive(0.0), Bound::Inclusive(1.0)),
    ],
    outputs: &[
        Output::number("v1n_f", "v_1n,f", Quantity::Velocity, "m/s"),
        Output::number("v1t_f", "v_1t,f", Quantity::Velocity, "m/s"),
        Output::number("v2n_f", "v_2n,f", Quantity::Velocity, "m/s"),
        Output::number("v2t_f", "v_2t,f", Quantity::Velocity, "m/s"),
        Output::number("v1f", "v_1f", Quantity::Velocity, "m/s"),
        Output::number("theta1f", "θ_1f", Quantity::Angle, "deg"),
        Output::number("v2f", "v_2f", Quantity::Velocity, "m/s"),
        Output::number("theta2f", "θ_2f", Quantity::Angle, "deg"),
        Output::number("W", "W", Quantity::Energy, "J"),
        Output::number("v1n0", "v_1n", Quantity::Velocity, "m/s"),
        Output::number("v1t0", "v_1t", Quantity::Velocity, "m/s"),
        Output::number("v2n0", "v_2n", Quantity::Velocity, "m/s"),
        Output::number("v2t0", "v_2t", Quantity::Velocity, "m/s"),
    ],
    plots: &["vectors"],
    presets: &[
        Preset { id: "billiard", values: "m1=0.17&m2=0.17&v1=2&theta1=30&v2=0&theta2=0&e=0.82" },
        Preset { id: "wall", values: "m1=0.45&m2=inf&v1=10&theta1=45&v2=0&e=0.6" },
    ],
    compute,
};

/// A velocity arrow from the origin: shaft and a small head.
fn arrow(vn: f64, vt: f64, head: f64) -> Vec<(f64, f64)> {
    let length = vn.hypot(vt);
    if length == 0.0 {
        return vec![(0.0, 0.0)];
    }
    let (un, ut) = (vn / length, vt / length);
    let size = head.min(0.4 * length);
    let back = (vn - un * size, vt - ut * size);
    let side = (-ut * size * 0.5, un * size * 0.5);
    vec![
        (0.0, 0.0),
        (vn, vt),
        (back.0 + side.0, back.1 + side.1),
        (vn, vt),
        (back.0 - side.0, back.1 - side.1),
    ]
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let m2 = match values.num_or_massive("m2")? {
        Some(m) => Partner::Finite(m),
        None => Partner::Massive,
    };
    let r = oblique(
        values.num("m1")?,
        m2,
        values.num("v1")?,
        values.num("theta1")?,
        values.num("v2")?,
        values.num("theta2")?,
        values.num("e")?,
    )?;
    let mut out = Computed::default();
    out.num("v1n_f", r.v1n_f)
        .num("v1t_f", r.v1t_f)
        .num("v2n_f", r.v2n_f)
        .num("v2t_f", r.v2t_f)
        .num("v1f", r.v1f)
        .num("theta1f", r.theta1f)
        .num("v2f", r.v2f)
        .num("theta2f", r.theta2f)
        .num("W", r.w)
        .num("v1n0", r.v1n0)
        .num("v1t0", r.v1t0)
        .num("v2n0", r.v2n0)
        .num("v2t0", r.v2t0);

    let largest = [
        r.v1n0, r.v1t0, r.v2n0, r.v2t0, r.v1n_f, r.v1t_f, r.v2n_f, r.v2t_f,
    ]
    .iter()
    .fold(0.0_f64, |m, v| m.max(v.abs()));
    let head = 0.08 * largest;
    out.plots.push(Plot {
        id: "vectors",
        x: Axis::new("v_n", Quantity::Velocity),
        y: Axis::new("v_t", Quantity::Velocity),
        series: vec![
            Series::new(
                Label::key(key::LEGEND_BODY1_BEFORE),
                arrow(r.v1n0, r.v1t0, head),
                0,
            ),
            Series::new(
                Label::key(key::LEGEND_BODY1_AFTER),
                arrow(r.v1n_f, r.v1t_f, head),
                0,
            )
            .dashed(),
            Series::new(
                Label::key(key::LEGEND_BODY2_BEFORE),
                arrow(r.v2n0, r.v2t0, head),
                1,
            ),
            Series::new(
                Label::key(key::LEGEND_BODY2_AFTER),
                arrow(r.v2n_f, r.v2t_f, head),
                1,
            )
            .dashed(),
        ],
        markers: vec![],
        cursor: None,
        equal_aspect: true,
        ..Plot::default()
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_BODY1_AFTER = "legend.body1_after",
        LEGEND_BODY1_BEFORE = "legend.body1_before",
        LEGEND_BODY2_AFTER = "legend.body2_after",
        LEGEND_BODY2_BEFORE = "legend.body2_before",
    }
}
