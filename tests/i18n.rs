//! The language tables: every key in both languages with the same
//! placeholders, and numbers written and read with the Czech decimal comma.

use std::collections::{BTreeSet, HashMap};

use impacts::i18n::{placeholders, set_language, Lang};
use impacts::present::{localise, text, text_with};
use impacts_core::message::Key;
use impacts_core::units::{parse_quantity_with, DecimalMark, Quantity};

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
    assert_eq!(text(Key::declared("page.inputs")), "Vstupy");
    assert_eq!(localise("0.1242"), "0,1242");
    assert_eq!(localise("2.5 × 10⁻³"), "2,5 × 10⁻³");
    assert_eq!(
        text_with(Key::declared("error.min_inclusive"), vec![0.5.into()]),
        "Musí být alespoň 0,5."
    );
    set_language(Lang::En);
    assert_eq!(text(Key::declared("page.inputs")), "Inputs");
    assert_eq!(localise("0.1242"), "0.1242");
    assert_eq!(
        text_with(Key::declared("error.min_inclusive"), vec![0.5.into()]),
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

#[test]
fn physics_errors_read_as_sentences_in_both_languages() {
    use impacts::present::sentence as render;
    use impacts_core::physics::stopping::StoppingError;
    use impacts_core::physics::{Fault, ParamError};
    use impacts_core::units::{parse_quantity, Quantity};

    let negative = ParamError::NotPositive {
        name: "m",
        value: -0.5,
    };
    let friction = StoppingError::FrictionStopsSooner {
        x_allow: 0.15,
        x_friction: 0.09645061728395061,
    };
    let damping = StoppingError::DampingTooStrong {
        rho: 1234000.0,
        max: 0.0001234,
    };
    let unit = parse_quantity("3 furlong", Quantity::Length, Quantity::Length.si_unit())
        .unwrap_err()
        .message();

    set_language(Lang::En);
    // A symbol stays as it is, a leading word is capitalised, both end with a full stop.
    assert_eq!(
        render(&negative.message()),
        "m must be greater than zero (got -0.5)."
    );
    assert_eq!(
        render(&friction.message()),
        "Friction alone stops the body within 0.09645 m, inside x_allow = 0.15 m, so no spring is needed."
    );
    assert!(
        render(&damping.message()).contains("= 1.234 × 10⁶ exceeds 1.234 × 10⁻⁴"),
        "{}",
        render(&damping.message())
    );
    // Exponents stay out of sentences, four digits do not pad a five-digit
    // number with a zero that reads as exact, a round small number stays as
    // it is, and a round power of ten has no zeros.
    for (x_friction, x_allow, expected) in [
        (
            3.858e-5,
            83333.33,
            "within 3.858 × 10⁻⁵ m, inside x_allow = 83333 m",
        ),
        (0.0005, 2e6, "within 0.0005 m, inside x_allow = 2 × 10⁶ m"),
    ] {
        let text = render(
            &StoppingError::FrictionStopsSooner {
                x_allow,
                x_friction,
            }
            .message(),
        );
        assert!(text.contains(expected), "{text}");
    }
    assert_eq!(
        render(&unit),
        "“furlong” is not a unit of length; use one of m, µm, mm, cm, km, in, ft."
    );

    set_language(Lang::Cs);
    assert_eq!(
        render(&negative.message()),
        "m musí být větší než nula (zadáno -0,5)."
    );
    assert_eq!(
        render(&friction.message()),
        "Samotné tření zastaví těleso na dráze 0,09645 m, tedy v mezích x_allow = 0,15 m, pružina tedy není potřeba."
    );
    assert!(
        render(&damping.message()).contains("= 1,234 × 10⁶ převyšuje 1,234 × 10⁻⁴"),
        "{}",
        render(&damping.message())
    );
    assert!(
        render(&unit)
            .starts_with("„furlong“ není jednotkou veličiny délka; použijte jednu z m, µm"),
        "{}",
        render(&unit)
    );
    set_language(Lang::En);
}

#[test]
fn errors_display_without_the_language_table() {
    use impacts_core::physics::ParamError;
    let error = ParamError::OutOfRange {
        name: "e",
        value: 1.5,
        min: 0.0,
        max: 1.0,
    };
    assert_eq!(error.to_string(), "error.param.out_of_range(e, 0, 1, 1.5)");
}

/// The words of every calculator's formulas: the words in quotes of its
/// sources.
fn formula_texts() -> BTreeSet<&'static str> {
    let mut texts = BTreeSet::new();
    for calc in impacts_core::calculators::ALL {
        for entry in impacts::present::formula::entries(calc) {
            for item in entry.items {
                if let impacts_core::formula::ItemKind::Text(word) = item.kind {
                    texts.insert(word);
                }
            }
        }
    }
    texts
}

