//! The corrections to the book (`?page=corrections`, the registry in
//! `impacts_core::corrections`) against the language tables: every id the
//! tables cite has an entry, every entry is cited or marks a formula, the
//! calculators an entry names are those whose texts cite it, both languages
//! cite the same ids in the same texts, and no text speaks of a correction
//! or an internal decision without a citation that links to it.

use std::collections::{BTreeMap, BTreeSet};

use impacts::i18n::{lookup, set_language, Lang};
use impacts_core::calculators;
use impacts_core::corrections::{citations, looks_like_citation, Correction, ALL, PARTS};

/// Every `{…}` of `text` that looks like a citation (a capital letter and a
/// number), whether or not the registry has it.
fn cited_ids(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(start) = rest.find('{') {
        let after = &rest[start + 1..];
        match after.find('}') {
            Some(end) if looks_like_citation(&after[..end]) => {
                out.push(after[..end].to_string());
                rest = &after[end + 1..];
            }
            _ => rest = after,
        }
    }
    out
}

/// The calculator a key of the tables belongs to (`stopping.note.x` →
/// `stopping`), if any.
fn calculator_of(key: &str) -> Option<&'static str> {
    let id = key.split('.').next()?;
    calculators::find(id).map(|c| c.id)
}

#[test]
fn every_cited_id_has_an_entry_in_both_languages() {
    for lang in Lang::ALL {
        let unknown: Vec<_> = lang
            .entries()
            .iter()
            .flat_map(|(key, text)| cited_ids(text).into_iter().map(move |id| (*key, id)))
            .filter(|(_, id)| impacts_core::corrections::find(id).is_none())
            .collect();
        assert!(
            unknown.is_empty(),
            "{lang:?}: citations without an entry: {unknown:?}"
        );
    }
}

#[test]
fn both_languages_cite_the_same_ids_in_the_same_texts() {
    let czech: BTreeMap<_, _> = Lang::Cs.entries().iter().copied().collect();
    let differing: Vec<_> = Lang::En
        .entries()
        .iter()
        .filter(|(key, english)| {
            let mut en = cited_ids(english);
            let mut cs = cited_ids(czech.get(key).copied().unwrap_or(""));
            en.sort();
            cs.sort();
            en != cs
        })
        .map(|(key, _)| *key)
        .collect();
    assert!(
        differing.is_empty(),
        "citations differ between en and cs: {differing:?}"
    );
}

/// The calculators whose texts cite `entry`, and those with a formula it marks.
fn users(entry: &Correction) -> BTreeSet<&'static str> {
    let mut out: BTreeSet<&'static str> = entry.marks.iter().map(|(calc, _)| *calc).collect();
    for (key, text) in Lang::En.entries() {
        if citations(text).iter().any(|(_, _, c)| c.id == entry.id) {
            if let Some(calc) = calculator_of(key) {
                out.insert(calc);
            }
        }
    }
    out
}

#[test]
fn every_entry_is_cited_by_the_calculators_it_names() {
    for entry in ALL {
        let users = users(entry);
        assert!(
            !users.is_empty(),
            "{}: no text cites it and no formula marks it",
            entry.id
        );
        let named: BTreeSet<&str> = entry.calculators.iter().copied().collect();
        assert_eq!(
            named, users,
            "{}: the calculators it names and those that cite it or mark it",
            entry.id
        );
    }
}

#[test]
fn every_entry_has_its_texts_in_both_languages() {
    for lang in Lang::ALL {
        set_language(lang);
        for entry in ALL {
            for part in PARTS {
                let key = entry.key(part);
                assert!(
                    lookup(&key).is_some_and(|t| !t.trim().is_empty()),
                    "{lang:?}: no text {key}"
                );
            }
        }
        for class in impacts_core::corrections::CLASSES {
            let key = format!("corrections.class.{class}");
            assert!(lookup(&key).is_some(), "{lang:?}: no text {key}");
            assert!(
                ALL.iter().any(|e| e.class() == class),
                "no entry of class {class}"
            );
        }
    }
    set_language(Lang::En);
    let czech: BTreeMap<_, _> = Lang::Cs.entries().iter().copied().collect();
    let untranslated: Vec<_> = Lang::En
        .entries()
        .iter()
        .filter(|(key, en)| {
            key.starts_with("correction.")
                && (key.ends_with(".why") || key.ends_with(".title"))
                && czech.get(key) == Some(en)
        })
        .map(|(key, _)| *key)
        .collect();
    assert!(untranslated.is_empty(), "untranslated: {untranslated:?}");
}

/// Words that announce a correction or a decision in the tables' prose.
const ANNOUNCING: [&str; 5] = ["errata ", "erratum ", "decision ", "rozhodnutí ", "Errata "];

#[test]
fn no_text_names_a_correction_or_a_decision_without_citing_it() {
    for lang in Lang::ALL {
        let bare: Vec<_> = lang
            .entries()
            .iter()
            .filter(|(key, _)| !key.starts_with("correction."))
            .filter_map(|(key, text)| {
                ANNOUNCING.iter().find_map(|word| {
                    let at = text.find(word)?;
                    let next = text[at + word.len()..].chars().next()?;
                    next.is_ascii_uppercase().then_some((*key, *word))
                })
            })
            .collect();
        assert!(
            bare.is_empty(),
            "{lang:?}: ids named without a citation: {bare:?}"
        );
        // An id in parentheses without braces, as "(B1)" or "(D7)" was written.
        let unmarked: Vec<_> = lang
            .entries()
            .iter()
            .filter(|(key, _)| !key.starts_with("correction."))
            .filter(|(_, text)| {
                ALL.iter().any(|e| {
                    text.contains(&format!("({})", e.id)) || text.contains(&format!(" {},", e.id))
                })
            })
            .map(|(key, _)| *key)
            .collect();
        assert!(
            unmarked.is_empty(),
            "{lang:?}: ids without braces: {unmarked:?}"
        );
    }
}
