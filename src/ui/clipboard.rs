//! The clipboard, where the browser offers one.

use leptos::prelude::*;

/// Puts `text` on the clipboard; false where there is none (pages that are
/// not secure) or the browser refuses.
pub async fn copy_text(text: &str) -> bool {
    let navigator = window().navigator();
    let has_clipboard =
        js_sys::Reflect::get(&navigator, &"clipboard".into()).is_ok_and(|c| !c.is_undefined());
    has_clipboard
        && wasm_bindgen_futures::JsFuture::from(navigator.clipboard().write_text(text))
            .await
            .is_ok()
}
