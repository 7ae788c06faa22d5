//! Sec. 7.5: vibration of a vehicle body excited by a wavy road.

use std::f64::consts::PI;

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::vibration::{Oscillator, Road};
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity};

/// Points of the amplitude-versus-speed curve.
const CURVE_POINTS: usize = 800;

pub static CALCULATOR: Calculator = Calculator {
    id: "road-excitation",
    chapter: 7,
    section: "7.5",
    formulas: r#"
(7.40–7.41)  y_1 = a*sin(Omega*t) ! plot; Omega = pi*v//L
(7.42–7.44*) m*y'' + k*(y - y_1) = 0 ! implicit; y = a/(1 - eta^2)*sin(Omega*t) ! plot
()           "with damper b:" T_abs = sqrt(1 + (2*zeta*eta)^2)/sqrt((1 - eta^2)^2 + (2*zeta*eta)^2); z0/a = eta^2*xi
             ; xi = 1/sqrt((1 - eta^2)^2 + (2*zeta*eta)^2)
"#,
    inputs: &[
        Input::number("m", "m", Quantity::Mass, "100", "kg").positive(),
        Input::number("k", "k", Quantity::Stiffness, "19620", "N/m").positive(),
        Input::number("b", "b", Quantity::Damping, "0", "N·s/m").non_negative(),
        Input::number("a", "a", Quantity::Length, "20", "mm").positive(),
        Input::number("L", "L", Quantity::Length, "1", "m").positive(),
        Input::number("v", "v", Quantity::Velocity, "5", "m/s").non_negative(),
    ],
    outputs: &[
        Output::number("omega", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::number("f_n", "f", Quantity::Frequency, "Hz"),
        Output::number("Omega", "Ω", Quantity::AngularFrequency, "rad/s"),
        Output::number("f_exc", "f_v", Quantity::Frequency, "Hz"),
        Output::number("eta", "η", Quantity::Dimensionless, ""),
        Output::number("zeta", "δ", Quantity::Dimensionless, ""),
        Output::number("T_abs", "y₀/a", Quantity::Dimensionless, ""),
        Output::number("y0", "y₀", Quantity::Length, "mm"),
        Output::number("y0_signed", "a/(1 − η²)", Quantity::Length, "mm"),
        Output::number("z0", "z₀", Quantity::Length, "mm"),
        Output::number("phi", "φ", Quantity::Angle, "deg"),
        Output::number("acc0", "a_y", Quantity::Acceleration, "m/s²"),
    ],
    plots: &["amplitude-speed"],
    presets: &[
        Preset {
            id: "book-5",
            values: "m=100&k=19620&b=0&a=20 mm&L=1&v=5",
        },
        Preset {
            id: "book-20",
            values: "m=100&k=19620&b=0&a=20 mm&L=1&v=20",
        },
        Preset {
            id: "damped",
            values: "m=100&k=19620&b=800&a=20 mm&L=1&v=5",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let osc = Oscillator::new(values.num("m")?, values.num("k")?, values.num("b")?)?;
    let road = Road::new(osc, values.num("a")?, values.num("L")?, values.num("v")?)?;
    let w = osc.omega();
    let big = road.big_omega();
    let mut out = Computed::default();
    out.num("omega", w)
        .num("f_n", w / (2.0 * PI))
        .num("Omega", big)
        .num("f_exc", big / (2.0 * PI))
        .num("eta", road.eta())
        .num("zeta", osc.zeta());
    let y0 = road.y0();
    if y0.is_finite() {
        out.num("T_abs", road.t_abs())
            .num("y0", y0)
            .num("z0", road.z0())
            .num("phi", road.phi())
            .num("acc0", road.acc0());
    } else {
        out.note(
            key::NOTE_RESONANCE,
            vec![measure(road.resonant_speed(), Quantity::Velocity, "km/h")],
        );
    }
    if osc.b == 0.0 && road.y0_signed().is_finite() {
        out.num("y0_signed", road.y0_signed());
    }

    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    // Body amplitude against speed up to twice the larger of the current and the resonant speed.
    let v_res = road.resonant_speed();
    let v_max = 2.5 * v_res.max(road.v);
    let cap = (8.0 * road.a).max(if y0.is_finite() { 1.2 * y0 } else { 0.0 });
    let grid: Vec<f64> = (0..=CURVE_POINTS)
        .map(|i| v_max * i as f64 / CURVE_POINTS as f64)
        .collect();
    let series: Vec<Series> = crate::calculators::forced_vibration::clipped_series(
        "y₀(v)".into(),
        &grid,
        |v| road.y0_at(v),
        cap,
        0,
        true,
    );
    let mut markers = vec![Marker {
        x: v_res,
        y: cap.min(road.y0_at(v_res)),
        label: Label::key(key::LEGEND_RESONANCE),
    }];
    if y0.is_finite() {
        markers.push(Marker {
            x: road.v,
            y: y0,
            label: Label::key(crate::plot::key::LEGEND_CURRENT),
        });
    }
    let mut series = series;
    series.push(
        Series::new("a", vec![(0.0, road.a), (v_max, road.a)], 1)
            .dashed()
            .faint(),
    );
    out.plots.push(Plot {
        series,
        markers,
        ..Plot::new(
            "amplitude-speed",
            Axis::new("v", Quantity::Velocity).unit("m/s"),
            Axis::new("y₀", Quantity::Length),
        )
    });
    crate::calculators::forced_vibration::finite_results(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_RESONANCE = "road-excitation.legend.resonance",
        NOTE_RESONANCE = "road-excitation.note.resonance",
    }
}
