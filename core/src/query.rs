//! The page's URL: query strings read and written, the registry of the
//! page's own parameters (everything beside `c` and the inputs), and what a
//! query asks for (the route, and how the page is shown). Pure functions;
//! the web crate only reads and writes the address bar.

use crate::calculators;
use crate::form::{from_query_value, is_default, to_query_value_with, FieldState};
use crate::message::{message, Message};
use crate::model::Calculator;
use crate::units::DecimalMark;

/// How a page parameter outlives a change of the page's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// Kept while editing a calculator: how the page is shown (`embed`, `show`).
    View,
    /// Kept while the page stays on the same calculator (the sweep, the pins).
    Calculator,
    /// Kept everywhere, the index included (the language).
    Site,
}

/// A parameter of the page, not of a calculator's inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PageParam {
    pub name: &'static str,
    pub scope: Scope,
}

const fn param(name: &'static str, scope: Scope) -> PageParam {
    PageParam { name, scope }
}

/// The calculator a query opens.
pub const CALCULATOR: &str = "c";
/// The interface language (`en`, `cs`).
pub const LANGUAGE: &str = "lang";
/// `embed=1`: the calculator alone, for an iframe.
pub const EMBED: &str = "embed";
/// `show=inputs,results,…`: the parts an embed shows.
pub const SHOW: &str = "show";
/// The sweep: the swept input, its range and spacing, the results plotted.
pub const SWEEP: &str = "sweep";
pub const SWEEP_FROM: &str = "sweep_from";
pub const SWEEP_TO: &str = "sweep_to";
pub const SWEEP_SCALE: &str = "sweep_scale";
pub const SWEEP_OUT: &str = "sweep_out";
/// A pinned state (the encoded query of its inputs), once per pin.
pub const PIN: &str = "pin";
/// Design by target: the result, its target, the requirement (`eq`, `le`,
/// `ge`), the input varied, its range and spacing.
pub const GOAL: &str = "goal";
pub const GOAL_TARGET: &str = "goal_target";
pub const GOAL_OP: &str = "goal_op";
pub const GOAL_VARY: &str = "goal_vary";
pub const GOAL_FROM: &str = "goal_from";
pub const GOAL_TO: &str = "goal_to";
pub const GOAL_SCALE: &str = "goal_scale";
/// `work=1`: the formulas show their working. A preference of the reader, so
/// kept everywhere like the language (and in the full-page link of an embed).
pub const WORK: &str = "work";

/// Every parameter of the page, in the order a link writes them.
pub const PAGE_PARAMS: &[PageParam] = &[
    param(EMBED, Scope::View),
    param(SHOW, Scope::View),
    param(SWEEP, Scope::Calculator),
    param(SWEEP_FROM, Scope::Calculator),
    param(SWEEP_TO, Scope::Calculator),
    param(SWEEP_SCALE, Scope::Calculator),
    param(SWEEP_OUT, Scope::Calculator),
    param(PIN, Scope::Calculator),
    param(GOAL, Scope::Calculator),
    param(GOAL_TARGET, Scope::Calculator),
    param(GOAL_OP, Scope::Calculator),
    param(GOAL_VARY, Scope::Calculator),
    param(GOAL_FROM, Scope::Calculator),
    param(GOAL_TO, Scope::Calculator),
    param(GOAL_SCALE, Scope::Calculator),
    param(WORK, Scope::Site),
    param(LANGUAGE, Scope::Site),
];

/// The scope of page parameter `key`, `None` for `c` and the inputs.
pub fn scope_of(key: &str) -> Option<Scope> {
    PAGE_PARAMS.iter().find(|p| p.name == key).map(|p| p.scope)
}

/// Splits a query string (`?a=1&b=2`) into decoded key/value pairs.
pub fn parse_query(search: &str) -> Vec<(String, String)> {
    search
        .trim_start_matches('?')
        .split('&')
        .filter(|p| !p.is_empty())
        .map(|pair| {
            let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
            (percent_decode(k), percent_decode(v))
        })
        .collect()
}

fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < bytes.len() => {
                let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok();
                match hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                    Some(b) => {
                        out.push(b);
                        i += 2;
                    }
                    None => out.push(b'%'),
                }
            }
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Encodes a query component, leaving `/`, `:` and `,` readable.
pub fn percent_encode(text: &str) -> String {
    const HEX: &[u8; 16] = b"0123456789ABCDEF";
    let mut out = String::with_capacity(text.len());
    for b in text.bytes() {
        match b {
            b'A'..=b'Z'
            | b'a'..=b'z'
            | b'0'..=b'9'
            | b'-'
            | b'.'
            | b'_'
            | b'~'
            | b'/'
            | b':'
            | b',' => out.push(b as char),
            _ => {
                out.push('%');
                out.push(HEX[usize::from(b >> 4)] as char);
                out.push(HEX[usize::from(b & 15)] as char);
            }
        }
    }
    out
}

/// `key=value`, both encoded.
pub fn pair(key: &str, value: &str) -> String {
    format!("{}={}", percent_encode(key), percent_encode(value))
}

