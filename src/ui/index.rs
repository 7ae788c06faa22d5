//! The list of all calculators, grouped by chapter, with a search box.

use leptos::prelude::*;

use crate::i18n::latin_lowercase;
use crate::present::{derived, text, text_with};
use crate::ui::markup::site_link;
use crate::ui::state::Navigator;
use impacts_core::calculators;
use impacts_core::query::{CORRECTIONS, PAGE};

/// Does every word of the query occur in the calculator's id, title,
/// summary, chapter title, section or equation numbers (so "4.38" finds
/// the calculator that implements that equation)?
fn matches(id: &str, query: &str) -> bool {
    let query = latin_lowercase(query.trim());
    if query.is_empty() {
        return true;
    }
    let Some(calc) = calculators::find(id) else {
        return false;
    };
    let equations: Vec<&str> = crate::present::formula::entries(calc)
        .iter()
        .map(|e| e.number)
        .collect();
    let haystack = latin_lowercase(&format!(
        "{id} {} {} {} {} {}",
        derived(&format!("{id}.title")),
        derived(&format!("{id}.summary")),
        derived(&format!("chapter.{}", calc.chapter)),
        calc.section,
        equations.join(" ")
    ));
    query.split_whitespace().all(|word| haystack.contains(word))
}

#[component]
pub fn Index() -> impl IntoView {
    let query = RwSignal::new(String::new());
    let navigator = use_context::<Navigator>();
    let chapters = calculators::chapters();
    let any_match = move || {
        let q = query.get();
        calculators::ALL.iter().any(|c| matches(c.id, &q))
    };
    view! {
        <section class="index" data-index="">
            <h1>{text(key::SITE_INDEX_TITLE)}</h1>
            <p class="lead">{text(key::SITE_SUBTITLE)}</p>
            <p class="lead">
                {text(key::SITE_INDEX_CORRECTIONS)} " "
                <a href=site_link(&format!("?{PAGE}={CORRECTIONS}")) data-nav="" data-corrections-link="">
                    {text(crate::ui::markup::key::SITE_CORRECTIONS)}
                </a>
            </p>
            <label class="search">
                <span>{text(key::SITE_SEARCH)}</span>
                <input
                    type="search"
                    data-search=""
                    placeholder=text(key::SITE_SEARCH_PLACEHOLDER)
                    prop:value=move || query.get()
                    on:input=move |ev| query.set(event_target_value(&ev))
                />
            </label>
            <Show when=move || !any_match()>
                <p class="empty">{text(key::SITE_NO_MATCH)}</p>
            </Show>
            {chapters
                .into_iter()
                .map(|(chapter, calcs)| {
                    let ids: Vec<&'static str> = calcs.iter().map(|c| c.id).collect();
                    let ids_for_hide = ids.clone();
                    view! {
                        <div
                            class="chapter"
                            hidden=move || {
                                let q = query.get();
                                !ids_for_hide.iter().any(|id| matches(id, &q))
                            }
                        >
                            <h2>
                                <span class="chapter-no">{text_with(crate::present::key::SITE_CHAPTER, vec![usize::from(chapter).into()])}</span>
                                {derived(&format!("chapter.{chapter}"))}
                            </h2>
                            <ul class="cards">
                                {calcs
                                    .into_iter()
                                    .map(|calc| {
                                        let id = calc.id;
                                        let href = format!("?c={id}");
                                        view! {
                                            <li hidden=move || !matches(id, &query.get())>
                                                <a
                                                    class="card"
                                                    href=href.clone()
                                                    data-calc=id
                                                    on:click=move |ev| {
                                                        if let Some(Navigator(go)) = navigator {
                                                            ev.prevent_default();
                                                            go.run(format!("?c={id}"));
                                                        }
                                                    }
                                                >
                                                    <span class="card-title">{derived(&format!("{id}.title"))}</span>
                                                    <span class="card-section">{text_with(crate::present::key::SITE_SECTION, vec![calc.section.into()])}</span>
                                                    <span class="card-summary">{derived(&format!("{id}.summary"))}</span>
                                                </a>
                                            </li>
                                        }
                                    })
                                    .collect_view()}
                            </ul>
                        </div>
                    }
                })
                .collect_view()}
        </section>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        SITE_INDEX_CORRECTIONS = "site.index_corrections",
        SITE_INDEX_TITLE = "site.index_title",
        SITE_NO_MATCH = "site.no_match",
        SITE_SEARCH = "site.search",
        SITE_SEARCH_PLACEHOLDER = "site.search_placeholder",
        SITE_SUBTITLE = "site.subtitle",
    }
}
