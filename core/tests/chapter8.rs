//! Chapter 8: dimensional analysis and similarity. Exact algebra checked
//! against the book's examples and randomised dimension matrices; similarity
//! numbers and scale factors against hand calculation.

use common::neutral;
use impacts_core::form::Outcome;
use impacts_core::message::MessageArg;
use impacts_core::model::{Computed, OutValue};
use impacts_core::physics::similarity::{regime, scale, value, Law, Number, Quantities};

mod common;
use common::{computed, num, preset, run, word};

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
        assert!(
            ((got - expected) / expected).abs() < 1e-12,
            "{number:?}: {got} vs {expected}"
        );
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
    let euler = computed(
        "similarity",
        &[
            ("number", "Eu"),
            ("u", "2"),
            ("dp", "8"),
            ("rho", "1000"),
            ("nu", "-1"),
        ],
    );
    assert!((num(&euler, "value") - 2.0).abs() < 1e-12);
    assert!(matches!(
        run("similarity", &[("number", "Re"), ("nu", "0")]),
        Outcome::Invalid(_)
    ));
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
    assert!(matches!(
        run("scaling", &[("L_m", "0")]),
        Outcome::Invalid(_)
    ));
}

fn text(c: &Computed, id: &str) -> String {
    match c.value(id) {
        Some(OutValue::Text(t)) => t.clone(),
        other => panic!("{id}: {other:?}"),
    }
}

fn failure(id: &str, inputs: &[(&str, &str)]) -> (Option<&'static str>, String) {
    match run(id, inputs) {
        Outcome::Failed(e) => (e.input, neutral(&e.message)),
        other => panic!("{id} {inputs:?} should fail: {other:?}"),
    }
}

fn has_note(c: &Computed, key: &str) -> bool {
    c.notes.iter().any(|n| n.key == key)
}

#[test]
fn book_examples_of_buckingham() {
    // 8.1: y, y0, v0, g, t: N = 5, D = 2, three groups y/y0, v0·t/y0, g·t²/y0.
    let c = preset("buckingham", "falling-body");
    assert_eq!(
        (
            num(&c, "N"),
            num(&c, "D"),
            num(&c, "rank"),
            num(&c, "n_groups")
        ),
        (5.0, 2.0, 2.0, 3.0)
    );
    assert_eq!(text(&c, "groups"), "y*y0^-1; y0^-1*v0*t; y0^-1*g*t^2");
    assert!(has_note(&c, "buckingham.note.not_unique"));
    // 8.3: y/h, w/h, L/h, F/(E·h²) with h and E repeating.
    let c = preset("buckingham", "beam-deflection");
    assert_eq!(num(&c, "n_groups"), 4.0);
    assert_eq!(text(&c, "groups"), "y*h^-1; w*h^-1; h^-1*L; h^-2*F*E^-1");
    // 8.3 (8.7)-(8.8): w, v, p: D = 3 but rank 2 (errata B11), one group w/v, p drops out.
    let c = preset("buckingham", "brake-wear");
    assert_eq!(
        (num(&c, "D"), num(&c, "rank"), num(&c, "n_groups")),
        (3.0, 2.0, 1.0)
    );
    assert_eq!(text(&c, "groups"), "w*v^-1");
    assert!(has_note(&c, "buckingham.note.falls_out"));
    assert!(has_note(&c, "buckingham.note.rank_below_d"));
    // (8.9): with hardness H, w/v = f(p/H).
    let c = preset("buckingham", "brake-wear-hardness");
    assert_eq!(text(&c, "groups"), "w*v^-1; p*H^-1");
    assert!(!has_note(&c, "buckingham.note.falls_out"));
    // The matrix as a table: header of names, one row per base unit that occurs.
    let Some(OutValue::Table(rows)) = c.value("matrix") else {
        panic!()
    };
    let cells = |row: &[MessageArg]| -> Vec<String> {
        row.iter()
            .map(|cell| match cell {
                MessageArg::Text(text) => text.clone(),
                MessageArg::Name(name) => name.to_string(),
                other => panic!("{other:?}"),
            })
            .collect()
    };
    assert_eq!(cells(&rows[0]), ["", "w", "v", "p", "H"]);
    assert_eq!(cells(&rows[1]), ["kg", "0", "0", "1", "1"]);
    assert_eq!(rows.len(), 4);
    // The default choice: the first independent variables repeat.
    let c = computed("buckingham", &[]);
    assert_eq!(text(&c, "groups"), "y^-1*y0; y*v0^-2*g; y^-1*v0*t");
    // Compound and derived units.
    let c = computed(
        "buckingham",
        &[("vars", "P:W,F:N,v:m/s,f:Hz,k:kg*m^-1*s^-2,x:1")],
    );
    assert_eq!(
        (num(&c, "D"), num(&c, "rank"), num(&c, "n_groups")),
        (3.0, 3.0, 3.0)
    );
    assert_eq!(text(&c, "groups"), "P^-1*F*v; P^2*F^-3*f^-2*k; x");
}

