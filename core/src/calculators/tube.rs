//! Sec. 6.5: tearing and inversion of metal tubes, absorbers of nearly
//! constant force.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::absorbers::{force_record, tube};
use crate::plot::{Axis, Fill, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "tube",
    chapter: 6,
    section: "6.5",
    formulas: r#"
(6.15) W = F*x; W = W_tear + W_plast + W_f ! parts
(6.16) W = F*x; W = `W_bend,1` + `W_bend,2` + W_membr + W_f ! parts
(4.11) SEA = W/m_abs; CFE = F_mean_list/F_peak_list when record = list
"#,
    inputs: &[
        Input::number("F", "F", Quantity::Force, "50", "kN").positive(),
        Input::number("x", "x", Quantity::Length, "200", "mm").positive(),
        Input::number("m_abs", "m_abs", Quantity::Mass, "1.2", "kg").positive(),
        Input::choice("record", &["none", "list"], "none"),
        // The record starts at zero stroke, where the force may be zero.
        Input::non_negative_list("F_list", "F_i", Quantity::Force, "0, 62, 48, 52, 50, 49, 51, 50, 50", "kN").when("record", &["list"]),
    ],
    outputs: &[
        Output::number("W", "W", Quantity::Energy, "kJ"),
        Output::number("SEA", "SEA", Quantity::SpecificEnergy, "kJ/kg"),
        Output::number("W_list", "W_rec", Quantity::Energy, "kJ"),
        Output::number("F_mean_list", "F_mean", Quantity::Force, "kN"),
        Output::number("F_peak_list", "F_peak", Quantity::Force, "kN"),
        Output::number("CFE", "CFE", Quantity::Dimensionless, ""),
        Output::number("SEA_list", "SEA_rec", Quantity::SpecificEnergy, "kJ/kg"),
    ],
    plots: &["force-stroke"],
    presets: &[
        Preset { id: "inversion", values: "F=50 kN&x=200 mm&m_abs=1.2 kg&record=none" },
        Preset { id: "measured", values: "F=50 kN&x=200 mm&m_abs=1.2 kg&record=list&F_list=0, 62, 48, 52, 50, 49, 51, 50, 50 kN" },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    crate::calculators::representable::representable(results(values)?)
}

fn results(values: &Values) -> Result<Computed, CalcError> {
    let (force, stroke, mass) = (values.num("F")?, values.num("x")?, values.num("m_abs")?);
    let absorber = tube(force, stroke, mass)?;
    let mut out = Computed::default();
    out.num("W", absorber.w).num("SEA", absorber.sea);
    let mean = vec![(0.0, force), (stroke, force)];
    let mut series = vec![Series::new(Label::key(key::LEGEND_MEAN), mean, 0).dashed()];
    let mut fills = Vec::new();
    if values.choice("record")? == "list" {
        let record = force_record(values.list("F_list")?, stroke)?;
        out.num("W_list", record.w)
            .num("F_mean_list", record.f_mean)
            .num("F_peak_list", record.f_peak)
            .num("CFE", record.cfe)
            .num("SEA_list", record.w / mass);
        let mut area = record.points.clone();
        area.push((stroke, 0.0));
        area.insert(0, (0.0, 0.0));
        fills.push(Fill {
            label: Label::key(key::LEGEND_WORK),
            points: area,
            color: 1,
        });
        series.push(Series::new(Label::key(key::LEGEND_RECORD), record.points, 1).strong());
    } else {
        let mut area = vec![(0.0, 0.0), (0.0, force), (stroke, force), (stroke, 0.0)];
        area.dedup();
        fills.push(Fill {
            label: Label::key(key::LEGEND_WORK),
            points: area,
            color: 0,
        });
    }
    if !values.wants_plots() {
        return Ok(out);
    }
    out.plots.push(Plot {
        series,
        fills,
        ..Plot::new(
            "force-stroke",
            Axis::new("x", Quantity::Length),
            Axis::new("F", Quantity::Force),
        )
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_MEAN = "tube.legend.mean",
        LEGEND_RECORD = "tube.legend.record",
        LEGEND_WORK = "tube.legend.work",
    }
}
