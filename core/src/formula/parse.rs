//! Reading the formula notation (see [`crate::formula`]) into entries.
//!
//! The page parses a calculator's formulas when it opens; a source that does
//! not parse shows no formulas there, and fails the tests, which parse every
//! calculator's.

use super::{Cmp, Condition, Entry, Expr, Formula, Func, Item, ItemKind, Method, Op, Reason, Test};

/// Where and why a source does not parse (for the tests and contributors;
/// never shown on the page).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    /// Line of the source, from 1.
    pub line: usize,
    /// What the notation wanted there.
    pub expected: &'static str,
    /// The rest of the line where it went wrong.
    pub at: String,
}

/// The entries of a calculator's formula source.
pub fn parse(source: &'static str) -> Result<Vec<Entry>, ParseError> {
    let mut parser = Parser {
        src: source,
        pos: 0,
    };
    let mut entries = Vec::new();
    loop {
        parser.skip_blank_lines();
        if parser.at_end() {
            return Ok(entries);
        }
        entries.push(parser.entry()?);
    }
}

struct Parser {
    src: &'static str,
    pos: usize,
}

type Parsed<T> = Result<T, ParseError>;

fn is_name_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_' || c == '$' || is_greek(c)
}

fn is_name_char(c: char) -> bool {
    is_name_start(c) || c.is_ascii_digit()
}

fn is_greek(c: char) -> bool {
    ('\u{391}'..='\u{3c9}').contains(&c)
}

/// A word of a condition or a family: option ids such as `spring-friction`.
fn is_word_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '-' || c == '_'
}

