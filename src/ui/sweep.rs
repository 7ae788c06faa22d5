//! The "Sweep" panel of every calculator page: one numeric input runs over
//! a range and the chosen numeric results are plotted against it
//! (`canvas[data-plot="sweep"]`), with the current value marked and the
//! data downloadable as CSV. The sweep lives in the URL:
//! `sweep=<input>&sweep_from=<value>&sweep_to=<value>&sweep_scale=lin|log&sweep_out=<id>,<id>`.

use leptos::prelude::*;

use impacts_core::explore::{plottable_outputs, spacing, sweep, sweepable_inputs, Scale, POINTS};
use impacts_core::form::{collect_values, is_active, to_query_value, FieldState, Outcome};
use impacts_core::message::{message, Key, Label, Message, MessageArg};
use impacts_core::model::{Calculator, Input, OutValue, OutputKind};
use impacts_core::plot::{Axis, Marker, Plot, Series};
use impacts_core::query::{
    pair, parse_query, scope_of, Scope, SWEEP, SWEEP_FROM, SWEEP_OUT, SWEEP_SCALE, SWEEP_TO,
};
use impacts_core::units::{format_plain, parse_quantity, round_sig, Quantity};

use crate::present::{input_name, message as message_text, text, unit_label};
use crate::ui::export::{plot_csv, save_csv};
use crate::ui::markup::symbol;
use crate::ui::panel::{limit_messages, select_field, text_field, PanelCanvas};
use crate::ui::state::{replace_page_params, Fields};

/// Is `key` one of the sweep's parameters?
fn is_param(key: &str) -> bool {
    [SWEEP, SWEEP_FROM, SWEEP_TO, SWEEP_SCALE, SWEEP_OUT].contains(&key)
        && scope_of(key) == Some(Scope::Calculator)
}

/// What the panel asks for: ends as typed in the panel (a bare number is in
/// the swept field's display unit).
#[derive(Debug, Clone, PartialEq)]
struct Spec {
    input: String,
    from: String,
    to: String,
    scale: Scale,
    outputs: Vec<String>,
}

fn input_of(calc: &'static Calculator, id: &str) -> Option<&'static Input> {
    sweepable_inputs(calc).find(|i| i.id == id)
}

/// A URL value as panel text, in the swept field's quantity.
fn panel_text(input: &Input, raw: &str) -> String {
    crate::ui::panel::panel_text(input.quantity().unwrap_or(Quantity::Dimensionless), raw)
}

fn spec_from_query(calc: &'static Calculator, search: &str) -> Spec {
    let pairs = parse_query(search);
    let get = |key: &str| {
        pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.clone())
            .unwrap_or_default()
    };
    let input = get(SWEEP);
    let (from, to) = match input_of(calc, &input) {
        Some(field) => (
            panel_text(field, &get(SWEEP_FROM)),
            panel_text(field, &get(SWEEP_TO)),
        ),
        None => (get(SWEEP_FROM), get(SWEEP_TO)),
    };
    Spec {
        input,
        from,
        to,
        scale: Scale::from_word(&get(SWEEP_SCALE)).unwrap_or(Scale::Linear),
        outputs: get(SWEEP_OUT)
            .split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(String::from)
            .collect(),
    }
}

/// The sweep parameters of `spec` as a query tail (empty without a sweep).
fn spec_query(calc: &'static Calculator, spec: &Spec, unit: &'static str) -> Vec<String> {
    let Some(field) = input_of(calc, &spec.input) else {
        return Vec::new();
    };
    let end = |text: &str| {
        to_query_value(
            field,
            &FieldState {
                text: text.to_string(),
                unit,
                massive: false,
            },
        )
    };
    vec![
        pair(SWEEP, field.id),
        pair(SWEEP_FROM, &end(&spec.from)),
        pair(SWEEP_TO, &end(&spec.to)),
        pair(SWEEP_SCALE, spec.scale.word()),
        pair(SWEEP_OUT, &spec.outputs.join(",")),
    ]
}

