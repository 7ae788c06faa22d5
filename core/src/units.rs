//! Physical quantities, their units, parsing of typed values such as
//! `10 km/h` or `500N/mm`, and formatting of results.
//!
//! The core works in SI `f64`; units live only at this edge. Every unit is
//! declared once, in the unit table (`units/table.rs`). A quantity offers
//! units written as unit expressions over that table (`QUANTITIES`):
//! their factors, and the quantity's dimension, come from reading them.

use std::sync::OnceLock;

use thiserror::Error;

use crate::message::{display_as_message, message, Key, Message, MessageArg};

mod dimension;
pub(crate) mod expression;
pub mod table;

pub use dimension::Dimension;
pub use expression::{parse_unit_expression, UnitExpr, UnitExprError};
pub use table::STANDARD_GRAVITY;

/// A unit of a quantity: `si = value × factor`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Canonical symbol, shown in unit pickers and written into URLs: a
    /// unit expression (`N/mm`, `kN·s/m`), or a convention of its quantity
    /// (see `QUANTITIES`).
    pub symbol: &'static str,
    /// How the unit is shown in pickers and results (the symbol, except
    /// where a symbol alone could be misread: `g₀` for standard gravity).
    pub label: &'static str,
    /// Other spellings accepted when typed that are no unit expression of
    /// this unit (`Nmm`, `Pas`, `cSt`); every unit expression that reads as
    /// it is accepted anyway (`N*mm`, `N mm`, `mm^-1`, `mm⁻¹`).
    pub shorthands: &'static [&'static str],
    /// Multiply a value in this unit by `factor` to get SI.
    pub factor: f64,
    /// What the unit reads as, where typed unit expressions may name it.
    expression: Option<UnitExpr>,
}

impl Unit {
    /// A value in this unit, in SI. Units below SI divide by their exact
    /// inverse (`20 µm` → `20 / 1e6`), so decimal prefixes round-trip exactly.
    pub fn to_si(&self, value: f64) -> f64 {
        to_si_by(self.factor, value)
    }

    /// An SI value in this unit.
    pub fn from_si(&self, si: f64) -> f64 {
        match exact_inverse(self.factor) {
            Some(inverse) => si * inverse,
            None => si / self.factor,
        }
    }

    /// The unit expression that typed text must read as to name this unit
    /// (`N/mm` for `N·mm⁻¹`); `None` for the pure number, written as
    /// nothing, and for units whose dimension has exponents that are not
    /// whole numbers (Pa·√m), which are named only by their spellings.
    pub fn expression(&self) -> Option<UnitExpr> {
        self.expression
    }
}

/// `value × factor`, dividing by the exact inverse where the factor is a
/// reciprocal of a whole number (`20 µm` → `20 / 1e6`), so that decimal
/// prefixes round-trip exactly.
fn to_si_by(factor: f64, value: f64) -> f64 {
    match exact_inverse(factor) {
        Some(inverse) => value / inverse,
        None => value * factor,
    }
}

fn exact_inverse(factor: f64) -> Option<f64> {
    if factor >= 1.0 {
        return None;
    }
    let inverse = 1.0 / factor;
    let rounded = (inverse * 1e6).round() / 1e6;
    ((inverse - rounded).abs() < 1e-9 * inverse).then_some(rounded)
}

/// The kinds of value a calculator field or result can hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    Dimensionless,
    Mass,
    Length,
    Time,
    Velocity,
    Acceleration,
    Force,
    Stiffness,
    Compliance,
    Damping,
    InverseLength,
    Pressure,
    Energy,
    Angle,
    AngularFrequency,
    /// A rate of decay, 1/s (e.g. the damping “frequency” N = b/2m).
    Rate,
    /// Cross-section area, m².
    Area,
    /// Second moment of area J, m⁴.
    SecondMoment,
    /// Section modulus Z, m³.
    SectionModulus,
    /// Bending moment, N·m.
    Moment,
    /// Stress intensity factor K, Pa·√m.
    StressIntensity,
    /// Energy per unit area (fracture energy G, notch toughness KC), J/m².
    EnergyPerArea,
    /// Energy per unit volume (strain-energy density), J/m³.
    EnergyDensity,
    /// Dynamic viscosity η, Pa·s.
    Viscosity,
    /// Creep compliance (strain per stress), 1/Pa.
    CreepCompliance,
    /// Hertz contact compliance y/F^(2/3), m/N^(2/3).
    ContactCompliance,
    /// Mass per volume, kg/m³.
    Density,
    /// Volume; also the section moduli Z, Z_pl of bending.
    Volume,
    Power,
    MomentOfInertia,
    /// Energy per unit mass (specific energy absorption), J/kg.
    SpecificEnergy,
    /// Cycles per second, Hz (f = ω/2π).
    Frequency,
    /// Kinematic viscosity or thermal diffusivity, m²/s.
    Diffusivity,
    /// Heat-transfer coefficient, W/(m²·K).
    HeatTransfer,
    /// Thermal conductivity, W/(m·K).
    Conductivity,
    /// A number of things (forces, absorbers, round trips): a pure number
    /// with no unit to choose, not even `%`.
    Count,
}

