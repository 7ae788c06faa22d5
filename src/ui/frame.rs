//! One animation frame for all the drawing that a change causes: work queued
//! here runs together, once, before the next paint, however many reactive
//! updates asked for it in between.

use std::cell::RefCell;

use leptos::prelude::request_animation_frame;

type Job = Box<dyn FnOnce()>;

thread_local! {
    static JOBS: RefCell<Vec<Job>> = const { RefCell::new(Vec::new()) };
}

/// Runs `job` in the next animation frame, after the jobs queued before it.
/// Callers keep their own "already queued" flag so a job is queued once.
pub fn on_next_frame(job: impl FnOnce() + 'static) {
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
    for job in jobs {
        job();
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
