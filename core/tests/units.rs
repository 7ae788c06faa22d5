//! Units: the unit-expression parser, every unit factor against its
//! defining value, round trips, typed spellings, lists and decimal comma.

mod common;

use common::neutral;
use impacts_core::units::{parse_unit_expression, Dimension, UnitExpr, UnitExprError};

fn expr(text: &str) -> UnitExpr {
    parse_unit_expression(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn assert_unit(text: &str, factor: f64, dims: [i32; 7]) {
    let e = expr(text);
    assert_eq!(e.dims, Dimension(dims), "{text}");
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
    // Spellings of the table's units, read inside expressions too.
    assert_unit("kmh", 1.0 / 3.6, [0, 1, -1, 0, 0, 0, 0]);
    assert_unit("kph/s", 1.0 / 3.6, ACCELERATION);
    assert_unit("lbm", 0.45359237, [1, 0, 0, 0, 0, 0, 0]);
    assert_unit("deg", PI / 180.0, NONE);
    assert_unit("°", PI / 180.0, NONE);
    assert_unit("ml", 1e-6, [0, 3, 0, 0, 0, 0, 0]);
    assert_unit("mL", 1e-6, [0, 3, 0, 0, 0, 0, 0]);
    assert_unit("gn", 9.80665, ACCELERATION);
    assert_unit("rev/min", 2.0 * PI / 60.0, [0, 0, -1, 0, 0, 0, 0]);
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

// ---- The unit table (src/units/table.rs) ----

use impacts_core::units::table::{PREFIXES, UNITS};

const LENGTH: [i32; 7] = [0, 1, 0, 0, 0, 0, 0];
const MASS: [i32; 7] = [1, 0, 0, 0, 0, 0, 0];
const TIME: [i32; 7] = [0, 0, 1, 0, 0, 0, 0];
const PER_TIME: [i32; 7] = [0, 0, -1, 0, 0, 0, 0];
const VELOCITY: [i32; 7] = [0, 1, -1, 0, 0, 0, 0];
const ENERGY: [i32; 7] = [1, 2, -2, 0, 0, 0, 0];

/// Every unit of the table by its symbol: its value in SI written out from
/// its definition (SI Brochure 9th ed. tables 2, 4, 8; NIST SP 811 appendix
/// B; ISO 80000-3), independently of the table, and its dimension.
fn table_definition(symbol: &str) -> (f64, [i32; 7]) {
    match symbol {
        "m" => (1.0, LENGTH),
        "g" => (1.0 / 1000.0, MASS),
        "s" => (1.0, TIME),
        "A" => (1.0, [0, 0, 0, 1, 0, 0, 0]),
        "K" => (1.0, [0, 0, 0, 0, 1, 0, 0]),
        "mol" => (1.0, [0, 0, 0, 0, 0, 1, 0]),
        "cd" => (1.0, [0, 0, 0, 0, 0, 0, 1]),
        "rad" | "sr" => (1.0, NONE), // m/m, m²/m²
        "Hz" => (1.0, PER_TIME),
        "N" => (1.0, FORCE),                   // kg·m/s²
        "Pa" => (1.0, PRESSURE),               // N/m²
        "J" => (1.0, ENERGY),                  // N·m
        "W" => (1.0, [1, 2, -3, 0, 0, 0, 0]),  // J/s
        "C" => (1.0, [0, 0, 1, 1, 0, 0, 0]),   // A·s
        "V" => (1.0, [1, 2, -3, -1, 0, 0, 0]), // W/A
        "Wh" => (3600.0, ENERGY),              // W × 3600 s
        "min" => (60.0, TIME),
        "h" => (60.0 * 60.0, TIME),
        "d" => (24.0 * 60.0 * 60.0, TIME),
        "t" => (1000.0, MASS),
        "L" => (1.0 / 1000.0, [0, 3, 0, 0, 0, 0, 0]), // 1 dm³
        "bar" => (100_000.0, PRESSURE),
        "°" => (PI / 180.0, NONE),
        "rev" => (2.0 * PI, NONE),
        "rpm" => (2.0 * PI / 60.0, PER_TIME), // rev/min
        "%" => (1.0 / 100.0, NONE),
        "kmh" => (1000.0 / 3600.0, VELOCITY), // km/h
        "g₀" => (G_N, ACCELERATION),
        "in" => (INCH, LENGTH),
        "ft" => (FOOT, LENGTH),
        "yd" => (3.0 * FOOT, LENGTH),
        "mi" => (5280.0 * FOOT, LENGTH),
        "mph" => (5280.0 * FOOT / 3600.0, VELOCITY),
        "lb" => (POUND, MASS),
        "lbf" => (LBF, FORCE),
        "kgf" => (G_N, FORCE), // 1 kg × g_n
        "psi" => (LBF / (INCH * INCH), PRESSURE),
        "ksi" => (1000.0 * LBF / (INCH * INCH), PRESSURE),
        _ => panic!("the table has “{symbol}” without a definition in this test"),
    }
}

#[test]
fn every_table_unit_is_its_definition_under_every_spelling() {
    for unit in UNITS {
        let (value, dims) = table_definition(unit.symbol);
        let stored = unit.factor * 10f64.powi(unit.decade);
        assert!(
            close(stored, value, 2.0 * f64::EPSILON),
            "{}: {stored} ≠ {value}",
            unit.symbol
        );
        assert_eq!(unit.dimension, Dimension(dims), "{}", unit.symbol);
        let read = expr(unit.symbol);
        assert_eq!(read.dims, Dimension(dims), "{}", unit.symbol);
        assert!(
            close(read.factor, value, 2.0 * f64::EPSILON),
            "{}: reads {} ≠ {value}",
            unit.symbol,
            read.factor
        );
        for spelling in unit.spellings {
            assert_eq!(expr(spelling), read, "{spelling} spells {}", unit.symbol);
        }
    }
    // Digit for digit, the exact definitions.
    for (text, value) in [
        ("in", 0.0254),
        ("ft", 0.3048),
        ("yd", 0.9144),
        ("mi", 1609.344),
        ("mph", 0.44704),
        ("lb", 0.45359237),
        ("g₀", 9.80665),
        ("gn", 9.80665),
        ("g_n", 9.80665),
        ("kgf", 9.80665),
        ("lbf", 0.45359237 * 9.80665),
        ("bar", 1e5),
        ("d", 86400.0),
    ] {
        assert_eq!(expr(text).factor, value, "{text}");
    }
    assert_eq!(STANDARD_GRAVITY, 9.80665);
}

#[test]
fn every_spelling_of_the_table_names_one_unit() {
    let spellings: Vec<&str> = UNITS
        .iter()
        .flat_map(|u| std::iter::once(u.symbol).chain(u.spellings.iter().copied()))
        .collect();
    for (n, s) in spellings.iter().enumerate() {
        assert!(!spellings[..n].contains(s), "“{s}” is spelled twice");
        // A symbol is found before any prefixed reading; none may hide one.
        for &(prefix, _) in PREFIXES {
            let hidden = s.strip_prefix(prefix).and_then(|rest| {
                UNITS
                    .iter()
                    .find(|u| u.prefixes && (u.symbol == rest || u.spellings.contains(&rest)))
            });
            assert!(hidden.is_none(), "“{s}” hides {prefix} + {:?}", hidden);
        }
    }
}

/// A power of ten as the nearest double (Rust's decimal parser rounds correctly).
fn ten_to(decade: i32) -> f64 {
    format!("1e{decade}").parse().unwrap()
}

#[test]
fn prefixes_and_powers_of_decimal_units_are_exact() {
    let mut checked = 0;
    for unit in UNITS.iter().filter(|u| u.prefixes) {
        for &(prefix, decade) in PREFIXES {
            for power in [-3, -2, -1, 1, 2, 3] {
                let total = (unit.decade + decade) * power;
                if total.abs() > 22 {
                    continue; // beyond the exact powers of ten of a double
                }
                let text = if power == 1 {
                    format!("{prefix}{}", unit.symbol)
                } else {
                    format!("{prefix}{}^{power}", unit.symbol)
                };
                let read = expr(&text);
                let expected = if unit.factor == 1.0 {
                    ten_to(total)
                } else if power == 1 {
                    // The nearest double to e.g. 3600 × 10⁻³ (mWh).
                    format!("{}e{total}", unit.factor).parse().unwrap()
                } else {
                    continue;
                };
                assert_eq!(read.factor, expected, "{text}");
                assert_eq!(read.dims, unit.dimension.powi(power), "{text}");
                checked += 1;
            }
        }
    }
    assert!(checked > 1000, "{checked}");
    // Prefixes and powers across a quotient, one rounding at the end.
    for (text, value) in [
        ("J/cm²", 1e4),
        ("g/cm³", 1e3),
        ("t/m³", 1e3),
        ("mm/kN", 1e-6),
        ("kN/mm²", 1e9),
        ("N/mm²", 1e6),
        ("mPa·s", 1e-3),
        ("cm⁴", 1e-8),
        ("mm⁴", 1e-12),
        ("MPa⁻¹", 1e-6),
        ("kWh", 3.6e6),
        ("km/h", 1000.0 / 3600.0),
        ("mm²/s", 1e-6),
        ("dm³", 1e-3),
        ("µL", 1e-9),
        ("mbar", 100.0),
    ] {
        assert_eq!(expr(text).factor, value, "{text}");
    }
}

// ---- The units of the fields and results ----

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

/// The dimension of every quantity, written out (exponents of kg, m, s, A,
/// K, mol, cd); `None` where they are not whole numbers.
fn dimension_of(q: Quantity) -> Option<[i32; 7]> {
    use Quantity::*;
    Some(match q {
        Dimensionless | Angle | Count => NONE,
        Mass => MASS,
        Length => LENGTH,
        Time => TIME,
        Velocity => VELOCITY,
        Acceleration => ACCELERATION,
        Force => FORCE,
        Stiffness => [1, 0, -2, 0, 0, 0, 0],
        Compliance => [-1, 0, 2, 0, 0, 0, 0],
        Damping => [1, 0, -1, 0, 0, 0, 0],
        InverseLength => [0, -1, 0, 0, 0, 0, 0],
        Pressure | EnergyDensity => PRESSURE,
        Energy | Moment => ENERGY,
        AngularFrequency | Rate | Frequency => PER_TIME,
        Area => [0, 2, 0, 0, 0, 0, 0],
        Volume | SectionModulus => [0, 3, 0, 0, 0, 0, 0],
        SecondMoment => [0, 4, 0, 0, 0, 0, 0],
        EnergyPerArea => [1, 0, -2, 0, 0, 0, 0],
        Viscosity => [1, -1, -1, 0, 0, 0, 0],
        CreepCompliance => [-1, 1, 2, 0, 0, 0, 0],
        Density => [1, -3, 0, 0, 0, 0, 0],
        Power => [1, 2, -3, 0, 0, 0, 0],
        MomentOfInertia => [1, 2, 0, 0, 0, 0, 0],
        SpecificEnergy => [0, 2, -2, 0, 0, 0, 0],
        Diffusivity => [0, 2, -1, 0, 0, 0, 0],
        HeatTransfer => [1, 0, -3, 0, -1, 0, 0],
        Conductivity => [1, 1, -3, 0, -1, 0, 0],
        StressIntensity | ContactCompliance => return None,
    })
}

#[test]
fn every_quantity_has_its_dimension() {
    for &q in Quantity::ALL {
        assert_eq!(q.dims(), dimension_of(q).map(Dimension), "{q:?}");
        assert_eq!(Quantity::ALL[q as usize], q);
    }
    assert_eq!(Quantity::Angle.si_unit().symbol, "rad");
    assert_eq!(
        Quantity::Angle.units()[0].symbol,
        "deg",
        "degrees by default"
    );
}

/// The units whose symbol stands for another unit expression, by a
/// convention of their quantity.
fn convention(q: Quantity, symbol: &str) -> Option<&'static str> {
    match (q, symbol) {
        // One cycle per second as an angular frequency (the SI's Hz is 1/s).
        (Quantity::AngularFrequency, "Hz") => Some("rev/s"),
        // Standard gravity as an acceleration (elsewhere the gram).
        (Quantity::Acceleration, "g") => Some("g₀"),
        _ => None,
    }
}

#[test]
fn every_offered_unit_reads_as_its_expression_over_the_table() {
    for (q, u) in all_units() {
        if u.symbol.is_empty() {
            // The pure number (a ratio or a count), written as nothing: no
            // expression names it.
            assert!(
                matches!(q, Quantity::Dimensionless | Quantity::Count),
                "{q:?}"
            );
            assert_eq!((u.factor, u.expression()), (1.0, None), "{q:?}");
            continue;
        }
        if q.dims().is_none() {
            // Pa·√m, m/N^(2/3): named by their spellings only; the factor is
            // that of the prefixed part, the rest is in SI base units.
            assert_eq!(u.expression(), None, "{q:?} {}", u.symbol);
            let part = u.symbol.split(['·', '/']).next().unwrap();
            assert_eq!(u.factor, expr(part).factor, "{q:?} {}", u.symbol);
            continue;
        }
        let reads = convention(q, u.symbol).unwrap_or(u.symbol);
        let e = expr(reads);
        assert_eq!(u.expression(), Some(e), "{q:?} {}", u.symbol);
        assert_eq!(u.factor.to_bits(), e.factor.to_bits(), "{q:?} {}", u.symbol);
        assert_eq!(Some(e.dims), q.dims(), "{q:?} {}", u.symbol);
        if convention(q, u.symbol).is_none() {
            assert_eq!(u.label, u.symbol, "{q:?}");
        }
    }
    assert_eq!(Quantity::Acceleration.find_unit("g").unwrap().label, "g₀");
}

/// Every unit the pickers offer, in their order, and the spellings of each
/// that were accepted before the unit table (issue #25, item 3): the
/// pickers must stay as they are and every spelling must still name its unit.
#[rustfmt::skip]
const OFFERED: &[(Quantity, &str, &[&str])] = {
    use Quantity::*;
    &[
        (Dimensionless, "", &["-"]),
        (Dimensionless, "%", &[]),
        (Mass, "kg", &[]),
        (Mass, "g", &[]),
        (Mass, "t", &[]),
        (Mass, "lb", &[]),
        (Length, "m", &[]),
        (Length, "µm", &["um", "μm"]),
        (Length, "mm", &[]),
        (Length, "cm", &[]),
        (Length, "km", &[]),
        (Length, "in", &[]),
        (Length, "ft", &[]),
        (Time, "s", &[]),
        (Time, "µs", &["us", "μs"]),
        (Time, "ms", &[]),
        (Time, "min", &[]),
        (Time, "h", &[]),
        (Velocity, "m/s", &[]),
        (Velocity, "mm/s", &[]),
        (Velocity, "km/h", &["kmh", "kph", "km/hr"]),
        (Velocity, "mph", &[]),
        (Velocity, "ft/s", &[]),
        (Acceleration, "m/s²", &["m/s^2", "m/s2"]),
        (Acceleration, "g", &["g₀", "gn", "g_n", "g0"]),
        (Force, "N", &[]),
        (Force, "kN", &[]),
        (Force, "MN", &[]),
        (Force, "lbf", &[]),
        (Stiffness, "N/m", &[]),
        (Stiffness, "N/mm", &[]),
        (Stiffness, "kN/m", &[]),
        (Stiffness, "kN/mm", &[]),
        (Stiffness, "MN/m", &[]),
        (Stiffness, "lbf/in", &[]),
        (Compliance, "m/N", &[]),
        (Compliance, "mm/N", &[]),
        (Compliance, "mm/kN", &[]),
        (Damping, "N·s/m", &["Ns/m", "N*s/m", "N s/m", "kg/s"]),
        (Damping, "kN·s/m", &["kNs/m", "kN*s/m", "kN s/m"]),
        (InverseLength, "1/m", &["/m", "m^-1", "m⁻¹"]),
        (InverseLength, "1/mm", &["/mm", "mm^-1", "mm⁻¹"]),
        (Pressure, "Pa", &[]),
        (Pressure, "kPa", &[]),
        (Pressure, "MPa", &[]),
        (Pressure, "GPa", &[]),
        (Pressure, "bar", &[]),
        (Pressure, "psi", &[]),
        (Energy, "J", &[]),
        (Energy, "mJ", &[]),
        (Energy, "kJ", &[]),
        (Energy, "ft·lbf", &["ft*lbf", "ft lbf", "ftlbf"]),
        (Angle, "deg", &["°", "degrees"]),
        (Angle, "rad", &[]),
        (AngularFrequency, "rad/s", &["1/s", "/s", "s^-1"]),
        (AngularFrequency, "Hz", &[]),
        (AngularFrequency, "rpm", &["1/min"]),
        (Rate, "1/s", &["/s", "s^-1", "s⁻¹"]),
        (Rate, "1/h", &["/h", "h^-1", "h⁻¹"]),
        (Area, "m²", &["m^2", "m2"]),
        (Area, "mm²", &["mm^2", "mm2"]),
        (Area, "cm²", &["cm^2", "cm2"]),
        (SecondMoment, "m⁴", &["m^4", "m4"]),
        (SecondMoment, "mm⁴", &["mm^4", "mm4"]),
        (SecondMoment, "cm⁴", &["cm^4", "cm4"]),
        (SectionModulus, "m³", &["m^3", "m3"]),
        (SectionModulus, "mm³", &["mm^3", "mm3"]),
        (SectionModulus, "cm³", &["cm^3", "cm3"]),
        (Moment, "N·m", &["Nm", "N*m", "N m"]),
        (Moment, "N·mm", &["Nmm", "N*mm", "N mm"]),
        (Moment, "kN·m", &["kNm", "kN*m", "kN m"]),
        (StressIntensity, "Pa·√m", &["Pa*m^0.5", "Pa m^0.5", "Pa√m", "Pa*sqrt(m)"]),
        (StressIntensity, "MPa·√m", &["MPa*m^0.5", "MPa m^0.5", "MPa√m", "MPa*sqrt(m)", "MPa m^1/2"]),
        (EnergyPerArea, "J/m²", &["J/m^2", "J/m2"]),
        (EnergyPerArea, "J/cm²", &["J/cm^2", "J/cm2"]),
        (EnergyPerArea, "kJ/m²", &["kJ/m^2", "kJ/m2"]),
        (EnergyDensity, "J/m³", &["J/m^3", "J/m3"]),
        (EnergyDensity, "kJ/m³", &["kJ/m^3", "kJ/m3"]),
        (EnergyDensity, "MJ/m³", &["MJ/m^3", "MJ/m3"]),
        (Viscosity, "Pa·s", &["Pa*s", "Pas", "Pa s"]),
        (Viscosity, "mPa·s", &["mPa*s", "mPas", "mPa s", "cP"]),
        (Viscosity, "MPa·s", &["MPa*s", "MPas", "MPa s"]),
        (Viscosity, "GPa·s", &["GPa*s", "GPas", "GPa s"]),
        (CreepCompliance, "Pa⁻¹", &["/Pa", "Pa^-1"]),
        (CreepCompliance, "MPa⁻¹", &["/MPa", "MPa^-1"]),
        (CreepCompliance, "GPa⁻¹", &["/GPa", "GPa^-1"]),
        (ContactCompliance, "m/N^(2/3)", &["m/N^2/3", "m·N^-2/3", "m N^-2/3", "m*N^-2/3"]),
        (ContactCompliance, "µm/N^(2/3)", &["um/N^(2/3)", "μm/N^(2/3)", "um/N^2/3", "µm/N^2/3"]),
        (Density, "kg/m³", &["kg/m^3", "kg/m3"]),
        (Density, "g/cm³", &["g/cm^3", "g/cm3"]),
        (Density, "t/m³", &["t/m^3", "t/m3"]),
        (Volume, "m³", &["m^3", "m3"]),
        (Volume, "mm³", &["mm^3", "mm3"]),
        (Volume, "cm³", &["cm^3", "cm3"]),
        (Volume, "L", &["l", "dm³", "dm^3", "dm3"]),
        (Power, "W", &[]),
        (Power, "kW", &[]),
        (MomentOfInertia, "kg·m²", &["kgm^2", "kg*m^2", "kg m^2", "kgm2"]),
        (SpecificEnergy, "J/kg", &[]),
        (SpecificEnergy, "kJ/kg", &[]),
        (Frequency, "Hz", &[]),
        (Frequency, "kHz", &[]),
        (Diffusivity, "m²/s", &["m^2/s", "m2/s"]),
        (Diffusivity, "mm²/s", &["mm^2/s", "mm2/s", "cSt"]),
        (HeatTransfer, "W/(m²·K)", &["W/(m^2*K)", "W/m^2K", "W/m2K"]),
        (Conductivity, "W/(m·K)", &["W/(m*K)", "W/mK"]),
        (Count, "", &[]),
    ]
};

#[test]
fn the_pickers_and_every_spelling_are_as_before() {
    for &q in Quantity::ALL {
        let listed: Vec<&str> = OFFERED
            .iter()
            .filter(|(o, ..)| *o == q)
            .map(|&(_, symbol, _)| symbol)
            .collect();
        let offered: Vec<&str> = q.units().iter().map(|u| u.symbol).collect();
        assert_eq!(offered, listed, "{q:?}");
    }
    for &(q, symbol, spellings) in OFFERED {
        let unit = q.find_unit(symbol).unwrap();
        assert_eq!(unit.symbol, symbol);
        for &spelling in spellings {
            assert_eq!(q.find_unit(spelling), Some(unit), "{q:?} “{spelling}”");
            let si = parse_quantity(&format!("3.7 {spelling}"), q, q.si_unit())
                .unwrap_or_else(|e| panic!("{q:?} “{spelling}”: {e}"));
            assert_eq!(si, unit.to_si(3.7), "{q:?} “{spelling}”");
        }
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
    all.extend(u.shorthands);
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

#[test]
fn the_unit_typed_after_a_number_in_either_decimal_format() {
    use impacts_core::units::{typed_unit_with, DecimalMark};
    assert_eq!(
        typed_unit_with("10 g", DecimalMark::Point).as_deref(),
        Some("g")
    );
    assert_eq!(
        typed_unit_with("1,5 N/mm", DecimalMark::Comma).as_deref(),
        Some("N/mm")
    );
    assert_eq!(
        typed_unit_with("1.5e3", DecimalMark::Point).as_deref(),
        Some("")
    );
    assert_eq!(typed_unit_with("mm", DecimalMark::Point), None);
}