/// The sweep plot, or the message saying why there is none; and the
/// messages saying where the valid range ends.
fn sweep_plot(
    calc: &'static Calculator,
    spec: &Spec,
    states: &[FieldState],
    outcome: &Outcome,
) -> Result<(Plot, Vec<Message>), Vec<Message>> {
    let unknown_input = || vec![message!(key::SWEEP_ERROR_INPUT, spec.input.clone())];
    let field = input_of(calc, &spec.input).ok_or_else(unknown_input)?;
    if !is_active(calc, field, states) {
        return Err(vec![Message::key(key::SWEEP_ERROR_INACTIVE)]);
    }
    let n = calc
        .inputs
        .iter()
        .position(|i| i.id == field.id)
        .unwrap_or(0);
    let quantity = field.quantity().unwrap_or(Quantity::Dimensionless);
    let unit = quantity.unit_or_si(states[n].unit);
    let end = |typed: &str, key: Key| {
        parse_quantity(typed, quantity, unit).map_err(|e| {
            vec![message!(
                key::SWEEP_ERROR_END,
                Message::key(key),
                MessageArg::sentence(e.message())
            )]
        })
    };
    let from = end(&spec.from, key::SWEEP_FROM)?;
    let to = end(&spec.to, key::SWEEP_TO)?;
    let xs = spacing(from, to, POINTS, spec.scale).map_err(|e| vec![e.message()])?;
    let outputs: Vec<&'static impacts_core::model::Output> = spec
        .outputs
        .iter()
        .filter_map(|id| plottable_outputs(calc).find(|o| o.id == id))
        .collect();
    let first = outputs
        .first()
        .ok_or_else(|| vec![Message::key(key::SWEEP_ERROR_NO_OUTPUT)])?;
    let (y_quantity, y_unit) = match first.kind {
        OutputKind::Number { quantity, unit } => (quantity, unit),
        _ => (Quantity::Dimensionless, ""),
    };
    let same: Vec<&'static str> = outputs
        .iter()
        .filter(|o| match o.kind {
            OutputKind::Number { quantity, .. } => quantity == y_quantity,
            _ => y_quantity == Quantity::Dimensionless,
        })
        .map(|o| o.id)
        .collect();
    let mut notes = Vec::new();
    if same.len() < outputs.len() {
        notes.push(Message::key(key::SWEEP_OTHER_QUANTITY));
    }
    let values = collect_values(calc, states)
        .map_err(|_| vec![Message::key(crate::present::key::PAGE_FIX_INPUTS)])?;
    let result = sweep(calc, &values, field.id, &xs, &same).ok_or_else(unknown_input)?;
    notes.extend(limit_messages(
        &result.limits,
        field.symbol,
        quantity,
        unit.symbol,
    ));
    if result.curves.iter().all(|c| c.points.is_empty()) {
        return Err(notes);
    }
    let current_x = values.num(field.id).ok();
    let computed = outcome.computed();
    let markers = result
        .curves
        .iter()
        .filter_map(|curve| {
            let x = current_x?;
            match computed?.value(curve.output)? {
                OutValue::Number(y) if y.is_finite() => Some(Marker {
                    x,
                    y: *y,
                    label: Label::key(key::SWEEP_CURRENT),
                }),
                _ => None,
            }
        })
        .collect();
    let series = result
        .curves
        .into_iter()
        .enumerate()
        .map(|(color, curve)| {
            let symbol = outputs
                .iter()
                .find(|o| o.id == curve.output)
                .map_or(curve.output, |o| o.symbol);
            Series::new(symbol, curve.points, color)
        })
        .collect();
    let mut y_axis = Axis::new(first.symbol, y_quantity);
    if !y_unit.is_empty() {
        y_axis = y_axis.unit(y_unit);
    }
    let plot = Plot {
        series,
        markers,
        x_log: spec.scale == Scale::Log,
        ..Plot::new(
            "sweep",
            Axis::new(field.symbol, quantity).unit(unit.symbol),
            y_axis,
        )
    };
    Ok((plot, notes))
}

