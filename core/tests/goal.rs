//! Design by target: the search against closed forms, jumps and gaps, the
//! message data when nothing is found, the parsing of a goal, and a search
//! on every calculator.

use impacts_core::calculators::{self, ALL};
use impacts_core::explore::{sweepable_inputs, Limit, Scale};
use impacts_core::form::{collect_values, from_preset_value, is_active, FieldState};
use impacts_core::goal::{
    auto_scale, default_range, input_of, output_of, samples, search, target_of, targetable_outputs,
    Found, Goal, Requirement, RTOL,
};
use impacts_core::message::{Message, MessageArg};
use impacts_core::model::{CalcError, Calculator, Computed, Input, Output, Value, Values};
use impacts_core::units::{DecimalMark, Quantity, STANDARD_GRAVITY};

#[track_caller]
fn close(a: f64, b: f64, rtol: f64) {
    assert!(
        (a - b).abs() <= rtol * a.abs().max(b.abs()),
        "{a} vs {b} (relative {:e})",
        (a - b).abs() / a.abs().max(b.abs())
    );
}

/// Calculator `id` with its defaults and `set` (as typed, like a preset).
fn setup(id: &str, set: &[(&str, &str)]) -> (&'static Calculator, Values) {
    let calc = calculators::find(id).unwrap();
    let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
    for (input, text) in set {
        let n = calc.inputs.iter().position(|i| i.id == *input).unwrap();
        states[n] = from_preset_value(&calc.inputs[n], text);
    }
    (calc, collect_values(calc, &states).unwrap())
}

/// Searches `output` `op` `target` (SI) over `input` in its default range.
fn find(
    calc: &'static Calculator,
    values: &Values,
    output: &str,
    requirement: Requirement,
    target: f64,
    input: &str,
) -> (Found, (f64, f64)) {
    let goal = Goal {
        output: output_of(calc, output).unwrap(),
        requirement,
        target,
        input: input_of(calc, input).unwrap(),
    };
    let range = default_range(goal.input, values.num(goal.input.id).ok());
    let xs = samples(range.0, range.1, auto_scale(range.0, range.1)).unwrap();
    (search(calc, values, &goal, &xs), range)
}

fn speed(km_h: f64) -> f64 {
    km_h / 3.6
}

#[test]
fn spring_impact_stiffness_for_a_given_deceleration() {
    // a_max = v0 √(k/m), so k = m (a_max/v0)².
    let (calc, values) = setup("spring-impact", &[]);
    let (m, v0, a) = (1000.0, speed(10.0), 10.0 * STANDARD_GRAVITY);
    let (found, range) = find(calc, &values, "a_max", Requirement::Equals, a, "k");
    // The default range: a tenth to ten times the 500 N/mm, logarithmic.
    close(range.0, 50e3, 1e-12);
    close(range.1, 5e6, 1e-12);
    assert_eq!(found.roots.len(), 1, "{found:?}");
    close(found.roots[0], m * (a / v0).powi(2), 1e-9);
    assert!(found.jumps.is_empty() && found.gaps.is_empty());
    assert!(found.intervals.is_empty());
    assert_eq!(found.points.len(), 200);
    // 200 samples and a Brent refinement (with its continuity check).
    assert!(found.evaluations < 260, "{} evaluations", found.evaluations);
}

#[test]
fn spring_impact_stiffness_for_a_stroke_at_most_a_limit() {
    // x_b = v0 √(m/k) ≤ L holds for k ≥ m v0²/L², up to the end of the range.
    let (calc, values) = setup("spring-impact", &[]);
    let (m, v0, limit) = (1000.0, speed(10.0), 0.1);
    let k_min = m * v0 * v0 / (limit * limit);
    let (found, range) = find(calc, &values, "x_b", Requirement::AtMost, limit, "k");
    assert_eq!(found.intervals.len(), 1, "{found:?}");
    let (from, to) = found.intervals[0];
    close(from, k_min, 1e-9);
    assert_eq!(to, range.1);
    assert_eq!(found.roots.len(), 1);
    close(found.roots[0], k_min, 1e-9);
    // At least: the complement, from the start of the range.
    let (found, range) = find(calc, &values, "x_b", Requirement::AtLeast, limit, "k");
    assert_eq!(found.intervals.len(), 1);
    assert_eq!(found.intervals[0].0, range.0);
    close(found.intervals[0].1, k_min, 1e-9);
}

