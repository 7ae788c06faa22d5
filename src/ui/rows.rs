//! A row editor for a list-like text field: one row per entry, one box per
//! column, buttons to add and remove rows. It edits the field's text itself
//! (entries separated by `,`, cells by `:`), so the URL and validation follow
//! whatever the rows say. Any list-like input can use it; a one-column
//! editor suits a plain comma-separated list. A text of numbers separates
//! its entries as the page's lists do (by `;` where the decimal mark is a
//! comma, so that a cell may hold `1,5`).

use leptos::prelude::*;

use crate::i18n::decimal_mark;
use crate::present::{text, text_with};
use impacts_core::form::FieldState;
use impacts_core::units::DecimalMark;

/// How the entries of the text are separated.
#[derive(Clone, Copy)]
struct Entries {
    /// Any of these ends an entry.
    split: &'static [char],
    /// Written between entries.
    join: &'static str,
}

const COMMAS: Entries = Entries {
    split: &[','],
    join: ",",
};

impl Entries {
    /// The separators of a text field: those of the page's lists for a text of numbers.
    fn of(numbers: bool) -> Entries {
        match (numbers, decimal_mark()) {
            (false, _) => COMMAS,
            (true, mark @ DecimalMark::Point) => Entries {
                split: mark.list_separators(),
                join: ",",
            },
            (true, mark @ DecimalMark::Comma) => Entries {
                split: mark.list_separators(),
                join: ";",
            },
        }
    }
}

/// The cells of entry `row` of `text`, padded to `width`.
fn cells(text: &str, row: usize, width: usize, entries: Entries) -> Vec<String> {
    let entry = text.split(entries.split).nth(row).unwrap_or("");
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
fn with_cell(
    text: &str,
    row: usize,
    column: usize,
    width: usize,
    value: &str,
    entries: Entries,
) -> String {
    let rows = text.split(entries.split).count();
    (0..rows)
        .map(|r| {
            let mut row_cells = cells(text, r, width, entries);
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
        .join(entries.join)
}

fn without_row(text: &str, row: usize, entries: Entries) -> String {
    text.split(entries.split)
        .enumerate()
        .filter(|(r, _)| *r != row)
        .map(|(_, e)| e.trim())
        .collect::<Vec<_>>()
        .join(entries.join)
}

/// Rows editing `state.text`. `labels` are the column headings; `id` is the
/// input id the `data-*` attributes name; `numbers`: a text of numbers (its
/// entries separated as the page's lists are).
#[component]
pub fn RowEditor(
    id: &'static str,
    labels: Vec<String>,
    state: RwSignal<FieldState>,
    numbers: bool,
) -> impl IntoView {
    let width = labels.len();
    let entries = Entries::of(numbers);
    let count = Memo::new(move |_| state.with(|s| s.text.split(entries.split).count()));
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
                                prop:value=move || state.with(|s| cells(&s.text, r, width, entries)[c].clone())
                                on:input=move |ev| {
                                    // The separators of entries and cells are not part of a cell.
                                    let value: String = event_target_value(&ev)
                                        .chars()
                                        .filter(|ch| !entries.split.contains(ch) && *ch != ':')
                                        .collect();
                                    state.update(|s| s.text = with_cell(&s.text, r, c, width, &value, entries));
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
                    on:click=move |_| state.update(|s| s.text = without_row(&s.text, r, entries))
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
                on:click=move |_| state.update(|s| s.text = format!("{}{}", s.text.trim(), entries.join))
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
        assert_eq!(cells(text, 1, 2, COMMAS), ["F", "N"]);
        assert_eq!(with_cell(text, 1, 1, 2, "kN", COMMAS), "y:m,F:kN");
        assert_eq!(with_cell("y:m,", 1, 0, 2, "g", COMMAS), "y:m,g:");
        assert_eq!(with_cell("y:m,g:", 1, 0, 2, "", COMMAS), "y:m,");
        assert_eq!(without_row("y:m,F:N,E:Pa", 1, COMMAS), "y:m,E:Pa");
        assert_eq!(cells("12, 8,5", 1, 1, COMMAS), ["8"]);
    }

    #[test]
    fn numbers_with_a_decimal_comma_are_separated_by_semicolons() {
        let czech = Entries {
            split: &[';'],
            join: ";",
        };
        let text = "0-1:1000,5 N/m; 1-2:500";
        assert_eq!(cells(text, 0, 2, czech), ["0-1", "1000,5 N/m"]);
        assert_eq!(
            with_cell(text, 1, 1, 2, "2,5 kN/m", czech),
            "0-1:1000,5 N/m;1-2:2,5 kN/m"
        );
        assert_eq!(without_row(text, 0, czech), "1-2:500");
        // A point-decimal list of numbers takes `;` as well as `,`.
        let english = Entries {
            split: &[',', ';'],
            join: ",",
        };
        assert_eq!(cells("0-1:1.5;1-2:3", 1, 2, english), ["1-2", "3"]);
    }
}
