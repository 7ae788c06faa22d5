//! A canvas that redraws its plot whenever the results or its size change,
//! and turns a drag on the plot into a new value of the plot's cursor input.
//! The plot worker draws it where the browser can draw a canvas from a worker
//! and a core is free for one ([`crate::ui::plot_worker`]), the page itself
//! elsewhere.

use leptos::html::Canvas;
use leptos::prelude::*;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};

use crate::draw::canvas::{Frame, PlotCanvas};
use crate::present::{plot_title, text};
use crate::ui::animation::Player;
use crate::ui::export::PlotExport;
use crate::ui::frame::on_next_frame;
use crate::ui::pins::{use_pins, PinControls};
use crate::ui::plot_worker::RemotePlot;
use crate::ui::state::Fields;
use impacts_core::form::Outcome;

/// What draws a plot's canvas: the plot worker, or the page where there is
/// none (see [`RemotePlot::attach`]).
enum Renderer {
    Worker(RemotePlot),
    Page(Box<PlotCanvas>),
}

/// Counts a completed draw in `data-drawn` (tests and the benchmark wait
/// for it) and stamps the time of the latest draw of the page.
fn mark_draw_finished(canvas: &web_sys::HtmlCanvasElement, count: u64) {
    let _ = canvas.set_attribute("data-drawn", &count.to_string());
    if let Some(performance) = window().performance() {
        let _ = js_sys::Reflect::set(
            &window(),
            &JsValue::from_str("__impactsLastDraw"),
            &JsValue::from_f64(performance.now()),
        );
    }
}

/// The latest entry of an observer's notice (the one that holds now).
fn latest_entry<T: JsCast>(entries: &js_sys::Array) -> Option<T> {
    entries
        .get(entries.length().checked_sub(1)?)
        .dyn_into()
        .ok()
}

/// The CSS size of the canvas's content box in the latest observation.
fn observed_size(entries: &js_sys::Array) -> Option<(f64, f64)> {
    let rect = latest_entry::<web_sys::ResizeObserverEntry>(entries)?.content_rect();
    Some((rect.width(), rect.height()))
}

/// Whether the latest observation of the canvas found it on screen or
/// within [`NEAR_SCREEN`] of it.
fn observed_near(entries: &js_sys::Array) -> Option<bool> {
    Some(latest_entry::<web_sys::IntersectionObserverEntry>(entries)?.is_intersecting())
}

/// How far beyond the screen a plot is still kept up to date (the observer's
/// root margin): scrolling at a reading pace finds it drawn.
const NEAR_SCREEN: &str = "25% 0px";

