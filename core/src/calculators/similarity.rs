//! Sec. 8.6 "Examples of similarity numbers": the value of one number from
//! its quantities, with the regime it usually indicates.

use crate::model::{CalcError, Calculator, Computed, Equation, Input, Output, Preset, Values};
use crate::physics::similarity::{regime, value, Number, Quantities};
use crate::units::Quantity;

const WITH_U: &[&str] = &["Re", "Fr", "Eu", "Pe", "St"];
const WITH_D: &[&str] = &["Re", "Fr", "Ga", "Nu", "Pe", "St", "Fo"];
const WITH_NU: &[&str] = &["Re", "Ga", "Pr"];
const WITH_G: &[&str] = &["Fr", "Ga"];
const WITH_A: &[&str] = &["Pe", "Pr", "Fo"];

pub static CALCULATOR: Calculator = Calculator {
    id: "similarity",
    chapter: 8,
    section: "8.6",
    equations: &[
        Equation { number: "", mathml: "<mi>Re</mi><mo>=</mo><mfrac><mrow><mi>u</mi><mi>d</mi><mi>ρ</mi></mrow><mi>η</mi></mfrac><mo>=</mo><mfrac><mrow><mi>u</mi><mi>d</mi></mrow><mi>ν</mi></mfrac><mo>,</mo><mspace width=\"1em\"/><mi>Fr</mi><mo>=</mo><mfrac><msup><mi>u</mi><mn>2</mn></msup><mrow><mi>g</mi><mi>d</mi></mrow></mfrac><mo>,</mo><mspace width=\"1em\"/><mi>Eu</mi><mo>=</mo><mfrac><mrow><mi>Δ</mi><mi>p</mi></mrow><mrow><mi>ρ</mi><msup><mi>u</mi><mn>2</mn></msup></mrow></mfrac>" },
        Equation { number: "", mathml: "<mi>Ga</mi><mo>=</mo><mfrac><mrow><mi>g</mi><msup><mi>d</mi><mn>3</mn></msup></mrow><msup><mi>ν</mi><mn>2</mn></msup></mfrac><mo>,</mo><mspace width=\"1em\"/><mi>Nu</mi><mo>=</mo><mfrac><mrow><mi>α</mi><mi>d</mi></mrow><mi>λ</mi></mfrac><mo>,</mo><mspace width=\"1em\"/><mi>Pe</mi><mo>=</mo><mfrac><mrow><mi>u</mi><mi>d</mi></mrow><mi>a</mi></mfrac>" },
        Equation { number: "", mathml: "<mi>Pr</mi><mo>=</mo><mfrac><mi>ν</mi><mi>a</mi></mfrac><mo>,</mo><mspace width=\"1em\"/><mi>Stk</mi><mo>=</mo><mfrac><mrow><mi>u</mi><mi>t</mi></mrow><mi>d</mi></mfrac><mo>,</mo><mspace width=\"1em\"/><mi>Fo</mi><mo>=</mo><mfrac><mrow><mi>a</mi><mi>τ</mi></mrow><msup><mi>d</mi><mn>2</mn></msup></mfrac>" },
    ],
    inputs: &[
        Input::choice("number", &["Re", "Fr", "Eu", "Ga", "Nu", "Pe", "Pr", "St", "Fo"], "Re"),
        Input::number("u", "u", Quantity::Velocity, "1", "m/s").positive().when("number", WITH_U),
        Input::number("d", "d", Quantity::Length, "50", "mm").positive().when("number", WITH_D),
        Input::number("nu", "ν", Quantity::Diffusivity, "1", "mm²/s").positive().when("number", WITH_NU),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²").positive().when("number", WITH_G),
        Input::number("dp", "Δp", Quantity::Pressure, "10", "kPa").when("number", &["Eu"]),
        Input::number("rho", "ρ", Quantity::Density, "1000", "kg/m³").positive().when("number", &["Eu"]),
        Input::number("alpha", "α", Quantity::HeatTransfer, "100", "W/(m²·K)").positive().when("number", &["Nu"]),
        Input::number("lambda", "λ", Quantity::Conductivity, "0.6", "W/(m·K)").positive().when("number", &["Nu"]),
        Input::number("a", "a", Quantity::Diffusivity, "0.143", "mm²/s").positive().when("number", WITH_A),
        Input::number("tau", "τ", Quantity::Time, "60", "s").positive().when("number", &["Fo"]),
        Input::number("t", "t", Quantity::Time, "1", "ms").positive().when("number", &["St"]),
    ],
    outputs: &[
        Output::number("value", "Π", Quantity::Dimensionless, ""),
        Output::text("formula", ""),
        Output::text("regime", ""),
    ],
    plots: &[],
    presets: &[
        Preset { id: "water-pipe", values: "number=Re&u=1&d=50&nu=1" },
        Preset { id: "water-prandtl", values: "number=Pr&nu=1&a=0.143" },
    ],
    compute,
};

fn number_of(id: &str) -> Number {
    match id {
        "Fr" => Number::Froude,
        "Eu" => Number::Euler,
        "Ga" => Number::Galilei,
        "Nu" => Number::Nusselt,
        "Pe" => Number::Peclet,
        "Pr" => Number::Prandtl,
        "St" => Number::Stokes,
        "Fo" => Number::Fourier,
        _ => Number::Reynolds,
    }
}

fn formula(number: Number) -> &'static str {
    match number {
        Number::Reynolds => "Re = u·d/ν",
        Number::Froude => "Fr = u²/(g·d)",
        Number::Euler => "Eu = Δp/(ρ·u²)",
        Number::Galilei => "Ga = g·d³/ν²",
        Number::Nusselt => "Nu = α·d/λ",
        Number::Peclet => "Pe = u·d/a",
        Number::Prandtl => "Pr = ν/a",
        Number::Stokes => "Stk = u·t/d",
        Number::Fourier => "Fo = a·τ/d²",
    }
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let number = number_of(values.choice("number")?);
    // Only the quantities of the chosen number are active; the rest stay 0.
    let read = |id: &'static str| values.num(id).unwrap_or(0.0);
    let quantities = Quantities {
        u: read("u"),
        d: read("d"),
        nu: read("nu"),
        g: read("g"),
        dp: read("dp"),
        rho: read("rho"),
        alpha: read("alpha"),
        lambda: read("lambda"),
        a: read("a"),
        tau: read("tau"),
        t: read("t"),
    };
    let result = value(number, &quantities)?;
    let mut out = Computed::default();
    out.num("value", result).word("formula", formula(number));
    if let Some(id) = regime(number, result) {
        out.word("regime", id);
    }
    Ok(out)
}
