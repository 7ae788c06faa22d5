//! Sec. 8.2 and 8.4: scale factors between a model and its prototype for the
//! similarity law that is kept (Eq. 8.10 for the strain rate).

use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::similarity::{scale, Law};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "scaling",
    chapter: 8,
    section: "8.2, 8.4",
    formulas: r#"
(8.10) v_m/v_p = L_m/L_p when law = strain-rate
()     k_L = L_m/L_p; k_t = k_L/k_v; k_a = k_v/k_t; k_F = k_L^2*k_v^2; k_E = k_L^3*k_v^2
()     "Froude:" k_v = sqrt(k_L) when law = froude; "Reynolds:" k_v = 1/k_L when law = reynolds
       ; "geometric:" k_v = 1 when law = geometric
"#,
    inputs: &[
        Input::number("L_p", "L_p", Quantity::Length, "20", "m").positive(),
        Input::number("L_m", "L_m", Quantity::Length, "1", "m").positive(),
        Input::choice(
            "law",
            &["strain-rate", "froude", "reynolds", "geometric"],
            "strain-rate",
        ),
        Input::number("v_p", "v_0p", Quantity::Velocity, "10", "m/s").non_negative(),
    ],
    outputs: &[
        Output::number("k_L", "k_L", Quantity::Dimensionless, ""),
        Output::number("k_v", "k_v", Quantity::Dimensionless, ""),
        Output::number("k_t", "k_t", Quantity::Dimensionless, ""),
        Output::number("k_F", "k_F", Quantity::Dimensionless, ""),
        Output::number("k_E", "k_E", Quantity::Dimensionless, ""),
        Output::number("k_a", "k_a", Quantity::Dimensionless, ""),
        Output::number("v_m", "v_0m", Quantity::Velocity, "m/s"),
    ],
    plots: &[],
    presets: &[
        Preset {
            id: "building-1-20",
            values: "L_p=20&L_m=1&law=strain-rate&v_p=10",
        },
        Preset {
            id: "ship-froude",
            values: "L_p=100&L_m=4&law=froude&v_p=10",
        },
        Preset {
            id: "reynolds-1-20",
            values: "L_p=20&L_m=1&law=reynolds&v_p=10",
        },
        Preset {
            id: "geometric-1-20",
            values: "L_p=20&L_m=1&law=geometric&v_p=10",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let law = match values.choice("law")? {
        "froude" => Law::Froude,
        "reynolds" => Law::Reynolds,
        "geometric" => Law::Geometric,
        _ => Law::StrainRate,
    };
    let k = scale(values.num("L_p")?, values.num("L_m")?, law)?;
    let v_p = values.num("v_p")?;
    let v_m = k.velocity * v_p;
    if !v_m.is_finite() {
        return Err(crate::physics::similarity::SimilarityError::OutOfRange.into());
    }
    let mut out = Computed::default();
    out.num("k_L", k.length)
        .num("k_v", k.velocity)
        .num("k_t", k.time)
        .num("k_F", k.force)
        .num("k_E", k.energy)
        .num("k_a", k.acceleration)
        .num("v_m", v_m);
    // A full-size "model" (k_L = 1) is the prototype: nothing to warn of.
    if law == Law::StrainRate && k.length != 1.0 {
        out.note(key::NOTE_STRAIN_RATE, vec![]);
    }
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOTE_STRAIN_RATE = "scaling.note.strain_rate",
    }
}
