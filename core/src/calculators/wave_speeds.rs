//! Secs. 3.1, 3.3, 3.4: speeds of elastic and plastic waves, the stress of
//! the first instant of an impact and the transit times of a bar.

use crate::message::{message, Label};
use crate::model::{Bound, CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::waves::{c1_over_c, wave_speeds};
use crate::plot::{sample, Axis, Marker, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "wave-speeds",
    chapter: 3,
    section: "3.1, 3.3–3.4",
    formulas: r#"
(3.3)  c = sqrt(E/rho)
(3.4)  sigma0 = E*v0/c = v0*sqrt(E*rho)
(3.5)  Delta_t[µs] = L//c
(3.10) c1 = sqrt(E*(1 - mu)/((1 + mu)*(1 - 2*mu)*rho))
(3.11) c2 = sqrt(G/rho) when shear = given; c2 = sqrt(E/(2*(1 + mu)*rho)) when shear = from-mu
(3.12) c_pl = sqrt(E_pl/rho)
"#,
    inputs: &[
        Input::number("E", "E", Quantity::Pressure, "210", "GPa").positive(),
        Input::number("rho", "ρ", Quantity::Density, "7850", "kg/m³").positive(),
        Input::number("mu", "μ", Quantity::Dimensionless, "0.3", "")
            .bounds(Bound::Exclusive(-1.0), Bound::Exclusive(0.5)),
        Input::choice("shear", &["from-mu", "given"], "from-mu"),
        Input::number("G", "G", Quantity::Pressure, "80", "GPa")
            .positive()
            .when("shear", &["given"]),
        Input::number("E_pl", "E_pl", Quantity::Pressure, "2.1", "GPa").non_negative(),
        Input::number("v0", "v₀", Quantity::Velocity, "1", "m/s").non_negative(),
        Input::number("L", "L", Quantity::Length, "1", "m").positive(),
    ],
    outputs: &[
        Output::number("c", "c", Quantity::Velocity, "m/s"),
        Output::number("c1", "c_1", Quantity::Velocity, "m/s"),
        Output::number("c1_over_c", "c_1/c", Quantity::Dimensionless, ""),
        Output::number("c2", "c_2", Quantity::Velocity, "m/s"),
        Output::number("c_pl", "c_pl", Quantity::Velocity, "m/s"),
        Output::number("sigma0", "σ_0", Quantity::Pressure, "MPa"),
        Output::number("transit_time", "L/c", Quantity::Time, "µs"),
        Output::number("round_trip_time", "2L/c", Quantity::Time, "µs"),
    ],
    plots: &["c1-over-c"],
    presets: &[
        Preset {
            id: "steel",
            values: "E=210 GPa&rho=7850&mu=0.3&E_pl=2.1 GPa&L=1",
        },
        Preset {
            id: "concrete",
            values: "E=44 GPa&rho=1950&mu=0.2&E_pl=0&L=1",
        },
        Preset {
            id: "aluminium",
            values: "E=70 GPa&rho=2700&mu=0.33&E_pl=0.7 GPa&L=1",
        },
        Preset {
            id: "mu-0.45",
            values: "E=210 GPa&rho=7850&mu=0.45&E_pl=2.1 GPa&L=1",
        },
        Preset {
            id: "steel-g",
            values: "E=210 GPa&rho=7850&mu=0.3&shear=given&G=81 GPa&E_pl=2.1 GPa&L=1",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let mu = values.num("mu")?;
    let g = if values.choice("shear")? == "given" {
        Some(values.num("G")?)
    } else {
        None
    };
    let w = wave_speeds(
        values.num("E")?,
        values.num("rho")?,
        mu,
        g,
        values.num("E_pl")?,
        values.num("v0")?,
        values.num("L")?,
    )?;
    let mut out = Computed::default();
    out.num("c", w.c)
        .num("c1", w.c1)
        .num("c1_over_c", w.c1_over_c)
        .num("c2", w.c2)
        .num("c_pl", w.c_pl)
        .num("sigma0", w.sigma0)
        .num("transit_time", w.transit_time)
        .num("round_trip_time", w.round_trip_time);

    if !values.wants_plots() {
        return Ok(out);
    }
    // c₁/c grows without bound at μ → 0.5; the axis stops where it is 3.
    let mu_end = 0.48_f64.max(mu);
    // From 0, or from an auxetic μ < 0 with a margin that stays above −1.
    let mu_start = (mu - 0.05 * (mu_end - mu)).max(0.5 * (mu - 1.0)).min(0.0);
    let ratio = |m: f64| c1_over_c(m).unwrap_or(f64::NAN);
    let shear = |m: f64| (1.0 / (2.0 * (1.0 + m))).sqrt();
    out.plots.push(Plot {
        series: vec![
            Series::new("c₁/c", sample(mu_start, mu_end, 240, ratio), 0).strong(),
            Series::new("c₂/c", sample(mu_start, mu_end, 60, shear), 2).faint(),
        ],
        markers: vec![
            Marker {
                x: mu,
                y: w.c1_over_c,
                label: Label::Text(message!(crate::plot::key::LEGEND_EQUALS, "μ", mu)),
            },
            Marker {
                x: mu,
                y: w.c2 / w.c,
                label: Label::default(),
            },
        ],
        ..Plot::new(
            "c1-over-c",
            Axis::new("μ", Quantity::Dimensionless),
            Axis::new("c₁/c, c₂/c", Quantity::Dimensionless),
        )
    });
    Ok(out)
}
