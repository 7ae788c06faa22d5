//! Sec. 6.1: a ring under n equally spaced radial forces, with the corrected
//! collapse load and flattening work (errata A6, A10, decision D9).

use crate::message::{Label, MessageArg};
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::rings::{Ring, Section, PLANE_STRAIN_FACTOR, PLANE_STRAIN_FACTOR_BOOK};
use crate::plot::{sample, Axis, Fill, Marker, Plot, Series};
use crate::units::{measure, Quantity};

pub(crate) const SECTIONS: &[&str] = &["rectangle", "round", "moduli"];

pub static CALCULATOR: Calculator = Calculator {
    id: "ring",
    chapter: 6,
    section: "6.1",
    formulas: r#"
(6.1)   M(phi) = 1/2*F*R*(2/pi - sin(phi)) ! plot "(n = 2)"
(6.10)  M_A = 1/2*F*R*(1/phi - cot(phi)); M_B = 1/2*F*R*(1/phi - 1/sin(phi)); phi = pi//n
(6.4–6.7) F_Y = sigma_Y*Z/(cA*R); F_pl1 = M_pl/(cA*R); M_pl = sigma_Y*Z_pl when plane_strain = off
(6.11*) F_collapse = (4*M_pl/R)*cot(pi/(2*n)) "(book: " F_collapse_book = 4*M_pl/(R*sin(pi//n))
        when plane_strain = off ")"
(6.9*)  [n = 2] W_flatten_mechanism = 2*pi*M_pl; F_collapse*2*R = 8*M_pl "(book: " W_flatten_book = 4*M_pl
        when plane_strain = off ")"
"#,
    inputs: &[
        Input::number("F", "F", Quantity::Force, "0.3", "kN").non_negative(),
        Input::number("R", "R", Quantity::Length, "50", "mm").positive(),
        Input::number("n", "n", Quantity::Count, "2", "").bounds(
            crate::model::Bound::Inclusive(2.0),
            crate::model::Bound::Inclusive(12.0),
        ),
        Input::number("sigma_Y", "σ_Y", Quantity::Pressure, "250", "MPa").positive(),
        Input::choice("section", SECTIONS, "rectangle"),
        Input::number("b", "b", Quantity::Length, "20", "mm")
            .positive()
            .when("section", &["rectangle"]),
        Input::number("h", "h", Quantity::Length, "3", "mm")
            .positive()
            .when("section", &["rectangle"]),
        Input::number("d", "d", Quantity::Length, "5", "mm")
            .positive()
            .when("section", &["round"]),
        Input::number("Z", "Z", Quantity::Volume, "30", "mm³")
            .positive()
            .when("section", &["moduli"]),
        Input::number("Z_pl", "Z_pl", Quantity::Volume, "45", "mm³")
            .positive()
            .when("section", &["moduli"]),
        Input::choice("plane_strain", &["off", "on"], "off"),
    ],
    outputs: &[
        Output::number("M_A", "M_A", Quantity::Moment, "N·m"),
        Output::number("M_B", "M_B", Quantity::Moment, "N·m"),
        Output::number("cA", "c_A", Quantity::Dimensionless, ""),
        Output::number("cB", "c_B", Quantity::Dimensionless, ""),
        Output::number("hoop_force_B", "N_B", Quantity::Force, "N"),
        Output::number("Z", "Z", Quantity::Volume, "mm³"),
        Output::number("Z_pl", "Z_pl", Quantity::Volume, "mm³"),
        Output::number("F_Y", "F_Y", Quantity::Force, "kN"),
        Output::number("M_pl", "M_pl", Quantity::Moment, "N·m"),
        Output::number("F_pl1", "F_pl,1", Quantity::Force, "kN"),
        Output::number("F_collapse", "F_collapse", Quantity::Force, "kN"),
        Output::number("F_collapse_book", "F_pl,n,book", Quantity::Force, "kN"),
        Output::number("W_flatten_mechanism", "W_mech", Quantity::Energy, "J"),
        Output::number("W_flatten_book", "L_book", Quantity::Energy, "J"),
        Output::number("W_const_force_2R", "F_collapse·2R", Quantity::Energy, "J"),
    ],
    plots: &["moment", "flattening"],
    presets: &[
        Preset {
            id: "two-forces",
            values: "n=2&section=rectangle&b=20 mm&h=3 mm&R=50 mm&sigma_Y=250 MPa",
        },
        Preset {
            id: "four-forces",
            values: "n=4&section=rectangle&b=20 mm&h=3 mm&R=50 mm&sigma_Y=250 MPa",
        },
        Preset {
            id: "round-wire",
            values: "n=2&section=round&d=5 mm&R=30 mm&sigma_Y=300 MPa",
        },
        Preset {
            id: "tube-slice",
            values: "n=2&section=rectangle&b=100 mm&h=3 mm&R=50 mm&sigma_Y=250 MPa&plane_strain=on",
        },
    ],
    compute,
};

/// The section chosen on a page with the `section` input and its fields.
pub(crate) fn section(values: &Values) -> Result<Section, CalcError> {
    Ok(match values.choice("section")? {
        "round" => Section::Round {
            d: values.num("d")?,
        },
        "moduli" => Section::Moduli {
            z: values.num("Z")?,
            z_pl: values.num("Z_pl")?,
        },
        _ => Section::Rectangle {
            b: values.num("b")?,
            h: values.num("h")?,
        },
    })
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    crate::calculators::representable::representable(results(values)?)
}

fn results(values: &Values) -> Result<Computed, CalcError> {
    let force = values.num("F")?;
    let plane_strain = values.choice("plane_strain")? == "on";
    let ring = Ring::new(
        values.num("n")?,
        values.num("R")?,
        section(values)?,
        values.num("sigma_Y")?,
        plane_strain,
    )?;
    let mut out = Computed::default();
    out.num("M_A", ring.c_a * force * ring.r)
        .num("M_B", ring.c_b * force * ring.r)
        .num("cA", ring.c_a)
        .num("cB", ring.c_b)
        .num("hoop_force_B", ring.hoop_force_b(force))
        .num("Z", ring.z)
        .num("Z_pl", ring.z_pl)
        .num("F_Y", ring.f_yield())
        .num("M_pl", ring.m_pl())
        .num("F_pl1", ring.f_first_hinge())
        .num("F_collapse", ring.f_collapse())
        .num("F_collapse_book", ring.f_collapse_book());
    let kn = |f: f64| measure(f, Quantity::Force, "kN");
    let joules = |w: f64| measure(w, Quantity::Energy, "J");
    if ring.n == 2 {
        out.num("W_flatten_mechanism", ring.w_mechanism())
            .num("W_flatten_book", ring.w_flatten_book())
            .num("W_const_force_2R", ring.f_collapse() * 2.0 * ring.r);
        out.note(
            key::NOTE_FLATTENING,
            vec![
                joules(ring.w_flatten_book()),
                joules(ring.w_mechanism()),
                joules(ring.f_collapse() * 2.0 * ring.r),
            ],
        );
    } else {
        out.note(
            key::NOTE_COLLAPSE,
            vec![kn(ring.f_collapse_book()), kn(ring.f_collapse())],
        );
    }
    if plane_strain {
        out.note(
            key::NOTE_PLANE_STRAIN,
            vec![
                MessageArg::ratio(PLANE_STRAIN_FACTOR),
                MessageArg::ratio(PLANE_STRAIN_FACTOR_BOOK),
            ],
        );
    }
    if force > ring.f_yield() {
        out.note(key::NOTE_BEYOND_YIELD, vec![kn(ring.f_yield())]);
    }
    if !values.wants_plots() {
        return Ok(out);
    }
    plots(&mut out, &ring, force);
    Ok(out)
}

fn plots(out: &mut Computed, ring: &Ring, force: f64) {
    let angle = Axis::new("φ", Quantity::Angle);
    let full = 2.0 * std::f64::consts::PI;
    let marks = |k: usize, label: &'static str, y: f64, offset: f64| Marker {
        x: offset + k as f64 * 2.0 * ring.phi0(),
        y,
        label: label.into(),
    };
    let mut markers: Vec<Marker> = (0..ring.n)
        .map(|k| marks(k, "A", ring.c_a * force * ring.r, 0.0))
        .collect();
    markers.extend((0..ring.n).map(|k| marks(k, "B", ring.c_b * force * ring.r, ring.phi0())));
    out.plots.push(Plot {
        series: vec![Series::new(
            "M(φ)",
            sample(0.0, full, 360, |phi| ring.moment(force, phi)),
            0,
        )],
        markers,
        ..Plot::new("moment", angle, Axis::new("M", Quantity::Moment))
    });
    let curve = ring.flattening_curve(200);
    let end = curve.last().map_or(ring.r, |p| p.0);
    let mut area = curve.clone();
    area.push((end, 0.0));
    area.insert(0, (0.0, 0.0));
    out.plots.push(Plot {
        series: vec![
            Series::new(Label::key(key::LEGEND_MECHANISM), curve, 1).strong(),
            Series::new(
                Label::key(key::LEGEND_COLLAPSE),
                vec![(0.0, ring.f_collapse()), (end, ring.f_collapse())],
                2,
            )
            .dashed(),
        ],
        markers: vec![Marker {
            x: 0.0,
            y: ring.f_collapse(),
            label: "F_collapse".into(),
        }],
        fills: vec![Fill {
            label: Label::key(key::LEGEND_WORK),
            points: area,
            color: 1,
        }],
        ..Plot::new(
            "flattening",
            Axis::new("δ", Quantity::Length),
            Axis::new("F", Quantity::Force),
        )
    });
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_COLLAPSE = "ring.legend.collapse",
        LEGEND_MECHANISM = "ring.legend.mechanism",
        LEGEND_WORK = "ring.legend.work",
        NOTE_BEYOND_YIELD = "ring.note.beyond_yield",
        NOTE_COLLAPSE = "ring.note.collapse",
        NOTE_FLATTENING = "ring.note.flattening",
        NOTE_PLANE_STRAIN = "ring.note.plane_strain",
    }
}
