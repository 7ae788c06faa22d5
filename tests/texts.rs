//! Every text the calculators name exists in both language tables: the keys
//! derived from their descriptions, and every note and label their results
//! carry at the defaults and at every preset.

use impacts::i18n::{lookup, set_language, Lang};
use impacts_core::calculators::ALL;
use impacts_core::form::{evaluate, from_preset_value, FieldState, Outcome};
use impacts_core::message::{Label, Message, MessageArg};
use impacts_core::model::{Calculator, InputKind};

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
fn message_keys(message: &Message, out: &mut Vec<&'static str>) {
    out.push(message.key);
    for arg in &message.args {
        arg_keys(arg, out);
    }
}

fn arg_keys(arg: &MessageArg, out: &mut Vec<&'static str>) {
    match arg {
        MessageArg::Message(m) | MessageArg::Sentence(m) => message_keys(m, out),
        MessageArg::List(items) => items.iter().for_each(|a| arg_keys(a, out)),
        _ => {}
    }
}

fn label_keys(label: &Label, out: &mut Vec<&'static str>) {
    if let Label::Text(message) = label {
        message_keys(message, out);
    }
}

/// The keys of the texts an outcome carries: notes, plot labels, messages.
fn outcome_keys(outcome: &Outcome) -> Vec<&'static str> {
    let mut keys = Vec::new();
    match outcome {
        Outcome::Computed(c) => {
            for note in &c.notes {
                message_keys(note, &mut keys);
            }
            for plot in &c.plots {
                plot.series.iter().for_each(|s| label_keys(&s.label, &mut keys));
                plot.fills.iter().for_each(|f| label_keys(&f.label, &mut keys));
                plot.markers.iter().for_each(|m| label_keys(&m.label, &mut keys));
            }
        }
        Outcome::Failed(e) => message_keys(&e.message, &mut keys),
        Outcome::Invalid(errors) => errors.iter().for_each(|(_, m)| message_keys(m, &mut keys)),
    }
    keys
}

#[test]
fn every_text_of_every_preset_and_default_exists() {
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
                for lang in Lang::ALL {
                    set_language(lang);
                    assert!(lookup(key).is_some(), "{}: {lang:?}: missing text {key}", calc.id);
                }
                checked += 1;
            }
        }
    }
    set_language(Lang::En);
    assert!(checked > 200, "only {checked} texts checked");
}
