//! Dimensional analysis (Sec. 8.1–8.3): the dimension matrix of a set of
//! variables, its rank, the Buckingham π groups as an exact integer basis of
//! its null space, and the homogeneity check of a formula with at most one
//! unknown exponent.
//!
//! A dimension is the vector of exponents of the seven SI base units
//! kg, m, s, A, K, mol, cd. All algebra is exact (rational elimination), so
//! the number of groups is N − rank of the matrix (errata B11), not N − D.

use thiserror::Error;

use super::Fault;
use crate::message::{display_as_message, message, Key, Message, MessageArg};

pub use crate::units::Dimension;

/// Why an analysis or a check cannot be done.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DimError {
    NoVariables,
    BadEntry { entry: String },
    BadName { name: String },
    DuplicateName { name: String },
    Unit { name: String, message: Message },
    UnknownRepeating { name: String },
    TooFewRepeating { given: usize, rank: usize },
    TooManyRepeating { given: usize, rank: usize },
    DependentRepeating { names: String },
    Formula { message: Message },
    UnknownVariable { name: String },
    TwoUnknowns { first: String, second: String },
    Nonlinear { name: String },
    TooLarge,
    FormulaTooLarge,
    UnknownFunction { name: String },
}

impl Fault for DimError {
    fn input(&self) -> Option<&'static str> {
        match self {
            DimError::NoVariables
            | DimError::BadEntry { .. }
            | DimError::BadName { .. }
            | DimError::DuplicateName { .. }
            | DimError::Unit { .. }
            | DimError::TooLarge => Some("vars"),
            DimError::UnknownRepeating { .. }
            | DimError::TooFewRepeating { .. }
            | DimError::TooManyRepeating { .. }
            | DimError::DependentRepeating { .. } => Some("repeat"),
            DimError::Formula { .. }
            | DimError::UnknownVariable { .. }
            | DimError::TwoUnknowns { .. }
            | DimError::Nonlinear { .. }
            | DimError::FormulaTooLarge
            | DimError::UnknownFunction { .. } => Some("formula"),
        }
    }

    fn message(&self) -> Message {
        match self {
            DimError::NoVariables => Message::key(key::DIM_NO_VARIABLES),
            DimError::BadEntry { entry } => message!(key::DIM_BAD_ENTRY, entry.clone()),
            DimError::BadName { name } => message!(key::DIM_BAD_NAME, name.clone()),
            DimError::DuplicateName { name } => message!(key::DIM_DUPLICATE, name.clone()),
            DimError::Unit { name, message } => {
                message!(key::DIM_UNIT, name.clone(), message.clone())
            }
            DimError::UnknownRepeating { name } => {
                message!(key::DIM_UNKNOWN_REPEATING, name.clone())
            }
            DimError::TooFewRepeating { given, rank } => {
                message!(key::DIM_TOO_FEW_REPEATING, *given, *rank)
            }
            DimError::TooManyRepeating { given, rank } => {
                message!(key::DIM_TOO_MANY_REPEATING, *given, *rank)
            }
            DimError::DependentRepeating { names } => {
                message!(key::DIM_DEPENDENT_REPEATING, names.clone())
            }
            DimError::Formula { message } => message!(key::DIM_FORMULA, message.clone()),
            DimError::UnknownVariable { name } => {
                message!(key::DIM_UNKNOWN_VARIABLE, name.clone())
            }
            DimError::TwoUnknowns { first, second } => {
                message!(key::DIM_TWO_UNKNOWNS, first.clone(), second.clone())
            }
            DimError::Nonlinear { name } => message!(key::DIM_NONLINEAR, name.clone()),
            DimError::TooLarge => Message::key(key::DIM_TOO_LARGE),
            DimError::FormulaTooLarge => Message::key(key::DIM_FORMULA_TOO_LARGE),
            DimError::UnknownFunction { name } => {
                message!(
                    key::DIM_FORMULA_FUNCTION,
                    name.clone(),
                    FUNCTIONS.join(", ")
                )
            }
        }
    }
}

display_as_message!(DimError);

/// An exact fraction `num/den` in lowest terms, `den > 0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ratio {
    num: i128,
    den: i128,
}

fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Ratio {
    pub const ZERO: Ratio = Ratio { num: 0, den: 1 };
    pub const ONE: Ratio = Ratio { num: 1, den: 1 };
    /// What an operation gives whose result does not fit (or a division by
    /// zero): every operation on it gives it again, so one check of
    /// [`Ratio::is_exact`] at the end finds it, and no wrapped number is
    /// ever taken for a result.
    const OVERFLOW: Ratio = Ratio { num: 0, den: 0 };

    pub fn new(num: i128, den: i128) -> Ratio {
        if den == 0 {
            return Ratio::OVERFLOW;
        }
        let g = gcd(num, den).max(1);
        let sign = if den < 0 { -1 } else { 1 };
        Ratio {
            num: sign * num / g,
            den: sign * den / g,
        }
    }

    pub fn int(value: i64) -> Ratio {
        Ratio::new(value.into(), 1)
    }

    pub fn is_zero(self) -> bool {
        self.num == 0 && self.den != 0
    }

    /// False for the result of an operation that overflowed.
    pub fn is_exact(self) -> bool {
        self.den != 0
    }

    /// A fraction of exactly computed parts; i128::MIN counts as overflow,
    /// as it has no negative.
    fn checked(num: Option<i128>, den: Option<i128>) -> Ratio {
        match (num, den) {
            (Some(num), Some(den)) if num != i128::MIN && den != i128::MIN => Ratio::new(num, den),
            _ => Ratio::OVERFLOW,
        }
    }

    pub fn num(self) -> i128 {
        self.num
    }

    pub fn den(self) -> i128 {
        self.den
    }

    pub fn to_f64(self) -> f64 {
        self.num as f64 / self.den as f64
    }

    fn add(self, o: Ratio) -> Ratio {
        if self.den == o.den {
            // The common case of like terms: no product of denominators.
            return Ratio::checked(self.num.checked_add(o.num), Some(self.den));
        }
        let num = self
            .num
            .checked_mul(o.den)
            .zip(o.num.checked_mul(self.den))
            .and_then(|(a, b)| a.checked_add(b));
        Ratio::checked(num, self.den.checked_mul(o.den))
    }

    fn sub(self, o: Ratio) -> Ratio {
        self.add(o.neg())
    }

    fn neg(self) -> Ratio {
        Ratio {
            num: -self.num,
            den: self.den,
        }
    }

    fn mul(self, o: Ratio) -> Ratio {
        Ratio::checked(self.num.checked_mul(o.num), self.den.checked_mul(o.den))
    }

    /// `self / o` (overflow where `o` is zero).
    fn div(self, o: Ratio) -> Ratio {
        Ratio::checked(self.num.checked_mul(o.den), self.den.checked_mul(o.num))
    }
}

impl std::fmt::Display for Ratio {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.den == 1 {
            write!(f, "{}", self.num)
        } else {
            write!(f, "{}/{}", self.num, self.den)
        }
    }
}

/// Reduces `rows` (all of equal length) to reduced row echelon form, taking
/// pivots from the columns in the order `columns`; returns the pivot columns.
fn reduce(rows: &mut [Vec<Ratio>], columns: &[usize]) -> Vec<usize> {
    let mut pivots = Vec::new();
    let mut row = 0;
    for &col in columns {
        if row == rows.len() {
            break;
        }
        let Some(found) = (row..rows.len()).find(|&r| !rows[r][col].is_zero()) else {
            continue;
        };
        rows.swap(row, found);
        let pivot = rows[row][col];
        for x in rows[row].iter_mut() {
            *x = x.div(pivot);
        }
        for r in 0..rows.len() {
            if r != row && !rows[r][col].is_zero() {
                let factor = rows[r][col];
                for c in 0..rows[r].len() {
                    rows[r][c] = rows[r][c].sub(factor.mul(rows[row][c]));
                }
            }
        }
        pivots.push(col);
        row += 1;
    }
    pivots
}

fn to_ratios(matrix: &[Vec<i32>]) -> Vec<Vec<Ratio>> {
    matrix
        .iter()
        .map(|r| r.iter().map(|&x| Ratio::int(x.into())).collect())
        .collect()
}

/// The rank of an integer matrix (rows of equal length), exactly.
pub fn rank(matrix: &[Vec<i32>]) -> usize {
    let width = matrix.first().map_or(0, Vec::len);
    let order: Vec<usize> = (0..width).collect();
    reduce(&mut to_ratios(matrix), &order).len()
}

