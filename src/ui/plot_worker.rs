//! Plots drawn in a worker, so that an input costs the page's main thread
//! the compute and the result rows but not the drawing and rasterising of
//! its plots (`plot_worker.js` says why and how the worker starts).
//!
//! The page hands a plot's `<canvas>` to the worker once
//! ([`RemotePlot::attach`]) and then sends each new plot as a
//! [`crate::draw::wire::Wire`]; the worker draws it with the same
//! [`PlotCanvas`] as the page would. Where a browser cannot draw a canvas
//! from a worker, or the machine has no core to spare for one,
//! `attach` says so and the page draws the plot itself.

use std::cell::{Cell, OnceCell, RefCell};
use std::rc::Rc;

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::draw::canvas::PlotCanvas;
use crate::draw::wire::{decode, encode, Wire};
use crate::i18n::{language, set_language, Lang};
use impacts_core::plot::Plot;

#[wasm_bindgen(module = "/src/ui/plot_worker.js")]
extern "C" {
    #[wasm_bindgen(js_name = startPlotWorker)]
    fn start_plot_worker(
        module: &JsValue,
        on_drawn: &Closure<dyn FnMut(u32, u32)>,
    ) -> Option<web_sys::Worker>;
}

/// What hears of a finished draw of one plot: the number of the request drawn.
type Listener = Box<dyn Fn(u32)>;

/// The page's side of the worker.
struct Host {
    worker: web_sys::Worker,
    next_id: Cell<u32>,
    listeners: Rc<RefCell<Vec<(u32, Listener)>>>,
    awaited: Rc<Awaited>,
    _on_drawn: Closure<dyn FnMut(u32, u32)>,
}

/// How many plots wait for the worker to draw them. While any do, the
/// document carries `data-plots-pending` (the tests wait for it to go, as
/// for `data-url-pending`).
#[derive(Default)]
struct Awaited(Cell<usize>);

impl Awaited {
    fn change(&self, by: isize) {
        let before = self.0.get();
        let after = before.saturating_add_signed(by);
        self.0.set(after);
        if (before == 0) != (after == 0) {
            if let Some(root) = leptos::prelude::document().document_element() {
                let _ = if after == 0 {
                    root.remove_attribute("data-plots-pending")
                } else {
                    root.set_attribute("data-plots-pending", "")
                };
            }
        }
    }
}

thread_local! {
    static HOST: OnceCell<Option<Rc<Host>>> = const { OnceCell::new() };
}

/// The worker, started with the first plot; `None` where plots are drawn on the page.
fn host() -> Option<Rc<Host>> {
    HOST.with(|host| host.get_or_init(start).clone())
}

fn start() -> Option<Rc<Host>> {
    let listeners = Rc::new(RefCell::new(Vec::<(u32, Listener)>::new()));
    let heard = Rc::clone(&listeners);
    let on_drawn = Closure::<dyn FnMut(u32, u32)>::new(move |id: u32, seq: u32| {
        if let Some((_, listener)) = heard.borrow().iter().find(|(i, _)| *i == id) {
            listener(seq);
        }
    });
    let worker = start_plot_worker(&wasm_bindgen::module(), &on_drawn)?;
    Some(Rc::new(Host {
        worker,
        next_id: Cell::new(0),
        listeners,
        awaited: Rc::new(Awaited::default()),
        _on_drawn: on_drawn,
    }))
}

/// A message of named values.
fn message(entries: &[(&str, &JsValue)]) -> js_sys::Object {
    let object = js_sys::Object::new();
    for (name, value) in entries {
        let _ = js_sys::Reflect::set(&object, &JsValue::from_str(name), value);
    }
    object
}

/// A plot canvas that the worker draws.
pub struct RemotePlot {
    host: Rc<Host>,
    id: u32,
    /// The number of the latest draw or blanking asked for.
    latest: Rc<Cell<u32>>,
    /// Whether the latest draw asked for is not done yet.
    waiting: Rc<Cell<bool>>,
}

impl RemotePlot {
    /// Hands `canvas` to the worker, which from now on draws it; `on_drawn`
    /// runs when the worker has drawn the latest plot sent (not one that a
    /// newer plot has since replaced). `None`, with the canvas untouched,
    /// where this browser cannot draw a canvas from a worker.
    pub fn attach(
        canvas: &web_sys::HtmlCanvasElement,
        on_drawn: impl Fn() + 'static,
    ) -> Option<RemotePlot> {
        let host = host()?;
        let offscreen = canvas.transfer_control_to_offscreen().ok()?;
        let id = host.next_id.get();
        host.next_id.set(id + 1);
        let latest = Rc::new(Cell::new(0));
        let waiting = Rc::new(Cell::new(false));
        let (current, done, awaited) = (
            Rc::clone(&latest),
            Rc::clone(&waiting),
            Rc::clone(&host.awaited),
        );
        host.listeners.borrow_mut().push((
            id,
            Box::new(move |seq| {
                if seq == current.get() && done.replace(false) {
                    awaited.change(-1);
                    on_drawn();
                }
            }),
        ));
        let attach = message(&[("id", &id.into()), ("canvas", &offscreen)]);
        if let Err(e) = host
            .worker
            .post_message_with_transfer(&attach, &js_sys::Array::of1(&offscreen))
        {
            leptos::logging::error!("plot worker: {e:?}");
        }
        Some(RemotePlot {
            host,
            id,
            latest,
            waiting,
        })
    }

