//! The state of a page: the field signals a calculator page shares with its
//! parts, the address bar kept in step with them, and navigation. Every
//! other part of the interface depends on this module, which depends on none
//! of them.

use leptos::prelude::*;

use impacts_core::form::{list_items, FieldState};
use impacts_core::message::Message;
use impacts_core::model::{Calculator, Input, InputKind};
use impacts_core::query::{keep_page_params, replace};
use impacts_core::units::{round_sig, DecimalMark, Quantity};

use crate::i18n::decimal_mark;
use crate::present::{field_number, localise};

/// The state of a calculator page that its parts share: the fields, and the
/// unit each result is shown in.
#[derive(Clone, Copy)]
pub struct Fields {
    pub calc: &'static Calculator,
    /// One per input, in the description's order.
    pub signals: StoredValue<Vec<RwSignal<FieldState>>>,
    /// The unit symbol each result is shown in, one per output (the results
    /// table's unit pickers set them; copies use them too).
    pub output_units: StoredValue<Vec<RwSignal<&'static str>>>,
}

impl Fields {
    /// The state of a page of `calc` opened with the fields `states`.
    pub fn new(calc: &'static Calculator, states: Vec<FieldState>) -> Fields {
        let signals = states
            .into_iter()
            .zip(calc.inputs)
            .map(|(state, input)| RwSignal::new(typed_in_language(input, state)))
            .collect();
        let output_units = calc
            .outputs
            .iter()
            .map(|o| RwSignal::new(o.default_unit()))
            .collect();
        Fields {
            calc,
            signals: StoredValue::new(signals),
            output_units: StoredValue::new(output_units),
        }
    }

    /// Sets every field to `states` (read from a preset or the defaults).
    pub fn set_all(&self, states: Vec<FieldState>) {
        self.signals.with_value(|s| {
            for ((signal, state), input) in s.iter().zip(states).zip(self.calc.inputs) {
                signal.set(typed_in_language(input, state));
            }
        });
    }

    /// The unit result `id` is shown in.
    pub fn output_unit(&self, id: &str) -> Option<RwSignal<&'static str>> {
        let n = self.calc.outputs.iter().position(|o| o.id == id)?;
        self.output_units.with_value(|u| u.get(n).copied())
    }

    /// The units every result is shown in now, in the outputs' order.
    pub fn output_units_now(&self) -> Vec<&'static str> {
        self.output_units
            .with_value(|u| u.iter().map(|s| s.get_untracked()).collect())
    }

    pub fn get(&self, id: &str) -> Option<RwSignal<FieldState>> {
        let n = self.calc.inputs.iter().position(|i| i.id == id)?;
        self.signals.with_value(|s| s.get(n).copied())
    }

    pub fn states(&self) -> Vec<FieldState> {
        self.signals
            .with_value(|s| s.iter().map(|f| f.get()).collect())
    }

    /// Writes an SI value into input `id`, in the field's display unit, to
    /// `digits` significant digits (a drag or an animation is no more precise).
    pub fn write_si(&self, id: &str, si: f64, digits: i32) {
        let (Some(signal), Some(input)) =
            (self.get(id), self.calc.inputs.iter().find(|i| i.id == id))
        else {
            return;
        };
        let quantity = input.quantity().unwrap_or(Quantity::Dimensionless);
        signal.update(|s| {
            s.text = field_number(round_sig(quantity.unit_or_si(s.unit).from_si(si), digits))
        });
    }
}

/// A field state read from a link, a preset or a default (decimal points,
/// comma-separated lists) as it is typed in the current language: with a
/// decimal comma, `0.5` becomes `0,5` and `1.5,2` becomes `1,5; 2` (in a
/// list of numbers, and in a text of numbers: `0-1:1.5,1-2:2` becomes
/// `0-1:1,5; 1-2:2`).
pub fn typed_in_language(input: &Input, state: FieldState) -> FieldState {
    if decimal_mark() == DecimalMark::Point {
        return state;
    }
    let text = match input.kind {
        InputKind::Number { .. } => localise(&state.text),
        InputKind::List { .. } => list_items(&state.text, DecimalMark::Point)
            .map(localise)
            .collect::<Vec<_>>()
            .join("; "),
        InputKind::Text { numbers: true, .. } => list_items(&state.text, DecimalMark::Point)
            .map(localise)
            .collect::<Vec<_>>()
            .join("; "),
        _ => return state,
    };
    FieldState { text, ..state }
}

/// The address bar's query, with any pending edit written first.
pub fn current_search() -> String {
    flush_url();
    window().location().search().unwrap_or_default()
}

