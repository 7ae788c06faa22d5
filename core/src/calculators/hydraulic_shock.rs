//! Sec. 3.5: hydraulic shock at a valve closing the end of a pipe.

use crate::message::{Label, MessageArg};
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::waves::hydraulic_shock;
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "hydraulic-shock",
    chapter: 3,
    section: "3.5",
    formulas: r#"
(3.13) c_h = sqrt(K/rho)
(3.14) p_h = v0*sqrt(rho*K)
()     p_max = p_h*min(1, 2*L_pipe/(c_h*t_close))
()     p(t) = rho*c_h*(Δv(t) + 2*Σ_k((-1)^k*Δv(t - k*t_reflect))) ! plot
"#,
    inputs: &[
        Input::number("K", "K", Quantity::Pressure, "2.1", "GPa").positive(),
        Input::number("rho", "ρ", Quantity::Density, "1000", "kg/m³").positive(),
        Input::number("v0", "v₀", Quantity::Velocity, "2", "m/s").non_negative(),
        Input::number("L_pipe", "L", Quantity::Length, "500", "m").positive(),
        Input::number("t_close", "t_close", Quantity::Time, "0", "s").non_negative(),
    ],
    outputs: &[
        Output::number("c_h", "c_h", Quantity::Velocity, "m/s"),
        Output::number("p_h", "p_h", Quantity::Pressure, "bar"),
        Output::number("t_reflect", "2L/c_h", Quantity::Time, "s"),
        Output::text("sudden", ""),
        Output::number("p_max", "p_max", Quantity::Pressure, "bar"),
    ],
    plots: &["valve-pressure"],
    presets: &[
        Preset {
            id: "water-sudden",
            values: "K=2.1 GPa&rho=1000&v0=2&L_pipe=500&t_close=0",
        },
        Preset {
            id: "water-gradual",
            values: "K=2.1 GPa&rho=1000&v0=2&L_pipe=500&t_close=3 s",
        },
        Preset {
            id: "oil",
            values: "K=1.5 GPa&rho=870&v0=5&L_pipe=10&t_close=5 ms",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let h = hydraulic_shock(
        values.num("K")?,
        values.num("rho")?,
        values.num("v0")?,
        values.num("L_pipe")?,
        values.num("t_close")?,
    )?;
    let mut out = Computed::default();
    out.num("c_h", h.c_h)
        .num("p_h", h.p_h)
        .num("t_reflect", h.t_reflect)
        .flag("sudden", h.sudden)
        .num("p_max", h.p_max);
    if !h.sudden {
        out.note(
            key::NOTE_GRADUAL,
            vec![MessageArg::ratio(h.t_reflect / h.t_close)],
        );
    }

    if !values.wants_plots() {
        return Ok(out);
    }
    // p(t) is piecewise linear with corners at k·2L/c and t_close + k·2L/c:
    // both sides of every corner give the exact polyline.
    let t_r = h.t_reflect;
    // At most 400 round trips: the plot stays readable and quick.
    let window = (h.t_close + 4.0 * t_r).min(400.0 * t_r);
    let steps = (window / t_r).ceil() as usize + 1;
    let mut corners: Vec<f64> = (0..=steps)
        .flat_map(|k| [k as f64 * t_r, h.t_close + k as f64 * t_r])
        .filter(|&t| t <= window)
        .collect();
    corners.push(window);
    corners.sort_by(f64::total_cmp);
    corners.dedup();
    let eps = 1e-9 * t_r;
    let course: Vec<(f64, f64)> = corners
        .iter()
        .flat_map(|&t| {
            [
                (t, h.valve_pressure(t - eps)),
                (t, h.valve_pressure(t + eps)),
            ]
        })
        .collect();
    let mut series = vec![Series::new(Label::key(key::LEGEND_VALVE), course, 0).strong()];
    if !h.sudden {
        series.push(
            Series::new(
                Label::key(key::LEGEND_JOUKOWSKY),
                vec![(0.0, h.p_h), (window, h.p_h)],
                1,
            )
            .dashed()
            .faint(),
        );
    }
    let markers = vec![Marker {
        x: t_r,
        y: h.valve_pressure(t_r - eps),
        label: "2L/c".into(),
    }];
    out.plots.push(Plot {
        series,
        markers,
        ..Plot::new(
            "valve-pressure",
            Axis::new("t", Quantity::Time),
            Axis::new("Δp", Quantity::Pressure),
        )
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_JOUKOWSKY = "hydraulic-shock.legend.joukowsky",
        LEGEND_VALVE = "hydraulic-shock.legend.valve",
        NOTE_GRADUAL = "hydraulic-shock.note.gradual",
    }
}
