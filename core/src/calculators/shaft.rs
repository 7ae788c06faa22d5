//! Secs. 7.7–7.9: critical speed and whirling of a shaft with an eccentric disc.

use crate::calculators::forced_vibration::clipped_series;
use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::vibration::Shaft;
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::Quantity;

/// Points of the δ/e curve.
const CURVE_POINTS: usize = 1000;
/// The δ/e plot is cut at this magnitude near the critical speed.
const CAP: f64 = 6.0;

pub static CALCULATOR: Calculator = Calculator {
    id: "shaft",
    chapter: 7,
    section: "7.7–7.9",
    formulas: r#"
(7.53)      Omega_c = sqrt(k//m)
(7.54–7.56) m*(e + delta)*Omega^2 = k*delta; delta = e/(Omega_c^2//Omega^2 - 1); y = e + delta
()          "rigid rotor:" F_rigid = m*e*Omega^2
"#,
    inputs: &[
        Input::number("m", "m", Quantity::Mass, "20", "kg").positive(),
        Input::number("k", "k", Quantity::Stiffness, "2000", "kN/m").positive(),
        Input::number("e", "e", Quantity::Length, "0.1", "mm").non_negative(),
        Input::number("Omega", "Ω", Quantity::AngularFrequency, "3000", "rpm").non_negative(),
    ],
    outputs: &[
        Output::number("Omega_c", "Ω_c", Quantity::AngularFrequency, "rpm"),
        Output::number("eta", "Ω/Ω_c", Quantity::Dimensionless, ""),
        Output::number("delta", "δ", Quantity::Length, "mm"),
        Output::number("y", "y", Quantity::Length, "mm"),
        Output::number("F_shaft", "F", Quantity::Force, "N"),
        Output::number("F_rigid", "m e Ω²", Quantity::Force, "N"),
    ],
    plots: &["deflection"],
    presets: &[
        Preset {
            id: "below",
            values: "m=20&k=2000 kN/m&e=0.1 mm&Omega=2000 rpm",
        },
        Preset {
            id: "above",
            values: "m=20&k=2000 kN/m&e=0.1 mm&Omega=10000 rpm",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let shaft = Shaft::new(
        values.num("m")?,
        values.num("k")?,
        values.num("e")?,
        values.num("Omega")?,
    )?;
    let wc = shaft.critical();
    let eta = shaft.big_omega / wc;
    let mut out = Computed::default();
    out.num("Omega_c", wc).num("eta", eta);
    let delta = shaft.delta();
    if delta.is_finite() {
        out.num("delta", delta)
            .num("y", shaft.centroid())
            .num("F_shaft", shaft.shaft_force());
    } else {
        out.note(key::NOTE_CRITICAL, vec![]);
    }
    out.num("F_rigid", shaft.rigid_unbalance());
    if eta > 1.0 {
        out.note(key::NOTE_SELF_CENTRING, vec![]);
    }

    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    let top = 4.0f64.max(1.25 * eta);
    let grid: Vec<f64> = (0..=CURVE_POINTS)
        .map(|i| top * i as f64 / CURVE_POINTS as f64)
        .collect();
    let mut series = clipped_series("δ/e".into(), &grid, Shaft::delta_ratio, CAP, 0, true);
    series.push(
        Series::new(
            Label::key(key::LEGEND_CENTRED),
            vec![(1.0, -1.0), (top, -1.0)],
            1,
        )
        .dashed()
        .faint(),
    );
    let now = Shaft::delta_ratio(eta);
    let mut markers = vec![Marker {
        x: 1.0,
        y: 0.0,
        label: "Ω_c".into(),
    }];
    if now.is_finite() && now.abs() <= CAP {
        markers.push(Marker {
            x: eta,
            y: now,
            label: Label::key(crate::plot::key::LEGEND_CURRENT),
        });
    }
    out.plots.push(Plot {
        series,
        markers,
        ..Plot::new(
            "deflection",
            Axis::new("Ω/ω", Quantity::Dimensionless),
            Axis::new("δ/e", Quantity::Dimensionless),
        )
    });
    crate::calculators::forced_vibration::finite_results(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_CENTRED = "shaft.legend.centred",
        NOTE_CRITICAL = "shaft.note.critical",
        NOTE_SELF_CENTRING = "shaft.note.self_centring",
    }
}
