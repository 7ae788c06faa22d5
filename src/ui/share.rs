//! The "Share / embed" dialog of a calculator: the link of the current state
//! and an `<iframe>` snippet for course material, each with a copy button.

use leptos::html::{Dialog, Textarea};
use leptos::prelude::*;

use impacts_core::model::Calculator;
use impacts_core::query::{without, Scope, PARTS};

use crate::present::{derived, text, title};
use crate::ui::clipboard::copy_text;
use crate::ui::state::current_search;

/// CSS selectors of the page parts that `show=` names, in `PARTS` order.
const PART_SELECTORS: [&str; 4] = [".inputs-column", ".results", ".plots", ".formulas"];

/// Room for the embedded page's own chrome (padding, the full-page link), CSS pixels.
const CHROME_HEIGHT: f64 = 90.0;

fn current_link() -> String {
    let location = window().location();
    let origin = location.origin().unwrap_or_default();
    let path = location.pathname().unwrap_or_default();
    let query = without(&current_search(), Scope::View);
    format!("{origin}{path}{query}")
}

/// The height the chosen parts take here, stacked as in a narrow iframe,
/// rounded up to 50 px: a start that the parent's auto-size script refines.
fn stacked_height(parts: &[&str]) -> u32 {
    let document = document();
    let content: f64 = PARTS
        .iter()
        .zip(PART_SELECTORS)
        .filter(|(part, _)| parts.contains(part))
        .filter_map(|(_, selector)| document.query_selector(selector).ok().flatten())
        .map(|e| e.get_bounding_client_rect().height() + 16.0)
        .sum();
    let total = content + CHROME_HEIGHT;
    ((total / 50.0).ceil() * 50.0) as u32
}

fn escape_attr(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
}

fn iframe_snippet(link: &str, title: &str, parts: &[&str]) -> String {
    let mut src = format!("{link}&embed=1");
    if parts.len() < PARTS.len() {
        src.push_str("&show=");
        src.push_str(&parts.join(","));
    }
    format!(
        "<iframe src=\"{}\" title=\"{}\" width=\"100%\" height=\"{}\" style=\"border:0\" loading=\"lazy\"></iframe>",
        escape_attr(&src),
        escape_attr(title),
        stacked_height(parts)
    )
}

#[component]
fn CopyField(
    label: String,
    content: Signal<String>,
    name: &'static str,
    rows: u32,
) -> impl IntoView {
    let area = NodeRef::<Textarea>::new();
    let copied = RwSignal::new(false);
    let copy = move |_| {
        let Some(element) = area.get() else {
            return;
        };
        leptos::task::spawn_local(async move {
            if copy_text(&element.value()).await {
                copied.set(true);
                set_timeout(
                    move || copied.set(false),
                    std::time::Duration::from_millis(1500),
                );
            } else {
                // Without a clipboard the text is selected for Ctrl+C.
                element.select();
            }
        });
    };
    let id = format!("share-{name}");
    view! {
        <div class="share-field">
            <label for=id.clone()>{label}</label>
            <textarea id=id node_ref=area readonly rows=rows data-share=name prop:value=content></textarea>
            <button type="button" class="secondary" data-copy=name on:click=copy>
                {move || if copied.get() { text(crate::present::key::SHARE_COPIED) } else { text(key::SHARE_COPY) }}
            </button>
        </div>
    }
}

/// The button that opens the dialog, and the dialog.
#[component]
pub fn ShareButton(calc: &'static Calculator) -> impl IntoView {
    let dialog = NodeRef::<Dialog>::new();
    let link = RwSignal::new(String::new());
    let parts = RwSignal::new(PARTS.to_vec());
    let title = title(calc);
    let snippet = Signal::derive(move || parts.with(|p| iframe_snippet(&link.get(), &title, p)));
    let open = move |_| {
        link.set(current_link());
        if let Some(d) = dialog.get() {
            let _ = d.show_modal();
        }
    };
    let close = move |_| {
        if let Some(d) = dialog.get() {
            d.close();
        }
    };
    let toggle = move |part: &'static str, on: bool| {
        parts.update(|p| {
            if on {
                *p = PARTS
                    .iter()
                    .copied()
                    .filter(|x| *x == part || p.contains(x))
                    .collect();
            } else if p.len() > 1 {
                p.retain(|x| *x != part);
            }
        });
    };
    view! {
        <button type="button" class="secondary" data-share-open="" on:click=open>{text(key::SHARE_OPEN)}</button>
        <dialog class="share-dialog" node_ref=dialog aria-labelledby="share-title">
            <h2 id="share-title">{text(key::SHARE_TITLE)}</h2>
            <CopyField label=text(key::SHARE_LINK) content=Signal::derive(move || link.get()) name="link" rows=2/>
            <fieldset class="share-parts">
                <legend>{text(key::SHARE_PARTS)}</legend>
                {PARTS
                    .iter()
                    .map(|part| {
                        let part = *part;
                        view! {
                            <label>
                                <input
                                    type="checkbox"
                                    data-share-part=part
                                    prop:checked=move || parts.with(|p| p.contains(&part))
                                    on:change=move |ev| toggle(part, event_target_checked(&ev))
                                />
                                {derived(&format!("share.part.{part}"))}
                            </label>
                        }
                    })
                    .collect_view()}
            </fieldset>
            <CopyField label=text(key::SHARE_SNIPPET) content=snippet name="snippet" rows=4/>
            <p class="hint">{text(key::SHARE_AUTOSIZE)}</p>
            <div class="form-actions">
                <button type="button" data-share-close="" on:click=close>{text(key::SHARE_CLOSE)}</button>
            </div>
        </dialog>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        SHARE_AUTOSIZE = "share.autosize",
        SHARE_CLOSE = "share.close",
        SHARE_COPY = "share.copy",
        SHARE_LINK = "share.link",
        SHARE_OPEN = "share.open",
        SHARE_PARTS = "share.parts",
        SHARE_SNIPPET = "share.snippet",
        SHARE_TITLE = "share.title",
    }
}
