//! Pin and compare: the "pin" control under every plot keeps the curves of
//! the current inputs drawn, faded and labelled with the inputs that differ
//! from the current ones ("k = 500 N/mm"), while the inputs change. Pins
//! live in the URL as `pin=<the pinned inputs as an encoded query>`,
//! repeated, e.g. `pin=m%3D1500%26k%3D300N%2Fmm`.

use leptos::prelude::*;

use impacts_core::form::{evaluate, is_active, FieldState, Outcome};
use impacts_core::model::{Calculator, InputKind};
use impacts_core::plot::Plot;
use impacts_core::query::{build_query, pair, parse_query, route, Route, PIN};

use crate::present::{label as present_label, option_name, text, text_with};
use crate::ui::state::{replace_page_params, Fields};

fn is_param(key: &str) -> bool {
    key == PIN
}

/// A pinned state and what it computed.
#[derive(Clone, PartialEq)]
pub struct Pin {
    /// Its query without `c=` (the URL form).
    pub query: String,
    pub states: Vec<FieldState>,
    pub outcome: Outcome,
}

/// The page's pins, shared by its plots.
#[derive(Clone, Copy)]
pub struct Pins(pub RwSignal<Vec<Pin>>);

fn pin_of(calc: &'static Calculator, query: &str) -> Option<Pin> {
    match route(&format!("c={}&{query}", calc.id)).0 {
        Route::Calculator { states, .. } => Some(Pin {
            query: query.to_string(),
            outcome: evaluate(calc, &states),
            states,
        }),
        Route::Index | Route::Corrections => None,
    }
}

/// The query of `states` without `c=`.
fn pin_query(calc: &'static Calculator, states: &[FieldState]) -> String {
    let query = build_query(calc, states);
    query
        .trim_start_matches('?')
        .split('&')
        .filter(|p| !p.starts_with("c="))
        .collect::<Vec<_>>()
        .join("&")
}

/// Provides the page's pins, read from the URL, and keeps the URL in step.
pub fn provide(calc: &'static Calculator) {
    let search = window().location().search().unwrap_or_default();
    let pins: Vec<Pin> = parse_query(&search)
        .into_iter()
        .filter(|(k, _)| is_param(k))
        .filter_map(|(_, v)| pin_of(calc, &v))
        .collect();
    let signal = RwSignal::new(pins);
    Effect::new(move |previous: Option<()>| {
        let params: Vec<String> =
            signal.with(|p| p.iter().map(|pin| pair(PIN, &pin.query)).collect());
        if previous.is_some() {
            replace_page_params(is_param, &params);
        }
    });
    provide_context(Pins(signal));
}

pub fn use_pins() -> Option<Pins> {
    use_context::<Pins>()
}

/// "k = 500 N/mm, case = spring": the active inputs of `pinned` that differ from `current`.
fn difference(calc: &'static Calculator, pinned: &[FieldState], current: &[FieldState]) -> String {
    let parts: Vec<String> = calc
        .inputs
        .iter()
        .enumerate()
        .filter(|(n, input)| is_active(calc, input, pinned) && pinned[*n] != current[*n])
        .map(|(n, input)| {
            let state = &pinned[n];
            let symbol = if input.symbol.is_empty() {
                input.id
            } else {
                input.symbol
            };
            let value = match &input.kind {
                InputKind::Choice { .. } => option_name(calc, input, &state.text),
                _ if state.massive => "∞".to_string(),
                InputKind::Number { .. } | InputKind::List { .. } => {
                    let unit = input
                        .quantity()
                        .map_or("", |q| q.unit_or_si(state.unit).symbol);
                    format!("{} {unit}", state.text.trim())
                        .trim_end()
                        .to_string()
                }
                InputKind::Text { .. } => state.text.trim().to_string(),
            };
            format!("{symbol} = {value}")
        })
        .collect();
    if parts.is_empty() {
        text(key::PIN_SAME)
    } else {
        parts.join(", ")
    }
}

impl Pins {
    /// `plot` with the pinned curves of the same plot drawn faded beneath it.
    pub fn overlay(&self, calc: &'static Calculator, fields: Fields, mut plot: Plot) -> Plot {
        // Without pins the plot depends on nothing but its own data.
        if self.0.with(Vec::is_empty) {
            return plot;
        }
        let current = fields.states();
        let mut pinned = Vec::new();
        self.0.with(|pins| {
            for pin in pins {
                let Some(other) = pin
                    .outcome
                    .computed()
                    .and_then(|c| c.plots.iter().find(|p| p.id == plot.id))
                else {
                    continue;
                };
                let label = difference(calc, &pin.states, &current);
                for series in &other.series {
                    let mut faded = series.clone().faint();
                    // Written out here: the pin's label is the page's text already.
                    faded.label = format!("{} ({label})", present_label(&series.label)).into();
                    pinned.push(faded);
                }
            }
        });
        pinned.append(&mut plot.series);
        plot.series = pinned;
        plot
    }
}

/// The pin control under a plot and the list of pins, each removable.
#[component]
pub fn PinControls(
    calc: &'static Calculator,
    plot_id: &'static str,
    fields: Fields,
) -> impl IntoView {
    let Some(Pins(pins)) = use_pins() else {
        return ().into_any();
    };
    let pin_now = move |_| {
        let states = fields.states();
        let query = pin_query(calc, &states);
        if pins.with_untracked(|p| p.iter().any(|pin| pin.states == states)) {
            return;
        }
        if let Some(pin) = pin_of(calc, &query) {
            pins.update(|p| p.push(pin));
        }
    };
    view! {
        <div class="pins" role="group" aria-label=text(key::PIN_GROUP)>
            <button type="button" class="secondary" data-pin=plot_id on:click=pin_now>{text(key::PIN_PIN)}</button>
            {move || {
                // The labels follow the fields only while there are pins to label.
                let current = if pins.with(Vec::is_empty) { Vec::new() } else { fields.states() };
                pins.with(|list| {
                    list.iter()
                        .enumerate()
                        .map(|(n, pin)| {
                            let label = difference(calc, &pin.states, &current);
                            view! {
                                <span class="pin" data-pinned=n.to_string()>
                                    {label.clone()}
                                    <button type="button" class="unpin" data-unpin=n.to_string()
                                        aria-label=text_with(key::PIN_REMOVE, vec![label.clone().into()])
                                        on:click=move |_| pins.update(|p| { if n < p.len() { p.remove(n); } })>"×"</button>
                                </span>
                            }
                        })
                        .collect_view()
                })
            }}
        </div>
    }
    .into_any()
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PIN_GROUP = "pin.group",
        PIN_PIN = "pin.pin",
        PIN_REMOVE = "pin.remove",
        PIN_SAME = "pin.same",
    }
}
