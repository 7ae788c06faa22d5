//! Compound unit expressions such as `kg*m^-1*s^-2`, `N/mm²`, `kN·s/m`,
//! `1/mm` or `mm⁻¹`: products and quotients of unit symbols (with SI
//! prefixes) raised to integer powers, reduced to a factor to SI and the
//! exponents of the seven base dimensions.
//!
//! Grammar (spaces around operators are ignored; a space between two units
//! multiplies, as in `N m`):
//!
//! ```text
//! expression := ["/"] product ["/" factor]
//! product    := factor { ("*" | "·" | "⋅" | " ") factor }
//! factor     := (symbol | "1" | "(" expression ")") [exponent]
//! exponent   := "^" ["-" | "+"] digits | superscripts | digits
//! ```
//!
//! A second `/`, or a product after `/` (`J/kg·K`), is refused: it is read
//! differently by different people, and parentheses say it unambiguously.

use thiserror::Error;

use crate::message::{display_as_message, message, Message};

/// A unit reduced to SI: `value in this unit × factor = value in SI`, and the
/// exponents of kg, m, s, A, K, mol, cd (in that order; see [`UnitExpr::KG`] …).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitExpr {
    pub factor: f64,
    pub dims: [i32; 7],
}

impl UnitExpr {
    /// Index of each base dimension in [`UnitExpr::dims`].
    pub const KG: usize = 0;
    pub const M: usize = 1;
    pub const S: usize = 2;
    pub const A: usize = 3;
    pub const K: usize = 4;
    pub const MOL: usize = 5;
    pub const CD: usize = 6;

    /// A pure number (`1`).
    pub const ONE: UnitExpr = UnitExpr {
        factor: 1.0,
        dims: [0; 7],
    };

    /// Has this unit the same dimension as `other`?
    pub fn same_dimension(&self, other: &UnitExpr) -> bool {
        self.dims == other.dims
    }

    /// Is this unit the same as `other` (same dimension, factor equal to
    /// rounding)?
    pub fn same_unit(&self, other: &UnitExpr) -> bool {
        self.same_dimension(other)
            && (self.factor - other.factor).abs()
                <= 1e-12 * self.factor.abs().max(other.factor.abs())
    }
}

/// Why a unit expression could not be read; every message names the part
/// that is wrong.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum UnitExprError {
    Empty,
    UnknownUnit(String),
    MissingExponent(String),
    ExponentTooLarge(String),
    MissingUnit(String),
    AmbiguousDivision(String),
    Parenthesis(String),
    Unexpected(String),
}

impl UnitExprError {
    /// What is wrong, as a key of the language tables and the part quoted.
    pub fn message(&self) -> Message {
        match self {
            UnitExprError::Empty => Message::key(key::UNIT_EMPTY),
            UnitExprError::UnknownUnit(part) => message!(key::UNIT_UNKNOWN, part.clone()),
            UnitExprError::MissingExponent(part) => {
                message!(key::UNIT_MISSING_EXPONENT, part.clone())
            }
            UnitExprError::ExponentTooLarge(part) => {
                message!(key::UNIT_EXPONENT_TOO_LARGE, part.clone())
            }
            UnitExprError::MissingUnit(part) => message!(key::UNIT_MISSING_UNIT, part.clone()),
            UnitExprError::AmbiguousDivision(part) => {
                message!(key::UNIT_AMBIGUOUS_DIVISION, part.clone())
            }
            UnitExprError::Parenthesis(part) => message!(key::UNIT_PARENTHESIS, part.clone()),
            UnitExprError::Unexpected(part) => message!(key::UNIT_UNEXPECTED, part.clone()),
        }
    }
}

display_as_message!(UnitExprError);

/// Exponents beyond this are typing errors, not units.
const MAX_EXPONENT: i32 = 12;