/// One unit that a quantity offers.
#[derive(Debug, Clone, Copy)]
struct Offer {
    /// The symbol, a unit expression over the unit table.
    symbol: &'static str,
    /// How it is shown, where not as its symbol.
    label: &'static str,
    /// The unit expression it stands for, where that is not its symbol (a
    /// convention of the quantity).
    reads: &'static str,
    /// Spellings that are no unit expression of it.
    shorthands: &'static [&'static str],
}

/// The unit `symbol`, a unit expression; `""` is the pure number.
const fn offer(symbol: &'static str) -> Offer {
    Offer {
        symbol,
        label: symbol,
        reads: symbol,
        shorthands: &[],
    }
}

impl Offer {
    /// Also typed as `shorthands`.
    const fn or(self, shorthands: &'static [&'static str]) -> Offer {
        Offer { shorthands, ..self }
    }

    /// Shown as `label`.
    const fn shown(self, label: &'static str) -> Offer {
        Offer { label, ..self }
    }

    /// Stands for the unit expression `reads`.
    const fn reads(self, reads: &'static str) -> Offer {
        Offer { reads, ..self }
    }
}

/// What a field of a quantity reads, beyond the spellings of its units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Typed {
    /// Any unit expression of its dimension, offered or not (`2 yd`,
    /// `1 kWh`, `10 ksi`).
    AnyUnit,
    /// Only unit expressions equal to one of its units: where one dimension
    /// holds other quantities (ratios and angles are both of dimension one,
    /// `5 %` is no angle), or where a unit is a convention (`Hz` counts
    /// cycles as an angular frequency, so `kHz` would be ambiguous).
    ItsUnits,
    /// Only the spellings of its units: their dimension has exponents that
    /// are not whole numbers (Pa·√m, m/N^(2/3)), which unit expressions do
    /// not write. Each unit `reads` as its factor's part (`MPa` of `MPa·√m`);
    /// the rest is in SI base units (√m, N^(-2/3)), of factor 1.
    Spelled,
}

/// All that is declared of one quantity.
#[derive(Debug, Clone, Copy)]
struct Declaration {
    quantity: Quantity,
    /// The language-table key of its name, used in messages.
    name: Key,
    /// The units it offers, in the order of the pickers.
    units: &'static [Offer],
    /// Which of `units` is its SI unit (the first, but for angles).
    si: usize,
    typed: Typed,
}

const fn declare(quantity: Quantity, name: Key, units: &'static [Offer]) -> Declaration {
    Declaration {
        quantity,
        name,
        units,
        si: 0,
        typed: Typed::AnyUnit,
    }
}

impl Declaration {
    const fn typed(self, typed: Typed) -> Declaration {
        Declaration { typed, ..self }
    }

    const fn si_unit(self, si: usize) -> Declaration {
        Declaration { si, ..self }
    }
}

