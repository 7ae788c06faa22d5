//! Sec. 5.6: loss of stability of a compressed bar by buckling
//! (Eqs. (5.15)–(5.19), end factors of errata A7).

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::buckling::{deflected_stress, euler, limit_slenderness, Ends};
use crate::plot::{sample, Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity};
use std::f64::consts::PI;

pub static CALCULATOR: Calculator = Calculator {
    id: "buckling",
    chapter: 5,
    section: "5.6",
    formulas: r#"
(5.15–5.16) sigma_tl[MPa] = F_cr/S; sigma_max = sigma_tl + moment_factor*F_cr*d/Z
            ; moment_factor = 1 when ends = pinned-pinned|clamped-free
            ; moment_factor = 0.5 when ends = clamped-clamped
            ; moment_factor = sqrt(1 + (pi/K)^2)/(2*pi) when ends = clamped-pinned
(5.17)      sigma_max = sigma_tl*(1 + 8*(d//D)) when ends = pinned-pinned "(round bar)"
            ; sigma_tl[MPa] = F_cr/S; D[mm] = 8*Z/S
(5.18)      F_cr = pi^2*E*J/l0^2; l0 = K*l
(5.19)      sigma_cr = pi^2*E/slenderness^2; slenderness = l0/i; i = sqrt(J//S)
()          K = 1 when ends = pinned-pinned; K = 0.5 when ends = clamped-clamped
            ; K = 2 when ends = clamped-free
            ; K = pi/(beta*l) when ends = clamped-pinned ! root -> K
            "with" tan(beta*l) = beta*l when ends = clamped-pinned ! root
"#,
    inputs: &[
        Input::number("E", "E", Quantity::Pressure, "210", "GPa").positive(),
        Input::number("J", "J", Quantity::SecondMoment, "7853.98", "mm⁴").positive(),
        Input::number("S", "S", Quantity::Area, "314.159", "mm²").positive(),
        Input::number("l", "l", Quantity::Length, "1", "m").positive(),
        Input::choice("ends", &["pinned-pinned", "clamped-clamped", "clamped-free", "clamped-pinned"], "pinned-pinned"),
        Input::number("sigma_Y", "σ_Y", Quantity::Pressure, "235", "MPa").non_negative(),
        Input::number("Z", "Z", Quantity::SectionModulus, "785.398", "mm³").positive(),
        Input::number("d", "d", Quantity::Length, "20", "mm").non_negative(),
    ],
    outputs: &[
        Output::number("F_cr", "F_cr", Quantity::Force, "kN"),
        Output::number("sigma_cr", "σ_cr", Quantity::Pressure, "MPa"),
        Output::number("K", "K", Quantity::Dimensionless, ""),
        Output::number("l0", "l_0", Quantity::Length, "m"),
        Output::number("i", "i", Quantity::Length, "mm"),
        Output::number("slenderness", "λ", Quantity::Dimensionless, ""),
        Output::number("slenderness_limit", "λ_lim", Quantity::Dimensionless, ""),
        Output::text("euler_valid", "σ_cr < σ_Y"),
        Output::number("sigma_max", "σ_max", Quantity::Pressure, "MPa"),
        Output::number("sigma_max_ratio", "σ_max/σ_tl", Quantity::Dimensionless, ""),
        Output::number("moment_factor", "c", Quantity::Dimensionless, ""),
    ],
    plots: &["sigma-slenderness"],
    presets: &[
        Preset { id: "round-bar", values: "E=210 GPa&J=7853.98 mm⁴&S=314.159 mm²&Z=785.398 mm³&l=1 m&ends=pinned-pinned&sigma_Y=235 MPa&d=20 mm" },
        Preset { id: "a7-clamped", values: "E=210 GPa&J=10000 mm⁴&S=314.159 mm²&Z=785.398 mm³&l=1 m&ends=clamped-clamped&sigma_Y=0&d=0" },
        Preset { id: "a7-clamped-pinned", values: "E=210 GPa&J=10000 mm⁴&S=314.159 mm²&Z=785.398 mm³&l=1 m&ends=clamped-pinned&sigma_Y=0&d=0" },
        Preset {
            id: "cantilever",
            values: "E=210 GPa&J=7853.98 mm⁴&S=314.159 mm²&Z=785.398 mm³&l=1 m&ends=clamped-free&sigma_Y=235 MPa&d=20 mm",
        },
    ],
    compute,
};

fn ends(values: &Values) -> Result<Ends, CalcError> {
    Ok(match values.choice("ends")? {
        "clamped-clamped" => Ends::ClampedClamped,
        "clamped-free" => Ends::ClampedFree,
        "clamped-pinned" => Ends::ClampedPinned,
        _ => Ends::PinnedPinned,
    })
}

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let e = values.num("E")?;
    let s = values.num("S")?;
    let ends = ends(values)?;
    let b = euler(e, values.num("J")?, s, values.num("l")?, ends)?;
    let sigma_y = values.num("sigma_Y")?;
    let sigma_max = deflected_stress(b.f_cr, s, values.num("Z")?, values.num("d")?, ends)?;
    let mut out = Computed::default();
    out.num("F_cr", b.f_cr)
        .num("sigma_cr", b.sigma_cr)
        .num("K", b.k)
        .num("l0", b.l0)
        .num("i", b.i)
        .num("slenderness", b.slenderness);
    let lambda_lim = (sigma_y > 0.0).then(|| limit_slenderness(e, sigma_y));
    if let Some(lim) = lambda_lim {
        out.num("slenderness_limit", lim)
            .flag("euler_valid", b.sigma_cr < sigma_y);
        if b.sigma_cr >= sigma_y {
            out.note(
                key::NOTE_YIELDS_FIRST,
                vec![
                    measure(b.sigma_cr, Quantity::Pressure, "MPa"),
                    measure(sigma_y, Quantity::Pressure, "MPa"),
                ],
            );
        }
    }
    out.num("sigma_max", sigma_max)
        .num("sigma_max_ratio", sigma_max / b.sigma_cr)
        .num("moment_factor", ends.moment_factor());
    if ends == Ends::ClampedClamped {
        // (6.13) with c = 4 gives π² E J/(4 l²), 16 times too low (errata A7).
        out.note(
            key::NOTE_BOOK_C,
            vec![
                measure(b.f_cr / 16.0, Quantity::Force, "kN"),
                measure(b.f_cr, Quantity::Force, "kN"),
            ],
        );
    }

    if !values.wants_plots() {
        return Ok(out);
    }
    // σ_cr(λ) between a quarter of the current slenderness and beyond the
    // yield limit, cut at 1.5 times the larger of σ_Y and σ_cr.
    let lambda_hi = 2.0 * b.slenderness.max(lambda_lim.unwrap_or(0.0));
    let cap = 1.5 * b.sigma_cr.max(sigma_y);
    let lambda_lo = PI * (e / cap).sqrt();
    let euler_curve = |lambda: f64| PI * PI * e / (lambda * lambda);
    let mut series = vec![Series::new(
        Label::key(key::LEGEND_EULER),
        sample(lambda_lo, lambda_hi, 160, euler_curve),
        0,
    )];
    if let Some(lim) = lambda_lim {
        series.push(
            Series::new(
                Label::key(key::LEGEND_YIELD),
                vec![(0.0, sigma_y), (lim, sigma_y)],
                3,
            )
            .strong(),
        );
        if lim < lambda_hi {
            series.push(Series::new("", sample(lim, lambda_hi, 120, euler_curve), 3).strong());
        }
    }
    out.plots.push(Plot {
        series,
        markers: vec![Marker {
            x: b.slenderness,
            y: b.sigma_cr,
            label: Label::key(crate::plot::key::LEGEND_CURRENT),
        }],
        ..Plot::new(
            "sigma-slenderness",
            Axis::new("λ", Quantity::Dimensionless),
            Axis::new("σ_cr", Quantity::Pressure).unit("MPa"),
        )
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_EULER = "buckling.legend.euler",
        LEGEND_YIELD = "buckling.legend.yield",
        NOTE_BOOK_C = "buckling.note.book_c",
        NOTE_YIELDS_FIRST = "buckling.note.yields_first",
    }
}
