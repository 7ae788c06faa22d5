//! Physical quantities, their units, parsing of typed values such as
//! `10 km/h` or `500N/mm`, and formatting of results.
//!
//! The core works in SI `f64`; units live only at this edge.

use thiserror::Error;

mod expression;

pub use expression::{parse_unit_expression, UnitExpr, UnitExprError, STANDARD_GRAVITY};

/// Acceleration of gravity used for the display unit `g`: the book's 9.81 m/s².
pub const G_UNIT: f64 = crate::physics::G_STANDARD;

/// A unit of a quantity: `si = value × factor`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Canonical symbol, shown in unit pickers and written into URLs.
    pub symbol: &'static str,
    /// Other spellings accepted when typed.
    pub aliases: &'static [&'static str],
    /// Multiply a value in this unit by `factor` to get SI.
    pub factor: f64,
}

impl Unit {
    /// A value in this unit, in SI. Units below SI divide by their exact
    /// inverse (`20 µm` → `20 / 1e6`), so decimal prefixes round-trip exactly.
    pub fn to_si(&self, value: f64) -> f64 {
        match self.exact_inverse() {
            Some(inverse) => value / inverse,
            None => value * self.factor,
        }
    }

    /// An SI value in this unit.
    pub fn from_si(&self, si: f64) -> f64 {
        match self.exact_inverse() {
            Some(inverse) => si * inverse,
            None => si / self.factor,
        }
    }

    fn exact_inverse(&self) -> Option<f64> {
        if self.factor >= 1.0 {
            return None;
        }
        let inverse = 1.0 / self.factor;
        let rounded = (inverse * 1e6).round() / 1e6;
        ((inverse - rounded).abs() < 1e-9 * inverse).then_some(rounded)
    }
}

const fn unit(symbol: &'static str, factor: f64) -> Unit {
    Unit {
        symbol,
        aliases: &[],
        factor,
    }
}

