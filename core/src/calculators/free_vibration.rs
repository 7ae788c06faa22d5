//! Sec. 7.1: free undamped vibration of a mass on a spring.

use std::f64::consts::PI;

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::vibration::with_spring_mass;
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "free-vibration",
    chapter: 7,
    section: "7.1",
    formulas: r#"
(7.1)     m*x'' + k*x = 0 ! implicit
(7.3–7.4) omega = sqrt(k/(m + m_s//3)) = 2*pi*f; T = 1//f
(7.5)     x(t) = C*sin(omega*t + phi0) ! plot; C = sqrt(x0^2 + (v0//omega)^2); phi0 = atan2(x0, v0//omega)
"#,
    inputs: &[
        Input::number("m", "m", Quantity::Mass, "100", "kg").positive(),
        Input::number("k", "k", Quantity::Stiffness, "19620", "N/m").positive(),
        Input::number("x0", "x₀", Quantity::Length, "20", "mm"),
        Input::number("v0", "v₀", Quantity::Velocity, "0", "m/s"),
        Input::number("m_s", "m_s", Quantity::Mass, "0", "kg").non_negative(),
    ],
    outputs: &[
        Output::number("omega", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::number("f", "f", Quantity::Frequency, "Hz"),
        Output::number("T", "T", Quantity::Time, "s"),
        Output::number("C", "C", Quantity::Length, "mm"),
        Output::number("phi0", "φ₀", Quantity::Angle, "deg"),
    ],
    plots: &["displacement"],
    presets: &[
        Preset {
            id: "road-body",
            values: "m=100&k=19620&x0=20 mm&v0=0&m_s=0",
        },
        Preset {
            id: "heavy-spring",
            values: "m=100&k=19620&x0=20 mm&v0=0&m_s=30",
        },
        Preset {
            id: "kicked",
            values: "m=1&k=1 kN/m&x0=0&v0=1&m_s=0",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let osc = with_spring_mass(values.num("m")?, values.num("k")?, values.num("m_s")?)?;
    let (x0, v0) = (values.num("x0")?, values.num("v0")?);
    let w = osc.omega();
    let motion = osc.free(x0, v0);
    let amplitude = motion.amplitude().unwrap_or(0.0);
    let mut out = Computed::default();
    out.num("omega", w)
        .num("f", w / (2.0 * PI))
        .num("T", 2.0 * PI / w)
        .num("C", amplitude);
    if amplitude > 0.0 {
        out.num("phi0", motion.phase().unwrap_or(0.0));
    }
    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    let t_end = 4.0 * 2.0 * PI / w;
    let points: Vec<(f64, f64)> = crate::plot::on_grid(0.0, t_end, &motion.x_on_grid(t_end, 800));
    let mut series = vec![Series::new("x(t)", points, 0).strong()];
    if amplitude > 0.0 {
        series.push(
            Series::new(
                Label::key(key::LEGEND_AMPLITUDE),
                vec![(0.0, amplitude), (t_end, amplitude)],
                1,
            )
            .dashed()
            .faint(),
        );
        series.push(
            Series::new("", vec![(0.0, -amplitude), (t_end, -amplitude)], 1)
                .dashed()
                .faint(),
        );
    }
    out.plots.push(Plot {
        series,
        markers: vec![Marker {
            x: 2.0 * PI / w,
            y: motion.x(2.0 * PI / w),
            label: "T".into(),
        }],
        ..Plot::new(
            "displacement",
            Axis::new("t", Quantity::Time),
            Axis::new("x", Quantity::Length),
        )
    });
    crate::calculators::forced_vibration::finite_results(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_AMPLITUDE = "free-vibration.legend.amplitude",
    }
}
