//! Formulas as data: the formula panel of a calculator is written once, in
//! the notation below, in [`Calculator::formulas`](crate::model::Calculator).
//! From it the page renders the symbolic formula (MathML) and, on request,
//! the working: the same formula with the current values and units put in,
//! and the result. A native test (`core/tests/formulas.rs`) evaluates every
//! formula at the defaults and at every preset and compares it with the
//! computed results, so the formula shown is the formula computed.
//!
//! # The notation
//!
//! One entry per line; an entry is one line of the panel.
//!
//! ```text
//! (2.30) F_max = sqrt(2*E_kin*k) = v0*sqrt(m*k) when direction = horizontal
//! (4.20) x_b = v0//omega when direction = horizontal; omega = sqrt(k//m)
//! ()     [direction = vertical] "falling:" x_b = x_s + sqrt(x_s^2 + (v_contact//omega)^2)
//!        ; x_s[mm] = m*g//k; v_contact = sqrt(v0^2 + 2*g*h)
//! (4.54*) [case = spring-quadratic] "quadratic:" x'' + 1/2*R*x'*abs(x') + omega^2*x = 0 ! ode -> t_b
//! ```
//!
//! - **Number.** Every entry begins with the book's equation number in
//!   parentheses, as the panel shows it: `(2.30)`, `(4.37*–4.38*)`, and `()`
//!   for a formula the book does not print. A `*` marks a form corrected (or
//!   derived) here; the panel's key explains it.
//! - **Lines.** A line that does not begin with `(` continues the entry
//!   above (break long entries before a `;`, a condition or an operator); a
//!   line beginning with `#` is a comment.
//! - **Items** of an entry are separated by `;` (shown as a comma and a
//!   space). They are formulas and words: a word in double quotes
//!   (`"falling:"`, `"(smooth bodies: …)"`) is shown as text, translated
//!   through the language tables' `math.<text>` keys, and may stand beside a
//!   formula without a `;` (shown with a space only).
//! - **Formulas** are chains `a = b = c`: every side has the same value.
//!   Operators `+ - * / // ^`, parentheses, numbers (`2`, `0.5`, `1e-3`).
//!   `a/b` is shown as a fraction, `a//b` on the line (a/b); `*` is not
//!   shown between symbols (`m*g` shows m g). Parentheses are shown where the
//!   formula needs them, whatever the source writes.
//! - **Names** are the calculator's input and result ids (`v0`, `F_max`,
//!   `omega`): the panel shows their symbols from the description (`v₀`,
//!   F_max, ω), the working their values in the units the reader chose. A
//!   name that is both an input and a result (`e`, `W`) takes the result.
//!   Constants: `pi` (π), `g_n` (standard gravity, shown g₀) and `MPa`
//!   (10⁶ Pa, for a law written for σ in MPa: `K*(sigma//MPa)^m`).
//! - **Locals.** A formula whose first side is a name that is neither an id
//!   nor a constant defines a local of the entry (`x_s[mm] = m*g//k`), usable
//!   by the entry's other formulas before or after it. A local with a
//!   dimension states the unit its value is shown in, in brackets right
//!   after its name; a pure number needs none, nor a local of a dimension
//!   that no unit of the table has (`a = (k_1 + k_2)/m_1`, in s⁻²: shown in
//!   SI units). A local's name is shown with
//!   Greek letters for their names (`beta` → β, `omega_1` → ω₁) and `_`
//!   starting a subscript; a symbol in backquotes (`` `E_kin,v` ``) is shown
//!   as written, the way descriptions write symbols.
//! - **Functions:** `sqrt exp ln sin cos tan cot asin acos atan atan2 sinh cosh
//!   tanh abs min max`, `W0` (principal branch of Lambert W), `sum(x)` (the
//!   sum over a list input, shown ∑), `len(x)` (its number of items),
//!   `int(f, x, a, b)` (the integral of f over x from a to b, shown ∫).
//!   `exp(1)` is shown as e. A list input indexed from 1 (`k_list(2)`) is
//!   shown with the index as its subscript (k₂). Any other `f(x)` is the
//!   value of a curve (`x(t)`, `v(x)`), and `x'`, `x''` are derivatives
//!   (ẋ, ẍ): both only in formulas that say why they cannot be evaluated.
//! - **Conditions.** `when <condition>` after a formula: it applies only
//!   then (not shown); `if <condition>`: the same, shown before the formula
//!   (`e = 0:`); `[<condition>]` right after the number: the whole entry
//!   applies only then. A condition is tests joined by `and`: `case =
//!   spring|spring-friction` or `case != spring` (a choice input, or a word
//!   or true/false result; the words as the ids write them), `m2 = inf` (a
//!   massive input), or a comparison `e = 0`, `t <= t_b` (`= != < <= > >=`).
//!   Where a condition does not hold the formula shows no working.
//! - **Families.** `for $ = constant|falling|spring|square` after a formula
//!   makes one formula per word, with `$` in every name replaced by it
//!   (`CFE_$` → `CFE_constant`): shown once, with each `_$` left out (CFE),
//!   checked and worked out once per word.
//! - **Not evaluable.** A formula that the test cannot evaluate says why,
//!   after a `!`: `! plot` (a relation along the course, drawn in the
//!   plots), `! implicit` (an equation the calculator solves by the formulas
//!   beside it), `! ode` (integrated numerically), `! root` (solved by root
//!   finding), `! eigen` (an eigenvalue problem), `! linear` (linear
//!   equations in the exponents of the base units: dimensional analysis),
//!   `! parts` (what a quantity is made of, where the calculator takes the
//!   whole and not its parts: `W = W_tear + W_plast + W_f`), `! complex`
//!   (complex amplitudes of a harmonic response, from linear equations in
//!   complex numbers); then, after `->`, the results it gives
//!   (`! ode -> t_b`). Its working shows the values it
//!   takes and the results it gives, never a substitution. Only a formula
//!   with a name that has no value (a curve's variable, a derivative) may
//!   say so: anything else is evaluated.
//!
//! The test also checks every name, function and option, the dimensions of
//! every formula (both sides of `=` and `+` alike, the arguments of `exp`,
//! `sin` … pure numbers, a local's unit of its dimension), and that every
//! evaluable formula is evaluated in at least one state: a preset must reach
//! it, or it must say why it cannot be evaluated.
//!
//! The modules: [`parse`] reads the notation into the types below, [`eval`]
//! evaluates them with a calculator's values and results, [`check`] finds
//! what is wrong with a calculator's formulas (for the tests).

