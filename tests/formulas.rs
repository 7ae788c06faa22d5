//! The formula panel as the page writes it: every entry of every
//! calculator's formulas renders to well-formed MathML in both languages,
//! and the working puts the values in, in the units chosen, in the page's
//! number format, ending with each result as the results table shows it.

use impacts::i18n::{set_language, Lang};
use impacts::present::formula::{entries, mathml, working, Units, Working};
use impacts::present::output_with_unit;
use impacts_core::calculators::{find, ALL};
use impacts_core::form::{collect_values, evaluate, from_preset_value, FieldState, Outcome};
use impacts_core::formula::eval::Context;
use impacts_core::model::Calculator;

/// The text of MathML as a browser's `textContent` has it: tags left out,
/// entities decoded, invisible operators dropped.
fn text_content(mathml: &str) -> String {
    let mut out = String::new();
    let mut rest = mathml;
    while let Some(start) = rest.find('<') {
        out.push_str(&rest[..start]);
        let end = rest[start..].find('>').expect("a tag is closed") + start;
        rest = &rest[end + 1..];
    }
    out.push_str(rest);
    out.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&")
        .replace("&#x2062;", "")
        .replace("&#x2061;", "")
}

/// Whether every element of `xml` is closed in order (and nothing else
/// looks like a tag).
fn well_formed(xml: &str) -> Result<(), String> {
    let mut open: Vec<&str> = Vec::new();
    let mut rest = xml;
    while let Some(start) = rest.find('<') {
        let end = rest[start..].find('>').ok_or("an unclosed <")? + start;
        let tag = &rest[start + 1..end];
        rest = &rest[end + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            match open.pop() {
                Some(o) if o == name => {}
                other => return Err(format!("</{name}> closes {other:?}")),
            }
        } else if !tag.ends_with('/') {
            let name = tag.split(' ').next().unwrap_or(tag);
            if !name.chars().all(|c| c.is_ascii_alphabetic()) {
                return Err(format!("<{tag}> is no element"));
            }
            open.push(name);
        }
    }
    if rest.contains('>') {
        return Err("a stray >".into());
    }
    match open.pop() {
        None => Ok(()),
        Some(o) => Err(format!("<{o}> is not closed")),
    }
}

#[test]
fn every_formula_renders_to_well_formed_mathml_in_both_languages() {
    let mut rendered = 0;
    for lang in Lang::ALL {
        set_language(lang);
        for calc in ALL.iter().copied() {
            for entry in entries(calc) {
                let ml = mathml(calc, &entry);
                if let Err(e) = well_formed(&ml) {
                    panic!("{} ({}): {e}\n{ml}", calc.id, entry.number);
                }
                let text = text_content(&ml);
                assert!(
                    !text.contains('$') && !text.contains('`'),
                    "{}: {text}",
                    calc.id
                );
                rendered += 1;
            }
        }
    }
    set_language(Lang::En);
    assert!(rendered >= 2 * 40, "only {rendered} entries rendered");
}

/// The working of every entry of `calc` with `values` set (as typed), in
/// the default units.
fn workings(calc: &'static Calculator, set: &[(&str, &str)]) -> Vec<Working> {
    let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
    for (id, text) in set {
        let n = calc.inputs.iter().position(|i| i.id == *id).unwrap();
        states[n] = from_preset_value(&calc.inputs[n], text);
    }
    let Outcome::Computed(computed) = evaluate(calc, &states) else {
        panic!("{} does not compute", calc.id)
    };
    let values = collect_values(calc, &states).unwrap();
    let inputs: Vec<&'static str> = states.iter().map(|s| s.unit).collect();
    let outputs: Vec<&'static str> = calc.outputs.iter().map(|o| o.default_unit()).collect();
    let units = Units {
        inputs: &inputs,
        outputs: &outputs,
    };
    let mut cx = Context::new(calc, &values, &computed);
    entries(calc)
        .iter()
        .map(|e| working(&mut cx, e, &units))
        .collect()
}