/// Reads a unit expression (see the module documentation for the grammar).
///
/// `g` is the gram here; standard gravity is `g₀`, `gn` or `g_n`
/// (acceleration fields also accept a plain `g`, see `Quantity::find_unit`).
pub fn parse_unit_expression(text: &str) -> Result<UnitExpr, UnitExprError> {
    let tokens = tokenize(text)?;
    if tokens.is_empty() {
        return Err(UnitExprError::Empty);
    }
    let mut parser = Parser {
        tokens,
        position: 0,
        text,
    };
    let expr = parser.expression()?;
    match parser.peek() {
        None => Ok(expr),
        Some((Token::Close, at)) => Err(UnitExprError::Parenthesis(parser.excerpt(at))),
        Some((Token::Divide | Token::Multiply, at)) => {
            Err(UnitExprError::AmbiguousDivision(parser.excerpt(at)))
        }
        Some((_, at)) => Err(UnitExprError::Unexpected(parser.excerpt(at))),
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Token {
    Symbol(String),
    /// An integer written as a factor (only `1` is a unit).
    Integer(String),
    Exponent(String),
    /// `^` with no exponent after it; carries the text before it.
    MissingExponent,
    Multiply,
    Divide,
    Open,
    Close,
}

fn superscript_digit(c: char) -> Option<char> {
    Some(match c {
        '⁰' => '0',
        '¹' => '1',
        '²' => '2',
        '³' => '3',
        '⁴' => '4',
        '⁵' => '5',
        '⁶' => '6',
        '⁷' => '7',
        '⁸' => '8',
        '⁹' => '9',
        _ => return None,
    })
}

fn is_symbol_char(c: char) -> bool {
    c.is_alphabetic() || matches!(c, 'µ' | '°' | '%' | '₀' | '_')
}

/// Splits the text into tokens; each token keeps its byte offset so that
/// errors can quote the text around it. Spaces multiply only between two
/// factors (`N m`); elsewhere (`km / h`) they are ignored.
fn tokenize(text: &str) -> Result<Vec<(Token, usize)>, UnitExprError> {
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let mut tokens: Vec<(Token, usize)> = Vec::new();
    let mut space_before = false;
    let mut i = 0;
    while i < chars.len() {
        let (at, c) = chars[i];
        if c.is_whitespace() {
            space_before = true;
            i += 1;
            continue;
        }
        let starts_factor = is_symbol_char(c) || c.is_ascii_digit() || c == '(';
        let after_factor = matches!(
            tokens.last(),
            Some((
                Token::Symbol(_) | Token::Integer(_) | Token::Exponent(_) | Token::Close,
                _
            ))
        );
        if space_before && starts_factor && after_factor {
            tokens.push((Token::Multiply, at));
        }
        space_before = false;
        match c {
            '*' | '·' | '⋅' | '×' => {
                tokens.push((Token::Multiply, at));
                i += 1;
            }
            '/' => {
                tokens.push((Token::Divide, at));
                i += 1;
            }
            '(' => {
                tokens.push((Token::Open, at));
                i += 1;
            }
            ')' => {
                tokens.push((Token::Close, at));
                i += 1;
            }
            '^' => {
                let mut j = i + 1;
                let mut exponent = String::new();
                if j < chars.len() && matches!(chars[j].1, '-' | '−' | '+') {
                    if chars[j].1 != '+' {
                        exponent.push('-');
                    }
                    j += 1;
                }
                let digits_start = j;
                while j < chars.len() && chars[j].1.is_ascii_digit() {
                    exponent.push(chars[j].1);
                    j += 1;
                }
                if j == digits_start {
                    tokens.push((Token::MissingExponent, at));
                } else {
                    tokens.push((Token::Exponent(exponent), at));
                }
                i = j;
            }
            '⁻' | '⁺' | '⁰'..='⁹' | '¹' | '²' | '³' => {
                let mut j = i;
                let mut exponent = String::new();
                if matches!(chars[j].1, '⁻' | '⁺') {
                    if chars[j].1 == '⁻' {
                        exponent.push('-');
                    }
                    j += 1;
                }
                let digits_start = j;
                while let Some(d) = chars.get(j).and_then(|&(_, c)| superscript_digit(c)) {
                    exponent.push(d);
                    j += 1;
                }
                if j == digits_start {
                    tokens.push((Token::MissingExponent, at));
                } else {
                    tokens.push((Token::Exponent(exponent), at));
                }
                i = j;
            }
            c if c.is_ascii_digit() => {
                let mut j = i;
                let mut digits = String::new();
                while j < chars.len() && chars[j].1.is_ascii_digit() {
                    digits.push(chars[j].1);
                    j += 1;
                }
                // Digits right after a symbol are its power (`mm2`, `m/s2`).
                let glued_to_symbol = matches!(tokens.last(), Some((Token::Symbol(_), _)))
                    && !space_before_digit(&chars, i);
                if glued_to_symbol {
                    tokens.push((Token::Exponent(digits), at));
                } else {
                    tokens.push((Token::Integer(digits), at));
                }
                i = j;
            }
            c if is_symbol_char(c) => {
                let mut j = i;
                let mut symbol = String::new();
                while j < chars.len() && is_symbol_char(chars[j].1) {
                    symbol.push(chars[j].1);
                    j += 1;
                }
                tokens.push((Token::Symbol(symbol), at));
                i = j;
            }
            other => return Err(UnitExprError::Unexpected(other.to_string())),
        }
    }
    Ok(tokens)
}

fn space_before_digit(chars: &[(usize, char)], i: usize) -> bool {
    i > 0 && chars[i - 1].1.is_whitespace()
}

struct Parser<'a> {
    tokens: Vec<(Token, usize)>,
    position: usize,
    text: &'a str,
}

impl Parser<'_> {
    fn peek(&self) -> Option<(Token, usize)> {
        self.tokens.get(self.position).cloned()
    }

    fn next(&mut self) -> Option<(Token, usize)> {
        let token = self.peek();
        self.position += 1;
        token
    }

    /// The typed text up to and including the token at byte `at`, trimmed:
    /// what an error message quotes.
    fn excerpt(&self, at: usize) -> String {
        let end = self.text[at..]
            .char_indices()
            .nth(1)
            .map_or(self.text.len(), |(n, _)| at + n);
        self.text[..end].trim().to_string()
    }

    fn expression(&mut self) -> Result<UnitExpr, UnitExprError> {
        let numerator = match self.peek() {
            Some((Token::Divide, _)) => UnitExpr::ONE,
            _ => self.product()?,
        };
        match self.peek() {
            Some((Token::Divide, at)) => {
                self.next();
                let denominator = self.factor(at)?;
                match self.peek() {
                    Some((Token::Multiply | Token::Divide, at)) => {
                        Err(UnitExprError::AmbiguousDivision(self.excerpt(at)))
                    }
                    _ => Ok(divide(numerator, denominator)),
                }
            }
            _ => Ok(numerator),
        }
    }

    fn product(&mut self) -> Result<UnitExpr, UnitExprError> {
        let start = self.peek().map_or(self.text.len(), |(_, at)| at);
        let mut result = self.factor(start)?;
        while let Some((Token::Multiply, at)) = self.peek() {
            self.next();
            result = multiply(result, self.factor(at)?);
        }
        Ok(result)
    }

    /// One factor; `operator_at` is where the operator before it stands,
    /// quoted when the factor is missing.
    fn factor(&mut self, operator_at: usize) -> Result<UnitExpr, UnitExprError> {
        let base = match self.next() {
            Some((Token::Symbol(symbol), _)) => {
                lookup(&symbol).ok_or(UnitExprError::UnknownUnit(symbol))?
            }
            Some((Token::Integer(digits), _)) if digits == "1" => UnitExpr::ONE,
            Some((Token::Integer(digits), _)) => return Err(UnitExprError::UnknownUnit(digits)),
            Some((Token::Open, at)) => {
                let inner = self.expression()?;
                match self.next() {
                    Some((Token::Close, _)) => inner,
                    _ => {
                        return Err(UnitExprError::Parenthesis(
                            self.text[at..].trim().to_string(),
                        ))
                    }
                }
            }
            Some((Token::MissingExponent, at)) | Some((Token::Exponent(_), at)) => {
                return Err(UnitExprError::MissingUnit(self.excerpt(at)))
            }
            Some((_, at)) => return Err(UnitExprError::MissingUnit(self.excerpt(at))),
            None => return Err(UnitExprError::MissingUnit(self.excerpt(operator_at))),
        };
        match self.peek() {
            Some((Token::Exponent(digits), _)) => {
                self.next();
                let power: i32 = digits
                    .parse()
                    .ok()
                    .filter(|p: &i32| p.abs() <= MAX_EXPONENT)
                    .ok_or(UnitExprError::ExponentTooLarge(digits))?;
                Ok(power_of(base, power))
            }
            Some((Token::MissingExponent, at)) => {
                Err(UnitExprError::MissingExponent(self.excerpt(at)))
            }
            _ => Ok(base),
        }
    }
}

