//! User-visible text: one table per language, looked up by key.
//!
//! The current language is chosen once per page load (from the URL or the
//! browser) and read by every lookup; switching language reloads the page,
//! which rebuilds every view in the new language. Turning the core's
//! messages and numbers into text is the presenter's work ([`crate::present`]).

use std::cell::Cell;
use std::sync::OnceLock;

use impacts_core::calculators::{described_count, described_position};
use impacts_core::units::DecimalMark;

/// A language of the interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Lang {
    #[default]
    En,
    Cs,
}

impl Lang {
    pub const ALL: [Lang; 2] = [Lang::En, Lang::Cs];

    /// The code used in `lang=` and `<html lang>`.
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::Cs => "cs",
        }
    }

    /// The language of a `lang=` code.
    pub fn from_code(code: &str) -> Option<Lang> {
        Lang::ALL
            .into_iter()
            .find(|l| l.code() == code.trim().to_ascii_lowercase())
    }

    /// The language for the browser's preferred languages (BCP 47 tags,
    /// most preferred first): Czech for the first Czech or Slovak tag before
    /// any English one, else English.
    pub fn from_preferences<S: AsRef<str>>(tags: &[S]) -> Lang {
        for tag in tags {
            let primary = tag
                .as_ref()
                .split(['-', '_'])
                .next()
                .unwrap_or("")
                .to_ascii_lowercase();
            match primary.as_str() {
                "cs" | "sk" => return Lang::Cs,
                "en" => return Lang::En,
                _ => {}
            }
        }
        Lang::En
    }

    /// How numbers are written in this language.
    pub fn decimal_mark(self) -> DecimalMark {
        match self {
            Lang::En => DecimalMark::Point,
            Lang::Cs => DecimalMark::Comma,
        }
    }

    /// This language's table as written: `key = value` lines, `#` comments.
    pub fn source(self) -> &'static str {
        match self {
            Lang::En => include_str!("en.txt"),
            Lang::Cs => include_str!("cs.txt"),
        }
    }

    /// This language's entries in file order.
    pub fn entries(self) -> Vec<(&'static str, &'static str)> {
        entries_of(self.source()).collect()
    }

    /// The lookup table, from the text the build script writes
    /// (`tools/build.rs`): three blocks split by U+001F, the sorted keys, the
    /// English texts and the Czech ones, a line each. The app ships that
    /// text, not the two files: plain text rather than a Rust array of string
    /// pairs, whose pointer table would cost more shipped size than parsing
    /// at start-up costs time. Each language's block starts with the names of
    /// the calculators' inputs, outputs, presets, options and plots, whose
    /// keys the calculators' descriptions imply
    /// (`impacts_core::calculators::described_keys`); the other texts follow
    /// in the order of the keys block, sorted, so a lookup is a binary search.
    /// In the browser the calculators' titles and summaries are not in it:
    /// they come from the page shell ([`shell_texts`]).
    fn table(self) -> &'static Table {
        static TEXTS: &str = include_str!(concat!(env!("OUT_DIR"), "/texts.txt"));
        static EN_TABLE: OnceLock<Table> = OnceLock::new();
        static CS_TABLE: OnceLock<Table> = OnceLock::new();
        let (cell, column) = match self {
            Lang::En => (&EN_TABLE, 1),
            Lang::Cs => (&CS_TABLE, 2),
        };
        cell.get_or_init(|| {
            let keys = TEXTS.split('\u{1f}').next().unwrap_or("");
            let mut texts = TEXTS.split('\u{1f}').nth(column).unwrap_or("").lines();
            let described = texts.by_ref().take(described_count()).collect();
            let keyed = keys
                .lines()
                .zip(texts)
                .filter(|(_, text)| !text.is_empty())
                .collect();
            Table { described, keyed }
        })
    }
}

/// A language's texts (see [`Lang::table`]).
struct Table {
    /// The names of the calculators' inputs, outputs, presets, options and
    /// plots, in the order of `described_keys` (empty where the table has
    /// none).
    described: Vec<&'static str>,
    /// The other texts by key, sorted.
    keyed: Vec<(&'static str, &'static str)>,
}

/// Natively the table holds every text: no shell carries any.
#[cfg(not(target_arch = "wasm32"))]
fn shell_texts(_: Lang) -> &'static [(&'static str, &'static str)] {
    &[]
}

/// The texts the page shell carries in `lang` (`globalThis.impactsShellTexts`,
/// written by tools/shell.mjs): the calculators' titles and summaries, which
/// the build leaves out of the table (tools/build.rs). Kept for the page's
/// life, as the table is; none where no shell ran (the plot worker).
#[cfg(target_arch = "wasm32")]
fn shell_texts(lang: Lang) -> &'static [(&'static str, &'static str)] {
    static EN: OnceLock<Vec<(&'static str, &'static str)>> = OnceLock::new();
    static CS: OnceLock<Vec<(&'static str, &'static str)>> = OnceLock::new();
    match lang {
        Lang::En => &EN,
        Lang::Cs => &CS,
    }
    .get_or_init(|| read_shell_texts(lang))
}

