//! The registry: every calculator of the product, each in its own module as
//! a declarative description plus a pure compute function.

mod ballistic_pendulum;
mod collision;
mod hammer;
mod oblique;
mod restitution;
mod spring_impact;
mod springs;
mod springs_limited;
mod stopping;
mod stopping_compare;
// Chapter 3 modules

// Chapter 5 modules

// Chapter 6 modules

// Chapter 7 modules

// Chapter 8 modules
mod buckingham;
mod homogeneity;
mod scaling;
mod similarity;


use crate::model::Calculator;

/// All calculators, in the book's order.
pub static ALL: &[&Calculator] = &[
    &collision::CALCULATOR,
    &restitution::CALCULATOR,
    &oblique::CALCULATOR,
    &hammer::CALCULATOR,
    &ballistic_pendulum::CALCULATOR,
    &spring_impact::CALCULATOR,
    &stopping::CALCULATOR,
    &stopping_compare::CALCULATOR,
    &springs::CALCULATOR,
    &springs_limited::CALCULATOR,
    // Chapter 3

    // Chapter 5

    // Chapter 6

    // Chapter 7

    // Chapter 8
    &buckingham::CALCULATOR,
    &homogeneity::CALCULATOR,
    &similarity::CALCULATOR,
    &scaling::CALCULATOR,

];

/// The calculator with this public id.
pub fn find(id: &str) -> Option<&'static Calculator> {
    ALL.iter().copied().find(|c| c.id == id)
}

/// Calculators grouped by chapter, in order.
pub fn chapters() -> Vec<(u8, Vec<&'static Calculator>)> {
    let mut groups: Vec<(u8, Vec<&'static Calculator>)> = Vec::new();
    for calc in ALL.iter().copied() {
        match groups.iter_mut().find(|(c, _)| *c == calc.chapter) {
            Some((_, list)) => list.push(calc),
            None => groups.push((calc.chapter, vec![calc])),
        }
    }
    groups.sort_by_key(|(c, _)| *c);
    groups
}

/// A number formatted with its unit for notes, e.g. `62.16 kN`.
pub(crate) fn with_unit(si: f64, quantity: crate::units::Quantity, unit: &str) -> String {
    let u = quantity.unit_or_si(unit);
    format!(
        "{} {}",
        crate::units::format_sig(u.from_si(si), 4),
        u.symbol
    )
}
