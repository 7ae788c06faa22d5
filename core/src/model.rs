//! The declarative description of a calculator and the data that flows
//! through it. No web types: calculators are plain data plus a pure
//! `compute` function, and the UI renders any of them the same way.
//!
//! User-visible text is not stored here; it is looked up in the language
//! tables under keys derived from the ids (see [`crate::i18n`]):
//! `<calc>.title`, `<calc>.summary`, `<calc>.in.<input>`, `<calc>.out.<output>`,
//! `<calc>.opt.<input>.<option>`, `<calc>.preset.<preset>`, `<calc>.plot.<plot>`,
//! `<calc>.about`.

use crate::message::{message, Key, Message, MessageArg};
use crate::physics::Fault;
use crate::plot::Plot;
use crate::units::{Quantity, Unit};

/// One calculator of the product.
pub struct Calculator {
    /// Public id, used in the URL (`?c=<id>`).
    pub id: &'static str,
    /// Book chapter (2–8) that groups it in the index.
    pub chapter: u8,
    /// Book section(s), e.g. `"2.5–2.6"`.
    pub section: &'static str,
    /// The formula panel in the notation of [`crate::formula`]: shown, worked
    /// out with the current values and checked against `compute` by the tests.
    pub formulas: &'static str,
    pub inputs: &'static [Input],
    pub outputs: &'static [Output],
    /// Ids of the plots `compute` draws, in display order.
    pub plots: &'static [&'static str],
    pub presets: &'static [Preset],
    /// Maps valid inputs to results, plots and notes.
    pub compute: fn(&Values) -> Result<Computed, CalcError>,
}

/// A bound of a numeric input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    None,
    /// The value may equal the bound.
    Inclusive(f64),
    /// The value must differ from the bound.
    Exclusive(f64),
}

/// What kind of value an input takes.
pub enum InputKind {
    /// A number of some quantity, typed with or without a unit.
    Number {
        quantity: Quantity,
        /// Default text, a bare number in `unit`.
        default: &'static str,
        /// Default display unit symbol.
        unit: &'static str,
        min: Bound,
        max: Bound,
        /// May be set to an infinite ("massive") value by a toggle.
        massive: bool,
    },
    /// One of a fixed set of option ids.
    Choice {
        options: &'static [&'static str],
        default: &'static str,
    },
    /// Comma-separated numbers of one quantity, each > `min`.
    List {
        quantity: Quantity,
        default: &'static str,
        unit: &'static str,
        min: Bound,
    },
    /// Free text passed to `compute` as typed (trimmed), e.g. a formula or a
    /// list of `name:unit` entries.
    Text {
        default: &'static str,
        /// Edited as rows of these columns (entries separated by `,`,
        /// cells by `:`); the columns' labels are `<calc>.col.<input>.<column>`.
        /// Empty: one text box.
        rows: &'static [&'static str],
        /// May be left empty.
        optional: bool,
        /// Holds numbers typed in the page's number format: with a decimal
        /// comma, entries are separated by `;`. `compute` and the link get
        /// the text with a decimal point and `,` between entries.
        numbers: bool,
    },
}

/// An input is needed only while another (choice) input has one of some values.
pub struct Condition {
    pub input: &'static str,
    pub any_of: &'static [&'static str],
}

/// One input field.
pub struct Input {
    /// Public id, used in the URL and as `data-in`.
    pub id: &'static str,
    /// Symbol as shown (plain Unicode, e.g. `"m₁"`; `_` starts a subscript).
    pub symbol: &'static str,
    pub kind: InputKind,
    /// Shown and needed only when this holds.
    pub when: Option<Condition>,
}

/// How a result is displayed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OutputKind {
    /// A number of a quantity, shown in `unit` (default display unit symbol).
    Number {
        quantity: Quantity,
        unit: &'static str,
    },
    /// A list of numbers of one quantity.
    List {
        quantity: Quantity,
        unit: &'static str,
    },
    /// A word (an option-like id such as `under`) or true/false.
    Text,
    /// A whole number without a unit (a count), shown without decimals.
    Count,
}

/// One result row.
pub struct Output {
    /// Public id, used as `data-out`.
    pub id: &'static str,
    /// Symbol as shown; `_` starts a subscript (`F_max`).
    pub symbol: &'static str,
    pub kind: OutputKind,
}