impl Parser {
    fn rest(&self) -> &'static str {
        &self.src[self.pos..]
    }

    fn peek(&self) -> Option<char> {
        self.rest().chars().next()
    }

    fn at_end(&self) -> bool {
        self.pos >= self.src.len()
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += c.len_utf8();
        Some(c)
    }

    fn eat(&mut self, text: &str) -> bool {
        if self.rest().starts_with(text) {
            self.pos += text.len();
            true
        } else {
            false
        }
    }

    /// Spaces and tabs, and a line break before a line that continues the
    /// entry (one that does not begin with `(` or `#` and is not blank).
    fn skip_spaces(&mut self) {
        loop {
            while matches!(self.peek(), Some(' ' | '\t' | '\r')) {
                self.pos += 1;
            }
            if self.peek() != Some('\n') {
                return;
            }
            let next = self.src[self.pos + 1..].trim_start_matches([' ', '\t', '\r']);
            if next.is_empty() || next.starts_with(['(', '#', '\n']) {
                return;
            }
            self.pos += 1;
        }
    }

    fn skip_blank_lines(&mut self) {
        loop {
            self.skip_spaces();
            match self.peek() {
                Some('\n') => {
                    self.pos += 1;
                }
                Some('#') => {
                    while !matches!(self.peek(), None | Some('\n')) {
                        self.bump();
                    }
                }
                _ => return,
            }
        }
    }

    fn error<T>(&self, expected: &'static str) -> Parsed<T> {
        let line = self.src[..self.pos].matches('\n').count() + 1;
        let at = self.rest().lines().next().unwrap_or("").to_string();
        Err(ParseError { line, expected, at })
    }

    fn expect(&mut self, text: &'static str) -> Parsed<()> {
        self.skip_spaces();
        if self.eat(text) {
            Ok(())
        } else {
            self.error(text)
        }
    }

    /// The text up to (not including) `end`, on this line.
    fn until(&mut self, end: char, expected: &'static str) -> Parsed<&'static str> {
        let rest = self.rest();
        match rest.find([end, '\n']) {
            Some(n) if rest[n..].starts_with(end) => {
                self.pos += n + end.len_utf8();
                Ok(&rest[..n])
            }
            _ => self.error(expected),
        }
    }

    /// A word made of `is_word_char`s.
    fn word(&mut self) -> Option<&'static str> {
        let rest = self.rest();
        let n = rest.find(|c: char| !is_word_char(c)).unwrap_or(rest.len());
        (n > 0).then(|| {
            self.pos += n;
            &rest[..n]
        })
    }

    /// Whether the next word is `keyword` (followed by a space); eats it if so.
    fn keyword(&mut self, keyword: &str) -> bool {
        let rest = self.rest();
        if rest.starts_with(keyword) && rest[keyword.len()..].starts_with([' ', '\t']) {
            self.pos += keyword.len();
            true
        } else {
            false
        }
    }

    fn entry(&mut self) -> Parsed<Entry> {
        if !self.eat("(") {
            return self.error(
                "an entry beginning with its equation number in parentheses, `()` for none",
            );
        }
        let number = self.until(')', "`)` after the equation number")?.trim();
        self.skip_spaces();
        let when = if self.eat("[") {
            let condition = self.condition()?;
            self.expect("]")?;
            Some(condition)
        } else {
            None
        };
        let mut items = Vec::new();
        let mut comma = false;
        loop {
            self.skip_spaces();
            let kind = if self.eat("\"") {
                ItemKind::Text(self.until('"', "a closing `\"`")?)
            } else {
                ItemKind::Formula(self.formula()?)
            };
            items.push(Item { comma, kind });
            self.skip_spaces();
            match self.peek() {
                Some(';') => {
                    self.bump();
                    comma = true;
                }
                None | Some('\n') => {
                    return Ok(Entry {
                        number,
                        when,
                        items,
                    })
                }
                Some('"') => comma = false,
                Some(_)
                    if matches!(
                        items.last(),
                        Some(Item {
                            kind: ItemKind::Text(_),
                            ..
                        })
                    ) =>
                {
                    comma = false
                }
                Some(_) => return self.error("`;`, a word in quotes or the end of the line"),
            }
        }
    }

    fn formula(&mut self) -> Parsed<Formula> {
        let first = self.expr()?;
        let unit = if first.as_name().is_some() && self.eat("[") {
            Some(self.until(']', "`]` after the unit of a local")?.trim())
        } else {
            None
        };
        let mut sides = vec![first];
        loop {
            self.skip_spaces();
            if self.rest().starts_with("=") {
                self.bump();
                sides.push(self.expr()?);
            } else {
                break;
            }
        }
        if sides.len() < 2 {
            return self.error("`=`: a formula is a chain of equal sides");
        }
        let mut formula = Formula {
            sides,
            unit,
            condition: None,
            shown: false,
            family: Vec::new(),
            reason: None,
        };
        loop {
            self.skip_spaces();
            let shown = self.keyword("if");
            if shown || self.keyword("when") {
                if formula.condition.is_some() {
                    return self.error("one condition per formula (join tests with `and`)");
                }
                formula.condition = Some(self.condition()?);
                formula.shown = shown;
            } else if self.keyword("for") {
                self.expect("$")?;
                self.expect("=")?;
                formula.family = self.words()?;
            } else if self.eat("!") {
                self.skip_spaces();
                let word = self.word().unwrap_or("");
                let Some((_, method)) = Method::WORDS.iter().find(|(w, _)| *w == word) else {
                    return self.error(
                        "a reason: plot, implicit, ode, root, eigen, linear, parts or complex",
                    );
                };
                let mut gives = Vec::new();
                self.skip_spaces();
                if self.eat("->") {
                    loop {
                        self.skip_spaces();
                        match self.name() {
                            Some(name) => gives.push(name),
                            None => return self.error("the id of a result it gives"),
                        }
                        self.skip_spaces();
                        if !self.eat(",") {
                            break;
                        }
                    }
                }
                formula.reason = Some(Reason {
                    method: *method,
                    gives,
                });
            } else {
                return Ok(formula);
            }
        }
    }

    /// Words separated by `|`.
    fn words(&mut self) -> Parsed<Vec<&'static str>> {
        let mut words = Vec::new();
        loop {
            self.skip_spaces();
            match self.word() {
                Some(w) => words.push(w),
                None => return self.error("a word (an option id)"),
            }
            self.skip_spaces();
            if !self.eat("|") {
                return Ok(words);
            }
        }
    }

    fn condition(&mut self) -> Parsed<Condition> {
        let mut tests = vec![self.test()?];
        loop {
            self.skip_spaces();
            if self.keyword("and") {
                tests.push(self.test()?);
            } else {
                return Ok(Condition(tests));
            }
        }
    }

    fn test(&mut self) -> Parsed<Test> {
        let left = self.expr()?;
        self.skip_spaces();
        let op = if self.eat("<=") || self.eat("≤") {
            Cmp::Le
        } else if self.eat(">=") || self.eat("≥") {
            Cmp::Ge
        } else if self.eat("!=") || self.eat("≠") {
            Cmp::Ne
        } else if self.eat("<") {
            Cmp::Lt
        } else if self.eat(">") {
            Cmp::Gt
        } else if self.eat("=") {
            Cmp::Eq
        } else {
            return self.error("a comparison: = != < <= > >=");
        };
        self.skip_spaces();
        let is_word = self.peek().is_some_and(|c| c.is_ascii_alphabetic());
        match (left.as_name(), op) {
            (Some(name), Cmp::Eq | Cmp::Ne) if is_word => Ok(Test::Is {
                name,
                words: self.words()?,
                negated: op == Cmp::Ne,
            }),
            _ => Ok(Test::Compare {
                left,
                op,
                right: self.expr()?,
            }),
        }
    }

    fn name(&mut self) -> Option<&'static str> {
        let rest = self.rest();
        if !rest.chars().next().is_some_and(is_name_start) {
            return None;
        }
        let mut n = rest.find(|c: char| !is_name_char(c)).unwrap_or(rest.len());
        n += rest[n..].find(|c| c != '\'').unwrap_or(rest.len() - n);
        self.pos += n;
        Some(&rest[..n])
    }

    fn expr(&mut self) -> Parsed<Expr> {
        let mut left = self.term()?;
        loop {
            self.skip_spaces();
            let op = if self.eat("+") {
                Op::Add
            } else if self.rest().starts_with('-') && !self.rest().starts_with("->") {
                self.bump();
                Op::Sub
            } else {
                return Ok(left);
            };
            let right = self.term()?;
            left = Expr::Binary(op, Box::new(left), Box::new(right));
        }
    }

    fn term(&mut self) -> Parsed<Expr> {
        let mut left = self.unary()?;
        loop {
            self.skip_spaces();
            let op = if self.eat("*") {
                Op::Mul
            } else if self.eat("//") {
                Op::Slash
            } else if self.eat("/") {
                Op::Frac
            } else {
                return Ok(left);
            };
            let right = self.unary()?;
            left = Expr::Binary(op, Box::new(left), Box::new(right));
        }
    }

    fn unary(&mut self) -> Parsed<Expr> {
        self.skip_spaces();
        if self.rest().starts_with('-') && !self.rest().starts_with("->") {
            self.bump();
            return Ok(Expr::Neg(Box::new(self.unary()?)));
        }
        let base = self.primary()?;
        self.skip_spaces();
        if self.eat("^") {
            let exponent = self.unary()?;
            return Ok(Expr::Binary(Op::Pow, Box::new(base), Box::new(exponent)));
        }
        Ok(base)
    }

    fn primary(&mut self) -> Parsed<Expr> {
        self.skip_spaces();
        match self.peek() {
            Some('(') => {
                self.bump();
                let inner = self.expr()?;
                self.expect(")")?;
                Ok(inner)
            }
            Some('`') => {
                self.bump();
                Ok(Expr::Symbol(self.until('`', "a closing backquote")?))
            }
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some(c) if is_name_start(c) => {
                let name = self.name().unwrap_or("");
                if !self.eat("(") {
                    return Ok(Expr::Name(name));
                }
                let mut args = vec![self.expr()?];
                loop {
                    self.skip_spaces();
                    if self.eat(",") {
                        args.push(self.expr()?);
                    } else {
                        break;
                    }
                }
                self.expect(")")?;
                Ok(match Func::named(name) {
                    Some(func) => Expr::Call(func, args),
                    None => Expr::Apply(name, args),
                })
            }
            _ => self.error("a number, a name, `(` or `-`"),
        }
    }

    fn number(&mut self) -> Parsed<Expr> {
        let rest = self.rest();
        let bytes = rest.as_bytes();
        let digits = |mut i: usize| {
            while i < bytes.len() && bytes[i].is_ascii_digit() {
                i += 1;
            }
            i
        };
        let mut n = digits(0);
        if bytes.get(n) == Some(&b'.') {
            n = digits(n + 1);
        }
        if matches!(bytes.get(n), Some(b'e' | b'E')) {
            let sign = usize::from(matches!(bytes.get(n + 1), Some(b'+' | b'-')));
            if bytes.get(n + 1 + sign).is_some_and(u8::is_ascii_digit) {
                n = digits(n + 1 + sign);
            }
        }
        let text = &rest[..n];
        if crate::decimal::parse(text).is_none() {
            return self.error("a number");
        }
        self.pos += n;
        Ok(Expr::Number(text))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(source: &'static str) -> Entry {
        let mut entries = parse(source).unwrap();
        assert_eq!(entries.len(), 1);
        entries.remove(0)
    }

    #[test]
    fn an_entry_with_its_number_a_word_a_condition_and_a_continuation() {
        let e = one("(4.20*) [direction = vertical] \"falling:\"\n x_b = v0//omega\n  when h > 0\n  ; omega = sqrt(k//m)\n\n# a comment\n");
        assert_eq!(e.number, "4.20*");
        assert_eq!(e.items.len(), 3);
        assert_eq!(e.items[0].kind, ItemKind::Text("falling:"));
        assert!(!e.items[1].comma && e.items[2].comma);
        let f: Vec<_> = e.formulas().collect();
        assert!(f[0].condition.is_some() && !f[0].shown);
        assert_eq!(f[1].sides[0], Expr::Name("omega"));
        assert!(matches!(
            &e.when,
            Some(Condition(tests)) if tests == &[Test::Is { name: "direction", words: vec!["vertical"], negated: false }]
        ));
    }

    #[test]
    fn precedence_and_associativity() {
        let e = one("() y = -a^2*b/c - d//e^-f");
        let f = e.formulas().next().unwrap();
        let name = |n| Box::new(Expr::Name(n));
        let bin = |op, a, b| Box::new(Expr::Binary(op, a, b));
        let expected = Expr::Binary(
            Op::Sub,
            bin(
                Op::Frac,
                bin(
                    Op::Mul,
                    Box::new(Expr::Neg(bin(
                        Op::Pow,
                        name("a"),
                        Box::new(Expr::Number("2")),
                    ))),
                    name("b"),
                ),
                name("c"),
            ),
            bin(
                Op::Slash,
                name("d"),
                bin(Op::Pow, name("e"), Box::new(Expr::Neg(name("f")))),
            ),
        );
        assert_eq!(f.sides[1], expected);
    }

    #[test]
    fn families_reasons_locals_and_calls() {
        let e = one(
            "() x_s[mm] = m*g//k; `E_kin,v` = W0(x'') ! ode -> t_b, x_b; CFE_$ = 1 for $ = a|b-c",
        );
        let f: Vec<_> = e.formulas().collect();
        assert_eq!(f[0].unit, Some("mm"));
        assert_eq!(f[1].sides[0], Expr::Symbol("E_kin,v"));
        assert_eq!(f[1].sides[1], Expr::Call(Func::W0, vec![Expr::Name("x''")]));
        assert_eq!(
            f[1].reason,
            Some(Reason {
                method: Method::Ode,
                gives: vec!["t_b", "x_b"]
            })
        );
        assert_eq!(f[2].family, vec!["a", "b-c"]);
    }

    #[test]
    fn malformed_sources_say_where() {
        for (source, line) in [
            ("(1) a = ", 1),
            ("(1) a = b\nc = d", 2),
            ("(1) a b", 1),
            ("(1 a = b", 1),
            ("(1) a = (b", 1),
            ("(1) a = b ! guess", 1),
            ("(1) a = b when c ~ d", 1),
            ("(1) \"word", 1),
        ] {
            let error = parse(source).unwrap_err();
            assert_eq!(error.line, line, "{source}: {error:?}");
        }
    }
}
