//! Sec. 7.6: transverse vibration of a simply supported beam carrying a mass at mid-span.

use std::f64::consts::PI;

use crate::calculators::forced_vibration::{amplitude_cap, eta_grid, family};
use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::vibration::{beam_stiffness, xi, Forced, Oscillator};
use crate::plot::{Axis, Marker, Plot};
use crate::units::{measure, Quantity};

pub static CALCULATOR: Calculator = Calculator {
    id: "beam-vibration",
    chapter: 7,
    section: "7.6",
    formulas: r#"
(7.46–7.47) y = F*l^3/(48*E*J) ! implicit; k = 48*E*J/l^3; omega = sqrt(k//m)
(7.49*)     y0 = xi*y_st; y_st = F0*l^3/(48*E*J) "(ξ from 7.24)"
"#,
    inputs: &[
        Input::number("E", "E", Quantity::Pressure, "210", "GPa").positive(),
        Input::number("J", "J", Quantity::SecondMoment, "1000", "cm⁴").positive(),
        Input::number("l", "l", Quantity::Length, "4", "m").positive(),
        Input::number("m", "m", Quantity::Mass, "500", "kg").positive(),
        Input::number("F0", "F₀", Quantity::Force, "1", "kN").positive(),
        Input::number("Omega", "Ω", Quantity::AngularFrequency, "500", "rpm").positive(),
        Input::number("b", "b", Quantity::Damping, "0", "N·s/m").non_negative(),
    ],
    outputs: &[
        Output::number("k", "k", Quantity::Stiffness, "kN/m"),
        Output::number("omega", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::number("f_n", "f", Quantity::Frequency, "Hz"),
        Output::number("y_st", "y_st", Quantity::Length, "mm"),
        Output::number("xi", "ξ", Quantity::Dimensionless, ""),
        Output::number("y0", "y₀", Quantity::Length, "mm"),
        Output::number("xi_R", "ξ_R", Quantity::Dimensionless, ""),
    ],
    plots: &["resonance"],
    presets: &[
        Preset {
            id: "motor-on-beam",
            values: "E=210 GPa&J=1000 cm⁴&l=4&m=500&F0=1 kN&Omega=500 rpm&b=0",
        },
        Preset {
            id: "near-resonance",
            values: "E=210 GPa&J=1000 cm⁴&l=4&m=500&F0=1 kN&Omega=1500 rpm&b=2000",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let k = beam_stiffness(values.num("E")?, values.num("J")?, values.num("l")?)?;
    let osc = Oscillator::new(values.num("m")?, k, values.num("b")?)?;
    let forced = Forced::new(osc, values.num("F0")?, values.num("Omega")?)?;
    let w = osc.omega();
    let mut out = Computed::default();
    out.num("k", k)
        .num("omega", w)
        .num("f_n", w / (2.0 * PI))
        .num("y_st", forced.r_st());
    if forced.unbounded() {
        out.note(key::NOTE_RESONANCE, vec![]);
    } else {
        out.num("xi", forced.xi())
            .num("y0", forced.r())
            .num("xi_R", forced.xi_r());
        out.note(
            key::NOTE_BOOK_AMPLITUDE,
            vec![
                measure(forced.r_st(), Quantity::Length, "mm"),
                measure(forced.r(), Quantity::Length, "mm"),
            ],
        );
    }
    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    let (eta, zeta) = (forced.eta(), osc.zeta());
    let grid = eta_grid(false, eta);
    let xi_now = xi(eta, zeta);
    out.plots.push(Plot {
        series: family(&grid, zeta, amplitude_cap(zeta, xi_now), xi),
        markers: xi_now
            .is_finite()
            .then(|| Marker {
                x: eta,
                y: xi_now,
                label: Label::key(crate::plot::key::LEGEND_CURRENT),
            })
            .into_iter()
            .collect(),
        ..Plot::new(
            "resonance",
            Axis::new("η", Quantity::Dimensionless),
            Axis::new("ξ", Quantity::Dimensionless),
        )
    });
    crate::calculators::forced_vibration::finite_results(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOTE_BOOK_AMPLITUDE = "beam-vibration.note.book_amplitude",
        NOTE_RESONANCE = "beam-vibration.note.resonance",
    }
}
