//! The interface language: chosen from `lang=` or the browser's preferred
//! languages, kept in the URL, and switched by the EN | CS links in the
//! site header.

use leptos::prelude::*;

use impacts_core::query::{parse_query, replace, LANGUAGE};

use crate::i18n::{language, set_language, Lang};
use crate::present::{derived, text};
use crate::ui::state::current_search;

/// The language a query string asks for, if it names a known one.
pub fn language_in_query(search: &str) -> Option<Lang> {
    parse_query(search)
        .into_iter()
        .filter(|(k, _)| k == LANGUAGE)
        .find_map(|(_, v)| Lang::from_code(&v))
}

/// `query` with `lang=` set to `lang` (replacing any it had).
pub fn with_language(query: &str, lang: Lang) -> String {
    replace(
        query,
        |k| k == LANGUAGE,
        &[format!("{LANGUAGE}={}", lang.code())],
    )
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
    let href = move |lang: Lang| with_language(&current_search(), lang);
    view! {
        <nav class="language-switch" aria-label=text(key::SITE_LANGUAGE)>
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
                            title=derived(&format!("site.language.{}", lang.code()))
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

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        SITE_LANGUAGE = "site.language",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