/// Makes a canvas draw `plot` in the next animation frame whenever the plot
/// or the canvas's size changes, and blank while there is none. A plot whose
/// data did not change is not redrawn, and neither is one off screen: it is
/// drawn when it comes near the screen (or the page is printed), and carries
/// `data-offscreen` meanwhile. Returns the node ref to give the `<canvas>`
/// and the frame of its latest draw (to map a pointer to the x axis).
pub(crate) fn live_canvas(
    plot_id: &'static str,
    plot: Memo<Option<impacts_core::plot::Plot>>,
) -> (NodeRef<Canvas>, StoredValue<Option<Frame>>) {
    let canvas_ref = NodeRef::<Canvas>::new();
    let frame = StoredValue::new(None::<Frame>);
    let renderer = StoredValue::new_local(None::<Renderer>);
    let draws = StoredValue::new(0u64);
    // Counts a finished draw, on the canvas too.
    let drawn = move |canvas: &web_sys::HtmlCanvasElement| {
        if let Some(count) = draws.try_update_value(|n| {
            *n += 1;
            *n
        }) {
            mark_draw_finished(canvas, count);
        }
    };
    // The canvas's CSS size, as the ResizeObserver reports it (layout,
    // window, zoom): a redraw never reads layout itself.
    let size = RwSignal::new(None::<(f64, f64)>);
    // Near the screen until the first observation says otherwise, so that
    // every plot is drawn once when the page opens.
    let near = RwSignal::new(true);
    // The plot or the size changed since the latest draw.
    let outdated = StoredValue::new(true);
    let observers =
        StoredValue::new_local(Vec::<(Observer, Closure<dyn FnMut(js_sys::Array)>)>::new());
    canvas_ref.on_load(move |canvas| {
        let shown = canvas.clone();
        let drawn_by_worker = RemotePlot::attach(&canvas, move || drawn(&shown));
        match drawn_by_worker.map_or_else(
            || PlotCanvas::new(canvas.clone()).map(|r| Renderer::Page(Box::new(r))),
            |r| Ok(Renderer::Worker(r)),
        ) {
            Ok(r) => renderer.set_value(Some(r)),
            Err(e) => leptos::logging::error!("plot {plot_id}: {e}"),
        }
        let on_resize = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
            let observed = observed_size(&entries);
            if observed.is_some() && size.get_untracked() != observed {
                size.set(observed);
            }
        });
        let marked = canvas.clone();
        let on_intersection =
            Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
                let Some(observed) = observed_near(&entries) else {
                    return;
                };
                if near.get_untracked() != observed {
                    let _ = if observed {
                        marked.remove_attribute("data-offscreen")
                    } else {
                        marked.set_attribute("data-offscreen", "")
                    };
                    near.set(observed);
                }
            });
        let options = web_sys::IntersectionObserverInit::new();
        options.set_root_margin(NEAR_SCREEN);
        let watchers = [
            web_sys::ResizeObserver::new(on_resize.as_ref().unchecked_ref()).map(Observer::Resize),
            web_sys::IntersectionObserver::new_with_options(
                on_intersection.as_ref().unchecked_ref(),
                &options,
            )
            .map(Observer::Intersection),
        ];
        for (watch, callback) in watchers.into_iter().zip([on_resize, on_intersection]) {
            if let Ok(watch) = watch {
                watch.observe(&canvas);
                observers.update_value(|o| o.push((watch, callback)));
            }
        }
    });
    on_cleanup(move || {
        if let Some(watchers) = observers.try_update_value(std::mem::take) {
            for (watch, _) in watchers {
                watch.disconnect();
            }
        }
    });

    // Draws the latest plot at the latest size.
    let redraw = move || {
        let (Some(Some((width, height))), Some(Some(canvas))) =
            (size.try_get_untracked(), canvas_ref.try_get_untracked())
        else {
            return;
        };
        outdated.set_value(false);
        let dpr = window().device_pixel_ratio();
        plot.with_untracked(|p| {
            renderer.update_value(|r| {
                let Some(r) = r else { return };
                frame.set_value(p.as_ref().map(|p| match r {
                    Renderer::Worker(r) => {
                        r.draw(p, width, height, dpr);
                        Frame::of(p, width, height, dpr)
                    }
                    Renderer::Page(r) => {
                        let drawn_in = r.draw(p, width, height, dpr);
                        drawn(&canvas);
                        drawn_in
                    }
                }));
                if p.is_none() {
                    match r {
                        Renderer::Worker(r) => r.clear(),
                        Renderer::Page(r) => r.clear(),
                    }
                }
            })
        });
    };
    // All the redraws that one change causes, on every plot, share one frame.
    // The worker is sent a plot as soon as the change is over (at the end of
    // the task), so that it draws while the page lays out and paints.
    let queued = StoredValue::new(false);
    let queue_redraw = move || {
        if !queued.get_value() {
            queued.set_value(true);
            let job = move || {
                // The page may be gone by the time the frame comes.
                if queued.try_update_value(|q| *q = false).is_some() {
                    redraw();
                }
            };
            if renderer.with_value(|r| matches!(r, Some(Renderer::Worker(_)))) {
                queue_microtask(job);
            } else {
                on_next_frame(job);
            }
        }
    };
    Effect::new(move |_| {
        size.track();
        plot.track();
        outdated.set_value(true);
        if near.get_untracked() {
            queue_redraw();
        }
    });
    Effect::new(move |_| {
        if near.get() && outdated.get_value() {
            queue_redraw();
        }
    });
    // A printout shows every plot: those off screen are drawn at once. The
    // page prints as it stands when `beforeprint` returns, before the worker
    // could answer, so the page draws a copy of a worker's plot for it.
    let print_copy = StoredValue::new_local(None::<web_sys::HtmlCanvasElement>);
    let remove_print_copy = move || {
        if let Some(Some(copy)) = print_copy.try_update_value(Option::take) {
            copy.remove();
            if let Some(Some(canvas)) = canvas_ref.try_get_untracked() {
                let _ = canvas.remove_attribute("data-print-replaced");
            }
        }
    };
    let on_print = window_event_listener_untyped("beforeprint", move |_| {
        remove_print_copy();
        let on_worker = renderer.try_with_value(|r| matches!(r, Some(Renderer::Worker(_))));
        if on_worker == Some(true) {
            let (Some(Some((width, height))), Some(Some(canvas))) =
                (size.try_get_untracked(), canvas_ref.try_get_untracked())
            else {
                return;
            };
            let dpr = window().device_pixel_ratio();
            let copy = plot.with_untracked(|p| {
                p.as_ref()
                    .and_then(|p| draw_print_copy(&canvas, p, width, height, dpr))
            });
            if copy.is_some() {
                drawn(&canvas);
            }
            print_copy.set_value(copy);
        } else if outdated.try_get_value() == Some(true) {
            redraw();
        }
    });
    let after_print = window_event_listener_untyped("afterprint", move |_| remove_print_copy());
    on_cleanup(move || {
        on_print.remove();
        after_print.remove();
    });

    (canvas_ref, frame)
}

