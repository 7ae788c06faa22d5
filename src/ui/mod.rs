//! The web interface: a generic page that renders any [`Calculator`]
//! description, the index, and the URL ↔ state plumbing.

mod animation;
mod embed;
mod export;
mod field;
mod frame;
mod index;
mod language;
mod offline;
mod page;
mod pins;
mod plot_view;
mod plot_worker;
mod results;
mod rows;
mod scrub;
mod share;
mod sweep;

use leptos::prelude::*;

use crate::calculators;
use crate::form::{from_query_value, parse_query, FieldState};
use crate::i18n::{t, t_fmt};
use crate::model::Calculator;

/// Which view the URL asks for, with the field states read from it.
#[derive(Clone)]
pub enum Route {
    Index,
    Calculator {
        calc: &'static Calculator,
        states: Vec<FieldState>,
    },
}

/// Reads the route from a query string; the notices say what was not understood.
pub fn route_from_query(search: &str) -> (Route, Vec<String>) {
    let pairs = parse_query(search);
    let mut notices = Vec::new();
    let Some((_, id)) = pairs.iter().find(|(k, _)| k == "c") else {
        return (Route::Index, notices);
    };
    let Some(calc) = calculators::find(id) else {
        notices.push(t_fmt("notice.unknown_calculator", &[id]));
        return (Route::Index, notices);
    };
    let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
    let known = |k: &str| {
        k == "c"
            || embed::is_view_param(k)
            || sweep::is_param(k)
            || pins::is_param(k)
            || language::is_language_param(k)
    };
    for (key, value) in pairs.iter().filter(|(k, _)| !known(k)) {
        match calc.inputs.iter().position(|i| i.id == key) {
            Some(n) => match from_query_value(&calc.inputs[n], value) {
                Ok(state) => states[n] = state,
                Err(notice) => notices.push(notice),
            },
            None => notices.push(t_fmt("notice.unknown_key", &[key])),
        }
    }
    (Route::Calculator { calc, states }, notices)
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

/// Puts `query` in the address bar: a new history entry (after writing a
/// pending edit into the entry it leaves), or in place.
pub fn set_url(query: &str, push: bool) {
    if push {
        flush_url();
    }
    let Ok(history) = window().history() else {
        return;
    };
    let path = window().location().pathname().unwrap_or_default();
    let search = window().location().search().unwrap_or_default();
    let query = embed::keep_view_params(query, &search);
    let query = sweep::keep_params(&query, &search);
    let query = language::keep_language_param(&query, &search);
    let url = if query.is_empty() {
        path
    } else {
        format!("{path}{query}")
    };
    let result = if push {
        history.push_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url))
    } else {
        history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url))
    };
    if result.is_err() {
        leptos::logging::warn!("could not update the URL");
    }
}

/// The application: index or one calculator, chosen by `?c=`.
#[component]
pub fn App() -> impl IntoView {
    language::init_language();
    let (initial_route, mut initial_notices) = route_from_query(&current_search());
    let (embed_view, embed_notices) = embed::EmbedView::from_query(&current_search());
    initial_notices.extend(embed_notices);
    let embedded_calc = match &initial_route {
        Route::Calculator { calc, .. } if embed_view.embedded => Some(calc.id),
        _ => None,
    };
    let route = RwSignal::new(initial_route);
    let notices = RwSignal::new(initial_notices);
    // Bumped on every navigation so the page is rebuilt from the new state.
    let generation = RwSignal::new(0u32);

    let navigate = move |query: String| {
        set_url(&query, true);
        let (r, n) = route_from_query(&query);
        notices.set(n);
        route.set(r);
        generation.update(|g| *g += 1);
        window().scroll_to_with_x_and_y(0.0, 0.0);
    };
    provide_context(Navigator(Callback::new(navigate)));
    provide_context(Notices(notices));

    let on_popstate = window_event_listener(leptos::ev::popstate, move |_| {
        // The entry is another one now: an edit pending for the one left is dropped.
        cancel_url();
        let (r, n) = route_from_query(&current_search());
        notices.set(n);
        route.set(r);
        generation.update(|g| *g += 1);
    });
    // Leaving the page (reload, another site, closing the tab) keeps the last edit.
    let on_pagehide = window_event_listener(leptos::ev::pagehide, |_| flush_url());
    on_cleanup(move || {
        on_popstate.remove();
        on_pagehide.remove();
    });

    view! {
        <div class="app" data-embed=embed_view.embedded.then_some("") data-show=embed_view.show_attr()>
            <header class="site-header">
                <a class="brand" href="./" on:click=move |ev| {
                    ev.prevent_default();
                    navigate(String::new());
                }>
                    <span class="brand-mark" aria-hidden="true">"⟂"</span>
                    {t("site.title")}
                </a>
                <offline::OfflineStatus/>
                <language::LanguageSwitch/>
            </header>
            <Show when=move || !notices.get().is_empty()>
                <div class="notices" role="status" data-notice="">
                    {move || notices.get().into_iter().map(|n| view! { <p>{n}</p> }).collect_view()}
                </div>
            </Show>
            <main>
                {move || {
                    generation.track();
                    match route.get() {
                        Route::Index => view! { <index::Index/> }.into_any(),
                        Route::Calculator { calc, states } => {
                            view! { <page::CalculatorPage calc=calc initial=states/> }.into_any()
                        }
                    }
                }}
            </main>
            {embed_view.embedded.then(|| view! { <embed::EmbedChrome calculator=embedded_calc/> })}
            <footer class="site-footer">{t("site.footer")}</footer>
        </div>
    }
}

/// The page's notices about what the URL did not say clearly.
#[derive(Clone, Copy)]
pub struct Notices(pub RwSignal<Vec<String>>);

/// Navigation to another query (a calculator, a preset, the index).
#[derive(Clone, Copy)]
pub struct Navigator(pub Callback<String>);

pub fn navigate(query: String) {
    if let Some(Navigator(callback)) = use_context::<Navigator>() {
        callback.run(query);
    }
}

/// A symbol with its subscript: `F_max` → F<sub>max</sub>, `a_max/g` →
/// a<sub>max</sub>/g.
pub fn symbol(text: &'static str) -> AnyView {
    match text.split_once('_') {
        None => text.into_any(),
        Some((base, rest)) => {
            let end = rest
                .find(|c: char| !(c.is_alphanumeric() || c == ','))
                .unwrap_or(rest.len());
            let (sub, tail) = rest.split_at(end);
            view! { {base}<sub>{sub}</sub>{tail} }.into_any()
        }
    }
}

/// How a unit is shown in a picker; a plain ratio has none.
pub fn unit_label(unit: &crate::units::Unit) -> &'static str {
    if unit.label.is_empty() {
        "–"
    } else {
        unit.label
    }
}