#[cfg(target_arch = "wasm32")]
fn read_shell_texts(lang: Lang) -> Vec<(&'static str, &'static str)> {
    use js_sys::{Array, Reflect};
    use wasm_bindgen::{JsCast, JsValue};
    let kept = |value: JsValue| -> Option<&'static str> {
        Some(Box::leak(value.as_string()?.into_boxed_str()))
    };
    let pairs = Reflect::get(&js_sys::global(), &"impactsShellTexts".into())
        .and_then(|texts| Reflect::get(&texts, &lang.code().into()))
        .ok()
        .and_then(|pairs| pairs.dyn_into::<Array>().ok());
    pairs
        .iter()
        .flat_map(Array::iter)
        .filter_map(|pair| {
            let pair = pair.dyn_into::<Array>().ok()?;
            Some((kept(pair.get(0))?, kept(pair.get(1))?))
        })
        .collect()
}

/// The `key = value` entries of a table's text; blank lines and `#` comments
/// are skipped (a line that is neither is reported by `malformed_lines`).
fn entries_of(text: &'static str) -> impl Iterator<Item = (&'static str, &'static str)> {
    text.lines()
        .filter(|line| !line.is_empty() && !line.starts_with('#'))
        .filter_map(|line| line.split_once(" = "))
}

/// The lines of a table's text that are not an entry, a comment or blank.
pub fn malformed_lines(lang: Lang) -> Vec<&'static str> {
    lang.source()
        .lines()
        .filter(|line| !line.is_empty() && !line.starts_with('#') && !line.contains(" = "))
        .collect()
}

thread_local! {
    static CURRENT: Cell<Lang> = const { Cell::new(Lang::En) };
}

/// Makes `lang` the language of every following lookup.
pub fn set_language(lang: Lang) {
    CURRENT.with(|c| c.set(lang));
}

/// The current language.
pub fn language() -> Lang {
    CURRENT.with(Cell::get)
}

/// `f` run with `lang` the current language (machine-readable text that
/// must read the same on every page).
pub fn in_language<T>(lang: Lang, f: impl FnOnce() -> T) -> T {
    let before = language();
    set_language(lang);
    let out = f();
    set_language(before);
    out
}

/// How typed numbers mark decimals in the current language.
pub fn decimal_mark() -> DecimalMark {
    language().decimal_mark()
}

/// The current language's text for `key`.
fn text_of(key: &str) -> Option<&'static str> {
    let lang = language();
    let table = lang.table();
    // The keyed texts first: most lookups are of keys the code declares.
    if let Ok(n) = table.keyed.binary_search_by(|(k, _)| (*k).cmp(key)) {
        return Some(table.keyed[n].1);
    }
    if let Some(at) = described_position(key) {
        return table
            .described
            .get(at)
            .copied()
            .filter(|text| !text.is_empty());
    }
    shell_texts(lang)
        .iter()
        .find(|(k, _)| *k == key)
        .map(|(_, text)| *text)
}

/// The placeholders (`{0}`, `{1}` …) that `text` uses, sorted.
pub fn placeholders(text: &str) -> Vec<String> {
    let mut found: Vec<String> = Vec::new();
    let mut rest = text;
    while let Some(start) = rest.find('{') {
        let after = &rest[start + 1..];
        match after.find('}') {
            Some(end)
                if !after[..end].is_empty() && after[..end].chars().all(|c| c.is_ascii_digit()) =>
            {
                found.push(after[..end].to_string());
                rest = &after[end + 1..];
            }
            _ => rest = after,
        }
    }
    found.sort();
    found.dedup();
    found
}

/// The text for `key`, if the table has it.
pub fn lookup(key: &str) -> Option<&'static str> {
    text_of(key)
}

/// The (upper, lower) case pair of a cased letter of the Latin alphabets the
/// interface's languages write (ASCII, Latin-1 and Latin Extended-A, which
/// hold every Czech and Slovak letter). The standard library's full Unicode
/// case tables would ship about 24 KB for letters these texts never hold.
pub fn latin_case_pair(c: char) -> Option<(char, char)> {
    let code = c as u32;
    let pair =
        |upper: u32, offset: u32| Some((char::from_u32(upper)?, char::from_u32(upper + offset)?));
    match code {
        0x41..=0x5A => pair(code, 0x20),
        0x61..=0x7A => pair(code - 0x20, 0x20),
        0xC0..=0xDE if code != 0xD7 => pair(code, 0x20),
        0xE0..=0xFE if code != 0xF7 => pair(code - 0x20, 0x20),
        0xFF | 0x178 => Some(('Ÿ', 'ÿ')),
        // Extended-A: upper case on the even code point, lower on the next…
        0x100..=0x12F | 0x132..=0x137 | 0x14A..=0x177 => pair(code & !1, 1),
        // …except in these two runs, where the upper case is odd.
        0x139..=0x148 | 0x179..=0x17E => pair(code - (1 - code % 2), 1),
        _ => None,
    }
}

/// `c` in upper case, for the letters of [`latin_case_pair`]; other
/// characters stay as they are.
pub fn latin_upper(c: char) -> char {
    latin_case_pair(c).map_or(c, |(upper, _)| upper)
}

/// `text` in lower case, for the letters of [`latin_case_pair`] (search).
pub fn latin_lowercase(text: &str) -> String {
    text.chars()
        .map(|c| latin_case_pair(c).map_or(c, |(_, lower)| lower))
        .collect()
}

/// Every key of the English table (for completeness tests).
pub fn keys() -> impl Iterator<Item = &'static str> {
    entries_of(Lang::En.source()).map(|(k, _)| k)
}
