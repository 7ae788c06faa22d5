//! Sec. 6.8: hydraulic shock absorber of constant deceleration, its orifice
//! profile, and a real body of another mass or speed (B5, D6).

use crate::message::{Label, MessageArg};
use crate::model::{CalcError, Calculator, Computed, Input, OutValue, Output, Preset, Values};
use crate::physics::hydraulic_damper::{check_positions, mean_power, Damper, OffDesign};
use crate::plot::{sample, Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity};

pub static CALCULATOR: Calculator = Calculator {
    id: "hydraulic-damper",
    chapter: 6,
    section: "6.8",
    formulas: r#"
(6.26–6.27) p = xi*rho*v_k^2/2; v_k = v0*S_p/S0 = sqrt(2*p/(xi*rho))
(6.28)      p = xi*rho*S_p^2/2*(v(x)/S(x))^2 ! plot
(6.30, 6.34) v(x) = v0*sqrt(1 - x//x_b) ! plot; a_b = v0^2/(2*x_b)
(6.31*)     F_b = m*a_b = p*S_p
(6.32–6.33) S(x) = S0*sqrt(1 - x//x_b) ! plot; S0 = sqrt(xi*rho*S_p^3*x_b//m)
(6.35–6.36) W = m*v0^2/2; P_mean = W/t_cycle
()          "real body:" v(x) = v0_real*(1 - x//x_b)^(m//(2*m_real)) ! plot; F(x) = m*v(x)^2/(2*x_b*(1 - x//x_b)) ! plot
"#,
    inputs: &[
        Input::number("xi", "ξ", Quantity::Dimensionless, "2", "").positive(),
        Input::number("rho", "ρ", Quantity::Density, "870", "kg/m³").positive(),
        Input::number("S_p", "S_p", Quantity::Area, "10", "cm²").positive(),
        Input::number("m", "m", Quantity::Mass, "500", "kg").positive(),
        Input::number("x_b", "x_b", Quantity::Length, "50", "mm").positive(),
        Input::number("v0", "v₀", Quantity::Velocity, "1.5", "m/s").positive(),
        Input::number("m_real", "m′", Quantity::Mass, "600", "kg").positive(),
        Input::number("v0_real", "v₀′", Quantity::Velocity, "1.5", "m/s").positive(),
        // x = 0, where the body meets the damper, is a position of the stroke too.
        Input::non_negative_list(
            "x_rel",
            "x/x_b",
            Quantity::Dimensionless,
            "0.25, 0.5, 0.75, 0.9",
            "",
        ),
        Input::number("t_cycle", "t_cycle", Quantity::Time, "10", "s").positive(),
    ],
    outputs: &[
        Output::number("a_b", "a_b", Quantity::Acceleration, "m/s²"),
        Output::number("F_b", "F_b", Quantity::Force, "kN"),
        Output::number("p", "p", Quantity::Pressure, "bar"),
        Output::number("S0", "S₀", Quantity::Area, "mm²"),
        Output::number("v_k", "v_k", Quantity::Velocity, "m/s"),
        Output::number("t_b", "t_b", Quantity::Time, "ms"),
        Output::number("W", "W", Quantity::Energy, "J"),
        Output::number("P_mean", "P_mean", Quantity::Power, "W"),
        Output::list("S_at", "S(x)", Quantity::Area, "mm²"),
        Output::list("v_at", "v′(x)", Quantity::Velocity, "m/s"),
        Output::list("F_at", "F′(x)", Quantity::Force, "kN"),
        Output::list("vk_at", "v′_k(x)", Quantity::Velocity, "m/s"),
        Output::number("velocity_exponent", "m/(2m′)", Quantity::Dimensionless, ""),
        Output::number("F_initial_real", "F′₀", Quantity::Force, "kN"),
        Output::number("F_0p9_real", "F′(0.9 x_b)", Quantity::Force, "kN"),
        Output::number("t_to_0p9", "t′(0.9 x_b)", Quantity::Time, "ms"),
        Output::number("t_b_real", "t′_b", Quantity::Time, "ms"),
        Output::number("W_real", "W′", Quantity::Energy, "J"),
    ],
    plots: &["profile", "velocity", "force"],
    presets: &[
        Preset {
            id: "design",
            values: "m=500 kg&v0=1.5 m/s&m_real=500 kg&v0_real=1.5 m/s",
        },
        Preset {
            id: "heavier",
            values: "m=500 kg&v0=1.5 m/s&m_real=750 kg&v0_real=1.5 m/s",
        },
        Preset {
            id: "lighter",
            values: "m=500 kg&v0=1.5 m/s&m_real=200 kg&v0_real=1.5 m/s",
        },
        Preset {
            id: "faster",
            values: "m=500 kg&v0=1.5 m/s&m_real=500 kg&v0_real=2 m/s",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    crate::calculators::representable::representable(results(values)?)
}

fn results(values: &Values) -> Result<Computed, CalcError> {
    let damper = Damper::new(
        values.num("xi")?,
        values.num("rho")?,
        values.num("S_p")?,
        values.num("m")?,
        values.num("x_b")?,
        values.num("v0")?,
    )?;
    let d = damper.design();
    let real = damper.off_design(values.num("m_real")?, values.num("v0_real")?)?;
    let x_rel = values.list("x_rel")?;
    check_positions(x_rel)?;

    let mut out = Computed::default();
    out.num("a_b", d.a_b)
        .num("F_b", d.f_b)
        .num("p", d.p)
        .num("S0", d.s0)
        .num("v_k", damper.orifice_velocity())
        .num("t_b", d.t_b)
        .num("W", d.w)
        .num("P_mean", mean_power(d.w, values.num("t_cycle")?)?);
    let at = |f: &dyn Fn(f64) -> f64| OutValue::List(x_rel.iter().map(|u| f(*u)).collect());
    out.values
        .push(("S_at", at(&|u| damper.orifice(u * damper.x_b))));
    out.values.push(("v_at", at(&|u| real.velocity(u))));
    out.values.push(("F_at", at(&|u| real.force(u))));
    out.values
        .push(("vk_at", at(&|u| real.orifice_velocity(&damper, u))));
    out.num("velocity_exponent", real.exponent)
        .num("F_initial_real", real.f_initial)
        .num("F_0p9_real", real.force(0.9))
        .num("t_to_0p9", real.time_to(damper.x_b, 0.9))
        .num("W_real", 0.5 * real.m_real * real.v0_real * real.v0_real);
    if let Some(t) = real.t_b {
        out.num("t_b_real", t);
    }
    notes(&mut out, &damper, &real);
    if !values.wants_plots() {
        return Ok(out);
    }
    plots(&mut out, &damper, &real);
    Ok(out)
}

fn notes(out: &mut Computed, damper: &Damper, real: &OffDesign) {
    let force = |f: f64| measure(f, Quantity::Force, "kN");
    out.note(key::NOTE_SIGN, vec![]);
    if real.force_unbounded() {
        out.note(key::NOTE_UNBOUNDED, vec![force(real.force(0.9))]);
    }
    if real.t_b.is_none() {
        out.note(key::NOTE_NEVER_REACHES, vec![]);
    }
    if real.m_real == damper.m && real.v0_real != damper.v0 {
        let ratio = real.v0_real / damper.v0;
        out.note(
            key::NOTE_SPEED_RATIO,
            vec![MessageArg::ratio(ratio * ratio)],
        );
    }
}

fn plots(out: &mut Computed, damper: &Damper, real: &OffDesign) {
    let x_b = damper.x_b;
    let n = 200;
    let d = damper.design();
    let stroke = Axis::new("x", Quantity::Length);
    out.plots.push(Plot {
        series: vec![Series::new(
            "S/S₀",
            sample(0.0, 1.0, n, |u| (1.0 - u).sqrt()),
            0,
        )],
        ..Plot::new(
            "profile",
            Axis::new("x/x_b", Quantity::Dimensionless).unit(""),
            Axis::new("S/S₀", Quantity::Dimensionless).unit(""),
        )
    });
    let design_v = |x: f64| damper.v0 * (1.0 - x / x_b).max(0.0).sqrt();
    out.plots.push(Plot {
        series: vec![
            Series::new(
                Label::key(key::LEGEND_DESIGN),
                sample(0.0, x_b, n, design_v),
                0,
            ),
            Series::new(
                Label::key(key::LEGEND_REAL),
                sample(0.0, x_b, n, |x| real.velocity(x / x_b)),
                1,
            )
            .strong(),
        ],
        ..Plot::new(
            "velocity",
            stroke.clone(),
            Axis::new("v", Quantity::Velocity),
        )
    });
    // A force that grows without bound is drawn up to three times the design
    // force or 99 % of the stroke, whichever comes first.
    let cap = 3.0 * d.f_b.max(real.f_initial);
    let end = if real.force_unbounded() {
        let u_cap = 1.0 - (cap / real.f_initial).powf(1.0 / (2.0 * real.exponent - 1.0));
        u_cap.min(0.99)
    } else {
        1.0
    };
    let mut markers = Vec::new();
    if 0.9 <= end {
        markers.push(Marker {
            x: 0.9 * x_b,
            y: real.force(0.9),
            label: "0.9 x_b".into(),
        });
    }
    out.plots.push(Plot {
        series: vec![
            Series::new(
                Label::key(key::LEGEND_DESIGN),
                vec![(0.0, d.f_b), (x_b, d.f_b)],
                0,
            ),
            Series::new(
                Label::key(key::LEGEND_REAL),
                sample(0.0, end * x_b, n, |x| real.force(x / x_b)),
                1,
            )
            .strong(),
        ],
        markers,
        ..Plot::new("force", stroke, Axis::new("F", Quantity::Force))
    });
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_DESIGN = "hydraulic-damper.legend.design",
        LEGEND_REAL = "hydraulic-damper.legend.real",
        NOTE_NEVER_REACHES = "hydraulic-damper.note.never_reaches",
        NOTE_SIGN = "hydraulic-damper.note.sign",
        NOTE_SPEED_RATIO = "hydraulic-damper.note.speed_ratio",
        NOTE_UNBOUNDED = "hydraulic-damper.note.unbounded",
    }
}