/// Every quantity, in the order of [`Quantity`]'s variants (checked when
/// compiling): its name, its units, what its fields read.
///
/// The units are unit expressions over the unit table (`units/table.rs`),
/// so each factor is read from its expression and checked by
/// `tests/units.rs` against its defining value (SI Brochure, 9th ed.;
/// NIST SP 811 appendix B; ISO 80000-3). The conventions that are not the
/// SI's own are written out:
/// - a pure number is written as nothing (`""`, also `-`), and `%` is 0.01;
/// - angles are shown in degrees by default (listed first; radians are SI);
/// - `Hz` as an angular frequency is one cycle per second, `rev/s` =
///   2π rad/s (the SI's Hz is 1/s, which is 1 rad/s), and `1/min` counts
///   revolutions as `rpm` does;
/// - `g` as an acceleration is standard gravity g₀ (elsewhere the gram).
const QUANTITIES: &[Declaration] = {
    use key::*;
    use Quantity::*;
    use Typed::*;
    &[
        declare(
            Dimensionless,
            QUANTITY_DIMENSIONLESS,
            &[offer("").or(&["-"]), offer("%")],
        )
        .typed(ItsUnits),
        declare(
            Mass,
            QUANTITY_MASS,
            &[offer("kg"), offer("g"), offer("t"), offer("lb")],
        ),
        declare(
            Length,
            QUANTITY_LENGTH,
            &[
                offer("m"),
                offer("µm"),
                offer("mm"),
                offer("cm"),
                offer("km"),
                offer("in"),
                offer("ft"),
            ],
        ),
        declare(
            Time,
            QUANTITY_TIME,
            &[
                offer("s"),
                offer("µs"),
                offer("ms"),
                offer("min"),
                offer("h"),
            ],
        ),
        declare(
            Velocity,
            QUANTITY_VELOCITY,
            &[
                offer("m/s"),
                offer("mm/s"),
                offer("km/h").or(&["km/hr"]),
                offer("mph"),
                offer("ft/s"),
            ],
        ),
        declare(
            Acceleration,
            QUANTITY_ACCELERATION,
            &[
                offer("m/s²"),
                // The unit g is standard gravity g_n, not the gravity
                // input's default 9.81 m/s² (physics::G_STANDARD).
                offer("g").reads("g₀").shown("g₀").or(&["g0"]),
            ],
        ),
        declare(
            Force,
            QUANTITY_FORCE,
            &[offer("N"), offer("kN"), offer("MN"), offer("lbf")],
        ),
        declare(
            Stiffness,
            QUANTITY_STIFFNESS,
            &[
                offer("N/m"),
                offer("N/mm"),
                offer("kN/m"),
                offer("kN/mm"),
                offer("MN/m"),
                offer("lbf/in"),
            ],
        ),
        declare(
            Compliance,
            QUANTITY_COMPLIANCE,
            &[offer("m/N"), offer("mm/N"), offer("mm/kN")],
        ),
        declare(
            Damping,
            QUANTITY_DAMPING,
            &[offer("N·s/m").or(&["Ns/m"]), offer("kN·s/m").or(&["kNs/m"])],
        ),
        declare(
            InverseLength,
            QUANTITY_INVERSE_LENGTH,
            &[offer("1/m"), offer("1/mm")],
        ),
        declare(
            Pressure,
            QUANTITY_PRESSURE,
            &[
                offer("Pa"),
                offer("kPa"),
                offer("MPa"),
                offer("GPa"),
                offer("bar"),
                offer("psi"),
            ],
        ),
        declare(
            Energy,
            QUANTITY_ENERGY,
            &[
                offer("J"),
                offer("mJ"),
                offer("kJ"),
                offer("ft·lbf").or(&["ftlbf"]),
            ],
        ),
        declare(
            Angle,
            QUANTITY_ANGLE,
            &[offer("deg").or(&["degrees"]), offer("rad")],
        )
        .si_unit(1)
        .typed(ItsUnits),
        declare(
            AngularFrequency,
            QUANTITY_ANGULAR_FREQUENCY,
            &[
                offer("rad/s"),
                offer("Hz").reads("rev/s"),
                offer("rpm").or(&["1/min"]),
            ],
        )
        .typed(ItsUnits),
        declare(Rate, QUANTITY_RATE, &[offer("1/s"), offer("1/h")]),
        declare(
            Area,
            QUANTITY_AREA,
            &[offer("m²"), offer("mm²"), offer("cm²")],
        ),
        declare(
            SecondMoment,
            QUANTITY_SECOND_MOMENT,
            &[offer("m⁴"), offer("mm⁴"), offer("cm⁴")],
        ),
        declare(
            SectionModulus,
            QUANTITY_SECTION_MODULUS,
            &[offer("m³"), offer("mm³"), offer("cm³")],
        ),
        declare(
            Moment,
            QUANTITY_MOMENT,
            &[
                offer("N·m").or(&["Nm"]),
                offer("N·mm").or(&["Nmm"]),
                offer("kN·m").or(&["kNm"]),
            ],
        ),
        declare(
            StressIntensity,
            QUANTITY_STRESS_INTENSITY,
            &[
                offer("Pa·√m")
                    .reads("Pa")
                    .or(&["Pa*m^0.5", "Pa m^0.5", "Pa√m", "Pa*sqrt(m)"]),
                offer("MPa·√m").reads("MPa").or(&[
                    "MPa*m^0.5",
                    "MPa m^0.5",
                    "MPa√m",
                    "MPa*sqrt(m)",
                    "MPa m^1/2",
                ]),
            ],
        )
        .typed(Spelled),
        declare(
            EnergyPerArea,
            QUANTITY_ENERGY_PER_AREA,
            &[offer("J/m²"), offer("J/cm²"), offer("kJ/m²")],
        ),
        declare(
            EnergyDensity,
            QUANTITY_ENERGY_DENSITY,
            &[offer("J/m³"), offer("kJ/m³"), offer("MJ/m³")],
        ),
        declare(
            Viscosity,
            QUANTITY_VISCOSITY,
            &[
                offer("Pa·s").or(&["Pas"]),
                offer("mPa·s").or(&["mPas", "cP"]),
                offer("MPa·s").or(&["MPas"]),
                offer("GPa·s").or(&["GPas"]),
            ],
        ),
        declare(
            CreepCompliance,
            QUANTITY_CREEP_COMPLIANCE,
            &[offer("Pa⁻¹"), offer("MPa⁻¹"), offer("GPa⁻¹")],
        ),
        declare(
            ContactCompliance,
            QUANTITY_CONTACT_COMPLIANCE,
            &[
                offer("m/N^(2/3)")
                    .reads("m")
                    .or(&["m/N^2/3", "m·N^-2/3", "m N^-2/3", "m*N^-2/3"]),
                offer("µm/N^(2/3)").reads("µm").or(&[
                    "um/N^(2/3)",
                    "μm/N^(2/3)",
                    "um/N^2/3",
                    "µm/N^2/3",
                ]),
            ],
        )
        .typed(Spelled),
        declare(
            Density,
            QUANTITY_DENSITY,
            &[offer("kg/m³"), offer("g/cm³"), offer("t/m³")],
        ),
        declare(
            Volume,
            QUANTITY_VOLUME,
            &[offer("m³"), offer("mm³"), offer("cm³"), offer("L")],
        ),
        declare(Power, QUANTITY_POWER, &[offer("W"), offer("kW")]),
        declare(
            MomentOfInertia,
            QUANTITY_MOMENT_OF_INERTIA,
            &[offer("kg·m²").or(&["kgm^2", "kgm2"])],
        ),
        declare(
            SpecificEnergy,
            QUANTITY_SPECIFIC_ENERGY,
            &[offer("J/kg"), offer("kJ/kg")],
        ),
        declare(Frequency, QUANTITY_FREQUENCY, &[offer("Hz"), offer("kHz")]),
        declare(
            Diffusivity,
            QUANTITY_DIFFUSIVITY,
            &[offer("m²/s"), offer("mm²/s").or(&["cSt"])],
        ),
        declare(
            HeatTransfer,
            QUANTITY_HEAT_TRANSFER,
            &[offer("W/(m²·K)").or(&["W/m^2K", "W/m2K"])],
        ),
        declare(
            Conductivity,
            QUANTITY_CONDUCTIVITY,
            &[offer("W/(m·K)").or(&["W/mK"])],
        ),
        declare(Count, QUANTITY_COUNT, &[offer("")]).typed(ItsUnits),
    ]
};