#[test]
fn forced_vibration_both_frequencies_where_the_amplification_is_two() {
    // ξ(η) = 1/√((1 − η²)² + (2δη)²) = 2: with u = η²,
    // u² − (2 − 4δ²) u + 3/4 = 0, one root below resonance and one above.
    let (calc, values) = setup("forced-vibration", &[]);
    let (m, k, b) = (100.0_f64, 100e3_f64, 632.5_f64);
    let omega = (k / m).sqrt();
    let delta = b / (2.0 * (k * m).sqrt());
    let p = 1.0 - 2.0 * delta * delta;
    let roots: Vec<f64> = [-1.0, 1.0]
        .iter()
        .map(|s: &f64| omega * (p + s * (p * p - 0.75).sqrt()).sqrt())
        .collect();
    let (found, _) = find(calc, &values, "xi", Requirement::Equals, 2.0, "Omega");
    assert_eq!(found.roots.len(), 2, "{found:?}");
    for (got, want) in found.roots.iter().zip(&roots) {
        close(*got, *want, 1e-9);
    }
    // Where ξ ≥ 2: between the two.
    let (found, _) = find(calc, &values, "xi", Requirement::AtLeast, 2.0, "Omega");
    assert_eq!(found.intervals.len(), 1);
    close(found.intervals[0].0, roots[0], 1e-9);
    close(found.intervals[0].1, roots[1], 1e-9);
    // Where ξ ≤ 2: below and above it.
    let (found, range) = find(calc, &values, "xi", Requirement::AtMost, 2.0, "Omega");
    assert_eq!(found.intervals.len(), 2);
    assert_eq!(found.intervals[0].0, range.0);
    close(found.intervals[0].1, roots[0], 1e-9);
    close(found.intervals[1].0, roots[1], 1e-9);
    assert_eq!(found.intervals[1].1, range.1);
}

#[test]
fn collision_restitution_that_dissipates_a_given_energy() {
    // W = ½ μ (1 − e²) (v10 − v20)², μ = m1 m2/(m1 + m2) = 0.5 kg here.
    let (calc, values) = setup("collision", &[]);
    let w = 0.1_f64;
    let e = (1.0 - 2.0 * w / (0.5 * 1.0)).sqrt();
    let (found, range) = find(calc, &values, "W", Requirement::Equals, w, "e");
    // e = 1 by default: a tenth of it up to its bound 1, linear (one decade).
    assert_eq!(range, (0.1, 1.0));
    assert_eq!(found.roots.len(), 1, "{found:?}");
    close(found.roots[0], e, 1e-9);
}

#[test]
fn a_pole_is_a_jump_not_a_root() {
    // A shaft's whirl δ = e η²/(1 − η²) runs to +∞ below the critical speed
    // Ω_c = √(k/m) and comes back from −∞ above it: δ = 1 mm is met once,
    // at η² = δ/(e + δ), and the change of side at Ω_c is a jump.
    let (calc, values) = setup("shaft", &[]);
    let (m, k, e) = (20.0_f64, 2e6_f64, 1e-4_f64);
    let critical = (k / m).sqrt();
    let target = 1e-3;
    let (found, _) = find(calc, &values, "delta", Requirement::Equals, target, "Omega");
    assert_eq!(found.roots.len(), 1, "{found:?}");
    close(
        found.roots[0],
        critical * (target / (e + target)).sqrt(),
        1e-9,
    );
    assert_eq!(found.jumps.len(), 1);
    let jump = found.jumps[0];
    close(jump.x, critical, 1e-9);
    assert!(jump.before > 1e3 * target && jump.after < 0.0, "{jump:?}");
    // At most 1 mm: below the root, and above the pole (a jump ends and
    // starts an interval, with no root there).
    let (found, range) = find(calc, &values, "delta", Requirement::AtMost, target, "Omega");
    assert_eq!(found.intervals.len(), 2, "{found:?}");
    assert_eq!(found.intervals[0].0, range.0);
    close(found.intervals[0].1, found.roots[0], 1e-15);
    close(found.intervals[1].0, critical, 1e-9);
    assert_eq!(found.intervals[1].1, range.1);
}