impl Output {
    /// The symbol of the unit the result is shown in by default (empty for
    /// words and counts).
    pub fn default_unit(&self) -> &'static str {
        match self.kind {
            OutputKind::Number { unit, .. } | OutputKind::List { unit, .. } => unit,
            OutputKind::Text | OutputKind::Count => "",
        }
    }

    pub const fn number(
        id: &'static str,
        symbol: &'static str,
        quantity: Quantity,
        unit: &'static str,
    ) -> Self {
        Output {
            id,
            symbol,
            kind: OutputKind::Number { quantity, unit },
        }
    }

    /// A list-valued result (`data-si` holds the values comma-separated).
    pub const fn list(
        id: &'static str,
        symbol: &'static str,
        quantity: Quantity,
        unit: &'static str,
    ) -> Self {
        Output {
            id,
            symbol,
            kind: OutputKind::List { quantity, unit },
        }
    }

    pub const fn text(id: &'static str, symbol: &'static str) -> Self {
        Output {
            id,
            symbol,
            kind: OutputKind::Text,
        }
    }

    /// A count (`data-si` holds the number).
    pub const fn count(id: &'static str, symbol: &'static str) -> Self {
        Output {
            id,
            symbol,
            kind: OutputKind::Count,
        }
    }
}

/// A set of input values, e.g. one of the book's worked examples.
pub struct Preset {
    pub id: &'static str,
    /// `input=text` pairs joined by `&`, the text as typed (a number with an
    /// optional unit, an option id, a list or a formula; the first `=` ends
    /// the id). One string rather than a slice of string pairs, whose
    /// pointers would ship about 0.5 KB more.
    pub values: &'static str,
}

impl Preset {
    /// The (input id, text) pairs.
    pub fn pairs(&self) -> Vec<(&'static str, &'static str)> {
        self.values
            .split('&')
            .filter_map(|pair| pair.split_once('='))
            .collect()
    }
}

/// A validated input value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// SI value.
    Number(f64),
    /// The "massive (∞)" toggle.
    Massive,
    Choice(&'static str),
    /// SI values.
    List(Vec<f64>),
    /// Text as typed, trimmed.
    Text(String),
}

/// The validated inputs a compute function reads: a handful per calculator,
/// so a list searched in order (no hash table to ship); and whether the
/// caller wants the plots.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Values {
    values: Vec<(&'static str, Value)>,
    /// Only the results are wanted (a sweep, a search): `compute` skips
    /// building its plots. Off by default: the page wants everything.
    results_only: bool,
}

impl Values {
    /// Sets input `id` to `value`, replacing an earlier value.
    pub fn insert(&mut self, id: &'static str, value: Value) {
        match self.values.iter_mut().find(|(k, _)| *k == id) {
            Some((_, v)) => *v = value,
            None => self.values.push((id, value)),
        }
    }

    /// These values for a caller that reads only the results (and the
    /// notes): `compute` then leaves [`Computed::plots`] empty, and its
    /// results and notes are those it gives with the plots.
    pub fn results_only(mut self) -> Self {
        self.results_only = true;
        self
    }

    /// Does the caller want the plots? Every `compute` asks before it
    /// builds them.
    pub fn wants_plots(&self) -> bool {
        !self.results_only
    }

    /// The same inputs without input `id` (what a search over `id` depends on).
    pub fn without(&self, id: &str) -> Values {
        Values {
            values: self
                .values
                .iter()
                .filter(|(k, _)| *k != id)
                .cloned()
                .collect(),
            results_only: self.results_only,
        }
    }

    /// The value of input `id`, if it is active.
    pub fn get_value(&self, id: &str) -> Option<&Value> {
        self.values.iter().find(|(k, _)| *k == id).map(|(_, v)| v)
    }

    fn get(&self, id: &'static str) -> Result<&Value, CalcError> {
        self.values
            .iter()
            .find(|(k, _)| *k == id)
            .map(|(_, v)| v)
            .ok_or_else(|| CalcError::missing(id))
    }

    /// A finite number (SI).
    pub fn num(&self, id: &'static str) -> Result<f64, CalcError> {
        match self.get(id)? {
            Value::Number(v) => Ok(*v),
            _ => Err(CalcError::missing(id)),
        }
    }

    /// A number that may be "massive": `None` means infinite.
    pub fn num_or_massive(&self, id: &'static str) -> Result<Option<f64>, CalcError> {
        match self.get(id)? {
            Value::Number(v) => Ok(Some(*v)),
            Value::Massive => Ok(None),
            _ => Err(CalcError::missing(id)),
        }
    }