// `QUANTITIES[q as usize]` declares `q`.
const _: () = {
    let mut i = 0;
    while i < QUANTITIES.len() {
        assert!(QUANTITIES[i].quantity as usize == i);
        i += 1;
    }
};

impl Quantity {
    /// Every quantity, in the order of declaration: `ALL[q as usize] == q`.
    pub const ALL: &'static [Quantity] = &{
        let mut all = [Quantity::Dimensionless; QUANTITIES.len()];
        let mut i = 0;
        while i < all.len() {
            all[i] = QUANTITIES[i].quantity;
            i += 1;
        }
        all
    };
}

/// A quantity's units and dimension, read from its declaration.
struct Built {
    units: Vec<Unit>,
    dimension: Option<Dimension>,
}

impl Declaration {
    fn build(&self) -> Built {
        let spelled = self.typed == Typed::Spelled;
        let units: Vec<Unit> = self
            .units
            .iter()
            .map(|offer| {
                let reading = match offer.reads {
                    "" => UnitExpr::ONE,
                    reads => match parse_unit_expression(reads) {
                        Ok(reading) => reading,
                        Err(_) => panic!("an offered unit is no unit expression"),
                    },
                };
                Unit {
                    symbol: offer.symbol,
                    label: offer.label,
                    shorthands: offer.shorthands,
                    factor: reading.factor,
                    expression: (!spelled && !offer.reads.is_empty()).then_some(reading),
                }
            })
            .collect();
        let dimension = if spelled {
            None
        } else {
            Some(
                units[self.si]
                    .expression
                    .map_or(Dimension::NONE, |e| e.dims),
            )
        };
        Built { units, dimension }
    }
}

