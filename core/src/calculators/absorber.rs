//! Sec. 7.11: dynamic absorber of vibrations, undamped (7.61–7.68) and with
//! a damper tuned after Den Hartog.

use crate::calculators::forced_vibration::clipped_series;
use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::vibration::Absorber;
use crate::plot::{Axis, Marker, Plot};
use crate::units::{measure, Quantity};

/// Points of the amplitude curves.
const CURVE_POINTS: usize = 1200;

pub static CALCULATOR: Calculator = Calculator {
    id: "absorber",
    chapter: 7,
    section: "7.11",
    formulas: r#"
(7.61–7.62) m1*x_1'' + k1*x_1 + k2*(x_1 - x_2) = F0*sin(Omega*t) ! implicit; m2*x_2'' + k2*(x_2 - x_1) = 0 ! implicit
(7.66–7.67) A1 = F0*(k2 - m2*Omega^2)/((k1 - m1*Omega^2)*(k2 - m2*Omega^2) - k2*m2*Omega^2) when b2 = 0
            ; A2 = F0*k2/((k1 - m1*Omega^2)*(k2 - m2*Omega^2) - k2*m2*Omega^2) when b2 = 0
()          x_i = abs(X_i)*sin(Omega*t - phi_i) ! plot
            ; X_1 = F0*Z_2/D when b2 > 0 ! complex -> A1, ph1; X_2 = F0*(k2 + i*Omega*b2)/D when b2 > 0 ! complex -> A2, ph2
            ; Z_2 = k2 - m2*Omega^2 + i*Omega*b2 ! complex
            ; D = (k1 + k2 - m1*Omega^2 + i*Omega*b2)*Z_2 - (k2 + i*Omega*b2)^2 ! complex
(7.68)      `A₁` = 0 "at" Omega_tuned = sqrt(k2//m2); `A₂`[mm] = -F0//k2
()          "Den Hartog:" Omega_opt = sqrt(k2_opt//m2) = sqrt(k1//m1)/(1 + mu); zeta_opt = sqrt(3*mu/(8*(1 + mu)^3))
            ; A1_peak_opt = F0/k1*sqrt(1 + 2//mu); mu = m2//m1
"#,
    inputs: &[
        Input::number("m1", "m₁", Quantity::Mass, "1000", "kg").positive(),
        Input::number("k1", "k₁", Quantity::Stiffness, "1000", "kN/m").positive(),
        Input::number("m2", "m₂", Quantity::Mass, "100", "kg").positive(),
        Input::number("k2", "k₂", Quantity::Stiffness, "100", "kN/m").positive(),
        Input::number("F0", "F₀", Quantity::Force, "300", "N").positive(),
        Input::number(
            "Omega",
            "Ω",
            Quantity::AngularFrequency,
            "31.6227766",
            "rad/s",
        )
        .non_negative(),
        Input::number("b2", "b₂", Quantity::Damping, "0", "N·s/m").non_negative(),
    ],
    outputs: &[
        Output::number(
            "Omega_tuned",
            "√(k₂/m₂)",
            Quantity::AngularFrequency,
            "rad/s",
        ),
        Output::number("w1", "ω₁", Quantity::AngularFrequency, "rad/s"),
        Output::number("w2", "ω₂", Quantity::AngularFrequency, "rad/s"),
        Output::number("A1_static", "F₀/k₁", Quantity::Length, "mm"),
        Output::number("A1", "A₁", Quantity::Length, "mm"),
        Output::number("A2", "A₂", Quantity::Length, "mm"),
        Output::number("ph1", "φ₁", Quantity::Angle, "deg"),
        Output::number("ph2", "φ₂", Quantity::Angle, "deg"),
        Output::number("mu", "μ", Quantity::Dimensionless, ""),
        Output::number(
            "Omega_opt",
            "√(k₂/m₂)_opt",
            Quantity::AngularFrequency,
            "rad/s",
        ),
        Output::number("k2_opt", "k₂,opt", Quantity::Stiffness, "kN/m"),
        Output::number("zeta_opt", "ζ_opt", Quantity::Dimensionless, ""),
        Output::number("b2_opt", "b₂,opt", Quantity::Damping, "N·s/m"),
        Output::number("A1_peak_opt", "|A₁|max,opt", Quantity::Length, "mm"),
    ],
    plots: &["amplitudes"],
    presets: &[
        Preset {
            id: "tuned",
            values: "m1=1000&k1=1000 kN/m&m2=100&k2=100 kN/m&F0=300&Omega=31.6227766 rad/s&b2=0",
        },
        Preset {
            id: "detuned",
            values: "m1=1000&k1=1000 kN/m&m2=100&k2=100 kN/m&F0=300&Omega=27 rad/s&b2=0",
        },
        Preset {
            id: "den-hartog",
            values:
                "m1=1000&k1=1000 kN/m&m2=100&k2=82.64 kN/m&F0=300&Omega=28.75 rad/s&b2=1061 N·s/m",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let a = Absorber::new(
        values.num("m1")?,
        values.num("k1")?,
        values.num("m2")?,
        values.num("k2")?,
        values.num("b2")?,
        values.num("F0")?,
    )?;
    let w = values.num("Omega")?;
    let (w1, w2) = a.natural();
    let damped = a.b2 > 0.0;
    let mut out = Computed::default();
    out.num("Omega_tuned", a.tuned())
        .num("w1", w1)
        .num("w2", w2)
        .num("A1_static", a.a1_static());
    let (a1, a2) = if damped { a.damped(w) } else { a.undamped(w) };
    if a1.is_finite() && a2.is_finite() {
        let (ph1, ph2) = a.phases(w);
        out.num("A1", a1)
            .num("A2", a2)
            .num("ph1", ph1)
            .num("ph2", ph2);
    } else {
        out.note(
            key::NOTE_RESONANCE,
            vec![measure(w, Quantity::AngularFrequency, "rad/s")],
        );
    }
    out.num("mu", a.mu());
    let k2_opt = a.den_hartog_k2();
    out.num("Omega_opt", (k2_opt / a.m2).sqrt())
        .num("k2_opt", k2_opt)
        .num("zeta_opt", a.den_hartog_zeta())
        .num("b2_opt", a.den_hartog_b2())
        .num("A1_peak_opt", a.den_hartog_peak());
    if damped {
        out.note(key::NOTE_SIGNS, vec![]);
    }

    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    // |A1|, |A2| over 0…1.6 ω₂, clipped where the undamped curves run to infinity.
    let top = 1.6 * w2.max(w);
    let grid: Vec<f64> = (0..=CURVE_POINTS)
        .map(|i| top * i as f64 / CURVE_POINTS as f64)
        .collect();
    let amp = |om: f64| {
        if damped {
            a.damped(om)
        } else {
            let (x, y) = a.undamped(om);
            (x.abs(), y.abs())
        }
    };
    let cap = 12.0
        * a.a1_static()
            .max(a.den_hartog_peak())
            .max(if a1.is_finite() { a1.abs() * 1.2 } else { 0.0 });
    let mut series = clipped_series(
        Label::key(key::LEGEND_A1),
        &grid,
        |om| amp(om).0,
        cap,
        0,
        true,
    );
    series.extend(clipped_series(
        Label::key(key::LEGEND_A2),
        &grid,
        |om| amp(om).1,
        cap,
        1,
        false,
    ));
    let mut markers = Vec::new();
    if a1.is_finite() {
        markers.push(Marker {
            x: w,
            y: a1.abs(),
            label: Label::key(crate::plot::key::LEGEND_CURRENT),
        });
    }
    if !damped {
        markers.push(Marker {
            x: a.tuned(),
            y: 0.0,
            label: "A₁ = 0".into(),
        });
    } else {
        let (p, q) = a.fixed_points();
        for om in [p, q] {
            markers.push(Marker {
                x: om,
                y: amp(om).0,
                label: Label::key(key::LEGEND_FIXED),
            });
        }
    }
    out.plots.push(Plot {
        series,
        markers,
        ..Plot::new(
            "amplitudes",
            Axis::new("Ω", Quantity::AngularFrequency).unit("rad/s"),
            Axis::new("|A|", Quantity::Length),
        )
    });
    crate::calculators::forced_vibration::finite_results(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_A1 = "absorber.legend.a1",
        LEGEND_A2 = "absorber.legend.a2",
        LEGEND_FIXED = "absorber.legend.fixed",
        NOTE_RESONANCE = "absorber.note.resonance",
        NOTE_SIGNS = "absorber.note.signs",
    }
}
