//! The application: the site's header and footer around the index or one
//! calculator, as the URL's `?c=` asks, with the notices about what the
//! link did not say clearly.

use leptos::prelude::*;

use impacts_core::query::{route, Route, View};

use crate::present::{message, text};
use crate::ui::embed::EmbedChrome;
use crate::ui::index::Index;
use crate::ui::language::{init_language, LanguageSwitch};
use crate::ui::offline::OfflineStatus;
use crate::ui::page::CalculatorPage;
use crate::ui::state::{cancel_url, current_search, flush_url, set_url, Navigator, Notices};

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

    let navigate = move |query: String| {
        set_url(&query, true);
        let (r, n) = route(&query);
        notices.set(n);
        route_now.set(r);
        generation.update(|g| *g += 1);
        window().scroll_to_with_x_and_y(0.0, 0.0);
    };
    provide_context(Navigator(Callback::new(navigate)));
    provide_context(Notices(notices));

    let on_popstate = window_event_listener(leptos::ev::popstate, move |_| {
        // The entry is another one now: an edit pending for the one left is dropped.
        cancel_url();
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
        <div class="app" data-embed=view.embedded.then_some("") data-show=view.show_attr()>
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
                        Route::Calculator { calc, states } => {
                            view! { <CalculatorPage calc=calc initial=states/> }.into_any()
                        }
                    }
                }}
            </main>
            {view.embedded.then(|| view! { <EmbedChrome calculator=embedded_calc/> })}
            <footer class="site-footer">{text(key::SITE_FOOTER)}</footer>
        </div>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        SITE_FOOTER = "site.footer",
    }
}
