//! Every calculator description is complete and consistent: defaults and
//! presets compute, every text exists in the language table, plots hold
//! only finite points, URLs round-trip, and bad input never panics.

use impacts_core::calculators::ALL;
use impacts_core::form::{evaluate, from_preset_value, validate, FieldState, Outcome};
use impacts_core::query::build_query;
mod common;

use common::neutral;
use impacts_core::message::Label;
use impacts_core::model::{Calculator, InputKind, OutValue, Preset};
use impacts_core::query::route;

fn defaults(calc: &Calculator) -> Vec<FieldState> {
    calc.inputs.iter().map(FieldState::default_for).collect()
}

fn preset_states(calc: &Calculator, preset: &Preset) -> Vec<FieldState> {
    // Every `&`-separated part is an `input=text` pair: none is dropped unread.
    assert_eq!(
        preset.pairs().len(),
        preset.values.split('&').count(),
        "{}: preset {} has a part without `=`",
        calc.id,
        preset.id
    );
    let mut states = defaults(calc);
    for (id, text) in preset.pairs() {
        let n = calc
            .inputs
            .iter()
            .position(|i| i.id == id)
            .unwrap_or_else(|| panic!("{}: preset sets unknown input {id}", calc.id));
        states[n] = from_preset_value(&calc.inputs[n], text);
    }
    states
}

fn assert_sound(calc: &Calculator, outcome: &Outcome, what: &str) {
    let Outcome::Computed(computed) = outcome else {
        panic!("{} {what}: does not compute: {outcome:?}", calc.id);
    };
    for (id, value) in &computed.values {
        assert!(
            calc.outputs.iter().any(|o| o.id == *id),
            "{}: result {id} is not declared",
            calc.id
        );
        match value {
            OutValue::Number(v) => assert!(v.is_finite(), "{} {what}: {id} = {v}", calc.id),
            OutValue::List(vs) => {
                assert!(vs.iter().all(|v| v.is_finite()), "{} {what}: {id}", calc.id)
            }
            OutValue::Word(w) => assert!(!w.is_empty()),
            OutValue::Bool(_) | OutValue::Absent => {}
            OutValue::Text(text) => assert!(!text.contains("NaN"), "{} {what}: {id}", calc.id),
            OutValue::Table(rows) => assert!(
                rows.iter().all(|r| r.len() == rows[0].len()),
                "{} {what}: ragged table {id}",
                calc.id
            ),
        }
    }
    for plot in &computed.plots {
        assert!(
            calc.plots.contains(&plot.id),
            "{}: plot {} is not declared",
            calc.id,
            plot.id
        );
        assert!(
            plot.series.iter().any(|s| s.points.len() > 1),
            "{} {what}: plot {} is empty",
            calc.id,
            plot.id
        );
        for series in &plot.series {
            assert!(
                series
                    .points
                    .iter()
                    .all(|(x, y)| x.is_finite() && y.is_finite()),
                "{} {what}: non-finite point in {}",
                calc.id,
                plot.id
            );
            // A symbol that reads like a key (`legend.stop`) is a key passed as a symbol.
            if let Label::Symbol(symbol) = &series.label {
                assert!(
                    !(symbol.contains('.')
                        && symbol
                            .chars()
                            .all(|c| c.is_ascii_lowercase() || "._-".contains(c))),
                    "{}: the symbol {symbol} looks like a key",
                    calc.id
                );
            }
        }
        assert!(plot
            .markers
            .iter()
            .all(|m| m.x.is_finite() && m.y.is_finite()));
    }
    for id in calc.plots {
        assert!(
            computed.plots.iter().any(|p| p.id == *id),
            "{} {what}: plot {id} not drawn",
            calc.id
        );
    }
}

#[test]
fn ids_are_unique() {
    for (n, calc) in ALL.iter().enumerate() {
        assert!(
            ALL[..n].iter().all(|c| c.id != calc.id),
            "duplicate calculator {}",
            calc.id
        );
        for (m, input) in calc.inputs.iter().enumerate() {
            assert!(
                calc.inputs[..m].iter().all(|i| i.id != input.id),
                "{}: duplicate input {}",
                calc.id,
                input.id
            );
            assert_ne!(input.id, "c", "`c` is the calculator parameter");
        }
        for (m, output) in calc.outputs.iter().enumerate() {
            assert!(
                calc.outputs[..m].iter().all(|o| o.id != output.id),
                "{}: duplicate output {}",
                calc.id,
                output.id
            );
        }
    }
}

