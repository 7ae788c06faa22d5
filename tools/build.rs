//! Cargo build script: writes the language tables (`src/i18n/<lang>.txt`,
//! one per language) into one interleaved text, a line per key holding the
//! key and its English and Czech texts. Shipped that way the key is stored
//! once and gzip finds what the two texts share (formulas, numbers, markup)
//! within its window: about 9 KB less than two separate tables.

use std::collections::HashMap;
use std::{env, fs, path::Path};

/// The field separator of the interleaved text (never typed in a table).
const SEPARATOR: char = '\u{1f}';

fn entries(path: &str) -> Vec<(String, String)> {
    println!("cargo:rerun-if-changed={path}");
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|line| !line.is_empty() && !line.starts_with('#'))
        .filter_map(|line| line.split_once(" = "))
        .map(|(key, value)| (key.to_string(), value.to_string()))
        .collect()
}

fn main() {
    let english = entries("src/i18n/en.txt");
    let czech: HashMap<String, String> = entries("src/i18n/cs.txt").into_iter().collect();
    let mut lines = Vec::new();
    for (key, text) in &english {
        let translated = czech.get(key).map_or("", String::as_str);
        for field in [key.as_str(), text, translated] {
            assert!(!field.contains(SEPARATOR), "{key}: the text holds U+001F");
        }
        lines.push(format!("{key}{SEPARATOR}{text}{SEPARATOR}{translated}\n"));
    }
    // Keys only in the Czech table are kept too (the completeness test names them).
    for (key, translated) in &czech {
        if !english.iter().any(|(k, _)| k == key) {
            lines.push(format!("{key}{SEPARATOR}{SEPARATOR}{translated}\n"));
        }
    }
    // Sorted by key (the separator sorts before every printable character, so
    // a key sorts before its extensions): the app looks keys up by binary search.
    lines.sort();
    let interleaved = lines.concat();
    let out = Path::new(&env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("texts.txt");
    fs::write(out, interleaved).expect("OUT_DIR is writable");
}
