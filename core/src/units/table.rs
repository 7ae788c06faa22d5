//! The unit table: every unit the app reads, declared once, with its
//! symbol, the other spellings people type, its value in SI, its dimension
//! and whether SI prefixes apply. The unit-expression parser
//! (`expression.rs`) reads every unit through this table, prefixes and
//! powers included (`kN/mm²`, `µs`, `mm⁻¹`), and each quantity's offered
//! units are unit expressions over it (`Quantity::units`).
//!
//! Sources: SI Brochure, 9th ed. (BIPM 2019): tables 2 and 4 (base and
//! coherent derived units with special names), 7 (prefixes) and 8 (non-SI
//! units accepted for use with the SI: min, h, d, t, L, °); NIST SP 811
//! (2008), appendix B.8/B.9 (bar, watt hour, revolution, rpm and the
//! customary units: inch, foot, yard, mile, mile per hour, pound,
//! pound-force, kilogram-force, psi); ISO 80000-3:2019 (g_n). Every value
//! is the definition itself or a product or quotient of definitions, exact
//! to the rounding of one `f64` operation (those with π: exact in radians,
//! rounded once); `tests/units.rs` checks each against its definition.
//!
//! No unit here needs an offset (there is no temperature scale; K is the
//! kelvin itself).

use super::dimension::Dimension;

/// One unit of the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDef {
    /// The symbol, as the unit is shown: `m`, `°`, `g₀`.
    pub symbol: &'static str,
    /// Other spellings accepted when typed (`deg` for `°`, `l` for `L`).
    pub spellings: &'static [&'static str],
    /// One unit is `factor × 10^decade` SI units. The power of ten is kept
    /// apart so that prefixes and powers combine exactly: the gram is
    /// 1 × 10⁻³ kg, so the milligram is 1 × 10⁻⁶ kg, one rounding.
    pub factor: f64,
    pub decade: i32,
    pub dimension: Dimension,
    /// Whether SI prefixes apply (`kN`, `mm`, `µs`; not `kmin`).
    pub prefixes: bool,
}

impl UnitDef {
    /// The unit is worth `factor × 10^decade` SI units (`1.0` and `e(-3)`
    /// for the gram).
    const fn e(self, decade: i32) -> UnitDef {
        UnitDef { decade, ..self }
    }

    /// SI prefixes apply.
    const fn prefixed(self) -> UnitDef {
        UnitDef {
            prefixes: true,
            ..self
        }
    }

    /// Also typed as `spellings`.
    const fn spelled(self, spellings: &'static [&'static str]) -> UnitDef {
        UnitDef { spellings, ..self }
    }
}

/// A unit worth `factor` SI units of `dimension`, without prefixes.
const fn unit(symbol: &'static str, factor: f64, dimension: Dimension) -> UnitDef {
    UnitDef {
        symbol,
        spellings: &[],
        factor,
        decade: 0,
        dimension,
        prefixes: false,
    }
}

/// A coherent SI unit (factor 1) that takes prefixes.
const fn si(symbol: &'static str, dimension: Dimension) -> UnitDef {
    unit(symbol, 1.0, dimension).prefixed()
}

const NONE: Dimension = Dimension::NONE;
const MASS: Dimension = Dimension::new(1, 0, 0, 0, 0, 0, 0);
const LENGTH: Dimension = Dimension::new(0, 1, 0, 0, 0, 0, 0);
const TIME: Dimension = Dimension::new(0, 0, 1, 0, 0, 0, 0);
const FREQUENCY: Dimension = Dimension::new(0, 0, -1, 0, 0, 0, 0);
const VELOCITY: Dimension = Dimension::new(0, 1, -1, 0, 0, 0, 0);
const ACCELERATION: Dimension = Dimension::new(0, 1, -2, 0, 0, 0, 0);
const FORCE: Dimension = Dimension::new(1, 1, -2, 0, 0, 0, 0);
const PRESSURE: Dimension = Dimension::new(1, -1, -2, 0, 0, 0, 0);
const ENERGY: Dimension = Dimension::new(1, 2, -2, 0, 0, 0, 0);
const POWER: Dimension = Dimension::new(1, 2, -3, 0, 0, 0, 0);
const VOLUME: Dimension = Dimension::new(0, 3, 0, 0, 0, 0, 0);

const PI: f64 = std::f64::consts::PI;

/// Standard acceleration of gravity g_n = 9.806 65 m/s², exact by definition
/// (3rd CGPM 1901; ISO 80000-3:2019, item 3-9.1 remark; NIST SP 811 B.8).
/// This is the UNIT `g₀`; the default value of the gravity inputs is the
/// book's 9.81 m/s² (`physics::G_STANDARD`, decision D13), a different thing.
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// The international inch, 0.0254 m exactly (NIST SP 811 B.8; 1959).
const INCH: f64 = 0.0254;
/// The international pound, 0.453 592 37 kg exactly (NIST SP 811 B.8; 1959).
const POUND: f64 = 0.453_592_37;
/// The pound-force, the weight of a pound under g_n (NIST SP 811 B.8).
const POUND_FORCE: f64 = POUND * STANDARD_GRAVITY;
/// The pound-force per square inch (NIST SP 811 B.8).
const PSI: f64 = POUND_FORCE / (INCH * INCH);

