//! Choosing an industrial shock absorber: the energy balance per cycle and
//! per hour, effective mass, peak force and deceleration (after Sec. 6.8).

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::absorbers::{absorber_count, size, Motion, Sizing};
use crate::plot::{Axis, Fill, Plot, Series};
use crate::units::{Quantity, STANDARD_GRAVITY};

const LINEAR: &[&str] = &["horizontal", "free-fall", "inclined"];
const FALLING: &[&str] = &["free-fall", "inclined"];
const ROTATING: &[&str] = &["rotating"];

pub static CALCULATOR: Calculator = Calculator {
    id: "shock-absorber-sizing",
    chapter: 6,
    section: "6.8",
    formulas: r#"
()     E_kin = 1/2*m*v_impact^2 when motion != rotating "or" E_kin = 1/2*J*omega^2 when motion = rotating
       ; E_drive = F_drive*s
()     F_drive = F when motion = horizontal; F_drive = F + m*g when motion = free-fall
       ; F_drive = F + m*g*sin(angle) when motion = inclined; F_drive = T//R when motion = rotating
       ; v_impact = sqrt(2*g*h) when motion = free-fall|inclined "or" v_impact = omega*R when motion = rotating
()     E_total = E_kin + E_drive; P_mean = E_total*cycles; m_eff = 2*E_total/v_impact^2
(4.11) F_peak = E_total/(eta*s); a_max = (F_peak - F_drive)/m when motion != rotating
"#,
    inputs: &[
        Input::choice(
            "motion",
            &["horizontal", "free-fall", "inclined", "rotating"],
            "horizontal",
        ),
        Input::number("m", "m", Quantity::Mass, "100", "kg")
            .positive()
            .when("motion", LINEAR),
        Input::number("v", "v", Quantity::Velocity, "1.5", "m/s")
            .positive()
            .when("motion", &["horizontal"]),
        Input::number("h", "h", Quantity::Length, "100", "mm")
            .positive()
            .when("motion", FALLING),
        Input::number("angle", "α", Quantity::Angle, "30", "deg")
            .bounds(
                crate::model::Bound::Inclusive(0.0),
                crate::model::Bound::Inclusive(std::f64::consts::FRAC_PI_2),
            )
            .when("motion", &["inclined"]),
        Input::number("F", "F", Quantity::Force, "400", "N")
            .non_negative()
            .when("motion", LINEAR),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²")
            .positive()
            .when("motion", FALLING),
        Input::number("J", "J", Quantity::MomentOfInertia, "20", "kg·m²")
            .positive()
            .when("motion", ROTATING),
        Input::number("omega", "ω", Quantity::AngularFrequency, "2", "rad/s")
            .positive()
            .when("motion", ROTATING),
        Input::number("T", "T", Quantity::Moment, "50", "N·m")
            .non_negative()
            .when("motion", ROTATING),
        Input::number("R", "R", Quantity::Length, "0.5", "m")
            .positive()
            .when("motion", ROTATING),
        Input::number("s", "s", Quantity::Length, "50", "mm").positive(),
        Input::number("cycles", "c", Quantity::Rate, "500", "1/h").non_negative(),
        Input::number("count", "N", Quantity::Count, "1", "").bounds(
            crate::model::Bound::Inclusive(1.0),
            crate::model::Bound::Inclusive(100.0),
        ),
        Input::number("eta", "η", Quantity::Dimensionless, "0.85", "").bounds(
            crate::model::Bound::Exclusive(0.0),
            crate::model::Bound::Inclusive(1.0),
        ),
    ],
    outputs: &[
        Output::number("v_impact", "v", Quantity::Velocity, "m/s"),
        Output::number("F_drive", "F_drive", Quantity::Force, "N"),
        Output::number("E_kin", "E_kin", Quantity::Energy, "J"),
        Output::number("E_drive", "E_drive", Quantity::Energy, "J"),
        Output::number("E_total", "E_total", Quantity::Energy, "J"),
        Output::number("E_hour", "E_hour", Quantity::Energy, "kJ"),
        Output::number("P_mean", "P_mean", Quantity::Power, "W"),
        Output::number("m_eff", "m_eff", Quantity::Mass, "kg"),
        Output::number("F_peak", "F_peak", Quantity::Force, "kN"),
        Output::number("a_max", "a_max", Quantity::Acceleration, "m/s²"),
        Output::number("a_max_g", "a_max/g", Quantity::Dimensionless, ""),
        Output::number("t_stop", "t_stop", Quantity::Time, "ms"),
        Output::number("E_total_each", "E_total/N", Quantity::Energy, "J"),
        Output::number("E_hour_each", "E_hour/N", Quantity::Energy, "kJ"),
        Output::number("m_eff_each", "m_eff/N", Quantity::Mass, "kg"),
        Output::number("F_peak_each", "F_peak/N", Quantity::Force, "kN"),
    ],
    plots: &["energy"],
    presets: &[
        Preset {
            id: "conveyor",
            values:
                "motion=horizontal&m=100 kg&v=1.5 m/s&F=400 N&s=50 mm&cycles=500&count=1&eta=0.85",
        },
        Preset {
            id: "drop",
            values: "motion=free-fall&m=50 kg&h=300 mm&F=0&s=25 mm&cycles=120&count=2",
        },
        Preset {
            id: "ramp",
            values: "motion=inclined&m=250 kg&h=500 mm&angle=20 deg&F=0&s=75 mm&cycles=60",
        },
        Preset {
            id: "swing-arm",
            values: "motion=rotating&J=20 kg·m²&omega=2 rad/s&T=50 N·m&R=0.5 m&s=25 mm&cycles=900",
        },
    ],
    compute,
};

