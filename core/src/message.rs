//! Text as data: a key of the language tables and the typed values that
//! fill its placeholders `{0}`, `{1}` …. Everything the core says to a
//! reader (errors, notes, notices, plot labels) is one of these, so the core
//! needs no language table; the web crate's presenter writes it out in the
//! page's language and number format.

use std::borrow::Cow;
use std::fmt;

/// A key of the language tables. Only [`keys!`](crate::keys) makes one: it
/// declares a module's keys as constants and lists them in the module's
/// `KEYS`, which [`all_keys`] (and, for a calculator, its description)
/// walks, so that a test can check every key in every table. A module whose
/// `KEYS` nobody walks is dead code, which the style gate refuses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Key(&'static str);

impl Key {
    /// For [`keys!`](crate::keys) only.
    #[doc(hidden)]
    pub const fn declared(key: &'static str) -> Key {
        Key(key)
    }

    /// The key as the tables write it (`error.param.negative`).
    pub const fn as_str(self) -> &'static str {
        self.0
    }
}

impl PartialEq<&str> for Key {
    fn eq(&self, other: &&str) -> bool {
        self.0 == *other
    }
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0)
    }
}

/// Declares keys of the language tables (`NAME = "table.key"`, …): a
/// constant for each, and `KEYS`, the list of them all.
#[macro_export]
macro_rules! keys {
    ($($name:ident = $key:literal),+ $(,)?) => {
        $(pub(crate) const $name: $crate::message::Key = $crate::message::Key::declared($key);)+
        /// Every key declared here, for the walk over all keys.
        pub(crate) const KEYS: &[$crate::message::Key] = &[$($name),+];
    };
}

/// A text of the language tables with its arguments.
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub key: Key,
    pub args: Vec<MessageArg>,
}

/// A value that fills a placeholder of a [`Message`].
#[derive(Debug, Clone, PartialEq)]
pub enum MessageArg {
    /// A measured or computed value, written with four significant digits
    /// in the language's number format, trailing zeros dropped (`0.5`).
    Number(f64),
    /// A value in a unit, written as a result is: four significant digits,
    /// then the unit as shown (`62.11 kN`; a pure number has none, `0.2000`).
    /// `value` is in that unit already (see `units::measure`).
    Measure { value: f64, unit: &'static str },
    /// A count or a position in a list, written as a whole number.
    Count(usize),
    /// An input id or a symbol (`m1`, `k_list`), written as it is.
    Name(&'static str),
    /// Text written as it is: what someone typed, a variable's name.
    Text(String),
    /// A text of the tables in its own right, written as the table has it
    /// (a quantity's name inside "… is not a unit of length").
    Message(Box<Message>),
    /// A message written as a sentence of its own (the reason inside
    /// "Value 2: Must be greater than zero.").
    Sentence(Box<Message>),
    /// Items written one after another, separated by commas.
    List(Vec<MessageArg>),
}

impl Message {
    pub fn new(key: Key, args: Vec<MessageArg>) -> Message {
        Message { key, args }
    }

    /// The text of `key` alone, without arguments.
    pub fn key(key: Key) -> Message {
        Message::new(key, Vec::new())
    }
}

impl MessageArg {
    /// A pure number for a note, to four significant digits as results are (`0.2000`).
    pub fn ratio(value: f64) -> MessageArg {
        MessageArg::Measure { value, unit: "" }
    }

    /// `message` as a sentence of its own.
    pub fn sentence(message: Message) -> MessageArg {
        MessageArg::Sentence(Box::new(message))
    }
}

impl From<f64> for MessageArg {
    fn from(value: f64) -> Self {
        MessageArg::Number(value)
    }
}

impl From<usize> for MessageArg {
    fn from(count: usize) -> Self {
        MessageArg::Count(count)
    }
}

impl From<&'static str> for MessageArg {
    fn from(name: &'static str) -> Self {
        MessageArg::Name(name)
    }
}

impl From<String> for MessageArg {
    fn from(text: String) -> Self {
        MessageArg::Text(text)
    }
}

impl From<Message> for MessageArg {
    fn from(message: Message) -> Self {
        MessageArg::Message(Box::new(message))
    }
}

/// `message!("error.param.negative", name, value)`: the message of that key
/// with those arguments (anything that converts into a [`MessageArg`]).
#[macro_export]
#[doc(hidden)]
macro_rules! __message {
    ($key:expr $(, $arg:expr)* $(,)?) => {
        $crate::message::Message::new($key, vec![$($crate::message::MessageArg::from($arg)),*])
    };
}
pub use crate::__message as message;

/// Language-neutral, for logs and test failures: `error.param.negative(m, -5)`.
impl fmt::Display for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}(", self.key)?;
        write_list(f, &self.args)?;
        write!(f, ")")
    }
}

impl fmt::Display for MessageArg {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MessageArg::Number(value) => write!(f, "{value}"),
            MessageArg::Measure { value, unit } => write!(f, "{value} {unit}"),
            MessageArg::Count(count) => write!(f, "{count}"),
            MessageArg::Name(name) => write!(f, "{name}"),
            MessageArg::Text(text) => write!(f, "{text:?}"),
            MessageArg::Message(message) => write!(f, "{message}"),
            MessageArg::Sentence(message) => write!(f, "{message}"),
            MessageArg::List(items) => {
                write!(f, "[")?;
                write_list(f, items)?;
                write!(f, "]")
            }
        }
    }
}

fn write_list(f: &mut fmt::Formatter<'_>, args: &[MessageArg]) -> fmt::Result {
    for (n, arg) in args.iter().enumerate() {
        if n > 0 {
            write!(f, ", ")?;
        }
        write!(f, "{arg}")?;
    }
    Ok(())
}

/// Implements `Display` for error types with a `message()` method as the
/// language-neutral form of that message; the UI shows the translated one.
macro_rules! display_as_message {
    ($($error:ty),+ $(,)?) => {
        $(impl ::std::fmt::Display for $error {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                ::std::fmt::Display::fmt(&self.message(), f)
            }
        })+
    };
}
pub(crate) use display_as_message;

/// What a label reads (a curve in a legend, a marked point): a text of the
/// tables, or a symbol written as it is (`x(t)`, `F_collapse`).
#[derive(Debug, Clone, PartialEq)]
pub enum Label {
    Text(Message),
    Symbol(Cow<'static, str>),
}

impl Label {
    /// The text of `key`.
    pub fn key(key: Key) -> Label {
        Label::Text(Message::key(key))
    }

    /// No label.
    pub fn is_empty(&self) -> bool {
        matches!(self, Label::Symbol(s) if s.is_empty())
    }
}

impl Default for Label {
    fn default() -> Self {
        Label::Symbol(Cow::Borrowed(""))
    }
}

/// A symbol, written as it is.
impl From<&'static str> for Label {
    fn from(symbol: &'static str) -> Self {
        Label::Symbol(Cow::Borrowed(symbol))
    }
}

/// A symbol built at run time (`δ = 0.1` is a message, not this).
impl From<String> for Label {
    fn from(symbol: String) -> Self {
        Label::Symbol(Cow::Owned(symbol))
    }
}

impl From<Key> for Label {
    fn from(key: Key) -> Self {
        Label::key(key)
    }
}

impl From<Message> for Label {
    fn from(message: Message) -> Self {
        Label::Text(message)
    }
}
