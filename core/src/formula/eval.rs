//! Evaluating formulas with a calculator's validated inputs and its
//! results: what the page puts into the working, and what the tests compare
//! with the computed results.

use std::borrow::Cow;

use super::{constant, Condition, Entry, Expr, Formula, Func, Op, Test};
use crate::model::{Calculator, Computed, Input, OutValue, Output, Value, Values};
use crate::numerics::lambert_w::lambert_w0;

/// What a name of a formula stands for in one calculator.
#[derive(Clone, Copy)]
pub enum Source {
    /// A result (also where an input has the same id).
    Output(&'static Output),
    Input(&'static Input),
    /// A local of the entry, with the unit its value is shown in.
    Local(Option<&'static str>),
    /// `pi`, `g_n`: value and symbol.
    Constant(f64, &'static str),
    /// No value: a curve's variable, a derivative, a name not defined.
    Unknown,
}

/// What a formula gives in one state.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Its condition (or its entry's) does not hold.
    Skipped,
    /// It says why it cannot be evaluated.
    NotEvaluable,
    /// It should apply, but this name (in it or in its condition) has no value.
    Missing(String),
    /// The value of every side, in order.
    Sides(Vec<f64>),
}

/// A calculator's inputs and results, and the locals of the entry being
/// evaluated.
pub struct Context<'a> {
    pub calc: &'static Calculator,
    pub values: &'a Values,
    pub computed: &'a Computed,
    /// Name (with `$` replaced), value and unit of each local.
    locals: Vec<(String, f64, Option<&'static str>)>,
    /// The word of a family member being evaluated (replaces `$`).
    member: Option<&'static str>,
    /// The item of the list inputs being summed.
    index: Option<usize>,
}

impl<'a> Context<'a> {
    pub fn new(calc: &'static Calculator, values: &'a Values, computed: &'a Computed) -> Self {
        Context {
            calc,
            values,
            computed,
            locals: Vec::new(),
            member: None,
            index: None,
        }
    }

    /// A name with `$` replaced by the family member being evaluated.
    pub fn member_name(&self, name: &'static str) -> Cow<'static, str> {
        match self.member {
            Some(word) if name.contains('$') => Cow::Owned(name.replace('$', word)),
            _ => Cow::Borrowed(name),
        }
    }

    /// Makes `word` the family member that `$` stands for (`None`: none).
    pub fn set_member(&mut self, word: Option<&'static str>) {
        self.member = word;
    }

    /// This context at item `index` of the lists (a term of a sum).
    pub fn at_item(&self, index: usize) -> Context<'a> {
        Context {
            locals: self.locals.clone(),
            index: Some(index),
            ..*self
        }
    }

    /// What `name` stands for.
    pub fn source(&self, name: &'static str) -> Source {
        let id = self.member_name(name);
        match self.locals.iter().find(|(n, _, _)| *n == id) {
            Some((_, _, unit)) => Source::Local(*unit),
            None => self.global(&id),
        }
    }

    /// What `name` stands for, locals left out: a result where it has a
    /// value, else an input of that id, else the result.
    fn global(&self, name: &str) -> Source {
        let output = self.calc.outputs.iter().find(|o| o.id == name);
        if let Some(o) = output.filter(|o| self.computed.value(o.id).is_some()) {
            return Source::Output(o);
        }
        if let Some(i) = self.calc.inputs.iter().find(|i| i.id == name) {
            return Source::Input(i);
        }
        if let Some(o) = output {
            return Source::Output(o);
        }
        if let Some((value, symbol, _)) = constant(name) {
            return Source::Constant(value, symbol);
        }
        Source::Unknown
    }

    /// The value of `name` (an item of a list while summing); `None` where it
    /// has none (a result that does not apply, an inactive input, a curve's
    /// variable). A massive input is +∞.
    pub fn value(&self, name: &'static str) -> Option<f64> {
        let id = self.member_name(name);
        if let Some((_, v, _)) = self.locals.iter().find(|(n, _, _)| *n == id) {
            return Some(*v);
        }
        match self.global(&id) {
            Source::Output(o) => match self.computed.value(o.id)? {
                OutValue::Number(v) => Some(*v),
                OutValue::List(vs) => vs.get(self.index?).copied(),
                _ => None,
            },
            Source::Input(i) => match self.input(i)? {
                Value::Number(v) => Some(*v),
                Value::Massive => Some(f64::INFINITY),
                Value::List(vs) => vs.get(self.index?).copied(),
                _ => None,
            },
            Source::Constant(v, _) => Some(v),
            Source::Local(_) | Source::Unknown => None,
        }
    }

    fn input(&self, input: &'static Input) -> Option<&'a Value> {
        let values: &'a Values = self.values;
        values.get_value(input.id)
    }

    /// The list value of `name`, if it is a list input or result.
    pub fn list(&self, name: &'static str) -> Option<&'a [f64]> {
        let computed: &'a Computed = self.computed;
        match self.global(&self.member_name(name)) {
            Source::Output(o) => match computed.value(o.id)? {
                OutValue::List(vs) => Some(vs),
                _ => None,
            },
            Source::Input(i) => match self.input(i)? {
                Value::List(vs) => Some(vs),
                _ => None,
            },
            _ => None,
        }
    }

    /// The value of `e` in SI units; `None` where a name has no value or the
    /// value is not a number.
    pub fn eval(&self, e: &Expr) -> Option<f64> {
        let v = match e {
            Expr::Number(text) => crate::decimal::parse(text)?,
            Expr::Name(name) | Expr::Symbol(name) => self.value(name)?,
            Expr::Neg(a) => -self.eval(a)?,
            Expr::Binary(op, a, b) => {
                let (a, b) = (self.eval(a)?, self.eval(b)?);
                match op {
                    Op::Add => a + b,
                    Op::Sub => a - b,
                    Op::Mul => a * b,
                    Op::Frac | Op::Slash => a / b,
                    Op::Pow => power(a, b),
                }
            }
            Expr::Apply(name, args) => {
                // An item of a list input, from 1.
                let list = self.list(name)?;
                let n = self.eval(args.first()?)?;
                let n = (n >= 1.0 && n.fract() == 0.0).then_some(n as usize)?;
                *list.get(n - 1)?
            }
            Expr::Call(func, args) => self.call(*func, args)?,
        };
        // Infinite on the way is fine (atan(∞) = π/2); not a number is not.
        (!v.is_nan()).then_some(v)
    }

    fn call(&self, func: Func, args: &[Expr]) -> Option<f64> {
        if matches!(func, Func::Sum | Func::Len) {
            let n = self.length(args.first()?)?;
            if func == Func::Len {
                return Some(n as f64);
            }
            let mut sum = 0.0;
            for i in 0..n {
                sum += self.at_item(i).eval(&args[0])?;
            }
            return Some(sum);
        }
        let x = self.eval(args.first()?)?;
        Some(match func {
            Func::Sqrt => x.sqrt(),
            Func::Exp => x.exp(),
            Func::Ln => x.ln(),
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Tan => x.tan(),
            Func::Asin => x.asin(),
            Func::Acos => x.acos(),
            Func::Atan => x.atan(),
            Func::Atan2 => x.atan2(self.eval(args.get(1)?)?),
            Func::Sinh => x.sinh(),
            Func::Cosh => x.cosh(),
            Func::Tanh => x.tanh(),
            Func::Abs => x.abs(),
            Func::Min | Func::Max => {
                let mut m = x;
                for a in &args[1..] {
                    let v = self.eval(a)?;
                    m = if func == Func::Min {
                        m.min(v)
                    } else {
                        m.max(v)
                    };
                }
                m
            }
            Func::W0 => lambert_w0(x)?,
            // The integral of a curve: no value.
            Func::Int | Func::Sum | Func::Len => return None,
        })
    }

    /// The number of items of the lists in `e` (they must agree).
    pub fn length(&self, e: &Expr) -> Option<usize> {
        let mut n = None;
        let mut agree = true;
        e.visit(&mut |e| {
            if let Expr::Name(name) = e {
                if let Some(list) = self.list(name) {
                    agree &= n.is_none_or(|n| n == list.len());
                    n = Some(list.len());
                }
            }
        });
        n.filter(|_| agree)
    }

    /// Whether `condition` holds; `Err` names a name it tests that has no value.
    pub fn holds(&self, condition: &Condition) -> Result<bool, String> {
        for test in &condition.0 {
            if !self.test(test)? {
                return Ok(false);
            }
        }
        Ok(true)
    }

    fn test(&self, test: &Test) -> Result<bool, String> {
        match test {
            Test::Is {
                name,
                words,
                negated,
            } => {
                let missing = || self.member_name(name).into_owned();
                let is = |word: &str| -> Result<bool, String> {
                    Ok(match self.global(&self.member_name(name)) {
                        Source::Output(o) => match self.computed.value(o.id).ok_or_else(missing)? {
                            OutValue::Word(w) => *w == word,
                            OutValue::Bool(b) => word == if *b { "true" } else { "false" },
                            _ => return Err(missing()),
                        },
                        Source::Input(i) => match self.input(i).ok_or_else(missing)? {
                            Value::Choice(c) => *c == word,
                            Value::Massive => word == "inf",
                            Value::Number(_) => false,
                            _ => return Err(missing()),
                        },
                        _ => return Err(missing()),
                    })
                };
                let mut any = false;
                for word in words {
                    any |= is(word)?;
                }
                Ok(any != *negated)
            }
            Test::Compare { left, op, right } => {
                let side = |e: &Expr| self.eval(e).ok_or_else(|| first_missing(self, e));
                Ok(op.holds(side(left)?, side(right)?))
            }
        }
    }

    /// Begins the evaluation of `entry`: forgets the locals of any other and
    /// works out this one's. `Ok(false)` where its condition does not hold.
    pub fn enter(&mut self, entry: &Entry) -> Result<bool, String> {
        self.locals.clear();
        self.member = None;
        if let Some(when) = &entry.when {
            if !self.holds(when)? {
                return Ok(false);
            }
        }
        // Locals may be used before the formula that defines them: define
        // what can be defined until nothing more can.
        loop {
            let mut defined = false;
            for f in entry.formulas() {
                let Some(name) = self.defines(f) else {
                    continue;
                };
                if !f.family.is_empty() || matches!(self.source(name), Source::Local(_)) {
                    continue;
                }
                if let Some(condition) = &f.condition {
                    if self.holds(condition) != Ok(true) {
                        continue;
                    }
                }
                if let Some(v) = self.eval(&f.sides[1]) {
                    self.locals.push((name.to_string(), v, f.unit));
                    defined = true;
                }
            }
            if !defined {
                return Ok(true);
            }
        }
    }

    /// The local that `formula` defines: its first side is a name that is
    /// neither an id nor a constant, and it says no reason.
    pub fn defines(&self, formula: &Formula) -> Option<&'static str> {
        let name = formula.sides[0].as_name()?;
        let id = self.member_name(name);
        (formula.reason.is_none() && matches!(self.global(&id), Source::Unknown)).then_some(name)
    }

    /// Evaluates `formula` of the entry last [`enter`](Self::enter)ed, for
    /// the family member set by [`set_member`](Self::set_member).
    pub fn verdict(&mut self, formula: &Formula) -> Verdict {
        if formula.reason.is_some() {
            return Verdict::NotEvaluable;
        }
        if let Some(condition) = &formula.condition {
            match self.holds(condition) {
                Ok(true) => {}
                Ok(false) => return Verdict::Skipped,
                Err(name) => return Verdict::Missing(name),
            }
        }
        // A family member's local is its own.
        let local = self.defines(formula).filter(|_| self.member.is_some());
        if let Some(name) = local {
            let id = self.member_name(name).into_owned();
            self.locals.retain(|(n, _, _)| *n != id);
            if let Some(v) = self.eval(&formula.sides[1]) {
                self.locals.push((id, v, formula.unit));
            }
        }
        let mut sides = Vec::with_capacity(formula.sides.len());
        for side in &formula.sides {
            match self.eval(side).filter(|v| v.is_finite()) {
                Some(v) => sides.push(v),
                None => return Verdict::Missing(first_missing(self, side)),
            }
        }
        Verdict::Sides(sides)
    }
}

/// The first name in `e` without a value (for messages), or `e` itself.
fn first_missing(cx: &Context, e: &Expr) -> String {
    let mut found = None;
    e.visit(&mut |e| {
        if let Some(name) = e.as_name() {
            if found.is_none() && cx.value(name).is_none() && cx.list(name).is_none() {
                found = Some(cx.member_name(name).into_owned());
            }
        }
    });
    found.unwrap_or_else(|| "a value that is not a finite number".to_string())
}

/// `a^b`, exact for small whole exponents (x² is x·x, as the code writes it).
fn power(a: f64, b: f64) -> f64 {
    if b.fract() == 0.0 && b.abs() <= 16.0 {
        a.powi(b as i32)
    } else if b == 0.5 {
        a.sqrt()
    } else {
        a.powf(b)
    }
}
