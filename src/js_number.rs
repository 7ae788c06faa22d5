//! The browser's `Number` methods for the core's decimal text
//! (`impacts_core::decimal`), which declares these functions and leaves
//! their definition to the crate that has the browser: Rust's own float
//! formatting and parsing then stay out of the wasm.

use wasm_bindgen::prelude::wasm_bindgen;
use wasm_bindgen::{JsCast, JsValue};

#[wasm_bindgen]
extern "C" {
    /// A JavaScript number, for its methods.
    type JsNumber;
    #[wasm_bindgen(method, js_name = toFixed)]
    fn to_fixed(this: &JsNumber, decimals: u32) -> String;
    #[wasm_bindgen(method, js_name = toExponential)]
    fn to_exponential(this: &JsNumber, decimals: u32) -> String;
    #[wasm_bindgen(method, js_name = toExponential)]
    fn to_exponential_shortest(this: &JsNumber) -> String;
    #[wasm_bindgen(js_name = parseFloat)]
    fn parse_float(text: &str) -> f64;
}

fn number(value: f64) -> JsNumber {
    JsValue::from(value).unchecked_into()
}

#[no_mangle]
pub fn impacts_number_to_fixed(value: f64, decimals: u32) -> String {
    number(value).to_fixed(decimals)
}

/// With `None`, as many digits as it takes to read back as `value`.
#[no_mangle]
pub fn impacts_number_to_exponential(value: f64, decimals: Option<u32>) -> String {
    match decimals {
        Some(decimals) => number(value).to_exponential(decimals),
        None => number(value).to_exponential_shortest(),
    }
}

#[no_mangle]
pub fn impacts_number_parse_float(text: &str) -> f64 {
    parse_float(text)
}