    /// The option id of a choice input.
    pub fn choice(&self, id: &'static str) -> Result<&'static str, CalcError> {
        match self.get(id)? {
            Value::Choice(c) => Ok(c),
            _ => Err(CalcError::missing(id)),
        }
    }

    /// The trimmed text of a text input.
    pub fn text(&self, id: &'static str) -> Result<&str, CalcError> {
        match self.get(id)? {
            Value::Text(t) => Ok(t),
            _ => Err(CalcError::missing(id)),
        }
    }

    /// A list of numbers (SI).
    pub fn list(&self, id: &'static str) -> Result<&[f64], CalcError> {
        match self.get(id)? {
            Value::List(v) => Ok(v),
            _ => Err(CalcError::missing(id)),
        }
    }
}

/// A result value.
#[derive(Debug, Clone, PartialEq)]
pub enum OutValue {
    Number(f64),
    List(Vec<f64>),
    /// An id-like word; displayed through `<calc>.val.<word>` if present.
    Word(&'static str),
    Bool(bool),
    /// Computed text, shown as is (`data-value` holds it).
    Text(String),
    /// A small table; the first row is the header, the first cell of each
    /// row its label. Cells are message arguments, so that numbers are
    /// written in the page's number format.
    Table(Vec<Vec<MessageArg>>),
    /// The result applies but has no finite value (e.g. an unbounded peak):
    /// its row shows "—" and carries no `data-si`.
    Absent,
}

/// Everything a calculator produces for one set of inputs.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Computed {
    /// Results that apply to these inputs; rows for other outputs are hidden.
    pub values: Vec<(&'static str, OutValue)>,
    pub plots: Vec<Plot>,
    /// Notes computed with the results, e.g. where the book prints another value.
    pub notes: Vec<Message>,
}

impl Computed {
    pub fn num(&mut self, id: &'static str, value: f64) -> &mut Self {
        self.values.push((id, OutValue::Number(value)));
        self
    }

    /// A result that applies here but has no value (shown as "—").
    pub fn absent(&mut self, id: &'static str) -> &mut Self {
        self.values.push((id, OutValue::Absent));
        self
    }

    pub fn word(&mut self, id: &'static str, value: &'static str) -> &mut Self {
        self.values.push((id, OutValue::Word(value)));
        self
    }

    pub fn flag(&mut self, id: &'static str, value: bool) -> &mut Self {
        self.values.push((id, OutValue::Bool(value)));
        self
    }

    pub fn text(&mut self, id: &'static str, value: String) -> &mut Self {
        self.values.push((id, OutValue::Text(value)));
        self
    }

    pub fn note(&mut self, key: Key, args: Vec<MessageArg>) -> &mut Self {
        self.notes.push(Message::new(key, args));
        self
    }

    pub fn value(&self, id: &str) -> Option<&OutValue> {
        self.values.iter().find(|(k, _)| *k == id).map(|(_, v)| v)
    }
}

/// Why a calculator could not compute: a message, and the input it is about.
/// Boxed, so that a `Result` of a value and this error stays two words: every
/// `?` in the compute functions copies it, and the bundle is smaller for it.
#[derive(Debug, Clone, PartialEq)]
pub struct CalcError(Box<Cause>);

/// The contents of a [`CalcError`].
#[derive(Debug, Clone, PartialEq)]
pub struct Cause {
    pub input: Option<&'static str>,
    pub message: Message,
}

impl std::ops::Deref for CalcError {
    type Target = Cause;
    fn deref(&self) -> &Cause {
        &self.0
    }
}

impl CalcError {
    pub fn new(input: Option<&'static str>, message: Message) -> Self {
        CalcError(Box::new(Cause { input, message }))
    }

    fn missing(id: &'static str) -> Self {
        CalcError::new(Some(id), message!(key::ERROR_MISSING, id))
    }
}

impl<E: Fault> From<E> for CalcError {
    fn from(error: E) -> Self {
        CalcError::of_fault(&error)
    }
}

impl CalcError {
    /// The one body of every `From`, compiled once rather than per error type.
    fn of_fault(error: &dyn Fault) -> Self {
        CalcError::new(error.input(), error.message())
    }
}

impl Input {
    /// A numeric input with no bounds; chain the bound methods below.
    pub const fn number(
        id: &'static str,
        symbol: &'static str,
        quantity: Quantity,
        default: &'static str,
        unit: &'static str,
    ) -> Self {
        Input {
            id,
            symbol,
            kind: InputKind::Number {
                quantity,
                default,
                unit,
                min: Bound::None,
                max: Bound::None,
                massive: false,
            },
            when: None,
        }
    }

    /// A choice among option ids; the options' labels are `<calc>.opt.<id>.<option>`.
    pub const fn choice(
        id: &'static str,
        options: &'static [&'static str],
        default: &'static str,
    ) -> Self {
        Input {
            id,
            symbol: "",
            kind: InputKind::Choice { options, default },
            when: None,
        }
    }

