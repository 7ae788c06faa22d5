//! Cargo build script: writes the language tables (`src/i18n/<lang>.txt`,
//! one per language) into one text of three blocks, split by U+001F: the keys,
//! sorted, a line each, then the English texts and the Czech ones, a line
//! each (empty where a table has no text for a key). Each language's texts
//! run on together, which LZMA (the release build's packing) packs 1.6 KB
//! smaller than a line per key holding both texts.
//!
//! The names of the calculators' inputs, outputs, presets, options and plots
//! come first in each language's block, in the order of
//! `impacts_core::calculators::described_keys`, and their keys are not
//! written: the app knows them from the calculators' descriptions (3.4 KB
//! less shipped). The keys block holds the other keys, whose texts follow.
//!
//! For the browser (wasm32) the calculators' titles and summaries are left
//! out: the page shell carries them already, and the app reads them from it
//! (tools/shell.mjs, src/i18n/mod.rs); 2.5 KB less shipped.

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
    let english: HashMap<String, String> = entries("src/i18n/en.txt").into_iter().collect();
    let czech: HashMap<String, String> = entries("src/i18n/cs.txt").into_iter().collect();
    // Keys only in the Czech table are kept too (the completeness test names them).
    let in_shell: Vec<String> = if env::var("CARGO_CFG_TARGET_ARCH").as_deref() == Ok("wasm32") {
        impacts_core::calculators::ALL
            .iter()
            .flat_map(|calc| [format!("{}.title", calc.id), format!("{}.summary", calc.id)])
            .collect()
    } else {
        Vec::new()
    };
    let described: Vec<String> = impacts_core::calculators::described_keys().collect();
    let mut keys: Vec<&String> = english
        .keys()
        .chain(czech.keys())
        .filter(|key| !in_shell.contains(key) && !described.contains(key))
        .collect();
    keys.sort();
    keys.dedup();
    let column = |table: &HashMap<String, String>| {
        described
            .iter()
            .chain(keys.iter().copied())
            .map(|key| {
                let text = table.get(key).map_or("", String::as_str);
                assert!(!text.contains(SEPARATOR), "{key}: the text holds U+001F");
                text
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let keys_block = keys
        .iter()
        .map(|key| key.as_str())
        .collect::<Vec<_>>()
        .join("\n");
    let texts = [keys_block, column(&english), column(&czech)].join(&SEPARATOR.to_string());
    let out = Path::new(&env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("texts.txt");
    fs::write(out, texts).expect("OUT_DIR is writable");
}
