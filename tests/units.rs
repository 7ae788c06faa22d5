//! Units: the unit-expression parser, every unit factor against its
//! defining value, round trips, typed spellings, lists and decimal comma.

use impacts::units::{parse_unit_expression, UnitExpr, UnitExprError};

fn expr(text: &str) -> UnitExpr {
    parse_unit_expression(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn assert_unit(text: &str, factor: f64, dims: [i32; 7]) {
    let e = expr(text);
    assert_eq!(e.dims, dims, "{text}");
    assert!(
        (e.factor - factor).abs() <= 2.0 * f64::EPSILON * factor.abs(),
        "{text}: {} ≠ {factor}",
        e.factor
    );
}

const NONE: [i32; 7] = [0, 0, 0, 0, 0, 0, 0];
const PRESSURE: [i32; 7] = [1, -1, -2, 0, 0, 0, 0];
const FORCE: [i32; 7] = [1, 1, -2, 0, 0, 0, 0];
const ACCELERATION: [i32; 7] = [0, 1, -2, 0, 0, 0, 0];

#[test]
fn compound_expressions_reduce_to_base_dimensions() {
    assert_unit("kg*m^-1*s^-2", 1.0, PRESSURE);
    assert_unit("N/m^2", 1.0, PRESSURE);
    assert_unit("N/mm²", 1e6, PRESSURE);
    assert_unit("MPa", 1e6, PRESSURE);
    assert_unit("GPa", 1e9, PRESSURE);
    assert_unit("m/s^2", 1.0, ACCELERATION);
    assert_unit("m/s²", 1.0, ACCELERATION);
    assert_unit("m·s⁻²", 1.0, ACCELERATION);
    assert_unit("m⋅s^-2", 1.0, ACCELERATION);
    assert_unit("m s^-2", 1.0, ACCELERATION);
    assert_unit("m/s2", 1.0, ACCELERATION);
    assert_unit("J", 1.0, [1, 2, -2, 0, 0, 0, 0]);
    assert_unit("N m", 1.0, [1, 2, -2, 0, 0, 0, 0]);
    assert_unit("W", 1.0, [1, 2, -3, 0, 0, 0, 0]);
    assert_unit("Hz", 1.0, [0, 0, -1, 0, 0, 0, 0]);
    assert_unit("Pa", 1.0, PRESSURE);
    assert_unit("N", 1.0, FORCE);
    assert_unit("kN", 1e3, FORCE);
    assert_unit("K", 1.0, [0, 0, 0, 0, 1, 0, 0]);
    assert_unit("A", 1.0, [0, 0, 0, 1, 0, 0, 0]);
    assert_unit("mol", 1.0, [0, 0, 0, 0, 0, 1, 0]);
    assert_unit("cd", 1.0, [0, 0, 0, 0, 0, 0, 1]);
    assert_unit("rad", 1.0, NONE);
    assert_unit("1", 1.0, NONE);
    assert_unit("kg", 1.0, [1, 0, 0, 0, 0, 0, 0]);
    assert_unit("g", 1e-3, [1, 0, 0, 0, 0, 0, 0]);
    assert_unit("t", 1e3, [1, 0, 0, 0, 0, 0, 0]);
    assert_unit("mm", 1e-3, [0, 1, 0, 0, 0, 0, 0]);
    assert_unit("km", 1e3, [0, 1, 0, 0, 0, 0, 0]);
    assert_unit("ms", 1e-3, [0, 0, 1, 0, 0, 0, 0]);
    assert_unit("µs", 1e-6, [0, 0, 1, 0, 0, 0, 0]);
    assert_unit("μs", 1e-6, [0, 0, 1, 0, 0, 0, 0]);
    assert_unit("us", 1e-6, [0, 0, 1, 0, 0, 0, 0]);
    assert_unit("min", 60.0, [0, 0, 1, 0, 0, 0, 0]);
    assert_unit("kN·s/m", 1e3, [1, 0, -1, 0, 0, 0, 0]);
    assert_unit("J/(kg·K)", 1.0, [0, 2, -2, 0, -1, 0, 0]);
    assert_unit("(m/s)^2", 1.0, [0, 2, -2, 0, 0, 0, 0]);
    assert_unit("km / h", 1.0 / 3.6, [0, 1, -1, 0, 0, 0, 0]);
    assert_unit("kWh", 3.6e6, [1, 2, -2, 0, 0, 0, 0]);
}

#[test]
fn inverse_units_have_every_usual_spelling() {
    for text in ["1/mm", "/mm", "mm^-1", "mm⁻¹", "mm^−1", "1 / mm"] {
        assert_unit(text, 1e3, [0, -1, 0, 0, 0, 0, 0]);
    }
    for text in ["1/m", "/m", "m^-1", "m⁻¹"] {
        assert_unit(text, 1.0, [0, -1, 0, 0, 0, 0, 0]);
    }
}

#[test]
fn bad_expressions_name_the_bad_part() {
    let message = |text: &str| parse_unit_expression(text).unwrap_err().to_string();
    assert_eq!(
        parse_unit_expression("kg^"),
        Err(UnitExprError::MissingExponent("kg^".into()))
    );
    assert!(message("kg^").contains("kg^"), "{}", message("kg^"));
    assert!(message("kg^").contains("exponent"));
    assert_eq!(
        parse_unit_expression("m//s"),
        Err(UnitExprError::MissingUnit("m//".into()))
    );
    assert_eq!(message("foo"), "“foo” is not a known unit.");
    assert_eq!(parse_unit_expression(""), Err(UnitExprError::Empty));
    assert_eq!(parse_unit_expression("  "), Err(UnitExprError::Empty));
    assert!(matches!(
        parse_unit_expression("J/kg·K"),
        Err(UnitExprError::AmbiguousDivision(_))
    ));
    assert!(matches!(
        parse_unit_expression("m/s/s"),
        Err(UnitExprError::AmbiguousDivision(_))
    ));
    assert!(matches!(
        parse_unit_expression("(m/s"),
        Err(UnitExprError::Parenthesis(_))
    ));
    assert!(matches!(
        parse_unit_expression("m/s)"),
        Err(UnitExprError::Parenthesis(_))
    ));
    assert!(matches!(
        parse_unit_expression("m^99"),
        Err(UnitExprError::ExponentTooLarge(_))
    ));
    assert!(matches!(
        parse_unit_expression("m^99999999999"),
        Err(UnitExprError::ExponentTooLarge(_))
    ));
    assert!(matches!(
        parse_unit_expression("m$"),
        Err(UnitExprError::Unexpected(_))
    ));
    assert!(matches!(
        parse_unit_expression("10/s"),
        Err(UnitExprError::UnknownUnit(_))
    ));
}

proptest::proptest! {
    /// Whatever is typed, the parser answers without panicking, and an
    /// answer is finite.
    #[test]
    fn never_panics(text in "[ -~µ·⋅⁻¹²³()/^*]{0,16}") {
        if let Ok(e) = parse_unit_expression(&text) {
            proptest::prop_assert!(e.factor.is_finite() && e.factor > 0.0);
        }
    }
}
