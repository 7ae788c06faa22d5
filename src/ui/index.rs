//! The list of all calculators, grouped by chapter, with a search box.

use leptos::prelude::*;

use crate::i18n::latin_lowercase;
use crate::present::{derived, text, text_with};
use crate::ui::markup::site_link;
use crate::ui::state::Navigator;
use impacts_core::calculators;
use impacts_core::model::Calculator;
use impacts_core::query::{CORRECTIONS, PAGE};

/// The lowercased text that the search looks in for a calculator: its id,
/// title, summary, chapter title, section and equation numbers (so "4.38"
/// finds the calculator that implements that equation).
fn search_text(calc: &'static Calculator) -> String {
    let id = calc.id;
    let equations: Vec<&str> = crate::present::formula::entries(calc)
        .iter()
        .map(|e| e.number)
        .collect();
    latin_lowercase(&format!(
        "{id} {} {} {} {} {}",
        derived(&format!("{id}.title")),
        derived(&format!("{id}.summary")),
        derived(&format!("chapter.{}", calc.chapter)),
        calc.section,
        equations.join(" ")
    ))
}

#[component]
pub fn Index() -> impl IntoView {
    let query = RwSignal::new(String::new());
    let navigator = use_context::<Navigator>();
    let chapters = calculators::chapters();
    // Made on the first search, not at every keystroke (it parses every formula source).
    let texts = StoredValue::new(Vec::<(&'static str, String)>::new());
    // The ids of the calculators in which every word of the query occurs; None: no query, all.
    let found = Memo::new(move |_| {
        let query = latin_lowercase(query.get().trim());
        if query.is_empty() {
            return None;
        }
        if texts.with_value(Vec::is_empty) {
            texts.set_value(
                calculators::ALL
                    .iter()
                    .map(|calc| (calc.id, search_text(calc)))
                    .collect(),
            );
        }
        Some(texts.with_value(|texts| {
            texts
                .iter()
                .filter(|(_, text)| query.split_whitespace().all(|word| text.contains(word)))
                .map(|(id, _)| *id)
                .collect::<Vec<_>>()
        }))
    });
    let shown = move |id: &str| found.with(|f| f.as_ref().is_none_or(|ids| ids.contains(&id)));
    let any_match = move || found.with(|f| f.as_ref().is_none_or(|ids| !ids.is_empty()));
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
                    view! {
                        <div
                            class="chapter"
                            hidden=move || !ids.iter().any(|id| shown(id))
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
                                            <li hidden=move || !shown(id)>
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