#[test]
fn repeating_choice_is_honoured_or_explained() {
    let vars = ("vars", "y:m,y0:m,v0:m/s,g:m/s^2,t:s");
    let c = computed("buckingham", &[vars, ("repeat", "g, t")]);
    assert_eq!(
        text(&c, "groups"),
        "y*g^-1*t^-2; y0*g^-1*t^-2; v0*g^-1*t^-1"
    );
    for bad in ["t", "y,v0,t", "y,y0", "z", "g,g"] {
        let (input, message) = failure("buckingham", &[vars, ("repeat", bad)]);
        assert_eq!(input, Some("repeat"), "{bad}: {message}");
        assert!(message.len() > 20, "{bad}: {message}");
    }
    let (_, message) = failure("buckingham", &[vars, ("repeat", "y,y0")]);
    assert!(
        message.contains("y, y0") && message.contains("dependent"),
        "{message}"
    );
    let (_, message) = failure("buckingham", &[vars, ("repeat", "t")]);
    assert!(message.contains("too_few_repeating(1, 2)"), "{message}");
}

#[test]
fn bad_units_and_entries_give_messages() {
    for (vars, names) in [
        ("y:kg^", "kg^"),
        ("y:m//s", "/"),
        ("y:foo", "foo"),
        ("y:m,y:s", "y"),
        ("y m", "y m"),
        ("2y:m", "2y"),
        ("x:", "x"),
    ] {
        let (input, message) = failure("buckingham", &[("vars", vars)]);
        assert_eq!(input, Some("vars"), "{vars}: {message}");
        assert!(message.contains(names), "{vars}: {message}");
    }
    let (_, message) = failure("homogeneity", &[("vars", "y:m,F:furlong")]);
    assert!(message.contains("furlong"), "{message}");
}

#[test]
fn homogeneity_of_the_book_and_of_wrong_formulas() {
    // 8.1: 1 = S - 2 gives S = 3.
    let c = preset("homogeneity", "beam-deflection");
    assert_eq!(c.value("homogeneous"), Some(&OutValue::Bool(true)));
    assert_eq!(num(&c, "exponent"), 3.0);
    assert_eq!(text(&c, "lhs"), "m");
    assert_eq!(text(&c, "rhs"), "m^(S-2)");
    let c = preset("homogeneity", "falling-body");
    assert_eq!(c.value("homogeneous"), Some(&OutValue::Bool(true)));
    assert!(c.value("exponent").is_none());
    let c = preset("homogeneity", "wrong-formula");
    assert_eq!(c.value("homogeneous"), Some(&OutValue::Bool(false)));
    assert!(has_note(&c, "homogeneity.note.differ"));
    let vars = ("vars", "y:m,C:1,F:N,L:m,E:Pa,J:m^4,t:s,v:m/s");
    let check = |formula: &str| computed("homogeneity", &[vars, ("formula", formula)]);
    // Without J: m = N·m^S/Pa = m^(S+2), so S = -1.
    assert_eq!(num(&check("y = C*F*L^S/E"), "exponent"), -1.0);
    // A fractional result: y = L^S·J^(1/2)... m = m^(S+2) gives S = -1; t^(1/2) breaks it.
    assert_eq!(num(&check("y^2 = L^S*J"), "exponent"), -2.0);
    assert_eq!(num(&check("y = (L^3)^(1/2)*L^S"), "exponent"), -0.5);
    // No exponent can fix a wrong time dimension.
    let c = check("y = v*L^S");
    assert_eq!(c.value("homogeneous"), Some(&OutValue::Bool(false)));
    assert!(has_note(&c, "homogeneity.note.none"));
    // Exponents that cannot agree between two base units.
    assert_eq!(
        check("E = F^S/L^2").value("homogeneous"),
        Some(&OutValue::Bool(true))
    );
    assert_eq!(
        check("E = F^S/L^3").value("homogeneous"),
        Some(&OutValue::Bool(false))
    );
    // A sum with one term of another dimension.
    assert_eq!(
        check("y = L + v").value("homogeneous"),
        Some(&OutValue::Bool(false))
    );
    assert_eq!(
        check("y = L + v*t - 2*(L - y)").value("homogeneous"),
        Some(&OutValue::Bool(true))
    );
    // An exponent on a pure number drops out.
    assert!(has_note(&check("y = C^S*L"), "homogeneity.note.any"));
}

#[test]
fn bad_formulas_give_messages() {
    let vars = ("vars", "y:m,L:m,t:s");
    for (formula, part) in [
        ("y = L^", "exponent"),
        ("y = (L", "close"),
        ("y L", "equals"),
        ("y = L + ", "operand"),
        ("y = z", "z"),
        ("y = L^S*t^R", "R"),
        ("y = (L^S)^S", "S"),
        ("y = L $ t", "$"),
        ("= y", "operand"),
        ("y = L = t", "end"),
    ] {
        let (input, message) = failure("homogeneity", &[vars, ("formula", formula)]);
        assert_eq!(input, Some("formula"), "{formula}: {message}");
        assert!(message.contains(part), "{formula}: {message}");
    }
}

