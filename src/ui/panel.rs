//! What the explore panels (the sweep, design by target) share: their
//! labelled controls, the reading of URL values as panel text, the messages
//! where an input's valid range ends, and the canvas of their plot. Each is
//! one function for every control of both panels, so that its code is
//! compiled once.

use leptos::attr::custom::custom_attribute;
use leptos::prelude::*;
use leptos::tachys::view::any_view::AnyView;

use impacts_core::explore::Limit;
use impacts_core::message::{message, Key, Message, MessageArg};
use impacts_core::plot::Plot;
use impacts_core::units::{has_explicit_unit, measure, parse_quantity, Quantity};

use crate::present::text;
use crate::ui::plot_view::live_canvas;

/// A labelled text field that shows `value` and reports what is typed to
/// `on_input`, with `unit` beside it; `hook` is its `data-*` attribute.
pub fn text_field(
    label: Key,
    hook: &'static str,
    value: Signal<String>,
    unit: Option<Signal<String>>,
    on_input: Callback<String>,
) -> AnyView {
    view! {
        <label>
            {text(label)} " "
            <input type="text" size="9" {..custom_attribute(hook, "")} prop:value=value
                on:input=move |ev| on_input.run(event_target_value(&ev))/>
            {unit.map(|unit| view! { " " {unit} })}
        </label>
    }
    .into_any()
}

/// A labelled select of `options` (value, text) that shows `value` and
/// reports a choice to `on_change`; `hook` is its `data-*` attribute.
pub fn select_field(
    label: Key,
    hook: &'static str,
    options: Vec<(&'static str, String)>,
    value: Signal<String>,
    on_change: Callback<String>,
) -> AnyView {
    view! {
        <label>
            {text(label)} " "
            <select {..custom_attribute(hook, "")} prop:value=value
                on:change=move |ev| on_change.run(event_target_value(&ev))>
                {options.into_iter().map(|(v, t)| view! { <option value=v>{t}</option> }).collect_view()}
            </select>
        </label>
    }
    .into_any()
}

/// A URL value as panel text: a bare (SI) number gets its SI unit written
/// out (`0.1` of a length reads `0.1 m`); anything else stays as it is.
pub fn panel_text(quantity: Quantity, raw: &str) -> String {
    let si = quantity.si_unit();
    if has_explicit_unit(raw) || si.symbol.is_empty() || parse_quantity(raw, quantity, si).is_err()
    {
        raw.to_string()
    } else {
        format!("{raw} {}", si.symbol)
    }
}

/// Where the inputs stop computing over a range of input `symbol`, its
/// values in the unit with symbol `unit` ("k below 5.025 N/mm: …").
pub fn limit_messages(
    limits: &[Limit],
    symbol: &'static str,
    quantity: Quantity,
    unit: &str,
) -> Vec<Message> {
    let at = |x: f64| measure(x, quantity, unit);
    let why = |m: &Message| MessageArg::sentence(m.clone());
    limits
        .iter()
        .map(|limit| match limit {
            Limit::Below { x, message } => {
                message!(key::SWEEP_LIMIT_BELOW, symbol, at(*x), why(message))
            }
            Limit::Above { x, message } => {
                message!(key::SWEEP_LIMIT_ABOVE, symbol, at(*x), why(message))
            }
            Limit::Between { from, to, message } => message!(
                key::SWEEP_LIMIT_BETWEEN,
                symbol,
                at(*from),
                at(*to),
                why(message)
            ),
            Limit::Everywhere { message } => {
                message!(key::SWEEP_LIMIT_EVERYWHERE, why(message))
            }
        })
        .collect()
}

/// A panel's plot, `canvas[data-plot=<id>]`, redrawn in the next frame
/// whenever the plot or the canvas size changes (when off screen, once it
/// comes near).
#[component]
pub fn PanelCanvas(id: &'static str, plot: Memo<Option<Plot>>, label: String) -> impl IntoView {
    let (canvas_ref, _) = live_canvas(id, plot);
    view! { <canvas node_ref=canvas_ref data-plot=id role="img" aria-label=label></canvas> }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        SWEEP_LIMIT_ABOVE = "sweep.limit.above",
        SWEEP_LIMIT_BELOW = "sweep.limit.below",
        SWEEP_LIMIT_BETWEEN = "sweep.limit.between",
        SWEEP_LIMIT_EVERYWHERE = "sweep.limit.everywhere",
    }
}
