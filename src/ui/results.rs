//! The results table: value, unit picker and machine-readable attributes
//! (`data-out`, `data-si`, `data-value`) for every result. On a narrow
//! screen the table stays at the bottom of the window while the inputs
//! above it are edited (style/main.css), with a button to the plots.

use leptos::prelude::*;

use impacts_core::decimal::shortest_scientific;
use impacts_core::form::{is_active, Outcome};
use impacts_core::message::MessageArg;
use impacts_core::model::{Calculator, OutValue, Output, OutputKind};

use crate::i18n::{in_language, Lang};
use crate::present::{arg, output_name, output_value, sentence, text, unit_label};
use crate::ui::markup::symbol;
use crate::ui::scrollable::keyboard_scrollable;
use crate::ui::state::Fields;

/// The machine-readable form of a table (`data-value`): cells as the
/// English page writes them, `,` between cells and `;` between rows.
fn table_value(rows: &[Vec<MessageArg>]) -> String {
    in_language(Lang::En, || {
        rows.iter()
            .map(|r| r.iter().map(arg).collect::<Vec<_>>().join(","))
            .collect::<Vec<_>>()
            .join(";")
    })
}

#[component]
fn ResultRow(
    calc: &'static Calculator,
    output: &'static Output,
    outcome: Memo<Outcome>,
    shown: Memo<bool>,
    unit: RwSignal<&'static str>,
) -> impl IntoView {
    let id = output.id;
    // Memos all the way down: a row whose value did not change is not touched,
    // and a changed value rewrites only its text node and attributes.
    let value =
        Memo::new(move |_| outcome.with(|o| o.computed().and_then(|c| c.value(id).cloned())));
    let (quantity, default_unit) = match output.kind {
        OutputKind::Number { quantity, unit } | OutputKind::List { quantity, unit } => {
            (Some(quantity), unit)
        }
        OutputKind::Text | OutputKind::Count => (None, ""),
    };
    let value_text = Memo::new(move |_| {
        let u = unit.get();
        value.with(|v| match v {
            // A table is drawn as a table inside the cell.
            Some(OutValue::Table(_)) => String::new(),
            Some(v) => output_value(calc, output, v, u),
            None => text(crate::present::key::PAGE_NO_RESULT),
        })
    });
    // A table result is drawn as a small table inside its cell.
    let table = move || match value.get() {
        Some(OutValue::Table(rows)) => Some(view! {
            <table class="out-table">
                {rows
                    .into_iter()
                    .enumerate()
                    .map(|(r, cells)| {
                        view! {
                            <tr>
                                {cells
                                    .into_iter()
                                    .enumerate()
                                    .map(|(c, cell)| {
                                        let cell = arg(&cell);
                                        // The empty corner is named, for screen readers, by the result.
                                        if r == 0 && c == 0 && cell.is_empty() {
                                            view! { <th scope="col"><span class="sr-only">{output_name(calc, output)}</span></th> }.into_any()
                                        } else if r == 0 || c == 0 {
                                            view! { <th scope=if r == 0 { "col" } else { "row" }>{cell}</th> }.into_any()
                                        } else {
                                            view! { <td>{cell}</td> }.into_any()
                                        }
                                    })
                                    .collect_view()}
                            </tr>
                        }
                    })
                    .collect_view()}
            </table>
        }),
        _ => None,
    };
    let data_si = Memo::new(move |_| {
        value.with(|v| match v {
            Some(OutValue::Number(v)) => Some(shortest_scientific(*v)),
            Some(OutValue::List(vs)) => Some(
                vs.iter()
                    .map(|v| shortest_scientific(*v))
                    .collect::<Vec<_>>()
                    .join(","),
            ),
            _ => None,
        })
    });
    let data_value = Memo::new(move |_| {
        value.with(|v| match v {
            Some(OutValue::Word(w)) => Some(w.to_string()),
            Some(OutValue::Bool(b)) => Some(b.to_string()),
            Some(OutValue::Text(text)) => Some(text.clone()),
            Some(OutValue::Table(rows)) => Some(table_value(rows)),
            _ => None,
        })
    });
    let units = quantity.map(|q| q.units()).unwrap_or(&[]);
    // The symbol heads its row; a result without one is headed by its name.
    let head = if output.symbol.is_empty() {
        view! {
            <td class="symbol"></td>
            <th scope="row" class="name">{output_name(calc, output)}</th>
        }
        .into_any()
    } else {
        view! {
            <th scope="row" class="symbol">{symbol(output.symbol)}</th>
            <td class="name">{output_name(calc, output)}</td>
        }
        .into_any()
    };
    view! {
        <tr hidden=move || !shown.get()>
            {head}
            <td class="value">
                <output data-out=id data-si=move || data_si.get() data-value=move || data_value.get()>{move || value_text.get()}{table}</output>
            </td>
            <td class="unit">
                {if units.len() > 1 {
                    view! {
                        <select
                            class="unit"
                            data-unit-out=id
                            aria-label=output.symbol
                            on:change=move |ev| {
                                let symbol = event_target_value(&ev);
                                if let Some(u) = units.iter().find(|u| u.symbol == symbol) {
                                    unit.set(u.symbol);
                                }
                            }
                        >
                            {units
                                .iter()
                                .map(|u| {
                                    let symbol = u.symbol;
                                    view! { <option value=symbol selected=symbol == default_unit>{unit_label(u)}</option> }
                                })
                                .collect_view()}
                        </select>
                    }
                    .into_any()
                } else {
                    view! { <span>{units.first().map_or("", |u| u.symbol)}</span> }.into_any()
                }}
            </td>
        </tr>
    }
}

