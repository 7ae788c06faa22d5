//! One calculator page, rendered from its description: inputs, presets,
//! results, plots, formulas and notes.

use leptos::prelude::*;

use impacts_core::form::{evaluate_with, from_preset_value, is_active, FieldState};
use impacts_core::model::{Calculator, Preset};
use impacts_core::query::{build_query_with, keep_page_params, without, Scope};

use crate::i18n::{decimal_mark, lookup};
use crate::present::{calc_text, message, text, text_with, title};
use crate::ui::clipboard::copy_text;
use crate::ui::export::ResultsCopy;
use crate::ui::field::Field;
use crate::ui::formulas::FormulaPanel;
use crate::ui::goal::GoalPanel;
use crate::ui::markup::{cited_html, correction_refs, escaped, without_citations};
use crate::ui::pins;
use crate::ui::plot_view::PlotView;
use crate::ui::results::Results;
use crate::ui::share::ShareButton;
use crate::ui::state::{
    cancel_url, current_href, current_search, links_allowed, navigate, set_url,
    set_url_after_pause, Fields, Notices,
};
use crate::ui::sweep::SweepPanel;

/// In an embedded page, the link to the full calculator: the state of the
/// moment, without the parameters of the embed (`embed`, `show`).
#[component]
fn FullLink(calc: &'static Calculator, states: Memo<Vec<FieldState>>) -> impl IntoView {
    let href = move || {
        let query = states.with(|s| build_query_with(calc, s, decimal_mark()));
        let search = window().location().search().unwrap_or_default();
        let path = window().location().pathname().unwrap_or_default();
        format!(
            "{path}{}",
            without(&keep_page_params(&query, &search), Scope::View)
        )
    };
    // A click takes the link of this very moment, with the last edit in it.
    let follow = move |ev: leptos::ev::MouseEvent| {
        use wasm_bindgen::JsCast;
        if let Some(link) = ev
            .current_target()
            .and_then(|t| t.dyn_into::<web_sys::HtmlAnchorElement>().ok())
        {
            let path = window().location().pathname().unwrap_or_default();
            link.set_href(&format!(
                "{path}{}",
                without(&current_search(), Scope::View)
            ));
        }
    };
    view! {
        <p class="embed-full">
            <a href=href target="_blank" rel="noopener" data-full-link="" on:click=follow>
                {text(crate::ui::embed::key::EMBED_OPEN_FULL)}
            </a>
        </p>
    }
}

/// Its children, rendered in a task of their own after the one that mounts the
/// page: the plots, and what lies below the first screen (the design and sweep
/// panels, the formulas and the notes), do not lengthen the task that shows
/// the inputs and results. Each `Later` is a task of its own, in page order.
#[component]
fn Later(children: ChildrenFn) -> impl IntoView {
    let ready = RwSignal::new(false);
    set_timeout(move || ready.set(true), std::time::Duration::ZERO);
    move || ready.get().then(|| children())
}

