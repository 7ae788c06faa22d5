//! One animation frame for all the drawing that a change causes: work queued
//! here runs together, once, before the next paint, however many reactive
//! updates asked for it in between. Only the drawing before the reader first
//! types, clicks or presses a key (the page's first drawing) is spread over
//! frames, a few milliseconds of it in each: the plots appear one after
//! another, not in one long task; everything a reader changes is drawn in
//! one frame.

use std::cell::{Cell, RefCell};

use leptos::ev;
use leptos::prelude::{request_animation_frame, window_event_listener};

type Job = Box<dyn FnOnce()>;

thread_local! {
    static JOBS: RefCell<Vec<Job>> = const { RefCell::new(Vec::new()) };
    /// Until the reader first interacts with the page.
    static FIRST_DRAWING: Cell<bool> = const { Cell::new(true) };
    static WATCHING: Cell<bool> = const { Cell::new(false) };
}

/// How long a frame of the first drawing runs jobs before it leaves the rest
/// to the next frame, in milliseconds.
const FIRST_DRAWING_SLICE_MS: f64 = 8.0;

/// Runs `job` in the next animation frame, after the jobs queued before it.
/// Callers keep their own "already queued" flag so a job is queued once.
pub fn on_next_frame(job: impl FnOnce() + 'static) {
    if !WATCHING.with(|w| w.replace(true)) {
        fn interacted() {
            FIRST_DRAWING.with(|first| first.set(false));
        }
        // Heard at the window, before the effects of the event queue any drawing
        // (a handle left alone keeps its listener).
        let _ = window_event_listener(ev::pointerdown, |_| interacted());
        let _ = window_event_listener(ev::keydown, |_| interacted());
        let _ = window_event_listener(ev::input, |_| interacted());
    }
    let first = JOBS.with(|jobs| {
        let mut jobs = jobs.borrow_mut();
        jobs.push(Box::new(job));
        jobs.len() == 1
    });
    if first {
        request_animation_frame(run_jobs);
    }
}

fn run_jobs() {
    let started = now();
    // Taken first, so that a job queueing another one gets the next frame.
    let jobs = JOBS.with(|jobs| std::mem::take(&mut *jobs.borrow_mut()));
    let sliced = FIRST_DRAWING.with(Cell::get);
    let mut jobs = jobs.into_iter();
    for job in jobs.by_ref() {
        job();
        if sliced && now() - started > FIRST_DRAWING_SLICE_MS {
            break;
        }
    }
    let left: Vec<Job> = jobs.collect();
    if !left.is_empty() {
        // Before the jobs queued meanwhile, in the next frame.
        let frame_asked = JOBS.with(|queued| {
            let mut queued = queued.borrow_mut();
            let later = std::mem::replace(&mut *queued, left);
            let asked = !later.is_empty();
            queued.extend(later);
            asked
        });
        if !frame_asked {
            request_animation_frame(run_jobs);
        }
    }
    // The frame's work, for the benchmark (tools/bench.mjs): when it began and ended.
    let window = leptos::prelude::window();
    for (name, time) in [
        ("__impactsFrameStart", started),
        ("__impactsFrameEnd", now()),
    ] {
        let _ = js_sys::Reflect::set(&window, &name.into(), &time.into());
    }
}

fn now() -> f64 {
    leptos::prelude::window()
        .performance()
        .map_or(0.0, |p| p.now())
}
