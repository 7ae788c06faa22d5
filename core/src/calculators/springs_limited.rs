//! Sec. 4.2, Eqs. (4.26)–(4.29), Fig. 4.8: two springs in series, one with
//! a limited stroke.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::springs::LimitedSeries;
use crate::plot::{sample, Axis, Marker, Plot, Series};
use crate::units::{differ_as_shown, measure, Quantity};

pub static CALCULATOR: Calculator = Calculator {
    id: "springs-limited",
    chapter: 4,
    section: "4.2",
    formulas: r#"
(4.26)  F_knee = k1*delta1
(4.27*) x_knee = F_knee*C = delta1*(1 + k1//k2); C[mm/kN] = 1/k1 + 1/k2
(4.28)  F = F_knee + (x - x_knee)*k2 when x > x_knee
(4.29)  E = 1/2*F_knee*x_knee + 1/2*(x - x_knee)*(F + F_knee) when x > x_knee
"#,
    inputs: &[
        Input::number("k1", "k₁", Quantity::Stiffness, "200", "N/mm").positive(),
        Input::number("k2", "k₂", Quantity::Stiffness, "1200", "N/mm").positive(),
        Input::number("delta1", "δ₁", Quantity::Length, "40", "mm").positive(),
        Input::choice("given", &["compression", "energy", "impact"], "compression"),
        Input::number("x", "x", Quantity::Length, "60", "mm")
            .non_negative()
            .when("given", &["compression"]),
        Input::number("E", "E", Quantity::Energy, "1", "kJ")
            .non_negative()
            .when("given", &["energy"]),
        Input::number("m", "m", Quantity::Mass, "1000", "kg")
            .positive()
            .when("given", &["impact"]),
        Input::number("v0", "v₀", Quantity::Velocity, "10", "km/h")
            .non_negative()
            .when("given", &["impact"]),
    ],
    outputs: &[
        Output::number("k_series", "k", Quantity::Stiffness, "N/mm"),
        Output::number("F_knee", "F_δ1", Quantity::Force, "kN"),
        Output::number("x_knee", "x_knee", Quantity::Length, "mm"),
        Output::number("E_knee", "E_knee", Quantity::Energy, "J"),
        Output::number("x", "x", Quantity::Length, "mm"),
        Output::number("F", "F", Quantity::Force, "kN"),
        Output::number("E", "E", Quantity::Energy, "J"),
        Output::text("beyond_knee", "x > x_knee"),
    ],
    plots: &["force", "energy"],
    presets: &[
        Preset {
            id: "a8",
            values: "k1=2e5 N/m&k2=1.2e6 N/m&delta1=0.04 m&given=compression&x=60",
        },
        Preset {
            id: "bumper",
            values: "k1=200&k2=1200&delta1=40&given=impact&m=1000&v0=10 km/h",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let pair = LimitedSeries::new(values.num("k1")?, values.num("k2")?, values.num("delta1")?)?;
    let state = match values.choice("given")? {
        "energy" => pair.compression_for_energy(values.num("E")?)?,
        "impact" => pair.compression_for_impact(values.num("m")?, values.num("v0")?)?,
        _ => {
            let x = values.num("x")?;
            crate::physics::springs::Absorbed {
                e: pair.energy_at(x)?,
                x,
                force: pair.force_at(x)?,
                beyond_knee: x > pair.x_knee,
            }
        }
    };
    let mut out = Computed::default();
    out.num("k_series", pair.k_series)
        .num("F_knee", pair.f_knee)
        .num("x_knee", pair.x_knee)
        .num("E_knee", pair.e_knee)
        .num("x", state.x)
        .num("F", state.force)
        .num("E", state.e)
        .flag("beyond_knee", state.beyond_knee);
    // Only where the book's reading δ₁ differs from the knee as shown (a
    // spring 2 far stiffer than spring 1 puts the knee at δ₁).
    if differ_as_shown(pair.x_knee, pair.delta1, Quantity::Length, "mm") {
        let mm = |x: f64| measure(x, Quantity::Length, "mm");
        out.note(key::NOTE_BOOK_KNEE, vec![mm(pair.x_knee), mm(pair.delta1)]);
    }

    if !values.wants_plots() {
        return Ok(out);
    }
    let x_end = (1.5 * pair.x_knee).max(1.15 * state.x);
    let curve = |energy: bool| {
        sample(0.0, x_end, 240, |x| {
            if energy {
                pair.energy_at(x)
            } else {
                pair.force_at(x)
            }
            .unwrap_or(f64::NAN)
        })
    };
    let knee = Label::key(key::LEGEND_KNEE);
    let current = Label::key(crate::plot::key::LEGEND_CURRENT);
    out.plots.push(Plot {
        id: "force",
        x: Axis::new("x", Quantity::Length),
        y: Axis::new("F", Quantity::Force),
        series: vec![Series::new("F(x)", curve(false), 1)],
        markers: vec![
            Marker {
                x: pair.x_knee,
                y: pair.f_knee,
                label: knee.clone(),
            },
            Marker {
                x: state.x,
                y: state.force,
                label: current.clone(),
            },
        ],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    out.plots.push(Plot {
        id: "energy",
        x: Axis::new("x", Quantity::Length),
        y: Axis::new("U", Quantity::Energy),
        series: vec![Series::new("U(x)", curve(true), 2)],
        markers: vec![
            Marker {
                x: pair.x_knee,
                y: pair.e_knee,
                label: knee,
            },
            Marker {
                x: state.x,
                y: state.e,
                label: current,
            },
        ],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_KNEE = "legend.knee",
        NOTE_BOOK_KNEE = "springs-limited.note.book_knee",
    }
}
