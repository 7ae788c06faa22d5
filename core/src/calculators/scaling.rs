//! Sec. 8.2 and 8.4: scale factors between a model and its prototype for the
//! similarity law that is kept (Eq. 8.10 for the strain rate).

use crate::model::{CalcError, Calculator, Computed, Equation, Input, Output, Preset, Values};
use crate::physics::similarity::{scale, Law};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "scaling",
    chapter: 8,
    section: "8.2, 8.4",
    equations: &[
        Equation { number: "8.10", mathml: "<mfrac><msub><mi>v</mi><mrow><mn>0</mn><mi>m</mi></mrow></msub><msub><mi>v</mi><mrow><mn>0</mn><mi>p</mi></mrow></msub></mfrac><mo>=</mo><mfrac><msub><mi>L</mi><mi>m</mi></msub><msub><mi>L</mi><mi>p</mi></msub></mfrac>" },
        Equation { number: "", mathml: "<msub><mi>k</mi><mi>L</mi></msub><mo>=</mo><mfrac><msub><mi>L</mi><mi>m</mi></msub><msub><mi>L</mi><mi>p</mi></msub></mfrac><mo>,</mo><mspace width=\"1em\"/><msub><mi>k</mi><mi>t</mi></msub><mo>=</mo><mfrac><msub><mi>k</mi><mi>L</mi></msub><msub><mi>k</mi><mi>v</mi></msub></mfrac><mo>,</mo><mspace width=\"1em\"/><msub><mi>k</mi><mi>a</mi></msub><mo>=</mo><mfrac><msub><mi>k</mi><mi>v</mi></msub><msub><mi>k</mi><mi>t</mi></msub></mfrac><mo>,</mo><mspace width=\"1em\"/><msub><mi>k</mi><mi>F</mi></msub><mo>=</mo><msubsup><mi>k</mi><mi>L</mi><mn>2</mn></msubsup><msubsup><mi>k</mi><mi>v</mi><mn>2</mn></msubsup><mo>,</mo><mspace width=\"1em\"/><msub><mi>k</mi><mi>E</mi></msub><mo>=</mo><msubsup><mi>k</mi><mi>L</mi><mn>3</mn></msubsup><msubsup><mi>k</mi><mi>v</mi><mn>2</mn></msubsup>" },
        Equation { number: "", mathml: "<mtext>Froude:</mtext><mspace width=\"0.5em\"/><msub><mi>k</mi><mi>v</mi></msub><mo>=</mo><msqrt><msub><mi>k</mi><mi>L</mi></msub></msqrt><mo>,</mo><mspace width=\"1em\"/><mtext>Reynolds:</mtext><mspace width=\"0.5em\"/><msub><mi>k</mi><mi>v</mi></msub><mo>=</mo><mn>1</mn><mo>/</mo><msub><mi>k</mi><mi>L</mi></msub><mo>,</mo><mspace width=\"1em\"/><mtext>geometric:</mtext><mspace width=\"0.5em\"/><msub><mi>k</mi><mi>v</mi></msub><mo>=</mo><mn>1</mn>" },
    ],
    inputs: &[
        Input::number("L_p", "L_p", Quantity::Length, "20", "m").positive(),
        Input::number("L_m", "L_m", Quantity::Length, "1", "m").positive(),
        Input::choice("law", &["strain-rate", "froude", "reynolds", "geometric"], "strain-rate"),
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
        Preset { id: "building-1-20", values: "L_p=20&L_m=1&law=strain-rate&v_p=10" },
        Preset { id: "ship-froude", values: "L_p=100&L_m=4&law=froude&v_p=10" },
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
