//! Sec. 2.6: oblique impact of two smooth bodies.

use crate::message::Label;
use crate::model::{Bound, CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::collision::{oblique, Partner};
use crate::plot::{Axis, Plot, Series};
use crate::units::Quantity;

const HALF_TURN: Bound = Bound::Inclusive(std::f64::consts::PI);
const MINUS_HALF_TURN: Bound = Bound::Inclusive(-std::f64::consts::PI);

pub static CALCULATOR: Calculator = Calculator {
    id: "oblique",
    chapter: 2,
    section: "2.6",
    formulas: r#"
()     v1n0 = v1*cos(theta1); v1t0 = v1*sin(theta1); v2n0 = v2*cos(theta2); v2t0 = v2*sin(theta2)
(2.20) [m2 != inf] v1n_f = v_c - m2/(m1 + m2)*(v1n0 - v2n0)*e; v_c[m/s] = (m1*v1n0 + m2*v2n0)/(m1 + m2)
()     v1t_f = v1t0; v2t_f = v2t0 "(smooth bodies: the tangential components do not change)"
"#,
    inputs: &[
        Input::number("m1", "m₁", Quantity::Mass, "0.17", "kg").positive(),
        Input::number("m2", "m₂", Quantity::Mass, "0.17", "kg")
            .positive()
            .or_massive(),
        Input::number("v1", "v₁", Quantity::Velocity, "2", "m/s").non_negative(),
        Input::number("theta1", "θ₁", Quantity::Angle, "30", "deg")
            .bounds(MINUS_HALF_TURN, HALF_TURN),
        Input::number("v2", "v₂", Quantity::Velocity, "0", "m/s").non_negative(),
        Input::number("theta2", "θ₂", Quantity::Angle, "0", "deg")
            .bounds(MINUS_HALF_TURN, HALF_TURN),
        Input::number("e", "e", Quantity::Dimensionless, "0.82", "")
            .bounds(Bound::Inclusive(0.0), Bound::Inclusive(1.0)),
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
        Preset {
            id: "billiard",
            values: "m1=0.17&m2=0.17&v1=2&theta1=30&v2=0&theta2=0&e=0.82",
        },
        Preset {
            id: "wall",
            values: "m1=0.45&m2=inf&v1=10&theta1=45&v2=0&e=0.6",
        },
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

    if !values.wants_plots() {
        return Ok(out);
    }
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
