//! Sec. 5.5, Table 5.1 (extended): elastic and plastic section moduli.

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::bending::Section;
use crate::plot::{Axis, Fill, Plot, Series};
use crate::units::Quantity;

const RECT: &[&str] = &["rectangle"];
const ROUND: &[&str] = &["circle", "tube"];
const TUBE: &[&str] = &["tube"];
const I_BEAM: &[&str] = &["i-beam"];

pub static CALCULATOR: Calculator = Calculator {
    id: "section-moduli",
    chapter: 5,
    section: "5.5",
    formulas: r#"
(5.13) `M_M` = `σ_Y`*Z_pl ! implicit; Z_pl = int(abs(z), S, 0, S) ! implicit; Z = J/z_max
       ; z_max[mm] = h/2 when shape = rectangle; z_max[mm] = D/2 when shape = circle|tube
       ; z_max[mm] = H/2 when shape = i-beam
(Table 5.1) "rectangle:" Z = b*h^2/6 when shape = rectangle; Z_pl = b*h^2/4 when shape = rectangle
       ; "circle:" Z = pi*D^3/32 when shape = circle; Z_pl = D^3/6 when shape = circle
()     [shape = tube] "tube:" Z = pi*(D^4 - d^4)/(32*D); Z_pl = (D^3 - d^3)/6
()     [shape = i-beam] "I:" J = (B*H^3 - (B - t_w)*(H - 2*t_f)^3)/12
       ; Z_pl = B*t_f*(H - t_f) + t_w*(H - 2*t_f)^2/4
"#,
    inputs: &[
        Input::choice(
            "shape",
            &["rectangle", "circle", "tube", "i-beam"],
            "rectangle",
        ),
        Input::number("b", "b", Quantity::Length, "20", "mm")
            .positive()
            .when("shape", RECT),
        Input::number("h", "h", Quantity::Length, "40", "mm")
            .positive()
            .when("shape", RECT),
        Input::number("D", "D", Quantity::Length, "40", "mm")
            .positive()
            .when("shape", ROUND),
        Input::number("d", "d", Quantity::Length, "30", "mm")
            .non_negative()
            .when("shape", TUBE),
        Input::number("B", "B", Quantity::Length, "100", "mm")
            .positive()
            .when("shape", I_BEAM),
        Input::number("H", "H", Quantity::Length, "200", "mm")
            .positive()
            .when("shape", I_BEAM),
        Input::number("t_f", "t_f", Quantity::Length, "8.5", "mm")
            .positive()
            .when("shape", I_BEAM),
        Input::number("t_w", "t_w", Quantity::Length, "5.6", "mm")
            .positive()
            .when("shape", I_BEAM),
    ],
    outputs: &[
        Output::number("Z", "Z", Quantity::SectionModulus, "mm³"),
        Output::number("Z_pl", "Z_pl", Quantity::SectionModulus, "mm³"),
        Output::number("ratio", "Z_pl/Z", Quantity::Dimensionless, ""),
        Output::number("J", "J", Quantity::SecondMoment, "mm⁴"),
        Output::number("S", "S", Quantity::Area, "mm²"),
    ],
    plots: &["section"],
    presets: &[
        Preset {
            id: "rectangle",
            values: "shape=rectangle&b=20 mm&h=40 mm",
        },
        Preset {
            id: "circle",
            values: "shape=circle&D=40 mm",
        },
        Preset {
            id: "tube",
            values: "shape=tube&D=60 mm&d=50 mm",
        },
        Preset {
            id: "i-beam",
            values: "shape=i-beam&B=100 mm&H=200 mm&t_f=8.5 mm&t_w=5.6 mm",
        },
    ],
    compute,
};

/// The section the inputs describe.
pub(crate) fn section(values: &Values) -> Result<Section, CalcError> {
    Ok(match values.choice("shape")? {
        "circle" => Section::Circle {
            d: values.num("D")?,
        },
        "tube" => Section::Tube {
            d_out: values.num("D")?,
            d_in: values.num("d")?,
        },
        "i-beam" => Section::IBeam {
            b: values.num("B")?,
            h: values.num("H")?,
            t_f: values.num("t_f")?,
            t_w: values.num("t_w")?,
        },
        _ => Section::Rectangle {
            b: values.num("b")?,
            h: values.num("h")?,
        },
    }
    .validated()?)
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let s = section(values)?;
    let p = s.properties();
    let mut out = Computed::default();
    out.num("Z", p.z)
        .num("Z_pl", p.z_pl)
        .num("ratio", p.ratio())
        .num("J", p.j)
        .num("S", p.area);
    if !values.wants_plots() {
        return Ok(out);
    }
    out.plots.push(section_plot(&s, p.z_max));
    Ok(out)
}

/// The section to scale, shaded, with its neutral axis.
fn section_plot(s: &Section, z_max: f64) -> Plot {
    let rings = s.outline();
    // One polygon: the outline, then the bore traced backwards (a hole
    // under both the non-zero and the even-odd fill rule).
    let mut shaded: Vec<(f64, f64)> = rings[0].clone();
    for ring in &rings[1..] {
        shaded.extend(ring.iter().rev());
        shaded.push(rings[0][0]);
    }
    let half_width = rings[0].iter().fold(0.0f64, |w, p| w.max(p.0.abs()));
    let mut series: Vec<Series> = rings
        .iter()
        .enumerate()
        .map(|(n, ring)| {
            Series::new(
                if n == 0 {
                    Label::key(key::LEGEND_OUTLINE)
                } else {
                    Label::default()
                },
                ring.clone(),
                0,
            )
        })
        .collect();
    series.push(
        Series::new(
            Label::key(key::LEGEND_NEUTRAL_AXIS),
            vec![
                (-1.25 * half_width.max(0.5 * z_max), 0.0),
                (1.25 * half_width.max(0.5 * z_max), 0.0),
            ],
            3,
        )
        .dashed(),
    );
    Plot {
        series,
        fills: vec![Fill {
            label: Label::default(),
            points: shaded,
            color: 0,
        }],
        equal_aspect: true,
        ..Plot::new(
            "section",
            Axis::new("y", Quantity::Length),
            Axis::new("z", Quantity::Length),
        )
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_NEUTRAL_AXIS = "section-moduli.legend.neutral_axis",
        LEGEND_OUTLINE = "section-moduli.legend.outline",
    }
}
