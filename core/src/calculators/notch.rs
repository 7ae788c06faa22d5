//! Sec. 5.7: a notch raises the stress α times and lowers the nominal
//! strength of a brittle part α times (Eqs. (5.20)–(5.21)).

use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::fracture::notch;
use crate::physics::reaches;
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "notch",
    chapter: 5,
    section: "5.7",
    formulas: r#"
(5.20) sigma_max = alpha*sigma_nom
(5.21) sigma_nom_fail = sigma_p/alpha
"#,
    inputs: &[
        Input::number("alpha", "α", Quantity::Dimensionless, "3", "").positive(),
        Input::number("sigma_nom", "σ_nom", Quantity::Pressure, "40", "MPa").non_negative(),
        Input::number("sigma_p", "σ_p", Quantity::Pressure, "100", "MPa").positive(),
    ],
    outputs: &[
        Output::number("sigma_max", "σ_max", Quantity::Pressure, "MPa"),
        Output::number("sigma_nom_fail", "σ_nom,fail", Quantity::Pressure, "MPa"),
        Output::text("fails", "σ_max ≥ σ_p"),
    ],
    plots: &[],
    presets: &[Preset {
        id: "hole",
        values: "alpha=3&sigma_nom=40 MPa&sigma_p=100 MPa",
    }],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let sigma_p = values.num("sigma_p")?;
    let n = notch(values.num("alpha")?, values.num("sigma_nom")?, sigma_p)?;
    let mut out = Computed::default();
    out.num("sigma_max", n.sigma_max)
        .num("sigma_nom_fail", n.sigma_nom_fail)
        .flag("fails", reaches(n.sigma_max, sigma_p));
    Ok(out)
}