/// The dimension matrix: one row per base unit that occurs (`bases`, indices
/// into [`Dimension::BASE_SYMBOLS`]), one column per variable.
#[derive(Debug, Clone, PartialEq)]
pub struct DimensionMatrix {
    pub bases: Vec<usize>,
    pub rows: Vec<Vec<i32>>,
}

impl DimensionMatrix {
    pub fn new(dimensions: &[Dimension]) -> DimensionMatrix {
        let bases: Vec<usize> = (0..7)
            .filter(|&b| dimensions.iter().any(|d| d[b] != 0))
            .collect();
        let rows = bases
            .iter()
            .map(|&b| dimensions.iter().map(|d| d[b]).collect())
            .collect();
        DimensionMatrix { bases, rows }
    }
}

/// Scales a rational vector to the smallest integers with the same
/// direction (the first non-zero entry's sign kept).
fn smallest_integers(vector: &[Ratio]) -> Result<Vec<i64>, DimError> {
    if !vector.iter().all(|x| x.is_exact()) {
        return Err(DimError::TooLarge);
    }
    let lcm = vector.iter().try_fold(1i128, |l, x| {
        (l / gcd(l, x.den()))
            .checked_mul(x.den())
            .ok_or(DimError::TooLarge)
    })?;
    let ints: Vec<i128> = vector
        .iter()
        .map(|x| x.num().checked_mul(lcm / x.den()).ok_or(DimError::TooLarge))
        .collect::<Result<_, _>>()?;
    let g = ints.iter().fold(0, |g, &x| gcd(g, x)).max(1);
    ints.iter()
        .map(|&x| i64::try_from(x / g).map_err(|_| DimError::TooLarge))
        .collect()
}

/// A π-group basis of the null space of the dimension matrix (Sec. 8.1, 8.3).
#[derive(Debug, Clone, PartialEq)]
pub struct Groups {
    pub matrix: DimensionMatrix,
    pub rank: usize,
    /// Indices of the repeating variables (as many as the rank).
    pub repeating: Vec<usize>,
    /// One row per group: the exponent of every variable, smallest integers.
    /// Each group holds exactly one non-repeating variable, with a positive
    /// exponent.
    pub groups: Vec<Vec<i64>>,
}

