//! The sweep sampler: spacing, gaps where compute fails, a real calculator.

use impacts_core::calculators;
use impacts_core::explore::{spacing, sweep, Limit, RangeError, Scale, POINTS};
use impacts_core::form::{collect_values, FieldState};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

#[test]
fn linear_spacing_is_even_and_includes_both_ends() {
    let xs = spacing(1.0, 3.0, 5, Scale::Linear).unwrap();
    assert_eq!(xs, vec![1.0, 1.5, 2.0, 2.5, 3.0]);
    let down = spacing(3.0, -1.0, 3, Scale::Linear).unwrap();
    assert_eq!(down, vec![3.0, 1.0, -1.0]);
}

#[test]
fn log_spacing_has_a_constant_ratio() {
    let xs = spacing(1.0, 1000.0, 4, Scale::Log).unwrap();
    for (x, want) in xs.iter().zip([1.0, 10.0, 100.0, 1000.0]) {
        assert!(close(*x, want), "{x} vs {want}");
    }
    let xs = spacing(2.0, 50.0, POINTS, Scale::Log).unwrap();
    assert_eq!(xs.len(), POINTS);
    let ratio = xs[1] / xs[0];
    assert!(xs.windows(2).all(|w| close(w[1] / w[0], ratio)));
}

#[test]
fn bad_ranges_are_refused() {
    assert_eq!(spacing(2.0, 2.0, 10, Scale::Linear), Err(RangeError::Empty));
    assert_eq!(
        spacing(-1.0, 2.0, 10, Scale::Log),
        Err(RangeError::NotPositive)
    );
    assert_eq!(
        spacing(0.0, 2.0, 10, Scale::Log),
        Err(RangeError::NotPositive)
    );
    assert_eq!(
        spacing(f64::NAN, 2.0, 10, Scale::Linear),
        Err(RangeError::NotFinite)
    );
    assert!(spacing(-1.0, 2.0, 10, Scale::Linear).is_ok());
}

fn values_of(
    id: &str,
    set: &[(&str, &str)],
) -> (
    &'static impacts_core::model::Calculator,
    impacts_core::model::Values,
) {
    let calc = calculators::find(id).unwrap();
    let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
    for (input, text) in set {
        let n = calc.inputs.iter().position(|i| i.id == *input).unwrap();
        states[n] = impacts_core::form::from_preset_value(&calc.inputs[n], text);
    }
    (calc, collect_values(calc, &states).unwrap())
}

#[test]
fn spring_force_grows_as_the_root_of_the_stiffness() {
    // F_max = v0 √(k m): quadrupling k doubles the force.
    let (calc, values) = values_of("stopping", &[("case", "spring")]);
    let xs = spacing(100e3, 1600e3, 3, Scale::Log).unwrap();
    let s = sweep(calc, &values, "k", &xs, &["F_max"]).unwrap();
    let points = &s.curves[0].points;
    assert_eq!(points.len(), 3);
    assert!(close(points[1].1 / points[0].1, 2.0));
    assert!(close(points[2].1 / points[1].1, 2.0));
    assert!(s.limits.is_empty());
}

#[test]
fn points_outside_the_bounds_leave_a_gap_and_say_where_it_ends() {
    // k must be positive: the points at and below zero fail.
    let (calc, values) = values_of("stopping", &[("case", "spring")]);
    let xs = spacing(-400e3, 400e3, 9, Scale::Linear).unwrap();
    let s = sweep(calc, &values, "k", &xs, &["F_max"]).unwrap();
    assert_eq!(s.curves[0].points.len(), 4);
    assert!(s.curves[0]
        .points
        .iter()
        .all(|(x, y)| *x > 0.0 && y.is_finite()));
    match &s.limits[..] {
        [Limit::Below { x, message }] => {
            assert!(close(*x, 100e3));
            assert!(!message.key.as_str().is_empty());
        }
        other => panic!("limits {other:?}"),
    }
}

#[test]
fn a_descending_sweep_reports_the_same_side() {
    let (calc, values) = values_of("stopping", &[("case", "spring")]);
    let xs = spacing(400e3, -400e3, 9, Scale::Linear).unwrap();
    let s = sweep(calc, &values, "k", &xs, &["F_max"]).unwrap();
    assert!(matches!(&s.limits[..], [Limit::Below { x, .. }] if close(*x, 100e3)));
}

#[test]
fn the_quadratic_case_sweeps_r_with_one_ode_per_point() {
    let (calc, values) = values_of("stopping", &[("case", "spring-quadratic")]);
    let xs = spacing(0.1, 10.0, impacts_core::explore::POINTS, Scale::Log).unwrap();
    let s = sweep(calc, &values, "R", &xs, &["F_max", "x_b"]).unwrap();
    for curve in &s.curves {
        assert_eq!(curve.points.len(), POINTS, "{}", curve.output);
        assert!(curve.points.iter().all(|(_, y)| y.is_finite() && *y > 0.0));
    }
    // More quadratic resistance stops the body sooner.
    let x_max = &s.curves[1].points;
    assert!(x_max.last().unwrap().1 < x_max[0].1);
}

#[test]
fn absent_results_and_unknown_inputs() {
    let (calc, values) = values_of("stopping", &[("case", "spring")]);
    let xs = spacing(1e5, 2e5, 5, Scale::Linear).unwrap();
    let s = sweep(calc, &values, "k", &xs, &["no_such_result"]).unwrap();
    assert!(s.curves[0].points.is_empty());
    assert!(sweep(calc, &values, "case", &xs, &["F_max"]).is_none());
    assert!(sweep(calc, &values, "nope", &xs, &["F_max"]).is_none());
}
