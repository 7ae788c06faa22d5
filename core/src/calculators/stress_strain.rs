//! Sec. 5.2: idealised stress–strain diagrams (Fig. 5.2, Eqs. (5.2)–(5.4))
//! and the strain energy absorbed up to a point.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::materials::Law;
use crate::plot::{sample, Axis, Fill, Marker, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "stress-strain",
    chapter: 5,
    section: "5.2",
    formulas: r#"
(5.2)  [model = bilinear] eps = sigma/E if sigma <= sigma_Y
       ; eps = eps_Y + (sigma - sigma_Y)/E_pl if sigma > sigma_Y
(5.3)  [model = power] eps = K*(sigma//MPa)^m if sigma > sigma_Y
(5.4)  [model = ideal] sigma = sigma_Y if eps > eps_Y; eps_Y = sigma_Y/E
()     w = int(sigma(epsilon), epsilon, 0, eps) ! plot; w_el = sigma^2/(2*E); w_pl = w - w_el
"#,
    inputs: &[
        Input::choice("model", &["bilinear", "power", "ideal"], "bilinear"),
        Input::number("E", "E", Quantity::Pressure, "210", "GPa").positive(),
        Input::number("sigma_Y", "σ_Y", Quantity::Pressure, "235", "MPa").positive(),
        Input::number("E_pl", "E′", Quantity::Pressure, "2", "GPa")
            .positive()
            .when("model", &["bilinear"]),
        Input::number("K", "K", Quantity::Dimensionless, "2.4e-14", "")
            .positive()
            .when("model", &["power"]),
        Input::number("m", "m", Quantity::Dimensionless, "4.5", "")
            .positive()
            .when("model", &["power"]),
        Input::choice("given", &["strain", "stress"], "strain"),
        Input::number("eps", "ε", Quantity::Dimensionless, "1", "%")
            .non_negative()
            .when("given", &["strain"]),
        Input::number("sigma", "σ", Quantity::Pressure, "250", "MPa")
            .non_negative()
            .when("given", &["stress"]),
    ],
    outputs: &[
        Output::number("sigma", "σ", Quantity::Pressure, "MPa"),
        Output::number("eps", "ε", Quantity::Dimensionless, "%"),
        Output::number("eps_Y", "ε_Y", Quantity::Dimensionless, "%"),
        Output::number("w", "w", Quantity::EnergyDensity, "MJ/m³"),
        Output::number("w_el", "w_el", Quantity::EnergyDensity, "MJ/m³"),
        Output::number("w_pl", "w_pl", Quantity::EnergyDensity, "MJ/m³"),
    ],
    plots: &["diagram"],
    presets: &[
        Preset {
            id: "bilinear-steel",
            values: "model=bilinear&E=210 GPa&sigma_Y=235 MPa&E_pl=2 GPa&given=strain&eps=1 %",
        },
        Preset {
            id: "power-steel",
            values:
                "model=power&E=210 GPa&sigma_Y=235 MPa&K=2.4e-14&m=4.5&given=stress&sigma=300 MPa",
        },
        Preset {
            id: "ideal-steel",
            values: "model=ideal&E=210 GPa&sigma_Y=235 MPa&given=strain&eps=2 %",
        },
        Preset {
            id: "elastic-steel",
            values:
                "model=bilinear&E=210 GPa&sigma_Y=235 MPa&E_pl=2 GPa&given=stress&sigma=200 MPa",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let (e, sigma_y) = (values.num("E")?, values.num("sigma_Y")?);
    let law = match values.choice("model")? {
        "power" => Law::Power {
            e,
            sigma_y,
            k: values.num("K")?,
            m: values.num("m")?,
        },
        "ideal" => Law::Ideal { e, sigma_y },
        _ => Law::Bilinear {
            e,
            sigma_y,
            e_pl: values.num("E_pl")?,
        },
    }
    .validated()?;
    let p = if values.choice("given")? == "stress" {
        law.at_stress(values.num("sigma")?)?
    } else {
        law.at_strain(values.num("eps")?)?
    };
    let mut out = Computed::default();
    out.num("sigma", p.sigma)
        .num("eps", p.eps)
        .num("eps_Y", p.eps_y)
        .num("w", p.w)
        .num("w_el", p.w_el)
        .num("w_pl", p.w_pl);

    if !values.wants_plots() {
        return Ok(out);
    }
    // The curve to well beyond the point and the yield strain; the energy
    // under it up to the point, split by the elastic unloading line.
    let eps_end = (1.4 * p.eps).max(3.0 * p.eps_y);
    let curve = sample(0.0, eps_end, 200, |x| law.stress(x));
    let eps_perm = (p.eps - p.sigma / law.e()).max(0.0);
    let mut under: Vec<(f64, f64)> = vec![(0.0, 0.0)];
    under.extend(sample(0.0, p.eps, 120, |x| law.stress(x)));
    let mut fills = Vec::new();
    if eps_perm > 0.0 {
        let mut plastic = under.clone();
        plastic.push((eps_perm, 0.0));
        plastic.push((0.0, 0.0));
        fills.push(Fill {
            label: Label::key(key::LEGEND_W_PL),
            points: plastic,
            color: 3,
        });
    }
    fills.push(Fill {
        label: key::LEGEND_W_EL.into(),
        points: vec![
            (eps_perm, 0.0),
            (p.eps, p.sigma),
            (p.eps, 0.0),
            (eps_perm, 0.0),
        ],
        color: 1,
    });
    let mut series = vec![Series::new(Label::key(key::LEGEND_CURVE), curve, 0).strong()];
    if eps_perm > 0.0 {
        series.push(
            Series::new(
                Label::key(key::LEGEND_UNLOADING),
                vec![(eps_perm, 0.0), (p.eps, p.sigma)],
                1,
            )
            .dashed(),
        );
    }
    out.plots.push(Plot {
        series,
        markers: vec![
            Marker {
                x: p.eps,
                y: p.sigma,
                label: Label::key(crate::plot::key::LEGEND_CURRENT),
            },
            Marker {
                x: p.eps_y,
                y: law.sigma_y(),
                label: "σ_Y".into(),
            },
        ],
        fills,
        ..Plot::new(
            "diagram",
            Axis::new("ε", Quantity::Dimensionless).unit("%"),
            Axis::new("σ", Quantity::Pressure).unit("MPa"),
        )
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_CURVE = "stress-strain.legend.curve",
        LEGEND_UNLOADING = "stress-strain.legend.unloading",
        LEGEND_W_EL = "stress-strain.legend.w_el",
        LEGEND_W_PL = "stress-strain.legend.w_pl",
    }
}