/// The address bar's whole link, with any pending edit written first.
pub fn current_href() -> String {
    flush_url();
    window().location().href().unwrap_or_default()
}

/// How long edits must pause before the address bar follows them.
const URL_PAUSE: std::time::Duration = std::time::Duration::from_millis(250);

type QueryOfNow = Box<dyn Fn() -> Option<String>>;

thread_local! {
    /// The address-bar update waiting for the edits to pause: how to build
    /// the query, and the timer that will write it.
    static PENDING_URL: std::cell::RefCell<Option<(QueryOfNow, TimeoutHandle)>> =
        const { std::cell::RefCell::new(None) };
}

/// Keeps the address bar in step with edits, in place, once they pause for
/// [`URL_PAUSE`]: typing or dragging writes it once, not once per frame. A
/// `replaceState` costs the main thread about a millisecond, and Chromium
/// ignores more than 200 of them in 10 s, so a long drag written per frame
/// would stop updating the link. Everything that reads the link
/// ([`current_search`], [`current_href`]) and leaving the page write the
/// pending edit first. `query` gives `None` once its page is gone.
/// While an edit is pending, `<html>` carries `data-url-pending` (the browser
/// tests wait for it to clear).
pub fn set_url_after_pause(query: impl Fn() -> Option<String> + 'static) {
    let Ok(timer) = set_timeout_with_handle(flush_url, URL_PAUSE) else {
        return;
    };
    let earlier = PENDING_URL.with(|p| p.borrow_mut().replace((Box::new(query), timer)));
    match earlier {
        Some((_, earlier_timer)) => earlier_timer.clear(),
        None => mark_url_pending(true),
    }
}

/// Writes the pending edit, if any, now.
pub fn flush_url() {
    if let Some((query, timer)) = PENDING_URL.with(|p| p.borrow_mut().take()) {
        timer.clear();
        mark_url_pending(false);
        if let Some(query) = query() {
            set_url(&query, false);
        }
    }
}

/// Forgets the pending edit (its page is being replaced).
pub fn cancel_url() {
    if let Some((_, timer)) = PENDING_URL.with(|p| p.borrow_mut().take()) {
        timer.clear();
        mark_url_pending(false);
    }
}

fn mark_url_pending(pending: bool) {
    if let Some(root) = document().document_element() {
        let _ = if pending {
            root.set_attribute("data-url-pending", "")
        } else {
            root.remove_attribute("data-url-pending")
        };
    }
}

/// Writes `query` (a page state: `?c=…`, or empty for the index) with the
/// page parameters that outlive it into the address bar: a new history entry
/// (after writing a pending edit into the entry it leaves), or in place.
pub fn set_url(query: &str, push: bool) {
    if push {
        flush_url();
    }
    let search = window().location().search().unwrap_or_default();
    write_url(&keep_page_params(query, &search), push);
}

/// Replaces the page parameters for which `is_mine` holds by `params`
/// (encoded `key=value` pairs), in place: the sweep and the pins say so.
pub fn replace_page_params(is_mine: impl Fn(&str) -> bool, params: &[String]) {
    write_url(&replace(&current_search(), is_mine, params), false);
}

fn write_url(query: &str, push: bool) {
    let Ok(history) = window().history() else {
        return;
    };
    let path = window().location().pathname().unwrap_or_default();
    let url = format!("{path}{query}");
    let result = if push {
        history.push_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url))
    } else {
        history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url))
    };
    if result.is_err() {
        leptos::logging::warn!("could not update the URL");
    }
}

/// The page's notices about what the URL did not say clearly.
#[derive(Clone, Copy)]
pub struct Notices(pub RwSignal<Vec<Message>>);

/// Navigation to another query (a calculator, a preset, the index).
#[derive(Clone, Copy)]
pub struct Navigator(pub Callback<String>);

/// Whether the page is embedded (`embed=1`), for its parts that link
/// elsewhere: an embedded page links only to its full calculator.
#[derive(Clone, Copy)]
pub struct Embedded(pub bool);

/// May this page link to other pages of the site (not embedded)?
pub fn links_allowed() -> bool {
    !use_context::<Embedded>().is_some_and(|Embedded(e)| e)
}

/// Puts `#fragment` on the address bar's link, in place.
pub fn set_fragment(fragment: &str) {
    let location = window().location();
    let path = location.pathname().unwrap_or_default();
    let search = location.search().unwrap_or_default();
    if let Ok(history) = window().history() {
        let url = format!("{path}{search}#{fragment}");
        let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url));
    }
}

/// Opens the page of `query` as a new history entry.
pub fn navigate(query: String) {
    if let Some(Navigator(callback)) = use_context::<Navigator>() {
        callback.run(query);
    }
}
