//! Sec. 7.10: energy dissipated per cycle in a vibrating system with damping (hysteresis loop).

use std::f64::consts::PI;

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::positive;
use crate::physics::vibration::hysteresis_work;
use crate::plot::{sample, Axis, Fill, Plot, Series};
use crate::units::Quantity;

/// Points around the loop.
const LOOP_POINTS: usize = 400;

pub static CALCULATOR: Calculator = Calculator {
    id: "hysteresis",
    chapter: 7,
    section: "7.10",
    formulas: r#"
(7.57–7.58) F = F0*sin(omega*t) ! plot; x = x0*sin(omega*t - phi) ! plot
(7.60)      W = pi*F0*x0*sin(phi)
"#,
    inputs: &[
        Input::number("F0", "F₀", Quantity::Force, "1", "kN").positive(),
        Input::number("x0", "x₀", Quantity::Length, "2", "mm").positive(),
        Input::number("phi", "φ", Quantity::Angle, "30", "deg").bounds(
            crate::model::Bound::Inclusive(0.0),
            crate::model::Bound::Inclusive(PI),
        ),
        Input::number("omega", "ω", Quantity::AngularFrequency, "10", "Hz").positive(),
    ],
    outputs: &[
        Output::number("W", "W", Quantity::Energy, "J"),
        Output::number("W_max", "π F₀ x₀", Quantity::Energy, "J"),
        Output::number("T", "T", Quantity::Time, "ms"),
    ],
    plots: &["loop", "time"],
    presets: &[
        Preset {
            id: "lag-30",
            values: "F0=1 kN&x0=2 mm&phi=30 deg&omega=10 Hz",
        },
        Preset {
            id: "lag-90",
            values: "F0=1 kN&x0=2 mm&phi=90 deg&omega=10 Hz",
        },
        Preset {
            id: "elastic",
            values: "F0=1 kN&x0=2 mm&phi=0 deg&omega=10 Hz",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let (f0, x0, phi) = (values.num("F0")?, values.num("x0")?, values.num("phi")?);
    let w = hysteresis_work(f0, x0, phi)?;
    let omega = positive("omega", values.num("omega")?).map_err(CalcError::from)?;
    let period = 2.0 * PI / omega;
    let mut out = Computed::default();
    out.num("W", w).num("W_max", PI * f0 * x0).num("T", period);

    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    // The loop F(x) over one period; its area is W.
    let points: Vec<(f64, f64)> = (0..=LOOP_POINTS)
        .map(|i| 2.0 * PI * i as f64 / LOOP_POINTS as f64)
        .map(|p| (x0 * (p - phi).sin(), f0 * p.sin()))
        .collect();
    out.plots.push(Plot {
        series: vec![Series::new("F(x)", points.clone(), 0).strong()],
        fills: vec![Fill {
            label: Label::key(key::LEGEND_WORK),
            points,
            color: 0,
        }],
        ..Plot::new(
            "loop",
            Axis::new("x", Quantity::Length),
            Axis::new("F", Quantity::Force),
        )
    });
    out.plots.push(Plot {
        series: vec![
            Series::new(
                "F/F₀",
                sample(0.0, 2.0 * period, 400, |t| (omega * t).sin()),
                0,
            ),
            Series::new(
                "x/x₀",
                sample(0.0, 2.0 * period, 400, |t| (omega * t - phi).sin()),
                1,
            )
            .dashed(),
        ],
        ..Plot::new(
            "time",
            Axis::new("t", Quantity::Time),
            Axis::new("F/F₀, x/x₀", Quantity::Dimensionless),
        )
    });
    crate::calculators::forced_vibration::finite_results(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_WORK = "hysteresis.legend.work",
    }
}
