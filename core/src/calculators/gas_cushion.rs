//! Sec. 6.7: air or gas cushion, with the corrected energy (errata A5, D5).

use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::gas_cushion::{Cushion, CushionState};
use crate::plot::{sample, Axis, Fill, Marker, Plot, Series};
use crate::units::{measure, Quantity};

pub static CALCULATOR: Calculator = Calculator {
    id: "gas-cushion",
    chapter: 6,
    section: "6.7",
    formulas: r#"
(6.19)  p = p0*(1 - delta//H0)^(-n)
(6.20*) F = (p - p_amb)*S when ambient = given; V0 = S*H0 "(6.25)"
(6.24*) E_gas = -int(p, V, V0, V) ! plot; E_gas = p0*V0/(n - 1)*((p/p0)^((n - 1)/n) - 1) when n != 1
(6.24*, n = 1) E_gas = p0*V0*ln(V0/V) when n = 1; W_body = E_gas - p_amb*S*delta when ambient = given
"#,
    inputs: &[
        Input::number("p0", "p₀", Quantity::Pressure, "1", "bar").positive(),
        Input::number("H0", "H₀", Quantity::Length, "100", "mm").positive(),
        Input::number("S", "S", Quantity::Area, "100", "cm²").positive(),
        Input::number("n", "n", Quantity::Dimensionless, "1.4", "").bounds(
            crate::model::Bound::Inclusive(1.0),
            crate::model::Bound::Inclusive(1.67),
        ),
        Input::choice("ambient", &["p0", "given"], "p0"),
        Input::number("p_amb", "p_amb", Quantity::Pressure, "1", "bar")
            .non_negative()
            .when("ambient", &["given"]),
        Input::choice("given", &["compression", "energy"], "compression"),
        Input::number("delta", "δ", Quantity::Length, "20", "mm")
            .non_negative()
            .when("given", &["compression"]),
        Input::number("E", "E", Quantity::Energy, "20", "J")
            .positive()
            .when("given", &["energy"]),
    ],
    outputs: &[
        Output::number("delta", "δ", Quantity::Length, "mm"),
        Output::number("p", "p", Quantity::Pressure, "bar"),
        Output::number("dp", "Δp", Quantity::Pressure, "bar"),
        Output::number("p_ratio", "p/p₀", Quantity::Dimensionless, ""),
        Output::number("F", "F", Quantity::Force, "N"),
        Output::number("V0", "V₀", Quantity::Volume, "L"),
        Output::number("V", "V", Quantity::Volume, "L"),
        Output::number("E_gas", "E_gas", Quantity::Energy, "J"),
        Output::number("W_body", "W_body", Quantity::Energy, "J"),
        Output::number("E_book", "E_pot,book", Quantity::Energy, "J"),
    ],
    plots: &["pressure", "force", "energy"],
    presets: &[
        Preset {
            id: "ten-percent",
            values: "n=1.4&H0=100 mm&given=compression&delta=10 mm&ambient=p0",
        },
        Preset {
            id: "twenty-percent",
            values: "n=1.4&H0=100 mm&given=compression&delta=20 mm&ambient=p0",
        },
        Preset {
            id: "half-isothermal",
            values: "p0=1 bar&S=100 cm²&H0=100 mm&n=1&given=compression&delta=50 mm&ambient=p0",
        },
        Preset {
            id: "half-adiabatic",
            values: "p0=1 bar&S=100 cm²&H0=100 mm&n=1.4&given=compression&delta=50 mm&ambient=p0",
        },
        Preset {
            id: "vacuum-behind",
            values: "p0=1 bar&S=100 cm²&H0=100 mm&n=1.4&given=energy&E=50 J&ambient=given&p_amb=0",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    crate::calculators::representable::representable(results(values)?)
}

fn results(values: &Values) -> Result<Computed, CalcError> {
    let p0 = values.num("p0")?;
    let p_amb = match values.choice("ambient")? {
        "given" => values.num("p_amb")?,
        _ => p0,
    };
    let cushion = Cushion::new(
        p0,
        values.num("H0")?,
        values.num("S")?,
        values.num("n")?,
        p_amb,
    )?;
    let state = match values.choice("given")? {
        "energy" => cushion.for_energy(values.num("E")?)?,
        _ => cushion.at(values.num("delta")?)?,
    };

    let mut out = Computed::default();
    out.num("delta", state.delta)
        .num("p", state.p)
        .num("dp", state.dp)
        .num("p_ratio", state.p_ratio)
        .num("F", state.force)
        .num("V0", cushion.v0())
        .num("V", state.v)
        .num("E_gas", state.e_gas)
        .num("W_body", state.w_body);
    let energy = |e: f64| measure(e, Quantity::Energy, "J");
    match state.e_book {
        Some(e_book) => {
            out.num("E_book", e_book);
            out.note(
                key::NOTE_BOOK_ENERGY,
                vec![energy(e_book), energy(state.e_gas)],
            );
        }
        None => {
            out.note(key::NOTE_ISOTHERMAL, vec![]);
        }
    }
    if cushion.p_amb != 0.0 {
        out.note(
            key::NOTE_AMBIENT,
            vec![
                measure(cushion.p_amb, Quantity::Pressure, "bar"),
                energy(state.w_body),
                energy(state.e_gas),
            ],
        );
    }
    if !values.wants_plots() {
        return Ok(out);
    }
    plots(&mut out, &cushion, &state);
    Ok(out)
}

fn plots(out: &mut Computed, cushion: &Cushion, state: &CushionState) {
    // Beyond the point of interest, but not into the steep end near δ = H0.
    let end = if state.delta > 0.0 {
        (1.3 * state.delta).min(0.5 * (state.delta + cushion.h0))
    } else {
        0.5 * cushion.h0
    };
    let n = 200;
    let point = |y: f64| Marker {
        x: state.delta,
        y,
        label: "δ".into(),
    };
    let axis = || Axis::new("δ", Quantity::Length);
    out.plots.push(Plot {
        series: vec![Series::new(
            "p(δ)",
            sample(0.0, end, n, |d| cushion.pressure(d)),
            0,
        )],
        markers: vec![point(state.p)],
        ..Plot::new(
            "pressure",
            axis(),
            Axis::new("p", Quantity::Pressure).unit("bar"),
        )
    });
    let force = |d: f64| (cushion.pressure(d) - cushion.p_amb) * cushion.s;
    let mut area = sample(0.0, state.delta, n, force);
    area.push((state.delta, 0.0));
    out.plots.push(Plot {
        series: vec![Series::new("F(δ)", sample(0.0, end, n, force), 1)],
        markers: vec![point(state.force)],
        fills: vec![Fill {
            label: "W_body".into(),
            points: area,
            color: 1,
        }],
        ..Plot::new("force", axis(), Axis::new("F", Quantity::Force))
    });
    out.plots.push(Plot {
        series: vec![
            Series::new("E_gas(δ)", sample(0.0, end, n, |d| cushion.e_gas(d)), 3),
            Series::new("W_body(δ)", sample(0.0, end, n, |d| cushion.w_body(d)), 2).dashed(),
        ],
        markers: vec![point(state.e_gas), point(state.w_body)],
        ..Plot::new("energy", axis(), Axis::new("E", Quantity::Energy))
    });
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOTE_AMBIENT = "gas-cushion.note.ambient",
        NOTE_BOOK_ENERGY = "gas-cushion.note.book_energy",
        NOTE_ISOTHERMAL = "gas-cushion.note.isothermal",
    }
}
