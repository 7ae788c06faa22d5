//! Units: the unit-expression parser, every unit factor against its
//! defining value, round trips, typed spellings, lists and decimal comma.

mod common;

use common::neutral;
use impacts_core::units::{parse_unit_expression, UnitExpr, UnitExprError};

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
    let message = |text: &str| neutral(&parse_unit_expression(text).unwrap_err().message());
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
    assert_eq!(message("foo"), "error.unit.unknown(\"foo\")");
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

// ---- The unit table of the fields and results ----

use impacts_core::calculators;
use impacts_core::form::{
    from_query_value, list_items, to_query_value, to_query_value_with, validate, validate_with,
    FieldState,
};
use impacts_core::model::{Input, Value};
use impacts_core::physics::G_STANDARD;
use impacts_core::query::build_query_with;
use impacts_core::units::{
    format_plain, parse_quantity, parse_quantity_with, DecimalMark, ParseError, Quantity, Unit,
    STANDARD_GRAVITY,
};
use std::f64::consts::PI;

/// Definitions, written out from the sources (SI Brochure 9th ed.; NIST SP
/// 811 appendix B; ISO 80000-3), independently of the table in src/units.rs.
const INCH: f64 = 0.0254; // NIST SP 811 B.8: 1 in = 2.54 cm exactly
const FOOT: f64 = 12.0 * INCH; // 1 ft = 12 in
const POUND: f64 = 0.45359237; // NIST SP 811 B.8: 1 lb = 0.453 592 37 kg exactly
const G_N: f64 = 9.80665; // ISO 80000-3 / 3rd CGPM: g_n = 9.806 65 m/s² exactly
const LBF: f64 = POUND * G_N; // 1 lbf = 1 lb × g_n

