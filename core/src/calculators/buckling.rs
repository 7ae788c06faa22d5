//! Sec. 5.6: loss of stability of a compressed bar by buckling
//! (Eqs. (5.15)–(5.19), end factors of errata A7).

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Equation, Input, Output, Preset, Values};
use crate::physics::buckling::{deflected_stress, euler, limit_slenderness, Ends};
use crate::plot::{sample, Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity};
use std::f64::consts::PI;

pub static CALCULATOR: Calculator = Calculator {
    id: "buckling",
    chapter: 5,
    section: "5.6",
    equations: &[
        Equation { number: "5.15–5.16", mathml: "<msub><mi>σ</mi><mi>tl</mi></msub><mo>=</mo><mfrac><mi>F</mi><mi>S</mi></mfrac><mo>,</mo><mspace width=\"1em\"/><msub><mi>σ</mi><mtext>max</mtext></msub><mo>=</mo><msub><mi>σ</mi><mi>tl</mi></msub><mo>+</mo><mfrac><mrow><mi>c</mi><mi>F</mi><mi>d</mi></mrow><mi>Z</mi></mfrac><mo>,</mo><mspace width=\"0.5em\"/><mi>c</mi><mo>=</mo><mn>1</mn><mo>,</mo><mspace width=\"0.3em\"/><mn>0.5</mn><mo>,</mo><mspace width=\"0.3em\"/><mn>1</mn><mo>,</mo><mspace width=\"0.3em\"/><mn>0.7326</mn>" },
        Equation { number: "5.17", mathml: "<msub><mi>σ</mi><mtext>max</mtext></msub><mo>=</mo><msub><mi>σ</mi><mi>tl</mi></msub><mo>[</mo><mn>1</mn><mo>+</mo><mn>8</mn><mo>(</mo><mi>d</mi><mo>/</mo><mi>D</mi><mo>)</mo><mo>]</mo><mspace width=\"0.5em\"/><mtext>(round bar)</mtext>" },
        Equation { number: "5.18", mathml: "<msub><mi>F</mi><mi>cr</mi></msub><mo>=</mo><mfrac><mrow><msup><mi>π</mi><mn>2</mn></msup><mi>E</mi><mi>J</mi></mrow><msubsup><mi>l</mi><mn>0</mn><mn>2</mn></msubsup></mfrac><mo>,</mo><mspace width=\"1em\"/><msub><mi>l</mi><mn>0</mn></msub><mo>=</mo><mi>K</mi><mi>l</mi>" },
        Equation { number: "5.19", mathml: "<msub><mi>σ</mi><mi>cr</mi></msub><mo>=</mo><mfrac><mrow><msup><mi>π</mi><mn>2</mn></msup><mi>E</mi></mrow><msup><mi>λ</mi><mn>2</mn></msup></mfrac><mo>,</mo><mspace width=\"1em\"/><mi>λ</mi><mo>=</mo><mfrac><msub><mi>l</mi><mn>0</mn></msub><mi>i</mi></mfrac><mo>,</mo><mspace width=\"1em\"/><mi>i</mi><mo>=</mo><msqrt><mi>J</mi><mo>/</mo><mi>S</mi></msqrt>" },
        Equation { number: "", mathml: "<mi>K</mi><mo>=</mo><mn>1</mn><mo>,</mo><mspace width=\"0.3em\"/><mn>0.5</mn><mo>,</mo><mspace width=\"0.3em\"/><mn>2</mn><mo>,</mo><mspace width=\"0.3em\"/><mfrac><mi>π</mi><mrow><mi>β</mi><mi>l</mi></mrow></mfrac><mo>=</mo><mn>0.6992</mn><mspace width=\"0.5em\"/><mtext>with</mtext><mspace width=\"0.5em\"/><mi>tan</mi><mi>β</mi><mi>l</mi><mo>=</mo><mi>β</mi><mi>l</mi>" },
    ],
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