/// Every unit. A symbol or spelling is found as it is before any prefixed
/// reading of it (`min` is the minute, `cd` the candela, `Pa` the pascal,
/// `mph` the mile per hour), so no entry may read as a prefixed other one
/// and no two entries share a spelling (`tests/units.rs` checks both).
pub static UNITS: &[UnitDef] = &[
    // SI base units (the kilogram is the prefixed gram).
    si("m", LENGTH),
    unit("g", 1.0, MASS).e(-3).prefixed(),
    si("s", TIME),
    si("A", Dimension::new(0, 0, 0, 1, 0, 0, 0)),
    si("K", Dimension::new(0, 0, 0, 0, 1, 0, 0)),
    si("mol", Dimension::new(0, 0, 0, 0, 0, 1, 0)),
    si("cd", Dimension::new(0, 0, 0, 0, 0, 0, 1)),
    // Coherent derived units with special names (the radian and the
    // steradian are of dimension one).
    si("rad", NONE),
    si("sr", NONE),
    si("Hz", FREQUENCY),
    si("N", FORCE),
    si("Pa", PRESSURE),
    si("J", ENERGY),
    si("W", POWER),
    si("C", Dimension::new(0, 0, 1, 1, 0, 0, 0)),
    si("V", Dimension::new(1, 2, -3, -1, 0, 0, 0)),
    // The watt hour, 3600 J, so that kWh reads.
    unit("Wh", 3600.0, ENERGY).prefixed(),
    // Non-SI units accepted for use with the SI (SI Brochure table 8; the
    // bar, 10⁵ Pa, is in NIST SP 811 table 6).
    unit("min", 60.0, TIME),
    unit("h", 3600.0, TIME),
    unit("d", 86_400.0, TIME),
    unit("t", 1.0, MASS).e(3),
    unit("L", 1.0, VOLUME).e(-3).prefixed().spelled(&["l"]),
    unit("bar", 1.0, PRESSURE).e(5).prefixed(),
    unit("°", PI / 180.0, NONE).spelled(&["deg"]),
    // One revolution, 2π rad, and the revolution per minute (NIST SP 811 B.8).
    unit("rev", 2.0 * PI, NONE),
    unit("rpm", 2.0 * PI / 60.0, FREQUENCY),
    unit("%", 1.0, NONE).e(-2),
    // The kilometre per hour written as one word, as people type it.
    unit("kmh", 1000.0 / 3600.0, VELOCITY).spelled(&["kph"]),
    // Standard gravity as a unit of acceleration (`g` is the gram here; an
    // acceleration field reads a plain `g` as g₀, see `Quantity::units`).
    unit("g₀", STANDARD_GRAVITY, ACCELERATION).spelled(&["gn", "g_n"]),
    // Customary units, exact by the 1959 international yard and pound.
    unit("in", INCH, LENGTH),
    unit("ft", 0.3048, LENGTH),
    unit("yd", 0.9144, LENGTH),
    unit("mi", 1609.344, LENGTH),
    unit("mph", 0.44704, VELOCITY),
    unit("lb", POUND, MASS).spelled(&["lbm"]),
    unit("lbf", POUND_FORCE, FORCE),
    unit("kgf", STANDARD_GRAVITY, FORCE),
    unit("psi", PSI, PRESSURE),
    unit("ksi", PSI, PRESSURE).e(3),
];

/// SI prefixes (SI Brochure table 7), two-letter `da` before `d`; `u` and
/// the Greek `μ` are accepted for the micro sign `µ`.
pub static PREFIXES: &[(&str, i32)] = &[
    ("Q", 30),
    ("R", 27),
    ("Y", 24),
    ("Z", 21),
    ("E", 18),
    ("P", 15),
    ("T", 12),
    ("G", 9),
    ("M", 6),
    ("k", 3),
    ("h", 2),
    ("da", 1),
    ("d", -1),
    ("c", -2),
    ("m", -3),
    ("µ", -6),
    ("μ", -6),
    ("u", -6),
    ("n", -9),
    ("p", -12),
    ("f", -15),
    ("a", -18),
    ("z", -21),
    ("y", -24),
    ("r", -27),
    ("q", -30),
];

/// The unit spelled `symbol` (its symbol or another spelling).
pub(crate) fn find(symbol: &str) -> Option<&'static UnitDef> {
    UNITS
        .iter()
        .find(|u| u.symbol == symbol || u.spellings.contains(&symbol))
}
