//! The web interface: a generic page that renders any calculator of the
//! core from its description, the index, and the page's state.
//!
//! Layers, each using only those below it: [`app`] (the site) → [`page`]
//! (one calculator) → the parts of a page (fields, results, plots, sweep,
//! design by target, pins, export, share, embed, language, formulas) →
//! [`state`] (field signals, the address bar, navigation) → the presenter,
//! the drawing and the core.

pub(crate) mod animation;
pub(crate) mod app;
mod clipboard;
pub(crate) mod embed;
pub(crate) mod export;
pub(crate) mod field;
pub(crate) mod formulas;
mod frame;
pub(crate) mod goal;
pub(crate) mod index;
pub(crate) mod language;
mod markup;
pub(crate) mod offline;
pub(crate) mod page;
pub(crate) mod panel;
pub(crate) mod pins;
mod plot_view;
mod plot_worker;
mod results;
pub(crate) mod rows;
pub(crate) mod scrub;
pub(crate) mod share;
mod state;
pub(crate) mod sweep;

pub use app::App;
