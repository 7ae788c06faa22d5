//! The page `?page=corrections`: every correction the calculators make to
//! the printed book, from the core's registry ([`impacts_core::corrections`])
//! and the texts of the language tables. Each entry is addressable
//! (`?page=corrections#A4`): opened so, the page scrolls to it and moves the
//! focus there.

use leptos::prelude::*;
use wasm_bindgen::JsCast;

use impacts_core::calculators;
use impacts_core::corrections::{Correction, ALL, CLASSES};
use impacts_core::query::CALCULATOR;

use crate::present::{derived, text, text_with};
use crate::ui::markup::{correction_href, escaped, site_link};
use crate::ui::state::navigate;

/// Scrolls to the entry the address bar's fragment names (`#A4`), marks it
/// and gives it the focus; nothing if there is none.
pub fn show_fragment() {
    let hash = window().location().hash().unwrap_or_default();
    let Some(id) = hash.strip_prefix('#').filter(|id| !id.is_empty()) else {
        return;
    };
    let document = document();
    let Some(entry) = document.get_element_by_id(id) else {
        return;
    };
    if let Ok(marked) = document.query_selector_all("[data-target]") {
        for n in 0..marked.length() {
            if let Some(e) = marked
                .item(n)
                .and_then(|n| n.dyn_into::<web_sys::Element>().ok())
            {
                let _ = e.remove_attribute("data-target");
            }
        }
    }
    let _ = entry.set_attribute("data-target", "");
    entry.scroll_into_view();
    if let Ok(html) = entry.dyn_into::<web_sys::HtmlElement>() {
        let _ = html.focus();
    }
}

/// One entry as markup: id and title, where in the book, printed and
/// corrected, why, how it was checked, and the calculators that use it.
fn entry(correction: &Correction) -> String {
    let id = correction.id;
    let place = if correction.place.is_empty() {
        text_with(key::CORRECTIONS_WHERE, vec![correction.section.into()])
    } else {
        text_with(
            key::CORRECTIONS_WHERE_EQ,
            vec![correction.section.into(), correction.place.into()],
        )
    };
    let used_in: Vec<String> = correction
        .calculators
        .iter()
        .filter_map(|c| calculators::find(c))
        .map(|calc| {
            format!(
                "<a href=\"{}\" data-nav=\"\" data-uses=\"{}\">{}</a>",
                escaped(&site_link(&format!("?{CALCULATOR}={}", calc.id))),
                calc.id,
                escaped(&derived(&format!("{}.title", calc.id)))
            )
        })
        .collect();
    let mut rows = String::new();
    for (label, part) in [
        (key::CORRECTIONS_PRINTED, "printed"),
        (key::CORRECTIONS_CORRECTED, "corrected"),
        (key::CORRECTIONS_WHY, "why"),
        (key::CORRECTIONS_CHECKED, "checked"),
    ] {
        rows.push_str(&format!(
            "<dt>{}</dt><dd class=\"{part}\">{}</dd>",
            escaped(&text(label)),
            escaped(&derived(&correction.key(part)))
        ));
    }
    format!(
        "<article class=\"correction\" id=\"{id}\" data-correction-entry=\"{id}\" tabindex=\"-1\" aria-labelledby=\"{id}-title\">\
         <h3 id=\"{id}-title\"><a class=\"correction-id\" href=\"{href}\" data-correction=\"{id}\" aria-label=\"{link}\">{id}</a> {title}</h3>\
         <p class=\"correction-where\">{place}</p>\
         <dl>{rows}<dt>{used}</dt><dd>{users}</dd></dl></article>",
        href = escaped(&correction_href(correction)),
        link = escaped(&text_with(key::CORRECTIONS_LINK, vec![id.into()])),
        title = escaped(&derived(&correction.key("title"))),
        place = escaped(&place),
        used = escaped(&text(key::CORRECTIONS_USED_IN)),
        users = used_in.join(", "),
    )
}

/// The index of the ids and the entries, class by class, as markup (which
/// costs far less code in the module than a view of elements).
fn entries() -> String {
    let mut html = String::from("<ul class=\"correction-index\">");
    for c in ALL {
        html.push_str(&format!(
            "<li><a href=\"{}\" data-correction=\"{}\">{}</a></li>",
            escaped(&correction_href(c)),
            c.id,
            c.id
        ));
    }
    html.push_str("</ul>");
    for class in CLASSES {
        html.push_str(&format!(
            "<h2>{}</h2>",
            escaped(&derived(&format!("corrections.class.{class}")))
        ));
        for c in ALL.iter().filter(|c| c.class() == class) {
            html.push_str(&entry(c));
        }
    }
    html
}

#[component]
pub fn CorrectionsPage() -> impl IntoView {
    let title = text(key::CORRECTIONS_TITLE);
    document().set_title(&format!(
        "{title} — {}",
        text(crate::present::key::SITE_TITLE)
    ));
    on_cleanup(|| document().set_title(&text(crate::present::key::SITE_TITLE)));
    // Once the entries are on the page, the one the link names comes into view.
    request_animation_frame(show_fragment);
    view! {
        <section class="corrections" data-corrections="">
            <nav class="crumbs">
                <a href="./" on:click=move |ev| {
                    ev.prevent_default();
                    navigate(String::new());
                }>{"← "}{text(crate::ui::page::key::SITE_BACK)}</a>
            </nav>
            <h1>{title}</h1>
            <p class="lead">{text(key::CORRECTIONS_LEAD)}</p>
            <div class="correction-entries" inner_html=entries()></div>
        </section>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        CORRECTIONS_CHECKED = "corrections.checked",
        CORRECTIONS_CORRECTED = "corrections.corrected",
        CORRECTIONS_LEAD = "corrections.lead",
        CORRECTIONS_LINK = "corrections.link",
        CORRECTIONS_PRINTED = "corrections.printed",
        CORRECTIONS_TITLE = "corrections.title",
        CORRECTIONS_USED_IN = "corrections.used_in",
        CORRECTIONS_WHERE = "corrections.where",
        CORRECTIONS_WHERE_EQ = "corrections.where_eq",
        CORRECTIONS_WHY = "corrections.why",
    }
}
