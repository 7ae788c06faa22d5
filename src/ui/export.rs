//! Export: a plot as PNG (its canvas, at device resolution) and its data as
//! CSV; the results, with the inputs that produced them, as plain text or a
//! Markdown table for the clipboard.

use leptos::html::Canvas;
use leptos::prelude::*;
use wasm_bindgen::JsCast;

use crate::form::{is_active, FieldState, Outcome};
use crate::i18n::{lookup, t};
use crate::model::{Calculator, InputKind, OutValue, OutputKind};
use crate::plot::Plot;
use crate::ui::page::Fields;
use crate::ui::share::copy_text;
use crate::units::{format_sig, has_explicit_unit};

/// Significant digits of exported results (as on the page).
const DIGITS: usize = 4;

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// An axis as a column heading in SI units: `t [s]`, or the bare symbol of a ratio.
fn axis_heading(a: &crate::plot::Axis) -> String {
    let unit = a.quantity.si_unit().symbol;
    if unit.is_empty() {
        a.symbol.to_string()
    } else {
        format!("{} [{unit}]", a.symbol)
    }
}

/// The plot's points as CSV in SI units: one row per point, the curve's name
/// first; the header names each axis's quantity and its SI unit, e.g.
/// `curve,t [s],F [N]`. Marked points follow as `marker: <label>` rows.
pub fn plot_csv(plot: &Plot) -> String {
    let mut out = format!(
        "{},{},{}\n",
        csv_field(&t("export.csv_curve")),
        csv_field(&axis_heading(&plot.x)),
        csv_field(&axis_heading(&plot.y))
    );
    for series in &plot.series {
        let name = csv_field(&t(&series.label));
        for (x, y) in &series.points {
            out.push_str(&format!("{name},{x},{y}\n"));
        }
    }
    for marker in &plot.markers {
        let name = csv_field(&format!("{}: {}", t("export.csv_marker"), t(&marker.label)));
        out.push_str(&format!("{name},{},{}\n", marker.x, marker.y));
    }
    out
}

/// An input's value as the reader gave it, with its unit.
fn input_text(calc: &Calculator, input: &crate::model::Input, state: &FieldState) -> String {
    match &input.kind {
        InputKind::Choice { .. } => lookup(&format!("{}.opt.{}.{}", calc.id, input.id, state.text))
            .map_or_else(|| state.text.clone(), str::to_string),
        InputKind::Text { .. } => state.text.trim().to_string(),
        InputKind::Number { .. } if state.massive => "∞".to_string(),
        InputKind::Number { .. } | InputKind::List { .. } => {
            let text = state.text.trim();
            if has_explicit_unit(text) || state.unit.is_empty() {
                text.to_string()
            } else {
                format!("{text} {}", state.unit)
            }
        }
    }
}

fn output_text(calc: &Calculator, kind: OutputKind, value: &OutValue) -> String {
    let number = |q: crate::units::Quantity, unit: &str, v: f64| {
        format_sig(q.unit_or_si(unit).from_si(v), DIGITS)
    };
    match (kind, value) {
        (OutputKind::Number { quantity, unit }, OutValue::Number(v)) => format!(
            "{} {}",
            number(quantity, unit, *v),
            quantity.unit_or_si(unit).symbol
        )
        .trim_end()
        .to_string(),
        (OutputKind::List { quantity, unit }, OutValue::List(vs)) => {
            let values: Vec<String> = vs.iter().map(|v| number(quantity, unit, *v)).collect();
            format!("{} {}", values.join(", "), quantity.unit_or_si(unit).symbol)
                .trim_end()
                .to_string()
        }
        (_, OutValue::Word(w)) => lookup(&format!("{}.val.{w}", calc.id))
            .unwrap_or(w)
            .to_string(),
        (_, OutValue::Bool(b)) => t(if *b { "page.yes" } else { "page.no" }),
        (_, OutValue::Number(v)) => format_sig(*v, DIGITS),
        (_, OutValue::List(vs)) => vs
            .iter()
            .map(|v| format_sig(*v, DIGITS))
            .collect::<Vec<_>>()
            .join(", "),
        (_, OutValue::Text(text)) => text.clone(),
        (_, OutValue::Table(rows)) => rows
            .iter()
            .map(|row| row.join(" "))
            .collect::<Vec<_>>()
            .join("; "),
        (_, OutValue::Absent) => t("page.no_result"),
    }
}

/// (symbol, name, value) rows of the active inputs and of the computed results.
type Rows = Vec<(&'static str, String, String)>;

fn table_rows(calc: &Calculator, states: &[FieldState], outcome: &Outcome) -> Option<(Rows, Rows)> {
    let computed = outcome.computed()?;
    let inputs = calc
        .inputs
        .iter()
        .zip(states)
        .filter(|(input, _)| is_active(calc, input, states))
        .map(|(input, state)| {
            (
                input.symbol,
                t(&format!("{}.in.{}", calc.id, input.id)),
                input_text(calc, input, state),
            )
        })
        .collect();
    let results = calc
        .outputs
        .iter()
        .filter_map(|output| {
            computed.value(output.id).map(|v| {
                (
                    output.symbol,
                    t(&format!("{}.out.{}", calc.id, output.id)),
                    output_text(calc, output.kind, v),
                )
            })
        })
        .collect();
    Some((inputs, results))
}

/// The results with their inputs as aligned plain text, ending with the link.
pub fn results_text(
    calc: &Calculator,
    states: &[FieldState],
    outcome: &Outcome,
    link: &str,
) -> Option<String> {
    let (inputs, results) = table_rows(calc, states, outcome)?;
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
        t(&format!("{}.title", calc.id)),
        block(t("page.inputs"), &inputs),
        block(t("page.results"), &results)
    ))
}

