//! Every text the product can show exists in both language tables: every
//! key the two crates declare (walked through their catalogues), the keys
//! derived from ids (the calculators' descriptions, chapters, languages,
//! embed parts), and every key the results of every default and preset
//! carry.

use std::collections::BTreeSet;

use impacts::i18n::{lookup, set_language, Lang};
use impacts_core::calculators::ALL;
use impacts_core::form::{evaluate, from_preset_value, FieldState, Outcome};
use impacts_core::message::{Key, Label, Message, MessageArg};
use impacts_core::model::{Calculator, InputKind};
use impacts_core::query::PARTS;

fn declared_keys() -> BTreeSet<Key> {
    impacts_core::catalog::all_keys()
        .chain(impacts::catalog::all_keys())
        .collect()
}

#[test]
fn every_declared_key_exists_in_both_tables() {
    let keys = declared_keys();
    assert!(keys.len() > 350, "only {} keys declared", keys.len());
    for lang in Lang::ALL {
        set_language(lang);
        let missing: Vec<_> = keys
            .iter()
            .filter(|k| lookup(k.as_str()).is_none())
            .collect();
        set_language(Lang::En);
        assert!(missing.is_empty(), "{lang:?}: missing texts {missing:?}");
    }
}

#[test]
fn every_key_derived_from_ids_exists_in_both_tables() {
    let mut keys: Vec<String> = (2..=8).map(|c| format!("chapter.{c}")).collect();
    keys.extend(
        Lang::ALL
            .iter()
            .map(|l| format!("site.language.{}", l.code())),
    );
    keys.extend(PARTS.iter().map(|p| format!("share.part.{p}")));
    for lang in Lang::ALL {
        set_language(lang);
        let missing: Vec<_> = keys.iter().filter(|k| lookup(k).is_none()).collect();
        set_language(Lang::En);
        assert!(missing.is_empty(), "{lang:?}: missing texts {missing:?}");
    }
}

fn keys_of_description(calc: &Calculator) -> Vec<String> {
    let id = calc.id;
    let mut keys = vec![
        format!("{id}.title"),
        format!("{id}.summary"),
        format!("{id}.about"),
        format!("chapter.{}", calc.chapter),
    ];
    keys.extend(calc.inputs.iter().map(|i| format!("{id}.in.{}", i.id)));
    keys.extend(calc.outputs.iter().map(|o| format!("{id}.out.{}", o.id)));
    keys.extend(calc.plots.iter().map(|p| format!("{id}.plot.{p}")));
    keys.extend(calc.presets.iter().map(|p| format!("{id}.preset.{}", p.id)));
    for input in calc.inputs {
        match &input.kind {
            InputKind::Choice { options, .. } => {
                keys.extend(options.iter().map(|o| format!("{id}.opt.{}.{o}", input.id)))
            }
            InputKind::Text { rows, .. } => {
                keys.extend(rows.iter().map(|c| format!("{id}.col.{}.{c}", input.id)))
            }
            InputKind::Number { .. } | InputKind::List { .. } => {}
        }
    }
    keys
}

#[test]
fn every_text_of_every_description_exists() {
    for lang in Lang::ALL {
        set_language(lang);
        for calc in ALL {
            for key in keys_of_description(calc) {
                assert!(lookup(&key).is_some(), "{lang:?}: missing text {key}");
            }
        }
    }
    set_language(Lang::En);
}

/// The keys of a message and of the messages inside it.
fn message_keys(message: &Message, out: &mut Vec<Key>) {
    out.push(message.key);
    for arg in &message.args {
        arg_keys(arg, out);
    }
}

fn arg_keys(arg: &MessageArg, out: &mut Vec<Key>) {
    match arg {
        MessageArg::Message(m) | MessageArg::Sentence(m) => message_keys(m, out),
        MessageArg::List(items) => items.iter().for_each(|a| arg_keys(a, out)),
        _ => {}
    }
}

fn label_keys(label: &Label, out: &mut Vec<Key>) {
    if let Label::Text(message) = label {
        message_keys(message, out);
    }
}

/// The keys of the texts an outcome carries: notes, plot labels, messages.
fn outcome_keys(outcome: &Outcome) -> Vec<Key> {
    let mut keys = Vec::new();
    match outcome {
        Outcome::Computed(c) => {
            for note in &c.notes {
                message_keys(note, &mut keys);
            }
            for plot in &c.plots {
                plot.series
                    .iter()
                    .for_each(|s| label_keys(&s.label, &mut keys));
                plot.fills
                    .iter()
                    .for_each(|f| label_keys(&f.label, &mut keys));
                plot.markers
                    .iter()
                    .for_each(|m| label_keys(&m.label, &mut keys));
            }
        }
        Outcome::Failed(e) => message_keys(&e.message, &mut keys),
        Outcome::Invalid(errors) => errors.iter().for_each(|(_, m)| message_keys(m, &mut keys)),
    }
    keys
}

#[test]
fn every_key_the_results_carry_is_declared() {
    let declared = declared_keys();
    let mut checked = 0;
    for calc in ALL {
        let defaults: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
        let mut cases = vec![defaults.clone()];
        for preset in calc.presets {
            let mut states = defaults.clone();
            for (id, text) in preset.pairs() {
                let n = calc.inputs.iter().position(|i| i.id == id).unwrap();
                states[n] = from_preset_value(&calc.inputs[n], text);
            }
            cases.push(states);
        }
        for states in cases {
            for key in outcome_keys(&evaluate(calc, &states)) {
                assert!(
                    declared.contains(&key),
                    "{}: {key} is not in a catalogue",
                    calc.id
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 200, "only {checked} texts checked");
}
