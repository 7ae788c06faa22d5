//! Physical quantities, their units, parsing of typed values such as
//! `10 km/h` or `500N/mm`, and formatting of results.
//!
//! The core works in SI `f64`; units live only at this edge.

use thiserror::Error;

use crate::message::{display_as_message, message, Key, Message, MessageArg};

pub(crate) mod expression;

pub use expression::{parse_unit_expression, UnitExpr, UnitExprError, STANDARD_GRAVITY};

/// A unit of a quantity: `si = value × factor`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Canonical symbol, shown in unit pickers and written into URLs.
    pub symbol: &'static str,
    /// Other spellings accepted when typed.
    pub aliases: &'static [&'static str],
    /// Multiply a value in this unit by `factor` to get SI.
    pub factor: f64,
    /// How the unit is shown in pickers and results (the symbol, except
    /// where a symbol alone could be misread: `g₀` for standard gravity).
    pub label: &'static str,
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

    /// The unit as a unit expression, if one of its spellings reads as
    /// exactly this unit of quantity `q` (not so for `Hz` as an angular
    /// frequency, which stands for 2π rad/s by convention).
    pub fn expression(&self, q: Quantity) -> Option<UnitExpr> {
        let reading = UnitExpr {
            factor: self.factor,
            dims: q.dims()?,
        };
        std::iter::once(&self.symbol)
            .chain(self.aliases)
            .filter_map(|spelling| parse_unit_expression(spelling).ok())
            .find(|e| e.same_unit(&reading))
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

const fn unit(symbol: &'static str, factor: f64) -> Unit {
    Unit {
        symbol,
        aliases: &[],
        factor,
        label: symbol,
    }
}

const fn unit_aka(symbol: &'static str, aliases: &'static [&'static str], factor: f64) -> Unit {
    Unit {
        symbol,
        aliases,
        factor,
        label: symbol,
    }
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

impl Quantity {
    /// Every quantity, in the order of declaration: `ALL[q as usize] == q`.
    pub const ALL: &'static [Quantity] = &[
        Quantity::Dimensionless,
        Quantity::Mass,
        Quantity::Length,
        Quantity::Time,
        Quantity::Velocity,
        Quantity::Acceleration,
        Quantity::Force,
        Quantity::Stiffness,
        Quantity::Compliance,
        Quantity::Damping,
        Quantity::InverseLength,
        Quantity::Pressure,
        Quantity::Energy,
        Quantity::Angle,
        Quantity::AngularFrequency,
        Quantity::Rate,
        Quantity::Area,
        Quantity::SecondMoment,
        Quantity::SectionModulus,
        Quantity::Moment,
        Quantity::StressIntensity,
        Quantity::EnergyPerArea,
        Quantity::EnergyDensity,
        Quantity::Viscosity,
        Quantity::CreepCompliance,
        Quantity::ContactCompliance,
        Quantity::Density,
        Quantity::Volume,
        Quantity::Power,
        Quantity::MomentOfInertia,
        Quantity::SpecificEnergy,
        Quantity::Frequency,
        Quantity::Diffusivity,
        Quantity::HeatTransfer,
        Quantity::Conductivity,
        Quantity::Count,
    ];
}

const PI: f64 = std::f64::consts::PI;

/// Customary units, exact by definition (NIST SP 811, 2008 ed., appendix
/// B.8/B.9; the international yard and pound of 1959).
const INCH: f64 = 0.0254;
const FOOT: f64 = 0.3048;
const POUND: f64 = 0.453_592_37;
/// Pound-force = pound × g_n.
const POUND_FORCE: f64 = POUND * STANDARD_GRAVITY;

impl Quantity {
    /// The units this quantity accepts; the first is SI.
    ///
    /// Checked against the SI Brochure, 9th ed. (BIPM 2019: prefixes table 7,
    /// non-SI units accepted for use with the SI table 8: min, h, t, °),
    /// NIST SP 811 (2008), appendix B.8/B.9 (bar, km/h, rpm, inch, foot,
    /// pound, pound-force, psi, mile per hour, foot pound-force) and
    /// ISO 80000-3:2019 (g_n = 9.806 65 m/s² exactly). Every factor is the
    /// definition itself, or a product or quotient of definitions, so it is
    /// exact to the rounding of one `f64` operation; `tests/units.rs` checks
    /// each against its defining value and against the unit-expression parser.
    pub fn units(self) -> &'static [Unit] {
        use Quantity::*;
        match self {
            Dimensionless => const { &[unit_aka("", &["-"], 1.0), unit("%", 0.01)] },
            Mass => {
                const {
                    &[
                        unit("kg", 1.0),
                        unit("g", 1e-3),
                        unit("t", 1e3),
                        unit("lb", POUND),
                    ]
                }
            }
            Length => {
                const {
                    &[
                        unit("m", 1.0),
                        unit_aka("µm", &["um", "μm"], 1e-6),
                        unit("mm", 1e-3),
                        unit("cm", 1e-2),
                        unit("km", 1e3),
                        unit("in", INCH),
                        unit("ft", FOOT),
                    ]
                }
            }
            Time => {
                const {
                    &[
                        unit("s", 1.0),
                        unit_aka("µs", &["us", "μs"], 1e-6),
                        unit("ms", 1e-3),
                        unit("min", 60.0),
                        unit("h", 3600.0),
                    ]
                }
            }
            Velocity => {
                const {
                    &[
                        unit("m/s", 1.0),
                        unit("mm/s", 1e-3),
                        unit_aka("km/h", &["kmh", "kph", "km/hr"], 1.0 / 3.6),
                        unit("mph", 0.44704),
                        unit("ft/s", FOOT),
                    ]
                }
            }
            Acceleration => {
                const {
                    &[
                        unit_aka("m/s²", &["m/s^2", "m/s2"], 1.0),
                        // The unit g is standard gravity g_n, not the gravity
                        // input's default 9.81 m/s² (physics::G_STANDARD).
                        Unit {
                            symbol: "g",
                            aliases: &["g₀", "gn", "g_n", "g0"],
                            factor: STANDARD_GRAVITY,
                            label: "g₀",
                        },
                    ]
                }
            }
            Force => {
                const {
                    &[
                        unit("N", 1.0),
                        unit("kN", 1e3),
                        unit("MN", 1e6),
                        unit("lbf", POUND_FORCE),
                    ]
                }
            }
            Stiffness => {
                const {
                    &[
                        unit("N/m", 1.0),
                        unit("N/mm", 1e3),
                        unit("kN/m", 1e3),
                        unit("kN/mm", 1e6),
                        unit("MN/m", 1e6),
                        unit("lbf/in", POUND_FORCE / INCH),
                    ]
                }
            }
            Compliance => const { &[unit("m/N", 1.0), unit("mm/N", 1e-3), unit("mm/kN", 1e-6)] },
            Damping => {
                const {
                    &[
                        unit_aka("N·s/m", &["Ns/m", "N*s/m", "N s/m", "kg/s"], 1.0),
                        unit_aka("kN·s/m", &["kNs/m", "kN*s/m", "kN s/m"], 1e3),
                    ]
                }
            }
            InverseLength => {
                const {
                    &[
                        unit_aka("1/m", &["/m", "m^-1", "m⁻¹"], 1.0),
                        unit_aka("1/mm", &["/mm", "mm^-1", "mm⁻¹"], 1e3),
                    ]
                }
            }
            Pressure => {
                const {
                    &[
                        unit("Pa", 1.0),
                        unit("kPa", 1e3),
                        unit("MPa", 1e6),
                        unit("GPa", 1e9),
                        unit("bar", 1e5),
                        unit("psi", POUND_FORCE / (INCH * INCH)),
                    ]
                }
            }
            Energy => {
                const {
                    &[
                        unit("J", 1.0),
                        unit("mJ", 1e-3),
                        unit("kJ", 1e3),
                        unit_aka("ft·lbf", &["ft*lbf", "ft lbf", "ftlbf"], FOOT * POUND_FORCE),
                    ]
                }
            }
            Angle => {
                const {
                    &[
                        unit_aka("deg", &["°", "degrees"], PI / 180.0),
                        unit("rad", 1.0),
                    ]
                }
            }
            AngularFrequency => {
                const {
                    &[
                        unit_aka("rad/s", &["1/s", "/s", "s^-1"], 1.0),
                        unit("Hz", 2.0 * PI),
                        unit_aka("rpm", &["1/min"], 2.0 * PI / 60.0),
                    ]
                }
            }
            Rate => {
                const {
                    &[
                        unit_aka("1/s", &["/s", "s^-1", "s⁻¹"], 1.0),
                        unit_aka("1/h", &["/h", "h^-1", "h⁻¹"], 1.0 / 3600.0),
                    ]
                }
            }
            Area => {
                const {
                    &[
                        unit_aka("m²", &["m^2", "m2"], 1.0),
                        unit_aka("mm²", &["mm^2", "mm2"], 1e-6),
                        unit_aka("cm²", &["cm^2", "cm2"], 1e-4),
                    ]
                }
            }
            SecondMoment => {
                const {
                    &[
                        unit_aka("m⁴", &["m^4", "m4"], 1.0),
                        unit_aka("mm⁴", &["mm^4", "mm4"], 1e-12),
                        unit_aka("cm⁴", &["cm^4", "cm4"], 1e-8),
                    ]
                }
            }
            SectionModulus => {
                const {
                    &[
                        unit_aka("m³", &["m^3", "m3"], 1.0),
                        unit_aka("mm³", &["mm^3", "mm3"], 1e-9),
                        unit_aka("cm³", &["cm^3", "cm3"], 1e-6),
                    ]
                }
            }
            Moment => {
                const {
                    &[
                        unit_aka("N·m", &["Nm", "N*m", "N m"], 1.0),
                        unit_aka("N·mm", &["Nmm", "N*mm", "N mm"], 1e-3),
                        unit_aka("kN·m", &["kNm", "kN*m", "kN m"], 1e3),
                    ]
                }
            }
            StressIntensity => {
                const {
                    &[
                        unit_aka(
                            "Pa·√m",
                            &["Pa*m^0.5", "Pa m^0.5", "Pa√m", "Pa*sqrt(m)"],
                            1.0,
                        ),
                        unit_aka(
                            "MPa·√m",
                            &[
                                "MPa*m^0.5",
                                "MPa m^0.5",
                                "MPa√m",
                                "MPa*sqrt(m)",
                                "MPa m^1/2",
                            ],
                            1e6,
                        ),
                    ]
                }
            }
            EnergyPerArea => {
                const {
                    &[
                        unit_aka("J/m²", &["J/m^2", "J/m2"], 1.0),
                        unit_aka("J/cm²", &["J/cm^2", "J/cm2"], 1e4),
                        unit_aka("kJ/m²", &["kJ/m^2", "kJ/m2"], 1e3),
                    ]
                }
            }
            EnergyDensity => {
                const {
                    &[
                        unit_aka("J/m³", &["J/m^3", "J/m3"], 1.0),
                        unit_aka("kJ/m³", &["kJ/m^3", "kJ/m3"], 1e3),
                        unit_aka("MJ/m³", &["MJ/m^3", "MJ/m3"], 1e6),
                    ]
                }
            }
            Viscosity => {
                const {
                    &[
                        unit_aka("Pa·s", &["Pa*s", "Pas", "Pa s"], 1.0),
                        unit_aka("mPa·s", &["mPa*s", "mPas", "mPa s", "cP"], 1e-3),
                        unit_aka("MPa·s", &["MPa*s", "MPas", "MPa s"], 1e6),
                        unit_aka("GPa·s", &["GPa*s", "GPas", "GPa s"], 1e9),
                    ]
                }
            }
            CreepCompliance => {
                const {
                    &[
                        unit_aka("Pa⁻¹", &["/Pa", "Pa^-1"], 1.0),
                        unit_aka("MPa⁻¹", &["/MPa", "MPa^-1"], 1e-6),
                        unit_aka("GPa⁻¹", &["/GPa", "GPa^-1"], 1e-9),
                    ]
                }
            }
            ContactCompliance => {
                const {
                    &[
                        unit_aka(
                            "m/N^(2/3)",
                            &["m/N^2/3", "m·N^-2/3", "m N^-2/3", "m*N^-2/3"],
                            1.0,
                        ),
                        unit_aka(
                            "µm/N^(2/3)",
                            &["um/N^(2/3)", "μm/N^(2/3)", "um/N^2/3", "µm/N^2/3"],
                            1e-6,
                        ),
                    ]
                }
            }
            Density => {
                const {
                    &[
                        unit_aka("kg/m³", &["kg/m^3", "kg/m3"], 1.0),
                        unit_aka("g/cm³", &["g/cm^3", "g/cm3"], 1e3),
                        unit_aka("t/m³", &["t/m^3", "t/m3"], 1e3),
                    ]
                }
            }
            Volume => {
                const {
                    &[
                        unit_aka("m³", &["m^3", "m3"], 1.0),
                        unit_aka("mm³", &["mm^3", "mm3"], 1e-9),
                        unit_aka("cm³", &["cm^3", "cm3"], 1e-6),
                        unit_aka("L", &["l", "dm³", "dm^3", "dm3"], 1e-3),
                    ]
                }
            }
            Power => const { &[unit("W", 1.0), unit("kW", 1e3)] },
            MomentOfInertia => {
                const {
                    &[unit_aka(
                        "kg·m²",
                        &["kgm^2", "kg*m^2", "kg m^2", "kgm2"],
                        1.0,
                    )]
                }
            }
            SpecificEnergy => const { &[unit("J/kg", 1.0), unit("kJ/kg", 1e3)] },
            Frequency => const { &[unit("Hz", 1.0), unit("kHz", 1e3)] },
            Diffusivity => {
                const {
                    &[
                        unit_aka("m²/s", &["m^2/s", "m2/s"], 1.0),
                        unit_aka("mm²/s", &["mm^2/s", "mm2/s", "cSt"], 1e-6),
                    ]
                }
            }
            HeatTransfer => {
                const { &[unit_aka("W/(m²·K)", &["W/(m^2*K)", "W/m^2K", "W/m2K"], 1.0)] }
            }
            Conductivity => const { &[unit_aka("W/(m·K)", &["W/(m*K)", "W/mK"], 1.0)] },
            Count => const { &[unit("", 1.0)] },
        }
    }

    /// Exponents of kg, m, s, A, K, mol, cd (the order of [`UnitExpr::dims`]);
    /// `None` where they are not whole numbers (Pa·√m, m/N^(2/3)).
    pub fn dims(self) -> Option<[i32; 7]> {
        use Quantity::*;
        Some(match self {
            Dimensionless | Angle | Count => [0; 7],
            Mass => [1, 0, 0, 0, 0, 0, 0],
            Length => [0, 1, 0, 0, 0, 0, 0],
            Time => [0, 0, 1, 0, 0, 0, 0],
            Velocity => [0, 1, -1, 0, 0, 0, 0],
            Acceleration => [0, 1, -2, 0, 0, 0, 0],
            Force => [1, 1, -2, 0, 0, 0, 0],
            Stiffness => [1, 0, -2, 0, 0, 0, 0],
            Compliance => [-1, 0, 2, 0, 0, 0, 0],
            Damping => [1, 0, -1, 0, 0, 0, 0],
            InverseLength => [0, -1, 0, 0, 0, 0, 0],
            Pressure => [1, -1, -2, 0, 0, 0, 0],
            Energy => [1, 2, -2, 0, 0, 0, 0],
            AngularFrequency | Rate | Frequency => [0, 0, -1, 0, 0, 0, 0],
            Area => [0, 2, 0, 0, 0, 0, 0],
            Volume | SectionModulus => [0, 3, 0, 0, 0, 0, 0],
            SecondMoment => [0, 4, 0, 0, 0, 0, 0],
            Moment => [1, 2, -2, 0, 0, 0, 0],
            EnergyPerArea => [1, 0, -2, 0, 0, 0, 0],
            EnergyDensity => [1, -1, -2, 0, 0, 0, 0],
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

    /// Does any unit of this quantity's dimension mean the same quantity
    /// here, so that units the picker does not offer (`3 yd`, `2 kWh`) can
    /// be typed? Not for ratios and angles, which share the dimension one
    /// (`5 %` is no angle), and not for angular frequency, where `Hz`
    /// counts cycles (1 Hz = 2π rad/s) while the SI's Hz is 1/s.
    fn accepts_any_unit_of_its_dimension(self) -> bool {
        !matches!(
            self,
            Quantity::Dimensionless
                | Quantity::Count
                | Quantity::Angle
                | Quantity::AngularFrequency
        )
    }

    /// The SI unit of this quantity (angles: the first listed, degrees, are
    /// the display default; radians are SI).
    pub fn si_unit(self) -> Unit {
        if self == Quantity::Angle {
            return self.units()[1];
        }
        self.units()[0]
    }

    /// The unit with this symbol, or SI if there is none (a display unit
    /// always exists).
    pub fn unit_or_si(self, symbol: &str) -> Unit {
        self.find_unit(symbol).unwrap_or_else(|| self.si_unit())
    }

    /// Finds one of this quantity's units by its symbol, an alias, or any
    /// spelling that reads as the same unit expression (`/mm`, `mm⁻¹`,
    /// `N·mm^-1`, `km / h`).
    pub fn find_unit(self, symbol: &str) -> Option<Unit> {
        let s = symbol.trim();
        let spelled = |text: &str| {
            self.units()
                .iter()
                .find(|u| u.symbol == text || u.aliases.contains(&text))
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
        self.units()
            .iter()
            .find(|u| u.expression(self).is_some_and(|e| e.same_unit(&typed)))
            .copied()
    }

    /// The factor to SI of a typed unit: one of [`Quantity::units`], or any
    /// unit expression of this quantity's dimension where that is
    /// unambiguous (see `accepts_any_unit_of_its_dimension`).
    fn factor_of(self, symbol: &str) -> Option<f64> {
        if let Some(unit) = self.find_unit(symbol) {
            return Some(unit.factor);
        }
        let typed = parse_unit_expression(symbol).ok()?;
        (self.accepts_any_unit_of_its_dimension() && Some(typed.dims) == self.dims())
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

impl Quantity {
    /// The language-table key of the quantity's name, used in messages.
    pub fn name_key(self) -> Key {
        use Quantity::*;
        match self {
            Dimensionless => key::QUANTITY_DIMENSIONLESS,
            Mass => key::QUANTITY_MASS,
            Length => key::QUANTITY_LENGTH,
            Time => key::QUANTITY_TIME,
            Velocity => key::QUANTITY_VELOCITY,
            Acceleration => key::QUANTITY_ACCELERATION,
            Force => key::QUANTITY_FORCE,
            Stiffness => key::QUANTITY_STIFFNESS,
            Compliance => key::QUANTITY_COMPLIANCE,
            Damping => key::QUANTITY_DAMPING,
            InverseLength => key::QUANTITY_INVERSE_LENGTH,
            Pressure => key::QUANTITY_PRESSURE,
            Energy => key::QUANTITY_ENERGY,
            Angle => key::QUANTITY_ANGLE,
            AngularFrequency => key::QUANTITY_ANGULAR_FREQUENCY,
            Rate => key::QUANTITY_RATE,
            Area => key::QUANTITY_AREA,
            SecondMoment => key::QUANTITY_SECOND_MOMENT,
            SectionModulus => key::QUANTITY_SECTION_MODULUS,
            Moment => key::QUANTITY_MOMENT,
            StressIntensity => key::QUANTITY_STRESS_INTENSITY,
            EnergyPerArea => key::QUANTITY_ENERGY_PER_AREA,
            EnergyDensity => key::QUANTITY_ENERGY_DENSITY,
            Viscosity => key::QUANTITY_VISCOSITY,
            CreepCompliance => key::QUANTITY_CREEP_COMPLIANCE,
            ContactCompliance => key::QUANTITY_CONTACT_COMPLIANCE,
            Density => key::QUANTITY_DENSITY,
            Volume => key::QUANTITY_VOLUME,
            Power => key::QUANTITY_POWER,
            MomentOfInertia => key::QUANTITY_MOMENT_OF_INERTIA,
            SpecificEnergy => key::QUANTITY_SPECIFIC_ENERGY,
            Frequency => key::QUANTITY_FREQUENCY,
            Diffusivity => key::QUANTITY_DIFFUSIVITY,
            HeatTransfer => key::QUANTITY_HEAT_TRANSFER,
            Conductivity => key::QUANTITY_CONDUCTIVITY,
            Count => key::QUANTITY_COUNT,
        }
    }
}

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
    let text = match mark {
        DecimalMark::Point => text.to_string(),
        DecimalMark::Comma => text.replacen(',', ".", 1),
    };
    split_number_text(&text).is_some_and(|(_, rest)| !rest.is_empty())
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