impl Quantity {
    fn declaration(self) -> &'static Declaration {
        &QUANTITIES[self as usize]
    }

    /// The units and dimension of this quantity, read from [`QUANTITIES`]
    /// at first use: about 100 short unit expressions, 0.1–0.2 ms natively.
    fn built(self) -> &'static Built {
        static BUILT: OnceLock<Vec<Built>> = OnceLock::new();
        &BUILT.get_or_init(|| QUANTITIES.iter().map(Declaration::build).collect())[self as usize]
    }

    /// The units this quantity offers, in the order of the pickers; the first
    /// is SI, but for angles, which are shown in degrees unless chosen
    /// otherwise ([`Quantity::si_unit`] is the radian).
    pub fn units(self) -> &'static [Unit] {
        &self.built().units
    }

    /// The dimension of this quantity, that of its SI unit; `None` where its
    /// exponents are not whole numbers (Pa·√m, m/N^(2/3)).
    pub fn dims(self) -> Option<Dimension> {
        self.built().dimension
    }

    /// The language-table key of the quantity's name, used in messages.
    pub fn name_key(self) -> Key {
        self.declaration().name
    }

    /// The SI unit of this quantity (angles: the first listed, degrees, are
    /// the display default; radians are SI).
    pub fn si_unit(self) -> Unit {
        self.units()[self.declaration().si]
    }

    /// The unit with this symbol, or SI if there is none (a display unit
    /// always exists).
    pub fn unit_or_si(self, symbol: &str) -> Unit {
        self.find_unit(symbol).unwrap_or_else(|| self.si_unit())
    }

    /// Finds one of this quantity's units by its symbol, a shorthand, or any
    /// spelling that reads as the same unit expression (`/mm`, `mm⁻¹`,
    /// `N·mm^-1`, `km / h`).
    pub fn find_unit(self, symbol: &str) -> Option<Unit> {
        let s = symbol.trim();
        let spelled = |text: &str| {
            self.units()
                .iter()
                .find(|u| u.symbol == text || u.shorthands.contains(&text))
                .copied()
        };
        if let Some(unit) = spelled(s) {
            return Some(unit);
        }
        let squeezed: String = s.chars().filter(|c| !c.is_whitespace()).collect();
        if let Some(unit) = spelled(&squeezed) {
            return Some(unit);
        }
        let typed = parse_unit_expression(s).ok()?;
        let same = || {
            self.units()
                .iter()
                .filter(move |u| u.expression.is_some_and(|e| e.same_unit(&typed)))
        };
        // Of two equal units (N/mm and kN/m), the one spelled as typed.
        same()
            .find(|u| expression::same_spelling(u.symbol, s))
            .or_else(|| same().next())
            .copied()
    }

    /// The factor to SI of a typed unit: one of [`Quantity::units`], or any
    /// unit expression of this quantity's dimension where that is
    /// unambiguous ([`Typed::AnyUnit`]).
    fn factor_of(self, symbol: &str) -> Option<f64> {
        if let Some(unit) = self.find_unit(symbol) {
            return Some(unit.factor);
        }
        let typed = parse_unit_expression(symbol).ok()?;
        (self.declaration().typed == Typed::AnyUnit && Some(typed.dims) == self.dims())
            .then_some(typed.factor)
    }

    /// The units a field of this quantity offers, for messages: `m, mm, km`.
    fn accepted_units(self) -> MessageArg {
        MessageArg::List(
            self.units()
                .iter()
                .map(|u| {
                    if u.symbol.is_empty() {
                        Message::key(key::QUANTITY_NO_UNIT).into()
                    } else {
                        u.label.into()
                    }
                })
                .collect(),
        )
    }
}

/// `si` of quantity `q` for a message, in its unit with symbol `unit` (SI
/// if it has none): written as a result is, `62.11 kN`.
pub fn measure(si: f64, q: Quantity, unit: &str) -> MessageArg {
    let unit = q.unit_or_si(unit);
    MessageArg::Measure {
        value: unit.from_si(si),
        unit: unit.label,
    }
}

/// Whether the SI values `a` and `b` of quantity `q` read differently where
/// a message shows them ([`measure`]: four significant digits in `unit`).
pub fn differ_as_shown(a: f64, b: f64, q: Quantity, unit: &str) -> bool {
    let unit = q.unit_or_si(unit);
    let shown = |v: f64| format_sig(unit.from_si(v), 4);
    shown(a) != shown(b)
}

/// How typed numbers mark decimals. Links always use [`DecimalMark::Point`]
/// with comma-separated lists; typed input follows the language: with a
/// decimal comma (Czech), `,` is the decimal mark and lists are separated
/// by `;` only.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DecimalMark {
    #[default]
    Point,
    Comma,
}

impl DecimalMark {
    /// The characters that separate the items of a typed list.
    pub fn list_separators(self) -> &'static [char] {
        match self {
            DecimalMark::Point => &[',', ';'],
            DecimalMark::Comma => &[';'],
        }
    }
}

/// Why a typed value could not be read.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ParseError {
    Empty,
    NotANumber(String),
    UnknownUnit { unit: String, quantity: Quantity },
    Overflow,
    Separator(String),
}

impl ParseError {
    /// What is wrong, as a key of the language tables and its arguments.
    pub fn message(&self) -> Message {
        match self {
            ParseError::Empty => Message::key(key::PARSE_EMPTY),
            ParseError::NotANumber(text) => message!(key::PARSE_NOT_A_NUMBER, text.clone()),
            ParseError::UnknownUnit { unit, quantity } => message!(
                key::PARSE_UNKNOWN_UNIT,
                unit.clone(),
                Message::key(quantity.name_key()),
                quantity.accepted_units()
            ),
            ParseError::Overflow => Message::key(key::PARSE_OVERFLOW),
            ParseError::Separator(text) => message!(key::PARSE_SEPARATOR, text.clone()),
        }
    }
}

display_as_message!(ParseError);