    /// A comma-separated list of values each at least zero.
    pub const fn non_negative_list(
        id: &'static str,
        symbol: &'static str,
        quantity: Quantity,
        default: &'static str,
        unit: &'static str,
    ) -> Self {
        Input::positive_list(id, symbol, quantity, default, unit).non_negative()
    }

    /// A comma-separated list of values each greater than zero.
    pub const fn positive_list(
        id: &'static str,
        symbol: &'static str,
        quantity: Quantity,
        default: &'static str,
        unit: &'static str,
    ) -> Self {
        Input {
            id,
            symbol,
            kind: InputKind::List {
                quantity,
                default,
                unit,
                min: Bound::Exclusive(0.0),
            },
            when: None,
        }
    }

    /// A free-text input (one text box); chain [`Input::as_rows`] or
    /// [`Input::optional`].
    pub const fn text(id: &'static str, symbol: &'static str, default: &'static str) -> Self {
        Input {
            id,
            symbol,
            kind: InputKind::Text {
                default,
                rows: &[],
                optional: false,
                numbers: false,
            },
            when: None,
        }
    }

    /// A text input edited as rows of `columns`.
    pub const fn as_rows(self, columns: &'static [&'static str]) -> Self {
        match self.kind {
            InputKind::Text {
                default,
                optional,
                numbers,
                ..
            } => Input {
                kind: InputKind::Text {
                    default,
                    rows: columns,
                    optional,
                    numbers,
                },
                ..self
            },
            kind => Input { kind, ..self },
        }
    }

    /// A text input that may be left empty.
    pub const fn optional(self) -> Self {
        match self.kind {
            InputKind::Text {
                default,
                rows,
                numbers,
                ..
            } => Input {
                kind: InputKind::Text {
                    default,
                    rows,
                    optional: true,
                    numbers,
                },
                ..self
            },
            kind => Input { kind, ..self },
        }
    }

    /// A text input of numbers in the page's number format (see
    /// [`InputKind::Text`]).
    pub const fn with_numbers(self) -> Self {
        match self.kind {
            InputKind::Text {
                default,
                rows,
                optional,
                ..
            } => Input {
                kind: InputKind::Text {
                    default,
                    rows,
                    optional,
                    numbers: true,
                },
                ..self
            },
            kind => Input { kind, ..self },
        }
    }

    /// Sets the bounds of a numeric input.
    pub const fn bounds(self, min: Bound, max: Bound) -> Self {
        match self.kind {
            InputKind::Number {
                quantity,
                default,
                unit,
                massive,
                ..
            } => Input {
                kind: InputKind::Number {
                    quantity,
                    default,
                    unit,
                    min,
                    max,
                    massive,
                },
                ..self
            },
            // A list has a lower bound only.
            InputKind::List {
                quantity,
                default,
                unit,
                ..
            } => Input {
                kind: InputKind::List {
                    quantity,
                    default,
                    unit,
                    min,
                },
                ..self
            },
            kind => Input { kind, ..self },
        }
    }

    /// Must be greater than zero.
    pub const fn positive(self) -> Self {
        self.bounds(Bound::Exclusive(0.0), Bound::None)
    }

    /// Must not be negative.
    pub const fn non_negative(self) -> Self {
        self.bounds(Bound::Inclusive(0.0), Bound::None)
    }

    /// Offers the "massive (∞)" toggle.
    pub const fn or_massive(self) -> Self {
        match self.kind {
            InputKind::Number {
                quantity,
                default,
                unit,
                min,
                max,
                ..
            } => Input {
                kind: InputKind::Number {
                    quantity,
                    default,
                    unit,
                    min,
                    max,
                    massive: true,
                },
                ..self
            },
            kind => Input { kind, ..self },
        }
    }

    /// Needed only while choice `input` has one of the values `any_of`.
    pub const fn when(self, input: &'static str, any_of: &'static [&'static str]) -> Self {
        Input {
            when: Some(Condition { input, any_of }),
            ..self
        }
    }

    /// The default display unit of a numeric or list input.
    pub fn default_unit(&self) -> Option<Unit> {
        match &self.kind {
            InputKind::Number { quantity, unit, .. } | InputKind::List { quantity, unit, .. } => {
                quantity.find_unit(unit).or(Some(quantity.si_unit()))
            }
            InputKind::Choice { .. } | InputKind::Text { .. } => None,
        }
    }

    pub fn quantity(&self) -> Option<Quantity> {
        match &self.kind {
            InputKind::Number { quantity, .. } | InputKind::List { quantity, .. } => {
                Some(*quantity)
            }
            InputKind::Choice { .. } | InputKind::Text { .. } => None,
        }
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        ERROR_MISSING = "error.missing",
    }
}
