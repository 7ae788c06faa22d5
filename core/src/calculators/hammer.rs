//! Sec. 2.6, Problems 1 and 2: efficiency of forging and of pile driving.

use crate::message::Label;
use crate::model::{Bound, CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::collision::{hammer, hammer_efficiencies, hammer_fall_velocity};
use crate::plot::{sample, Axis, Marker, Plot, Series};
use crate::units::Quantity;

const FROM_HEIGHT: &[&str] = &["height"];

pub static CALCULATOR: Calculator = Calculator {
    id: "hammer",
    chapter: 2,
    section: "2.6",
    formulas: r#"
(2.22) `ΔE_kin`[kJ] = W_deformation = 1/2*m1*v10^2*(m2/(m1 + m2)) when e = 0
(2.18) eta_forging = W_deformation/E_kin = m2/(m1 + m2)*(1 - e^2)
()     eta_pile = (m2*v2f^2 + m1*max(v1f, 0)^2)/(m1*v10^2); eta_pile = m1/(m1 + m2) if e = 0
"#,
    inputs: &[
        Input::number("m1", "m₁", Quantity::Mass, "500", "kg").positive(),
        Input::number("m2", "m₂", Quantity::Mass, "10", "t").positive(),
        Input::choice("drive", &["velocity", "height"], "velocity"),
        Input::number("v10", "v₁₀", Quantity::Velocity, "5", "m/s")
            .positive()
            .when("drive", &["velocity"]),
        Input::number("h", "h₀", Quantity::Length, "1.2", "m")
            .positive()
            .when("drive", FROM_HEIGHT),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²")
            .positive()
            .when("drive", FROM_HEIGHT),
        Input::number("e", "e", Quantity::Dimensionless, "0", "")
            .bounds(Bound::Inclusive(0.0), Bound::Inclusive(1.0)),
    ],
    outputs: &[
        Output::number("eta_forging", "η_forging", Quantity::Dimensionless, "%"),
        Output::number("eta_pile", "η_pile", Quantity::Dimensionless, "%"),
        Output::number("E_kin", "E_kin", Quantity::Energy, "kJ"),
        Output::number("W_deformation", "W", Quantity::Energy, "kJ"),
        Output::number("E_after", "E_after", Quantity::Energy, "kJ"),
        Output::number("E_pile", "E_pile", Quantity::Energy, "kJ"),
        Output::number("v10", "v_10", Quantity::Velocity, "m/s"),
        Output::number("vc", "v_c", Quantity::Velocity, "m/s"),
        Output::number("v1f", "v_1f", Quantity::Velocity, "m/s"),
        Output::number("v2f", "v_2f", Quantity::Velocity, "m/s"),
    ],
    plots: &["efficiency"],
    presets: &[
        Preset {
            id: "forging",
            values: "m1=500&m2=10 t&drive=height&h=1.2&e=0",
        },
        Preset {
            id: "pile",
            values: "m1=3 t&m2=1 t&drive=height&h=1&e=0",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let v10 = match values.choice("drive")? {
        "height" => hammer_fall_velocity(values.num("h")?, values.num("g")?)?,
        _ => values.num("v10")?,
    };
    let (m1, m2, e) = (values.num("m1")?, values.num("m2")?, values.num("e")?);
    let r = hammer(m1, m2, v10, e)?;
    let mut out = Computed::default();
    out.num("eta_forging", r.eta_forging)
        .num("eta_pile", r.eta_pile)
        .num("E_kin", r.e_kin)
        .num("W_deformation", r.w_deformation)
        .num("E_after", r.e_after)
        .num("E_pile", r.e_pile)
        .num("v10", v10)
        .num("vc", r.vc)
        .num("v1f", r.v1f)
        .num("v2f", r.v2f);

    if !values.wants_plots() {
        return Ok(out);
    }
    let ratio = m2 / m1;
    let span = (2.5 * ratio).max(10.0);
    let curve = |forging: bool| {
        sample(0.0, span, 200, |x| {
            hammer_efficiencies(x, e).map_or(f64::NAN, |(f, p)| if forging { f } else { p })
        })
    };
    out.plots.push(Plot {
        id: "efficiency",
        x: Axis::new("m₂/m₁", Quantity::Dimensionless),
        y: Axis::new("η", Quantity::Dimensionless).unit(""),
        series: vec![
            Series::new(Label::key(key::LEGEND_FORGING), curve(true), 0),
            Series::new(Label::key(key::LEGEND_PILE), curve(false), 2),
        ],
        markers: vec![
            Marker {
                x: ratio,
                y: r.eta_forging,
                label: Label::key(crate::plot::key::LEGEND_CURRENT),
            },
            Marker {
                x: ratio,
                y: r.eta_pile,
                label: Label::default(),
            },
        ],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_FORGING = "legend.forging",
        LEGEND_PILE = "legend.pile",
    }
}
