//! Sec. 2.5: the coefficient of restitution from a drop test, and Table 2.1.

use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::collision::{restitution_from_drop, RESTITUTION_TABLE};
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::Quantity;

/// Bounces drawn at most; later ones are too low to see.
const MAX_BOUNCES: usize = 8;

const MEASURED: &[&str] = &["measured"];

pub static CALCULATOR: Calculator = Calculator {
    id: "restitution",
    chapter: 2,
    section: "2.5",
    formulas: r#"
(2.14) e = sqrt(hf/h0)
(2.19) dissipated_fraction = 1 - e^2
()     v_impact = sqrt(2*g*h0); v_rebound = sqrt(2*g*hf)
"#,
    inputs: &[
        Input::choice(
            "material",
            &[
                "measured",
                "quenched-steel",
                "glass-glass",
                "structural-steel",
                "ivory",
                "rubber-marble",
                "cast-iron",
                "wood-elm",
                "bell-bronze",
                "lead",
                "clay",
            ],
            "measured",
        ),
        Input::number("h0", "h₀", Quantity::Length, "1", "m").positive(),
        Input::number("hf", "h_f", Quantity::Length, "0.5", "m")
            .non_negative()
            .when("material", MEASURED),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²").positive(),
    ],
    outputs: &[
        Output::number("e", "e", Quantity::Dimensionless, ""),
        Output::number(
            "dissipated_fraction",
            "W/E_kin,0",
            Quantity::Dimensionless,
            "%",
        ),
        Output::number("v_impact", "v_10", Quantity::Velocity, "m/s"),
        Output::number("v_rebound", "v_1f", Quantity::Velocity, "m/s"),
        Output::number("hf", "h_f", Quantity::Length, "m"),
    ],
    plots: &["bounces"],
    presets: &[
        Preset {
            id: "quarter-height",
            values: "h0=1&hf=0.25",
        },
        Preset {
            id: "ivory",
            values: "material=ivory&h0=1",
        },
        Preset {
            id: "clay",
            values: "material=clay&h0=1",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let h0 = values.num("h0")?;
    let material = values.choice("material")?;
    // A material from Table 2.1 gives e; its rebound height follows from (2.14).
    let hf = match RESTITUTION_TABLE.iter().find(|m| m.id == material) {
        Some(m) => m.e * m.e * h0,
        None => values.num("hf")?,
    };
    let r = restitution_from_drop(h0, hf, values.num("g")?)?;
    let mut out = Computed::default();
    out.num("e", r.e)
        .num("dissipated_fraction", r.dissipated_fraction)
        .num("v_impact", r.v_impact)
        .num("v_rebound", r.v_rebound)
        .num("hf", hf);
    if !values.wants_plots() {
        return Ok(out);
    }
    out.plots.push(bounces(h0, r.e, values.num("g")?));
    Ok(out)
}

/// Height of the ball over time: the drop, then parabolic flights whose
/// take-off speed shrinks by e at every impact (drag neglected).
fn bounces(h0: f64, e: f64, g: f64) -> Plot {
    let mut points = Vec::new();
    let mut markers = Vec::new();
    let t_drop = (2.0 * h0 / g).sqrt();
    for i in 0..=40 {
        let t = t_drop * f64::from(i) / 40.0;
        points.push((t, h0 - 0.5 * g * t * t));
    }
    let mut t0 = t_drop;
    let mut speed = e * g * t_drop;
    for bounce in 1..=MAX_BOUNCES {
        let flight = 2.0 * speed / g;
        if speed <= 0.0 || speed * speed / (2.0 * g) < 1e-3 * h0 {
            break;
        }
        for i in 1..=40 {
            let s = flight * f64::from(i) / 40.0;
            points.push((t0 + s, speed * s - 0.5 * g * s * s));
        }
        if bounce == 1 {
            markers.push(Marker {
                x: t0 + flight / 2.0,
                y: speed * speed / (2.0 * g),
                label: "h_f".into(),
            });
        }
        t0 += flight;
        speed *= e;
    }
    Plot {
        id: "bounces",
        x: Axis::new("t", Quantity::Time),
        y: Axis::new("y", Quantity::Length),
        series: vec![Series::new("", points, 0)],
        markers,
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    }
}