pub mod check;
pub mod eval;
pub mod parse;

use crate::units::{Quantity, Unit};

/// One line of the formula panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// The book's equation number as shown, without the parentheses (`4.35*`;
    /// empty for a formula the book does not print).
    pub number: &'static str,
    /// The condition under which the whole entry applies (`[…]`).
    pub when: Option<Condition>,
    pub items: Vec<Item>,
}

/// A formula or a word of an entry.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// Whether a `;` separates this item from the one before (shown as a
    /// comma), rather than a space.
    pub comma: bool,
    pub kind: ItemKind,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ItemKind {
    /// A word, as written between the quotes (its `math.<text>` key).
    Text(&'static str),
    Formula(Formula),
}

/// A chain of equal sides, with its conditions.
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    /// At least two sides.
    pub sides: Vec<Expr>,
    /// The unit of the local the formula defines (`x_s[mm] = …`).
    pub unit: Option<&'static str>,
    /// Where it applies.
    pub condition: Option<Condition>,
    /// Whether the condition is shown (`if`) or not (`when`).
    pub shown: bool,
    /// The words of a family (`for $ = a|b`), empty for a single formula.
    pub family: Vec<&'static str>,
    /// Why it cannot be evaluated, if it cannot.
    pub reason: Option<Reason>,
}