/// The π groups of variables with `dimensions`. `repeating` (indices) is the
/// user's choice of repeating variables: it must hold exactly `rank`
/// dimensionally independent variables. Without a choice the first
/// independent variables in list order repeat. Eq. (8.4) with errata B11:
/// the number of groups is N − rank.
pub fn pi_groups(
    dimensions: &[Dimension],
    repeating: Option<&[usize]>,
    names: &[&str],
) -> Result<Groups, DimError> {
    let n = dimensions.len();
    if n == 0 {
        return Err(DimError::NoVariables);
    }
    let matrix = DimensionMatrix::new(dimensions);
    let full_rank = rank(&matrix.rows);
    let mut order: Vec<usize> = Vec::with_capacity(n);
    if let Some(chosen) = repeating {
        if chosen.len() < full_rank {
            return Err(DimError::TooFewRepeating {
                given: chosen.len(),
                rank: full_rank,
            });
        }
        if chosen.len() > full_rank {
            return Err(DimError::TooManyRepeating {
                given: chosen.len(),
                rank: full_rank,
            });
        }
        order.extend_from_slice(chosen);
    }
    let rest: Vec<usize> = (0..n).filter(|i| !order.contains(i)).collect();
    order.extend(rest);
    let mut rows = to_ratios(&matrix.rows);
    let pivots = reduce(&mut rows, &order);
    if let Some(chosen) = repeating {
        if pivots.len() != chosen.len() || pivots.iter().any(|p| !chosen.contains(p)) {
            let list: Vec<&str> = chosen.iter().map(|&i| names[i]).collect();
            return Err(DimError::DependentRepeating {
                names: list.join(", "),
            });
        }
    }
    let groups = order
        .iter()
        .filter(|c| !pivots.contains(c))
        .map(|&free| {
            let mut vector = vec![Ratio::ZERO; n];
            vector[free] = Ratio::ONE;
            for (row, &pivot) in pivots.iter().enumerate() {
                vector[pivot] = rows[row][free].neg();
            }
            smallest_integers(&vector)
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Groups {
        matrix,
        rank: full_rank,
        repeating: pivots,
        groups,
    })
}

/// The dimension of a product of powers of variables.
pub fn product_dimension(dimensions: &[Dimension], exponents: &[i64]) -> [i64; 7] {
    let mut out = [0i64; 7];
    for (d, &e) in dimensions.iter().zip(exponents) {
        for b in 0..7 {
            out[b] += i64::from(d[b]) * e;
        }
    }
    out
}

/// A group as text: factors in list order joined by `*`, powers as `^k`
/// (`y^-1*y0`).
pub fn group_text(names: &[&str], exponents: &[i64]) -> String {
    names
        .iter()
        .zip(exponents)
        .filter(|(_, &e)| e != 0)
        .map(|(name, &e)| {
            if e == 1 {
                name.to_string()
            } else {
                format!("{name}^{e}")
            }
        })
        .collect::<Vec<_>>()
        .join("*")
}

/// A variable name as printed: trailing digits become subscripts (`v0` → v₀).
fn pretty_name(name: &str) -> String {
    let stem = name.trim_end_matches(|c: char| c.is_ascii_digit());
    let digits: String = name[stem.len()..]
        .chars()
        .filter_map(|c| c.to_digit(10).and_then(|d| char::from_u32(0x2080 + d)))
        .collect();
    if stem.is_empty() {
        name.to_string()
    } else {
        format!("{stem}{digits}")
    }
}

/// A group as a readable formula: `g·y/v₀²`, `F/(E·h²)`.
pub fn group_formula(names: &[&str], exponents: &[i64]) -> String {
    let side = |positive: bool| {
        names
            .iter()
            .zip(exponents)
            .filter(|(_, &e)| if positive { e > 0 } else { e < 0 })
            .map(|(name, &e)| {
                let power = e.abs();
                let name = pretty_name(name);
                if power == 1 {
                    name
                } else {
                    format!("{name}{}", crate::units::superscript(power))
                }
            })
            .collect::<Vec<_>>()
    };
    let top = side(true);
    let bottom = side(false);
    let numerator = if top.is_empty() {
        "1".to_string()
    } else {
        top.join("·")
    };
    match bottom.len() {
        0 => numerator,
        1 => format!("{numerator}/{}", bottom[0]),
        _ => format!("{numerator}/({})", bottom.join("·")),
    }
}

/// The dimension of a unit expression (`N/m^2`, `kg*m^-1*s^-2`, `1`), or the
/// unit parser's message, which names the part it cannot read.
pub fn unit_dimension(text: &str) -> Result<Dimension, Message> {
    crate::units::parse_unit_expression(text)
        .map(|unit| unit.dims)
        .map_err(|e| e.message())
}

/// A variable of an analysis: its name and dimension.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub dimension: Dimension,
}

fn is_name(text: &str) -> bool {
    let mut chars = text.chars();
    chars.next().is_some_and(|c| c.is_alphabetic() || c == '_')
        && chars.all(|c| c.is_alphanumeric() || c == '_')
}

/// Reads `name:unit, name:unit, …` (blank entries skipped); `unit` gives the
/// dimension of a unit expression or a message.
pub fn parse_variables(
    text: &str,
    unit: impl Fn(&str) -> Result<Dimension, Message>,
) -> Result<Vec<Variable>, DimError> {
    let mut variables: Vec<Variable> = Vec::new();
    for entry in text.split(',').map(str::trim).filter(|e| !e.is_empty()) {
        let (name, unit_text) = entry.split_once(':').ok_or_else(|| DimError::BadEntry {
            entry: entry.to_string(),
        })?;
        let name = name.trim();
        if !is_name(name) {
            return Err(DimError::BadName {
                name: name.to_string(),
            });
        }
        if variables.iter().any(|v| v.name == name) {
            return Err(DimError::DuplicateName {
                name: name.to_string(),
            });
        }
        let dimension = unit(unit_text.trim()).map_err(|message| DimError::Unit {
            name: name.to_string(),
            message,
        })?;
        variables.push(Variable {
            name: name.to_string(),
            dimension,
        });
    }
    if variables.is_empty() {
        return Err(DimError::NoVariables);
    }
    Ok(variables)
}