/// Splits typed text into its leading number and the rest (the unit).
fn split_number(text: &str) -> Option<(f64, &str)> {
    let bytes = text.as_bytes();
    let mut end = 0;
    if end < bytes.len() && (bytes[end] == b'+' || bytes[end] == b'-') {
        end += 1;
    }
    let digits_start = end;
    while end < bytes.len() && bytes[end].is_ascii_digit() {
        end += 1;
    }
    if end < bytes.len() && bytes[end] == b'.' {
        end += 1;
        while end < bytes.len() && bytes[end].is_ascii_digit() {
            end += 1;
        }
    }
    let mantissa = &text[digits_start..end];
    if mantissa.is_empty() || mantissa == "." {
        return None;
    }
    // An exponent counts only if it is complete ("2e" is not a number).
    if end < bytes.len() && (bytes[end] == b'e' || bytes[end] == b'E') {
        let mut exp_end = end + 1;
        if exp_end < bytes.len() && (bytes[exp_end] == b'+' || bytes[exp_end] == b'-') {
            exp_end += 1;
        }
        let exp_digits = exp_end;
        while exp_end < bytes.len() && bytes[exp_end].is_ascii_digit() {
            exp_end += 1;
        }
        if exp_end == exp_digits {
            return None;
        }
        end = exp_end;
    }
    let value = crate::decimal::parse(&text[..end])?;
    Some((value, &text[end..]))
}

/// Reads a typed value of quantity `q`. A bare number is in `default_unit`;
/// a number followed by a unit symbol is in that unit. Returns SI.
pub fn parse_quantity(text: &str, q: Quantity, default_unit: Unit) -> Result<f64, ParseError> {
    parse_quantity_with(text, q, default_unit, DecimalMark::Point)
}

/// [`parse_quantity`] with the given decimal mark (`1,5 mm` with
/// [`DecimalMark::Comma`]; a decimal point is understood there too).
pub fn parse_quantity_with(
    text: &str,
    q: Quantity,
    default_unit: Unit,
    mark: DecimalMark,
) -> Result<f64, ParseError> {
    let separator = || ParseError::Separator(text.trim().to_string());
    let normalised = normalise_minus(text);
    if normalised.is_empty() {
        return Err(ParseError::Empty);
    }
    let normalised = match mark {
        DecimalMark::Point => normalised,
        DecimalMark::Comma if normalised.contains('.') && normalised.contains(',') => {
            return Err(separator())
        }
        DecimalMark::Comma => normalised.replacen(',', ".", 1),
    };
    let (value, rest) =
        split_number(&normalised).ok_or_else(|| ParseError::NotANumber(text.trim().to_string()))?;
    let rest = rest.trim();
    if rest.is_empty() {
        return finite(default_unit.to_si(value));
    }
    match q.factor_of(rest) {
        Some(factor) => finite(to_si_by(factor, value)),
        // "1,5", "1.5.3" or "1 000": a decimal comma or a thousands
        // separator, not a unit ("3.7 1/mm" is a unit).
        None if rest.starts_with(|c: char| c == ',' || c == '.' || c.is_ascii_digit()) => {
            Err(separator())
        }
        None => Err(ParseError::UnknownUnit {
            unit: rest.to_string(),
            quantity: q,
        }),
    }
}

fn finite(si: f64) -> Result<f64, ParseError> {
    if si.is_finite() {
        Ok(si)
    } else {
        Err(ParseError::Overflow)
    }
}

/// Typed minus signs (Unicode minus, en dash) as ASCII `-`.
fn normalise_minus(text: &str) -> String {
    text.trim().replace(['−', '–'], "-")
}

/// Splits text into its leading number and the rest (the unit), both
/// trimmed; a Unicode minus is returned as `-`.
pub fn split_number_text(text: &str) -> Option<(String, String)> {
    let normalised = normalise_minus(text);
    let (_, rest) = split_number(&normalised)?;
    let number = normalised[..normalised.len() - rest.len()].to_string();
    Some((number, rest.trim().to_string()))
}

/// Does the typed text carry its own unit (so the field's unit picker does
/// not apply)?
pub fn has_explicit_unit(text: &str) -> bool {
    has_explicit_unit_with(text, DecimalMark::Point)
}

/// [`has_explicit_unit`] of text typed with the decimal mark `mark` (with a
/// comma, `3,925` is a bare number).
pub fn has_explicit_unit_with(text: &str, mark: DecimalMark) -> bool {
    typed_unit_with(text, mark).is_some_and(|unit| !unit.is_empty())
}

/// The unit typed after the number of `text` (empty where there is none),
/// read with the decimal mark `mark`; `None` where `text` holds no number.
pub fn typed_unit_with(text: &str, mark: DecimalMark) -> Option<String> {
    let text = match mark {
        DecimalMark::Point => text.to_string(),
        DecimalMark::Comma => text.replacen(',', ".", 1),
    };
    split_number_text(&text).map(|(_, rest)| rest)
}