/// Why a formula cannot be evaluated, and what it gives.
#[derive(Debug, Clone, PartialEq)]
pub struct Reason {
    pub method: Method,
    /// The results it gives (`-> t_b`).
    pub gives: Vec<&'static str>,
}

/// How the calculator gets what a formula that cannot be evaluated says.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// `plot`: a relation along the course, drawn in the plots.
    Plot,
    /// `implicit`: an equation that the formulas beside it solve.
    Implicit,
    /// `ode`: integrated numerically.
    Ode,
    /// `root`: solved by root finding.
    Root,
    /// `eigen`: an eigenvalue problem.
    Eigen,
    /// `linear`: linear equations in the exponents of the base units
    /// (dimensional analysis, chapter 8).
    Linear,
    /// `parts`: what a quantity is made of, where the calculator takes the
    /// whole (from its inputs) and not its parts.
    Parts,
    /// `complex`: complex amplitudes of a harmonic response, from linear
    /// equations in complex numbers (the notation has no complex numbers).
    Complex,
}

impl Method {
    /// The word of the notation.
    pub const WORDS: [(&'static str, Method); 8] = [
        ("plot", Method::Plot),
        ("implicit", Method::Implicit),
        ("ode", Method::Ode),
        ("root", Method::Root),
        ("eigen", Method::Eigen),
        ("linear", Method::Linear),
        ("parts", Method::Parts),
        ("complex", Method::Complex),
    ];

    /// The text that says how the results are obtained.
    pub fn key(self) -> crate::message::Key {
        match self {
            Method::Plot => key::METHOD_PLOT,
            Method::Implicit => key::METHOD_IMPLICIT,
            Method::Ode => key::METHOD_ODE,
            Method::Root => key::METHOD_ROOT,
            Method::Eigen => key::METHOD_EIGEN,
            Method::Linear => key::METHOD_LINEAR,
            Method::Parts => key::METHOD_PARTS,
            Method::Complex => key::METHOD_COMPLEX,
        }
    }
}

/// Tests that must all hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition(pub Vec<Test>);

#[derive(Debug, Clone, PartialEq)]
pub enum Test {
    /// `name = a|b` (or `!=`): a choice, a word or true/false result, or
    /// `inf` for a massive input.
    Is {
        name: &'static str,
        words: Vec<&'static str>,
        negated: bool,
    },
    /// A comparison of two values.
    Compare { left: Expr, op: Cmp, right: Expr },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cmp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

impl Cmp {
    pub fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Cmp::Eq => a == b,
            Cmp::Ne => a != b,
            Cmp::Lt => a < b,
            Cmp::Le => a <= b,
            Cmp::Gt => a > b,
            Cmp::Ge => a >= b,
        }
    }
}