/// Texts of formulas that read the same in both languages: subscripts by
/// convention, the names of people, and subscripts that are part of a symbol
/// the pages show as it is (results F_drive, E_total, inputs t_close), which
/// a formula must spell the same way.
const FORMULA_SYMBOLS: [&str; 37] = [
    "max",
    "kin",
    "st",
    "nom",
    "pl",
    "cont",
    "CFE",
    "qs",
    "cr",
    "amb",
    "SEA",
    "opt",
    "imp",
    "eff",
    "plast",
    "membr",
    "abs",
    "J/cm²",
    "Den Hartog:",
    "Froude:",
    "Reynolds:",
    "Maxwell:",
    "Kelvin–Voigt:",
    "drive",
    "total",
    "hour",
    "peak",
    "mean",
    "knee",
    "gas",
    "body",
    "collapse",
    "final",
    "forging",
    "pile",
    "cycle",
    "close",
];

#[test]
fn every_word_in_a_formula_has_a_translation() {
    // A word is two letters in a row, once entities such as &gt; are left out.
    let is_word = |text: &str| {
        let without_entities: String = text
            .split('&')
            .enumerate()
            .map(|(n, part)| {
                if n == 0 {
                    part
                } else {
                    part.split_once(';').map_or(part, |(_, p)| p)
                }
            })
            .collect();
        without_entities
            .as_bytes()
            .windows(2)
            .any(|pair| pair.iter().all(u8::is_ascii_alphabetic))
    };
    let texts = formula_texts();
    assert!(texts.len() > 40, "only {} formula texts found", texts.len());
    let words: Vec<_> = texts
        .into_iter()
        .filter(|text| is_word(text) && !FORMULA_SYMBOLS.contains(text))
        .collect();
    assert!(words.contains(&"unloaded at tₕ:") && words.contains(&"rigid rotor:"));
    for lang in Lang::ALL {
        let table = keys(lang);
        let missing: Vec<_> = words
            .iter()
            .filter(|w| !table.contains(format!("math.{w}").as_str()))
            .collect();
        assert!(
            missing.is_empty(),
            "formula words without math.* key in {lang:?}: {missing:?}"
        );
    }
    let unused: Vec<_> = keys(Lang::En)
        .into_iter()
        .filter_map(|key| key.strip_prefix("math."))
        .filter(|word| !words.contains(word))
        .collect();
    assert!(unused.is_empty(), "math.* keys no formula uses: {unused:?}");
}

#[test]
fn latin_case_agrees_with_unicode_for_every_czech_and_slovak_letter() {
    // Every letter of ASCII, Latin-1 and Latin Extended-A with a one-letter
    // case mapping in Unicode maps the same way here, but for the Turkish
    // dotted and dotless i and the long s, which map outside their pair.
    for code in (0x41..=0x7Au32).chain(0xC0..=0x17F) {
        if matches!(code, 0x130 | 0x131 | 0x17F) {
            continue;
        }
        let Some(c) = char::from_u32(code) else {
            continue;
        };
        let lower: Vec<char> = c.to_lowercase().collect();
        if lower.len() == 1 && lower[0] != c && lower[0] as u32 <= 0x17F {
            assert_eq!(
                impacts::i18n::latin_lowercase(&c.to_string()),
                lower[0].to_string(),
                "{c}"
            );
        }
        let upper: Vec<char> = c.to_uppercase().collect();
        if upper.len() == 1 && upper[0] != c && upper[0] as u32 <= 0x17F {
            assert_eq!(impacts::i18n::latin_upper(c), upper[0], "{c}");
        }
    }
    assert_eq!(
        impacts::i18n::latin_lowercase("ŽLUŤOUČKÝ KŮŇ ĽAĎ Ŕ"),
        "žluťoučký kůň ľaď ŕ"
    );
}

#[test]
fn a_czech_message_starting_with_a_word_is_capitalised() {
    use impacts_core::message::Message;
    set_language(Lang::Cs);
    let sentence =
        impacts::present::sentence(&Message::key(Key::declared("error.absorber.no_motion")));
    set_language(Lang::En);
    let first = sentence.chars().next().unwrap();
    assert_eq!(impacts::i18n::latin_upper(first), first, "{sentence}");
}

#[test]
fn the_shipped_table_holds_every_text_as_written() {
    // The app looks texts up in the three blocks of tools/build.rs, not
    // in the files themselves.
    for lang in Lang::ALL {
        set_language(lang);
        let differing: Vec<_> = lang
            .entries()
            .into_iter()
            .filter(|(key, text)| impacts::i18n::lookup(key) != Some(*text))
            .collect();
        set_language(Lang::En);
        assert!(differing.is_empty(), "{}: {differing:?}", lang.code());
    }
}
