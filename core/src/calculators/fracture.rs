//! Sec. 5.8: a crack in a brittle body; stress intensity, critical stress
//! and crack length, energy release rate (Eqs. (5.22)–(5.27), Table 5.2).

use crate::message::Label;
use crate::model::{Bound, CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::fracture::{breakage, crack, toughness_of_energy};
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "fracture",
    chapter: 5,
    section: "5.8",
    formulas: r#"
(5.22–5.23) K_I = sigma*Y*sqrt(l); "fracture if K ≥ K_C:"; safety_factor = K_C/K_I when toughness = K_C
            ; safety_factor = K_C_of_Gamma/K_I when toughness = Gamma
(5.24*)     sigma_cr = K_C/(Y*sqrt(l)) when toughness = K_C; sigma_cr = K_C_of_Gamma/(Y*sqrt(l)) when toughness = Gamma
(5.25)      l_cr = (K_C/(Y*sigma))^2 when toughness = K_C; l_cr = (K_C_of_Gamma/(Y*sigma))^2 when toughness = Gamma
(5.26)      "G ≥ Γ:" G_C = Gamma when toughness = Gamma; K_C_of_Gamma = sqrt(Gamma*E/(1 - nu^2)) when toughness = Gamma
()          "complete fracture only if W_imp > Γ S:" W_fracture = G_C*S; A_max = W_imp//G_C
(5.27)      G_I = K_I^2/(E//(1 - nu^2)); G_C = K_C^2/(E//(1 - nu^2)) when toughness = K_C
"#,
    inputs: &[
        Input::choice("toughness", &["K_C", "Gamma"], "K_C"),
        Input::number("K_C", "K_C", Quantity::StressIntensity, "30", "MPa·√m").positive().when("toughness", &["K_C"]),
        Input::number("Gamma", "Γ", Quantity::EnergyPerArea, "3900", "J/m²").positive().when("toughness", &["Gamma"]),
        Input::number("Y", "Y", Quantity::Dimensionless, "1.98", "").positive(),
        Input::number("sigma", "σ", Quantity::Pressure, "200", "MPa").positive(),
        Input::number("l", "l", Quantity::Length, "5", "mm").positive(),
        Input::number("E", "E", Quantity::Pressure, "210", "GPa").positive(),
        Input::number("nu", "ν", Quantity::Dimensionless, "0.3", "").bounds(Bound::Inclusive(0.0), Bound::Inclusive(0.5)),
        Input::number("W_imp", "W_imp", Quantity::Energy, "10", "J").positive(),
        Input::number("S", "S", Quantity::Area, "10", "cm²").positive(),
    ],
    outputs: &[
        Output::number("K_I", "K_I", Quantity::StressIntensity, "MPa·√m"),
        Output::text("fails", "K_I ≥ K_C"),
        Output::number("safety_factor", "K_C/K_I", Quantity::Dimensionless, ""),
        Output::number("sigma_cr", "σ_cr", Quantity::Pressure, "MPa"),
        Output::number("l_cr", "l_cr", Quantity::Length, "mm"),
        Output::number("G_I", "G_I", Quantity::EnergyPerArea, "J/m²"),
        Output::number("G_C", "G_C", Quantity::EnergyPerArea, "J/m²"),
        Output::number("K_C_of_Gamma", "K_C", Quantity::StressIntensity, "MPa·√m"),
        Output::text("fails_energy", "G_I ≥ Γ"),
        Output::number("W_fracture", "Γ·S", Quantity::Energy, "J"),
        Output::text("breaks_through", "W_imp > Γ·S"),
        Output::number("A_max", "W_imp/Γ", Quantity::Area, "mm²"),
    ],
    plots: &["critical"],
    presets: &[
        Preset { id: "steel", values: "K_C=30 MPa·√m&E=210 GPa&nu=0.3&sigma=200 MPa&l=5 mm&Y=1.98" },
        Preset { id: "cast-iron", values: "K_C=10 MPa·√m&E=110 GPa&nu=0.26&sigma=100 MPa&l=5 mm&Y=1.98" },
        Preset { id: "ceramics", values: "K_C=4 MPa·√m&E=380 GPa&nu=0.22&sigma=200 MPa&l=0.1 mm&Y=1.98" },
        Preset { id: "glass", values: "K_C=0.75 MPa·√m&E=70 GPa&nu=0.22&sigma=50 MPa&l=0.05 mm&Y=1.98" },
        Preset { id: "epoxy", values: "K_C=0.5 MPa·√m&E=3 GPa&nu=0.35&sigma=20 MPa&l=0.5 mm&Y=1.98" },
        Preset { id: "glass-pane", values: "toughness=Gamma&Gamma=8 J/m²&E=70 GPa&nu=0.22&sigma=50 MPa&l=0.05 mm&Y=1.98&W_imp=0.25 J&S=4 cm²" },
        Preset { id: "steel-bar", values: "toughness=Gamma&Gamma=20000 J/m²&E=210 GPa&nu=0.3&sigma=200 MPa&l=5 mm&Y=1.98&W_imp=50 J&S=50 cm²" },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let (y, sigma, l, e, nu) = (
        values.num("Y")?,
        values.num("sigma")?,
        values.num("l")?,
        values.num("E")?,
        values.num("nu")?,
    );
    // The toughness as given, or from the fracture energy by (5.27).
    let by_energy = values.choice("toughness")? == "Gamma";
    let k_c = if by_energy {
        toughness_of_energy(values.num("Gamma")?, e, nu)?
    } else {
        values.num("K_C")?
    };
    let c = crack(k_c, y, sigma, l, e, nu)?;
    let gamma = if by_energy {
        values.num("Gamma")?
    } else {
        c.g_c
    };
    let b = breakage(gamma, values.num("S")?, values.num("W_imp")?)?;
    let mut out = Computed::default();
    out.num("K_I", c.k_i)
        .flag("fails", c.fails)
        .num("safety_factor", c.safety_factor)
        .num("sigma_cr", c.sigma_cr)
        .num("l_cr", c.l_cr)
        .num("G_I", c.g_i)
        .num("G_C", gamma);
    if by_energy {
        out.num("K_C_of_Gamma", k_c);
    }
    // (5.26): G_I ≥ Γ, the same verdict as K_I ≥ K_C by (5.27).
    out.flag("fails_energy", c.fails)
        .num("W_fracture", b.w_fracture)
        .word(
            "breaks_through",
            if b.through {
                "energy-suffices"
            } else {
                "energy-short"
            },
        )
        .num("A_max", b.area_max);

    if !values.wants_plots() {
        return Ok(out);
    }
    // σ_cr(l) = K_C/(Y √l) is a straight line of slope −1/2 on log–log
    // axes; a decade either side of the crack and of the critical crack.
    let l_lo = 0.1 * l.min(c.l_cr);
    let l_hi = 10.0 * l.max(c.l_cr);
    let curve: Vec<(f64, f64)> = (0..=100)
        .map(|i| l_lo * (l_hi / l_lo).powf(f64::from(i) / 100.0))
        .map(|x| (x, k_c / (y * x.sqrt())))
        .collect();
    out.plots.push(Plot {
        series: vec![
            Series::new(Label::key(key::LEGEND_CRITICAL), curve, 0).strong(),
            Series::new(
                Label::key(key::LEGEND_STRESS),
                vec![(l_lo, sigma), (l_hi, sigma)],
                1,
            )
            .dashed(),
        ],
        markers: vec![
            Marker {
                x: l,
                y: sigma,
                label: Label::key(crate::plot::key::LEGEND_CURRENT),
            },
            Marker {
                x: c.l_cr,
                y: sigma,
                label: "l_cr".into(),
            },
        ],
        x_log: true,
        y_log: true,
        ..Plot::new(
            "critical",
            Axis::new("l", Quantity::Length),
            Axis::new("σ", Quantity::Pressure).unit("MPa"),
        )
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_CRITICAL = "fracture.legend.critical",
        LEGEND_STRESS = "fracture.legend.stress",
    }
}