fn multiply(a: UnitExpr, b: UnitExpr) -> UnitExpr {
    let mut dims = a.dims;
    for (d, e) in dims.iter_mut().zip(b.dims) {
        *d += e;
    }
    UnitExpr {
        factor: a.factor * b.factor,
        dims,
    }
}

fn divide(a: UnitExpr, b: UnitExpr) -> UnitExpr {
    let mut dims = a.dims;
    for (d, e) in dims.iter_mut().zip(b.dims) {
        *d -= e;
    }
    UnitExpr {
        factor: a.factor / b.factor,
        dims,
    }
}

fn power_of(base: UnitExpr, power: i32) -> UnitExpr {
    UnitExpr {
        factor: base.factor.powi(power),
        dims: base.dims.map(|d| d * power),
    }
}

/// A unit symbol of the table, with an SI prefix if it takes one. The exact
/// symbol wins over a prefixed reading (`min` is the minute, `cd` the
/// candela, `Pa` the pascal).
fn lookup(symbol: &str) -> Option<UnitExpr> {
    if let Some(atom) = ATOMS.iter().find(|a| a.symbol == symbol) {
        return Some(atom.expr());
    }
    PREFIXES.iter().find_map(|&(prefix, decade)| {
        let rest = symbol.strip_prefix(prefix)?;
        let atom = ATOMS.iter().find(|a| a.symbol == rest && a.prefixable)?;
        Some(UnitExpr {
            factor: scale_by_decade(atom.mantissa, atom.decade + decade),
            dims: atom.dims,
        })
    })
}