#[component]
pub fn Results(calc: &'static Calculator, outcome: Memo<Outcome>, fields: Fields) -> impl IntoView {
    // While inputs are invalid, keep showing the rows that applied last.
    let last_ids = StoredValue::new(Vec::<&'static str>::new());
    let present = Memo::new(move |_| {
        outcome.with(|o| match o.computed() {
            Some(c) => {
                let ids: Vec<&'static str> = c.values.iter().map(|(k, _)| *k).collect();
                last_ids.set_value(ids.clone());
                ids
            }
            None => last_ids.get_value(),
        })
    });
    // The message above the table, and whether the physics rejected the inputs;
    // a memo, so the paragraph is rebuilt only when the message changes.
    // A message about one input shown beside it is not repeated here.
    let beside_its_input = move |input: Option<&str>| {
        input
            .and_then(|id| calc.inputs.iter().find(|i| i.id == id))
            .is_some_and(|input| is_active(calc, input, &fields.states()))
    };
    let failure = Memo::new(move |_| {
        outcome.with(|o| match o {
            Outcome::Failed(e) if beside_its_input(e.input) => {
                Some((text(crate::present::key::PAGE_FIX_INPUTS), false))
            }
            Outcome::Failed(e) => Some((sentence(&e.message), e.input.is_none())),
            Outcome::Invalid(_) => Some((text(crate::present::key::PAGE_FIX_INPUTS), false)),
            Outcome::Computed(_) => None,
        })
    });
    let node = NodeRef::<leptos::html::Section>::new();
    keyboard_scrollable(node, None);
    let to_plots = move |_| {
        if let Ok(Some(plots)) = document().query_selector("[data-calculator] .plots") {
            plots.scroll_into_view();
        }
    };
    view! {
        <section class="results" aria-live="polite" aria-labelledby="results-title" node_ref=node>
            <div class="results-head">
                <h2 id="results-title">{text(crate::present::key::PAGE_RESULTS)}</h2>
                {(!calc.plots.is_empty()).then(|| view! {
                    <button type="button" class="secondary to-plots" data-to-plots="" on:click=to_plots>
                        {text(key::PAGE_TO_PLOTS)}
                    </button>
                })}
            </div>
            {move || {
                failure
                    .get()
                    .map(|(message, is_physics)| {
                        if is_physics {
                            view! { <p class="error" role="alert" data-err="">{message}</p> }.into_any()
                        } else {
                            view! { <p class="hint">{message}</p> }.into_any()
                        }
                    })
            }}
            <table>
                <tbody>
                    {calc
                        .outputs
                        .iter()
                        .map(|output| {
                            let shown = Memo::new(move |_| {
                                present.with(|ids| ids.is_empty() || ids.contains(&output.id))
                            });
                            let unit = fields
                                .output_unit(output.id)
                                .unwrap_or_else(|| RwSignal::new(output.default_unit()));
                            view! { <ResultRow calc=calc output=output outcome=outcome shown=shown unit=unit/> }
                        })
                        .collect_view()}
                </tbody>
            </table>
        </section>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PAGE_TO_PLOTS = "page.to_plots",
    }
}
