fn main() {
    console_error_panic_hook::set_once();
    // The plot worker (src/ui/plot_worker.js) runs this module too, with no page to show.
    if web_sys::window().is_none() {
        return;
    }
    leptos::mount::mount_to_body(impacts::ui::App);
    // The page shell painted before the wasm ran (tools/shell.mjs, id "shell") goes in the task
    // that mounted the app: no frame shows both.
    if let Some(shell) = leptos::prelude::document().get_element_by_id("shell") {
        shell.remove();
    }
}