/// `factor × 10^decade`, dividing by the exact power of ten for negative
/// decades so that `mm` is the double nearest 10⁻³, not 1 × 0.001 rounded twice.
fn scale_by_decade(factor: f64, decade: i32) -> f64 {
    let power = 10f64.powi(decade.abs());
    if decade >= 0 {
        factor * power
    } else {
        factor / power
    }
}

struct Atom {
    symbol: &'static str,
    /// Value in SI as written in the definition: `mantissa × 10^decade`.
    mantissa: f64,
    decade: i32,
    dims: [i32; 7],
    prefixable: bool,
}

impl Atom {
    fn expr(&self) -> UnitExpr {
        UnitExpr {
            factor: scale_by_decade(self.mantissa, self.decade),
            dims: self.dims,
        }
    }
}

const fn dims(kg: i32, m: i32, s: i32, a: i32, k: i32, mol: i32, cd: i32) -> [i32; 7] {
    [kg, m, s, a, k, mol, cd]
}

const fn si(symbol: &'static str, dims: [i32; 7]) -> Atom {
    Atom {
        symbol,
        mantissa: 1.0,
        decade: 0,
        dims,
        prefixable: true,
    }
}

const fn other(symbol: &'static str, mantissa: f64, decade: i32, dims: [i32; 7]) -> Atom {
    Atom {
        symbol,
        mantissa,
        decade,
        dims,
        prefixable: false,
    }
}