/// Formats `value` with `sig` significant digits: plain decimals for
/// magnitudes from 1e-3 to below 1e6, otherwise `m × 10ⁿ`.
pub fn format_sig(value: f64, sig: usize) -> String {
    if !value.is_finite() {
        return "—".to_string();
    }
    if value == 0.0 {
        return "0".to_string();
    }
    let sig = sig.max(1);
    // The exponent after rounding to `sig` digits, from Rust's own
    // scientific formatting (no scaling, so no overflow for tiny values).
    let scientific = crate::decimal::scientific(value, sig - 1);
    let (mantissa, exponent) = scientific.split_once('e').unwrap_or((&scientific, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    if (-3..6).contains(&exponent) {
        let decimals = (sig as i32 - 1 - exponent).max(0) as usize;
        let rounded = crate::decimal::parse(&scientific).unwrap_or(value);
        crate::decimal::fixed(rounded, decimals).replace('-', "−")
    } else {
        format!("{mantissa} × 10{}", superscript(i64::from(exponent))).replace('-', "−")
    }
}

/// A whole number in subscript digits (`12` → `₁₂`), for indices such as φ₁, Π₂.
pub fn subscript(n: usize) -> String {
    n.to_string()
        .chars()
        .map(|c| {
            c.to_digit(10)
                .and_then(|d| char::from_u32(0x2080 + d))
                .unwrap_or(c)
        })
        .collect()
}

/// An integer in superscript digits (`-3` → `⁻³`).
pub fn superscript(n: i64) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}

/// `value` rounded to `sig` significant digits (for values set by dragging).
pub fn round_sig(value: f64, sig: i32) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    let scale = 10f64.powi(sig - 1 - value.abs().log10().floor() as i32);
    (value * scale).round() / scale
}

