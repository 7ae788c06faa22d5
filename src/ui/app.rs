//! The application: the site's header and footer around the index or one
//! calculator, as the URL's `?c=` asks, with the notices about what the
//! link did not say clearly.

use leptos::prelude::*;
use wasm_bindgen::JsCast;

use impacts_core::query::{keep_page_params, route, Route, View, CORRECTIONS, PAGE};

use crate::present::{message, text};
use crate::ui::corrections::{show_fragment, CorrectionsPage};
use crate::ui::embed::EmbedChrome;
use crate::ui::index::Index;
use crate::ui::language::{init_language, LanguageSwitch};
use crate::ui::markup::site_link;
use crate::ui::offline::OfflineStatus;
use crate::ui::page::CalculatorPage;
use crate::ui::state::{
    cancel_url, current_search, flush_url, set_fragment, set_url, Embedded, Navigator, Notices,
};

/// The in-site link a click landed on (`a[data-correction]`, `a[data-nav]`),
/// as its query and fragment, when the click is a plain one (no modifier
/// key, the main button): the page follows such a link itself, without
/// loading anew.
fn in_site_link(ev: &leptos::ev::MouseEvent) -> Option<String> {
    if ev.button() != 0 || ev.ctrl_key() || ev.meta_key() || ev.shift_key() || ev.alt_key() {
        return None;
    }
    let target = ev.target()?.dyn_into::<web_sys::Element>().ok()?;
    let link = target
        .closest("a[data-correction], a[data-nav]")
        .ok()
        .flatten()?;
    let href = link.get_attribute("href")?;
    href.starts_with('?').then_some(href)
}

#[component]
pub fn App() -> impl IntoView {
    init_language();
    let (initial_route, mut initial_notices) = route(&current_search());
    let (view, view_notices) = View::from_query(&current_search());
    initial_notices.extend(view_notices);
    let embedded_calc = match &initial_route {
        Route::Calculator { calc, .. } if view.embedded => Some(calc.id),
        _ => None,
    };
    let route_now = RwSignal::new(initial_route);
    let notices = RwSignal::new(initial_notices);
    // Bumped on every navigation so the page is rebuilt from the new state.
    let generation = RwSignal::new(0u32);

    // The query the page shows: a history step that changes only the
    // fragment (`#A4`) scrolls instead of building the page anew.
    let shown = StoredValue::new(current_search());
    let navigate = move |link: String| {
        let (query, fragment) = match link.split_once('#') {
            Some((q, f)) => (q.to_string(), Some(f.to_string())),
            None => (link, None),
        };
        let here = window().location().search().unwrap_or_default();
        if let Some(fragment) = fragment
            .as_deref()
            .filter(|_| keep_page_params(&query, &here) == here)
        {
            // Another entry of the page shown: no new page, only another place on it.
            set_fragment(fragment);
            show_fragment();
            return;
        }
        set_url(&query, true);
        if let Some(fragment) = &fragment {
            set_fragment(fragment);
        }
        let (r, n) = route(&query);
        shown.set_value(window().location().search().unwrap_or_default());
        notices.set(n);
        route_now.set(r);
        generation.update(|g| *g += 1);
        window().scroll_to_with_x_and_y(0.0, 0.0);
    };
    provide_context(Navigator(Callback::new(navigate)));
    provide_context(Notices(notices));
    provide_context(Embedded(view.embedded));

    let on_popstate = window_event_listener(leptos::ev::popstate, move |_| {
        let search = window().location().search().unwrap_or_default();
        if shown.get_value() == search {
            show_fragment();
            return;
        }
        // The entry is another one now: an edit pending for the one left is dropped.
        cancel_url();
        shown.set_value(search);
        let (r, n) = route(&current_search());
        notices.set(n);
        route_now.set(r);
        generation.update(|g| *g += 1);
    });
    // Leaving the page (reload, another site, closing the tab) keeps the last edit.
    let on_pagehide = window_event_listener(leptos::ev::pagehide, |_| flush_url());
    on_cleanup(move || {
        on_popstate.remove();
        on_pagehide.remove();
    });

    view! {
        <div class="app" data-embed=view.embedded.then_some("") data-show=view.show_attr()
            on:click=move |ev| {
                if let Some(link) = in_site_link(&ev) {
                    ev.prevent_default();
                    navigate(link);
                }
            }>
            <header class="site-header">
                <a class="brand" href="./" on:click=move |ev| {
                    ev.prevent_default();
                    navigate(String::new());
                }>
                    <span class="brand-mark" aria-hidden="true">"⟂"</span>
                    {text(crate::present::key::SITE_TITLE)}
                </a>
                <OfflineStatus/>
                <LanguageSwitch/>
            </header>
            <Show when=move || !notices.with(Vec::is_empty)>
                <div class="notices" role="status" data-notice="">
                    {move || notices.get().iter().map(|n| view! { <p>{message(n)}</p> }).collect_view()}
                </div>
            </Show>
            <main>
                {move || {
                    generation.track();
                    match route_now.get() {
                        Route::Index => view! { <Index/> }.into_any(),
                        Route::Corrections => view! { <CorrectionsPage/> }.into_any(),
                        Route::Calculator { calc, states } => {
                            view! { <CalculatorPage calc=calc initial=states/> }.into_any()
                        }
                    }
                }}
            </main>
            {view.embedded.then(|| view! { <EmbedChrome calculator=embedded_calc/> })}
            <footer class="site-footer">
                {text(key::SITE_FOOTER)} " "
                <a href=site_link(&format!("?{PAGE}={CORRECTIONS}")) data-nav="">
                    {text(crate::ui::markup::key::SITE_CORRECTIONS)}
                </a>
            </footer>
        </div>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        SITE_FOOTER = "site.footer",
    }
}
