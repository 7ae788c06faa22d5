//! Sec. 7.2: free vibration with viscous damping, all three regimes.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::vibration::{Oscillator, Regime, VibrationError};
use crate::plot::{on_grid, sample, Axis, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "damped-vibration",
    chapter: 7,
    section: "7.2",
    formulas: r#"
(7.6–7.8)  m*x'' + b*x' + k*x = 0 ! implicit; N = b//(2*m)
(7.9–7.11) x = C*exp(-N*t)*sin(omega_d*t + phi_0) ! plot; omega_d = omega*sqrt(1 - zeta^2) when regime = under
           ; zeta = N//omega
()         "δ = 1:" x = exp(-N*t)*(x0 + (v0 + N*x0)*t) ! plot; "δ > 1:" x = A*exp(r_1*t) + B*exp(r_2*t) ! plot
           ; r_1[1/s] = -N - sqrt(N^2 - omega^2) when regime = over; r_2[1/s] = -N + sqrt(N^2 - omega^2) when regime = over
()         log_dec = ln(`x_i`/`x_i+1`) ! plot; log_dec = 2*pi*N/omega_d when regime = under
           ; t_half = ln(2)/N when regime = under and N > 0
"#,
    inputs: &[
        Input::number("m", "m", Quantity::Mass, "100", "kg").positive(),
        Input::number("k", "k", Quantity::Stiffness, "19620", "N/m").positive(),
        Input::number("b", "b", Quantity::Damping, "200", "N·s/m").non_negative(),
        Input::number("x0", "x₀", Quantity::Length, "20", "mm"),
        Input::number("v0", "v₀", Quantity::Velocity, "0", "m/s"),
    ],
    outputs: &[
        Output::number("omega", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::number("N", "N", Quantity::Rate, "1/s"),
        Output::number("zeta", "δ", Quantity::Dimensionless, ""),
        Output::text("regime", "regime"),
        Output::number("omega_d", "ω₁", Quantity::AngularFrequency, "rad/s"),
        Output::number("log_dec", "Λ", Quantity::Dimensionless, ""),
        Output::number("t_half", "t_½", Quantity::Time, "s"),
        Output::number("C", "C", Quantity::Length, "mm"),
    ],
    plots: &["displacement"],
    presets: &[
        Preset {
            id: "light",
            values: "m=100&k=19620&b=200&x0=20 mm&v0=0",
        },
        Preset {
            id: "critical",
            values: "m=100&k=19620&b=2801.428207&x0=20 mm&v0=0",
        },
        Preset {
            id: "over",
            values: "m=100&k=19620&b=8000&x0=20 mm&v0=0",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let osc = Oscillator::new(values.num("m")?, values.num("k")?, values.num("b")?)?;
    let motion = osc.free(values.num("x0")?, values.num("v0")?);
    let (w, n, regime) = (osc.omega(), osc.n(), osc.regime());
    let mut out = Computed::default();
    out.num("omega", w)
        .num("N", n)
        .num("zeta", osc.zeta())
        .word("regime", regime.id());
    if let Some(w1) = osc.omega_d() {
        out.num("omega_d", w1);
    }
    if let Some(l) = osc.log_dec() {
        out.num("log_dec", l);
    }
    if let Some(t) = osc.half_life() {
        out.num("t_half", t);
    }
    if let Some(c) = motion.amplitude() {
        out.num("C", c);
    }
    // Long enough to see the decay: a few time constants, at least 3 and at
    // most 15 periods, but never much beyond the decay (near δ = 1 the
    // period grows without bound while the motion dies out within 8/N).
    let period = 2.0 * std::f64::consts::PI / osc.omega_d().unwrap_or(w);
    let t_end = match regime {
        Regime::Under if n > 0.0 => (4.0 / n).max(3.0 * period).min(15.0 * period).min(8.0 / n),
        Regime::Under => 4.0 * period,
        Regime::Critical | Regime::Over => 6.0 / osc.decay_rate(),
    };
    if !(t_end.is_finite() && t_end > 0.0) {
        return Err(VibrationError::OutOfRange.into());
    }
    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    let mut series = vec![Series::new(
        "x(t)",
        on_grid(0.0, t_end, &motion.x_on_grid(t_end, 1000)),
        0,
    )
    .strong()];
    // Near δ = 1 the envelope C e^(−Nt) starts far above the motion (C grows
    // as 1/ω₁): drawn, it would flatten x(t) to a line.
    let x_max = series[0]
        .points
        .iter()
        .fold(0.0f64, |a, p| a.max(p.1.abs()));
    if motion.amplitude().is_some_and(|c| c <= 5.0 * x_max) {
        let env = |sign: f64| {
            sample(0.0, t_end, 200, move |t| {
                sign * motion.envelope(t).unwrap_or(0.0)
            })
        };
        series.push(Series::new(Label::key(key::LEGEND_ENVELOPE), env(1.0), 1).dashed());
        series.push(Series::new("", env(-1.0), 1).dashed());
    }
    out.plots.push(Plot {
        series,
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
        LEGEND_ENVELOPE = "damped-vibration.legend.envelope",
    }
}
