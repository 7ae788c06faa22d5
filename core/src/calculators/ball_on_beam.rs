//! Sec. 5.9: a ball hits a brittle beam; bending and Hertz contact share the
//! impact energy (Eqs. (5.28)–(5.38), Fig. 5.15).

use crate::message::Label;
use crate::model::{Bound, CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::contact::{
    allowable, ball_on_beam, peak_force, stored_energy, BallBeam, BallBeamImpact,
};
use crate::physics::reaches;
use crate::plot::{sample, Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity};

const BALL: &[&str] = &["ball-beam"];
const COMPLIANCES: &[&str] = &["compliances"];

/// E_e of glass (70 GPa, μ 0.25) on corundum (370 GPa, μ 0.25), Example 2,
/// which the book misprints as 67.7849 GPa (errata A9).
const E_E_EXAMPLE_2: f64 = 62.787_878_787_9e9;
/// C_cont of Example 1 (steel ball R 10 mm on glass), printed 0.261·10⁻⁶ (errata C2).
const C_CONT_EXAMPLE_1: f64 = 2.604_86e-7;

pub static CALCULATOR: Calculator = Calculator {
    id: "ball-on-beam",
    chapter: 5,
    section: "5.9",
    formulas: r#"
(5.28) y_bend = F*C0; C0 = l^3/(48*E_beam*J_0) when mode = ball-beam and bending = quasi-static
       ; J_0[mm⁴] = b*t^3/12 when mode = ball-beam
(5.29) [mode = ball-beam] sigma_bend = F*l/(4*Z)
(5.31) y_cont = C_cont*F^(2/3); C_cont = (9/(16*R_e*E_e^2))^(1/3) when mode = ball-beam
(5.32) [mode = ball-beam] R_e = R_ball "(flat beam)"
       ; E_e = 1/((1 - mu_beam^2)/E_beam + (1 - mu_ball^2)/E_ball)
(5.33–5.34) [mode = ball-beam] sigma_cont = (1 - 2*mu_beam)/3*p0
       ; p0 = 3*F/(2*pi*a^2) = 1/pi*(6*F*E_e^2/R_e^2)^(1/3)
(5.36–5.38) E_imp = 1/2*m*v0^2 when mode = ball-beam; E_imp = 1/2*C0*F^2 + 2/5*C_cont*F^(5/3)
"#,
    inputs: &[
        Input::choice("mode", &["ball-beam", "compliances"], "ball-beam"),
        Input::number("m", "m", Quantity::Mass, "32.7563", "g").positive().when("mode", BALL),
        Input::number("v0", "v₀", Quantity::Velocity, "0.99045444", "m/s").positive().when("mode", BALL),
        Input::number("R_ball", "R", Quantity::Length, "10", "mm").positive().when("mode", BALL),
        Input::number("E_ball", "E_2", Quantity::Pressure, "210", "GPa").positive().when("mode", BALL),
        Input::number("mu_ball", "μ_2", Quantity::Dimensionless, "0.3", "").bounds(Bound::Inclusive(0.0), Bound::Inclusive(0.5)).when("mode", BALL),
        Input::number("E_beam", "E_1", Quantity::Pressure, "70", "GPa").positive().when("mode", BALL),
        Input::number("mu_beam", "μ_1", Quantity::Dimensionless, "0.25", "").bounds(Bound::Inclusive(0.0), Bound::Inclusive(0.5)).when("mode", BALL),
        Input::number("b", "b", Quantity::Length, "10", "mm").positive().when("mode", BALL),
        Input::number("t", "t", Quantity::Length, "3", "mm").positive().when("mode", BALL),
        Input::number("l", "l", Quantity::Length, "100", "mm").positive().when("mode", BALL),
        Input::choice("bending", &["quasi-static", "contact-only"], "quasi-static").when("mode", BALL),
        Input::number("sigma_p", "σ_p", Quantity::Pressure, "50", "MPa").positive().when("mode", BALL),
        Input::number("g", "g", Quantity::Acceleration, "9.81", "m/s²").positive().when("mode", BALL),
        Input::number("E_imp", "E_imp", Quantity::Energy, "16.067", "mJ").positive().when("mode", COMPLIANCES),
        Input::number("C0", "C_0", Quantity::Compliance, "0.0132", "mm/N").non_negative().when("mode", COMPLIANCES),
        Input::number("C_cont", "C_cont", Quantity::ContactCompliance, "0.2605", "µm/N^(2/3)").non_negative().when("mode", COMPLIANCES),
    ],
    outputs: &[
        Output::number("F", "F", Quantity::Force, "N"),
        Output::number("E_imp", "E_imp", Quantity::Energy, "mJ"),
        Output::number("U_bend", "U_bend", Quantity::Energy, "mJ"),
        Output::number("U_cont", "U_cont", Quantity::Energy, "mJ"),
        Output::number("sigma_bend", "σ_0", Quantity::Pressure, "MPa"),
        Output::number("sigma_cont", "σ_cont", Quantity::Pressure, "MPa"),
        Output::number("p0", "p_0", Quantity::Pressure, "MPa"),
        Output::number("a", "a", Quantity::Length, "mm"),
        Output::text("verdict", "verdict"),
        Output::number("F_allow", "F_allow", Quantity::Force, "N"),
        Output::number("E_allow", "E_allow", Quantity::Energy, "mJ"),
        Output::number("y_bend", "y_bend", Quantity::Length, "mm"),
        Output::number("y_cont", "y_cont", Quantity::Length, "mm"),
        Output::number("C0", "C_0", Quantity::Compliance, "mm/N"),
        Output::number("C_cont", "C_cont", Quantity::ContactCompliance, "µm/N^(2/3)"),
        Output::number("R_e", "R_e", Quantity::Length, "mm"),
        Output::number("E_e", "E_e", Quantity::Pressure, "GPa"),
        Output::number("Z", "Z", Quantity::SectionModulus, "mm³"),
        Output::number("F_static", "F_stat", Quantity::Force, "N"),
        Output::number("F_ratio", "F/F_stat", Quantity::Dimensionless, ""),
        Output::number("sigma_bend_static", "σ_0,stat", Quantity::Pressure, "MPa"),
        Output::number("sigma_cont_static", "σ_cont,stat", Quantity::Pressure, "MPa"),
    ],
    plots: &["energy"],
    presets: &[
        Preset { id: "example-1", values: "mode=ball-beam&m=32.7563 g&v0=0.99045444&R_ball=10 mm&E_ball=210 GPa&mu_ball=0.3&E_beam=70 GPa&mu_beam=0.25&b=10 mm&t=3 mm&l=100 mm&bending=quasi-static" },
        Preset { id: "example-2", values: "mode=ball-beam&m=2.0943951e-9 kg&v0=1&R_ball=0.01 mm&E_ball=370 GPa&mu_ball=0.25&E_beam=70 GPa&mu_beam=0.25&b=10 mm&t=3 mm&l=100 mm&bending=contact-only" },
        Preset { id: "example-1-compliances", values: "mode=compliances&E_imp=16.067 mJ&C0=0.0132 mm/N&C_cont=0.261 µm/N^(2/3)" },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let mut out = Computed::default();
    if values.choice("mode")? == "compliances" {
        let (e_imp, c0, c_cont) = (
            values.num("E_imp")?,
            values.num("C0")?,
            values.num("C_cont")?,
        );
        let f = peak_force(e_imp, c0, c_cont)?;
        out.num("F", f)
            .num("E_imp", e_imp)
            .num("U_bend", 0.5 * c0 * f * f)
            .num("U_cont", 0.4 * c_cont * f.powf(5.0 / 3.0))
            .num("y_bend", c0 * f)
            .num("y_cont", c_cont * f.powf(2.0 / 3.0))
            .num("C0", c0)
            .num("C_cont", c_cont);
        if values.wants_plots() {
            out.plots.push(energy_plot(e_imp, c0, c_cont, f));
        }
        return Ok(out);
    }
    let beam = BallBeam {
        m: values.num("m")?,
        v0: values.num("v0")?,
        r_ball: values.num("R_ball")?,
        e_ball: values.num("E_ball")?,
        mu_ball: values.num("mu_ball")?,
        e_beam: values.num("E_beam")?,
        mu_beam: values.num("mu_beam")?,
        b: values.num("b")?,
        t: values.num("t")?,
        l: values.num("l")?,
        bending: values.choice("bending")? == "quasi-static",
        g: values.num("g")?,
    };
    let r = ball_on_beam(&beam)?;
    let sigma_p = values.num("sigma_p")?;
    let (f_allow, e_allow) = allowable(&r, sigma_p)?;
    out.num("F", r.f)
        .num("E_imp", r.e_imp)
        .num("U_bend", r.u_bend)
        .num("U_cont", r.u_cont)
        .num("sigma_bend", r.sigma_bend)
        .num("sigma_cont", r.contact.sigma_cont)
        .num("p0", r.contact.p0)
        .num("a", r.contact.a)
        .word("verdict", verdict(&r, sigma_p))
        .num("F_allow", f_allow)
        .num("E_allow", e_allow)
        .num("y_bend", r.y_bend)
        .num("y_cont", r.y_cont)
        .num("C0", r.c0)
        .num("C_cont", r.c_cont)
        .num("R_e", r.r_e)
        .num("E_e", r.e_e)
        .num("Z", r.z)
        .num("F_static", r.f_static)
        .num("F_ratio", r.f / r.f_static)
        .num("sigma_bend_static", r.sigma_bend_static)
        .num("sigma_cont_static", r.sigma_cont_static);
    book_notes(&mut out, &beam, &r)?;
    if values.wants_plots() {
        out.plots.push(energy_plot(r.e_imp, r.c0, r.c_cont, r.f));
    }
    Ok(out)
}

/// Which stress reaches the strength σ_p: bending breaks the beam, the
/// contact stress starts a cone crack at the surface (Fig. 5.15).
fn verdict(r: &BallBeamImpact, sigma_p: f64) -> &'static str {
    match (
        reaches(r.sigma_bend, sigma_p),
        reaches(r.contact.sigma_cont, sigma_p),
    ) {
        (false, false) => "survives",
        (true, false) => "breaks-bending",
        (false, true) => "cracks-contact",
        (true, true) => "breaks-both",
    }
}

fn book_notes(out: &mut Computed, beam: &BallBeam, r: &BallBeamImpact) -> Result<(), CalcError> {
    let mpa = |s: f64| measure(s, Quantity::Pressure, "MPa");
    if ((r.e_e - E_E_EXAMPLE_2) / E_E_EXAMPLE_2).abs() < 1e-6 {
        out.note(
            key::NOTE_BOOK_E_E,
            vec![
                measure(r.e_e, Quantity::Pressure, "GPa"),
                mpa(r.contact.p0),
                mpa(r.contact.sigma_cont),
            ],
        );
    }
    if ((r.c_cont - C_CONT_EXAMPLE_1) / C_CONT_EXAMPLE_1).abs() < 1e-4 && beam.bending {
        out.note(
            key::NOTE_BOOK_EXAMPLE_1,
            vec![
                measure(r.c_cont, Quantity::ContactCompliance, "µm/N^(2/3)"),
                mpa(r.contact.sigma_cont),
            ],
        );
    }
    if !beam.bending {
        let with_bending = peak_force(r.e_imp, r.c0_beam, r.c_cont)?;
        out.note(
            key::NOTE_CONTACT_ONLY,
            vec![measure(with_bending, Quantity::Force, "N")],
        );
    }
    Ok(())
}

/// Fig.: E_pot(F) of bending, contact and both, with the impact energy and
/// the solution of (5.38) marked.
fn energy_plot(e_imp: f64, c0: f64, c_cont: f64, f: f64) -> Plot {
    let f_max = 1.3 * f;
    let n = 120;
    let mut series = Vec::new();
    if c0 > 0.0 {
        series.push(Series::new(
            Label::key(key::LEGEND_BENDING),
            sample(0.0, f_max, n, |x| 0.5 * c0 * x * x),
            0,
        ));
    }
    if c_cont > 0.0 {
        series.push(Series::new(
            Label::key(key::LEGEND_CONTACT),
            sample(0.0, f_max, n, |x| 0.4 * c_cont * x.powf(5.0 / 3.0)),
            1,
        ));
    }
    series.push(
        Series::new(
            Label::key(key::LEGEND_TOTAL),
            sample(0.0, f_max, n, |x| stored_energy(c0, c_cont, x)),
            2,
        )
        .strong(),
    );
    series.push(
        Series::new(
            Label::key(key::LEGEND_IMPACT),
            vec![(0.0, e_imp), (f_max, e_imp)],
            3,
        )
        .dashed(),
    );
    Plot {
        series,
        markers: vec![Marker {
            x: f,
            y: e_imp,
            label: Label::key(key::LEGEND_SOLUTION),
        }],
        ..Plot::new(
            "energy",
            Axis::new("F", Quantity::Force),
            Axis::new("E", Quantity::Energy),
        )
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_BENDING = "ball-on-beam.legend.bending",
        LEGEND_CONTACT = "ball-on-beam.legend.contact",
        LEGEND_IMPACT = "ball-on-beam.legend.impact",
        LEGEND_SOLUTION = "ball-on-beam.legend.solution",
        LEGEND_TOTAL = "ball-on-beam.legend.total",
        NOTE_BOOK_EXAMPLE_1 = "ball-on-beam.note.book_example_1",
        NOTE_BOOK_E_E = "ball-on-beam.note.book_e_e",
        NOTE_CONTACT_ONLY = "ball-on-beam.note.contact_only",
    }
}