/// A number for an input field or URL: 12 significant digits with trailing
/// zeros trimmed, so unit switches show `10`, not `10.000000000000002`.
pub fn format_plain(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return "0".to_string();
    }
    let magnitude = value.abs();
    if (1e-4..1e12).contains(&magnitude) {
        let decimals = (11 - magnitude.log10().floor() as i32).max(0) as usize;
        let text = crate::decimal::fixed(value, decimals);
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        }
    } else {
        let text = crate::decimal::scientific(value, 11);
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        format!("{mantissa}e{exponent}")
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        PARSE_EMPTY = "error.parse.empty",
        PARSE_NOT_A_NUMBER = "error.parse.not_a_number",
        PARSE_OVERFLOW = "error.parse.overflow",
        PARSE_SEPARATOR = "error.parse.separator",
        PARSE_UNKNOWN_UNIT = "error.parse.unknown_unit",
        QUANTITY_ACCELERATION = "quantity.acceleration",
        QUANTITY_ANGLE = "quantity.angle",
        QUANTITY_ANGULAR_FREQUENCY = "quantity.angular_frequency",
        QUANTITY_AREA = "quantity.area",
        QUANTITY_COMPLIANCE = "quantity.compliance",
        QUANTITY_CONDUCTIVITY = "quantity.conductivity",
        QUANTITY_COUNT = "quantity.count",
        QUANTITY_CONTACT_COMPLIANCE = "quantity.contact_compliance",
        QUANTITY_CREEP_COMPLIANCE = "quantity.creep_compliance",
        QUANTITY_DAMPING = "quantity.damping",
        QUANTITY_DENSITY = "quantity.density",
        QUANTITY_DIFFUSIVITY = "quantity.diffusivity",
        QUANTITY_DIMENSIONLESS = "quantity.dimensionless",
        QUANTITY_ENERGY = "quantity.energy",
        QUANTITY_ENERGY_DENSITY = "quantity.energy_density",
        QUANTITY_ENERGY_PER_AREA = "quantity.energy_per_area",
        QUANTITY_FORCE = "quantity.force",
        QUANTITY_FREQUENCY = "quantity.frequency",
        QUANTITY_HEAT_TRANSFER = "quantity.heat_transfer",
        QUANTITY_INVERSE_LENGTH = "quantity.inverse_length",
        QUANTITY_LENGTH = "quantity.length",
        QUANTITY_MASS = "quantity.mass",
        QUANTITY_MOMENT = "quantity.moment",
        QUANTITY_MOMENT_OF_INERTIA = "quantity.moment_of_inertia",
        QUANTITY_NO_UNIT = "quantity.no_unit",
        QUANTITY_POWER = "quantity.power",
        QUANTITY_PRESSURE = "quantity.pressure",
        QUANTITY_RATE = "quantity.rate",
        QUANTITY_SECOND_MOMENT = "quantity.second_moment",
        QUANTITY_SECTION_MODULUS = "quantity.section_modulus",
        QUANTITY_SPECIFIC_ENERGY = "quantity.specific_energy",
        QUANTITY_STIFFNESS = "quantity.stiffness",
        QUANTITY_STRESS_INTENSITY = "quantity.stress_intensity",
        QUANTITY_TIME = "quantity.time",
        QUANTITY_VELOCITY = "quantity.velocity",
        QUANTITY_VISCOSITY = "quantity.viscosity",
        QUANTITY_VOLUME = "quantity.volume",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn si(text: &str, q: Quantity) -> Result<f64, ParseError> {
        parse_quantity(text, q, q.si_unit())
    }

    #[test]
    fn parses_numbers_with_and_without_units() {
        assert!((si("10 km/h", Quantity::Velocity).unwrap() - 10.0 / 3.6).abs() < 1e-12);
        assert_eq!(si("500N/mm", Quantity::Stiffness).unwrap(), 5e5);
        assert_eq!(si("210 GPa", Quantity::Pressure).unwrap(), 210e9);
        assert_eq!(si("2e3", Quantity::Force).unwrap(), 2000.0);
        assert_eq!(si("1.", Quantity::Mass).unwrap(), 1.0);
        assert_eq!(si(".5 t", Quantity::Mass).unwrap(), 500.0);
        assert_eq!(si("−3", Quantity::Velocity).unwrap(), -3.0);
        assert_eq!(si("20 µm", Quantity::Length).unwrap(), 20e-6);
        assert_eq!(si("20 um", Quantity::Length).unwrap(), 20e-6);
        assert_eq!(si("3 km / h", Quantity::Velocity).unwrap(), 3.0 / 3.6);
        assert!((si("90 deg", Quantity::Angle).unwrap() - PI / 2.0).abs() < 1e-15);
        assert!((si("60 rpm", Quantity::AngularFrequency).unwrap() - 2.0 * PI).abs() < 1e-12);
        assert_eq!(
            si("2 g", Quantity::Acceleration).unwrap(),
            2.0 * STANDARD_GRAVITY
        );
    }

    #[test]
    fn bare_number_takes_the_field_unit() {
        let kmh = Quantity::Velocity.find_unit("km/h").unwrap();
        assert!((parse_quantity("36", Quantity::Velocity, kmh).unwrap() - 10.0).abs() < 1e-12);
    }

    #[test]
    fn rejects_what_is_not_a_value() {
        assert_eq!(si("", Quantity::Mass), Err(ParseError::Empty));
        assert!(matches!(
            si("abc", Quantity::Mass),
            Err(ParseError::NotANumber(_))
        ));
        assert!(matches!(
            si("2e", Quantity::Mass),
            Err(ParseError::NotANumber(_))
        ));
        assert!(matches!(
            si("NaN", Quantity::Mass),
            Err(ParseError::NotANumber(_))
        ));
        assert!(matches!(
            si("inf", Quantity::Mass),
            Err(ParseError::NotANumber(_))
        ));
        assert!(matches!(
            si("5 km/h", Quantity::Mass),
            Err(ParseError::UnknownUnit { .. })
        ));
        assert_eq!(si("1e400", Quantity::Mass), Err(ParseError::Overflow));
        assert!(matches!(
            si("1,5", Quantity::Mass),
            Err(ParseError::Separator(_))
        ));
        assert!(matches!(
            si("1 000", Quantity::Mass),
            Err(ParseError::Separator(_))
        ));
        assert_eq!(si("–5", Quantity::Velocity).unwrap(), -5.0);
        assert_eq!(si("1e3km/h", Quantity::Velocity).unwrap(), 1e3 / 3.6);
    }

    #[test]
    fn formats_significant_digits() {
        assert_eq!(format_sig(62113.0, 4), "62110");
        assert_eq!(format_sig(0.124226, 4), "0.1242");
        assert_eq!(format_sig(9.99996, 4), "10.00");
        assert_eq!(format_sig(-3.0, 4), "−3.000");
        assert_eq!(format_sig(1.5e-6, 4), "1.500 × 10⁻⁶");
        assert_eq!(format_sig(2.5e9, 3), "2.50 × 10⁹");
        assert_eq!(format_sig(f64::NAN, 4), "—");
        assert_eq!(format_sig(1e-320, 4), "1.000 × 10⁻³²⁰");
        assert_eq!(format_sig(-0.00099996, 4), "−0.001000");
    }

    #[test]
    fn rounds_to_significant_digits() {
        assert_eq!(round_sig(34.56789, 3), 34.6);
        assert_eq!(round_sig(0.0012345, 2), 0.0012);
        assert_eq!(round_sig(0.0, 3), 0.0);
    }

    #[test]
    fn plain_numbers_round_trip() {
        for v in [
            0.1 + 0.2,
            10.0 / 3.6,
            1e-7,
            6.02e23,
            313.5224,
            -2.5,
            123456789.0,
        ] {
            let back: f64 = format_plain(v).parse().unwrap();
            assert!((back - v).abs() <= 1e-11 * v.abs(), "{v}");
        }
        assert_eq!(format_plain(0.1 + 0.2), "0.3");
        assert_eq!(format_plain(10.000000000000002), "10");
        assert_eq!(format_plain(1000.0), "1000");
        assert_eq!(format_plain(1e-7), "1e-7");
    }
}
