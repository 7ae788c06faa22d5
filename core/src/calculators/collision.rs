//! Secs. 2.2–2.5: direct central collision of two bodies.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::collision::{collide, Loss, Partner};
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::Quantity;

/// Half-width of the position–time diagram, s.
const WINDOW: f64 = 1.0;

pub static CALCULATOR: Calculator = Calculator {
    id: "collision",
    chapter: 2,
    section: "2.2–2.5",
    formulas: r#"
(2.2)  vc = (m1*v10 + m2*v20)/(m1 + m2) when m2 != inf
(2.13) e = abs((v1f - v2f)/(v10 - v20))
(2.20) v1f = vc - m2/(m1 + m2)*(v10 - v20)*e when m2 != inf
(2.21) v2f = vc + m1/(m1 + m2)*(v10 - v20)*e when m2 != inf
(2.18) W = 1/2*(m1*m2/(m1 + m2))*(v10 - v20)^2*(1 - e^2) when m2 != inf
(2.17) e = sqrt((v10 - v20)^2 - 2*((m1 + m2)/(m1*m2))*W)/(v10 - v20) when m2 != inf
"#,
    inputs: &[
        Input::number("m1", "m₁", Quantity::Mass, "1", "kg").positive(),
        Input::number("m2", "m₂", Quantity::Mass, "1", "kg")
            .positive()
            .or_massive(),
        Input::number("v10", "v₁₀", Quantity::Velocity, "1", "m/s"),
        Input::number("v20", "v₂₀", Quantity::Velocity, "0", "m/s"),
        Input::choice("loss", &["restitution", "dissipated"], "restitution"),
        Input::number("e", "e", Quantity::Dimensionless, "1", "")
            .bounds(
                crate::model::Bound::Inclusive(0.0),
                crate::model::Bound::Inclusive(1.0),
            )
            .when("loss", &["restitution"]),
        Input::number("W", "W", Quantity::Energy, "0", "J")
            .non_negative()
            .when("loss", &["dissipated"]),
    ],
    outputs: &[
        Output::number("vc", "v_c", Quantity::Velocity, "m/s"),
        Output::number("v1f", "v_1f", Quantity::Velocity, "m/s"),
        Output::number("v2f", "v_2f", Quantity::Velocity, "m/s"),
        Output::number("Ekin0", "E_kin,0", Quantity::Energy, "J"),
        Output::number("Ekinf", "E_kin,f", Quantity::Energy, "J"),
        Output::number("W", "W", Quantity::Energy, "J"),
        Output::number("reduced_mass", "μ", Quantity::Mass, "kg"),
        Output::number("e", "e", Quantity::Dimensionless, ""),
    ],
    plots: &["positions"],
    presets: &[
        Preset {
            id: "case-a",
            values: "m1=1&m2=1&v10=1&v20=-1&e=1",
        },
        Preset {
            id: "case-b",
            values: "m1=1&m2=1&v10=1&v20=0&e=1",
        },
        Preset {
            id: "case-c",
            values: "m1=1&m2=inf&v10=1&v20=0&e=1",
        },
        Preset {
            id: "case-d",
            values: "m1=1&m2=inf&v10=1&v20=-1&e=1",
        },
        Preset {
            id: "clay",
            values: "m1=1&m2=1&v10=1&v20=-1&e=0",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let m2 = match values.num_or_massive("m2")? {
        Some(m) => Partner::Finite(m),
        None => Partner::Massive,
    };
    let loss = match values.choice("loss")? {
        "dissipated" => Loss::Dissipated(values.num("W")?),
        _ => Loss::Restitution(values.num("e")?),
    };
    let (v10, v20) = (values.num("v10")?, values.num("v20")?);
    let r = collide(values.num("m1")?, m2, v10, v20, loss)?;

    let mut out = Computed::default();
    out.num("vc", r.vc)
        .num("v1f", r.v1f)
        .num("v2f", r.v2f)
        .num("Ekin0", r.ekin0)
        .num("Ekinf", r.ekinf)
        .num("W", r.w)
        .num("reduced_mass", r.reduced_mass)
        .num("e", r.e);
    if r.energies_relative_to_body2 {
        out.note(key::NOTE_MASSIVE, vec![]);
    }

    if !values.wants_plots() {
        return Ok(out);
    }
    // Both bodies meet at x = 0, t = 0; straight lines before and after.
    let line = |v_before: f64, v_after: f64| {
        vec![
            (-WINDOW, -v_before * WINDOW),
            (0.0, 0.0),
            (WINDOW, v_after * WINDOW),
        ]
    };
    out.plots.push(Plot {
        id: "positions",
        x: Axis::new("t", Quantity::Time).unit("s"),
        y: Axis::new("x", Quantity::Length),
        series: vec![
            Series::new(Label::key(key::LEGEND_BODY1), line(v10, r.v1f), 0),
            Series::new(Label::key(key::LEGEND_BODY2), line(v20, r.v2f), 1),
            Series::new(
                Label::key(key::LEGEND_COMMON),
                vec![(-WINDOW, -r.vc * WINDOW), (WINDOW, r.vc * WINDOW)],
                5,
            )
            .dashed(),
        ],
        markers: vec![Marker {
            x: 0.0,
            y: 0.0,
            label: Label::key(key::LEGEND_IMPACT),
        }],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_BODY1 = "legend.body1",
        LEGEND_BODY2 = "legend.body2",
        LEGEND_COMMON = "legend.common",
        LEGEND_IMPACT = "legend.impact",
        NOTE_MASSIVE = "collision.note.massive",
    }
}
