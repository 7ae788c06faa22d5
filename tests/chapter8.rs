//! Chapter 8: dimensional analysis and similarity. Exact algebra checked
//! against the book's examples and randomised dimension matrices; similarity
//! numbers and scale factors against hand calculation.

use impacts::calculators::ALL;
use impacts::form::{evaluate, from_preset_value, FieldState, Outcome};
use impacts::model::{Calculator, Computed, OutValue};
use impacts::physics::similarity::{regime, scale, value, Law, Number, Quantities};

fn calc(id: &str) -> &'static Calculator {
    ALL.iter().copied().find(|c| c.id == id).unwrap()
}

/// Evaluates calculator `id` with some inputs (preset text form) set.
fn run(id: &str, inputs: &[(&str, &str)]) -> Outcome {
    let calc = calc(id);
    let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
    for (input, text) in inputs {
        let n = calc.inputs.iter().position(|i| i.id == *input).unwrap();
        states[n] = from_preset_value(&calc.inputs[n], text);
    }
    evaluate(calc, &states)
}

fn computed(id: &str, inputs: &[(&str, &str)]) -> Computed {
    match run(id, inputs) {
        Outcome::Computed(c) => c,
        other => panic!("{id} {inputs:?}: {other:?}"),
    }
}

fn preset(id: &str, preset: &str) -> Computed {
    let values = calc(id).presets.iter().find(|p| p.id == preset).unwrap().values;
    computed(id, values)
}

fn num(c: &Computed, id: &str) -> f64 {
    match c.value(id) {
        Some(OutValue::Number(v)) => *v,
        other => panic!("{id}: {other:?}"),
    }
}

fn word(c: &Computed, id: &str) -> &'static str {
    match c.value(id) {
        Some(OutValue::Word(w)) => w,
        other => panic!("{id}: {other:?}"),
    }
}

#[test]
fn similarity_numbers_by_hand() {
    let q = Quantities {
        u: 2.0,
        d: 0.1,
        nu: 1e-6,
        g: 9.81,
        dp: 5000.0,
        rho: 1000.0,
        alpha: 50.0,
        lambda: 0.025,
        a: 2e-5,
        tau: 30.0,
        t: 1e-3,
    };
    let cases = [
        (Number::Reynolds, 2.0 * 0.1 / 1e-6),
        (Number::Froude, 4.0 / (9.81 * 0.1)),
        (Number::Euler, 5000.0 / (1000.0 * 4.0)),
        (Number::Galilei, 9.81 * 1e-3 / 1e-12),
        (Number::Nusselt, 50.0 * 0.1 / 0.025),
        (Number::Peclet, 2.0 * 0.1 / 2e-5),
        (Number::Prandtl, 1e-6 / 2e-5),
        (Number::Stokes, 2.0 * 1e-3 / 0.1),
        (Number::Fourier, 2e-5 * 30.0 / 0.01),
    ];
    for (number, expected) in cases {
        let got = value(number, &q).unwrap();
        assert!(((got - expected) / expected).abs() < 1e-12, "{number:?}: {got} vs {expected}");
    }
    assert_eq!(regime(Number::Reynolds, 1000.0), Some("laminar"));
    assert_eq!(regime(Number::Reynolds, 3000.0), Some("transitional"));
    assert_eq!(regime(Number::Reynolds, 5000.0), Some("turbulent"));
    assert_eq!(regime(Number::Froude, 0.5), Some("subcritical"));
    assert_eq!(regime(Number::Euler, 0.5), None);
}

#[test]
fn similarity_calculator_presets() {
    let pipe = preset("similarity", "water-pipe");
    assert!((num(&pipe, "value") - 5e4).abs() < 1e-6);
    assert_eq!(word(&pipe, "regime"), "turbulent");
    let laminar = computed("similarity", &[("number", "Re"), ("u", "0.02")]);
    assert!((num(&laminar, "value") - 1000.0).abs() < 1e-9);
    assert_eq!(word(&laminar, "regime"), "laminar");
    let water = preset("similarity", "water-prandtl");
    assert!((num(&water, "value") - 1.0 / 0.143).abs() < 1e-9);
    assert_eq!(word(&water, "regime"), "water_like");
    // A quantity of another number does not matter.
    let euler = computed("similarity", &[("number", "Eu"), ("u", "2"), ("dp", "8"), ("rho", "1000"), ("nu", "-1")]);
    assert!((num(&euler, "value") - 2.0).abs() < 1e-12);
    assert!(matches!(run("similarity", &[("number", "Re"), ("nu", "0")]), Outcome::Invalid(_)));
}

#[test]
fn scaling_laws() {
    // Eq. (8.10): the same strain rate needs v_m/v_p = L_m/L_p.
    let k = scale(20.0, 1.0, Law::StrainRate).unwrap();
    assert!((k.velocity - 0.05).abs() < 1e-15);
    assert!((k.time - 1.0).abs() < 1e-15);
    let k = scale(100.0, 4.0, Law::Froude).unwrap();
    assert!((k.velocity - 0.2).abs() < 1e-15 && (k.acceleration - 1.0).abs() < 1e-15);
    assert!((k.force - 0.04f64.powi(3)).abs() < 1e-15);
    let k = scale(10.0, 1.0, Law::Reynolds).unwrap();
    assert!((k.velocity - 10.0).abs() < 1e-12 && (k.force - 1.0).abs() < 1e-12);
    let k = scale(10.0, 1.0, Law::Geometric).unwrap();
    assert!((k.time - 0.1).abs() < 1e-15 && (k.energy - 1e-3).abs() < 1e-15);
    for law in [Law::StrainRate, Law::Froude, Law::Reynolds, Law::Geometric] {
        // Consistency: a = v/t, E = F·L.
        let k = scale(7.0, 2.0, law).unwrap();
        assert!((k.acceleration - k.velocity / k.time).abs() < 1e-12);
        assert!((k.energy - k.force * k.length).abs() < 1e-12);
    }
    let c = preset("scaling", "building-1-20");
    assert!((num(&c, "v_m") - 0.5).abs() < 1e-12);
    let c = preset("scaling", "ship-froude");
    assert!((num(&c, "v_m") - 2.0).abs() < 1e-12);
    assert!(matches!(run("scaling", &[("L_m", "0")]), Outcome::Invalid(_)));
}