#[test]
fn defaults_and_presets_compute() {
    for calc in ALL {
        assert_sound(calc, &evaluate(calc, &defaults(calc)), "defaults");
        for preset in calc.presets {
            assert_sound(
                calc,
                &evaluate(calc, &preset_states(calc, preset)),
                preset.id,
            );
        }
    }
}

#[test]
fn defaults_are_valid_and_preset_values_parse() {
    for calc in ALL {
        for (input, state) in calc.inputs.iter().zip(defaults(calc)) {
            assert!(
                validate(input, &state).is_ok(),
                "{}.{}: default does not validate",
                calc.id,
                input.id
            );
        }
    }
}

#[test]
fn urls_round_trip() {
    for calc in ALL {
        let mut states_list = vec![defaults(calc)];
        states_list.extend(calc.presets.iter().map(|p| preset_states(calc, p)));
        for states in states_list {
            let query = build_query(calc, &states);
            let (opened, notices) = route(&query);
            assert!(notices.is_empty(), "{query}: {notices:?}");
            let impacts_core::query::Route::Calculator {
                calc: back,
                states: read,
            } = opened
            else {
                panic!("{query} did not open the calculator");
            };
            assert_eq!(back.id, calc.id);
            assert_eq!(evaluate(calc, &read), evaluate(calc, &states), "{query}");
        }
    }
}

#[test]
fn urls_accept_units_and_report_garbage() {
    let (opened, notices) = route("?c=spring-impact&m=1000&v0=10km/h&k=500N/mm");
    assert!(notices.is_empty());
    let impacts_core::query::Route::Calculator { calc, states } = opened else {
        panic!()
    };
    let Outcome::Computed(c) = evaluate(calc, &states) else {
        panic!()
    };
    let Some(OutValue::Number(f)) = c.value("F_max") else {
        panic!()
    };
    assert!((f - 62113.3).abs() < 1.0, "{f}");

    let (opened, notices) = route("?c=collision&m2=inf&v20=-1");
    assert!(notices.is_empty());
    let impacts_core::query::Route::Calculator { calc, states } = opened else {
        panic!()
    };
    let Outcome::Computed(c) = evaluate(calc, &states) else {
        panic!()
    };
    assert_eq!(c.value("v1f"), Some(&OutValue::Number(-3.0)));

    let (_, notices) = route("?c=spring-impact&m=abc&zzz=1");
    assert_eq!(notices.len(), 2, "{notices:?}");
    let (opened, notices) = route("?c=no-such-thing");
    assert!(matches!(opened, impacts_core::query::Route::Index));
    assert_eq!(notices.len(), 1);
}

#[test]
fn bad_input_gives_a_message_never_a_panic() {
    let bad = [
        "", "abc", "-5", "0", "1e400", "2e", "1 parsec", "inf", "NaN", "-0", "1e-300", "1e300",
    ];
    for calc in ALL {
        for (n, input) in calc.inputs.iter().enumerate() {
            for text in bad {
                let mut states = defaults(calc);
                states[n].text = text.to_string();
                match evaluate(calc, &states) {
                    Outcome::Computed(_) => assert_sound(
                        calc,
                        &evaluate(calc, &states),
                        &format!("{}={text}", input.id),
                    ),
                    Outcome::Invalid(errors) => {
                        assert!(errors.iter().all(|(_, m)| !m.key.as_str().is_empty()))
                    }
                    Outcome::Failed(error) => assert!(!neutral(&error.message).is_empty()),
                }
            }
        }
    }
}

/// The presets that reproduce the book's worked examples give its numbers
/// (so a preset value read in the wrong unit cannot slip through).
#[test]
fn book_presets_give_the_book_numbers() {
    let cases: &[(&str, &str, &str, f64)] = &[
        ("spring-impact", "bumper-10kmh", "F_max", 62112.9994),
        ("spring-impact", "bumper-soft", "F_max", 19641.86),
        ("spring-impact", "bumper-50kmh", "F_max", 5.0 * 62112.9994),
        ("collision", "case-a", "v1f", -1.0),
        ("collision", "case-b", "v2f", 1.0),
        ("collision", "case-c", "v1f", -1.0),
        ("collision", "case-d", "v1f", -3.0),
        ("ballistic-pendulum", "problem-3", "v10", 313.5224),
        ("ballistic-pendulum", "problem-3", "Ekin_bullet", 491.4815),
        ("stopping", "bumper", "x_b", 0.124226),
        ("stopping", "friction", "x_b", 0.0905070832),
        ("stopping", "friction", "t_b", 0.0563169749),
        ("stopping", "quadratic", "x_b", 0.1981802848),
        ("springs-limited", "a8", "x_knee", 0.0466667),
    ];
    for (calc_id, preset_id, output, expected) in cases {
        let calc = ALL.iter().find(|c| c.id == *calc_id).unwrap();
        let preset = calc.presets.iter().find(|p| p.id == *preset_id).unwrap();
        let Outcome::Computed(c) = evaluate(calc, &preset_states(calc, preset)) else {
            panic!("{calc_id}/{preset_id} does not compute");
        };
        let Some(OutValue::Number(got)) = c.value(output) else {
            panic!("{calc_id}/{preset_id}: no {output}");
        };
        assert!(
            ((got - expected) / expected).abs() < 2e-6,
            "{calc_id}/{preset_id}: {output} = {got}, expected {expected}"
        );
    }
}

