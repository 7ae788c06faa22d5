//! One input field: raw text (never rewritten while typing), a unit picker,
//! the optional "massive (∞)" toggle, and its validation message.

use leptos::prelude::*;

use impacts_core::form::{list_items, validate_with, FieldState};
use impacts_core::message::Message;
use impacts_core::model::{Calculator, Input, InputKind, Value};
use impacts_core::units::{has_explicit_unit_with, parse_quantity_with, DecimalMark, Quantity};

use crate::i18n::decimal_mark;
use crate::present::{
    calc_text, field_number, input_name, option_name, sentence, text, text_with, unit_label,
};
use crate::ui::markup::symbol;
use crate::ui::rows::RowEditor;
use crate::ui::scrub;

/// Converts the field's value to `new_unit` when the unit picker changes,
/// so the quantity stays the same. Each item of a list is converted; text
/// typed with its own unit, or that is not a number, is left alone.
fn switch_unit(
    input: &Input,
    quantity: Quantity,
    state: &FieldState,
    new_unit: &'static str,
) -> FieldState {
    let old = quantity.unit_or_si(state.unit);
    let new = quantity.unit_or_si(new_unit);
    let mark = decimal_mark();
    let convert = |item: &str| match parse_quantity_with(item, quantity, old, mark) {
        Ok(si) if !has_explicit_unit_with(item, mark) => field_number(new.from_si(si)),
        _ => item.trim().to_string(),
    };
    let text = match input.kind {
        // The converted list keeps `;` if that is how it was typed (and
        // always with a decimal comma, where `,` is not a separator).
        InputKind::List { .. } => list_items(&state.text, mark)
            .map(convert)
            .collect::<Vec<_>>()
            .join(if mark == DecimalMark::Comma || state.text.contains(';') {
                "; "
            } else {
                ", "
            }),
        _ => convert(&state.text),
    };
    FieldState {
        text,
        unit: new.symbol,
        massive: state.massive,
    }
}

/// The text box and unit picker of a number or list field.
#[component]
fn QuantityControl(
    input: &'static Input,
    quantity: Quantity,
    dom_id: String,
    state: RwSignal<FieldState>,
    invalid: Signal<bool>,
    /// Offers the "massive (∞)" toggle.
    massive: bool,
) -> impl IntoView {
    let id = input.id;
    let units = quantity.units();
    let is_massive = move || state.with(|s| s.massive);
    view! {
        <span class="control">
            <input
                id=dom_id.clone()
                type="text"
                inputmode="decimal"
                autocomplete="off"
                spellcheck="false"
                data-in=id
                aria-invalid=move || if invalid.get() { "true" } else { "false" }
                aria-describedby=format!("{dom_id}-err")
                aria-labelledby=format!("{dom_id}-label {dom_id}-unit")
                disabled=is_massive
                prop:value=move || state.with(|s| if s.massive { "∞".to_string() } else { s.text.clone() })
                on:input=move |ev| {
                    let text = event_target_value(&ev);
                    state.update(|s| s.text = text);
                }
                on:keydown=move |ev| scrub::on_key(input, quantity, state, &ev)
            />
            {if units.len() > 1 {
                view! {
                    <select
                        id=format!("{dom_id}-unit")
                        class="unit"
                        data-unit=id
                        aria-label=text_with(key::PAGE_UNIT, vec![input.symbol.into()])
                        disabled=is_massive
                        on:change=move |ev| {
                            let symbol = event_target_value(&ev);
                            if let Some(unit) = quantity.find_unit(&symbol) {
                                state.update(|s| *s = switch_unit(input, quantity, s, unit.symbol));
                            }
                        }
                    >
                        {units
                            .iter()
                            .map(|u| {
                                let symbol = u.symbol;
                                view! {
                                    <option value=symbol selected=move || state.with(|s| s.unit == symbol)>
                                        {unit_label(u)}
                                    </option>
                                }
                            })
                            .collect_view()}
                    </select>
                }
                .into_any()
            } else {
                view! { <span class="unit-fixed" id=format!("{dom_id}-unit")>{units.first().map_or("", |u| u.label)}</span> }.into_any()
            }}
            {massive
                .then(|| {
                    view! {
                        <label class="massive">
                            <input
                                type="checkbox"
                                data-massive=id
                                prop:checked=is_massive
                                on:change=move |ev| {
                                    let checked = event_target_checked(&ev);
                                    state.update(|s| s.massive = checked);
                                }
                            />
                            {text(key::PAGE_MASSIVE)}
                        </label>
                    }
                })}
        </span>
    }
}