/// The text of the working line of `result`.
fn line_of(workings: &[Working], result: &str) -> String {
    let line = workings
        .iter()
        .flat_map(|w| &w.lines)
        .find(|l| l.result == Some(result))
        .unwrap_or_else(|| panic!("no working line gives {result}"));
    assert_eq!(well_formed(&line.mathml), Ok(()), "{}", line.mathml);
    text_content(&line.mathml)
}

#[test]
fn the_working_puts_in_the_values_in_the_chosen_units_in_both_languages() {
    let calc = find("spring-impact").unwrap();
    set_language(Lang::En);
    let w = workings(calc, &[]);
    assert_eq!(
        line_of(&w, "F_max"),
        "Fmax=2·3858 J·500 N/mm=10 km/h·1000 kg·500 N/mm=62.11 kN"
    );
    assert_eq!(line_of(&w, "t_b"), "tb=π2·22.36 rad/s=70.25 ms");
    set_language(Lang::Cs);
    let w = workings(calc, &[("v0", "2.5 m/s")]);
    assert_eq!(
        line_of(&w, "F_max"),
        "Fmax=2·3125 J·500 N/mm=2,5 m/s·1000 kg·500 N/mm=55,90 kN"
    );
    set_language(Lang::En);
}

#[test]
fn every_line_ends_with_its_result_as_the_results_show_it() {
    let mut lines = 0;
    for lang in Lang::ALL {
        set_language(lang);
        for calc in ALL.iter().copied() {
            if entries(calc).is_empty() {
                continue;
            }
            let mut cases: Vec<Vec<(&str, &str)>> = vec![vec![]];
            cases.extend(calc.presets.iter().map(|p| p.pairs()));
            for case in cases {
                let w = workings(calc, &case);
                let mut states: Vec<FieldState> =
                    calc.inputs.iter().map(FieldState::default_for).collect();
                for (id, text) in &case {
                    let n = calc.inputs.iter().position(|i| i.id == *id).unwrap();
                    states[n] = from_preset_value(&calc.inputs[n], text);
                }
                let Outcome::Computed(computed) = evaluate(calc, &states) else {
                    panic!()
                };
                for line in w.iter().flat_map(|w| &w.lines) {
                    assert_eq!(well_formed(&line.mathml), Ok(()), "{}", line.mathml);
                    let text = text_content(&line.mathml);
                    assert!(!text.contains('$'), "{}: {text}", calc.id);
                    let Some(id) = line.result else { continue };
                    let output = calc.outputs.iter().find(|o| o.id == id).unwrap();
                    let shown = output_with_unit(
                        calc,
                        output,
                        computed.value(id).unwrap(),
                        output.default_unit(),
                    );
                    assert!(
                        text.ends_with(&shown),
                        "{}: {text} does not end with {shown}",
                        calc.id
                    );
                    lines += 1;
                }
            }
        }
    }
    set_language(Lang::En);
    assert!(lines > 100, "only {lines} lines");
}

#[test]
fn what_cannot_be_evaluated_shows_what_it_takes_and_gives() {
    set_language(Lang::En);
    let calc = find("stopping").unwrap();
    let w = workings(
        calc,
        &calc
            .presets
            .iter()
            .find(|p| p.id == "quadratic")
            .unwrap()
            .pairs(),
    );
    let t_b = line_of(&w, "t_b");
    assert!(t_b.starts_with("R=1.5 1/m,ω=18.26 rad/s⇒tb="), "{t_b}");
    assert!(w
        .iter()
        .flat_map(|w| &w.notes)
        .any(|n| n.contains("Dormand–Prince")));
    // x_b by Lambert W, which says so.
    assert!(line_of(&w, "x_b").contains("W0("), "{}", line_of(&w, "x_b"));
    assert!(w
        .iter()
        .flat_map(|w| &w.notes)
        .any(|n| n.contains("Lambert W")));
}