/// A query string of `pairs` (`?a=1&b=2`), or empty for none.
pub fn query_of(pairs: &[String]) -> String {
    if pairs.is_empty() {
        String::new()
    } else {
        format!("?{}", pairs.join("&"))
    }
}

/// The value of `key` in `search`, if it is there.
pub fn value_of(search: &str, key: &str) -> Option<String> {
    parse_query(search)
        .into_iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v)
}

/// `query`, the state an edit or a navigation leads to (`?c=…`, or empty
/// for the index), with the page parameters of `current` that outlive it
/// appended: those of the view while it shows a calculator, those of the
/// calculator while it stays the same one, and the language always.
pub fn keep_page_params(query: &str, current: &str) -> String {
    let current_pairs = parse_query(current);
    let same_calculator =
        !query.is_empty() && value_of(query, CALCULATOR) == value_of(current, CALCULATOR);
    let kept = |scope: Scope| {
        current_pairs
            .iter()
            .filter(move |(k, _)| scope_of(k) == Some(scope))
            .map(|(k, v)| pair(k, v))
    };
    let mut out = query.to_string();
    if !query.is_empty() {
        let calculator = kept(Scope::Calculator).filter(|_| same_calculator);
        for kept_pair in kept(Scope::View).chain(calculator) {
            out.push('&');
            out.push_str(&kept_pair);
        }
    }
    let site: Vec<String> = kept(Scope::Site).collect();
    if site.is_empty() {
        out
    } else {
        replace(&out, |k| scope_of(k) == Some(Scope::Site), &site)
    }
}

/// `query` with every parameter of `scope` left out (the link of the full
/// page of an embedded state, without its view).
pub fn without(query: &str, scope: Scope) -> String {
    let rest: Vec<String> = parse_query(query)
        .iter()
        .filter(|(k, _)| scope_of(k) != Some(scope))
        .map(|(k, v)| pair(k, v))
        .collect();
    query_of(&rest)
}

/// `query` with the parameters for which `is_replaced` holds taken out and
/// `params` (encoded `key=value` pairs) appended.
pub fn replace(query: &str, is_replaced: impl Fn(&str) -> bool, params: &[String]) -> String {
    let mut parts: Vec<String> = parse_query(query)
        .iter()
        .filter(|(k, _)| !is_replaced(k))
        .map(|(k, v)| pair(k, v))
        .collect();
    parts.extend_from_slice(params);
    query_of(&parts)
}

/// Builds the query for a calculator state: `c=<id>` and every non-default field.
pub fn build_query(calc: &Calculator, states: &[FieldState]) -> String {
    build_query_with(calc, states, DecimalMark::Point)
}

/// [`build_query`] of text typed with the decimal mark `mark` (the link
/// itself is locale-independent).
pub fn build_query_with(calc: &Calculator, states: &[FieldState], mark: DecimalMark) -> String {
    let mut parts = vec![format!("{CALCULATOR}={}", percent_encode(calc.id))];
    for (input, state) in calc.inputs.iter().zip(states) {
        if !is_default(input, state) {
            parts.push(format!(
                "{}={}",
                percent_encode(input.id),
                percent_encode(&to_query_value_with(input, state, mark))
            ));
        }
    }
    format!("?{}", parts.join("&"))
}

/// What a query opens.
#[derive(Clone)]
pub enum Route {
    Index,
    Calculator {
        calc: &'static Calculator,
        states: Vec<FieldState>,
    },
}

/// Reads the route from a query string; the notices say what the page did
/// not understand (and replaced by a default).
pub fn route(search: &str) -> (Route, Vec<Message>) {
    let pairs = parse_query(search);
    let mut notices = Vec::new();
    let Some((_, id)) = pairs.iter().find(|(k, _)| k == CALCULATOR) else {
        return (Route::Index, notices);
    };
    let Some(calc) = calculators::find(id) else {
        notices.push(message!(key::NOTICE_UNKNOWN_CALCULATOR, id.clone()));
        return (Route::Index, notices);
    };
    let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
    for (key, value) in pairs
        .iter()
        .filter(|(k, _)| k != CALCULATOR && scope_of(k).is_none())
    {
        match calc.inputs.iter().position(|i| i.id == key) {
            Some(n) => match from_query_value(&calc.inputs[n], value) {
                Ok(state) => states[n] = state,
                Err(notice) => notices.push(notice),
            },
            None => notices.push(message!(key::NOTICE_UNKNOWN_KEY, key.clone())),
        }
    }
    (Route::Calculator { calc, states }, notices)
}

/// The parts of a calculator that `show=` can pick, in page order.
pub const PARTS: [&str; 4] = ["inputs", "results", "plots", "formulas"];

/// How the URL asks the page to be shown.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct View {
    /// `embed=1`: the calculator alone.
    pub embedded: bool,
    /// The parts to show (`PARTS` order); all of them unless `show=` names some.
    pub parts: Vec<&'static str>,
    /// `work=1`: the formulas show their working.
    pub working: bool,
}

