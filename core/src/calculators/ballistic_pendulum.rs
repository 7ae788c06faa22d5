//! Sec. 2.6, Problem 3: the ballistic pendulum.

use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::collision::{ballistic_pendulum, Swing};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "ballistic-pendulum",
    chapter: 2,
    section: "2.6",
    formulas: r#"
(2.24) m1*v10 = (m1 + m2)*vc
(2.25) v10 = (m1 + m2)/m1*sqrt(2*g*h)
()     d = sqrt(R^2 - (R - h)^2); T = 2*pi*sqrt(R//g)
"#,
    inputs: &[
        Input::number("m1", "m₁", Quantity::Mass, "10", "g").positive(),
        Input::number("m2", "m₂", Quantity::Mass, "10", "kg").positive(),
        Input::number("R", "R", Quantity::Length, "3", "m").positive(),
        Input::choice("measure", &["h", "d"], "h"),
        Input::number("h", "h", Quantity::Length, "5", "mm")
            .positive()
            .when("measure", &["h"]),
        Input::number("d", "d", Quantity::Length, "173", "mm")
            .positive()
            .when("measure", &["d"]),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²").positive(),
    ],
    outputs: &[
        Output::number("v10", "v_10", Quantity::Velocity, "m/s"),
        Output::number("vc", "v_c", Quantity::Velocity, "m/s"),
        Output::number("h", "h", Quantity::Length, "mm"),
        Output::number("d", "d", Quantity::Length, "mm"),
        Output::number("T", "T", Quantity::Time, "s"),
        Output::number("Ekin_bullet", "E_kin", Quantity::Energy, "J"),
        Output::number("Epot", "E_pot", Quantity::Energy, "J"),
        Output::number("W_dissipated", "W", Quantity::Energy, "J"),
        Output::number(
            "dissipated_fraction",
            "W/E_kin",
            Quantity::Dimensionless,
            "%",
        ),
        Output::number("h_if_no_dissipation", "h′", Quantity::Length, "m"),
        Output::number("t_b", "t_b", Quantity::Time, "ms"),
    ],
    plots: &[],
    presets: &[Preset {
        id: "problem-3",
        values: "m1=0.01 kg&m2=10&R=3&measure=h&h=5",
    }],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let swing = match values.choice("measure")? {
        "d" => Swing::Horizontal(values.num("d")?),
        _ => Swing::Height(values.num("h")?),
    };
    let r = ballistic_pendulum(
        values.num("m1")?,
        values.num("m2")?,
        values.num("R")?,
        swing,
        values.num("g")?,
    )?;
    let mut out = Computed::default();
    out.num("v10", r.v10)
        .num("vc", r.vc)
        .num("h", r.h)
        .num("d", r.d)
        .num("T", r.period)
        .num("Ekin_bullet", r.ekin_bullet)
        .num("Epot", r.epot)
        .num("W_dissipated", r.w_dissipated)
        .num("dissipated_fraction", r.dissipated_fraction)
        .num("h_if_no_dissipation", r.h_if_no_dissipation)
        .num("t_b", r.t_b);
    Ok(out)
}