/// Draws `plot` on a new canvas put after `canvas`, which the printout
/// shows in its place (`data-print-replaced`, style/print.css).
fn draw_print_copy(
    canvas: &web_sys::HtmlCanvasElement,
    plot: &impacts_core::plot::Plot,
    css_width: f64,
    css_height: f64,
    dpr: f64,
) -> Option<web_sys::HtmlCanvasElement> {
    let copy: web_sys::HtmlCanvasElement = canvas
        .owner_document()?
        .create_element("canvas")
        .ok()?
        .dyn_into()
        .ok()?;
    copy.set_class_name("plot-print");
    let _ = copy.set_attribute("aria-hidden", "true");
    PlotCanvas::new(copy.clone())
        .ok()?
        .draw(plot, css_width, css_height, dpr);
    canvas.after_with_node_1(&copy).ok()?;
    let _ = canvas.set_attribute("data-print-replaced", "");
    Some(copy)
}

/// The two observers of a canvas, which share their way of being stopped.
enum Observer {
    Resize(web_sys::ResizeObserver),
    Intersection(web_sys::IntersectionObserver),
}

impl Observer {
    fn observe(&self, target: &web_sys::Element) {
        match self {
            Observer::Resize(o) => o.observe(target),
            Observer::Intersection(o) => o.observe(target),
        }
    }

    fn disconnect(&self) {
        match self {
            Observer::Resize(o) => o.disconnect(),
            Observer::Intersection(o) => o.disconnect(),
        }
    }
}

#[component]
pub fn PlotView(
    calc: &'static impacts_core::model::Calculator,
    plot_id: &'static str,
    outcome: Memo<Outcome>,
    fields: Fields,
) -> impl IntoView {
    let title = plot_title(calc, plot_id);
    let pins = use_pins();
    // A memo: a plot whose data did not change does not notify, so it is not redrawn.
    let plot = Memo::new(move |_| {
        outcome
            .with(|o| {
                o.computed()
                    .and_then(|c| c.plots.iter().find(|p| p.id == plot_id).cloned())
            })
            .map(|p| match pins {
                Some(pins) => pins.overlay(calc, fields, p),
                None => p,
            })
    });
    let has_plot = Memo::new(move |_| plot.with(Option::is_some));

    let (canvas_ref, frame) = live_canvas(plot_id, plot);

    let cursor_input = Memo::new(move |_| {
        plot.with(|p| p.as_ref().and_then(|p| p.cursor.as_ref().map(|c| c.input)))
    });
    // Writes a cursor position (SI) into the cursor's input, in its display
    // unit, to three significant digits: a drag is not more precise.
    let set_cursor = move |si: f64| {
        let Some(input_id) = cursor_input.get_untracked() else {
            return;
        };
        fields.write_si(input_id, si, 3);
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
            plot.with_untracked(|p| p.as_ref().and_then(|p| p.cursor.as_ref().map(|c| c.x))),
        ) else {
            return;
        };
        ev.prevent_default();
        set_cursor((x + step * (f.x_max() - f.x_min())).clamp(f.x_min(), f.x_max()));
    };

    view! {
        <figure class="plot" class:draggable=move || cursor_input.with(Option::is_some)>
            <figcaption>{title.clone()}</figcaption>
            <canvas
                node_ref=canvas_ref
                data-plot=plot_id
                role="img"
                aria-label=title.clone()
                tabindex=move || cursor_input.get().map(|_| "0")
                on:keydown=on_key
                on:pointerdown=move |ev| {
                    if cursor_input.with_untracked(Option::is_some) {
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
            <Player plot_id=plot_id plot=plot fields=fields/>
            <Show when=move || !has_plot.get()>
                <div class="plot-empty">{text(crate::present::key::PAGE_FIX_INPUTS)}</div>
            </Show>
            <PlotExport calc=calc plot_id=plot_id canvas=canvas_ref plot=plot/>
            <PinControls calc=calc plot_id=plot_id fields=fields/>
        </figure>
    }
}