#[test]
fn a_step_is_a_jump_not_a_root() {
    // Unloading at t_hold drops the strain by σ0/E at once: a level between
    // the strains either side of the step is crossed by the creep before it
    // (a root) and by the step (a jump), never at t_hold by a root.
    let (calc, values) = setup("viscoelastic", &[]);
    let t_hold = values.num("t_hold").unwrap();
    let at = |t: f64| {
        let mut v = values.clone();
        v.insert("t", impacts_core::model::Value::Number(t));
        match (calc.compute)(&v).unwrap().value("eps_at") {
            Some(impacts_core::model::OutValue::Number(y)) => *y,
            other => panic!("{other:?}"),
        }
    };
    let (before, after) = (at(t_hold * (1.0 - 1e-9)), at(t_hold * (1.0 + 1e-9)));
    assert!(after < before);
    let target = 0.5 * (before + after);
    let (found, _) = find(calc, &values, "eps_at", Requirement::Equals, target, "t");
    assert_eq!(found.jumps.len(), 1, "{found:?}");
    close(found.jumps[0].x, t_hold, 1e-9);
    close(found.jumps[0].before, before, 1e-6);
    close(found.jumps[0].after, after, 1e-6);
    assert!(found
        .roots
        .iter()
        .all(|x| (x - t_hold).abs() > 1e-3 * t_hold));
    for x in &found.roots {
        close(at(*x), target, 1e-8);
    }
}

#[test]
fn no_value_in_the_range_says_where_the_result_is_least_and_greatest() {
    // a_max = v0 √(k/m) grows with k: over 50…5000 N/mm it stays far
    // below 1000 g, least at the start of the range, greatest at its end.
    let (calc, values) = setup("spring-impact", &[]);
    let (m, v0) = (1000.0, speed(10.0));
    let a = |k: f64| v0 * (k / m).sqrt();
    let goal = Goal {
        output: output_of(calc, "a_max").unwrap(),
        requirement: Requirement::Equals,
        target: 1000.0 * STANDARD_GRAVITY,
        input: input_of(calc, "k").unwrap(),
    };
    let (found, _) = find(
        calc,
        &values,
        "a_max",
        Requirement::Equals,
        goal.target,
        "k",
    );
    assert!(found.roots.is_empty() && !found.any(Requirement::Equals));
    let (x_low, low) = found.least.unwrap();
    let (x_high, high) = found.greatest.unwrap();
    close(x_low, 50e3, 1e-12);
    close(low, a(50e3), 1e-12);
    close(x_high, 5e6, 1e-12);
    close(high, a(5e6), 1e-12);
    let message = found.nothing_found(&goal, "N/mm", "g").unwrap();
    assert_eq!(message.key, "goal.none");
    let measure = |n: usize| match message.args[n] {
        MessageArg::Measure { value, unit } => (value, unit),
        ref other => panic!("{other:?}"),
    };
    assert_eq!(message.args[0], MessageArg::Name("k"));
    assert_eq!(message.args[1], MessageArg::Name("a_max"));
    assert_eq!(message.args[2], MessageArg::Name("="));
    close(measure(3).0, 1000.0, 1e-12);
    close(measure(4).0, a(50e3) / STANDARD_GRAVITY, 1e-12);
    assert_eq!(measure(5), (50.0, "N/mm"));
    close(measure(6).0, a(5e6) / STANDARD_GRAVITY, 1e-12);
    close(measure(7).0, 5000.0, 1e-12);
    // An inequality that holds nowhere says the same.
    let (found, _) = find(
        calc,
        &values,
        "a_max",
        Requirement::AtLeast,
        goal.target,
        "k",
    );
    assert!(found.intervals.is_empty());
    let goal = Goal {
        requirement: Requirement::AtLeast,
        ..goal
    };
    assert_eq!(
        found.nothing_found(&goal, "N/mm", "g").unwrap().key,
        "goal.none"
    );
}