fn defining_value(q: Quantity, symbol: &str) -> f64 {
    use Quantity::*;
    match (q, symbol) {
        (Dimensionless, "") => 1.0,
        (Dimensionless, "%") => 1.0 / 100.0,
        (Count, "") => 1.0,
        (Mass, "kg") => 1.0,
        (Mass, "g") => 1.0 / 1000.0,
        (Mass, "t") => 1000.0,
        (Mass, "lb") => POUND,
        (Length, "m") => 1.0,
        (Length, "µm") => 1.0 / 1_000_000.0,
        (Length, "mm") => 1.0 / 1000.0,
        (Length, "cm") => 1.0 / 100.0,
        (Length, "km") => 1000.0,
        (Length, "in") => INCH,
        (Length, "ft") => FOOT,
        (Time, "s") => 1.0,
        (Time, "µs") => 1.0 / 1_000_000.0,
        (Time, "ms") => 1.0 / 1000.0,
        (Time, "min") => 60.0,
        (Time, "h") => 3600.0,
        (Velocity, "m/s") => 1.0,
        (Velocity, "mm/s") => 1.0 / 1000.0,
        (Velocity, "km/h") => 1000.0 / 3600.0,
        (Velocity, "mph") => 5280.0 * FOOT / 3600.0, // mile = 5280 ft
        (Velocity, "ft/s") => FOOT,
        (Acceleration, "m/s²") => 1.0,
        (Acceleration, "g") => G_N,
        (Force, "N") => 1.0,
        (Force, "kN") => 1000.0,
        (Force, "MN") => 1_000_000.0,
        (Force, "lbf") => LBF,
        (Stiffness, "N/m") => 1.0,
        (Stiffness, "N/mm") => 1000.0,
        (Stiffness, "kN/m") => 1000.0,
        (Stiffness, "kN/mm") => 1_000_000.0,
        (Stiffness, "MN/m") => 1_000_000.0,
        (Stiffness, "lbf/in") => LBF / INCH,
        (Compliance, "m/N") => 1.0,
        (Compliance, "mm/N") => 1.0 / 1000.0,
        (Compliance, "mm/kN") => 1.0 / 1_000_000.0,
        (Damping, "N·s/m") => 1.0,
        (Damping, "kN·s/m") => 1000.0,
        (InverseLength, "1/m") => 1.0,
        (InverseLength, "1/mm") => 1000.0,
        (Pressure, "Pa") => 1.0,
        (Pressure, "kPa") => 1000.0,
        (Pressure, "MPa") => 1_000_000.0,
        (Pressure, "GPa") => 1_000_000_000.0,
        (Pressure, "bar") => 100_000.0, // SI Brochure 9th ed. / NIST: 1 bar = 10⁵ Pa
        (Pressure, "psi") => LBF / (INCH * INCH),
        (Energy, "J") => 1.0,
        (Energy, "mJ") => 1.0 / 1000.0,
        (Energy, "kJ") => 1000.0,
        (Energy, "ft·lbf") => FOOT * LBF,
        (Angle, "deg") => PI / 180.0,
        (Angle, "rad") => 1.0,
        (AngularFrequency, "rad/s") => 1.0,
        (AngularFrequency, "Hz") => 2.0 * PI, // one cycle per second as ω
        (AngularFrequency, "rpm") => 2.0 * PI / 60.0, // NIST SP 811 B.8: rpm → rad/s
        (Rate, "1/s") => 1.0,
        (Rate, "1/h") => 1.0 / 3600.0,
        (Area, "m²") => 1.0,
        (Area, "cm²") => 1.0 / 10_000.0,
        (Area, "mm²") => 1.0 / 1_000_000.0,
        (SecondMoment, "m⁴") => 1.0,
        (SecondMoment, "cm⁴") => 1.0 / 100_000_000.0,
        (SecondMoment, "mm⁴") => 1.0 / 1_000_000_000_000.0,
        (SectionModulus | Volume, "m³") => 1.0,
        (SectionModulus | Volume, "cm³") => 1.0 / 1_000_000.0,
        (SectionModulus | Volume, "mm³") => 1.0 / 1_000_000_000.0,
        (Volume, "L") => 1.0 / 1000.0, // SI Brochure table 8: 1 L = 1 dm³
        (Moment, "N·m") => 1.0,
        (Moment, "N·mm") => 1.0 / 1000.0,
        (Moment, "kN·m") => 1000.0,
        (StressIntensity, "Pa·√m") => 1.0,
        (StressIntensity, "MPa·√m") => 1_000_000.0,
        (EnergyPerArea, "J/m²") => 1.0,
        (EnergyPerArea, "J/cm²") => 10_000.0,
        (EnergyPerArea, "kJ/m²") => 1000.0,
        (EnergyDensity, "J/m³") => 1.0,
        (EnergyDensity, "kJ/m³") => 1000.0,
        (EnergyDensity, "MJ/m³") => 1_000_000.0,
        (Viscosity, "Pa·s") => 1.0,
        (Viscosity, "mPa·s") => 1.0 / 1000.0,
        (Viscosity, "MPa·s") => 1_000_000.0,
        (Viscosity, "GPa·s") => 1_000_000_000.0,
        (CreepCompliance, "Pa⁻¹") => 1.0,
        (CreepCompliance, "MPa⁻¹") => 1.0 / 1_000_000.0,
        (CreepCompliance, "GPa⁻¹") => 1.0 / 1_000_000_000.0,
        (ContactCompliance, "m/N^(2/3)") => 1.0,
        (ContactCompliance, "µm/N^(2/3)") => 1.0 / 1_000_000.0,
        (Density, "kg/m³") => 1.0,
        (Density, "g/cm³") => 1000.0,
        (Density, "t/m³") => 1000.0,
        (Power, "W") => 1.0,
        (Power, "kW") => 1000.0,
        (MomentOfInertia, "kg·m²") => 1.0,
        (SpecificEnergy, "J/kg") => 1.0,
        (SpecificEnergy, "kJ/kg") => 1000.0,
        (Frequency, "Hz") => 1.0,
        (Frequency, "kHz") => 1000.0,
        (Diffusivity, "m²/s") => 1.0,
        (Diffusivity, "mm²/s") => 1.0 / 1_000_000.0,
        (HeatTransfer, "W/(m²·K)") => 1.0,
        (Conductivity, "W/(m·K)") => 1.0,
        _ => panic!("{q:?} offers “{symbol}” without a defining value in this test"),
    }
}

