//! Compound unit expressions such as `kg*m^-1*s^-2`, `N/mm²`, `kN·s/m`,
//! `1/mm` or `mm⁻¹`: products and quotients of the units of the unit table
//! (`table.rs`, with SI prefixes where they apply) raised to integer
//! powers, reduced to a factor to SI and a [`Dimension`].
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

use super::dimension::Dimension;
use super::table::{self, UnitDef, PREFIXES};
use crate::message::{display_as_message, message, Message};

/// A unit reduced to SI: `value in this unit × factor = value in SI`, and
/// its dimension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitExpr {
    pub factor: f64,
    pub dims: Dimension,
}

impl UnitExpr {
    /// A pure number (`1`).
    pub const ONE: UnitExpr = UnitExpr {
        factor: 1.0,
        dims: Dimension::NONE,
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
    let term = parser.expression()?;
    match parser.peek() {
        None => Ok(term.reduce()),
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

    fn expression(&mut self) -> Result<Term, UnitExprError> {
        let numerator = match self.peek() {
            Some((Token::Divide, _)) => Term::ONE,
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
                    _ => Ok(numerator.over(denominator)),
                }
            }
            _ => Ok(numerator),
        }
    }

    fn product(&mut self) -> Result<Term, UnitExprError> {
        let start = self.peek().map_or(self.text.len(), |(_, at)| at);
        let mut result = self.factor(start)?;
        while let Some((Token::Multiply, at)) = self.peek() {
            self.next();
            result = result.times(self.factor(at)?);
        }
        Ok(result)
    }

    /// One factor; `operator_at` is where the operator before it stands,
    /// quoted when the factor is missing.
    fn factor(&mut self, operator_at: usize) -> Result<Term, UnitExprError> {
        let base = match self.next() {
            Some((Token::Symbol(symbol), _)) => {
                lookup(&symbol).ok_or(UnitExprError::UnknownUnit(symbol))?
            }
            Some((Token::Integer(digits), _)) if digits == "1" => Term::ONE,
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
                Ok(base.powi(power))
            }
            Some((Token::MissingExponent, at)) => {
                Err(UnitExprError::MissingExponent(self.excerpt(at)))
            }
            _ => Ok(base),
        }
    }
}

/// A unit while it is being read: `num / den × 10^decade` SI units of
/// dimension `dims`. Powers of ten are added up apart from the other
/// factors, so that prefixes and powers of decimal units take one rounding:
/// `cm³` is the double nearest 10⁻⁶, not 0.01³ rounded three times.
#[derive(Debug, Clone, Copy)]
struct Term {
    num: f64,
    den: f64,
    decade: i32,
    dims: Dimension,
}

impl Term {
    const ONE: Term = Term {
        num: 1.0,
        den: 1.0,
        decade: 0,
        dims: Dimension::NONE,
    };

    fn times(self, other: Term) -> Term {
        Term {
            num: self.num * other.num,
            den: self.den * other.den,
            decade: self.decade + other.decade,
            dims: self.dims.times(other.dims),
        }
    }

    fn over(self, other: Term) -> Term {
        Term {
            num: self.num * other.den,
            den: self.den * other.num,
            decade: self.decade - other.decade,
            dims: self.dims.over(other.dims),
        }
    }

    fn powi(self, power: i32) -> Term {
        let (num, den) = if power < 0 {
            (self.den, self.num)
        } else {
            (self.num, self.den)
        };
        Term {
            num: num.powi(power.abs()),
            den: den.powi(power.abs()),
            decade: self.decade * power,
            dims: self.dims.powi(power),
        }
    }

    /// The factor to SI, dividing by an exact power of ten for negative
    /// decades, so that `mm` is the double nearest 10⁻³, not 1 × 0.001
    /// rounded twice.
    fn reduce(self) -> UnitExpr {
        let power = 10f64.powi(self.decade.abs());
        let factor = if self.decade >= 0 {
            self.num * power / self.den
        } else {
            self.num / (self.den * power)
        };
        UnitExpr {
            factor,
            dims: self.dims,
        }
    }
}

/// A unit of the table, with an SI prefix if it takes one. The exact
/// symbol wins over a prefixed reading (`min` is the minute, `cd` the
/// candela, `Pa` the pascal).
fn lookup(symbol: &str) -> Option<Term> {
    let term = |unit: &UnitDef, prefix: i32| Term {
        num: unit.factor,
        den: 1.0,
        decade: unit.decade + prefix,
        dims: unit.dimension,
    };
    if let Some(unit) = table::find(symbol) {
        return Some(term(unit, 0));
    }
    PREFIXES.iter().find_map(|&(prefix, decade)| {
        let unit = table::find(symbol.strip_prefix(prefix)?).filter(|u| u.prefixes)?;
        Some(term(unit, decade))
    })
}

/// Are `a` and `b` the same unit expression written the same way, but for
/// spaces and how products and powers are marked (`t/m³`, `t/m^3`, `t/m3`;
/// `N·s/m`, `N*s/m`, `N s/m`)? Two units of a quantity can be equal
/// (`N/mm` and `kN/m`): a typed spelling then names the one it spells.
pub(crate) fn same_spelling(a: &str, b: &str) -> bool {
    let tokens = |text: &str| -> Option<Vec<Token>> {
        Some(tokenize(text).ok()?.into_iter().map(|(t, _)| t).collect())
    };
    tokens(a).is_some_and(|a| tokens(b) == Some(a))
}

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
