//! Sec. 6.4: honeycombs and foams, with the corrected buckling end factor (A7).

use crate::message::Label;
use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::absorbers::{cellular, relative_density, CellularInputs};
use crate::plot::{sample, Axis, Fill, Marker, Plot, Series};
use crate::units::{measure, Quantity};

pub static CALCULATOR: Calculator = Calculator {
    id: "cellular",
    chapter: 6,
    section: "6.4",
    formulas: r#"
()      r = rho_star//rho when density = densities; porosity = 1 - r
(6.13*) F_cr = pi^2*E*J/(c_end*L^2) ! implicit; c_end = K^2 ! parts "1 pinned, 1/4 clamped, 4 cantilever"
(6.14)  sigma_cr = k*E*(t//L)^2; k = pi^2/(12*c_end)
()      w_volume = sigma_pl*(eps_d - eps_y//2); thickness = E_abs/(A*w_volume)
"#,
    inputs: &[
        Input::choice("density", &["relative", "densities"], "relative"),
        Input::number("rho_rel", "r", Quantity::Dimensionless, "0.03", "").bounds(crate::model::Bound::Exclusive(0.0), crate::model::Bound::Inclusive(1.0)).when("density", &["relative"]),
        Input::number("rho_star", "ρ*", Quantity::Density, "81", "kg/m³").positive().when("density", &["densities"]),
        Input::number("rho", "ρ", Quantity::Density, "2700", "kg/m³").positive().when("density", &["densities"]),
        Input::number("t", "t", Quantity::Length, "0.025", "mm").positive(),
        Input::number("L", "L", Quantity::Length, "6", "mm").positive(),
        Input::number("E", "E", Quantity::Pressure, "70", "GPa").positive(),
        Input::number("c_end", "c", Quantity::Dimensionless, "0.25", "").positive(),
        Input::number("sigma_pl", "σ_pl", Quantity::Pressure, "1.5", "MPa").positive(),
        Input::number("E_star", "E*", Quantity::Pressure, "300", "MPa").positive(),
        Input::number("eps_d", "ε_d", Quantity::Dimensionless, "0.75", "").bounds(crate::model::Bound::Exclusive(0.0), crate::model::Bound::Exclusive(1.0)),
        Input::number("A", "A", Quantity::Area, "100", "cm²").positive(),
        Input::number("E_abs", "E", Quantity::Energy, "500", "J").positive(),
    ],
    outputs: &[
        Output::number("r", "r", Quantity::Dimensionless, ""),
        Output::number("porosity", "η", Quantity::Dimensionless, ""),
        Output::number("k", "k", Quantity::Dimensionless, ""),
        Output::number("sigma_cr", "σ_cr", Quantity::Pressure, "MPa"),
        Output::number("sigma_cr_book", "σ_cr,book", Quantity::Pressure, "MPa"),
        Output::number("F_plateau", "F_pl", Quantity::Force, "kN"),
        Output::number("eps_y", "ε_y", Quantity::Dimensionless, ""),
        Output::number("w_volume", "w_V", Quantity::Pressure, "MPa"),
        Output::number("thickness", "H", Quantity::Length, "mm"),
        Output::number("stroke", "ε_d H", Quantity::Length, "mm"),
    ],
    plots: &["stress-strain"],
    presets: &[
        Preset { id: "aluminium-honeycomb", values: "density=relative&rho_rel=0.03&t=0.025 mm&L=6 mm&E=70 GPa&c_end=0.25&sigma_pl=1.5 MPa&E_star=300 MPa&eps_d=0.75&A=100 cm²&E_abs=500 J" },
        Preset { id: "polymer-foam", values: "density=densities&rho_star=50 kg/m³&rho=1050 kg/m³&t=0.05 mm&L=1 mm&E=3 GPa&c_end=0.25&sigma_pl=0.3 MPa&E_star=10 MPa&eps_d=0.7&A=400 cm²&E_abs=200 J" },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    crate::calculators::representable::representable(results(values)?)
}

fn results(values: &Values) -> Result<Computed, CalcError> {
    let r = match values.choice("density")? {
        "densities" => relative_density(values.num("rho_star")?, values.num("rho")?)?,
        _ => values.num("rho_rel")?,
    };
    let (sigma_pl, eps_d) = (values.num("sigma_pl")?, values.num("eps_d")?);
    let layer = cellular(CellularInputs {
        r,
        t: values.num("t")?,
        l: values.num("L")?,
        e: values.num("E")?,
        c: values.num("c_end")?,
        sigma_pl,
        e_star: values.num("E_star")?,
        eps_d,
        area: values.num("A")?,
        energy: values.num("E_abs")?,
    })?;
    // The book's c = 4 "for clamped ends" belongs to a cantilever (errata A7).
    let sigma_cr_book = layer.sigma_cr * values.num("c_end")? / 4.0;
    let mut out = Computed::default();
    out.num("r", layer.r)
        .num("porosity", layer.porosity)
        .num("k", layer.k)
        .num("sigma_cr", layer.sigma_cr)
        .num("sigma_cr_book", sigma_cr_book)
        .num("F_plateau", layer.f_plateau)
        .num("eps_y", layer.eps_y)
        .num("w_volume", layer.w_volume)
        .num("thickness", layer.thickness)
        .num("stroke", layer.stroke);
    out.note(
        key::NOTE_END_FACTOR,
        vec![measure(sigma_cr_book, Quantity::Pressure, "MPa")],
    );
    // σ_pl is a stress on the whole layer, σ_cr one in a wall: walls loaded
    // along their length carry the load on about the fraction r of the area.
    let wall_stress = sigma_pl / layer.r;
    if wall_stress > layer.sigma_cr {
        let mpa = |s: f64| measure(s, Quantity::Pressure, "MPa");
        out.note(
            key::NOTE_PLATEAU_ABOVE_BUCKLING,
            vec![mpa(sigma_pl), mpa(wall_stress), mpa(layer.sigma_cr)],
        );
    }

    if !values.wants_plots() {
        return Ok(out);
    }
    let eps_end = 1.0 - (1.0 - eps_d) / 4f64.cbrt();
    let curve = |e: f64| layer.stress(sigma_pl, eps_d, e);
    let mut points = vec![(0.0, 0.0), (layer.eps_y, sigma_pl)];
    points.extend(sample(eps_d, eps_end, 100, curve));
    let mut area = vec![
        (0.0, 0.0),
        (layer.eps_y, sigma_pl),
        (eps_d, sigma_pl),
        (eps_d, 0.0),
    ];
    area.dedup();
    out.plots.push(Plot {
        series: vec![Series::new("σ(ε)", points, 0).strong()],
        markers: vec![
            Marker {
                x: layer.eps_y,
                y: sigma_pl,
                label: "a|b".into(),
            },
            Marker {
                x: eps_d,
                y: sigma_pl,
                label: Label::key(key::LEGEND_DESIGN),
            },
        ],
        fills: vec![Fill {
            label: Label::key(key::LEGEND_ENERGY),
            points: area,
            color: 0,
        }],
        ..Plot::new(
            "stress-strain",
            Axis::new("ε", Quantity::Dimensionless).unit(""),
            Axis::new("σ", Quantity::Pressure),
        )
    });
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_DESIGN = "cellular.legend.design",
        LEGEND_ENERGY = "cellular.legend.energy",
        NOTE_END_FACTOR = "cellular.note.end_factor",
        NOTE_PLATEAU_ABOVE_BUCKLING = "cellular.note.plateau_above_buckling",
    }
}
