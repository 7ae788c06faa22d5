//! The language tables: every key in both languages with the same
//! placeholders, and numbers written and read with the Czech decimal comma.

use std::collections::{BTreeSet, HashMap};

use impacts::i18n::{number, numbers_in, placeholders, set_language, t, t_fmt, Lang};
use impacts::units::{parse_quantity_with, DecimalMark, Quantity};

fn keys(lang: Lang) -> BTreeSet<&'static str> {
    lang.entries().iter().map(|(k, _)| *k).collect()
}

#[test]
fn every_key_exists_in_every_language() {
    let english = keys(Lang::En);
    let czech = keys(Lang::Cs);
    let missing_cs: Vec<_> = english.difference(&czech).collect();
    let missing_en: Vec<_> = czech.difference(&english).collect();
    assert!(
        missing_cs.is_empty(),
        "{} keys missing in cs.txt: {missing_cs:?}",
        missing_cs.len()
    );
    assert!(
        missing_en.is_empty(),
        "{} keys missing in en.txt: {missing_en:?}",
        missing_en.len()
    );
}

#[test]
fn every_line_of_a_table_is_an_entry_a_comment_or_blank() {
    for lang in Lang::ALL {
        let malformed = impacts::i18n::malformed_lines(lang);
        assert!(malformed.is_empty(), "{}.txt: {malformed:?}", lang.code());
    }
}

#[test]
fn no_key_is_written_twice() {
    for lang in Lang::ALL {
        let mut seen = BTreeSet::new();
        let twice: Vec<_> = lang
            .entries()
            .into_iter()
            .filter(|(key, _)| !seen.insert(*key))
            .collect();
        assert!(twice.is_empty(), "{}.txt: {twice:?}", lang.code());
    }
}

#[test]
fn placeholders_agree_between_languages() {
    let czech: HashMap<_, _> = Lang::Cs.entries().iter().copied().collect();
    let differing: Vec<_> = Lang::En
        .entries()
        .iter()
        .filter_map(|(key, english)| {
            let translated = czech.get(key)?;
            (placeholders(english) != placeholders(translated)).then_some(*key)
        })
        .collect();
    assert!(differing.is_empty(), "placeholders differ: {differing:?}");
}

#[test]
fn placeholders_are_found() {
    assert_eq!(placeholders("a {1} b {0} c {1} {x}"), vec!["0", "1"]);
    assert!(placeholders("{ no }").is_empty());
}

#[test]
fn czech_texts_are_translated() {
    // The completeness test cannot see an English text copied into cs.txt;
    // the long descriptions at least must differ.
    let czech: HashMap<_, _> = Lang::Cs.entries().iter().copied().collect();
    let copied: Vec<_> = Lang::En
        .entries()
        .iter()
        .filter(|(k, en)| k.ends_with(".about") && czech.get(k) == Some(en))
        .map(|(k, _)| *k)
        .collect();
    assert!(copied.is_empty(), "untranslated descriptions: {copied:?}");
}

#[test]
fn czech_writes_a_decimal_comma() {
    set_language(Lang::Cs);
    assert_eq!(t("page.inputs"), "Vstupy");
    assert_eq!(number("0.1242"), "0,1242");
    assert_eq!(number("2.5 × 10⁻³"), "2,5 × 10⁻³");
    assert_eq!(
        numbers_in("x_b = 0.1242 m, 4. díl"),
        "x_b = 0,1242 m, 4. díl"
    );
    assert_eq!(
        t_fmt("error.min_inclusive", &[impacts::i18n::arg(&0.5)]),
        "Musí být alespoň 0,5."
    );
    set_language(Lang::En);
    assert_eq!(t("page.inputs"), "Inputs");
    assert_eq!(number("0.1242"), "0.1242");
    assert_eq!(numbers_in("x_b = 0.1242 m"), "x_b = 0.1242 m");
    assert_eq!(
        t_fmt("error.min_inclusive", &[impacts::i18n::arg(&0.5)]),
        "Must be at least 0.5."
    );
}

#[test]
fn czech_reads_a_decimal_comma() {
    set_language(Lang::Cs);
    let mark = impacts::i18n::decimal_mark();
    assert_eq!(mark, DecimalMark::Comma);
    let m = Quantity::Length.si_unit();
    assert_eq!(
        parse_quantity_with("0,5", Quantity::Length, m, mark),
        Ok(0.5)
    );
    assert_eq!(
        parse_quantity_with("0.5", Quantity::Length, m, mark),
        Ok(0.5)
    );
    set_language(Lang::En);
    assert_eq!(impacts::i18n::decimal_mark(), DecimalMark::Point);
}

#[test]
fn browser_preferences_choose_the_language() {
    assert_eq!(Lang::from_preferences(&["cs-CZ", "en"]), Lang::Cs);
    assert_eq!(Lang::from_preferences(&["sk"]), Lang::Cs);
    assert_eq!(Lang::from_preferences(&["de-DE", "cs"]), Lang::Cs);
    assert_eq!(Lang::from_preferences(&["en-GB", "cs"]), Lang::En);
    assert_eq!(Lang::from_preferences(&["fr"]), Lang::En);
    assert_eq!(Lang::from_preferences::<&str>(&[]), Lang::En);
    assert_eq!(Lang::from_code("cs"), Some(Lang::Cs));
    assert_eq!(Lang::from_code("xx"), None);
}