fn md_cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// The results with their inputs as two Markdown tables under a linked title.
pub fn results_markdown(
    calc: &Calculator,
    states: &[FieldState],
    outcome: &Outcome,
    link: &str,
) -> Option<String> {
    let (inputs, results) = table_rows(calc, states, outcome)?;
    let table = |head: String, rows: &Rows| {
        let body: Vec<String> = rows
            .iter()
            .map(|(s, n, v)| format!("| {} | {} | {} |", md_cell(s), md_cell(n), md_cell(v)))
            .collect();
        format!(
            "| | {head} | {} |\n|---|---|--:|\n{}\n",
            t("export.value"),
            body.join("\n")
        )
    };
    Some(format!(
        "**[{}]({link})**\n\n{}\n{}",
        md_cell(&t(&format!("{}.title", calc.id))),
        table(t("page.inputs"), &inputs),
        table(t("page.results"), &results)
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
    view! {
        <div class="plot-export" role="group" aria-label=format!("{}: {}", t("export.plot_group"), t(&format!("{}.plot.{plot_id}", calc.id)))>
            <button
                type="button"
                class="secondary plot-table-toggle"
                data-plot-table-toggle=plot_id
                aria-expanded=move || table_shown.get().to_string()
                aria-controls=table_id.clone()
                on:click=move |_| table_shown.update(|s| *s = !*s)
            >
                {t("export.table")}
            </button>
            <button type="button" class="secondary" data-export-png=plot_id disabled=missing on:click=save_png>
                {t("export.png")}
            </button>
            <button type="button" class="secondary" data-export-csv=plot_id disabled=missing on:click=save_csv>
                {t("export.csv")}
            </button>
        </div>
        <div id=table_id class="plot-table" hidden=move || !table_shown.get()>
            {move || table_shown.get().then(|| plot.with(|p| p.as_ref().map(|p| data_table(t(&format!("{}.plot.{plot_id}", calc.id)), p))))}
        </div>
    }
}

/// Rows of the data table per curve: enough to read the shape, not every sample.
const TABLE_ROWS: usize = 21;

/// The plot's data as a table (the text alternative of the canvas), in SI units.
fn data_table(title: String, plot: &Plot) -> impl IntoView {
    let number = |v: f64| format_sig(v, DIGITS);
    let rows: Vec<(String, String, String)> = plot
        .series
        .iter()
        .flat_map(|series| {
            let n = series.points.len();
            let step = n.div_ceil(TABLE_ROWS).max(1);
            let name = t(&series.label);
            series
                .points
                .iter()
                .enumerate()
                .filter(move |(i, _)| i % step == 0 || *i + 1 == n)
                .map(move |(_, (x, y))| (name.clone(), number(*x), number(*y)))
        })
        .chain(plot.markers.iter().map(|m| {
            (
                format!("{}: {}", t("export.csv_marker"), t(&m.label)),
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
                    <th scope="col">{t("export.csv_curve")}</th>
                    <th scope="col">{axis_heading(&plot.x)}</th>
                    <th scope="col">{axis_heading(&plot.y)}</th>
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
        let link = crate::ui::current_href();
        let states = fields.states();
        let text = outcome.with(|o| match format {
            "markdown" => results_markdown(calc, &states, o, &link),
            _ => results_text(calc, &states, o, &link),
        });
        let Some(text) = text else {
            return;
        };
        leptos::task::spawn_local(async move {
            if copy_text(&text).await {
                done.set(format);
                set_timeout(move || done.set(""), std::time::Duration::from_millis(1500));
            }
        });
    };
    let invalid = move || outcome.with(|o| o.computed().is_none());
    let label = move |format: &'static str, key: &'static str| {
        move || {
            if done.get() == format {
                t("share.copied")
            } else {
                t(key)
            }
        }
    };
    view! {
        <div class="results-copy" role="group" aria-label=t("export.results_group")>
            <button type="button" class="secondary" data-copy-results="text" disabled=invalid on:click=move |_| copy("text")>
                {label("text", "export.copy_text")}
            </button>
            <button type="button" class="secondary" data-copy-results="markdown" disabled=invalid on:click=move |_| copy("markdown")>
                {label("markdown", "export.copy_markdown")}
            </button>
        </div>
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form::evaluate;
    use crate::plot::{Axis, Marker, Series};
    use crate::units::Quantity;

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

    fn restitution(hf: &str) -> (&'static Calculator, Vec<FieldState>, Outcome) {
        let calc = crate::calculators::find("restitution").expect("restitution calculator");
        let mut states: Vec<FieldState> = calc.inputs.iter().map(FieldState::default_for).collect();
        let n = calc.inputs.iter().position(|i| i.id == "hf").unwrap();
        states[n].text = hf.to_string();
        let outcome = evaluate(calc, &states);
        (calc, states, outcome)
    }

    #[test]
    fn results_as_text_list_inputs_and_results_with_units() {
        let (calc, states, outcome) = restitution("0.25");
        let text =
            results_text(calc, &states, &outcome, "https://x/?c=restitution&hf=0.25").unwrap();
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
        let (calc, states, outcome) = restitution("0.25");
        let md = results_markdown(calc, &states, &outcome, "https://x/").unwrap();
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
        let (calc, states, outcome) = restitution("abc");
        assert!(results_text(calc, &states, &outcome, "").is_none());
        assert!(results_markdown(calc, &states, &outcome, "").is_none());
    }
}
