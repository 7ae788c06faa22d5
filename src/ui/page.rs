//! One calculator page, rendered from its description: inputs, presets,
//! results, plots, formulas and notes.

use leptos::prelude::*;

use crate::form::{build_query_with, evaluate_with, from_preset_value, is_active, FieldState};
use crate::i18n::{decimal_mark, lookup, numbers_in, t, t_fmt};
use crate::model::{Calculator, Preset};
use crate::ui::field::Field;
use crate::ui::language::typed_in_language;
use crate::ui::plot_view::PlotView;
use crate::ui::results::Results;
use crate::ui::{cancel_url, current_href, navigate, set_url, set_url_after_pause, Notices};

/// The field signals of a page, shared with its parts.
#[derive(Clone, Copy)]
pub struct Fields {
    pub calc: &'static Calculator,
    pub signals: StoredValue<Vec<RwSignal<FieldState>>>,
}

impl Fields {
    pub fn get(&self, id: &str) -> Option<RwSignal<FieldState>> {
        let n = self.calc.inputs.iter().position(|i| i.id == id)?;
        self.signals.with_value(|s| s.get(n).copied())
    }

    pub fn states(&self) -> Vec<FieldState> {
        self.signals
            .with_value(|s| s.iter().map(|f| f.get()).collect())
    }

    /// Writes an SI value into input `id`, in the field's display unit, to
    /// `digits` significant digits (a drag or an animation is no more precise).
    pub fn write_si(&self, id: &str, si: f64, digits: i32) {
        let (Some(signal), Some(input)) =
            (self.get(id), self.calc.inputs.iter().find(|i| i.id == id))
        else {
            return;
        };
        let quantity = input
            .quantity()
            .unwrap_or(crate::units::Quantity::Dimensionless);
        signal.update(|s| {
            s.text = crate::units::format_plain(crate::units::round_sig(
                quantity.unit_or_si(s.unit).from_si(si),
                digits,
            ))
        });
    }

    fn set_all(&self, states: Vec<FieldState>) {
        self.signals.with_value(|s| {
            for ((signal, state), input) in s.iter().zip(states).zip(self.calc.inputs) {
                signal.set(typed_in_language(input, state));
            }
        });
    }
}