fn all_units() -> impl Iterator<Item = (Quantity, Unit)> {
    Quantity::ALL
        .iter()
        .flat_map(|&q| q.units().iter().map(move |&u| (q, u)))
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

#[test]
fn every_factor_is_its_defining_value() {
    for (q, u) in all_units() {
        let defined = defining_value(q, u.symbol);
        assert!(
            close(u.factor, defined, 2.0 * f64::EPSILON),
            "{q:?} {}: {} ≠ {defined}",
            u.symbol,
            u.factor
        );
    }
    // The values that matter most, digit for digit.
    assert_eq!(STANDARD_GRAVITY, 9.80665);
    assert_eq!(
        G_STANDARD, 9.81,
        "the book's default value of g stays 9.81 (D13)"
    );
    assert_eq!(Quantity::Length.find_unit("in").unwrap().factor, 0.0254);
    assert_eq!(Quantity::Mass.find_unit("lb").unwrap().factor, 0.45359237);
    assert_eq!(Quantity::Velocity.find_unit("mph").unwrap().factor, 0.44704);
}

#[test]
fn every_unit_reads_as_its_unit_expression() {
    for (q, u) in all_units() {
        // Hz as an angular frequency means 2π rad/s, not the SI's 1/s; the
        // ratio's empty symbol is no expression.
        // Pa·√m and m/N^(2/3) have no whole-number exponents to read.
        if (q, u.symbol) == (Quantity::AngularFrequency, "Hz")
            || u.symbol.is_empty()
            || q.dims().is_none()
        {
            continue;
        }
        let e = u
            .expression(q)
            .unwrap_or_else(|| panic!("{q:?} {}: no spelling reads as this unit", u.symbol));
        assert_eq!(Some(e.dims), q.dims(), "{q:?} {}", u.symbol);
    }
}

#[test]
fn values_round_trip_through_every_unit() {
    for (q, u) in all_units() {
        for v in [1.0, 3.7, 0.001, 12345.678, -2.5, 1e-9] {
            let si = u.to_si(v);
            assert!(
                close(u.from_si(si), v, 4.0 * f64::EPSILON),
                "{q:?} {} {v}",
                u.symbol
            );
            // As a person types it, and as a link writes it.
            let typed = format!("{} {}", format_plain(v), u.symbol);
            let back = parse_quantity(&typed, q, q.si_unit()).unwrap();
            assert!(close(back, si, 1e-12), "{q:?} “{typed}”: {back} ≠ {si}");
        }
    }
}

/// Every spelling a unit has: its symbol, its aliases, and the label the
/// picker shows.
fn spellings(u: &Unit) -> Vec<&'static str> {
    let mut all = vec![u.symbol, u.label];
    all.extend(u.aliases);
    all.retain(|s| !s.is_empty());
    all
}

#[test]
fn every_offered_spelling_can_be_typed() {
    for (q, u) in all_units() {
        for spelling in spellings(&u) {
            assert_eq!(q.find_unit(spelling), Some(u), "{q:?} “{spelling}”");
            for typed in [format!("3.7 {spelling}"), format!("3.7{spelling}")] {
                // "3.71/mm" is 3.71 per millimetre: only the spaced form applies.
                if typed.starts_with("3.71") {
                    continue;
                }
                let si = parse_quantity(&typed, q, q.si_unit())
                    .unwrap_or_else(|e| panic!("{q:?} “{typed}”: {e}"));
                assert!(close(si, u.to_si(3.7), 1e-14), "{q:?} “{typed}”");
            }
        }
    }
}

#[test]
fn usual_alternative_spellings_are_understood() {
    let read = |text: &str, q: Quantity| {
        parse_quantity(text, q, q.si_unit()).unwrap_or_else(|e| panic!("“{text}”: {e}"))
    };
    use Quantity::*;
    for text in [
        "3.7 1/mm",
        "3.7/mm",
        "3.7 /mm",
        "3.7 mm^-1",
        "3.7mm⁻¹",
        "3.7 mm^−1",
        "3.7 1 / mm",
    ] {
        assert!(close(read(text, InverseLength), 3700.0, 1e-15), "{text}");
    }
    for text in ["3.7 1/m", "3.7/m", "3.7 m^-1", "3.7 m⁻¹"] {
        assert!(close(read(text, InverseLength), 3.7, 1e-15), "{text}");
    }
    assert!(close(read("500 N·mm⁻¹", Stiffness), 5e5, 1e-15));
    assert!(close(read("500 N/mm^1", Stiffness), 5e5, 1e-15));
    assert!(close(read("500 kg/s^2", Stiffness), 500.0, 1e-15));
    assert!(close(read("2 kN*s/m", Damping), 2000.0, 1e-15));
    assert!(close(read("2 kN⋅s/m", Damping), 2000.0, 1e-15));
    assert!(close(read("3 km / h", Velocity), 3.0 / 3.6, 1e-15));
    assert!(close(read("210 N/mm²", Pressure), 210e6, 1e-15));
    assert!(close(read("2 m/s^2", Acceleration), 2.0, 1e-15));
    // Units the picker does not offer, where the dimension says what they are.
    assert!(close(read("2 yd", Length), 2.0 * 0.9144, 1e-15));
    assert!(close(read("1 kWh", Energy), 3.6e6, 1e-15));
    assert!(close(read("1 N m", Energy), 1.0, 1e-15));
    assert!(close(read("1 N·m", Energy), 1.0, 1e-15));
    assert!(close(
        read("10 ksi", Pressure),
        10e3 * LBF / (INCH * INCH),
        1e-15
    ));
    assert!(close(read("2 kgf", Force), 2.0 * G_N, 1e-15));
    assert!(close(read("1 d", Time), 86400.0, 1e-15));
    // Not where it would be a different quantity of the same dimension.
    assert!(parse_quantity("5 kHz", AngularFrequency, AngularFrequency.si_unit()).is_err());
    assert!(parse_quantity("5 %", Angle, Angle.si_unit()).is_err());
    assert!(parse_quantity("5 deg", Dimensionless, Dimensionless.si_unit()).is_err());
    // A count has no unit, not even a percentage.
    assert!(parse_quantity("200 %", Count, Count.si_unit()).is_err());
    assert!(Count.units().iter().all(|u| u.symbol.is_empty()));
    // A digit after the number that is no unit is still a separator.
    assert!(matches!(
        parse_quantity("1 000", Mass, Mass.si_unit()),
        Err(ParseError::Separator(_))
    ));
}