impl View {
    /// Reads `embed` and `show` from a query string; the notices name the
    /// parts of `show=` that do not exist.
    pub fn from_query(search: &str) -> (View, Vec<Message>) {
        let pairs = parse_query(search);
        let on = |key: &str| {
            pairs
                .iter()
                .any(|(k, v)| k == key && matches!(v.as_str(), "1" | "true" | "yes" | ""))
        };
        let embedded = on(EMBED);
        let mut notices = Vec::new();
        let mut parts = Vec::new();
        for (_, list) in pairs.iter().filter(|(k, _)| k == SHOW) {
            for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
                match PARTS.iter().find(|p| **p == name) {
                    Some(p) => parts.push(*p),
                    None => notices.push(message!(
                        key::NOTICE_UNKNOWN_PART,
                        name.to_string(),
                        PARTS.join(", ")
                    )),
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
        (
            View {
                embedded,
                parts,
                working: on(WORK),
            },
            notices,
        )
    }

    /// The `data-show` attribute: the shown parts, space-separated (for `[data-show~=…]`).
    pub fn show_attr(&self) -> String {
        self.parts.join(" ")
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        NOTICE_UNKNOWN_CALCULATOR = "notice.unknown_calculator",
        NOTICE_UNKNOWN_KEY = "notice.unknown_key",
        NOTICE_UNKNOWN_PART = "notice.unknown_part",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn editing_keeps_the_view_the_calculator_s_and_the_site_s_parameters() {
        assert_eq!(
            keep_page_params(
                "?c=hammer&m1=2",
                "?c=hammer&embed=1&show=inputs,results&m1=1"
            ),
            "?c=hammer&m1=2&embed=1&show=inputs,results"
        );
        assert_eq!(keep_page_params("?c=hammer", "?c=hammer"), "?c=hammer");
        assert_eq!(keep_page_params("", "?embed=1"), "");
        assert_eq!(
            keep_page_params("?c=stopping&m=2", "?c=x&lang=cs"),
            "?c=stopping&m=2&lang=cs"
        );
        assert_eq!(keep_page_params("", "?lang=en"), "?lang=en");
        assert_eq!(
            keep_page_params("?c=stopping&m=3", "?c=stopping&sweep=m&pin=m%3D2&lang=cs"),
            "?c=stopping&m=3&sweep=m&pin=m%3D2&lang=cs"
        );
        assert_eq!(
            keep_page_params(
                "?c=spring-impact&k=600000",
                "?c=spring-impact&goal=a_max&goal_target=10g&goal_vary=k&goal_op=le&goal_from=50N/mm&goal_to=5000N/mm&goal_scale=log"
            ),
            "?c=spring-impact&k=600000&goal=a_max&goal_target=10g&goal_vary=k&goal_op=le&goal_from=50N/mm&goal_to=5000N/mm&goal_scale=log"
        );
        // Another calculator leaves the sweep, the pins and the goal behind.
        assert_eq!(
            keep_page_params("?c=hammer", "?c=stopping&sweep=m&goal=x_b&embed=1"),
            "?c=hammer&embed=1"
        );
    }

    #[test]
    fn the_working_is_kept_everywhere_and_in_the_full_page_link() {
        assert!(View::from_query("?c=hammer&work=1").0.working);
        assert!(!View::from_query("?c=hammer&work=0").0.working);
        assert_eq!(
            keep_page_params("?c=stopping&m=2", "?c=hammer&work=1&embed=1"),
            "?c=stopping&m=2&embed=1&work=1"
        );
        assert_eq!(keep_page_params("", "?work=1"), "?work=1");
        assert_eq!(
            without("?c=hammer&embed=1&show=formulas&work=1", Scope::View),
            "?c=hammer&work=1"
        );
    }

    #[test]
    fn the_full_page_link_drops_the_view_parameters() {
        assert_eq!(
            without("?c=hammer&embed=1&m1=2&show=plots", Scope::View),
            "?c=hammer&m1=2"
        );
    }

    #[test]
    fn show_picks_parts_in_page_order() {
        let (view, notices) = View::from_query("?c=hammer&embed=1&show=plots,inputs");
        assert!(view.embedded);
        assert_eq!(view.parts, vec!["inputs", "plots"]);
        assert!(notices.is_empty());
    }

    #[test]
    fn show_defaults_to_everything_and_names_unknown_parts() {
        let (view, notices) = View::from_query("?c=hammer&show=graphs");
        assert!(!view.embedded);
        assert_eq!(view.parts, PARTS.to_vec());
        assert_eq!(notices.len(), 1);
        assert_eq!(notices[0].key, "notice.unknown_part");
    }

    #[test]
    fn encoding_round_trips() {
        let text = "y = C*F*L^3/(E*J) & 10 km/h, ü";
        let query = format!("?f={}", percent_encode(text));
        assert_eq!(parse_query(&query), vec![("f".into(), text.into())]);
        assert_eq!(percent_encode("a b"), "a%20b");
    }
}
