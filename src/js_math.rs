//! The elementary functions of the wasm build, taken from the browser's
//! `Math` instead of Rust's own libm: the browser ships them anyway, and
//! linking Rust's copies (with their argument-reduction tables) costs about
//! 16 KB of code before compression, 8 KB gzip. These strong definitions take
//! the place of the weak libm symbols that `f64::sin` and its kin call on
//! `wasm32-unknown-unknown`; native builds keep the platform's libm. Both
//! are accurate to about one unit in the last place (V8's `Math` is a port of
//! fdlibm, as Rust's libm is), and the benchmark's compute-heavy cases
//! (`forced-vibration`, `modes`) run as fast with either.

use wasm_bindgen::prelude::wasm_bindgen;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = Math, js_name = sin)]
    fn math_sin(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = cos)]
    fn math_cos(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = tan)]
    fn math_tan(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = atan)]
    fn math_atan(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = atan2)]
    fn math_atan2(y: f64, x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = exp)]
    fn math_exp(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = expm1)]
    fn math_expm1(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = log)]
    fn math_log(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = log10)]
    fn math_log10(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = log1p)]
    fn math_log1p(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = pow)]
    fn math_pow(x: f64, y: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = cbrt)]
    fn math_cbrt(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = sinh)]
    fn math_sinh(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = cosh)]
    fn math_cosh(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = hypot)]
    fn math_hypot(x: f64, y: f64) -> f64;
}

/// C libm names, each forwarding to `Math`.
macro_rules! forward {
    ($($name:ident => $js:ident ($($arg:ident),+);)+) => {
        $(
            #[no_mangle]
            pub extern "C" fn $name($($arg: f64),+) -> f64 {
                $js($($arg),+)
            }
        )+
    };
}

forward! {
    sin => math_sin(x);
    cos => math_cos(x);
    tan => math_tan(x);
    atan => math_atan(x);
    atan2 => math_atan2(y, x);
    exp => math_exp(x);
    expm1 => math_expm1(x);
    log => math_log(x);
    log10 => math_log10(x);
    log1p => math_log1p(x);
    pow => math_pow(x, y);
    cbrt => math_cbrt(x);
    sinh => math_sinh(x);
    cosh => math_cosh(x);
    hypot => math_hypot(x, y);
}
