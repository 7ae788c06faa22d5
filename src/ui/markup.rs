//! Small pieces of markup that many parts of the page write alike: symbols
//! with subscripts, and the citations of the book's corrections (`{A4}` in
//! the language tables), which become links to their entries on the page
//! `?page=corrections`.

use leptos::prelude::*;

use impacts_core::corrections::{citations, Correction};
use impacts_core::query::{keep_page_params, CORRECTIONS, PAGE};

/// A symbol with its subscript: `F_max` → F<sub>max</sub>, `a_max/g` →
/// a<sub>max</sub>/g.
pub fn symbol(text: &'static str) -> AnyView {
    match text.split_once('_') {
        None => text.into_any(),
        Some((base, rest)) => {
            let end = rest
                .find(|c: char| !(c.is_alphanumeric() || c == ','))
                .unwrap_or(rest.len());
            let (sub, tail) = rest.split_at(end);
            view! { {base}<sub>{sub}</sub>{tail} }.into_any()
        }
    }
}

/// `query` (a page of the site) with the parameters of the address bar
/// that outlive it (the language): the `href` of an in-page link.
pub fn site_link(query: &str) -> String {
    let search = window().location().search().unwrap_or_default();
    keep_page_params(query, &search)
}

/// The link of the entry of `correction` on the corrections page.
pub fn correction_href(correction: &Correction) -> String {
    format!(
        "{}#{}",
        site_link(&format!("?{PAGE}={CORRECTIONS}")),
        correction.id
    )
}

/// `text` as HTML text.
pub fn escaped(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Markup (a calculator's `about`, or a note as [`escaped`] text) with its
/// citations `{A4}` as links to their entries, or, where `links` is false
/// (an embedded page, which links only to its full calculator), as the bare
/// ids. Written as markup rather than as a view of elements, which costs
/// far less code in the module.
pub fn cited_html(html: &str, links: bool) -> String {
    let mut out = String::with_capacity(html.len());
    let mut at = 0;
    for (start, len, correction) in citations(html) {
        out.push_str(&html[at..start]);
        if links {
            out.push_str(&format!(
                "<a class=\"cite\" href=\"{}\" data-correction=\"{}\">{}</a>",
                escaped(&correction_href(correction)),
                correction.id,
                correction.id
            ));
        } else {
            out.push_str(correction.id);
        }
        at = start + len;
    }
    out.push_str(&html[at..]);
    out
}

/// `text` without its citations (a button's label, which cannot hold a
/// link), and the corrections it cites.
pub fn without_citations(text: &str) -> (String, Vec<&'static Correction>) {
    let mut out = String::with_capacity(text.len());
    let mut cited = Vec::new();
    let mut at = 0;
    for (start, len, correction) in citations(text) {
        out.push_str(&text[at..start]);
        cited.push(correction);
        at = start + len;
    }
    out.push_str(&text[at..]);
    (out.trim().to_string(), cited)
}

/// Links to the entries of `corrections`, each with the text
/// "correction A4" (beside a button or a formula's number), as markup.
pub fn correction_refs(corrections: &[&'static Correction], links: bool) -> String {
    corrections
        .iter()
        .map(|correction| {
            let label = escaped(&crate::present::text_with(
                key::PAGE_CORRECTION_REF,
                vec![correction.id.into()],
            ));
            if links {
                format!(
                    "<a class=\"cite-ref\" href=\"{}\" data-correction=\"{}\">{label}</a>",
                    escaped(&correction_href(correction)),
                    correction.id
                )
            } else {
                format!("<span class=\"cite-ref\">{label}</span>")
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PAGE_CORRECTION_REF = "page.correction_ref",
        SITE_CORRECTIONS = "site.corrections",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_label_loses_its_citations() {
        let (label, cited) = without_citations("Gas damper, R = 1.5 1/m {A2}");
        assert_eq!(label, "Gas damper, R = 1.5 1/m");
        assert_eq!(cited.iter().map(|c| c.id).collect::<Vec<_>>(), ["A2"]);
    }

    #[test]
    fn markup_keeps_the_ids_where_links_are_not_wanted() {
        assert_eq!(
            cited_html("<p>see {B11} and {0}</p>", false),
            "<p>see B11 and {0}</p>"
        );
    }
}
