//! Impacts and vibrations: the calculators after J. Menčík (2018), without
//! the web. Pure functions over plain data, natively testable:
//!
//! URL query → field states ([`form`]) → validated values → a calculator's
//! pure `compute` (using [`physics`] and [`numerics`]) → results, notes and
//! plots ([`plot`]), whose texts are [`message`] data that the web crate's
//! presenter writes out in the page's language.

pub mod calculators;
pub mod catalog;
pub mod decimal;
pub mod explore;
pub mod form;
pub mod formula;
pub mod goal;
pub mod message;
pub mod model;
pub mod numerics;
pub mod physics;
pub mod plot;
pub mod query;
pub mod units;
