//! Embedding in course material. `?c=<id>&…&embed=1` shows the calculator
//! alone (no site navigation, one link to the full page), `&show=` picks its
//! parts, and the page posts its height to the parent window whenever it
//! changes, so the parent can size the iframe to the content:
//! `{ type: "impacts:height", calculator: "<id>", height: <CSS pixels> }`.

use leptos::prelude::*;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};

use crate::form::{parse_query, percent_encode};
use crate::i18n::{t, t_fmt};

/// Query parameters that say how the page is shown, not what it computes.
const VIEW_PARAMS: [&str; 2] = ["embed", "show"];

/// The parts of a calculator that `show=` can pick, in page order.
pub const PARTS: [&str; 4] = ["inputs", "results", "plots", "formulas"];

/// The `type` of the height message posted to the parent window.
pub const HEIGHT_MESSAGE: &str = "impacts:height";

pub fn is_view_param(key: &str) -> bool {
    VIEW_PARAMS.contains(&key)
}

/// How the URL asks the page to be shown.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EmbedView {
    pub embedded: bool,
    /// The parts to show (`PARTS` order); all of them unless `show=` names some.
    pub parts: Vec<&'static str>,
}

impl EmbedView {
    /// Reads `embed` and `show` from a query string; the notices name the
    /// parts of `show=` that do not exist.
    pub fn from_query(search: &str) -> (EmbedView, Vec<String>) {
        let pairs = parse_query(search);
        let embedded = pairs
            .iter()
            .any(|(k, v)| k == "embed" && matches!(v.as_str(), "1" | "true" | "yes" | ""));
        let mut notices = Vec::new();
        let mut parts = Vec::new();
        for (_, list) in pairs.iter().filter(|(k, _)| k == "show") {
            for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
                match PARTS.iter().find(|p| **p == name) {
                    Some(p) => parts.push(*p),
                    None => notices.push(t_fmt("notice.unknown_part", &[name, &PARTS.join(", ")])),
                }
            }
        }
        let parts = if parts.is_empty() {
            PARTS.to_vec()
        } else {
            PARTS
                .iter()
                .copied()
                .filter(|p| parts.contains(p))
                .collect()
        };
        (EmbedView { embedded, parts }, notices)
    }

    /// The `data-show` attribute: the shown parts, space-separated (for `[data-show~=…]`).
    pub fn show_attr(&self) -> String {
        self.parts.join(" ")
    }
}

/// `query` (a calculator state) with the view parameters of `current` kept,
/// so editing an embedded calculator leaves it embedded.
pub fn keep_view_params(query: &str, current: &str) -> String {
    crate::form::keep_params_of(query, current, is_view_param)
}

/// `query` without the view parameters: the link of the full page of the same state.
pub fn without_view_params(query: &str) -> String {
    let rest: Vec<String> = parse_query(query)
        .into_iter()
        .filter(|(k, _)| !is_view_param(k))
        .map(|(k, v)| format!("{}={}", percent_encode(&k), percent_encode(&v)))
        .collect();
    if rest.is_empty() {
        String::new()
    } else {
        format!("?{}", rest.join("&"))
    }
}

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

/// In an embedded page: the link to the full calculator, and the height
/// messages to the parent window.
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
    // The link follows the state the reader has reached when they click it.
    let full_page = move |ev: leptos::ev::MouseEvent| {
        let Some(link) = ev
            .current_target()
            .and_then(|t| t.dyn_into::<web_sys::HtmlAnchorElement>().ok())
        else {
            return;
        };
        let query = without_view_params(&crate::ui::current_search());
        let path = window().location().pathname().unwrap_or_default();
        link.set_href(&format!("{path}{query}"));
    };
    view! {
        <p class="embed-full">
            <a href="./" target="_blank" rel="noopener" data-full-link="" on:click=full_page>
                {t("embed.open_full")}
            </a>
        </p>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn show_picks_parts_in_page_order() {
        let (view, notices) = EmbedView::from_query("?c=hammer&embed=1&show=plots,inputs");
        assert!(view.embedded);
        assert_eq!(view.parts, vec!["inputs", "plots"]);
        assert!(notices.is_empty());
    }

    #[test]
    fn show_defaults_to_everything_and_names_unknown_parts() {
        let (view, notices) = EmbedView::from_query("?c=hammer&show=graphs");
        assert!(!view.embedded);
        assert_eq!(view.parts, PARTS.to_vec());
        assert_eq!(notices.len(), 1);
        assert!(notices[0].contains("graphs"));
    }

    #[test]
    fn editing_keeps_the_view_parameters() {
        assert_eq!(
            keep_view_params(
                "?c=hammer&m1=2",
                "?c=hammer&embed=1&show=inputs,results&m1=1"
            ),
            "?c=hammer&m1=2&embed=1&show=inputs,results"
        );
        assert_eq!(keep_view_params("?c=hammer", "?c=hammer"), "?c=hammer");
        assert_eq!(keep_view_params("", "?embed=1"), "");
    }

    #[test]
    fn the_full_page_link_drops_the_view_parameters() {
        assert_eq!(
            without_view_params("?c=hammer&embed=1&m1=2&show=plots"),
            "?c=hammer&m1=2"
        );
    }
}
