//! Sec. 8.6 "Examples of similarity numbers": the value of one number from
//! its quantities, with the regime it usually indicates.

use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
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
    formulas: r#"
()     Re = value = u*d/nu when number = Re; Fr = value = u^2/(g*d) when number = Fr
       ; Eu = value = dp/(rho*u^2) when number = Eu
()     Ga = value = g*d^3/nu^2 when number = Ga; Nu = value = alpha*d/lambda when number = Nu
       ; Pe = value = u*d/a when number = Pe
()     Pr = value = nu/a when number = Pr; Stk = value = u*t/d when number = St
       ; Fo = value = a*tau/d^2 when number = Fo
"#,
    inputs: &[
        Input::choice(
            "number",
            &["Re", "Fr", "Eu", "Ga", "Nu", "Pe", "Pr", "St", "Fo"],
            "Re",
        ),
        Input::number("u", "u", Quantity::Velocity, "1", "m/s")
            .positive()
            .when("number", WITH_U),
        Input::number("d", "d", Quantity::Length, "50", "mm")
            .positive()
            .when("number", WITH_D),
        Input::number("nu", "ν", Quantity::Diffusivity, "1", "mm²/s")
            .positive()
            .when("number", WITH_NU),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²")
            .positive()
            .when("number", WITH_G),
        Input::number("dp", "Δp", Quantity::Pressure, "10", "kPa").when("number", &["Eu"]),
        Input::number("rho", "ρ", Quantity::Density, "1000", "kg/m³")
            .positive()
            .when("number", &["Eu"]),
        Input::number("alpha", "α", Quantity::HeatTransfer, "100", "W/(m²·K)")
            .positive()
            .when("number", &["Nu"]),
        Input::number("lambda", "λ", Quantity::Conductivity, "0.6", "W/(m·K)")
            .positive()
            .when("number", &["Nu"]),
        Input::number("a", "a", Quantity::Diffusivity, "0.143", "mm²/s")
            .positive()
            .when("number", WITH_A),
        Input::number("tau", "τ", Quantity::Time, "60", "s")
            .positive()
            .when("number", &["Fo"]),
        Input::number("t", "t", Quantity::Time, "1", "ms")
            .positive()
            .when("number", &["St"]),
    ],
    outputs: &[
        Output::number("value", "Π", Quantity::Dimensionless, ""),
        Output::text("formula", ""),
        Output::text("regime", ""),
    ],
    plots: &[],
    presets: &[
        Preset {
            id: "water-pipe",
            values: "number=Re&u=1&d=50&nu=1",
        },
        Preset {
            id: "water-prandtl",
            values: "number=Pr&nu=1&a=0.143",
        },
        Preset {
            id: "water-froude",
            values: "number=Fr&u=1&d=50&g=9.81",
        },
        Preset {
            id: "water-euler",
            values: "number=Eu&dp=10 kPa&rho=1000&u=1",
        },
        Preset {
            id: "water-galilei",
            values: "number=Ga&g=9.81&d=50&nu=1",
        },
        Preset {
            id: "water-nusselt",
            values: "number=Nu&alpha=100&d=50&lambda=0.6",
        },
        Preset {
            id: "water-peclet",
            values: "number=Pe&u=1&d=50&a=0.143",
        },
        Preset {
            id: "stokes",
            values: "number=St&u=1&t=1 ms&d=50",
        },
        Preset {
            id: "water-fourier",
            values: "number=Fo&a=0.143&tau=60&d=50",
        },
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
