//! Decimal text of numbers: fixed and scientific notation, and reading a
//! number back. Every such conversion in the product goes through here.
//!
//! In the wasm build these are the browser's `Number` methods (`toFixed`,
//! `toExponential`, `parseFloat`, supplied by the web crate), which are
//! exact, as Rust's are, and ship with the browser: Rust's float parser (with its table of powers of five)
//! and its exact formatting stay out of the bundle (with `js_math`, 24 KB
//! gzip less). Native builds (the tests) use Rust's own.
//! The one difference: a value exactly halfway between two results (0.125 to
//! two decimals) rounds up in the browser and to even in Rust.

/// `value` with `decimals` digits after the point, like `format!("{value:.decimals$}")`,
/// for |value| < 10²¹ and at most 100 decimals.
pub fn fixed(value: f64, decimals: usize) -> String {
    imp::fixed(value, decimals.min(100))
}

/// `value` in scientific notation with `decimals` digits after the mantissa's
/// point, like `format!("{value:.decimals$e}")` (`1.235e3`, `-5e-7`).
pub fn scientific(value: f64, decimals: usize) -> String {
    imp::scientific(value, decimals.min(100))
}

/// The shortest scientific text that reads back as `value`, like
/// `format!("{value:e}")` (`1.5e3`, `1e0`).
pub fn shortest_scientific(value: f64) -> String {
    imp::shortest_scientific(value)
}

/// Reads a decimal number: an optional sign, digits with an optional point
/// (`12`, `1.5`, `.5`, `5.`) and an optional exponent (`e-3`); nothing else,
/// not even surrounding spaces.
pub fn parse(text: &str) -> Option<f64> {
    is_decimal(text).then(|| imp::parse(text)).flatten()
}

fn is_decimal(text: &str) -> bool {
    let bytes = text.as_bytes();
    let mut i = usize::from(matches!(bytes.first(), Some(b'+' | b'-')));
    let digits = |i: &mut usize| {
        let start = *i;
        while bytes.get(*i).is_some_and(u8::is_ascii_digit) {
            *i += 1;
        }
        *i - start
    };
    let mut mantissa = digits(&mut i);
    if bytes.get(i) == Some(&b'.') {
        i += 1;
        mantissa += digits(&mut i);
    }
    if mantissa == 0 {
        return false;
    }
    if matches!(bytes.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(bytes.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        if digits(&mut i) == 0 {
            return false;
        }
    }
    i == bytes.len()
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    pub fn fixed(value: f64, decimals: usize) -> String {
        format!("{value:.decimals$}")
    }

    pub fn scientific(value: f64, decimals: usize) -> String {
        format!("{value:.decimals$e}")
    }

    pub fn shortest_scientific(value: f64) -> String {
        format!("{value:e}")
    }

    pub fn parse(text: &str) -> Option<f64> {
        text.parse().ok()
    }
}

#[cfg(target_arch = "wasm32")]
mod imp {
    // The browser's `Number` methods. The core knows no JavaScript: the web
    // crate defines these functions (`src/js_number.rs`) and the linker joins
    // the two, as `getrandom` lets a crate supply its random source.
    extern "Rust" {
        fn impacts_number_to_fixed(value: f64, decimals: u32) -> String;
        fn impacts_number_to_exponential(value: f64, decimals: Option<u32>) -> String;
        fn impacts_number_parse_float(text: &str) -> f64;
    }

    /// JavaScript writes `e+3`; Rust writes `e3`.
    fn rust_exponent(text: String) -> String {
        text.replacen("e+", "e", 1)
    }

    pub fn fixed(value: f64, decimals: usize) -> String {
        // SAFETY: defined by the web crate with exactly this signature.
        unsafe { impacts_number_to_fixed(value, decimals as u32) }
    }

    pub fn scientific(value: f64, decimals: usize) -> String {
        // SAFETY: as above.
        rust_exponent(unsafe { impacts_number_to_exponential(value, Some(decimals as u32)) })
    }

    pub fn shortest_scientific(value: f64) -> String {
        // SAFETY: as above.
        rust_exponent(unsafe { impacts_number_to_exponential(value, None) })
    }

    pub fn parse(text: &str) -> Option<f64> {
        // SAFETY: as above.
        Some(unsafe { impacts_number_parse_float(text) }).filter(|v| !v.is_nan())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_decimal_numbers_only() {
        for (text, value) in [
            ("12", 12.0),
            ("-1.5", -1.5),
            ("+.5", 0.5),
            ("5.", 5.0),
            ("2.5e-3", 2.5e-3),
            ("1E6", 1e6),
            ("1e+2", 100.0),
        ] {
            assert_eq!(parse(text), Some(value), "{text}");
        }
        for text in [
            "", ".", "-", "e5", "1e", "1e+", "1.2.3", " 1", "1 ", "inf", "NaN", "0x10", "1,5",
        ] {
            assert_eq!(parse(text), None, "{text:?}");
        }
    }

    #[test]
    fn formats_as_rust_does() {
        assert_eq!(fixed(2.5, 2), "2.50");
        assert_eq!(fixed(-0.001234, 4), "-0.0012");
        assert_eq!(scientific(1234.6, 3), "1.235e3");
        assert_eq!(scientific(-5e-7, 0), "-5e-7");
        assert_eq!(shortest_scientific(1500.0), "1.5e3");
        assert_eq!(shortest_scientific(1.0), "1e0");
    }
}
