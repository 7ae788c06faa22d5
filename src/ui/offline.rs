//! Offline use: registers the service worker that precaches the site
//! (`offline.js`) and says when the page works offline and when a newer
//! build waits to take over.

use leptos::prelude::*;
use wasm_bindgen::prelude::*;

use crate::present::text;

#[wasm_bindgen(module = "/src/ui/offline.js")]
extern "C" {
    #[wasm_bindgen(js_name = watchOffline)]
    fn watch_offline(on_state: &Closure<dyn FnMut(String)>);
    #[wasm_bindgen(js_name = takeUpdate)]
    fn take_update();
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum OfflineState {
    /// Not (yet) cached, or no service worker in this browser.
    Unknown,
    /// Everything is cached: the page opens and computes without a network.
    Ready,
    /// A newer build is cached and waits for a reload.
    Update,
}

/// The offline status line of the site header.
#[component]
pub fn OfflineStatus() -> impl IntoView {
    let state = RwSignal::new(OfflineState::Unknown);
    // Debug builds (`trunk serve`) are rebuilt all the time: a cached copy would only get in the way.
    if !cfg!(debug_assertions) {
        let on_state = Closure::<dyn FnMut(String)>::new(move |s: String| {
            state.set(match s.as_str() {
                "ready" => OfflineState::Ready,
                "update" => OfflineState::Update,
                _ => OfflineState::Unknown,
            });
        });
        watch_offline(&on_state);
        // The worker reports for the whole life of the page, which this component shares.
        on_state.forget();
    }
    let attr = move || match state.get() {
        OfflineState::Unknown => "",
        OfflineState::Ready => "ready",
        OfflineState::Update => "update",
    };
    view! {
        <div class="offline-status" role="status" data-offline=attr>
            {move || match state.get() {
                OfflineState::Unknown => None,
                OfflineState::Ready => Some(view! { <span>{text(key::OFFLINE_READY)}</span> }.into_any()),
                OfflineState::Update => Some(
                    view! {
                        <span>{text(key::OFFLINE_UPDATE)}</span>
                        " "
                        <button type="button" class="secondary" data-update="" on:click=|_| take_update()>
                            {text(key::OFFLINE_RELOAD)}
                        </button>
                    }
                    .into_any(),
                ),
            }}
        </div>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        OFFLINE_READY = "offline.ready",
        OFFLINE_RELOAD = "offline.reload",
        OFFLINE_UPDATE = "offline.update",
    }
}
