//! A row editor for a list-like text field: one row per entry, one box per
//! column, buttons to add and remove rows. It edits the field's text itself
//! (entries separated by `,`, cells by `:`), so the URL and validation follow
//! whatever the rows say. Any list-like input can use it; a one-column
//! editor suits a plain comma-separated list.

use leptos::prelude::*;

use crate::present::{text, text_with};
use impacts_core::form::FieldState;

/// The cells of entry `row` of `text`, padded to `width`.
fn cells(text: &str, row: usize, width: usize) -> Vec<String> {
    let entry = text.split(',').nth(row).unwrap_or("");
    let mut out: Vec<String> = if width == 1 {
        vec![entry.trim().to_string()]
    } else {
        entry
            .splitn(width, ':')
            .map(|c| c.trim().to_string())
            .collect()
    };
    out.resize(width, String::new());
    out
}

/// `text` with cell (`row`, `column`) set to `value`.
fn with_cell(text: &str, row: usize, column: usize, width: usize, value: &str) -> String {
    let rows = text.split(',').count();
    (0..rows)
        .map(|r| {
            let mut row_cells = cells(text, r, width);
            if r == row {
                row_cells[column] = value.to_string();
            }
            if row_cells.iter().all(String::is_empty) {
                String::new()
            } else {
                row_cells.join(":")
            }
        })
        .collect::<Vec<_>>()
        .join(",")
}

fn without_row(text: &str, row: usize) -> String {
    text.split(',')
        .enumerate()
        .filter(|(r, _)| *r != row)
        .map(|(_, e)| e.trim())
        .collect::<Vec<_>>()
        .join(",")
}

/// Rows editing `state.text`. `labels` are the column headings; `id` is the
/// input id the `data-*` attributes name.
#[component]
pub fn RowEditor(
    id: &'static str,
    labels: Vec<String>,
    state: RwSignal<FieldState>,
) -> impl IntoView {
    let width = labels.len();
    let count = Memo::new(move |_| state.with(|s| s.text.split(',').count()));
    let heading = labels.clone();
    let row = move |r: usize| {
        let labels = labels.clone();
        view! {
            <div class="row" role="group" data-row=r aria-label=text_with(key::PAGE_ROW, vec![(r + 1).into()])>
                {(0..width)
                    .map(|c| {
                        view! {
                            <input
                                type="text"
                                autocomplete="off"
                                spellcheck="false"
                                data-cell=c
                                aria-label=format!("{} {}", labels[c], r + 1)
                                prop:value=move || state.with(|s| cells(&s.text, r, width)[c].clone())
                                on:input=move |ev| {
                                    // `,` and `:` separate entries and cells: not part of a cell.
                                    let value: String = event_target_value(&ev)
                                        .chars()
                                        .filter(|ch| *ch != ',' && *ch != ':')
                                        .collect();
                                    state.update(|s| s.text = with_cell(&s.text, r, c, width, &value));
                                }
                            />
                        }
                    })
                    .collect_view()}
                <button
                    type="button"
                    class="secondary remove-row"
                    data-remove-row=r
                    aria-label=text_with(key::PAGE_REMOVE_ROW, vec![(r + 1).into()])
                    on:click=move |_| state.update(|s| s.text = without_row(&s.text, r))
                >
                    "×"
                </button>
            </div>
        }
    };
    view! {
        <div class="rows" data-rows=id>
            <div class="row row-head" aria-hidden="true">
                {heading.into_iter().map(|l| view! { <span>{l}</span> }).collect_view()}
            </div>
            {move || (0..count.get()).map(row.clone()).collect_view()}
            <button
                type="button"
                class="secondary add-row"
                data-add-row=id
                on:click=move |_| state.update(|s| s.text = format!("{},", s.text.trim()))
            >
                {text(key::PAGE_ADD_ROW)}
            </button>
        </div>
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys::keys! {
        PAGE_ADD_ROW = "page.add_row",
        PAGE_REMOVE_ROW = "page.remove_row",
        PAGE_ROW = "page.row",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_edited_in_place() {
        let text = "y:m,F:N";
        assert_eq!(cells(text, 1, 2), ["F", "N"]);
        assert_eq!(with_cell(text, 1, 1, 2, "kN"), "y:m,F:kN");
        assert_eq!(with_cell("y:m,", 1, 0, 2, "g"), "y:m,g:");
        assert_eq!(with_cell("y:m,g:", 1, 0, 2, ""), "y:m,");
        assert_eq!(without_row("y:m,F:N,E:Pa", 1), "y:m,E:Pa");
        assert_eq!(cells("12, 8,5", 1, 1), ["8"]);
    }
}
