//! A play/pause control for a plot that carries an [`Animation`]: it runs the
//! plot's time input forward once per display frame (requestAnimationFrame)
//! and stops at the end of the window. A plain button, so Space and Enter work.

use leptos::prelude::*;

use crate::present::text;
use crate::ui::state::Fields;
use impacts_core::plot::{Animation, Plot};

fn now_seconds() -> f64 {
    window().performance().map_or(0.0, |p| p.now() / 1000.0)
}

/// One frame: moves the time on from where the run started and asks for the
/// next frame until the end is reached or the user pauses.
fn frame(fields: Fields, playing: RwSignal<bool>, animation: Animation, started: (f64, f64)) {
    if !playing.try_get_untracked().unwrap_or(false) {
        return;
    }
    let (wall0, t0) = started;
    let rate = (animation.to - animation.from) / animation.duration.max(1e-3);
    let t = t0 + (now_seconds() - wall0) * rate;
    if t >= animation.to {
        fields.write_si(animation.input, animation.to, 4);
        playing.set(false);
        return;
    }
    fields.write_si(animation.input, t, 4);
    request_animation_frame(move || frame(fields, playing, animation, started));
}

#[component]
pub fn Player(plot_id: &'static str, plot: Memo<Option<Plot>>, fields: Fields) -> impl IntoView {
    let animation = move || plot.with(|p| p.as_ref().and_then(|p| p.animation.clone()));
    let playing = RwSignal::new(false);
    on_cleanup(move || playing.set(false));
    let toggle = move |_| {
        if playing.get_untracked() {
            playing.set(false);
            return;
        }
        let Some(a) = plot.with_untracked(|p| p.as_ref().and_then(|p| p.animation.clone())) else {
            return;
        };
        // At (or past) the end, play again from the start.
        let start = if a.at >= a.to || a.at < a.from {
            a.from
        } else {
            a.at
        };
        playing.set(true);
        let started = (now_seconds(), start);
        request_animation_frame(move || frame(fields, playing, a, started));
    };
    view! {
        <Show when=move || animation().is_some()>
            <div class="player">
                <button
                    type="button"
                    class="secondary"
                    data-play=plot_id
                    aria-pressed=move || playing.get().to_string()
                    on:click=toggle
                >
                    {move || if playing.get() { text(key::PAGE_PAUSE) } else { text(key::PAGE_PLAY) }}
                </button>
            </div>
        </Show>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PAGE_PAUSE = "page.pause",
        PAGE_PLAY = "page.play",
    }
}
