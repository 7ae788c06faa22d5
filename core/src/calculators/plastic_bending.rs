//! Sec. 5.5: elastic–plastic bending of a rectangular beam on two supports
//! loaded by a central force (Figs. 5.7–5.9, Eqs. (5.9)–(5.14)).

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::bending::{BendingState, PlasticBeam};
use crate::plot::{Axis, Fill, Marker, Plot, Series};
use crate::units::{measure, Quantity};

pub static CALCULATOR: Calculator = Calculator {
    id: "plastic-bending",
    chapter: 5,
    section: "5.5",
    formulas: r#"
(5.9)  sigma(z) = M/J*z ! plot; J = b*h^3/12
(5.10) M_K = sigma_Y*Z = sigma_Y*b*h^2/6; F_K = 4*M_K/l
(5.11) z_e = sqrt(3*(h^2/4 - M/(sigma_Y*b))) when state = elastic-plastic
(5.12–5.13) M_M = sigma_Y*b*h^2/4 = sigma_Y*Z_pl
(5.14) `σ_res` = `σ_el−pl` - `σ_f−el` ! plot; `σ_f−el` = M/J*z ! plot
       ; sigma_res_surface = sigma_Y - M/Z when state = elastic-plastic
       ; sigma_res_at_ze = sigma_Y - M*z_e/J when state = elastic-plastic
()     curvature_ratio = (h/2)/z_e when state = elastic-plastic
"#,
    inputs: &[
        Input::number("b", "b", Quantity::Length, "20", "mm").positive(),
        Input::number("h", "h", Quantity::Length, "40", "mm").positive(),
        Input::number("sigma_Y", "σ_Y", Quantity::Pressure, "235", "MPa").positive(),
        Input::number("l", "l", Quantity::Length, "1", "m").positive(),
        Input::number("M", "M", Quantity::Moment, "1600", "N·m").non_negative(),
    ],
    outputs: &[
        Output::text("state", "state"),
        Output::number("M_K", "M_K", Quantity::Moment, "N·m"),
        Output::number("M_M", "M_M", Quantity::Moment, "N·m"),
        Output::number("ratio", "M_M/M_K", Quantity::Dimensionless, ""),
        Output::number("F", "F = 4M/l", Quantity::Force, "kN"),
        Output::number("F_K", "F_K", Quantity::Force, "kN"),
        Output::number("F_M", "F_M", Quantity::Force, "kN"),
        Output::number("z_e", "z_e", Quantity::Length, "mm"),
        Output::number("curvature_ratio", "κ/κ_K", Quantity::Dimensionless, ""),
        Output::number("sigma_res_surface", "σ_res(h/2)", Quantity::Pressure, "MPa"),
        Output::number("sigma_res_at_ze", "σ_res(z_e)", Quantity::Pressure, "MPa"),
        Output::number("J", "J", Quantity::SecondMoment, "mm⁴"),
        Output::number("Z", "Z", Quantity::SectionModulus, "mm³"),
        Output::number("Z_pl", "Z_pl", Quantity::SectionModulus, "mm³"),
    ],
    plots: &["stress", "residual", "moment", "zone"],
    presets: &[
        Preset {
            id: "state-1",
            values: "b=20 mm&h=40 mm&sigma_Y=235 MPa&l=1 m&M=800 N·m",
        },
        Preset {
            id: "state-2",
            values: "b=20 mm&h=40 mm&sigma_Y=235 MPa&l=1 m&M=1253.3333333 N·m",
        },
        Preset {
            id: "state-3",
            values: "b=20 mm&h=40 mm&sigma_Y=235 MPa&l=1 m&M=1600 N·m",
        },
        Preset {
            id: "state-4",
            values: "b=20 mm&h=40 mm&sigma_Y=235 MPa&l=1 m&M=1880 N·m",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let beam = PlasticBeam::new(
        values.num("b")?,
        values.num("h")?,
        values.num("sigma_Y")?,
        values.num("l")?,
    )?;
    let m = values.num("M")?;
    let response = beam.respond(m)?;
    let state = beam.state(m);
    let mut out = Computed::default();
    out.word(
        "state",
        match state {
            BendingState::Elastic => "elastic",
            BendingState::ElasticPlastic => "elastic-plastic",
            BendingState::PlasticHinge => "plastic-hinge",
        },
    )
    .num("M_K", beam.m_k)
    .num("M_M", beam.m_m)
    .num("ratio", beam.section.ratio())
    .num("F", 4.0 * m / beam.l)
    .num("F_K", beam.f_k())
    .num("F_M", beam.f_m());
    match response {
        Some(r) => {
            out.num("z_e", r.z_e)
                .num("curvature_ratio", r.curvature_ratio)
                .num("sigma_res_surface", r.sigma_res_surface)
                .num("sigma_res_at_ze", r.sigma_res_at_ze);
        }
        None => {
            out.note(
                key::NOTE_HINGE,
                vec![
                    measure(m, Quantity::Moment, "N·m"),
                    measure(beam.m_m, Quantity::Moment, "N·m"),
                ],
            );
        }
    }
    out.num("J", beam.section.j)
        .num("Z", beam.section.z)
        .num("Z_pl", beam.section.z_pl);
    if !values.wants_plots() {
        return Ok(out);
    }
    // Beyond M_M no state exists; the plots then show the limit, the fully
    // plastic section at M_M.
    let m_shown = m.min(beam.m_m);
    out.plots.push(stress_plot(&beam, m_shown));
    out.plots.push(residual_plot(&beam, m_shown));
    out.plots.push(moment_plot(&beam, m_shown));
    out.plots.push(zone_plot(&beam, m_shown));
    Ok(out)
}

/// σ(z) through the depth under M, as (σ, z) points.
fn profile(beam: &PlasticBeam, m: f64, stress: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    let half = 0.5 * beam.h;
    let z_e = beam.z_e(m);
    // The kinks at ±z_e (and the jump at 0 of the fully plastic section)
    // are sampled exactly.
    let mut zs: Vec<f64> = (0..=80).map(|i| -half + beam.h * i as f64 / 80.0).collect();
    zs.extend([-z_e, z_e, -1e-12 * half, 1e-12 * half]);
    zs.sort_by(f64::total_cmp);
    zs.dedup();
    zs.into_iter().map(|z| (stress(z), z)).collect()
}

/// Fig. 5.8: the stress through the depth in states I–IV and now.
fn stress_plot(beam: &PlasticBeam, m: f64) -> Plot {
    let states = [
        (key::LEGEND_STATE_1, 0.5 * beam.m_k, 0),
        (key::LEGEND_STATE_2, beam.m_k, 1),
        (key::LEGEND_STATE_3, 0.5 * (beam.m_k + beam.m_m), 2),
        (key::LEGEND_STATE_4, beam.m_m, 3),
    ];
    let mut series: Vec<Series> = states
        .iter()
        .map(|&(label, moment, color)| {
            Series::new(
                Label::key(label),
                profile(beam, moment, |z| beam.stress(moment, z)),
                color,
            )
            .faint()
        })
        .collect();
    series.push(
        Series::new(
            Label::key(key::LEGEND_CURRENT),
            profile(beam, m, |z| beam.stress(m, z)),
            4,
        )
        .strong(),
    );
    let z_e = beam.z_e(m);
    let mut markers = Vec::new();
    if z_e < 0.5 * beam.h {
        markers.push(Marker {
            x: beam.stress(m, z_e),
            y: z_e,
            label: "z_e".into(),
        });
    }
    Plot {
        series,
        markers,
        ..Plot::new(
            "stress",
            Axis::new("σ", Quantity::Pressure).unit("MPa"),
            Axis::new("z", Quantity::Length),
        )
    }
}

/// Fig. 5.9: the stress under load, the fictive elastic stress and their
/// difference, the residual stress after unloading (5.14).
fn residual_plot(beam: &PlasticBeam, m: f64) -> Plot {
    let el_pl = profile(beam, m, |z| beam.stress(m, z));
    let fictive = profile(beam, m, |z| beam.fictive_stress(m, z));
    let residual = profile(beam, m, |z| beam.stress(m, z) - beam.fictive_stress(m, z));
    Plot {
        series: vec![
            Series::new(Label::key(key::LEGEND_EL_PL), el_pl, 0),
            Series::new(Label::key(key::LEGEND_FICTIVE), fictive, 1).dashed(),
            Series::new(Label::key(key::LEGEND_RESIDUAL), residual, 3).strong(),
        ],
        ..Plot::new(
            "residual",
            Axis::new("σ", Quantity::Pressure).unit("MPa"),
            Axis::new("z", Quantity::Length),
        )
    }
}

/// Fig. 5.7 (below): the moment along the span with the yield limits; the
/// part above M_K is the plastic zone.
fn moment_plot(beam: &PlasticBeam, m: f64) -> Plot {
    let l = beam.l;
    let mut fills = Vec::new();
    let mut markers = vec![Marker {
        x: 0.5 * l,
        y: m,
        label: "M".into(),
    }];
    if m > beam.m_k {
        let x1 = 0.5 * l * beam.m_k / m;
        fills.push(Fill {
            label: Label::key(key::LEGEND_PLASTIC_ZONE),
            points: vec![
                (x1, beam.m_k),
                (0.5 * l, m),
                (l - x1, beam.m_k),
                (x1, beam.m_k),
            ],
            color: 3,
        });
    }
    if m >= beam.m_m {
        markers[0].label = Label::key(key::LEGEND_HINGE);
    }
    Plot {
        series: vec![
            Series::new("M(x)", vec![(0.0, 0.0), (0.5 * l, m), (l, 0.0)], 0).strong(),
            Series::new("M_K", vec![(0.0, beam.m_k), (l, beam.m_k)], 1).dashed(),
            Series::new("M_M", vec![(0.0, beam.m_m), (l, beam.m_m)], 3).dashed(),
        ],
        markers,
        fills,
        ..Plot::new(
            "moment",
            Axis::new("x", Quantity::Length),
            Axis::new("M", Quantity::Moment),
        )
    }
}

/// Fig. 5.7 (above): the beam's elevation with the plastically deformed
/// regions, bounded by z_e(x) from (5.11) with the local moment M(x).
fn zone_plot(beam: &PlasticBeam, m: f64) -> Plot {
    let (l, half) = (beam.l, 0.5 * beam.h);
    let outline = vec![
        (0.0, -half),
        (l, -half),
        (l, half),
        (0.0, half),
        (0.0, -half),
    ];
    let mut series = vec![Series::new(Label::key(key::LEGEND_BEAM), outline, 0)];
    let mut fills = Vec::new();
    if m > beam.m_k {
        let x1 = 0.5 * l * beam.m_k / m;
        let border: Vec<(f64, f64)> = (0..=60)
            .map(|i| x1 + (l - 2.0 * x1) * i as f64 / 60.0)
            .map(|x| (x, beam.z_e(m * (1.0 - (2.0 * x / l - 1.0).abs()))))
            .collect();
        for sign in [1.0, -1.0] {
            let mut points: Vec<(f64, f64)> = border.iter().map(|&(x, z)| (x, sign * z)).collect();
            points.push((l - x1, sign * half));
            points.push((x1, sign * half));
            points.push(points[0]);
            fills.push(Fill {
                label: if sign > 0.0 {
                    Label::key(key::LEGEND_PLASTIC_ZONE)
                } else {
                    Label::default()
                },
                points,
                color: 3,
            });
            series.push(Series::new(
                if sign > 0.0 { "z_e(x)" } else { "" },
                border.iter().map(|&(x, z)| (x, sign * z)).collect(),
                3,
            ));
        }
    }
    Plot {
        series,
        fills,
        ..Plot::new(
            "zone",
            Axis::new("x", Quantity::Length),
            Axis::new("z", Quantity::Length),
        )
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_BEAM = "plastic-bending.legend.beam",
        LEGEND_CURRENT = "plastic-bending.legend.current",
        LEGEND_EL_PL = "plastic-bending.legend.el_pl",
        LEGEND_FICTIVE = "plastic-bending.legend.fictive",
        LEGEND_HINGE = "plastic-bending.legend.hinge",
        LEGEND_PLASTIC_ZONE = "plastic-bending.legend.plastic_zone",
        LEGEND_RESIDUAL = "plastic-bending.legend.residual",
        LEGEND_STATE_1 = "plastic-bending.legend.state_1",
        LEGEND_STATE_2 = "plastic-bending.legend.state_2",
        LEGEND_STATE_3 = "plastic-bending.legend.state_3",
        LEGEND_STATE_4 = "plastic-bending.legend.state_4",
        NOTE_HINGE = "plastic-bending.note.hinge",
    }
}
