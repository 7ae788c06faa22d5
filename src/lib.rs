//! Impacts and vibrations: calculators after J. Menčík (2018).
//!
//! Data flows one way: URL query → field states ([`form`]) → validated
//! values → a calculator's pure `compute` (using [`physics`]) → results
//! and plots ([`plot`]).

pub mod calculators;
pub mod decimal;
pub mod explore;
pub mod form;
pub mod i18n;
#[cfg(target_arch = "wasm32")]
mod js_math;
pub mod message;
pub mod model;
pub mod numerics;
pub mod physics;
pub mod plot;
pub mod ui;
pub mod units;