const fn unit_aka(symbol: &'static str, aliases: &'static [&'static str], factor: f64) -> Unit {
    Unit {
        symbol,
        aliases,
        factor,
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
    /// Mass per volume, kg/m³.
    Density,
    /// Kinematic viscosity or thermal diffusivity, m²/s.
    Diffusivity,
    /// Heat-transfer coefficient, W/(m²·K).
    HeatTransfer,
    /// Thermal conductivity, W/(m·K).
    Conductivity,
}

const PI: f64 = std::f64::consts::PI;

impl Quantity {
    /// The units this quantity accepts; the first is SI.
    pub fn units(self) -> &'static [Unit] {
        use Quantity::*;
        match self {
            Dimensionless => const { &[unit_aka("", &["-"], 1.0), unit("%", 0.01)] },
            Mass => const { &[unit("kg", 1.0), unit("g", 1e-3), unit("t", 1e3)] },
            Length => {
                const {
                    &[
                        unit("m", 1.0),
                        unit_aka("µm", &["um", "μm"], 1e-6),
                        unit("mm", 1e-3),
                        unit("cm", 1e-2),
                        unit("km", 1e3),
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
                    ]
                }
            }
            Acceleration => {
                const { &[unit_aka("m/s²", &["m/s^2", "m/s2"], 1.0), unit("g", G_UNIT)] }
            }
            Force => const { &[unit("N", 1.0), unit("kN", 1e3), unit("MN", 1e6)] },
            Stiffness => {
                const {
                    &[
                        unit("N/m", 1.0),
                        unit("N/mm", 1e3),
                        unit("kN/m", 1e3),
                        unit("kN/mm", 1e6),
                        unit("MN/m", 1e6),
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
                        unit("1/mm", 1e3),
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
                    ]
                }
            }
            Energy => const { &[unit("J", 1.0), unit("mJ", 1e-3), unit("kJ", 1e3)] },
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
            Rate => const { &[unit_aka("1/s", &["/s", "s^-1", "s⁻¹"], 1.0)] },
            Density => {
                const {
                    &[
                        unit_aka("kg/m³", &["kg/m^3", "kg/m3"], 1.0),
                        unit_aka("g/cm³", &["g/cm^3", "g/cm3"], 1e3),
                    ]
                }
            }
            Diffusivity => {
                const {
                    &[
                        unit_aka("m²/s", &["m^2/s", "m2/s"], 1.0),
                        unit_aka("mm²/s", &["mm^2/s", "mm2/s", "cSt"], 1e-6),
                    ]
                }
            }
            HeatTransfer => const { &[unit_aka("W/(m²·K)", &["W/(m^2*K)", "W/m^2K", "W/m2K"], 1.0)] },
            Conductivity => const { &[unit_aka("W/(m·K)", &["W/(m*K)", "W/mK"], 1.0)] },
        }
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

    /// Finds a unit by its symbol or an alias.
    pub fn find_unit(self, symbol: &str) -> Option<Unit> {
        let s = symbol.trim();
        self.units()
            .iter()
            .find(|u| u.symbol == s || u.aliases.contains(&s))
            .copied()
            .or_else(|| {
                // Typed spaces inside compound units ("km / h") are harmless.
                let squeezed: String = s.chars().filter(|c| !c.is_whitespace()).collect();
                self.units()
                    .iter()
                    .find(|u| u.symbol == squeezed || u.aliases.contains(&squeezed.as_str()))
                    .copied()
            })
    }
}

/// Why a typed value could not be read.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ParseError {
    #[error("{}", crate::i18n::t("error.parse.empty"))]
    Empty,
    #[error("{}", crate::i18n::t_fmt("error.parse.not_a_number", &[crate::i18n::arg(.0)]))]
    NotANumber(String),
    #[error("{}", crate::i18n::t_fmt("error.parse.unknown_unit", &[crate::i18n::arg(.unit), crate::i18n::arg(.quantity), crate::i18n::arg(.accepted)]))]
    UnknownUnit {
        unit: String,
        quantity: String,
        accepted: String,
    },
    #[error("{}", crate::i18n::t("error.parse.overflow"))]
    Overflow,
    #[error("{}", crate::i18n::t_fmt("error.parse.separator", &[crate::i18n::arg(.0)]))]
    Separator(String),
}

/// Human name of a quantity, used in messages.
pub fn quantity_name(q: Quantity) -> String {
    use Quantity::*;
    let id = match q {
        Dimensionless => "dimensionless",
        Mass => "mass",
        Length => "length",
        Time => "time",
        Velocity => "velocity",
        Acceleration => "acceleration",
        Force => "force",
        Stiffness => "stiffness",
        Compliance => "compliance",
        Damping => "damping",
        InverseLength => "inverse_length",
        Pressure => "pressure",
        Energy => "energy",
        Angle => "angle",
        AngularFrequency => "angular_frequency",
        Rate => "rate",
        Density => "density",
        Diffusivity => "diffusivity",
        HeatTransfer => "heat_transfer",
        Conductivity => "conductivity",
    };
    crate::i18n::t(&format!("quantity.{id}"))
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
    let value: f64 = text[..end].parse().ok()?;
    Some((value, &text[end..]))
}

/// Reads a typed value of quantity `q`. A bare number is in `default_unit`;
/// a number followed by a unit symbol is in that unit. Returns SI.
pub fn parse_quantity(text: &str, q: Quantity, default_unit: Unit) -> Result<f64, ParseError> {
    let normalised = normalise_minus(text);
    if normalised.is_empty() {
        return Err(ParseError::Empty);
    }
    let (value, rest) =
        split_number(&normalised).ok_or_else(|| ParseError::NotANumber(text.trim().to_string()))?;
    let rest = rest.trim();
    // "1,5" or "1 000": a decimal comma or a thousands separator, not a unit.
    if rest.starts_with(|c: char| c == ',' || c.is_ascii_digit()) {
        return Err(ParseError::Separator(text.trim().to_string()));
    }
    let unit = if rest.is_empty() {
        default_unit
    } else {
        q.find_unit(rest).ok_or_else(|| ParseError::UnknownUnit {
            unit: rest.to_string(),
            quantity: quantity_name(q),
            accepted: q
                .units()
                .iter()
                .map(|u| {
                    if u.symbol.is_empty() {
                        "no unit"
                    } else {
                        u.symbol
                    }
                })
                .collect::<Vec<_>>()
                .join(", "),
        })?
    };
    let si = unit.to_si(value);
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
    split_number_text(text).is_some_and(|(_, rest)| !rest.is_empty())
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
    let scientific = format!("{:.*e}", sig - 1, value);
    let (mantissa, exponent) = scientific.split_once('e').unwrap_or((&scientific, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    if (-3..6).contains(&exponent) {
        let decimals = (sig as i32 - 1 - exponent).max(0) as usize;
        let rounded: f64 = scientific.parse().unwrap_or(value);
        format!("{rounded:.decimals$}").replace('-', "−")
    } else {
        format!("{mantissa} × 10{}", superscript(exponent)).replace('-', "−")
    }
}

fn superscript(n: i32) -> String {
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
        let text = format!("{value:.decimals$}");
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        }
    } else {
        let text = format!("{value:.11e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        format!("{mantissa}e{exponent}")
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
        assert_eq!(si("2 g", Quantity::Acceleration).unwrap(), 2.0 * G_UNIT);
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