const NONE: [i32; 7] = dims(0, 0, 0, 0, 0, 0, 0);
const LENGTH: [i32; 7] = dims(0, 1, 0, 0, 0, 0, 0);
const MASS: [i32; 7] = dims(1, 0, 0, 0, 0, 0, 0);
const TIME: [i32; 7] = dims(0, 0, 1, 0, 0, 0, 0);
const FREQUENCY: [i32; 7] = dims(0, 0, -1, 0, 0, 0, 0);
const VELOCITY: [i32; 7] = dims(0, 1, -1, 0, 0, 0, 0);
const ACCELERATION: [i32; 7] = dims(0, 1, -2, 0, 0, 0, 0);
const FORCE: [i32; 7] = dims(1, 1, -2, 0, 0, 0, 0);
const PRESSURE: [i32; 7] = dims(1, -1, -2, 0, 0, 0, 0);
const ENERGY: [i32; 7] = dims(1, 2, -2, 0, 0, 0, 0);
const POWER: [i32; 7] = dims(1, 2, -3, 0, 0, 0, 0);
const VOLUME: [i32; 7] = dims(0, 3, 0, 0, 0, 0, 0);

/// Standard acceleration of gravity g_n = 9.806 65 m/s², exact by definition
/// (3rd CGPM 1901; ISO 80000-3:2019, item 3-9.1 remark; NIST SP 811 B.8).
/// This is the UNIT `g`; the default value of the gravity inputs is the
/// book's 9.81 m/s² (`physics::G_STANDARD`, decision D13), a different thing.
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// The international pound, 0.453 592 37 kg exactly (NIST SP 811 B.8).
const POUND: f64 = 0.453_592_37;

/// The unit table. Sources: SI Brochure, 9th ed. (BIPM 2019), tables 2, 4,
/// 5 (base and coherent derived units), 7 (prefixes) and 8 (non-SI units
/// accepted for use with the SI: min, h, d, t, L, °, bar is in NIST's
/// table 6); NIST SP 811 (2008), appendix B.8/B.9 for the customary units
/// (inch, foot, yard, mile, pound, pound-force, psi, mile per hour,
/// kilogram-force); ISO 80000-3 for g_n. All factors below are exact
/// definitions except those involving π (exact in radians, rounded once).
static ATOMS: &[Atom] = &[
    // SI base units (the kilogram is the prefixed gram).
    si("m", LENGTH),
    Atom {
        symbol: "g",
        mantissa: 1.0,
        decade: -3,
        dims: MASS,
        prefixable: true,
    },
    si("s", TIME),
    si("A", dims(0, 0, 0, 1, 0, 0, 0)),
    si("K", dims(0, 0, 0, 0, 1, 0, 0)),
    si("mol", dims(0, 0, 0, 0, 0, 1, 0)),
    si("cd", dims(0, 0, 0, 0, 0, 0, 1)),
    // Coherent derived units with special names.
    si("rad", NONE),
    si("sr", NONE),
    si("Hz", FREQUENCY),
    si("N", FORCE),
    si("Pa", PRESSURE),
    si("J", ENERGY),
    si("W", POWER),
    si("C", dims(0, 0, 1, 1, 0, 0, 0)),
    si("V", dims(1, 2, -3, -1, 0, 0, 0)),
    // The watt hour, 3600 J: an atom of its own so that kWh reads.
    Atom {
        symbol: "Wh",
        mantissa: 3600.0,
        decade: 0,
        dims: ENERGY,
        prefixable: true,
    },
    // Non-SI units accepted for use with the SI (SI Brochure table 8).
    other("min", 60.0, 0, TIME),
    other("h", 3600.0, 0, TIME),
    other("d", 86400.0, 0, TIME),
    other("t", 1.0, 3, MASS),
    Atom {
        symbol: "L",
        mantissa: 1.0,
        decade: -3,
        dims: VOLUME,
        prefixable: true,
    },
    Atom {
        symbol: "l",
        mantissa: 1.0,
        decade: -3,
        dims: VOLUME,
        prefixable: true,
    },
    Atom {
        symbol: "bar",
        mantissa: 1.0,
        decade: 5,
        dims: PRESSURE,
        prefixable: true,
    },
    other("°", std::f64::consts::PI / 180.0, 0, NONE),
    other("deg", std::f64::consts::PI / 180.0, 0, NONE),
    // One revolution, 2π rad, and the revolution per minute (NIST SP 811 B.8).
    other("rev", 2.0 * std::f64::consts::PI, 0, NONE),
    other("rpm", 2.0 * std::f64::consts::PI / 60.0, 0, FREQUENCY),
    other("%", 1.0, -2, NONE),
    other("kmh", 1.0 / 3.6, 0, VELOCITY),
    other("kph", 1.0 / 3.6, 0, VELOCITY),
    // Standard gravity as a unit of acceleration.
    other("g₀", STANDARD_GRAVITY, 0, ACCELERATION),
    other("gn", STANDARD_GRAVITY, 0, ACCELERATION),
    other("g_n", STANDARD_GRAVITY, 0, ACCELERATION),
    // Customary units, exact by the 1959 international yard and pound.
    other("in", 0.0254, 0, LENGTH),
    other("ft", 0.3048, 0, LENGTH),
    other("yd", 0.9144, 0, LENGTH),
    other("mi", 1609.344, 0, LENGTH),
    other("mph", 0.44704, 0, VELOCITY),
    other("lb", POUND, 0, MASS),
    other("lbm", POUND, 0, MASS),
    other("lbf", POUND * STANDARD_GRAVITY, 0, FORCE),
    other("kgf", STANDARD_GRAVITY, 0, FORCE),
    other(
        "psi",
        POUND * STANDARD_GRAVITY / (0.0254 * 0.0254),
        0,
        PRESSURE,
    ),
    other(
        "ksi",
        POUND * STANDARD_GRAVITY / (0.0254 * 0.0254),
        3,
        PRESSURE,
    ),
];