#[test]
fn the_unit_g_is_standard_gravity_and_the_gram_stays_a_gram() {
    let acceleration = |t: &str| {
        parse_quantity(t, Quantity::Acceleration, Quantity::Acceleration.si_unit()).unwrap()
    };
    for text in ["3.7g", "3.7 g", "3.7 g₀", "3.7 gn", "3.7 g_n"] {
        assert_eq!(acceleration(text), 3.7 * 9.80665, "{text}");
    }
    assert_eq!(
        parse_quantity("3.7 g", Quantity::Mass, Quantity::Mass.si_unit()).unwrap(),
        0.0037
    );
    let g = Quantity::Acceleration.find_unit("g").unwrap();
    assert_eq!(g.label, "g₀", "shown so that nobody takes it for a gram");
    // A link in g: `a_allow=3.7g` is 3.7 g_n.
    let stopping = calculators::find("stopping").unwrap();
    let a_allow = input(stopping, "a_allow");
    let state = from_query_value(a_allow, "3.7g").unwrap();
    assert_eq!(validate(a_allow, &state), Ok(Value::Number(3.7 * 9.80665)));
}

fn input(calc: &'static impacts_core::model::Calculator, id: &str) -> &'static Input {
    calc.inputs.iter().find(|i| i.id == id).unwrap()
}

fn state(text: &str, unit: &'static str) -> FieldState {
    FieldState {
        text: text.to_string(),
        unit,
        massive: false,
    }
}

#[test]
fn inverse_lengths_can_be_linked() {
    let stopping = calculators::find("stopping").unwrap();
    let r = input(stopping, "R");
    let typed = state("3.7", "1/mm");
    let link = to_query_value(r, &typed);
    assert_eq!(link, "3.7/mm");
    let back = from_query_value(r, &link).unwrap();
    assert_eq!(validate(r, &back), Ok(Value::Number(3700.0)));
    for link in [
        "3.7/mm",
        "3.7 1/mm",
        "3.7mm^-1",
        "3.7 mm⁻¹",
        "3700",
        "3.7 1/m",
    ] {
        let value = validate(r, &from_query_value(r, link).unwrap()).unwrap();
        let expected = if link.ends_with("1/m") { 3.7 } else { 3700.0 };
        assert_eq!(value, Value::Number(expected), "{link}");
    }
}

#[test]
fn an_unknown_unit_names_the_accepted_ones() {
    let message = neutral(
        &parse_quantity("3 furlong", Quantity::Length, Quantity::Length.si_unit())
            .unwrap_err()
            .message(),
    );
    assert!(message.contains("furlong"), "{message}");
    assert!(message.contains("m, µm, mm, cm, km, in, ft"), "{message}");
    let message = neutral(
        &parse_quantity(
            "3 x",
            Quantity::Acceleration,
            Quantity::Acceleration.si_unit(),
        )
        .unwrap_err()
        .message(),
    );
    assert!(message.contains("m/s², g₀"), "{message}");
}

#[test]
fn lists_take_semicolons_and_commas() {
    let springs = calculators::find("springs").unwrap();
    let k_list = input(springs, "k_list");
    for text in [
        "500; 200",
        "500;200",
        "500, 200",
        "500 ; 200 ;",
        "500 N/mm; 0.2 kN/mm",
    ] {
        assert_eq!(
            validate(k_list, &state(text, "N/mm")),
            Ok(Value::List(vec![5e5, 2e5])),
            "{text}"
        );
    }
    // An empty item is not skipped: "500,,200" is a typo, not two springs.
    for text in ["500,,200", ", 500", "500; ;200"] {
        let message = validate(k_list, &state(text, "N/mm")).unwrap_err();
        assert_eq!(message.key, "error.list_item", "{text}: {message}");
    }
    assert_eq!(
        validate(k_list, &state(" ; ", "N/mm")).unwrap_err().key,
        "error.empty_list"
    );
    assert_eq!(list_items("1; 2, 3", DecimalMark::Point).count(), 3);
    // The link of a list is comma-separated SI, whatever was typed.
    assert_eq!(
        to_query_value(k_list, &state("500; 200", "N/mm")),
        "500000,200000"
    );
}

#[test]
fn decimal_comma_mode_reads_commas_as_decimals_and_semicolons_as_separators() {
    let comma = DecimalMark::Comma;
    let length = Quantity::Length;
    let mm = length.find_unit("mm").unwrap();
    assert_eq!(
        parse_quantity_with("1,5", length, mm, comma).unwrap(),
        0.0015
    );
    assert_eq!(
        parse_quantity_with("1,5 m", length, mm, comma).unwrap(),
        1.5
    );
    assert_eq!(
        parse_quantity_with("−1,5", length, mm, comma).unwrap(),
        -0.0015
    );
    assert_eq!(
        parse_quantity_with("1.5", length, mm, comma).unwrap(),
        0.0015
    );
    assert_eq!(parse_quantity_with("2e3", length, mm, comma).unwrap(), 2.0);
    assert!(matches!(
        parse_quantity_with("1.000,5", length, mm, comma),
        Err(ParseError::Separator(_))
    ));
    assert!(matches!(
        parse_quantity_with("1,5,3", length, mm, comma),
        Err(ParseError::Separator(_))
    ));
    // The same text with a decimal point is refused, never silently misread.
    assert!(matches!(
        parse_quantity_with("1,5", length, mm, DecimalMark::Point),
        Err(ParseError::Separator(_))
    ));

    let springs = calculators::find("springs").unwrap();
    let k_list = input(springs, "k_list");
    let typed = state("1,5; 2", "N/mm");
    assert_eq!(
        validate_with(k_list, &typed, comma),
        Ok(Value::List(vec![1500.0, 2000.0]))
    );
    assert_eq!(
        validate_with(k_list, &state("1,5", "N/mm"), comma),
        Ok(Value::List(vec![1500.0])),
        "one value with a decimal comma, not two springs"
    );
    assert_eq!(
        validate(k_list, &state("1,5", "N/mm")),
        Ok(Value::List(vec![1000.0, 5000.0])),
        "with a decimal point the comma separates (the link contract)"
    );
    assert_eq!(
        list_items("1,5; 2,25", comma).collect::<Vec<_>>(),
        ["1,5", "2,25"]
    );
    // Links stay locale-independent: decimal point, commas between items.
    let link = to_query_value_with(k_list, &typed, comma);
    assert_eq!(link, "1500,2000");
    assert_eq!(
        validate(k_list, &from_query_value(k_list, &link).unwrap()),
        Ok(Value::List(vec![1500.0, 2000.0]))
    );
    let spring_impact = calculators::find("spring-impact").unwrap();
    let v0 = input(spring_impact, "v0");
    let link = to_query_value_with(v0, &state("12,5", "km/h"), comma);
    assert_eq!(link, "12.5km/h");
    assert_eq!(
        validate(v0, &from_query_value(v0, &link).unwrap()),
        Ok(Value::Number(12.5 / 3.6))
    );
    let mut states: Vec<FieldState> = spring_impact
        .inputs
        .iter()
        .map(FieldState::default_for)
        .collect();
    let n = spring_impact
        .inputs
        .iter()
        .position(|i| i.id == "v0")
        .unwrap();
    states[n] = state("12,5", "km/h");
    assert!(build_query_with(spring_impact, &states, comma).contains("v0=12.5km/h"));
}

#[test]
fn indices_and_powers_are_written_in_sub_and_superscript_digits() {
    use impacts_core::units::{subscript, superscript};
    assert_eq!(subscript(1), "₁");
    assert_eq!(subscript(12), "₁₂");
    assert_eq!(subscript(90), "₉₀");
    assert_eq!(superscript(-3), "⁻³");
    assert_eq!(superscript(10), "¹⁰");
    assert_eq!(superscript(456_789), "⁴⁵⁶⁷⁸⁹");
}
