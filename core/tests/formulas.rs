//! The formula shown is the formula computed: every formula of every
//! calculator (`Calculator::formulas`) parses and checks (names, options,
//! dimensions), and every formula that can be evaluated is evaluated at the
//! defaults and at every preset and agrees with the computed results to a
//! relative 1e-9. A formula that no state evaluates fails, as does one that
//! says it cannot be evaluated while it can.

use std::collections::BTreeMap;

use impacts_core::calculators::ALL;
use impacts_core::form::{collect_values, evaluate, from_preset_value, FieldState, Outcome};
use impacts_core::formula::check::problems;
use impacts_core::formula::eval::{Context, Verdict};
use impacts_core::formula::parse::parse;
use impacts_core::formula::{Entry, Expr, Formula, Func, Op};
use impacts_core::model::Calculator;

/// The defaults and every preset of `calc`, named.
fn states(calc: &Calculator) -> Vec<(String, Vec<FieldState>)> {
    let defaults: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
    let mut all = vec![("defaults".to_string(), defaults.clone())];
    for preset in calc.presets {
        let mut states = defaults.clone();
        for (id, text) in preset.pairs() {
            let n = calc.inputs.iter().position(|i| i.id == id).unwrap();
            states[n] = from_preset_value(&calc.inputs[n], text);
        }
        all.push((format!("preset {}", preset.id), states));
    }
    all
}

#[test]
fn every_calculator_s_formulas_parse_and_check() {
    let found: Vec<String> = ALL.iter().flat_map(|calc| problems(calc)).collect();
    assert!(found.is_empty(), "{}", found.join("\n"));
}

/// `e` with every term taken positive: the size of the terms that a sum
/// adds or cancels, against which a difference of two sides is rounding.
fn magnitude(e: &Expr) -> Expr {
    let abs = |e: Expr| Expr::Call(Func::Abs, vec![e]);
    match e {
        Expr::Number(_) | Expr::Name(_) | Expr::Symbol(_) | Expr::Apply(..) => abs(e.clone()),
        Expr::Neg(a) => magnitude(a),
        Expr::Binary(Op::Add | Op::Sub, a, b) => {
            Expr::Binary(Op::Add, Box::new(magnitude(a)), Box::new(magnitude(b)))
        }
        Expr::Binary(Op::Mul, a, b) => {
            Expr::Binary(Op::Mul, Box::new(magnitude(a)), Box::new(magnitude(b)))
        }
        Expr::Binary(Op::Frac | Op::Slash, a, b) => Expr::Binary(
            Op::Frac,
            Box::new(magnitude(a)),
            Box::new(abs(b.as_ref().clone())),
        ),
        Expr::Binary(Op::Pow, a, b) => Expr::Binary(
            Op::Pow,
            Box::new(magnitude(a)),
            Box::new(b.as_ref().clone()),
        ),
        Expr::Call(Func::Sum, args) => Expr::Call(Func::Sum, vec![magnitude(&args[0])]),
        Expr::Call(..) => abs(e.clone()),
    }
}

/// Whether two sides agree: to a relative 1e-9, or, where the terms of a
/// sum cancel (a result of zero), to rounding of the terms' size.
fn agree(a: f64, b: f64, size: f64) -> bool {
    let d = (a - b).abs();
    d <= 1e-9 * a.abs().max(b.abs()) || d <= 1e-12 * size
}

/// Where a formula stands: calculator, entry, formula, family member.
type Place = (&'static str, usize, usize, Option<&'static str>);

struct Tally {
    /// Evaluations per evaluable formula (0: never evaluated).
    evaluated: BTreeMap<Place, usize>,
    /// Formulas that say why they cannot be evaluated, and whether some
    /// state gave the results they name.
    not_evaluable: BTreeMap<Place, bool>,
    /// Of the evaluable ones, those that only define a local.
    definitions: usize,
    comparisons: usize,
    /// The largest relative difference of two sides, and where.
    worst: (f64, String),
    failures: Vec<String>,
}

fn members(f: &Formula) -> Vec<Option<&'static str>> {
    if f.family.is_empty() {
        vec![None]
    } else {
        f.family.iter().copied().map(Some).collect()
    }
}

fn run_entry(
    calc: &'static Calculator,
    n: usize,
    entry: &Entry,
    cx: &mut Context,
    what: &str,
    tally: &mut Tally,
) {
    match cx.enter(entry) {
        Ok(true) => {}
        Ok(false) => return,
        Err(name) => {
            tally.failures.push(format!(
                "{} ({}) at the {what}: its condition needs {name}, which has no value",
                calc.id, entry.number
            ));
            return;
        }
    }
    for (m, f) in entry.formulas().enumerate() {
        for member in members(f) {
            cx.set_member(member);
            let place = (calc.id, n, m, member);
            match cx.verdict(f) {
                Verdict::Skipped => {}
                Verdict::NotEvaluable => {
                    let applies = f
                        .condition
                        .as_ref()
                        .is_none_or(|c| cx.holds(c) == Ok(true));
                    let gives = f.reason.as_ref().map_or(&[][..], |r| &r.gives[..]);
                    let given = applies && gives.iter().all(|id| cx.computed.value(id).is_some());
                    *tally.not_evaluable.entry(place).or_default() |= given;
                }
                Verdict::Missing(name) => tally.failures.push(format!(
                    "{} ({}) at the {what}: {name} has no value, so the formula cannot apply here: give it a condition",
                    calc.id, entry.number
                )),
                Verdict::Sides(sides) => {
                    *tally.evaluated.entry(place).or_default() += 1;
                    let size = f
                        .sides
                        .iter()
                        .filter_map(|s| cx.eval(&magnitude(s)))
                        .fold(0.0, f64::max);
                    for (k, v) in sides.iter().enumerate().skip(1) {
                        tally.comparisons += 1;
                        let relative = (v - sides[0]).abs() / sides[0].abs().max(v.abs()).max(f64::MIN_POSITIVE);
                        if relative > tally.worst.0 {
                            tally.worst = (relative, format!("{} ({}) at the {what}", calc.id, entry.number));
                        }
                        if !agree(sides[0], *v, size) {
                            tally.failures.push(format!(
                                "{} ({}{}) at the {what}: side {} = {v:e} but side 1 = {:e} (relative {:.2e})",
                                calc.id,
                                entry.number,
                                member.map_or(String::new(), |m| format!(", {m}")),
                                k + 1,
                                sides[0],
                                (v - sides[0]).abs() / sides[0].abs().max(v.abs())
                            ));
                        }
                    }
                }
            }
        }
        cx.set_member(None);
    }
}

