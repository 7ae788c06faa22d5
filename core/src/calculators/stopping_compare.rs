//! Sec. 4.1, Eq. (4.11), Fig. 4.4: which force course stops a body within a
//! given distance with the lowest peak force.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::stopping::{compare, ProfileKind};
use crate::plot::{sample, Axis, Plot, Series};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "stopping-compare",
    chapter: 4,
    section: "4.1",
    formulas: r#"
(4.11) `η_F` = CFE_$ = F_mean/F_max_$ for $ = constant|falling|spring|square; F_mean[kN] = E_kin/x_b
()     int(F(x), x, 0, x_b) = 1/2*m*v0^2 ! plot; v(x)/v0 = sqrt(1 - int(F, x, 0, x)/E_kin) ! plot
"#,
    inputs: &[
        Input::number("m", "m", Quantity::Mass, "1000", "kg").positive(),
        Input::number("v0", "v₀", Quantity::Velocity, "10", "km/h").positive(),
        Input::number("x_b", "x_b", Quantity::Length, "150", "mm").positive(),
    ],
    outputs: &[
        Output::number("E_kin", "E_kin", Quantity::Energy, "J"),
        Output::number("F_opt", "F_opt", Quantity::Force, "kN"),
        Output::number("a_opt", "a_opt", Quantity::Acceleration, "m/s²"),
        Output::number("F_max_constant", "F_max,a", Quantity::Force, "kN"),
        Output::number("CFE_constant", "CFE_a", Quantity::Dimensionless, ""),
        Output::number("F_max_falling", "F_max,b", Quantity::Force, "kN"),
        Output::number("CFE_falling", "CFE_b", Quantity::Dimensionless, ""),
        Output::number("F_max_spring", "F_max,c", Quantity::Force, "kN"),
        Output::number("CFE_spring", "CFE_c", Quantity::Dimensionless, ""),
        Output::number("F_max_square", "F_max,d", Quantity::Force, "kN"),
        Output::number("CFE_square", "CFE_d", Quantity::Dimensionless, ""),
        Output::number("a_max_square", "a_max,d", Quantity::Acceleration, "m/s²"),
    ],
    plots: &["forces", "velocities"],
    presets: &[
        Preset {
            id: "car-10kmh",
            values: "m=1000&v0=10 km/h&x_b=124.2 mm",
        },
        Preset {
            id: "train",
            values: "m=400 t&v0=15 km/h&x_b=1.5 m",
        },
    ],
    compute,
};

/// Work done by a course up to s = x/x_b, as a share of the energy absorbed.
fn work_share(kind: ProfileKind, s: f64) -> f64 {
    match kind {
        ProfileKind::Constant => s,
        ProfileKind::Falling => 2.0 * (s - 0.5 * s * s),
        ProfileKind::Spring => s * s,
        ProfileKind::Quadratic => s * s * s,
    }
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let (m, v0, x_b) = (values.num("m")?, values.num("v0")?, values.num("x_b")?);
    let r = compare(m, v0, x_b)?;
    let mut out = Computed::default();
    out.num("E_kin", r.e)
        .num("F_opt", r.f_opt)
        .num("a_opt", r.a_opt);
    for p in &r.profiles {
        let (f_id, cfe_id) = match p.kind {
            ProfileKind::Constant => ("F_max_constant", "CFE_constant"),
            ProfileKind::Falling => ("F_max_falling", "CFE_falling"),
            ProfileKind::Spring => ("F_max_spring", "CFE_spring"),
            ProfileKind::Quadratic => ("F_max_square", "CFE_square"),
        };
        out.num(f_id, p.f_max).num(cfe_id, p.cfe);
        if p.kind == ProfileKind::Quadratic {
            out.num("a_max_square", p.a_max);
        }
    }

    if !values.wants_plots() {
        return Ok(out);
    }
    let mut forces = Vec::new();
    let mut velocities = Vec::new();
    for (color, p) in r.profiles.iter().enumerate() {
        let label = Label::key(match p.kind {
            ProfileKind::Constant => key::LEGEND_PROFILE_CONSTANT,
            ProfileKind::Falling => key::LEGEND_PROFILE_FALLING,
            ProfileKind::Spring => key::LEGEND_PROFILE_SPRING,
            ProfileKind::Quadratic => key::LEGEND_PROFILE_SQUARE,
        });
        forces.push(Series::new(
            label.clone(),
            sample(0.0, x_b, 200, |x| p.force_at(x).unwrap_or(f64::NAN)),
            color,
        ));
        velocities.push(Series::new(
            label,
            sample(0.0, x_b, 200, |x| {
                v0 * (1.0 - work_share(p.kind, x / x_b)).max(0.0).sqrt()
            }),
            color,
        ));
    }
    out.plots.push(Plot {
        id: "forces",
        x: Axis::new("x", Quantity::Length),
        y: Axis::new("F", Quantity::Force),
        series: forces,
        markers: vec![],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    out.plots.push(Plot {
        id: "velocities",
        x: Axis::new("x", Quantity::Length),
        y: Axis::new("v", Quantity::Velocity),
        series: velocities,
        markers: vec![],
        cursor: None,
        equal_aspect: false,
        ..Plot::default()
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_PROFILE_CONSTANT = "legend.profile_constant",
        LEGEND_PROFILE_FALLING = "legend.profile_falling",
        LEGEND_PROFILE_SPRING = "legend.profile_spring",
        LEGEND_PROFILE_SQUARE = "legend.profile_square",
    }
}