#[component]
pub fn SweepPanel(
    calc: &'static Calculator,
    outcome: Memo<Outcome>,
    fields: Fields,
) -> impl IntoView {
    let initial = spec_from_query(calc, &window().location().search().unwrap_or_default());
    let spec = RwSignal::new(initial);
    let states = Memo::new(move |_| fields.states());
    let field_unit = move || {
        spec.with(|s| input_of(calc, &s.input))
            .and_then(|field| fields.get(field.id))
            .map_or("", |signal| signal.with(|s| s.unit))
    };
    Effect::new(move |previous: Option<()>| {
        let unit = field_unit();
        let current = spec.get();
        if previous.is_some() || !current.input.is_empty() {
            replace_page_params(is_param, &spec_query(calc, &current, unit));
        }
    });
    let result = Memo::new(move |_| {
        spec.with(|s| {
            if s.input.is_empty() {
                None
            } else {
                Some(states.with(|st| outcome.with(|o| sweep_plot(calc, s, st, o))))
            }
        })
    });
    let plot = Memo::new(move |_| {
        result.with(|r| {
            r.as_ref()
                .and_then(|r| r.as_ref().ok())
                .map(|(p, _)| p.clone())
        })
    });
    let messages = move || {
        result.with(|r| match r {
            Some(Ok((_, notes))) => notes.iter().map(message_text).collect(),
            // Why there is no plot, in one paragraph.
            Some(Err(messages)) => vec![messages
                .iter()
                .map(message_text)
                .collect::<Vec<_>>()
                .join(" ")],
            None => Vec::new(),
        })
    };
    let choose_input = move |id: String| {
        spec.update(|s| {
            s.input = id.clone();
            let Some(field) = input_of(calc, &id) else {
                return;
            };
            // A range around the current value: ×½ to ×2.
            let (text, unit) = fields.get(field.id).map_or((String::new(), ""), |sig| {
                sig.with(|st| (st.text.clone(), st.unit))
            });
            let quantity = field.quantity().unwrap_or(Quantity::Dimensionless);
            let value = parse_quantity(&text, quantity, quantity.unit_or_si(unit))
                .ok()
                .filter(|v| *v != 0.0)
                .unwrap_or(1.0);
            let shown = quantity.unit_or_si(unit);
            let (a, b) = (shown.from_si(value * 0.5), shown.from_si(value * 2.0));
            s.from = format_plain(round_sig(a.min(b), 3));
            s.to = format_plain(round_sig(a.max(b), 3));
            if s.outputs.is_empty() {
                s.outputs = plottable_outputs(calc)
                    .take(1)
                    .map(|o| o.id.to_string())
                    .collect();
            }
        })
    };
    let has_sweep = move || spec.with(|s| !s.input.is_empty());
    let csv = move |_| {
        if let Some(csv) = plot.with(|p| p.as_ref().map(plot_csv)) {
            save_csv(&csv, &format!("{}-sweep.csv", calc.id));
        }
    };
    // A calculator without a plain numeric input (only lists, choices) has nothing to sweep.
    let offered = sweepable_inputs(calc).next().is_some();
    let inputs = std::iter::once(("", text(key::SWEEP_NONE)))
        .chain(
            sweepable_inputs(calc)
                .map(|i| (i.id, format!("{} — {}", i.symbol, input_name(calc, i)))),
        )
        .collect();
    let scales = vec![("lin", text(key::SWEEP_LIN)), ("log", text(key::SWEEP_LOG))];
    let range_unit = move || {
        unit_label(
            &spec
                .with(|s| input_of(calc, &s.input))
                .and_then(Input::quantity)
                .unwrap_or(Quantity::Dimensionless)
                .unit_or_si(field_unit()),
        )
        .to_string()
    };
    offered.then(move || view! {
        <section class="sweep" data-sweep="">
            <h2>{text(key::SWEEP_TITLE)}</h2>
            <div class="sweep-controls">
                {select_field(key::SWEEP_INPUT, "data-sweep-input", inputs,
                    Signal::derive(move || spec.with(|s| s.input.clone())), Callback::new(choose_input))}
                <span class="panel-more" hidden=move || !has_sweep()>
                    {text_field(key::SWEEP_FROM, "data-sweep-from",
                        Signal::derive(move || spec.with(|s| s.from.clone())), None,
                        Callback::new(move |v| spec.update(|s| s.from = v)))}
                    {text_field(key::SWEEP_TO, "data-sweep-to",
                        Signal::derive(move || spec.with(|s| s.to.clone())), Some(Signal::derive(range_unit)),
                        Callback::new(move |v| spec.update(|s| s.to = v)))}
                    {select_field(key::SWEEP_SCALE, "data-sweep-scale", scales,
                        Signal::derive(move || spec.with(|s| s.scale.word().to_string())),
                        Callback::new(move |v: String| spec.update(|s| s.scale = Scale::from_word(&v).unwrap_or(Scale::Linear))))}
                    <fieldset class="sweep-outputs">
                        <legend>{text(key::SWEEP_OUTPUTS)}</legend>
                        {plottable_outputs(calc)
                            .map(|o| {
                                let id = o.id;
                                view! {
                                    <label>
                                        <input type="checkbox" data-sweep-out=id
                                            prop:checked=move || spec.with(|s| s.outputs.iter().any(|x| x == id))
                                            on:change=move |ev| {
                                                let on = event_target_checked(&ev);
                                                spec.update(|s| {
                                                    s.outputs.retain(|x| x != id);
                                                    if on {
                                                        s.outputs.push(id.to_string());
                                                    }
                                                });
                                            }/>
                                        " " {symbol(o.symbol)}
                                    </label>
                                }
                            })
                            .collect_view()}
                    </fieldset>
                </span>
            </div>
            // A live region, there from the start, so that a new message is announced.
            <div class="sweep-messages" role="status">
                {move || messages().into_iter().map(|m| view! { <p class="sweep-message" data-sweep-message="">{m}</p> }).collect_view()}
            </div>
            <Show when=move || plot.with(Option::is_some)>
                <figure class="plot">
                    <figcaption>{text(key::SWEEP_TITLE)}</figcaption>
                    <PanelCanvas id="sweep" plot=plot label=text(key::SWEEP_TITLE)/>
                    <div class="plot-export">
                        <button type="button" class="secondary" data-export-csv="sweep" on:click=csv>{text(crate::present::key::EXPORT_CSV)}</button>
                    </div>
                </figure>
            </Show>
        </section>
    })
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        SWEEP_CURRENT = "sweep.current",
        SWEEP_ERROR_END = "sweep.error.end",
        SWEEP_ERROR_INACTIVE = "sweep.error.inactive",
        SWEEP_ERROR_INPUT = "sweep.error.input",
        SWEEP_ERROR_NO_OUTPUT = "sweep.error.no_output",
        SWEEP_FROM = "sweep.from",
        SWEEP_INPUT = "sweep.input",
        SWEEP_LIN = "sweep.lin",
        SWEEP_LOG = "sweep.log",
        SWEEP_NONE = "sweep.none",
        SWEEP_OTHER_QUANTITY = "sweep.other_quantity",
        SWEEP_OUTPUTS = "sweep.outputs",
        SWEEP_SCALE = "sweep.scale",
        SWEEP_TITLE = "sweep.title",
        SWEEP_TO = "sweep.to",
    }
}