#[test]
fn every_formula_agrees_with_the_computation() {
    let mut tally = Tally {
        evaluated: BTreeMap::new(),
        not_evaluable: BTreeMap::new(),
        definitions: 0,
        comparisons: 0,
        worst: (0.0, String::new()),
        failures: Vec::new(),
    };
    let mut converted = 0;
    for calc in ALL.iter().copied() {
        let entries = parse(calc.formulas).expect("parses (see the test above)");
        if entries.is_empty() {
            continue;
        }
        converted += 1;
        // Every formula, evaluated or not yet.
        for (n, entry) in entries.iter().enumerate() {
            for (m, f) in entry.formulas().enumerate() {
                for member in members(f) {
                    let place = (calc.id, n, m, member);
                    if f.reason.is_some() {
                        tally.not_evaluable.entry(place).or_default();
                    } else {
                        tally.evaluated.entry(place).or_default();
                    }
                }
            }
        }
        for (what, states) in states(calc) {
            let Outcome::Computed(computed) = evaluate(calc, &states) else {
                tally
                    .failures
                    .push(format!("{} at the {what}: does not compute", calc.id));
                continue;
            };
            let values = collect_values(calc, &states).expect("valid");
            let mut cx = Context::new(calc, &values, &computed);
            for (n, entry) in entries.iter().enumerate() {
                run_entry(calc, n, entry, &mut cx, &what, &mut tally);
            }
        }
        // A formula that only defines a local is evaluated, but compares nothing.
        let cx_values = impacts_core::model::Values::default();
        let cx_computed = impacts_core::model::Computed::default();
        let cx = Context::new(calc, &cx_values, &cx_computed);
        for entry in &entries {
            tally.definitions += entry
                .formulas()
                .filter(|f| f.reason.is_none() && f.sides.len() == 2 && cx.defines(f).is_some())
                .map(|f| members(f).len())
                .sum::<usize>();
        }
    }
    for ((calc, n, m, member), count) in &tally.evaluated {
        if *count == 0 {
            tally.failures.push(format!(
                "{calc}: formula {} of entry {}{} is never evaluated: let a preset reach it, or say why it cannot be evaluated",
                m + 1,
                n + 1,
                member.map_or(String::new(), |w| format!(" ({w})"))
            ));
        }
    }
    for ((calc, n, m, _), given) in &tally.not_evaluable {
        if !given {
            tally.failures.push(format!(
                "{calc}: formula {} of entry {} (not evaluable) never applies with the results it names",
                m + 1,
                n + 1
            ));
        }
    }
    let evaluable = tally.evaluated.len();
    let evaluations: usize = tally.evaluated.values().sum();
    println!(
        "formulas of {converted} calculators: {evaluable} evaluable ({} checks against the results, {} definitions of locals), {} not evaluable; {evaluations} evaluations, {} comparisons, largest relative difference {:.1e} ({})",
        evaluable - tally.definitions,
        tally.definitions,
        tally.not_evaluable.len(),
        tally.comparisons,
        tally.worst.0,
        tally.worst.1
    );
    assert!(tally.failures.is_empty(), "{}", tally.failures.join("\n"));
    assert!(
        converted >= 10,
        "only {converted} calculators have formulas"
    );
}

#[test]
fn a_formula_that_disagrees_with_the_computation_is_found() {
    // spring-impact computes F_max = v0 √(m k); a panel claiming √(2 m k) v0 is caught.
    let calc = ALL
        .iter()
        .copied()
        .find(|c| c.id == "spring-impact")
        .unwrap();
    let (_, states) = states(calc).remove(0);
    let Outcome::Computed(computed) = evaluate(calc, &states) else {
        panic!()
    };
    let values = collect_values(calc, &states).unwrap();
    let mut cx = Context::new(calc, &values, &computed);
    let entries = parse("(2.30) F_max = v0*sqrt(2*m*k)\n() F_max = v0*sqrt(m*k)").unwrap();
    let verdicts: Vec<Verdict> = entries
        .iter()
        .map(|e| {
            cx.enter(e).unwrap();
            cx.verdict(e.formulas().next().unwrap())
        })
        .collect();
    let differ = |v: &Verdict| match v {
        Verdict::Sides(s) => !agree(s[0], s[1], 0.0),
        _ => panic!("{v:?}"),
    };
    assert!(differ(&verdicts[0]));
    assert!(!differ(&verdicts[1]));
}
