//! Small pieces of markup that many parts of the page write alike.

use leptos::prelude::*;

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
