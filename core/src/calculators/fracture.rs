//! Sec. 5.8: a crack in a brittle body; stress intensity, critical stress
//! and crack length, energy release rate (Eqs. (5.22)–(5.27), Table 5.2).

use crate::message::Label;
use crate::model::{
    Bound, CalcError, Calculator, Computed, Equation, Input, Output, Preset, Values,
};
use crate::physics::fracture::crack;
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "fracture",
    chapter: 5,
    section: "5.8",
    equations: &[
        Equation { number: "5.22–5.23", mathml: "<msub><mi>K</mi><mi>I</mi></msub><mo>=</mo><msub><mi>σ</mi><mtext>nom</mtext></msub><mi>Y</mi><msqrt><mi>l</mi></msqrt><mo>,</mo><mspace width=\"1em\"/><mtext>fracture if</mtext><mspace width=\"0.5em\"/><mi>K</mi><mo>≥</mo><msub><mi>K</mi><mi>C</mi></msub>" },
        Equation { number: "5.24*", mathml: "<msub><mi>σ</mi><mi>cr</mi></msub><mo>=</mo><mfrac><msub><mi>K</mi><mi>C</mi></msub><mrow><mi>Y</mi><msqrt><mi>l</mi></msqrt></mrow></mfrac>" },
        Equation { number: "5.25", mathml: "<msub><mi>l</mi><mi>cr</mi></msub><mo>=</mo><msup><mrow><mo>(</mo><mfrac><msub><mi>K</mi><mi>C</mi></msub><mrow><mi>Y</mi><msub><mi>σ</mi><mtext>nom</mtext></msub></mrow></mfrac><mo>)</mo></mrow><mn>2</mn></msup>" },
        Equation { number: "5.27", mathml: "<msub><mi>G</mi><mi>I</mi></msub><mo>=</mo><mfrac><msubsup><mi>K</mi><mi>I</mi><mn>2</mn></msubsup><mrow><mi>E</mi><mo>/</mo><mo>(</mo><mn>1</mn><mo>−</mo><msup><mi>ν</mi><mn>2</mn></msup><mo>)</mo></mrow></mfrac><mo>,</mo><mspace width=\"1em\"/><msub><mi>G</mi><mi>C</mi></msub><mo>=</mo><mfrac><msubsup><mi>K</mi><mi>C</mi><mn>2</mn></msubsup><mrow><mi>E</mi><mo>/</mo><mo>(</mo><mn>1</mn><mo>−</mo><msup><mi>ν</mi><mn>2</mn></msup><mo>)</mo></mrow></mfrac>" },
    ],
    inputs: &[
        Input::number("K_C", "K_C", Quantity::StressIntensity, "30", "MPa·√m").positive(),
        Input::number("Y", "Y", Quantity::Dimensionless, "1.98", "").positive(),
        Input::number("sigma", "σ", Quantity::Pressure, "200", "MPa").positive(),
        Input::number("l", "l", Quantity::Length, "5", "mm").positive(),
        Input::number("E", "E", Quantity::Pressure, "210", "GPa").positive(),
        Input::number("nu", "ν", Quantity::Dimensionless, "0.3", "").bounds(Bound::Inclusive(0.0), Bound::Inclusive(0.5)),
    ],
    outputs: &[
        Output::number("K_I", "K_I", Quantity::StressIntensity, "MPa·√m"),
        Output::text("fails", "K_I ≥ K_C"),
        Output::number("safety_factor", "K_C/K_I", Quantity::Dimensionless, ""),
        Output::number("sigma_cr", "σ_cr", Quantity::Pressure, "MPa"),
        Output::number("l_cr", "l_cr", Quantity::Length, "mm"),
        Output::number("G_I", "G_I", Quantity::EnergyPerArea, "J/m²"),
        Output::number("G_C", "G_C", Quantity::EnergyPerArea, "J/m²"),
    ],
    plots: &["critical"],
    presets: &[
        Preset { id: "steel", values: "K_C=30 MPa·√m&E=210 GPa&nu=0.3&sigma=200 MPa&l=5 mm&Y=1.98" },
        Preset { id: "cast-iron", values: "K_C=10 MPa·√m&E=110 GPa&nu=0.26&sigma=100 MPa&l=5 mm&Y=1.98" },
        Preset { id: "ceramics", values: "K_C=4 MPa·√m&E=380 GPa&nu=0.22&sigma=200 MPa&l=0.1 mm&Y=1.98" },
        Preset { id: "glass", values: "K_C=0.75 MPa·√m&E=70 GPa&nu=0.22&sigma=50 MPa&l=0.05 mm&Y=1.98" },
        Preset { id: "epoxy", values: "K_C=0.5 MPa·√m&E=3 GPa&nu=0.35&sigma=20 MPa&l=0.5 mm&Y=1.98" },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let (k_c, y, sigma, l) = (
        values.num("K_C")?,
        values.num("Y")?,
        values.num("sigma")?,
        values.num("l")?,
    );
    let c = crack(k_c, y, sigma, l, values.num("E")?, values.num("nu")?)?;
    let mut out = Computed::default();
    out.num("K_I", c.k_i)
        .flag("fails", c.fails)
        .num("safety_factor", c.safety_factor)
        .num("sigma_cr", c.sigma_cr)
        .num("l_cr", c.l_cr)
        .num("G_I", c.g_i)
        .num("G_C", c.g_c);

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