#[component]
pub fn CalculatorPage(calc: &'static Calculator, initial: Vec<FieldState>) -> impl IntoView {
    let fields = Fields::new(calc, initial);
    pins::provide(calc);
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
    let page_title = format!(
        "{} — {}",
        title(calc),
        text(crate::present::key::SITE_TITLE)
    );
    document().set_title(&page_title);
    on_cleanup(|| document().set_title(&text(crate::present::key::SITE_TITLE)));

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
        leptos::task::spawn_local(async move {
            if copy_text(&href).await {
                copied.set(true);
                set_timeout(
                    move || copied.set(false),
                    std::time::Duration::from_millis(1500),
                );
            } else {
                // The clipboard exists only on secure pages (https, localhost);
                // elsewhere the link is offered in a prompt to copy by hand.
                let _ =
                    window().prompt_with_message_and_default(&text(key::PAGE_COPY_PROMPT), &href);
            }
        });
    };

    // The notes are rebuilt only when they change, not on every result.
    let notes = Memo::new(move |_| outcome.with(|o| o.computed().map(|c| c.notes.clone())));

    let id = calc.id;
    let links = links_allowed();
    let embedded = !links;
    let about = lookup(&format!("{id}.about")).map(|html| cited_html(html, links));
    view! {
        <section class="calculator" data-calculator=id>
            <nav class="crumbs">
                <a href="./" on:click=move |ev| {
                    ev.prevent_default();
                    navigate(String::new());
                }>{"← "}{text(key::SITE_BACK)}</a>
                <span class="crumb-chapter">
                    {text_with(crate::present::key::SITE_CHAPTER, vec![usize::from(calc.chapter).into()])} " · "
                    {text_with(crate::present::key::SITE_SECTION, vec![calc.section.into()])}
                </span>
            </nav>
            <h1>{title(calc)}</h1>
            <p class="lead">{calc_text(calc, "summary")}</p>
            <div class="layout">
                <div class="column inputs-column">
                    <Show when=move || !calc.presets.is_empty()>
                        <div class="presets" role="group" aria-label=text(key::PAGE_PRESETS)>
                            <h2>{text(key::PAGE_PRESETS)}</h2>
                            {calc
                                .presets
                                .iter()
                                .map(|preset| {
                                    let (label, corrections) = without_citations(&calc_text(calc, &format!("preset.{}", preset.id)));
                                    let refs = (!corrections.is_empty()).then(|| view! { <span class="cite-refs" inner_html=correction_refs(&corrections, links)></span> });
                                    view! {
                                        <span class="preset">
                                            <button
                                                type="button"
                                                data-preset=preset.id
                                                on:click=move |_| apply_preset(preset)
                                            >
                                                {label}
                                            </button>
                                            {refs}
                                        </span>
                                    }
                                })
                                .collect_view()}
                        </div>
                    </Show>
                    <form class="inputs" on:submit=|ev| ev.prevent_default()>
                        <h2>{text(crate::present::key::PAGE_INPUTS)}</h2>
                        {calc
                            .inputs
                            .iter()
                            .enumerate()
                            .map(|(n, input)| {
                                let signal = fields.signals.with_value(|s| s[n]);
                                let active = move || states.with(|s| is_active(calc, input, s));
                                let error = Memo::new(move |_| outcome.with(|o| o.error_for(input.id).cloned()));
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
                            }>{text(key::PAGE_RESET)}</button>
                            <button type="button" class="secondary" data-copy-link="" on:click=copy_link>
                                {move || if copied.get() { text(key::PAGE_COPIED) } else { text(key::PAGE_COPY_LINK) }}
                            </button>
                            <ShareButton calc=calc/>
                        </div>
                    </form>
                </div>
                <div class="column results-column">
                    <Results calc=calc outcome=outcome fields=fields/>
                    <ResultsCopy calc=calc outcome=outcome fields=fields/>
                    <Later>
                        <Show when=move || !calc.plots.is_empty()>
                            <div class="plots">
                                {calc
                                    .plots
                                    .iter()
                                    .map(|plot_id| view! { <PlotView calc=calc plot_id=*plot_id outcome=outcome fields=fields/> })
                                    .collect_view()}
                            </div>
                        </Show>
                    </Later>
                    <Later>
                        <SweepPanel calc=calc outcome=outcome fields=fields/>
                        <GoalPanel calc=calc outcome=outcome fields=fields states=states/>
                    </Later>
                </div>
            </div>
            <Later>
                <div class="explain">
                    <FormulaPanel calc=calc outcome=outcome fields=fields links=links/>
                    <section class="notes">
                        <h2>{text(key::PAGE_NOTES)}</h2>
                        {about.clone().map(|text| view! { <div class="about" inner_html=text></div> })}
                        {move || {
                            notes.get().map(|notes| {
                                notes
                                    .into_iter()
                                    .map(|note| view! { <p class="note" data-note=note.key.as_str() inner_html=cited_html(&escaped(&message(&note)), links)></p> })
                                    .collect_view()
                            })
                        }}
                    </section>
                </div>
            </Later>
            {embedded.then(|| view! { <FullLink calc=calc states=states/> })}
        </section>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PAGE_COPIED = "page.copied",
        PAGE_COPY_LINK = "page.copy_link",
        PAGE_COPY_PROMPT = "page.copy_prompt",
        PAGE_NOTES = "page.notes",
        PAGE_PRESETS = "page.presets",
        PAGE_RESET = "page.reset",
        SITE_BACK = "site.back",
    }
}