    /// The number of a new request, which replaces any before it; `draws`
    /// if the worker is to answer it.
    fn next_request(&self, draws: bool) -> JsValue {
        self.latest.set(self.latest.get() + 1);
        if self.waiting.replace(draws) != draws {
            self.host.awaited.change(if draws { 1 } else { -1 });
        }
        self.latest.get().into()
    }

    /// Has `plot` drawn at `css_width` × `css_height` CSS pixels at `dpr`.
    pub fn draw(&self, plot: &Plot, css_width: f64, css_height: f64, dpr: f64) {
        let wire = encode(plot);
        let numbers = js_sys::Float64Array::from(wire.numbers.as_slice());
        let strings: js_sys::Array = wire.strings.iter().map(JsValue::from).collect();
        let request = message(&[
            ("id", &self.id.into()),
            ("seq", &self.next_request(true)),
            ("numbers", &numbers),
            ("strings", &strings),
            ("width", &css_width.into()),
            ("height", &css_height.into()),
            ("dpr", &dpr.into()),
            ("lang", &language().code().into()),
        ]);
        let _ = self
            .host
            .worker
            .post_message_with_transfer(&request, &js_sys::Array::of1(&numbers.buffer()));
    }

    /// Has the canvas blanked.
    pub fn clear(&self) {
        let request = message(&[
            ("id", &self.id.into()),
            ("seq", &self.next_request(false)),
            ("clear", &true.into()),
        ]);
        let _ = self.host.worker.post_message(&request);
    }
}

impl Drop for RemotePlot {
    fn drop(&mut self) {
        self.host
            .listeners
            .borrow_mut()
            .retain(|(id, _)| *id != self.id);
        if self.waiting.get() {
            self.host.awaited.change(-1);
        }
        let _ = self
            .host
            .worker
            .post_message(&message(&[("id", &self.id.into()), ("drop", &true.into())]));
    }
}

// The worker's side: plot_worker.js calls these on its own instance of the module.

thread_local! {
    /// The worker's canvases by id: a page has a few.
    static CANVASES: RefCell<Vec<(u32, PlotCanvas)>> = const { RefCell::new(Vec::new()) };
}

/// Runs `f` on canvas `id`, if the worker has it.
fn with_canvas<T>(id: u32, f: impl FnOnce(&mut PlotCanvas) -> T) -> Option<T> {
    CANVASES.with(|c| {
        c.borrow_mut()
            .iter_mut()
            .find(|(i, _)| *i == id)
            .map(|(_, canvas)| f(canvas))
    })
}

/// Takes over the page's canvas `id`, transferred as an `OffscreenCanvas`.
#[wasm_bindgen]
pub fn plot_worker_attach(id: u32, canvas: JsValue) {
    match PlotCanvas::new(canvas.unchecked_into()) {
        Ok(plot_canvas) => CANVASES.with(|c| c.borrow_mut().push((id, plot_canvas))),
        Err(e) => leptos::logging::error!("plot worker, canvas {id}: {e}"),
    }
}

/// Draws the plot that `numbers` and `strings` encode on canvas `id`, in
/// the page's language `lang`; false if there is no such canvas or plot.
#[wasm_bindgen]
pub fn plot_worker_draw(
    id: u32,
    numbers: Vec<f64>,
    strings: Vec<String>,
    css_width: f64,
    css_height: f64,
    dpr: f64,
    lang: &str,
) -> bool {
    let Some(plot) = decode(&Wire { numbers, strings }) else {
        leptos::logging::error!("plot worker, canvas {id}: not a plot");
        return false;
    };
    if let Some(lang) = Lang::from_code(lang) {
        set_language(lang);
    }
    with_canvas(id, |canvas| canvas.draw(&plot, css_width, css_height, dpr)).is_some()
}

/// Blanks canvas `id`.
#[wasm_bindgen]
pub fn plot_worker_clear(id: u32) {
    with_canvas(id, PlotCanvas::clear);
}

/// Forgets canvas `id`, whose page has gone.
#[wasm_bindgen]
pub fn plot_worker_drop(id: u32) {
    CANVASES.with(|c| c.borrow_mut().retain(|(i, _)| *i != id));
}
