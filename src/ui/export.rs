//! Export: a plot as PNG (its canvas, at device resolution) and its data as
//! CSV; the results, with the inputs that produced them, as plain text or a
//! Markdown table for the clipboard.

use leptos::html::Canvas;
use leptos::prelude::*;
use wasm_bindgen::JsCast;

use impacts_core::form::{is_active, FieldState, Outcome};
use impacts_core::model::Calculator;
use impacts_core::plot::Plot;

use crate::present::{
    csv_separator, data_number, input_name, input_value, label, number, output_name,
    output_with_unit, plot_title, si_heading, text, title, DIGITS,
};
use impacts_core::message::Key;

use crate::ui::clipboard::copy_text;
use crate::ui::state::{current_href, Fields};

/// A CSV field, quoted where it holds the separator, a quote or a line break.
fn csv_field(text: &str) -> String {
    if text.contains([csv_separator(), '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The plot's points as CSV in SI units: one row per point, the curve's name
/// first; the header names each axis's quantity and its SI unit, e.g.
/// `curve,t [s],F [N]`. Marked points follow as `marker: <label>` rows.
/// Where the decimal mark is a comma, the fields are separated by `;`.
pub fn plot_csv(plot: &Plot) -> String {
    let sep = csv_separator();
    let row = |name: &str, x: String, y: String| format!("{}{sep}{x}{sep}{y}\n", csv_field(name));
    let mut out = row(
        &text(key::EXPORT_CSV_CURVE),
        csv_field(&si_heading(plot.x.symbol, plot.x.quantity)),
        csv_field(&si_heading(plot.y.symbol, plot.y.quantity)),
    );
    for series in &plot.series {
        let name = label(&series.label);
        for (x, y) in &series.points {
            out.push_str(&row(&name, data_number(*x), data_number(*y)));
        }
    }
    for marker in &plot.markers {
        let name = format!("{}: {}", text(key::EXPORT_CSV_MARKER), label(&marker.label));
        out.push_str(&row(&name, data_number(marker.x), data_number(marker.y)));
    }
    out
}

/// (symbol, name, value) rows of the active inputs and of the computed results.
type Rows = Vec<(&'static str, String, String)>;

/// What copies say of a page.
pub struct PageNow<'a> {
    pub calc: &'a Calculator,
    pub states: &'a [FieldState],
    /// The unit each result is shown in, in the outputs' order.
    pub units: &'a [&'static str],
    pub outcome: &'a Outcome,
}

fn table_rows(page: &PageNow) -> Option<(Rows, Rows)> {
    let PageNow {
        calc,
        states,
        units,
        outcome,
    } = *page;
    let computed = outcome.computed()?;
    let inputs = calc
        .inputs
        .iter()
        .zip(states)
        .filter(|(input, _)| is_active(calc, input, states))
        .map(|(input, state)| {
            (
                input.symbol,
                input_name(calc, input),
                input_value(calc, input, state),
            )
        })
        .collect();
    let results = calc
        .outputs
        .iter()
        .zip(units)
        .filter_map(|(output, unit)| {
            computed.value(output.id).map(|v| {
                (
                    output.symbol,
                    output_name(calc, output),
                    output_with_unit(calc, output, v, unit),
                )
            })
        })
        .collect();
    Some((inputs, results))
}

/// The results with their inputs as aligned plain text, ending with the link.
pub fn results_text(page: &PageNow, link: &str) -> Option<String> {
    let (inputs, results) = table_rows(page)?;
    let width = |rows: &Rows, f: fn(&(&'static str, String, String)) -> usize| {
        rows.iter().map(f).max().unwrap_or(0)
    };
    let all: Rows = inputs.iter().chain(&results).cloned().collect();
    let (ws, wn) = (
        width(&all, |r| r.0.chars().count()),
        width(&all, |r| r.1.chars().count()),
    );
    let block = |title: String, rows: &Rows| {
        let lines: Vec<String> = rows
            .iter()
            .map(|(s, n, v)| format!("  {s:<ws$}  {n:<wn$}  {v}").trim_end().to_string())
            .collect();
        format!("{title}\n{}\n", lines.join("\n"))
    };
    Some(format!(
        "{}\n\n{}\n{}\n{link}\n",
        title(page.calc),
        block(text(crate::present::key::PAGE_INPUTS), &inputs),
        block(text(crate::present::key::PAGE_RESULTS), &results)
    ))
}

fn md_cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// The results with their inputs as two Markdown tables under a linked title.
pub fn results_markdown(page: &PageNow, link: &str) -> Option<String> {
    let (inputs, results) = table_rows(page)?;
    let table = |head: String, rows: &Rows| {
        let body: Vec<String> = rows
            .iter()
            .map(|(s, n, v)| format!("| {} | {} | {} |", md_cell(s), md_cell(n), md_cell(v)))
            .collect();
        format!(
            "| | {head} | {} |\n|---|---|--:|\n{}\n",
            text(key::EXPORT_VALUE),
            body.join("\n")
        )
    };
    Some(format!(
        "**[{}]({link})**\n\n{}\n{}",
        md_cell(&title(page.calc)),
        table(text(crate::present::key::PAGE_INPUTS), &inputs),
        table(text(crate::present::key::PAGE_RESULTS), &results)
    ))
}

/// Saves `href` (a data URL) as a file named `name`.
fn download(href: &str, name: &str) {
    let document = document();
    let Ok(link) = document.create_element("a") else {
        return;
    };
    let Ok(link) = link.dyn_into::<web_sys::HtmlAnchorElement>() else {
        return;
    };
    link.set_href(href);
    link.set_download(name);
    if let Some(body) = document.body() {
        let _ = body.append_child(&link);
        link.click();
        link.remove();
    }
}

/// Saves `csv` as a file named `name`, readable by spreadsheets.
pub fn save_csv(csv: &str, name: &str) {
    let data = js_sys::encode_uri_component(&format!("\u{feff}{csv}"));
    download(&format!("data:text/csv;charset=utf-8,{data}"), name);
}

/// PNG and CSV buttons under a plot.
#[component]
pub fn PlotExport(
    calc: &'static Calculator,
    plot_id: &'static str,
    canvas: NodeRef<Canvas>,
    plot: Memo<Option<Plot>>,
) -> impl IntoView {
    let name = format!("{}-{plot_id}", calc.id);
    let png_name = format!("{name}.png");
    let csv_name = format!("{name}.csv");
    let save_png = move |_| {
        if let Some(url) = canvas
            .get()
            .and_then(|c| c.to_data_url_with_type("image/png").ok())
        {
            download(&url, &png_name);
        }
    };
    let save_csv = move |_| {
        if let Some(csv) = plot.with(|p| p.as_ref().map(plot_csv)) {
            // A byte-order mark lets spreadsheets read the symbols (t, ω, ²) as UTF-8.
            let data = js_sys::encode_uri_component(&format!("\u{feff}{csv}"));
            download(&format!("data:text/csv;charset=utf-8,{data}"), &csv_name);
        }
    };
    let missing = move || plot.with(Option::is_none);
    let table_shown = RwSignal::new(false);
    let table_id = format!("table-{name}");
    // Longer than its box, the table scrolls, and is then a stop of the Tab key.
    let table_box = NodeRef::<leptos::html::Div>::new();
    crate::ui::scrollable::keyboard_scrollable(table_box, Some(plot_title(calc, plot_id)));
    view! {
        <div class="plot-export" role="group" aria-label=format!("{}: {}", text(key::EXPORT_PLOT_GROUP), plot_title(calc, plot_id))>
            <button
                type="button"
                class="secondary plot-table-toggle"
                data-plot-table-toggle=plot_id
                aria-expanded=move || table_shown.get().to_string()
                aria-controls=table_id.clone()
                on:click=move |_| table_shown.update(|s| *s = !*s)
            >
                {text(key::EXPORT_TABLE)}
            </button>
            <button type="button" class="secondary" data-export-png=plot_id disabled=missing on:click=save_png>
                {text(key::EXPORT_PNG)}
            </button>
            <button type="button" class="secondary" data-export-csv=plot_id disabled=missing on:click=save_csv>
                {text(crate::present::key::EXPORT_CSV)}
            </button>
        </div>
        <div id=table_id class="plot-table" node_ref=table_box hidden=move || !table_shown.get()>
            {move || table_shown.get().then(|| plot.with(|p| p.as_ref().map(|p| data_table(plot_title(calc, plot_id), p))))}
        </div>
    }
}

/// Rows of the data table per curve: enough to read the shape, not every sample.
const TABLE_ROWS: usize = 21;

/// The plot's data as a table (the text alternative of the canvas), in SI units.
fn data_table(title: String, plot: &Plot) -> impl IntoView {
    let number = |v: f64| number(v, DIGITS);
    let rows: Vec<(String, String, String)> = plot
        .series
        .iter()
        .flat_map(|series| {
            let n = series.points.len();
            let step = n.div_ceil(TABLE_ROWS).max(1);
            let name = label(&series.label);
            series
                .points
                .iter()
                .enumerate()
                .filter(move |(i, _)| i % step == 0 || *i + 1 == n)
                .map(move |(_, (x, y))| (name.clone(), number(*x), number(*y)))
        })
        .chain(plot.markers.iter().map(|m| {
            (
                format!("{}: {}", text(key::EXPORT_CSV_MARKER), label(&m.label)),
                number(m.x),
                number(m.y),
            )
        }))
        .collect();
    view! {
        <table data-plot-table=plot.id>
            <caption>{title}</caption>
            <thead>
                <tr>
                    <th scope="col">{text(key::EXPORT_CSV_CURVE)}</th>
                    <th scope="col">{si_heading(plot.x.symbol, plot.x.quantity)}</th>
                    <th scope="col">{si_heading(plot.y.symbol, plot.y.quantity)}</th>
                </tr>
            </thead>
            <tbody>
                {rows
                    .into_iter()
                    .map(|(name, x, y)| view! { <tr><td>{name}</td><td>{x}</td><td>{y}</td></tr> })
                    .collect_view()}
            </tbody>
        </table>
    }
}

/// Buttons that copy the results, with their inputs, as text or Markdown.
#[component]
pub fn ResultsCopy(
    calc: &'static Calculator,
    outcome: Memo<Outcome>,
    fields: Fields,
) -> impl IntoView {
    let done = RwSignal::new("");
    let copy = move |format: &'static str| {
        let link = current_href();
        let states = fields.states();
        let units = fields.output_units_now();
        let copy = outcome.with(|outcome| {
            let page = PageNow {
                calc,
                states: &states,
                units: &units,
                outcome,
            };
            match format {
                "markdown" => results_markdown(&page, &link),
                _ => results_text(&page, &link),
            }
        });
        let Some(copy) = copy else {
            return;
        };
        leptos::task::spawn_local(async move {
            if copy_text(&copy).await {
                done.set(format);
                set_timeout(move || done.set(""), std::time::Duration::from_millis(1500));
            }
        });
    };
    let invalid = move || outcome.with(|o| o.computed().is_none());
    let label = move |format: &'static str, key: Key| {
        move || {
            if done.get() == format {
                text(crate::present::key::SHARE_COPIED)
            } else {
                text(key)
            }
        }
    };
    view! {
        <div class="results-copy" role="group" aria-label=text(key::EXPORT_RESULTS_GROUP)>
            <button type="button" class="secondary" data-copy-results="text" disabled=invalid on:click=move |_| copy("text")>
                {label("text", key::EXPORT_COPY_TEXT)}
            </button>
            <button type="button" class="secondary" data-copy-results="markdown" disabled=invalid on:click=move |_| copy("markdown")>
                {label("markdown", key::EXPORT_COPY_MARKDOWN)}
            </button>
        </div>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        EXPORT_COPY_MARKDOWN = "export.copy_markdown",
        EXPORT_COPY_TEXT = "export.copy_text",
        EXPORT_CSV_CURVE = "export.csv_curve",
        EXPORT_CSV_MARKER = "export.csv_marker",
        EXPORT_PLOT_GROUP = "export.plot_group",
        EXPORT_PNG = "export.png",
        EXPORT_RESULTS_GROUP = "export.results_group",
        EXPORT_TABLE = "export.table",
        EXPORT_VALUE = "export.value",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use impacts_core::form::evaluate;
    use impacts_core::plot::{Axis, Marker, Series};
    use impacts_core::units::Quantity;

    #[test]
    fn csv_names_quantities_and_si_units_and_quotes_labels() {
        let plot = Plot {
            series: vec![Series::new(
                "F(x), loading",
                vec![(0.0, 0.0), (0.001, 500.0)],
                0,
            )],
            markers: vec![Marker {
                x: 0.001,
                y: 500.0,
                label: "stop".into(),
            }],
            ..Plot::new(
                "force",
                Axis::new("x", Quantity::Length).unit("mm"),
                Axis::new("F", Quantity::Force),
            )
        };
        let csv = plot_csv(&plot);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "curve,x [m],F [N]");
        assert_eq!(lines[1], "\"F(x), loading\",0,0");
        assert_eq!(lines[2], "\"F(x), loading\",0.001,500");
        assert_eq!(lines[3], "marker: stop,0.001,500");
        assert_eq!(lines.len(), 4);
    }

    fn restitution(
        hf: &str,
    ) -> (
        &'static Calculator,
        Vec<FieldState>,
        Vec<&'static str>,
        Outcome,
    ) {
        let calc = impacts_core::calculators::find("restitution").expect("restitution calculator");
        let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
        let n = calc.inputs.iter().position(|i| i.id == "hf").unwrap();
        states[n].text = hf.to_string();
        let outcome = evaluate(calc, &states);
        let units = calc.outputs.iter().map(|o| o.default_unit()).collect();
        (calc, states, units, outcome)
    }

    fn page<'a>(
        (calc, states, units, outcome): &'a (
            &'static Calculator,
            Vec<FieldState>,
            Vec<&'static str>,
            Outcome,
        ),
    ) -> PageNow<'a> {
        PageNow {
            calc,
            states,
            units,
            outcome,
        }
    }

    #[test]
    fn results_as_text_list_inputs_and_results_with_units() {
        let state = restitution("0.25");
        let text = results_text(&page(&state), "https://x/?c=restitution&hf=0.25").unwrap();
        assert!(
            text.starts_with("Coefficient of restitution from a drop test\n"),
            "{text}"
        );
        assert!(text.contains("Inputs\n"), "{text}");
        assert!(
            text.lines()
                .any(|l| l.contains("h_f") && l.trim_end().ends_with("0.25 m")),
            "{text}"
        );
        assert!(
            text.lines()
                .any(|l| l.trim_start().starts_with("e ") && l.trim_end().ends_with("0.5000")),
            "{text}"
        );
        assert!(
            text.lines()
                .any(|l| l.contains("W/E_kin,0") && l.trim_end().ends_with("75.00 %")),
            "{text}"
        );
        assert!(text
            .trim_end()
            .ends_with("https://x/?c=restitution&hf=0.25"));
    }

    #[test]
    fn results_as_markdown_are_two_tables() {
        let state = restitution("0.25");
        let md = results_markdown(&page(&state), "https://x/").unwrap();
        assert!(
            md.starts_with("**[Coefficient of restitution from a drop test](https://x/)**"),
            "{md}"
        );
        assert_eq!(md.matches("|---|---|--:|").count(), 2, "{md}");
        assert!(md.contains("| h_f | "), "{md}");
        assert!(md.contains("| 75.00 % |"), "{md}");
    }

    #[test]
    fn nothing_to_copy_while_inputs_are_invalid() {
        let state = restitution("abc");
        assert!(results_text(&page(&state), "").is_none());
        assert!(results_markdown(&page(&state), "").is_none());
    }
}