mod algebra {
    use impacts_core::physics::dimensional::{pi_groups, product_dimension, rank, Dimension};
    use proptest::prelude::*;

    fn as_matrix(groups: &[Vec<i64>]) -> Vec<Vec<i32>> {
        groups
            .iter()
            .map(|g| g.iter().map(|&x| x as i32).collect())
            .collect()
    }

    fn gcd(a: i64, b: i64) -> i64 {
        if b == 0 {
            a.abs()
        } else {
            gcd(b, a % b)
        }
    }

    proptest! {
        /// Every group is dimensionless, the groups are independent, their
        /// count is N − rank, and their exponents are the smallest integers.
        #[test]
        fn groups_are_a_dimensionless_basis(
            dims in prop::collection::vec(prop::array::uniform7(-3i32..=3), 1..9),
            sparse in prop::collection::vec(0usize..7, 0..5),
        ) {
            // Zeroing some base units makes rank deficiencies common.
            let dims: Vec<Dimension> = dims.into_iter().map(|mut d| { for &b in &sparse { d[b] = 0; } Dimension(d) }).collect();
            let names: Vec<String> = (0..dims.len()).map(|i| format!("x{i}")).collect();
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            let g = pi_groups(&dims, None, &names).unwrap();
            let columns: Vec<Vec<i32>> = (0..7).map(|b| dims.iter().map(|d| d[b]).collect()).collect();
            prop_assert_eq!(g.rank, rank(&columns));
            prop_assert_eq!(g.groups.len(), dims.len() - g.rank);
            for group in &g.groups {
                prop_assert_eq!(product_dimension(&dims, group), [0i64; 7]);
                prop_assert_eq!(group.iter().fold(0, |a, &b| gcd(a, b)), 1);
            }
            if !g.groups.is_empty() {
                prop_assert_eq!(rank(&as_matrix(&g.groups)), g.groups.len());
            }
            // The same repeating variables, given explicitly, give the same groups,
            // and each group holds exactly one other variable.
            let again = pi_groups(&dims, Some(&g.repeating), &names).unwrap();
            prop_assert_eq!(&again.groups, &g.groups);
            for group in &g.groups {
                let others = (0..dims.len()).filter(|i| !g.repeating.contains(i) && group[*i] != 0).count();
                prop_assert_eq!(others, 1);
            }
        }
    }
}

/// Sec. 8.2: the argument of exp, sin, log … must be a pure number; a
/// square root halves the dimension.
#[test]
fn functions_need_dimensionless_arguments() {
    let homogeneous = |formula: &str, vars: &str| {
        computed("homogeneity", &[("formula", formula), ("vars", vars)]).value("homogeneous")
            == Some(&OutValue::Bool(true))
    };
    assert!(!homogeneous("y = A*exp(t)", "y:m,A:m,t:s"));
    assert!(homogeneous(
        "y = A*exp(-t/T)*sin(w*t)",
        "y:m,A:m,t:s,T:s,w:Hz"
    ));
    assert!(homogeneous("v = sqrt(2*g*h)", "v:m/s,g:m/s^2,h:m"));
    assert!(!homogeneous("v = sqrt(g*h^2)", "v:m/s,g:m/s^2,h:m"));
    let unknown = run(
        "homogeneity",
        &[("formula", "y = foo(t)"), ("vars", "y:m,t:s")],
    );
    assert!(unknown.error_for("formula").is_some(), "{unknown:?}");
}

/// Exponents that outgrow exact arithmetic give a message, never a wrapped
/// number taken for a result.
#[test]
fn overflowing_exponents_are_an_error() {
    let huge = "y = ((((((((L^65536)^65536)^65536)^65536)^65536)^65536)^65536)^65536)*y";
    let outcome = run("homogeneity", &[("formula", huge), ("vars", "y:m,L:m")]);
    assert!(outcome.error_for("formula").is_some(), "{outcome:?}");
    // An exponent of exactly −2¹²⁷, whose negative does not exist.
    let edge = "y = ((((((x^-524288)^524288)^524288)^524288)^524288)^524288)^8192";
    let outcome = run("homogeneity", &[("formula", edge), ("vars", "x:m,y:m")]);
    assert!(outcome.error_for("formula").is_some(), "{outcome:?}");
    // Like terms with large denominators still compare exactly.
    let root = "((((x^(1/999983))^(1/999979))^(1/999961))^(1/999959))";
    let same = format!("{root} = {root}");
    let c = computed("homogeneity", &[("formula", &same), ("vars", "x:m")]);
    assert_eq!(c.value("homogeneous"), Some(&OutValue::Bool(true)));
}
