//! The interface language: chosen from `lang=` or the browser's preferred
//! languages, kept in the URL, and switched by the EN | CS links in the
//! site header.

use leptos::prelude::*;

use crate::form::{list_items, parse_query, percent_encode, FieldState};
use crate::i18n::{decimal_mark, language, number, set_language, t, Lang};
use crate::model::{Input, InputKind};
use crate::units::DecimalMark;

/// The query parameter that names the language.
pub const LANGUAGE_PARAM: &str = "lang";

pub fn is_language_param(key: &str) -> bool {
    key == LANGUAGE_PARAM
}

/// The language a query string asks for, if it names a known one.
pub fn language_in_query(search: &str) -> Option<Lang> {
    parse_query(search)
        .into_iter()
        .filter(|(k, _)| is_language_param(k))
        .find_map(|(_, v)| Lang::from_code(&v))
}

/// `query` (a page state, `?c=…` or empty for the index) with the `lang=`
/// of `current` kept, so navigating and editing stay in the chosen language.
pub fn keep_language_param(query: &str, current: &str) -> String {
    let Some(lang) = language_in_query(current) else {
        return query.to_string();
    };
    with_language(query, lang)
}

/// `query` with `lang=` set to `lang` (replacing any it had).
pub fn with_language(query: &str, lang: Lang) -> String {
    let mut parts: Vec<String> = parse_query(query)
        .into_iter()
        .filter(|(k, _)| !is_language_param(k))
        .map(|(k, v)| format!("{}={}", percent_encode(&k), percent_encode(&v)))
        .collect();
    parts.push(format!("{LANGUAGE_PARAM}={}", lang.code()));
    format!("?{}", parts.join("&"))
}

/// A field state read from a link, a preset or a default (decimal points,
/// comma-separated lists) as it is typed in the current language: with a
/// decimal comma, `0.5` becomes `0,5` and `1.5,2` becomes `1,5; 2`.
pub fn typed_in_language(input: &Input, state: FieldState) -> FieldState {
    if decimal_mark() == DecimalMark::Point {
        return state;
    }
    let text = match input.kind {
        InputKind::Number { .. } => number(&state.text),
        InputKind::List { .. } => list_items(&state.text, DecimalMark::Point)
            .map(number)
            .collect::<Vec<_>>()
            .join("; "),
        _ => return state,
    };
    FieldState { text, ..state }
}

/// The browser's preferred languages, most preferred first.
fn browser_languages() -> Vec<String> {
    let navigator = window().navigator();
    let mut tags: Vec<String> = navigator
        .languages()
        .iter()
        .filter_map(|v| v.as_string())
        .collect();
    if tags.is_empty() {
        tags.extend(navigator.language());
    }
    tags
}

/// Chooses the language of this page load (the URL's `lang=`, else the
/// browser's preference) and puts it on `<html lang>`.
pub fn init_language() {
    let search = window().location().search().unwrap_or_default();
    let lang =
        language_in_query(&search).unwrap_or_else(|| Lang::from_preferences(&browser_languages()));
    set_language(lang);
    if let Some(root) = document().document_element() {
        let _ = root.set_attribute("lang", lang.code());
    }
}

/// The EN | CS switch: each link opens the current page in its language.
/// Following it loads the page anew, so every text is rebuilt in the new
/// language from the state the URL holds.
#[component]
pub fn LanguageSwitch() -> impl IntoView {
    let current = language();
    let href = move |lang: Lang| with_language(&crate::ui::current_search(), lang);
    view! {
        <nav class="language-switch" aria-label=t("site.language")>
            {Lang::ALL
                .into_iter()
                .enumerate()
                .map(|(n, lang)| {
                    let is_current = lang == current;
                    view! {
                        {(n > 0).then_some(view! { <span class="sep" aria-hidden="true">"|"</span> })}
                        <a
                            href=href(lang)
                            hreflang=lang.code()
                            lang=lang.code()
                            data-lang=lang.code()
                            aria-current=is_current.then_some("true")
                            title=t(&format!("site.language.{}", lang.code()))
                            on:click=move |ev| {
                                ev.prevent_default();
                                if !is_current {
                                    let _ = window().location().set_search(&href(lang));
                                }
                            }
                        >
                            {lang.code().to_ascii_uppercase()}
                        </a>
                    }
                })
                .collect_view()}
        </nav>
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_language_of_the_current_url() {
        assert_eq!(
            keep_language_param("?c=stopping&m=2", "?c=x&lang=cs"),
            "?c=stopping&m=2&lang=cs"
        );
        assert_eq!(keep_language_param("", "?lang=en"), "?lang=en");
        assert_eq!(
            keep_language_param("?c=stopping", "?c=stopping"),
            "?c=stopping"
        );
        assert_eq!(keep_language_param("", ""), "");
    }

    #[test]
    fn switching_replaces_the_language() {
        assert_eq!(
            with_language("?c=stopping&lang=en&m=2", Lang::Cs),
            "?c=stopping&m=2&lang=cs"
        );
        assert_eq!(language_in_query("?lang=CS"), Some(Lang::Cs));
        assert_eq!(language_in_query("?lang=de"), None);
    }
}
