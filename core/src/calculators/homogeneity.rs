//! Sec. 8.1: the check of dimensional homogeneity of a formula, and the
//! unknown exponent that makes it homogeneous (8.1: S = 3).

use crate::model::{CalcError, Calculator, Computed, Input, Output, Preset, Values};
use crate::physics::dimensional::{check_homogeneity, parse_variables, unit_dimension, Verdict};
use crate::units::Quantity;

pub static CALCULATOR: Calculator = Calculator {
    id: "homogeneity",
    chapter: 8,
    section: "8.1",
    formulas: r#"
(8.1) y = C*F*L^`S`/(E*J) ! linear -> exponent
()    `m` = 1*`N`*`m`^`S`/(`N`*`m`^(-2)*`m`^4) ! linear; "⇒" 1 = `S` - 2 ! linear
(8.2) y = y_0 + v_0*t + 1/2*g*t^2 ! linear
"#,
    inputs: &[
        Input::text("formula", "", "y = C*F*L^S/(E*J)"),
        Input::text("vars", "x_i", "y:m,C:1,F:N,L:m,E:Pa,J:m^4").as_rows(&["name", "unit"]),
    ],
    outputs: &[
        Output::text("homogeneous", ""),
        Output::text("lhs", "[L]"),
        Output::text("rhs", "[R]"),
        Output::number("exponent", "S", Quantity::Dimensionless, ""),
    ],
    plots: &[],
    presets: &[
        Preset {
            id: "beam-deflection",
            values: "formula=y = C*F*L^S/(E*J)&vars=y:m,C:1,F:N,L:m,E:N*m^-2,J:m^4",
        },
        Preset {
            id: "falling-body",
            values: "formula=y = y0 + v0*t + g*t^2/2&vars=y:m,y0:m,v0:m/s,g:m/s^2,t:s",
        },
        Preset {
            id: "wrong-formula",
            values: "formula=y = y0 + v0*t^2&vars=y:m,y0:m,v0:m/s,t:s",
        },
    ],
    compute,
};

fn compute(values: &Values) -> Result<Computed, CalcError> {
    let variables = parse_variables(values.text("vars")?, unit_dimension)?;
    let check = check_homogeneity(values.text("formula")?, &variables)?;
    let symbol = check.symbol.clone().unwrap_or_default();
    let mut out = Computed::default();
    out.text("lhs", check.left.text(&symbol))
        .text("rhs", check.right.text(&symbol));
    match check.verdict {
        Verdict::Homogeneous { exponent } => {
            out.flag("homogeneous", true);
            if let Some(value) = exponent {
                out.num("exponent", value.to_f64());
                out.note(
                    key::NOTE_SOLVED,
                    vec![symbol.into(), value.to_string().into()],
                );
            }
        }
        Verdict::AnyExponent => {
            out.flag("homogeneous", true);
            out.note(key::NOTE_ANY, vec![symbol.into()]);
        }
        Verdict::Not { first, second } => {
            out.flag("homogeneous", false);
            if check.symbol.is_some() {
                out.note(
                    key::NOTE_NONE,
                    vec![
                        symbol.clone().into(),
                        first.text(&symbol).into(),
                        second.text(&symbol).into(),
                    ],
                );
            } else {
                out.note(
                    key::NOTE_DIFFER,
                    vec![first.text(&symbol).into(), second.text(&symbol).into()],
                );
            }
        }
    }
    Ok(out)
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOTE_ANY = "homogeneity.note.any",
        NOTE_DIFFER = "homogeneity.note.differ",
        NOTE_NONE = "homogeneity.note.none",
        NOTE_SOLVED = "homogeneity.note.solved",
    }
}