/// How many values a list field read ("2 values"), so that `1,5` typed as
/// two values cannot pass unnoticed; empty while the list is invalid.
fn values_read(input: &Input, state: &FieldState) -> String {
    match validate_with(input, state, decimal_mark()) {
        Ok(Value::List(values)) if values.len() == 1 => text(key::PAGE_VALUES_ONE),
        Ok(Value::List(values)) => text_with(key::PAGE_VALUES_MANY, vec![values.len().into()]),
        _ => String::new(),
    }
}

#[component]
pub fn Field(
    calc: &'static Calculator,
    input: &'static Input,
    state: RwSignal<FieldState>,
    error: Signal<Option<Message>>,
) -> impl IntoView {
    let id = input.id;
    let dom_id = format!("in-{}-{id}", calc.id);
    let invalid = Signal::derive(move || error.with(|e| e.is_some()));

    let control = match &input.kind {
        InputKind::Choice { options, .. } => view! {
            <select
                id=dom_id.clone()
                data-in=id
                on:change=move |ev| {
                    let value = event_target_value(&ev);
                    state.update(|s| s.text = value);
                }
                prop:value=move || state.with(|s| s.text.clone())
            >
                {options
                    .iter()
                    .map(|option| {
                        view! {
                            <option value=*option selected=move || state.with(|s| s.text == *option)>
                                {option_name(calc, input, option)}
                            </option>
                        }
                    })
                    .collect_view()}
            </select>
        }
        .into_any(),
        InputKind::Number { quantity, massive, .. } => view! {
            <QuantityControl input=input quantity=*quantity dom_id=dom_id.clone() state=state invalid=invalid massive=*massive/>
            <scrub::Slider input=input quantity=*quantity state=state/>
        }
        .into_any(),
        InputKind::List { quantity, .. } => view! {
            <QuantityControl input=input quantity=*quantity dom_id=dom_id.clone() state=state invalid=invalid massive=false/>
            <span class="count" data-count=id>{move || values_read(input, &state.get())}</span>
        }
        .into_any(),
        InputKind::Text { rows, numbers, .. } => {
            let labels: Vec<String> = rows
                .iter()
                .map(|column| calc_text(calc, &format!("col.{id}.{column}")))
                .collect();
            view! {
                {(!rows.is_empty()).then(|| view! { <RowEditor id=id labels=labels state=state numbers=*numbers/> })}
                <span class="control">
                    <input
                        id=dom_id.clone()
                        type="text"
                        class="text-input"
                        autocomplete="off"
                        spellcheck="false"
                        data-in=id
                        aria-invalid=move || if invalid.get() { "true" } else { "false" }
                        aria-describedby=format!("{dom_id}-err")
                        prop:value=move || state.with(|s| s.text.clone())
                        on:input=move |ev| {
                            let text = event_target_value(&ev);
                            state.update(|s| s.text = text);
                        }
                    />
                </span>
            }
            .into_any()
        }
    };

    view! {
        <div class="field" class:invalid=move || invalid.get()>
            <label for=dom_id.clone() id=format!("{dom_id}-label")>
                <span class="symbol">{symbol(input.symbol)}</span>
                <span class="name">{input_name(calc, input)}</span>
            </label>
            {control}
            {move || {
                error
                    .get()
                    .map(|message| {
                        view! { <p class="error" role="alert" id=format!("{dom_id}-err") data-err=id>{sentence(&message)}</p> }
                    })
            }}
        </div>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PAGE_MASSIVE = "page.massive",
        PAGE_UNIT = "page.unit",
        PAGE_VALUES_MANY = "page.values_many",
        PAGE_VALUES_ONE = "page.values_one",
    }
}