fn motion(values: &Values) -> Result<Motion, CalcError> {
    Ok(match values.choice("motion")? {
        "free-fall" => Motion::FreeFall {
            m: values.num("m")?,
            h: values.num("h")?,
            f: values.num("F")?,
            g: values.num("g")?,
        },
        "inclined" => Motion::Inclined {
            m: values.num("m")?,
            h: values.num("h")?,
            angle: values.num("angle")?,
            f: values.num("F")?,
            g: values.num("g")?,
        },
        "rotating" => Motion::Rotating {
            j: values.num("J")?,
            omega: values.num("omega")?,
            torque: values.num("T")?,
            radius: values.num("R")?,
        },
        _ => Motion::Horizontal {
            m: values.num("m")?,
            v: values.num("v")?,
            f: values.num("F")?,
        },
    })
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    crate::calculators::representable::representable(results(values)?)
}

fn results(values: &Values) -> Result<Computed, CalcError> {
    let stroke = values.num("s")?;
    let sizing = size(
        motion(values)?,
        stroke,
        values.num("cycles")?,
        values.num("eta")?,
    )?;
    let count = absorber_count(values.num("count")?)?;
    let mut out = Computed::default();
    out.num("v_impact", sizing.v)
        .num("F_drive", sizing.f_drive)
        .num("E_kin", sizing.e_kin)
        .num("E_drive", sizing.e_drive)
        .num("E_total", sizing.e_total)
        .num("E_hour", sizing.e_hour)
        .num("P_mean", sizing.p_mean)
        .num("m_eff", sizing.m_eff)
        .num("F_peak", sizing.f_peak)
        .num("a_max", sizing.a_max)
        .num("a_max_g", sizing.a_max / STANDARD_GRAVITY)
        .num("t_stop", sizing.t_stop);
    if count > 1.0 {
        out.num("E_total_each", sizing.e_total / count)
            .num("E_hour_each", sizing.e_hour / count)
            .num("m_eff_each", sizing.m_eff / count)
            .num("F_peak_each", sizing.f_peak / count);
    }
    if sizing.f_peak <= sizing.f_drive {
        out.note(key::NOTE_DRIVE_EXCEEDS, vec![]);
    }
    if !values.wants_plots() {
        return Ok(out);
    }
    out.plots.push(energy_plot(&sizing, stroke));
    Ok(out)
}

/// The energy the absorber has taken over its stroke, split into the
/// kinetic energy at contact and the drive work added along the stroke.
fn energy_plot(sizing: &Sizing, stroke: f64) -> Plot {
    let (e_kin, e_total) = (sizing.e_kin, sizing.e_total);
    Plot {
        series: vec![
            Series::new(
                "E_kin + F_drive·x",
                vec![(0.0, e_kin), (stroke, e_total)],
                0,
            )
            .strong(),
            Series::new("E_kin", vec![(0.0, e_kin), (stroke, e_kin)], 2).dashed(),
        ],
        fills: vec![
            Fill {
                label: Label::key(key::LEGEND_KINETIC),
                points: vec![(0.0, 0.0), (stroke, 0.0), (stroke, e_kin), (0.0, e_kin)],
                color: 2,
            },
            Fill {
                label: Label::key(key::LEGEND_DRIVE),
                points: vec![(0.0, e_kin), (stroke, e_kin), (stroke, e_total)],
                color: 1,
            },
        ],
        ..Plot::new(
            "energy",
            Axis::new("x", Quantity::Length),
            Axis::new("E", Quantity::Energy),
        )
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_DRIVE = "shock-absorber-sizing.legend.drive",
        LEGEND_KINETIC = "shock-absorber-sizing.legend.kinetic",
        NOTE_DRIVE_EXCEEDS = "shock-absorber-sizing.note.drive_exceeds",
    }
}
