//! A canvas that redraws its plot whenever the results or its size change,
//! and turns a drag on the plot into a new value of the plot's cursor input.

use leptos::html::Canvas;
use leptos::prelude::*;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};

use crate::form::Outcome;
use crate::i18n::t;
use crate::plot::canvas::{draw, Frame};
use crate::ui::page::Fields;
use crate::units::{format_plain, round_sig};

fn mark_draw_finished(canvas: &web_sys::HtmlCanvasElement) {
    let count = canvas
        .get_attribute("data-drawn")
        .and_then(|c| c.parse::<u64>().ok())
        .unwrap_or(0);
    let _ = canvas.set_attribute("data-drawn", &(count + 1).to_string());
    if let Some(performance) = window().performance() {
        let _ = js_sys::Reflect::set(
            &window(),
            &JsValue::from_str("__impactsLastDraw"),
            &JsValue::from_f64(performance.now()),
        );
    }
}

fn clear(canvas: &web_sys::HtmlCanvasElement) {
    if let Ok(Some(context)) = canvas.get_context("2d") {
        if let Ok(context) = context.dyn_into::<web_sys::CanvasRenderingContext2d>() {
            context.clear_rect(
                0.0,
                0.0,
                f64::from(canvas.width()),
                f64::from(canvas.height()),
            );
        }
    }
}

#[component]
pub fn PlotView(
    calc: &'static crate::model::Calculator,
    plot_id: &'static str,
    outcome: Memo<Outcome>,
    fields: Fields,
) -> impl IntoView {
    let canvas_ref = NodeRef::<Canvas>::new();
    let frame = StoredValue::new(None::<Frame>);
    // Redraw when the canvas changes size (layout, window, zoom).
    let size = RwSignal::new(0u32);
    let observer = StoredValue::new_local(None::<(web_sys::ResizeObserver, Closure<dyn FnMut()>)>);
    canvas_ref.on_load(move |canvas| {
        let callback = Closure::<dyn FnMut()>::new(move || size.update(|s| *s += 1));
        if let Ok(watch) = web_sys::ResizeObserver::new(callback.as_ref().unchecked_ref()) {
            watch.observe(&canvas);
            observer.set_value(Some((watch, callback)));
        }
    });
    on_cleanup(move || {
        if let Some((watch, _)) = observer.try_update_value(Option::take).flatten() {
            watch.disconnect();
        }
    });

    let title = t(&format!("{}.plot.{plot_id}", calc.id));
    let plot = Memo::new(move |_| {
        outcome.with(|o| {
            o.computed()
                .and_then(|c| c.plots.iter().find(|p| p.id == plot_id).cloned())
        })
    });
    let has_plot = move || plot.with(Option::is_some);

    Effect::new(move |_| {
        size.track();
        let Some(canvas) = canvas_ref.get() else {
            return;
        };
        plot.with(|p| match p {
            Some(p) => match draw(&canvas, p, window().device_pixel_ratio()) {
                Ok(f) => {
                    frame.set_value(Some(f));
                    mark_draw_finished(&canvas);
                }
                Err(e) => leptos::logging::error!("plot {plot_id}: {e}"),
            },
            None => {
                frame.set_value(None);
                clear(&canvas);
            }
        });
    });

    let cursor_input =
        move || plot.with(|p| p.as_ref().and_then(|p| p.cursor.as_ref().map(|c| c.input)));
    // Writes a cursor position (SI) into the cursor's input, in its display
    // unit, to three significant digits: a drag is not more precise.
    let set_cursor = move |si: f64| {
        let Some(input_id) = cursor_input() else {
            return;
        };
        let (Some(signal), Some(input)) = (
            fields.get(input_id),
            calc.inputs.iter().find(|i| i.id == input_id),
        ) else {
            return;
        };
        let quantity = input
            .quantity()
            .unwrap_or(crate::units::Quantity::Dimensionless);
        signal.update(|s| {
            s.text = format_plain(round_sig(quantity.unit_or_si(s.unit).from_si(si), 3))
        });
    };
    // While dragging, the axes of the moment the drag began map the pointer,
    // so a window that follows the cursor cannot run away under it.
    let drag_frame = StoredValue::new(None::<Frame>);
    let drag_to = move |css_x: f64| {
        if let Some(f) = drag_frame.get_value() {
            set_cursor(f.x_at(css_x));
        }
    };
    // The arrow keys move the cursor by a hundredth of the axis.
    let on_key = move |ev: leptos::ev::KeyboardEvent| {
        let step = match ev.key().as_str() {
            "ArrowLeft" => -0.01,
            "ArrowRight" => 0.01,
            _ => return,
        };
        let (Some(f), Some(x)) = (
            frame.get_value(),
            plot.with(|p| p.as_ref().and_then(|p| p.cursor.as_ref().map(|c| c.x))),
        ) else {
            return;
        };
        ev.prevent_default();
        set_cursor((x + step * (f.x_max - f.x_min)).clamp(f.x_min, f.x_max));
    };

    view! {
        <figure class="plot" class:draggable=move || cursor_input().is_some()>
            <figcaption>{title.clone()}</figcaption>
            <canvas
                node_ref=canvas_ref
                data-plot=plot_id
                role="img"
                aria-label=title.clone()
                tabindex=move || cursor_input().map(|_| "0")
                on:keydown=on_key
                on:pointerdown=move |ev| {
                    if cursor_input().is_some() {
                        drag_frame.set_value(frame.get_value());
                        if let Some(canvas) = canvas_ref.get() {
                            let _ = canvas.set_pointer_capture(ev.pointer_id());
                        }
                        drag_to(f64::from(ev.offset_x()));
                    }
                }
                on:pointermove=move |ev| {
                    if drag_frame.with_value(Option::is_some) {
                        drag_to(f64::from(ev.offset_x()));
                    }
                }
                on:pointerup=move |_| drag_frame.set_value(None)
                on:pointercancel=move |_| drag_frame.set_value(None)
            ></canvas>
            <Show when=move || !has_plot()>
                <div class="plot-empty">{t("page.fix_inputs")}</div>
            </Show>
            <crate::ui::export::PlotExport calc=calc plot_id=plot_id canvas=canvas_ref plot=plot/>
        </figure>
    }
}
