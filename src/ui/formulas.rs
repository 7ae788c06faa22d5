//! The formula panel: each entry of the calculator's formulas with the
//! book's equation number and, with *Show the working* on (`work=1`), the
//! same formulas with the current values put in, under each entry. Every
//! line of the working that gives a result is `[data-working="<result id>"]`
//! and ends with that result's value and unit as the results show it.

use leptos::prelude::*;
use wasm_bindgen::prelude::wasm_bindgen;

use impacts_core::corrections::for_mark;
use impacts_core::form::{collect_values_with, Outcome};
use impacts_core::formula::eval::Context;
use impacts_core::model::Calculator;
use impacts_core::query::{View, WORK};

use crate::i18n::decimal_mark;
use crate::present::formula::{entries, mathml, working, Units};
use crate::present::text;
use crate::ui::markup::correction_refs;
use crate::ui::scrollable::keyboard_scrollable;
use crate::ui::state::{current_search, replace_page_params, Fields};

#[wasm_bindgen(module = "/src/ui/markup_patch.js")]
extern "C" {
    /// Puts markup into the element, replacing only the texts that differ
    /// where the elements stay the same (the working's numbers).
    #[wasm_bindgen(js_name = setMarkup)]
    fn set_markup(element: &web_sys::Element, html: &str);
}

/// The inside of each entry's working, one string of HTML per entry (empty
/// where it shows none).
fn workings(
    calc: &'static Calculator,
    entries: &[impacts_core::formula::Entry],
    outcome: &Outcome,
    fields: Fields,
) -> Vec<String> {
    let Some(computed) = outcome.computed() else {
        return Vec::new();
    };
    let states = fields.states();
    let Ok(values) = collect_values_with(calc, &states, decimal_mark()) else {
        return Vec::new();
    };
    let inputs: Vec<&'static str> = states.iter().map(|s| s.unit).collect();
    let outputs: Vec<&'static str> = fields
        .output_units
        .with_value(|u| u.iter().map(|s| s.get()).collect());
    let units = Units {
        inputs: &inputs,
        outputs: &outputs,
    };
    let mut cx = Context::new(calc, &values, computed);
    entries
        .iter()
        .map(|entry| working(&mut cx, entry, &units).html())
        .collect()
}

#[component]
pub fn FormulaPanel(
    calc: &'static Calculator,
    outcome: Memo<Outcome>,
    fields: Fields,
    links: bool,
) -> impl IntoView {
    let entries = StoredValue::new(entries(calc));
    let work = RwSignal::new(View::from_query(&current_search()).0.working);
    // Nothing is worked out while the working is hidden.
    let all = Memo::new(move |_| {
        if !work.get() {
            return Vec::new();
        }
        entries.with_value(|e| outcome.with(|o| workings(calc, e, o, fields)))
    });
    let toggle = move |ev| {
        let on = event_target_checked(&ev);
        work.set(on);
        let param = if on {
            vec![format!("{WORK}=1")]
        } else {
            Vec::new()
        };
        replace_page_params(|k| k == WORK, &param);
    };
    let shown = entries.with_value(Vec::len);
    let equations = (0..shown)
        .map(|n| {
            let (symbolic, number) = entries.with_value(|e| (mathml(calc, &e[n]), e[n].number));
            let lines = Memo::new(move |_| all.with(|w| w.get(n).cloned().unwrap_or_default()));
            let node = NodeRef::<leptos::html::Div>::new();
            // Rewritten in place: on an input only the working's numbers change, and
            // laying out a new MathML tree each time would cost more than the working.
            Effect::new(move |_| {
                let html = lines.get();
                if let Some(div) = node.get() {
                    set_markup(&div, &html);
                }
            });
            view! {
                <Equation calc=calc math=symbolic number=number links=links/>
                <div class="working" node_ref=node></div>
            }
        })
        .collect_view();
    (shown > 0).then(|| {
        view! {
            <section class="formulas">
                <h2>{text(key::PAGE_FORMULAS)}</h2>
                <label class="work-switch">
                    <input type="checkbox" data-work="" prop:checked=move || work.get() on:change=toggle/>
                    {text(key::PAGE_SHOW_WORKING)}
                </label>
                {equations}
                <p class="hint">{text(key::PAGE_FORMULAS_KEY)}</p>
            </section>
        }
    })
}

/// One formula (`math`, MathML inside `<math>`) with the book's number, and
/// beside a starred (corrected) number the links to its corrections. A
/// formula wider than its column scrolls, and can then be reached by
/// keyboard.
#[component]
fn Equation(
    calc: &'static Calculator,
    math: String,
    number: &'static str,
    links: bool,
) -> impl IntoView {
    let node = NodeRef::<leptos::html::Div>::new();
    let shown = equation_number(number);
    let name = format!("{} {shown}", text(key::PAGE_FORMULA));
    keyboard_scrollable(node, Some(name.trim().to_string()));
    let corrections: Vec<_> = for_mark(calc.id, number).collect();
    view! {
        <div class="equation">
            <div class="math" node_ref=node inner_html=format!("<math display=\"block\">{math}</math>")></div>
            <span class="eq-number">{shown}</span>
            {(!corrections.is_empty()).then(|| view! { <span class="cite-refs" inner_html=correction_refs(&corrections, links)></span> })}
        </div>
    }
}

fn equation_number(number: &str) -> String {
    if number.is_empty() {
        String::new()
    } else {
        format!("({number})")
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PAGE_FORMULA = "page.formula",
        PAGE_FORMULAS = "page.formulas",
        PAGE_FORMULAS_KEY = "page.formulas_key",
        PAGE_SHOW_WORKING = "page.show_working",
    }
}
