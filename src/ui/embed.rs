//! Embedding in course material. `?c=<id>&…&embed=1` shows the calculator
//! alone (no site navigation; the calculator page ends with one link to the
//! full page, with its state), `&show=` picks its parts, and the page posts
//! its height to the parent window whenever it changes, so the parent can
//! size the iframe to the content:
//! `{ type: "impacts:height", calculator: "<id>", height: <CSS pixels> }`.

use leptos::prelude::*;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};

/// The `type` of the height message posted to the parent window.
pub const HEIGHT_MESSAGE: &str = "impacts:height";

fn post_height(calculator: &str) {
    let window = window();
    let Ok(Some(parent)) = window.parent() else {
        return;
    };
    if parent == window {
        return;
    }
    let Some(root) = document().document_element() else {
        return;
    };
    let message = js_sys::Object::new();
    let height = root.get_bounding_client_rect().height().ceil();
    for (key, value) in [
        ("type", JsValue::from_str(HEIGHT_MESSAGE)),
        ("calculator", JsValue::from_str(calculator)),
        ("height", JsValue::from_f64(height)),
    ] {
        let _ = js_sys::Reflect::set(&message, &JsValue::from_str(key), &value);
    }
    // The height says nothing private: any course page may receive it.
    let _ = parent.post_message(&message, "*");
}

/// In an embedded page: the height messages to the parent window.
#[component]
pub fn EmbedChrome(calculator: Option<&'static str>) -> impl IntoView {
    let calculator = calculator.unwrap_or("");
    let observer = StoredValue::new_local(None::<(web_sys::ResizeObserver, Closure<dyn FnMut()>)>);
    let callback = Closure::<dyn FnMut()>::new(move || post_height(calculator));
    if let (Ok(watch), Some(root)) = (
        web_sys::ResizeObserver::new(callback.as_ref().unchecked_ref()),
        document().document_element(),
    ) {
        watch.observe(&root);
        observer.set_value(Some((watch, callback)));
    }
    on_cleanup(move || {
        if let Some((watch, _)) = observer.try_update_value(Option::take).flatten() {
            watch.disconnect();
        }
    });
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        EMBED_OPEN_FULL = "embed.open_full",
    }
}
