//! Sec. 7.12: natural frequencies and mode shapes of a chain of masses and springs.

use std::f64::consts::PI;

use crate::message::{message, Label, MessageArg};
use crate::model::{CalcError, Calculator, Computed, Input, OutValue, Output, Preset, Values};
use crate::physics::modes::{chain_modes, two_mass_closed_form, Ends};
use crate::plot::{Axis, Marker, Plot, Series};
use crate::units::{measure, Quantity};

/// Modes drawn in the shape plot.
const PLOTTED_MODES: usize = 4;
/// Chains up to this many masses get the table of mass-normalised shapes.
const TABLE_MASSES: usize = 20;
/// Modes listed in that table.
const TABLE_MODES: usize = 6;
/// Chains up to this many masses mark each natural frequency with a dot.
const MARKED_FREQUENCIES: usize = 20;

pub static CALCULATOR: Calculator = Calculator {
    id: "modes",
    chapter: 7,
    section: "7.12",
    formulas: r#"
(7.80) M*y'' + K*y = 0 ! eigen; K*phi = omega^2*M*phi ! eigen -> omegas
()     M = L*L^T ! eigen; (L^(-1)*K*L^(-T))*u = omega^2*u ! eigen -> omegas; phi = L^(-T)*u ! eigen
       ; phi^T*M*phi = 1 ! eigen
(7.79) [n = 2 and ends = fixed-free] omegas_closed(1)^2 = (a + c)/2 - sqrt(((a + c)/2)^2 - c*(a - b))
       ; omegas_closed(2)^2 = (a + c)/2 + sqrt(((a + c)/2)^2 - c*(a - b))
       ; a = (springs(1) + springs(2))/masses(1); b = springs(2)/masses(1); c = springs(2)/masses(2)
"#,
    inputs: &[
        Input::positive_list("masses", "m₁, m₂, …", Quantity::Mass, "1, 1, 1", "kg"),
        Input::positive_list("springs", "k₁, k₂, …", Quantity::Stiffness, "1000, 1000, 1000, 1000", "N/m"),
    ],
    outputs: &[
        Output::count("n", "n"),
        Output::text("ends", "ends"),
        Output::list("omegas", "ω", Quantity::AngularFrequency, "rad/s"),
        Output::list("f", "f", Quantity::Frequency, "Hz"),
        Output::list("omegas_closed", "ω (7.79)", Quantity::AngularFrequency, "rad/s"),
        Output::text("shapes", "φ"),
    ],
    plots: &["shapes", "frequencies"],
    presets: &[
        Preset { id: "two-dof", values: "masses=1000, 100&springs=1000 kN/m, 100 kN/m" },
        Preset { id: "uniform-3", values: "masses=1, 1, 1&springs=1000, 1000, 1000, 1000" },
        Preset { id: "building-5", values: "masses=10 t, 10 t, 10 t, 10 t, 10 t&springs=50 MN/m, 50 MN/m, 50 MN/m, 50 MN/m, 50 MN/m" },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let masses = values.list("masses")?;
    let springs = values.list("springs")?;
    let modes = chain_modes(masses, springs)?;
    let n = masses.len();
    let mut out = Computed::default();
    out.num("n", n as f64);
    out.word(
        "ends",
        match modes.ends {
            Ends::FixedFree => "fixed-free",
            Ends::FixedFixed => "fixed-fixed",
        },
    );
    out.values
        .push(("omegas", OutValue::List(modes.omegas.clone())));
    out.values.push((
        "f",
        OutValue::List(modes.omegas.iter().map(|w| w / (2.0 * PI)).collect()),
    ));
    if n == 2 {
        let (w1, w2) = two_mass_closed_form([masses[0], masses[1]], springs);
        out.values
            .push(("omegas_closed", OutValue::List(vec![w1, w2])));
    }
    if n <= TABLE_MASSES {
        // Rows: the masses; columns: the lowest modes, mass-normalised (φᵀMφ = 1).
        let shown = &modes.shapes[..modes.shapes.len().min(TABLE_MODES)];
        let header = std::iter::once(MessageArg::Name("i")).chain(
            (1..=shown.len()).map(|j| MessageArg::Text(format!("φ{}", crate::units::subscript(j)))),
        );
        let mut table = vec![header.collect::<Vec<_>>()];
        // A node of a mode is exactly zero; the eigensolver leaves rounding
        // noise there (−2.4 × 10⁻¹⁶), which would read as a value.
        let largest: Vec<f64> = shown
            .iter()
            .map(|shape| shape.iter().fold(0.0f64, |a, v| a.max(v.abs())))
            .collect();
        for i in 0..n {
            let row = std::iter::once(MessageArg::Count(i + 1)).chain(
                shown.iter().zip(&largest).map(|(shape, &max)| {
                    let v = if shape[i].abs() < 1e-12 * max {
                        0.0
                    } else {
                        shape[i]
                    };
                    MessageArg::ratio(v)
                }),
            );
            table.push(row.collect());
        }
        out.values.push(("shapes", OutValue::Table(table)));
    } else {
        out.note(key::NOTE_NO_TABLE, vec![MessageArg::Count(TABLE_MASSES)]);
    }

    if !values.wants_plots() {
        return crate::calculators::forced_vibration::finite_results(out);
    }
    // Mode shapes with the walls at 0 (and n + 1), scaled to max |component| = 1 (D10).
    let mut series = Vec::new();
    for j in 0..n.min(PLOTTED_MODES) {
        let unit = modes.unit_shape(j);
        let mut points = vec![(0.0, 0.0)];
        points.extend(unit.iter().enumerate().map(|(i, v)| ((i + 1) as f64, *v)));
        if modes.ends == Ends::FixedFixed {
            points.push(((n + 1) as f64, 0.0));
        }
        let label = Label::Text(message!(
            key::LEGEND_MODE,
            j + 1,
            measure(modes.omegas[j], Quantity::AngularFrequency, "rad/s")
        ));
        let s = Series::new(label, points, j);
        series.push(if j == 0 { s.strong() } else { s });
    }
    out.plots.push(Plot {
        series,
        ..Plot::new(
            "shapes",
            Axis::new("i", Quantity::Dimensionless),
            Axis::new("φ/φ_max", Quantity::Dimensionless),
        )
    });
    let points: Vec<(f64, f64)> = modes
        .omegas
        .iter()
        .enumerate()
        .map(|(j, w)| ((j + 1) as f64, *w))
        .collect();
    // A dot at each natural frequency of a short chain.
    let markers = if n <= MARKED_FREQUENCIES {
        points
            .iter()
            .map(|&(x, y)| Marker {
                x,
                y,
                label: Label::default(),
            })
            .collect()
    } else {
        Vec::new()
    };
    // One mass has one frequency: a stem from the axis, which a line through
    // the frequencies of the modes would not show.
    let line = if n == 1 {
        vec![(1.0, 0.0), points[0]]
    } else {
        points
    };
    out.plots.push(Plot {
        series: vec![Series::new("ω_j", line, 0)],
        markers,
        ..Plot::new(
            "frequencies",
            Axis::new("j", Quantity::Dimensionless),
            Axis::new("ω", Quantity::AngularFrequency).unit("rad/s"),
        )
    });
    crate::calculators::forced_vibration::finite_results(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        LEGEND_MODE = "modes.legend.mode",
        NOTE_NO_TABLE = "modes.note.no_table",
    }
}