/// The indices of the comma-separated names in `text` (none if blank).
pub fn parse_repeating(text: &str, variables: &[Variable]) -> Result<Option<Vec<usize>>, DimError> {
    let names: Vec<&str> = text
        .split(',')
        .map(str::trim)
        .filter(|n| !n.is_empty())
        .collect();
    if names.is_empty() {
        return Ok(None);
    }
    let mut indices: Vec<usize> = Vec::new();
    for name in names {
        let index = variables
            .iter()
            .position(|v| v.name == name)
            .ok_or_else(|| DimError::UnknownRepeating {
                name: name.to_string(),
            })?;
        if !indices.contains(&index) {
            indices.push(index);
        }
    }
    Ok(Some(indices))
}

/// A dimension whose exponents may depend linearly on one unknown exponent
/// symbol: `fixed + unknown·S`, over the seven base units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearDimension {
    pub fixed: [Ratio; 7],
    pub unknown: [Ratio; 7],
}

impl LinearDimension {
    const NONE: LinearDimension = LinearDimension {
        fixed: [Ratio::ZERO; 7],
        unknown: [Ratio::ZERO; 7],
    };

    fn of(d: &Dimension) -> LinearDimension {
        let mut out = LinearDimension::NONE;
        for (fixed, &exponent) in out.fixed.iter_mut().zip(&d.0) {
            *fixed = Ratio::int(exponent.into());
        }
        out
    }

    fn combine(self, o: LinearDimension, sign: Ratio) -> LinearDimension {
        let mut out = self;
        for b in 0..7 {
            out.fixed[b] = out.fixed[b].add(o.fixed[b].mul(sign));
            out.unknown[b] = out.unknown[b].add(o.unknown[b].mul(sign));
        }
        out
    }

    fn scale(self, k: Ratio) -> LinearDimension {
        let mut out = self;
        for b in 0..7 {
            out.fixed[b] = out.fixed[b].mul(k);
            out.unknown[b] = out.unknown[b].mul(k);
        }
        out
    }

    fn has_unknown(&self) -> bool {
        self.unknown.iter().any(|x| !x.is_zero())
    }

    fn is_exact(&self) -> bool {
        self.fixed.iter().chain(&self.unknown).all(|x| x.is_exact())
    }

    /// As text over the base units, `kg*m^-1*s^-2`, `m^(S-2)`, `1`.
    pub fn text(&self, symbol: &str) -> String {
        let factors: Vec<String> = (0..7)
            .filter(|&b| !self.fixed[b].is_zero() || !self.unknown[b].is_zero())
            .map(|b| {
                let base = Dimension::BASE_SYMBOLS[b];
                let (c, u) = (self.fixed[b], self.unknown[b]);
                if u.is_zero() {
                    if c == Ratio::ONE {
                        base.to_string()
                    } else if c.den() == 1 {
                        format!("{base}^{c}")
                    } else {
                        format!("{base}^({c})")
                    }
                } else {
                    let unknown = if u == Ratio::ONE {
                        symbol.to_string()
                    } else if u == Ratio::ONE.neg() {
                        format!("-{symbol}")
                    } else {
                        format!("{u}*{symbol}")
                    };
                    let constant = if c.is_zero() {
                        String::new()
                    } else if c.num() < 0 {
                        format!("-{}", c.neg())
                    } else {
                        format!("+{c}")
                    };
                    format!("{base}^({unknown}{constant})")
                }
            })
            .collect();
        if factors.is_empty() {
            "1".to_string()
        } else {
            factors.join("*")
        }
    }
}

