//! Sec. 6.2: a zig-zag bar loaded along its length, bent at the folds.

use crate::calculators::ring::{section, SECTIONS};
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::rings::ZigZag;
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "zigzag",
    chapter: 6,
    section: "6.2",
    formulas: r#"
(6.12)     M = F*a
(6.4, 6.7) M_Y = sigma_Y*Z; M_pl = sigma_Y*Z_pl; M_final = M_pl*sqrt(2)
"#,
    inputs: &[
        Input::number("F", "F", Quantity::Force, "50", "N").non_negative(),
        Input::number("a", "a", Quantity::Length, "20", "mm").positive(),
        Input::number("sigma_Y", "σ_Y", Quantity::Pressure, "250", "MPa").positive(),
        Input::choice("section", SECTIONS, "rectangle"),
        Input::number("b", "b", Quantity::Length, "10", "mm")
            .positive()
            .when("section", &["rectangle"]),
        Input::number("h", "h", Quantity::Length, "2", "mm")
            .positive()
            .when("section", &["rectangle"]),
        Input::number("d", "d", Quantity::Length, "3", "mm")
            .positive()
            .when("section", &["round"]),
        Input::number("Z", "Z", Quantity::Volume, "6.67", "mm³")
            .positive()
            .when("section", &["moduli"]),
        Input::number("Z_pl", "Z_pl", Quantity::Volume, "10", "mm³")
            .positive()
            .when("section", &["moduli"]),
    ],
    outputs: &[
        Output::number("M", "M", Quantity::Moment, "N·m"),
        Output::number("sigma", "σ = M/Z", Quantity::Pressure, "MPa"),
        Output::number("Z", "Z", Quantity::Volume, "mm³"),
        Output::number("Z_pl", "Z_pl", Quantity::Volume, "mm³"),
        Output::number("M_Y", "M_Y", Quantity::Moment, "N·m"),
        Output::number("F_Y", "F_Y", Quantity::Force, "N"),
        Output::number("M_pl", "M_pl", Quantity::Moment, "N·m"),
        Output::number("F_pl", "F_pl", Quantity::Force, "N"),
        Output::number("M_final", "M_pl√2", Quantity::Moment, "N·m"),
        Output::number("F_final", "F_final", Quantity::Force, "N"),
    ],
    plots: &["moment"],
    presets: &[
        Preset {
            id: "strip",
            values: "section=rectangle&b=10 mm&h=2 mm&a=20 mm&sigma_Y=250 MPa&F=50 N",
        },
        Preset {
            id: "wire",
            values: "section=round&d=3 mm&a=15 mm&sigma_Y=400 MPa&F=50 N",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    crate::calculators::representable::representable(results(values)?)
}

fn results(values: &Values) -> Result<Computed, CalcError> {
    let force = values.num("F")?;
    let bar = ZigZag::new(values.num("a")?, section(values)?, values.num("sigma_Y")?)?;
    let mut out = Computed::default();
    out.num("M", bar.moment(force))
        .num("sigma", bar.moment(force) / bar.z)
        .num("Z", bar.z)
        .num("Z_pl", bar.z_pl)
        .num("M_Y", bar.sigma_y * bar.z)
        .num("F_Y", bar.f_yield())
        .num("M_pl", bar.m_pl())
        .num("F_pl", bar.f_hinge())
        .num("M_final", bar.m_final())
        .num("F_final", bar.m_final() / bar.a);
    if force > bar.f_yield() {
        out.note(key::NOTE_BEYOND_YIELD, vec![]);
    }
    if !values.wants_plots() {
        return Ok(out);
    }
    // The moment at the folds as the force rises: elastic M = F a up to the
    // hinges, then the stages the book names (first yield, hinge, M_pl √2).
    let f_end = (1.2 * bar.m_final() / bar.a).max(force);
    let line = vec![(0.0, 0.0), (f_end, bar.moment(f_end))];
    let level = |m: f64| vec![(0.0, m), (f_end, m)];
    out.plots.push(Plot {
        series: vec![
            Series::new("M = F a", line, 0).strong(),
            Series::new("M_Y", level(bar.sigma_y * bar.z), 4).dashed(),
            Series::new("M_pl", level(bar.m_pl()), 1).dashed(),
            Series::new("M_pl√2", level(bar.m_final()), 2).dashed(),
        ],
        markers: vec![Marker {
            x: force,
            y: bar.moment(force),
            label: "F".into(),
        }],
        ..Plot::new(
            "moment",
            Axis::new("F", Quantity::Force),
            Axis::new("M", Quantity::Moment),
        )
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOTE_BEYOND_YIELD = "zigzag.note.beyond_yield",
    }
}
