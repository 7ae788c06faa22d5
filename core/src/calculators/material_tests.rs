//! Sec. 5.2: ductility, contraction and notch toughness from the tensile and
//! the pendulum impact test (Eqs. (5.5)–(5.7)), with the demands quoted there.

use crate::message::message;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::materials::{material_tests, DUCTILITY_DEMANDED, STRENGTH_RATIO_DEMANDED};
use crate::physics::{positive, reaches};
use crate::units::{measure, Quantity};

pub static CALCULATOR: Calculator = Calculator {
    id: "material-tests",
    chapter: 5,
    section: "5.2",
    formulas: r#"
(5.5) A = (Lu - L0)/L0
(5.6) Z = (S0 - Su)/S0
(5.7) KC = K/S_notch
"#,
    inputs: &[
        Input::number("L0", "L_0", Quantity::Length, "50", "mm").positive(),
        Input::number("Lu", "L_u", Quantity::Length, "63", "mm").positive(),
        Input::number("S0", "S_0", Quantity::Area, "78.54", "mm²").positive(),
        Input::number("Su", "S_u", Quantity::Area, "35", "mm²").non_negative(),
        Input::number("K", "K", Quantity::Energy, "150", "J").non_negative(),
        Input::number("S_notch", "S_0,notch", Quantity::Area, "0.8", "cm²").positive(),
        Input::number("sigma_Y", "σ_Y", Quantity::Pressure, "235", "MPa").positive(),
        Input::number("sigma_p", "σ_p", Quantity::Pressure, "360", "MPa").positive(),
    ],
    outputs: &[
        Output::number("A", "A", Quantity::Dimensionless, "%"),
        Output::text("ductility_ok", "A ≥ 15 %"),
        Output::number("Z", "Z", Quantity::Dimensionless, "%"),
        Output::number("KC", "KC", Quantity::EnergyPerArea, "J/cm²"),
        Output::number("strength_ratio", "σ_p/σ_Y", Quantity::Dimensionless, ""),
        Output::text("strength_ok", "σ_p ≥ 1.2 σ_Y"),
    ],
    plots: &[],
    presets: &[
        Preset { id: "s235", values: "L0=50 mm&Lu=63 mm&S0=78.54 mm²&Su=35 mm²&K=150 J&S_notch=0.8 cm²&sigma_Y=235 MPa&sigma_p=360 MPa" },
        Preset { id: "brittle", values: "L0=50 mm&Lu=53 mm&S0=78.54 mm²&Su=74 mm²&K=8 J&S_notch=0.8 cm²&sigma_Y=900 MPa&sigma_p=1000 MPa" },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let t = material_tests(
        values.num("L0")?,
        values.num("Lu")?,
        values.num("S0")?,
        values.num("Su")?,
        values.num("K")?,
        values.num("S_notch")?,
    )?;
    let ratio = crate::physics::finite(
        "sigma_p",
        positive("sigma_p", values.num("sigma_p")?)? / positive("sigma_Y", values.num("sigma_Y")?)?,
    )?;
    // The ultimate strength is the largest stress of the test, so never
    // below the stress at which the bar yielded.
    if ratio < 1.0 {
        return Err(CalcError::new(
            Some("sigma_p"),
            message!(key::ERROR_MATERIALS_ULTIMATE_BELOW_YIELD),
        ));
    }
    let mut out = Computed::default();
    out.num("A", t.a)
        .flag("ductility_ok", reaches(t.a, DUCTILITY_DEMANDED))
        .num("Z", t.z)
        .num("KC", t.kc)
        .num("strength_ratio", ratio)
        .flag("strength_ok", reaches(ratio, STRENGTH_RATIO_DEMANDED));
    // The 15 % demand is on A₅, measured on the short proportional bar
    // L0 = 5.65 √S0 (five diameters); a longer gauge gives a smaller A.
    let (l0, s0) = (values.num("L0")?, values.num("S0")?);
    let proportional = 5.65 * s0.sqrt();
    if (l0 / proportional - 1.0).abs() > 0.02 {
        out.note(
            key::NOTE_NOT_PROPORTIONAL,
            vec![
                measure(proportional, Quantity::Length, "mm"),
                measure(l0, Quantity::Length, "mm"),
            ],
        );
    }
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        ERROR_MATERIALS_ULTIMATE_BELOW_YIELD = "error.materials.ultimate_below_yield",
        NOTE_NOT_PROPORTIONAL = "material-tests.note.not_proportional",
    }
}
