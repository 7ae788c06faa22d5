//! Impacts and vibrations: the web app. The calculators themselves, with
//! their physics, live in the core crate (`impacts_core`, folder `core/`);
//! this crate renders them in the browser:
//!
//! [`present`] writes every number and message of the core in the page's
//! language, [`draw`] draws plots on a canvas, [`ui`] is the Leptos app.

pub mod catalog;
pub mod draw;
pub mod i18n;
#[cfg(target_arch = "wasm32")]
mod js_math;
#[cfg(target_arch = "wasm32")]
mod js_number;
mod keys;
pub mod present;
pub mod ui;