/// The verdict of a homogeneity check (Sec. 8.1).
#[derive(Debug, Clone, PartialEq)]
pub struct Homogeneity {
    pub left: LinearDimension,
    pub right: LinearDimension,
    /// The unknown exponent symbol, if the formula has one.
    pub symbol: Option<String>,
    pub verdict: Verdict,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Both sides, and all terms of every sum, have one dimension (for the
    /// unknown exponent's value, if there is one).
    Homogeneous { exponent: Option<Ratio> },
    /// The unknown exponent drops out: any value of it works.
    AnyExponent,
    /// Not homogeneous, and no value of the unknown exponent makes it so;
    /// the first pair of dimensions that differ (boxed: they are large, and
    /// the other verdicts small).
    Not {
        first: Box<LinearDimension>,
        second: Box<LinearDimension>,
    },
}

#[derive(Debug, Clone, PartialEq)]
enum Token {
    Name(String),
    Number(f64),
    Op(char),
}

fn tokens(text: &str) -> Result<Vec<Token>, DimError> {
    let mut out = Vec::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(Token::Name(chars[start..i].iter().collect()));
        } else if c.is_ascii_digit() || c == '.' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            let number: String = chars[start..i].iter().collect();
            let value = crate::decimal::parse(&number).ok_or_else(|| DimError::Formula {
                message: message!(key::DIM_FORMULA_NUMBER, number.clone()),
            })?;
            out.push(Token::Number(value));
        } else if "=+-*/^()·×−".contains(c) {
            out.push(Token::Op(match c {
                '·' | '×' => '*',
                '−' => '-',
                other => other,
            }));
            i += 1;
        } else {
            return Err(DimError::Formula {
                message: message!(key::DIM_FORMULA_CHARACTER, c.to_string()),
            });
        }
    }
    Ok(out)
}

/// Recursive-descent reader of a formula's dimensions.
struct Reader<'a> {
    tokens: Vec<Token>,
    at: usize,
    variables: &'a [Variable],
    symbol: Option<String>,
    /// Pairs of dimensions that must be equal (terms of sums).
    equal: Vec<(LinearDimension, LinearDimension)>,
}

impl Reader<'_> {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.at)
    }

    fn eat(&mut self, op: char) -> bool {
        if self.peek() == Some(&Token::Op(op)) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    /// `what` is the key of the text naming what should come next.
    fn expected(&self, what: Key) -> DimError {
        let found: MessageArg = match self.peek() {
            None => Message::key(key::DIM_FORMULA_END).into(),
            Some(Token::Name(n)) => n.clone().into(),
            Some(Token::Number(x)) => (*x).into(),
            Some(Token::Op(c)) => c.to_string().into(),
        };
        DimError::Formula {
            message: message!(key::DIM_FORMULA_EXPECTED, Message::key(what), found),
        }
    }

    /// sum := ['-'] product (('+' | '-') product)*
    fn sum(&mut self) -> Result<LinearDimension, DimError> {
        self.eat('-');
        let first = self.product()?;
        while self.eat('+') || self.eat('-') {
            let next = self.product()?;
            self.equal.push((first, next));
        }
        Ok(first)
    }

    /// product := power (('*' | '/') power)*
    fn product(&mut self) -> Result<LinearDimension, DimError> {
        let mut value = self.power()?;
        loop {
            if self.eat('*') {
                value = value.combine(self.power()?, Ratio::ONE);
            } else if self.eat('/') {
                value = value.combine(self.power()?, Ratio::ONE.neg());
            } else {
                return Ok(value);
            }
        }
    }

    /// power := primary ['^' exponent]
    fn power(&mut self) -> Result<LinearDimension, DimError> {
        let base = self.primary()?;
        if !self.eat('^') {
            return Ok(base);
        }
        match self.exponent()? {
            Exponent::Known(k) => Ok(base.scale(k)),
            Exponent::Unknown(name) => {
                if base.has_unknown() {
                    return Err(DimError::Nonlinear { name });
                }
                self.note_symbol(&name)?;
                Ok(LinearDimension {
                    fixed: [Ratio::ZERO; 7],
                    unknown: base.fixed,
                })
            }
        }
    }

    fn note_symbol(&mut self, name: &str) -> Result<(), DimError> {
        match &self.symbol {
            Some(s) if s != name => Err(DimError::TwoUnknowns {
                first: s.clone(),
                second: name.to_string(),
            }),
            _ => {
                self.symbol = Some(name.to_string());
                Ok(())
            }
        }
    }

    /// exponent := ['-'] integer | name | '(' ['-'] integer ['/' integer] ')'
    fn exponent(&mut self) -> Result<Exponent, DimError> {
        let parenthesised = self.eat('(');
        let negative = self.eat('-');
        let value = match self.peek().cloned() {
            Some(Token::Number(x)) if x.fract() == 0.0 && x.abs() < 1e6 => {
                self.at += 1;
                let mut k = Ratio::int(x as i64);
                if parenthesised && self.eat('/') {
                    match self.peek().cloned() {
                        Some(Token::Number(y)) if y.fract() == 0.0 && y > 0.0 && y < 1e6 => {
                            self.at += 1;
                            k = k.div(Ratio::int(y as i64));
                        }
                        _ => return Err(self.expected(key::DIM_FORMULA_INTEGER)),
                    }
                }
                Exponent::Known(if negative { k.neg() } else { k })
            }
            Some(Token::Name(name))
                if !negative && !self.variables.iter().any(|v| v.name == name) =>
            {
                self.at += 1;
                Exponent::Unknown(name)
            }
            _ => return Err(self.expected(key::DIM_FORMULA_EXPONENT)),
        };
        if parenthesised && !self.eat(')') {
            return Err(self.expected(key::DIM_FORMULA_CLOSE));
        }
        Ok(value)
    }

    /// primary := name | number | '(' sum ')'
    fn primary(&mut self) -> Result<LinearDimension, DimError> {
        match self.peek().cloned() {
            Some(Token::Number(_)) => {
                self.at += 1;
                Ok(LinearDimension::NONE)
            }
            Some(Token::Name(name)) => {
                self.at += 1;
                let variable = self.variables.iter().find(|v| v.name == name);
                if variable.is_none() && self.eat('(') {
                    return self.function(name);
                }
                variable
                    .map(|v| LinearDimension::of(&v.dimension))
                    .ok_or(DimError::UnknownVariable { name })
            }
            Some(Token::Op('(')) => {
                self.at += 1;
                let inner = self.sum()?;
                if self.eat(')') {
                    Ok(inner)
                } else {
                    Err(self.expected(key::DIM_FORMULA_CLOSE))
                }
            }
            _ => Err(self.expected(key::DIM_FORMULA_OPERAND)),
        }
    }
}

