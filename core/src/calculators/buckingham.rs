//! Sec. 8.1–8.3: the Buckingham π groups of a set of variables, from the
//! null space of their dimension matrix (Eq. 8.4 corrected per errata B11).

use crate::message::MessageArg;
use crate::model::{CalcError, Calculator, Computed, Input, OutValue, Output, Preset, Values};
use crate::physics::dimensional::{
    group_formula, group_text, parse_repeating, parse_variables, pi_groups, unit_dimension,
    Dimension,
};

pub static CALCULATOR: Calculator = Calculator {
    id: "buckingham",
    chapter: 8,
    section: "8.1–8.3",
    formulas: r#"
(8.4)  n_groups = N - D when rank >= D
(8.4*) n_groups = N - rank
(8.7)  Π = w^x_1*v^x_2*p^x_3 ! linear -> n_groups; "in general" Π = `∏_i`*x_i^a_i ! linear
       ; `A`*`a` = 0 ! linear
"#,
    inputs: &[
        Input::text("vars", "x_i", "y:m,y0:m,v0:m/s,g:m/s^2,t:s").as_rows(&["name", "unit"]),
        Input::text("repeat", "", "").optional(),
    ],
    outputs: &[
        Output::count("N", "N"),
        Output::count("D", "D"),
        Output::count("rank", "r"),
        Output::count("n_groups", "P"),
        Output::text("groups", "Π"),
        Output::text("matrix", "A"),
    ],
    plots: &[],
    presets: &[
        Preset {
            id: "falling-body",
            values: "vars=y:m,y0:m,v0:m/s,g:m/s^2,t:s&repeat=y0,t",
        },
        Preset {
            id: "beam-deflection",
            values: "vars=y:m,w:m,h:m,L:m,F:N,E:N/m^2&repeat=h,E",
        },
        Preset {
            id: "brake-wear",
            values: "vars=w:m/s,v:m/s,p:N/m^2&repeat=v,p",
        },
        Preset {
            id: "brake-wear-hardness",
            values: "vars=w:m/s,v:m/s,p:N/m^2,H:N/m^2&repeat=v,H",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let variables = parse_variables(values.text("vars")?, unit_dimension)?;
    let repeating = parse_repeating(values.text("repeat")?, &variables)?;
    let names: Vec<&str> = variables.iter().map(|v| v.name.as_str()).collect();
    let dimensions: Vec<_> = variables.iter().map(|v| v.dimension).collect();
    let result = pi_groups(&dimensions, repeating.as_deref(), &names)?;
    let n = variables.len();
    let d = result.matrix.bases.len();
    let mut out = Computed::default();
    out.num("N", n as f64)
        .num("D", d as f64)
        .num("rank", result.rank as f64)
        .num("n_groups", result.groups.len() as f64);
    let texts: Vec<String> = result
        .groups
        .iter()
        .map(|g| group_text(&names, g))
        .collect();
    out.text("groups", texts.join("; "));

    let mut table = vec![std::iter::once(MessageArg::Text(String::new()))
        .chain(names.iter().map(|s| MessageArg::Text(s.to_string())))
        .collect::<Vec<_>>()];
    for (row, &base) in result.matrix.rows.iter().zip(&result.matrix.bases) {
        table.push(
            std::iter::once(MessageArg::Name(Dimension::BASE_SYMBOLS[base]))
                .chain(row.iter().map(|e| MessageArg::Text(e.to_string())))
                .collect(),
        );
    }
    out.values.push(("matrix", OutValue::Table(table)));

    if result.groups.is_empty() {
        out.note(key::NOTE_NO_GROUPS, vec![]);
    } else {
        let formulas: Vec<String> = result
            .groups
            .iter()
            .enumerate()
            .map(|(k, g)| {
                format!(
                    "Π{} = {}",
                    crate::units::subscript(k + 1),
                    group_formula(&names, g)
                )
            })
            .collect();
        out.note(key::NOTE_FORMULAS, vec![formulas.join(", ").into()]);
        let repeating: Vec<&str> = result.repeating.iter().map(|&i| names[i]).collect();
        if !repeating.is_empty() {
            out.note(key::NOTE_REPEATING, vec![repeating.join(", ").into()]);
        }
        out.note(key::NOTE_NOT_UNIQUE, vec![]);
        let dropped: Vec<&str> = (0..n)
            .filter(|&i| result.groups.iter().all(|g| g[i] == 0))
            .map(|i| names[i])
            .collect();
        if !dropped.is_empty() {
            out.note(key::NOTE_FALLS_OUT, vec![dropped.join(", ").into()]);
        }
    }
    if result.rank < d {
        out.note(
            key::NOTE_RANK_BELOW_D,
            vec![
                result.rank.into(),
                d.into(),
                (n - d).into(),
                result.groups.len().into(),
            ],
        );
    }
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOTE_FALLS_OUT = "buckingham.note.falls_out",
        NOTE_FORMULAS = "buckingham.note.formulas",
        NOTE_NOT_UNIQUE = "buckingham.note.not_unique",
        NOTE_NO_GROUPS = "buckingham.note.no_groups",
        NOTE_RANK_BELOW_D = "buckingham.note.rank_below_d",
        NOTE_REPEATING = "buckingham.note.repeating",
    }
}
