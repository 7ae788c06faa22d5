//! Messages as data: a key of the language tables and the values that fill
//! its placeholders `{0}`, `{1}` …. Physics and units report what went wrong
//! this way, so they need no language table; the UI writes a message out in
//! the current language with [`crate::i18n::render`].

use std::fmt;

/// A text of the language tables with its arguments.
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub key: &'static str,
    pub args: Vec<MessageArg>,
}

/// A value that fills a placeholder of a [`Message`].
#[derive(Debug, Clone, PartialEq)]
pub enum MessageArg {
    /// A measured or computed value, written with four significant digits
    /// in the language's number format.
    Number(f64),
    /// A count or a position in a list, written as a whole number.
    Count(usize),
    /// An input id or a symbol (`m1`, `k_list`), written as it is.
    Name(&'static str),
    /// Text written as it is: what someone typed, a variable's name.
    Text(String),
    /// A text of the tables in its own right (a quantity's name, the reason
    /// inside "Value 2: …").
    Message(Box<Message>),
    /// Items written one after another, separated by commas.
    List(Vec<MessageArg>),
}

impl Message {
    pub fn new(key: &'static str, args: Vec<MessageArg>) -> Message {
        Message { key, args }
    }

    /// The text of `key` alone, without arguments.
    pub fn key(key: &'static str) -> Message {
        Message::new(key, Vec::new())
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
macro_rules! message {
    ($key:expr $(, $arg:expr)* $(,)?) => {
        $crate::message::Message::new($key, vec![$($crate::message::MessageArg::from($arg)),*])
    };
}
pub(crate) use message;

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
            MessageArg::Count(count) => write!(f, "{count}"),
            MessageArg::Name(name) => write!(f, "{name}"),
            MessageArg::Text(text) => write!(f, "{text:?}"),
            MessageArg::Message(message) => write!(f, "{message}"),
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
