//! User-visible text: one table per language, looked up by key.
//!
//! Only English exists yet; a language is a table of the same keys.
//! A key that is missing falls back to itself, so symbols such as `F(x)`
//! can be used directly as plot legends.

mod en;

use std::collections::HashMap;
use std::sync::OnceLock;

fn table() -> &'static HashMap<&'static str, &'static str> {
    static TABLE: OnceLock<HashMap<&'static str, &'static str>> = OnceLock::new();
    TABLE.get_or_init(|| en::EN.iter().copied().collect())
}

/// The text for `key`, or the key itself where the table has none.
pub fn t(key: &str) -> String {
    table()
        .get(key)
        .map_or_else(|| key.to_string(), |s| s.to_string())
}

/// The text for `key`, if the table has it.
pub fn lookup(key: &str) -> Option<&'static str> {
    table().get(key).copied()
}

/// The text for `key` with `{0}`, `{1}` … replaced by `args`.
pub fn t_fmt(key: &str, args: &[&str]) -> String {
    let mut text = t(key);
    for (n, arg) in args.iter().enumerate() {
        text = text.replace(&format!("{{{n}}}"), arg);
    }
    text
}

/// Every key of the English table (for completeness tests).
pub fn keys() -> impl Iterator<Item = &'static str> {
    en::EN.iter().map(|(k, _)| *k)
}
