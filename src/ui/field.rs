//! One input field: raw text (never rewritten while typing), a unit picker,
//! the optional "massive (∞)" toggle, and its validation message.

use leptos::prelude::*;

use crate::form::FieldState;
use crate::i18n::{t, t_fmt};
use crate::model::{Calculator, Input, InputKind};
use crate::ui::unit_label;
use crate::units::{format_plain, has_explicit_unit, parse_quantity};

/// Converts the field's value to `new_unit` when the unit picker changes,
/// so the quantity stays the same; text with its own unit is left alone.
fn switch_unit(input: &Input, state: &FieldState, new_unit: &'static str) -> FieldState {
    let mut next = state.clone();
    next.unit = new_unit;
    let Some(quantity) = input.quantity() else {
        return next;
    };
    if matches!(input.kind, InputKind::Number { .. }) && !has_explicit_unit(&state.text) {
        let old = quantity
            .find_unit(state.unit)
            .unwrap_or_else(|| quantity.si_unit());
        let new = quantity
            .find_unit(new_unit)
            .unwrap_or_else(|| quantity.si_unit());
        if let Ok(si) = parse_quantity(&state.text, quantity, old) {
            next.text = format_plain(new.from_si(si));
        }
    }
    next
}

#[component]
pub fn Field(
    calc: &'static Calculator,
    input: &'static Input,
    state: RwSignal<FieldState>,
    error: Signal<Option<String>>,
) -> impl IntoView {
    let id = input.id;
    let dom_id = format!("in-{}-{id}", calc.id);
    let label = t(&format!("{}.in.{id}", calc.id)).to_string();
    let err_id = format!("{dom_id}-err");
    let invalid = move || error.with(|e| e.is_some());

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
                                {t(&format!("{}.opt.{id}.{option}", calc.id))}
                            </option>
                        }
                    })
                    .collect_view()}
            </select>
        }
        .into_any(),
        InputKind::Number { quantity, massive, .. } => {
            let quantity = *quantity;
            let massive = *massive;
            let units = quantity.units();
            view! {
                <span class="control">
                    <input
                        id=dom_id.clone()
                        type="text"
                        inputmode="decimal"
                        autocomplete="off"
                        spellcheck="false"
                        data-in=id
                        aria-invalid=move || if invalid() { "true" } else { "false" }
                        aria-describedby=err_id.clone()
                        disabled=move || state.with(|s| s.massive)
                        prop:value=move || state.with(|s| if s.massive { "∞".to_string() } else { s.text.clone() })
                        on:input=move |ev| {
                            let text = event_target_value(&ev);
                            state.update(|s| s.text = text);
                        }
                    />
                    {(units.len() > 1)
                        .then(|| {
                            view! {
                                <select
                                    class="unit"
                                    data-unit=id
                                    aria-label=t_fmt("page.unit", &[input.symbol])
                                    disabled=move || state.with(|s| s.massive)
                                    on:change=move |ev| {
                                        let symbol = event_target_value(&ev);
                                        if let Some(unit) = quantity.find_unit(&symbol) {
                                            state.update(|s| *s = switch_unit(input, s, unit.symbol));
                                        }
                                    }
                                >
                                    {units
                                        .iter()
                                        .map(|u| {
                                            let symbol = u.symbol;
                                            view! {
                                                <option value=symbol selected=move || state.with(|s| s.unit == symbol)>
                                                    {unit_label(symbol)}
                                                </option>
                                            }
                                        })
                                        .collect_view()}
                                </select>
                            }
                        })}
                    {(units.len() == 1 && !units[0].symbol.is_empty())
                        .then(|| view! { <span class="unit-fixed">{units[0].symbol}</span> })}
                    {massive
                        .then(|| {
                            view! {
                                <label class="massive">
                                    <input
                                        type="checkbox"
                                        data-massive=id
                                        prop:checked=move || state.with(|s| s.massive)
                                        on:change=move |ev| {
                                            let checked = event_target_checked(&ev);
                                            state.update(|s| s.massive = checked);
                                        }
                                    />
                                    {t("page.massive")}
                                </label>
                            }
                        })}
                </span>
            }
            .into_any()
        }
        InputKind::List { quantity, .. } => {
            let units = quantity.units();
            let quantity = *quantity;
            view! {
                <span class="control">
                    <input
                        id=dom_id.clone()
                        type="text"
                        inputmode="decimal"
                        autocomplete="off"
                        spellcheck="false"
                        data-in=id
                        aria-invalid=move || if invalid() { "true" } else { "false" }
                        aria-describedby=err_id.clone()
                        prop:value=move || state.with(|s| s.text.clone())
                        on:input=move |ev| {
                            let text = event_target_value(&ev);
                            state.update(|s| s.text = text);
                        }
                    />
                    <select
                        class="unit"
                        data-unit=id
                        aria-label=t_fmt("page.unit", &[input.symbol])
                        on:change=move |ev| {
                            let symbol = event_target_value(&ev);
                            if let Some(unit) = quantity.find_unit(&symbol) {
                                state.update(|s| s.unit = unit.symbol);
                            }
                        }
                    >
                        {units
                            .iter()
                            .map(|u| {
                                let symbol = u.symbol;
                                view! {
                                    <option value=symbol selected=move || state.with(|s| s.unit == symbol)>{unit_label(symbol)}</option>
                                }
                            })
                            .collect_view()}
                    </select>
                </span>
            }
            .into_any()
        }
    };

    view! {
        <div class="field" class:invalid=invalid>
            <label for=dom_id.clone()>
                <span class="symbol">{crate::ui::symbol(input.symbol)}</span>
                <span class="name">{label}</span>
            </label>
            {control}
            {move || {
                error
                    .get()
                    .map(|message| {
                        view! { <p class="error" role="alert" id=format!("in-{}-{id}-err", calc.id) data-err=id>{message}</p> }
                    })
            }}
        </div>
    }
}