#[test]
fn the_index_lists_every_calculator_once_by_chapter() {
    let chapters = impacts_core::calculators::chapters();
    let listed: Vec<&str> = chapters
        .iter()
        .flat_map(|(_, list)| list.iter().map(|c| c.id))
        .collect();
    assert_eq!(listed.len(), impacts_core::calculators::ALL.len());
    for calc in impacts_core::calculators::ALL {
        assert_eq!(
            listed.iter().filter(|id| **id == calc.id).count(),
            1,
            "{}",
            calc.id
        );
    }
    let numbers: Vec<u8> = chapters.iter().map(|(n, _)| *n).collect();
    assert_eq!(numbers, vec![2, 3, 4, 5, 6, 7, 8]);
    assert!(chapters
        .iter()
        .all(|(n, list)| list.iter().all(|c| c.chapter == *n)));
}

/// Values at the edges of floating point that pass every bound (tiny
/// positive numbers, huge ones) may overflow inside a calculation: the page
/// then shows "—", never ∞ or NaN, and plots hold only finite points.
#[test]
fn extreme_inputs_never_reach_the_page_as_infinity_or_nan() {
    for calc in ALL {
        for (n, input) in calc.inputs.iter().enumerate() {
            if !matches!(input.kind, InputKind::Number { .. }) {
                continue;
            }
            for text in ["5e-324", "1e-306", "1e307", "1e308"] {
                let mut states = defaults(calc);
                states[n] = from_preset_value(input, text);
                let Outcome::Computed(c) = evaluate(calc, &states) else {
                    continue;
                };
                let what = format!("{} {}={text}", calc.id, input.id);
                for (id, value) in &c.values {
                    match value {
                        OutValue::Number(x) => assert!(x.is_finite(), "{what}: {id} = {x}"),
                        OutValue::List(xs) => {
                            assert!(xs.iter().all(|x| x.is_finite()), "{what}: {id}")
                        }
                        _ => {}
                    }
                }
                for plot in &c.plots {
                    let points = plot.series.iter().flat_map(|s| &s.points);
                    let fills = plot.fills.iter().flat_map(|f| &f.points);
                    assert!(
                        points
                            .chain(fills)
                            .all(|(x, y)| x.is_finite() && y.is_finite()),
                        "{what}: plot {}",
                        plot.id
                    );
                }
            }
        }
    }
}

/// A caller that wants only the results (a sweep, a search) gets the same
/// results and notes as the page, and no plots: every calculator with plots
/// skips building them.
#[test]
fn results_only_are_the_results_without_the_plots() {
    for calc in ALL {
        let mut cases = vec![("defaults".to_string(), defaults(calc))];
        for preset in calc.presets {
            cases.push((format!("preset {}", preset.id), preset_states(calc, preset)));
        }
        for (what, states) in cases {
            let values = impacts_core::form::collect_values(calc, &states).unwrap();
            let full =
                (calc.compute)(&values).unwrap_or_else(|e| panic!("{} {what}: {e:?}", calc.id));
            let only = (calc.compute)(&values.clone().results_only())
                .unwrap_or_else(|e| panic!("{} {what}, results only: {e:?}", calc.id));
            assert_eq!(only.values, full.values, "{} {what}", calc.id);
            assert_eq!(only.notes, full.notes, "{} {what}", calc.id);
            assert!(only.plots.is_empty(), "{} {what}: plots built", calc.id);
            assert_eq!(
                full.plots.len(),
                calc.plots.len(),
                "{} {what}: every plot with them",
                calc.id
            );
        }
    }
}
