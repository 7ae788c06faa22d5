//! The web interface: a generic page that renders any calculator of the
//! core from its description, the index, and the page's state.
//!
//! Layers, each using only those below it: [`app`] (the site) → [`page`]
//! (one calculator) → the parts of a page (fields, results, plots, sweep,
//! pins, export, share, embed, language) → [`state`] (field signals, the
//! address bar, navigation) → the presenter, the drawing and the core.

mod animation;
mod app;
mod clipboard;
mod embed;
mod export;
mod field;
mod frame;
mod index;
mod language;
mod markup;
mod offline;
mod page;
mod pins;
mod plot_view;
mod plot_worker;
mod results;
mod rows;
mod scrub;
mod share;
mod state;
mod sweep;

pub use app::App;
