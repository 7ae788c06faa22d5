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
pub fn t_fmt<S: AsRef<str>>(key: &str, args: &[S]) -> String {
    let mut text = t(key);
    for (n, arg) in args.iter().enumerate() {
        text = text.replace(&format!("{{{n}}}"), arg.as_ref());
    }
    text
}

/// A value as it appears inside a message.
pub trait Arg {
    fn arg(&self) -> String;
}

/// Numbers in messages: four significant digits, no float noise
/// (0.09645061728395061 → 0.09645, 2 → 2).
impl Arg for f64 {
    fn arg(&self) -> String {
        crate::units::format_plain(crate::units::round_sig(*self, 4))
    }
}

impl Arg for usize {
    fn arg(&self) -> String {
        self.to_string()
    }
}

impl Arg for &str {
    fn arg(&self) -> String {
        self.to_string()
    }
}

impl Arg for String {
    fn arg(&self) -> String {
        self.clone()
    }
}

impl Arg for crate::numerics::ode::OdeError {
    fn arg(&self) -> String {
        self.to_string()
    }
}

/// A message argument (used by the error types' messages).
pub fn arg<T: Arg + ?Sized>(value: &T) -> String {
    value.arg()
}

/// Every key of the English table (for completeness tests).
pub fn keys() -> impl Iterator<Item = &'static str> {
    en::EN.iter().map(|(k, _)| *k)
}