/// SI prefixes (SI Brochure table 7), two-letter `da` before `d`; `u` is
/// accepted for µ where the micro sign is hard to type.
static PREFIXES: &[(&str, i32)] = &[
    ("Q", 30),
    ("R", 27),
    ("Y", 24),
    ("Z", 21),
    ("E", 18),
    ("P", 15),
    ("T", 12),
    ("G", 9),
    ("M", 6),
    ("k", 3),
    ("h", 2),
    ("da", 1),
    ("d", -1),
    ("c", -2),
    ("m", -3),
    ("µ", -6),
    ("μ", -6),
    ("u", -6),
    ("n", -9),
    ("p", -12),
    ("f", -15),
    ("a", -18),
    ("z", -21),
    ("y", -24),
    ("r", -27),
    ("q", -30),
];

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        UNIT_AMBIGUOUS_DIVISION = "error.unit.ambiguous_division",
        UNIT_EMPTY = "error.unit.empty",
        UNIT_EXPONENT_TOO_LARGE = "error.unit.exponent_too_large",
        UNIT_MISSING_EXPONENT = "error.unit.missing_exponent",
        UNIT_MISSING_UNIT = "error.unit.missing_unit",
        UNIT_PARENTHESIS = "error.unit.parenthesis",
        UNIT_UNEXPECTED = "error.unit.unexpected",
        UNIT_UNKNOWN = "error.unit.unknown",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prefixes_combine_exactly() {
        assert_eq!(parse_unit_expression("mm").unwrap().factor, 1e-3);
        assert_eq!(parse_unit_expression("µs").unwrap().factor, 1e-6);
        assert_eq!(parse_unit_expression("kg").unwrap().factor, 1.0);
        assert_eq!(parse_unit_expression("mg").unwrap().factor, 1e-6);
        assert_eq!(parse_unit_expression("GPa").unwrap().factor, 1e9);
    }
}