/// An expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    /// A number as written (`0.5`).
    Number(&'static str),
    /// A name: an id, a local, a constant, or a variable without a value
    /// (with primes for derivatives: `x''`).
    Name(&'static str),
    /// A symbol in backquotes, written as descriptions write symbols.
    Symbol(&'static str),
    Neg(Box<Expr>),
    Binary(Op, Box<Expr>, Box<Expr>),
    Call(Func, Vec<Expr>),
    /// `f(x)`: an item of a list input, or the value of a curve.
    Apply(&'static str, Vec<Expr>),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Add,
    Sub,
    Mul,
    /// `/`, shown as a fraction.
    Frac,
    /// `//`, shown on the line.
    Slash,
    Pow,
}

/// The functions of the notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    Sqrt,
    Exp,
    Ln,
    Sin,
    Cos,
    Tan,
    Cot,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sinh,
    Cosh,
    Tanh,
    Abs,
    Min,
    Max,
    W0,
    Sum,
    Len,
    Int,
}

impl Func {
    /// Every function, by its name in the notation.
    pub const ALL: [(&'static str, Func); 21] = [
        ("sqrt", Func::Sqrt),
        ("exp", Func::Exp),
        ("ln", Func::Ln),
        ("sin", Func::Sin),
        ("cos", Func::Cos),
        ("tan", Func::Tan),
        ("cot", Func::Cot),
        ("asin", Func::Asin),
        ("acos", Func::Acos),
        ("atan", Func::Atan),
        ("atan2", Func::Atan2),
        ("sinh", Func::Sinh),
        ("cosh", Func::Cosh),
        ("tanh", Func::Tanh),
        ("abs", Func::Abs),
        ("min", Func::Min),
        ("max", Func::Max),
        ("W0", Func::W0),
        ("sum", Func::Sum),
        ("len", Func::Len),
        ("int", Func::Int),
    ];

    pub fn named(name: &str) -> Option<Func> {
        Func::ALL.iter().find(|(n, _)| *n == name).map(|(_, f)| *f)
    }

    pub fn name(self) -> &'static str {
        Func::ALL
            .iter()
            .find(|(_, f)| *f == self)
            .map_or("", |(n, _)| n)
    }

    /// How many arguments it takes: (fewest, most).
    pub fn arity(self) -> (usize, usize) {
        match self {
            Func::Atan2 => (2, 2),
            Func::Min | Func::Max => (2, 8),
            Func::Int => (4, 4),
            _ => (1, 1),
        }
    }
}

/// The constants of the notation: name, value (SI), symbol as shown, quantity.
pub const CONSTANTS: [(&str, f64, &str, Quantity); 3] = [
    ("pi", std::f64::consts::PI, "π", Quantity::Dimensionless),
    // The unit of a stress in an empirical law written for σ in MPa (5.3).
    ("MPa", 1e6, "MPa", Quantity::Pressure),
    (
        "g_n",
        crate::units::STANDARD_GRAVITY,
        "g₀",
        Quantity::Acceleration,
    ),
];

/// The constant `name`: its value, symbol and quantity.
pub fn constant(name: &str) -> Option<(f64, &'static str, Quantity)> {
    CONSTANTS
        .iter()
        .find(|(n, _, _, _)| *n == name)
        .map(|(_, v, s, q)| (*v, *s, *q))
}

/// The unit a local's value is shown in (`x_s[mm]`): of the first quantity
/// that has a unit of exactly that symbol.
pub fn local_unit(symbol: &str) -> Option<(Quantity, Unit)> {
    Quantity::ALL.iter().find_map(|q| {
        q.units()
            .iter()
            .find(|u| u.symbol == symbol)
            .map(|u| (*q, *u))
    })
}

impl Expr {
    /// Calls `f` on this expression and every expression inside it.
    pub fn visit(&self, f: &mut impl FnMut(&Expr)) {
        f(self);
        match self {
            Expr::Number(_) | Expr::Name(_) | Expr::Symbol(_) => {}
            Expr::Neg(e) => e.visit(f),
            Expr::Binary(_, a, b) => {
                a.visit(f);
                b.visit(f);
            }
            Expr::Call(_, args) | Expr::Apply(_, args) => args.iter().for_each(|a| a.visit(f)),
        }
    }

    /// The name of a bare name or symbol.
    pub fn as_name(&self) -> Option<&'static str> {
        match self {
            Expr::Name(n) | Expr::Symbol(n) => Some(n),
            _ => None,
        }
    }
}

impl Entry {
    /// The entry's formulas, in order.
    pub fn formulas(&self) -> impl Iterator<Item = &Formula> {
        self.items.iter().filter_map(|item| match &item.kind {
            ItemKind::Formula(f) => Some(f),
            ItemKind::Text(_) => None,
        })
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        METHOD_COMPLEX = "formula.method.complex",
        METHOD_EIGEN = "formula.method.eigen",
        METHOD_IMPLICIT = "formula.method.implicit",
        METHOD_LINEAR = "formula.method.linear",
        METHOD_ODE = "formula.method.ode",
        METHOD_PARTS = "formula.method.parts",
        METHOD_PLOT = "formula.method.plot",
        METHOD_ROOT = "formula.method.root",
    }
}