/// The functions a formula may call. A square root halves the dimension;
/// every other function needs a pure number (Sec. 8.2: the arguments of sin,
/// exp, log … must be dimensionless) and gives one.
const FUNCTIONS: [&str; 14] = [
    "sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "exp", "ln",
    "log", "log10",
];

impl Reader<'_> {
    /// name '(' sum ')', the '(' already read.
    fn function(&mut self, name: String) -> Result<LinearDimension, DimError> {
        if !FUNCTIONS.contains(&name.as_str()) {
            return Err(DimError::UnknownFunction { name });
        }
        let argument = self.sum()?;
        if !self.eat(')') {
            return Err(self.expected(key::DIM_FORMULA_CLOSE));
        }
        if name == "sqrt" {
            return Ok(argument.scale(Ratio::new(1, 2)));
        }
        self.equal.push((argument, LinearDimension::NONE));
        Ok(LinearDimension::NONE)
    }
}

enum Exponent {
    Known(Ratio),
    Unknown(String),
}

/// Checks that `formula` (`left = right`, products, quotients, integer or
/// fractional powers, sums, at most one unknown exponent symbol) is
/// dimensionally homogeneous over `variables`, and solves for the unknown
/// exponent (8.1: `y = C*F*L^S/(E*J)` gives S = 3).
pub fn check_homogeneity(formula: &str, variables: &[Variable]) -> Result<Homogeneity, DimError> {
    let mut reader = Reader {
        tokens: tokens(formula)?,
        at: 0,
        variables,
        symbol: None,
        equal: Vec::new(),
    };
    let left = reader.sum()?;
    if !reader.eat('=') {
        return Err(reader.expected(key::DIM_FORMULA_EQUALS));
    }
    let right = reader.sum()?;
    if reader.peek().is_some() {
        return Err(reader.expected(key::DIM_FORMULA_END));
    }
    let mut equal = reader.equal;
    equal.insert(0, (left, right));
    if !equal.iter().all(|(a, b)| a.is_exact() && b.is_exact()) {
        return Err(DimError::FormulaTooLarge);
    }
    let verdict = solve(&equal, reader.symbol.is_some())?;
    Ok(Homogeneity {
        left,
        right,
        symbol: reader.symbol,
        verdict,
    })
}

