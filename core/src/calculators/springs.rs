//! Sec. 4.2 "Several springs in series" and the REMARK on parallel springs.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::springs::{combine, Arrangement};
use crate::plot::{Axis, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "springs",
    chapter: 4,
    section: "4.2",
    formulas: r#"
(4.24) [arrangement = series] "series:" C = sum(1/k_list); k = 1/C = 1/sum(1/k_list)
(4.25) k = k_list(1)*k_list(2)/(k_list(1) + k_list(2)) when arrangement = series and len(k_list) = 2
(4.30) [arrangement = parallel] "parallel:" k = sum(k_list)
"#,
    inputs: &[
        Input::positive_list("k_list", "k_j", Quantity::Stiffness, "500, 200", "N/mm"),
        Input::choice("arrangement", &["series", "parallel"], "series"),
    ],
    outputs: &[
        Output::number("k", "k", Quantity::Stiffness, "N/mm"),
        Output::number("C", "C", Quantity::Compliance, "mm/kN"),
    ],
    plots: &["characteristics"],
    presets: &[
        Preset {
            id: "car-barrier",
            values: "k_list=500, 200&arrangement=series",
        },
        Preset {
            id: "parallel-pair",
            values: "k_list=500, 200&arrangement=parallel",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let ks = values.list("k_list")?;
    let arrangement = match values.choice("arrangement")? {
        "parallel" => Arrangement::Parallel,
        _ => Arrangement::Series,
    };
    let r = combine(ks, arrangement)?;
    let mut out = Computed::default();
    out.num("k", r.k).num("C", r.c);

    if !values.wants_plots() {
        return Ok(out);
    }
    // Force–compression lines up to where the resultant carries 1 kN.
    let x_max = 1e3 / r.k;
    let line = |k: f64| vec![(0.0, 0.0), (x_max, k * x_max)];
    let mut series: Vec<Series> = ks
        .iter()
        .enumerate()
        .map(|(j, k)| {
            Series::new(
                format!("k{}", crate::units::subscript(j + 1)),
                line(*k),
                1 + j % 5,
            )
            .dashed()
        })
        .collect();
    series.push(Series::new(Label::key(key::LEGEND_RESULTANT), line(r.k), 0));
    out.plots.push(Plot {
        id: "characteristics",
        x: Axis::new("x", Quantity::Length),
        y: Axis::new("F", Quantity::Force),
        series,
        markers: vec![],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_RESULTANT = "legend.resultant",
    }
}
