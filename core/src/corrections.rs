//! The corrections the product makes to the printed book: the registry
//! behind the page `?page=corrections`. Each entry has a stable id (the
//! class letter and a number: A a wrong formula or number, B a sign,
//! notation or convention, C a slip of rounding or a cross-reference), the
//! book's section and equations, the calculators that compute with the
//! corrected form, and the formulas on those pages whose starred number
//! (`4.35*`) marks it. Its texts (title, printed, corrected, why, how
//! checked) are in the language tables under `correction.<id>.<part>`.
//!
//! The language tables cite an entry as `{A4}`; the web crate turns each
//! such mark into a link to the entry (`?page=corrections#A4`), and a test
//! checks that every mark has an entry and every entry is cited.

/// One correction of the book.
pub struct Correction {
    /// Stable id, also the entry's anchor on the page (`#A4`).
    pub id: &'static str,
    /// The book's section (`3.2`).
    pub section: &'static str,
    /// The equations it concerns, as the book numbers them (`3.6–3.9`);
    /// empty where it concerns a table, an example or a remark, which its
    /// texts name.
    pub place: &'static str,
    /// The calculators that compute with the corrected form.
    pub calculators: &'static [&'static str],
    /// Formulas marked with a star that this entry corrects: the
    /// calculator and the equation number as the page writes it.
    pub marks: &'static [(&'static str, &'static str)],
}

const fn entry(
    id: &'static str,
    section: &'static str,
    place: &'static str,
    calculators: &'static [&'static str],
    marks: &'static [(&'static str, &'static str)],
) -> Correction {
    Correction {
        id,
        section,
        place,
        calculators,
        marks,
    }
}

/// The parts of an entry's text: `correction.<id>.<part>`.
pub const PARTS: [&str; 5] = ["title", "printed", "corrected", "why", "checked"];

/// The classes of entries, in the page's order (`correction.class.<c>`
/// names each).
pub const CLASSES: [char; 3] = ['A', 'B', 'C'];

/// Every correction, in the page's order.
pub static ALL: &[Correction] = &[
    entry(
        "A1",
        "4.3",
        "4.34–4.38",
        &["stopping"],
        &[("stopping", "4.35*"), ("stopping", "4.37*–4.38*")],
    ),
    entry(
        "A2",
        "4.5",
        "4.56–4.60",
        &["stopping"],
        &[("stopping", "4.57*–4.60*")],
    ),
    entry("A3", "2.6", "", &["ballistic-pendulum"], &[]),
    entry("A4", "3.2", "3.6–3.9", &["bar-impact"], &[]),
    entry(
        "A5",
        "6.7",
        "6.21–6.24",
        &["gas-cushion"],
        &[
            ("gas-cushion", "6.20*"),
            ("gas-cushion", "6.24*"),
            ("gas-cushion", "6.24*, n = 1"),
        ],
    ),
    entry(
        "A6",
        "6.1",
        "6.9, 6.11",
        &["ring"],
        &[("ring", "6.11*"), ("ring", "6.9*")],
    ),
    entry(
        "A7",
        "6.4",
        "6.13",
        &["buckling", "cellular"],
        &[("cellular", "6.13*")],
    ),
    entry(
        "A8",
        "4.2",
        "4.26–4.29",
        &["springs-limited"],
        &[("springs-limited", "4.27*")],
    ),
    entry("A9", "5.9", "5.32", &["ball-on-beam"], &[]),
    entry("A10", "6.1", "6.7", &["ring"], &[]),
    entry("B1", "4.2", "4.17–4.18", &["stopping"], &[]),
    entry("B2", "2.5", "2.16", &["collision"], &[]),
    entry("B3", "2.3", "2.5–2.6", &["collision"], &[]),
    entry("B4", "4.1", "4.9–4.10", &["stopping"], &[]),
    entry(
        "B5",
        "6.8",
        "6.31",
        &["hydraulic-damper"],
        &[("hydraulic-damper", "6.31*")],
    ),
    entry(
        "B6",
        "7.3",
        "7.13, 7.17, 7.19, 7.25",
        &["forced-vibration"],
        &[("forced-vibration", "7.25*")],
    ),
    entry("B7", "7.4", "7.35–7.36", &["forced-vibration"], &[]),
    entry(
        "B8",
        "7.5",
        "7.44",
        &["road-excitation"],
        &[("road-excitation", "7.42–7.44*")],
    ),
    entry(
        "B9",
        "7.6",
        "7.49",
        &["beam-vibration"],
        &[("beam-vibration", "7.49*")],
    ),
    entry("B10", "7.11", "7.68", &["absorber"], &[]),
    entry(
        "B11",
        "8.1",
        "8.4",
        &["buckingham"],
        &[("buckingham", "8.4*")],
    ),
    entry(
        "B13",
        "4.5",
        "4.54",
        &["stopping"],
        &[("stopping", "4.54*")],
    ),
    entry(
        "B14",
        "5.8",
        "5.24",
        &["fracture"],
        &[("fracture", "5.24*")],
    ),
    entry("B15", "5.5", "", &["section-moduli"], &[]),
    entry("B17", "5.3", "5.8", &["viscoelastic"], &[]),
    entry("C1", "2.7", "", &["spring-impact"], &[]),
    entry("C2", "5.9", "5.31–5.33", &["ball-on-beam"], &[]),
    entry("C3", "2.5", "", &["restitution"], &[]),
    entry("C4", "5.9", "5.31", &["ball-on-beam"], &[]),
];