#[test]
fn points_that_do_not_compute_are_skipped_and_never_bracket_a_root() {
    // k over −400…400 kN/m: k ≤ 0 is refused. F_max = v0 √(k m) equals
    // 10 kN at one k, found on the valid side; the limit is reported.
    let (calc, values) = setup("spring-impact", &[]);
    let goal = Goal {
        output: output_of(calc, "F_max").unwrap(),
        requirement: Requirement::Equals,
        target: 10e3,
        input: input_of(calc, "k").unwrap(),
    };
    let xs = samples(-400e3, 400e3, Scale::Linear).unwrap();
    let found = search(calc, &values, &goal, &xs);
    let (m, v0) = (1000.0, speed(10.0));
    assert_eq!(found.roots.len(), 1);
    close(found.roots[0], (10e3 / v0).powi(2) / m, 1e-9);
    assert!(matches!(found.limits[..], [Limit::Below { .. }]));
    assert!(found.points.iter().all(|(x, _)| *x > 0.0));
}

/// y = x, refused between 0.4 and 0.6.
static GAPPED: Calculator = Calculator {
    id: "gapped",
    chapter: 2,
    section: "",
    formulas: "",
    inputs: &[Input::number("x", "x", Quantity::Dimensionless, "0.5", "")],
    outputs: &[Output::number("y", "y", Quantity::Dimensionless, "")],
    plots: &[],
    presets: &[],
    compute: gapped,
};

fn gapped(values: &Values) -> Result<Computed, CalcError> {
    let x = values.num("x")?;
    if x > 0.4 && x < 0.6 {
        return Err(CalcError::new(Some("x"), Message::key(KEY)));
    }
    let mut out = Computed::default();
    out.num("y", x);
    Ok(out)
}

const KEY: impacts_core::message::Key = impacts_core::message::Key::declared("test.refused");

#[test]
fn a_change_of_side_across_refused_points_is_a_gap_not_a_root() {
    let mut values = Values::default();
    values.insert("x", Value::Number(0.5));
    let goal = |requirement, target| Goal {
        output: &GAPPED.outputs[0],
        requirement,
        target,
        input: &GAPPED.inputs[0],
    };
    let xs = samples(0.0, 1.0, Scale::Linear).unwrap();
    let found = search(&GAPPED, &values, &goal(Requirement::Equals, 0.5), &xs);
    assert!(found.roots.is_empty(), "{found:?}");
    assert_eq!(found.gaps.len(), 1);
    let (a, b) = found.gaps[0];
    assert!(
        (0.39..=0.4).contains(&a) && (0.6..0.61).contains(&b),
        "{a} {b}"
    );
    assert!(matches!(found.limits[..], [Limit::Between { .. }]));
    // Elsewhere the roots are found as usual.
    let found = search(&GAPPED, &values, &goal(Requirement::Equals, 0.25), &xs);
    assert_eq!(found.roots.len(), 1);
    close(found.roots[0], 0.25, 1e-10);
    // An inequality stops at the gap: y ≤ 0.5 up to the last point before it.
    let found = search(&GAPPED, &values, &goal(Requirement::AtMost, 0.5), &xs);
    assert_eq!(found.intervals, vec![(0.0, a)]);
    // y ≥ 0.3: from the root to the gap, and again after it.
    let found = search(&GAPPED, &values, &goal(Requirement::AtLeast, 0.3), &xs);
    assert_eq!(found.intervals.len(), 2, "{found:?}");
    close(found.intervals[0].0, 0.3, 1e-10);
    assert_eq!(found.intervals[0].1, a);
    assert_eq!(found.intervals[1], (b, 1.0));
}

#[test]
fn the_default_range_keeps_within_the_bounds() {
    let (calc, _) = setup("collision", &[]);
    let e = input_of(calc, "e").unwrap();
    assert_eq!(default_range(e, Some(0.5)), (0.05, 1.0));
    // v20 = 0 takes any sign: ±10 display units.
    let v20 = input_of(calc, "v20").unwrap();
    assert_eq!(default_range(v20, Some(0.0)), (-10.0, 10.0));
    let v10 = input_of(calc, "v10").unwrap();
    assert_eq!(default_range(v10, Some(-2.0)), (-20.0, -0.2));
    // A non-negative input at zero: from zero.
    let (calc, _) = setup("spring-impact", &[]);
    let h = input_of(calc, "h").unwrap();
    assert_eq!(default_range(h, Some(0.0)), (0.0, 10.0));
    // Just inside an exclusive bound.
    let k = input_of(calc, "k").unwrap();
    let (from, _) = default_range(k, None);
    assert!(from > 0.0 && from < 1.0, "{from}");
}