/// Finds the one exponent value that makes every pair equal, if there is one;
/// `has_symbol`: the formula has an unknown exponent.
fn solve(
    pairs: &[(LinearDimension, LinearDimension)],
    has_symbol: bool,
) -> Result<Verdict, DimError> {
    let mut exponent: Option<Ratio> = None;
    let mut uses_unknown = false;
    for (a, b) in pairs {
        let difference = a.combine(*b, Ratio::ONE.neg());
        if !difference.is_exact() {
            return Err(DimError::FormulaTooLarge);
        }
        for base in 0..7 {
            let (c, u) = (difference.fixed[base], difference.unknown[base]);
            if u.is_zero() {
                if !c.is_zero() {
                    return Ok(Verdict::Not {
                        first: Box::new(*a),
                        second: Box::new(*b),
                    });
                }
                continue;
            }
            uses_unknown = true;
            let value = c.neg().div(u);
            if !value.is_exact() {
                return Err(DimError::FormulaTooLarge);
            }
            match exponent {
                Some(e) if e != value => {
                    return Ok(Verdict::Not {
                        first: Box::new(*a),
                        second: Box::new(*b),
                    })
                }
                _ => exponent = Some(value),
            }
        }
    }
    Ok(match (has_symbol, uses_unknown) {
        (true, false) => Verdict::AnyExponent,
        _ => Verdict::Homogeneous { exponent },
    })
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        DIM_BAD_ENTRY = "error.dim.bad_entry",
        DIM_BAD_NAME = "error.dim.bad_name",
        DIM_DEPENDENT_REPEATING = "error.dim.dependent_repeating",
        DIM_DUPLICATE = "error.dim.duplicate",
        DIM_FORMULA = "error.dim.formula",
        DIM_FORMULA_CHARACTER = "error.dim.formula.character",
        DIM_FORMULA_CLOSE = "error.dim.formula.close",
        DIM_FORMULA_END = "error.dim.formula.end",
        DIM_FORMULA_EQUALS = "error.dim.formula.equals",
        DIM_FORMULA_EXPECTED = "error.dim.formula.expected",
        DIM_FORMULA_EXPONENT = "error.dim.formula.exponent",
        DIM_FORMULA_FUNCTION = "error.dim.formula.function",
        DIM_FORMULA_INTEGER = "error.dim.formula.integer",
        DIM_FORMULA_NUMBER = "error.dim.formula.number",
        DIM_FORMULA_OPERAND = "error.dim.formula.operand",
        DIM_FORMULA_TOO_LARGE = "error.dim.formula.too_large",
        DIM_NONLINEAR = "error.dim.nonlinear",
        DIM_NO_VARIABLES = "error.dim.no_variables",
        DIM_TOO_FEW_REPEATING = "error.dim.too_few_repeating",
        DIM_TOO_LARGE = "error.dim.too_large",
        DIM_TOO_MANY_REPEATING = "error.dim.too_many_repeating",
        DIM_TWO_UNKNOWNS = "error.dim.two_unknowns",
        DIM_UNIT = "error.dim.unit",
        DIM_UNKNOWN_REPEATING = "error.dim.unknown_repeating",
        DIM_UNKNOWN_VARIABLE = "error.dim.unknown_variable",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const M: Dimension = Dimension::new(0, 1, 0, 0, 0, 0, 0);
    const V: Dimension = Dimension::new(0, 1, -1, 0, 0, 0, 0);
    const A: Dimension = Dimension::new(0, 1, -2, 0, 0, 0, 0);
    const S: Dimension = Dimension::new(0, 0, 1, 0, 0, 0, 0);

    #[test]
    fn falling_body_has_three_groups() {
        let names = ["y", "y0", "v0", "g", "t"];
        let g = pi_groups(&[M, M, V, A, S], None, &names).unwrap();
        assert_eq!(g.rank, 2);
        let texts: Vec<String> = g.groups.iter().map(|e| group_text(&names, e)).collect();
        assert_eq!(texts, ["y^-1*y0", "y*v0^-2*g", "y^-1*v0*t"]);
        assert_eq!(group_formula(&names, &g.groups[1]), "y·g/v₀²");
    }

    #[test]
    fn exponents_read_as_text() {
        let d = LinearDimension {
            fixed: [0, -1, 0, 0, 0, 0, 0].map(Ratio::int),
            unknown: [0, 1, 0, 0, 0, 0, 0].map(Ratio::int),
        };
        assert_eq!(d.text("S"), "m^(S-1)");
        assert_eq!(
            LinearDimension::of(&Dimension::new(1, -1, -2, 0, 0, 0, 0)).text("S"),
            "kg*m^-1*s^-2"
        );
    }
}