/// The entry with this id.
pub fn find(id: &str) -> Option<&'static Correction> {
    ALL.iter().find(|c| c.id == id)
}

/// The entries a starred formula of `calculator` with the number `number` corrects.
pub fn for_mark<'a>(
    calculator: &'a str,
    number: &'a str,
) -> impl Iterator<Item = &'static Correction> + 'a {
    ALL.iter()
        .filter(move |c| c.marks.contains(&(calculator, number)))
}

impl Correction {
    /// The class letter (`A`).
    pub fn class(&self) -> char {
        self.id.chars().next().unwrap_or('A')
    }

    /// The language-table key of `part` (one of [`PARTS`]).
    pub fn key(&self, part: &str) -> String {
        format!("correction.{}.{part}", self.id)
    }
}

/// The ids that `text` cites as `{A4}`, in order, each once per citation;
/// the position and length of each mark in `text` come with it.
pub fn citations(text: &str) -> Vec<(usize, usize, &'static Correction)> {
    let mut found = Vec::new();
    let mut from = 0;
    while let Some(start) = text[from..].find('{').map(|n| n + from) {
        let rest = &text[start + 1..];
        let Some(end) = rest.find('}') else {
            break;
        };
        match find(&rest[..end]) {
            Some(entry) => {
                found.push((start, end + 2, entry));
                from = start + end + 2;
            }
            None => from = start + 1,
        }
    }
    found
}

/// Does `text` look like a citation `{X12}` (a class letter and a number)
/// whether or not the registry has it? For the test of the tables.
pub fn looks_like_citation(inner: &str) -> bool {
    let mut chars = inner.chars();
    chars.next().is_some_and(|c| c.is_ascii_uppercase())
        && !chars.as_str().is_empty()
        && chars.all(|c| c.is_ascii_digit())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calculators;
    use crate::model::Calculator;

    #[test]
    fn ids_are_unique_and_well_formed() {
        for (n, entry) in ALL.iter().enumerate() {
            assert!(looks_like_citation(entry.id), "{}", entry.id);
            assert!(CLASSES.contains(&entry.class()), "{}", entry.id);
            assert!(
                ALL[..n].iter().all(|e| e.id != entry.id),
                "{} twice",
                entry.id
            );
        }
    }

    /// The equation numbers a calculator's formula panel shows.
    fn numbers(calc: &Calculator) -> Vec<&'static str> {
        let sources = crate::formula::parse::parse(calc.formulas).expect("formula sources parse");
        sources.iter().map(|e| e.number).collect()
    }

    #[test]
    fn every_calculator_and_mark_exists() {
        for entry in ALL {
            assert!(!entry.calculators.is_empty(), "{}", entry.id);
            for id in entry.calculators {
                assert!(calculators::find(id).is_some(), "{}: {id}", entry.id);
            }
            for (calc, number) in entry.marks {
                let calc = calculators::find(calc).expect("a calculator");
                assert!(
                    entry.calculators.contains(&calc.id),
                    "{}: mark on {}",
                    entry.id,
                    calc.id
                );
                assert!(
                    number.contains('*') && numbers(calc).contains(number),
                    "{}: no starred equation ({number}) on {}",
                    entry.id,
                    calc.id
                );
            }
        }
    }

    /// Starred forms that are derived here rather than corrections of a
    /// printed formula (the book prints no such formula, or prints it in
    /// another form that is right).
    const DERIVED: [(&str, &str); 2] = [("stopping", "4.45, t_b*"), ("viscoelastic", "5.8*")];

    #[test]
    fn every_starred_formula_is_a_correction_or_derived() {
        for calc in calculators::ALL {
            for number in numbers(calc).into_iter().filter(|n| n.contains('*')) {
                let corrected = for_mark(calc.id, number).count() > 0;
                let derived = DERIVED.contains(&(calc.id, number));
                assert!(
                    corrected != derived,
                    "{} ({number}): corrected {corrected}, derived {derived}",
                    calc.id,
                );
            }
        }
    }

    #[test]
    fn citations_are_found_in_text() {
        let text = "see {A4} and {B13}, not {0} nor {X9} nor {A99";
        let found: Vec<&str> = citations(text).iter().map(|(_, _, c)| c.id).collect();
        assert_eq!(found, ["A4", "B13"]);
        let (start, len, _) = citations(text)[1];
        assert_eq!(&text[start..start + len], "{B13}");
        assert!(
            looks_like_citation("X9") && !looks_like_citation("0") && !looks_like_citation("A")
        );
    }
}