#[test]
fn goals_are_read_or_refused_with_a_reason() {
    let calc = calculators::find("spring-impact").unwrap();
    let a_max = output_of(calc, "a_max").unwrap();
    close(
        target_of(a_max, "10 g", "m/s²", DecimalMark::Point).unwrap(),
        10.0 * STANDARD_GRAVITY,
        1e-15,
    );
    close(
        target_of(a_max, "98,0665", "m/s²", DecimalMark::Comma).unwrap(),
        10.0 * STANDARD_GRAVITY,
        1e-15,
    );
    let x_b = output_of(calc, "x_b").unwrap();
    close(
        target_of(x_b, "100", "mm", DecimalMark::Point).unwrap(),
        0.1,
        1e-15,
    );
    for bad in ["abc", "10 kg", "", "10 mm/s"] {
        let e = target_of(x_b, bad, "mm", DecimalMark::Point).unwrap_err();
        assert!(e.key.as_str().starts_with("goal.error."), "{bad}: {e}");
    }
    assert_eq!(
        output_of(calc, "nope").err().unwrap().key,
        "goal.error.output_unknown"
    );
    assert_eq!(
        input_of(calc, "direction").err().unwrap().key,
        "goal.error.input_kind"
    );
    assert_eq!(
        input_of(calc, "nope").err().unwrap().key,
        "goal.error.input_unknown"
    );
    let stopping = calculators::find("stopping").unwrap();
    assert_eq!(
        output_of(stopping, "rebounds").err().unwrap().key,
        "goal.error.output_kind"
    );
}

/// The first numeric result and the first active numeric input of every
/// calculator: a search for the current value of the result (met at the
/// current input, unless the result does not depend on it) never panics,
/// and what it finds is ordered and within the range.
#[test]
fn a_search_runs_on_every_calculator() {
    let (mut searched, mut met) = (0, 0);
    for calc in ALL {
        let states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
        let values = collect_values(calc, &states).unwrap();
        let (Some(output), Some(input)) = (
            targetable_outputs(calc).next(),
            sweepable_inputs(calc).find(|i| is_active(calc, i, &states)),
        ) else {
            continue;
        };
        let computed = (calc.compute)(&values).unwrap();
        let target = match computed.value(output.id) {
            Some(impacts_core::model::OutValue::Number(y)) => *y,
            _ => 1.0,
        };
        for requirement in [
            Requirement::Equals,
            Requirement::AtMost,
            Requirement::AtLeast,
        ] {
            let goal = Goal {
                output,
                requirement,
                target,
                input,
            };
            let range = default_range(input, values.num(input.id).ok());
            let xs = samples(range.0, range.1, auto_scale(range.0, range.1)).unwrap();
            let found = search(calc, &values, &goal, &xs);
            let (lo, hi) = (range.0.min(range.1), range.0.max(range.1));
            let inside = |x: f64| x >= lo && x <= hi;
            assert!(
                found.roots.windows(2).all(|w| w[0] < w[1])
                    && found.roots.iter().all(|x| inside(*x)),
                "{} {}: {:?}",
                calc.id,
                input.id,
                found.roots
            );
            assert!(found
                .intervals
                .iter()
                .all(|(a, b)| a <= b && inside(*a) && inside(*b)));
            assert!(found.intervals.windows(2).all(|w| w[0].1 <= w[1].0));
            if found.any(requirement) {
                assert!(found.nothing_found(&goal, "", "").is_none());
            } else {
                assert!(found.nothing_found(&goal, "", "").is_some());
            }
            // The current value meets its own target where the result
            // depends on the input.
            let current = values.num(input.id).unwrap();
            let moves = found
                .points
                .iter()
                .any(|(_, y)| (y - target).abs() > 1e-6 * target.abs());
            if requirement == Requirement::Equals && moves && inside(current) {
                met += 1;
                assert!(
                    found
                        .roots
                        .iter()
                        .any(|x| (x - current).abs() <= 1e3 * RTOL * current.abs().max(hi.abs()))
                        || !found.jumps.is_empty()
                        || !found.gaps.is_empty(),
                    "{}: {} = {target} at {} = {current}: {found:?}",
                    calc.id,
                    output.id,
                    input.id
                );
            }
        }
        searched += 1;
    }
    eprintln!("{searched} calculators searched, {met} met at the current value");
    assert!(
        searched >= 38 && met >= 30,
        "{searched} calculators searched, {met} met"
    );
}