#[component]
pub fn CalculatorPage(calc: &'static Calculator, initial: Vec<FieldState>) -> impl IntoView {
    let signals: Vec<RwSignal<FieldState>> = initial
        .into_iter()
        .zip(calc.inputs)
        .map(|(state, input)| RwSignal::new(typed_in_language(input, state)))
        .collect();
    let fields = Fields {
        calc,
        signals: StoredValue::new(signals),
    };
    crate::ui::pins::provide(calc);
    let states = Memo::new(move |_| fields.states());
    let outcome = Memo::new(move |_| states.with(|s| evaluate_with(calc, s, decimal_mark())));

    // Editing keeps the address bar in step, in place, once the edits pause;
    // the notices about the link that opened the page no longer apply.
    let notices = use_context::<Notices>();
    on_cleanup(cancel_url);
    Effect::new(move |previous: Option<()>| {
        states.track();
        if previous.is_none() {
            return;
        }
        if let Some(Notices(n)) = notices {
            if n.with_untracked(|list| !list.is_empty()) {
                n.update(|list| list.clear());
            }
        }
        set_url_after_pause(move || {
            states.try_with_untracked(|s| build_query_with(calc, s, decimal_mark()))
        });
    });

    // The tab title names the calculator (bookmarks, history).
    let page_title = format!("{} — {}", t(&format!("{}.title", calc.id)), t("site.title"));
    document().set_title(&page_title);
    on_cleanup(|| document().set_title(&t("site.title")));

    let apply_preset = move |preset: &'static Preset| {
        let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
        for (id, text) in preset.pairs() {
            if let Some(n) = calc.inputs.iter().position(|i| i.id == id) {
                states[n] = from_preset_value(&calc.inputs[n], text);
            }
        }
        set_url(&build_query_with(calc, &states, decimal_mark()), true);
        fields.set_all(states);
    };

    let copied = RwSignal::new(false);
    let copy_link = move |_| {
        // The link of this very moment, with the last edit in it.
        let href = current_href();
        // The clipboard exists only on secure pages (https, localhost); elsewhere
        // the link is offered in a prompt to copy by hand.
        let navigator = window().navigator();
        let has_clipboard =
            js_sys::Reflect::get(&navigator, &"clipboard".into()).is_ok_and(|c| !c.is_undefined());
        let offer_by_hand = move |href: &str| {
            let _ = window().prompt_with_message_and_default(&t("page.copy_prompt"), href);
        };
        if !has_clipboard {
            offer_by_hand(&href);
            return;
        }
        let promise = navigator.clipboard().write_text(&href);
        leptos::task::spawn_local(async move {
            match wasm_bindgen_futures::JsFuture::from(promise).await {
                Ok(_) => {
                    copied.set(true);
                    set_timeout(
                        move || copied.set(false),
                        std::time::Duration::from_millis(1500),
                    );
                }
                Err(_) => offer_by_hand(&href),
            }
        });
    };

    // The notes are rebuilt only when they change, not on every result.
    let notes = Memo::new(move |_| outcome.with(|o| o.computed().map(|c| c.notes.clone())));

    let id = calc.id;
    let about = lookup(&format!("{id}.about"));
    view! {
        <section class="calculator" data-calculator=id>
            <nav class="crumbs">
                <a href="./" on:click=move |ev| {
                    ev.prevent_default();
                    navigate(String::new());
                }>{"← "}{t("site.back")}</a>
                <span class="crumb-chapter">
                    {t_fmt("site.chapter", &[&calc.chapter.to_string()])} " · "
                    {t_fmt("site.section", &[calc.section])}
                </span>
            </nav>
            <h1>{t(&format!("{id}.title"))}</h1>
            <p class="lead">{t(&format!("{id}.summary"))}</p>
            <div class="layout">
                <div class="column inputs-column">
                    <Show when=move || !calc.presets.is_empty()>
                        <div class="presets" role="group" aria-label=t("page.presets")>
                            <h2>{t("page.presets")}</h2>
                            {calc
                                .presets
                                .iter()
                                .map(|preset| {
                                    view! {
                                        <button
                                            type="button"
                                            data-preset=preset.id
                                            on:click=move |_| apply_preset(preset)
                                        >
                                            {t(&format!("{id}.preset.{}", preset.id))}
                                        </button>
                                    }
                                })
                                .collect_view()}
                        </div>
                    </Show>
                    <form class="inputs" on:submit=|ev| ev.prevent_default()>
                        <h2>{t("page.inputs")}</h2>
                        {calc
                            .inputs
                            .iter()
                            .enumerate()
                            .map(|(n, input)| {
                                let signal = fields.signals.with_value(|s| s[n]);
                                let active = move || states.with(|s| is_active(calc, input, s));
                                let error = Memo::new(move |_| outcome.with(|o| o.error_for(input.id)));
                                view! {
                                    <Show when=active>
                                        <Field calc=calc input=input state=signal error=Signal::from(error)/>
                                    </Show>
                                }
                            })
                            .collect_view()}
                        <div class="form-actions">
                            <button type="button" class="secondary" on:click=move |_| {
                                let defaults = calc.inputs.iter().map(FieldState::default_for).collect::<Vec<_>>();
                                set_url(&build_query_with(calc, &defaults, decimal_mark()), true);
                                fields.set_all(defaults);
                            }>{t("page.reset")}</button>
                            <button type="button" class="secondary" data-copy-link="" on:click=copy_link>
                                {move || if copied.get() { t("page.copied") } else { t("page.copy_link") }}
                            </button>
                            <crate::ui::share::ShareButton calc=calc/>
                        </div>
                    </form>
                </div>
                <div class="column results-column">
                    <Results calc=calc outcome=outcome/>
                    <crate::ui::export::ResultsCopy calc=calc outcome=outcome fields=fields/>
                    <Show when=move || !calc.plots.is_empty()>
                        <div class="plots">
                            {calc
                                .plots
                                .iter()
                                .map(|plot_id| view! { <PlotView calc=calc plot_id=*plot_id outcome=outcome fields=fields/> })
                                .collect_view()}
                        </div>
                    </Show>
                    <crate::ui::sweep::SweepPanel calc=calc outcome=outcome fields=fields/>
                </div>
            </div>
            <div class="explain">
                <Show when=move || !calc.equations.is_empty()>
                    <section class="formulas">
                        <h2>{t("page.formulas")}</h2>
                        {calc
                            .equations
                            .iter()
                            .map(|eq| {
                                let math = format!("<math display=\"block\">{}</math>", crate::i18n::math(eq.mathml));
                                let number = if eq.number.is_empty() { String::new() } else { format!("({})", eq.number) };
                                view! {
                                    <div class="equation">
                                        <div class="math" inner_html=math></div>
                                        <span class="eq-number">{number}</span>
                                    </div>
                                }
                            })
                            .collect_view()}
                        <p class="hint">{t("page.formulas_key")}</p>
                    </section>
                </Show>
                <section class="notes">
                    <h2>{t("page.notes")}</h2>
                    {about.map(|text| view! { <div class="about" inner_html=text></div> })}
                    {move || {
                        notes.get().map(|notes| {
                            notes
                                .into_iter()
                                .map(|note| {
                                    let args: Vec<String> = note.args.iter().map(|a| numbers_in(a)).collect();
                                    view! { <p class="note" data-note=note.key>{t_fmt(note.key, &args)}</p> }
                                })
                                .collect_view()
                        })
                    }}
                </section>
            </div>
        </section>
    }
}
