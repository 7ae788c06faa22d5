//! A part of the page that scrolls (a wide formula, the results pinned on a
//! phone) must be reachable by keyboard (WCAG 2.1.1): while its content
//! overflows it, it takes the focus (`tabindex="0"`) and a name; when it
//! fits again, it is no stop of the Tab key any more.

use leptos::html::ElementType;
use leptos::prelude::*;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;

/// Does `element` scroll in a direction its style lets it scroll?
fn scrolls(element: &web_sys::Element) -> bool {
    let style = window().get_computed_style(element).ok().flatten();
    let may = |property: &str| {
        style
            .as_ref()
            .and_then(|s| s.get_property_value(property).ok())
            .is_some_and(|v| v == "auto" || v == "scroll")
    };
    (may("overflow-x") && element.scroll_width() > element.client_width())
        || (may("overflow-y") && element.scroll_height() > element.client_height())
}

fn update(element: &web_sys::Element, name: &str) {
    let focusable = element.has_attribute("tabindex");
    match (scrolls(element), focusable) {
        (true, false) => {
            let _ = element.set_attribute("tabindex", "0");
            if !name.is_empty() {
                let _ = element.set_attribute("role", "group");
                let _ = element.set_attribute("aria-label", name);
            }
        }
        (false, true) => {
            let _ = element.remove_attribute("tabindex");
            if !name.is_empty() {
                let _ = element.remove_attribute("role");
                let _ = element.remove_attribute("aria-label");
            }
        }
        _ => {}
    }
}

/// Watches the element of `node` (and its first child, whose size is the
/// content's) and keeps it focusable while it scrolls. `what` names it when
/// it is focusable ("…, scrollable"); `None`: it has a name of its own.
pub fn keyboard_scrollable<E>(node: NodeRef<E>, what: Option<String>)
where
    E: ElementType,
    E::Output: JsCast + Clone + 'static,
{
    let name = what.map_or_else(String::new, |what| {
        crate::present::text_with(key::PAGE_SCROLL_REGION, vec![what.into()])
    });
    let watcher = StoredValue::new_local(None::<(web_sys::ResizeObserver, Closure<dyn FnMut()>)>);
    node.on_load(move |element| {
        let Ok(element) = element.dyn_into::<web_sys::Element>() else {
            return;
        };
        let watched = element.clone();
        let callback = Closure::<dyn FnMut()>::new(move || update(&watched, &name));
        let Ok(observer) = web_sys::ResizeObserver::new(callback.as_ref().unchecked_ref()) else {
            return;
        };
        observer.observe(&element);
        if let Some(child) = element.first_element_child() {
            observer.observe(&child);
        }
        watcher.set_value(Some((observer, callback)));
    });
    on_cleanup(move || {
        if let Some((observer, _)) = watcher.try_update_value(Option::take).flatten() {
            observer.disconnect();
        }
    });
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PAGE_SCROLL_REGION = "page.scroll_region",
    }
}
