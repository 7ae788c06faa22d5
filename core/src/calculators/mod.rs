//! The registry: every calculator of the product, each in its own module as
//! a declarative description plus a pure compute function.

mod ballistic_pendulum;
pub(crate) mod collision;
pub(crate) mod hammer;
pub(crate) mod oblique;
mod restitution;
pub(crate) mod spring_impact;
pub(crate) mod springs;
pub(crate) mod springs_limited;
pub(crate) mod stopping;
pub(crate) mod stopping_compare;
// Chapter 3 modules
pub(crate) mod bar_impact;
pub(crate) mod hydraulic_shock;
mod wave_speeds;

// Chapter 5 modules
pub(crate) mod ball_on_beam;
pub(crate) mod buckling;
pub(crate) mod fracture;
pub(crate) mod material_tests;
mod notch;
pub(crate) mod plastic_bending;
pub(crate) mod section_moduli;
pub(crate) mod stress_strain;
pub(crate) mod viscoelastic;

// Chapter 6 modules
pub(crate) mod cellular;
pub(crate) mod gas_cushion;
pub(crate) mod hydraulic_damper;
mod representable;
pub(crate) mod ring;
pub(crate) mod shock_absorber_sizing;
pub(crate) mod tube;
pub(crate) mod zigzag;

// Chapter 7 modules
pub(crate) mod absorber;
pub(crate) mod beam_vibration;
pub(crate) mod damped_vibration;
pub(crate) mod forced_vibration;
pub(crate) mod free_vibration;
pub(crate) mod hysteresis;
pub(crate) mod modes;
pub(crate) mod network;
pub(crate) mod road_excitation;
pub(crate) mod shaft;

// Chapter 8 modules
pub(crate) mod buckingham;
pub(crate) mod homogeneity;
pub(crate) mod scaling;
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
    &wave_speeds::CALCULATOR,
    &bar_impact::CALCULATOR,
    &hydraulic_shock::CALCULATOR,
    // Chapter 5
    &stress_strain::CALCULATOR,
    &material_tests::CALCULATOR,
    &viscoelastic::CALCULATOR,
    &plastic_bending::CALCULATOR,
    &section_moduli::CALCULATOR,
    &buckling::CALCULATOR,
    &notch::CALCULATOR,
    &fracture::CALCULATOR,
    &ball_on_beam::CALCULATOR,
    // Chapter 6
    &ring::CALCULATOR,
    &zigzag::CALCULATOR,
    &cellular::CALCULATOR,
    &tube::CALCULATOR,
    &gas_cushion::CALCULATOR,
    &hydraulic_damper::CALCULATOR,
    &shock_absorber_sizing::CALCULATOR,
    // Chapter 7
    &free_vibration::CALCULATOR,
    &damped_vibration::CALCULATOR,
    &forced_vibration::CALCULATOR,
    &road_excitation::CALCULATOR,
    &beam_vibration::CALCULATOR,
    &shaft::CALCULATOR,
    &hysteresis::CALCULATOR,
    &absorber::CALCULATOR,
    &modes::CALCULATOR,
    &network::CALCULATOR,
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

/// The ids of a calculator's inputs, then its outputs', then its presets',
/// each with the word of its kind: the language tables name each under the
/// key `<calc>.<word>.<id>` (`stopping.in.m`, `stopping.out.F_max`,
/// `stopping.preset.<id>`).
fn named_parts(calc: &Calculator) -> impl Iterator<Item = (&'static str, &'static str)> + '_ {
    let inputs = calc.inputs.iter().map(|i| ("in", i.id));
    let outputs = calc.outputs.iter().map(|o| ("out", o.id));
    let presets = calc.presets.iter().map(|p| ("preset", p.id));
    inputs.chain(outputs).chain(presets)
}

/// The keys of the names of every calculator's inputs, outputs and presets,
/// in a fixed order (calculator by calculator, as [`named_parts`] lists
/// them): the language tables ship these texts in this order, without their
/// keys (tools/build.rs), and [`described_position`] finds one.
pub fn described_keys() -> impl Iterator<Item = String> {
    ALL.iter().flat_map(|calc| {
        named_parts(calc).map(move |(word, id)| format!("{}.{word}.{id}", calc.id))
    })
}

/// How many [`described_keys`] there are.
pub fn described_count() -> usize {
    ALL.iter()
        .map(|calc| calc.inputs.len() + calc.outputs.len() + calc.presets.len())
        .sum()
}

/// Where `key` stands in [`described_keys`], if it is one of them.
pub fn described_position(key: &str) -> Option<usize> {
    let (calc_id, part) = key.split_once('.')?;
    let (word, id) = part.split_once('.')?;
    let mut before = 0;
    for calc in ALL {
        if calc.id == calc_id {
            return named_parts(calc)
                .position(|named| named == (word, id))
                .map(|at| before + at);
        }
        before += calc.inputs.len() + calc.outputs.len() + calc.presets.len();
    }
    None
}

/// Calculators grouped by chapter, in order.
pub fn chapters() -> Vec<(u8, Vec<&'static Calculator>)> {
    (2..=8)
        .map(|chapter| {
            let list: Vec<&'static Calculator> = ALL
                .iter()
                .copied()
                .filter(|c| c.chapter == chapter)
                .collect();
            (chapter, list)
        })
        .filter(|(_, list)| !list.is_empty())
        .collect()
}

#[cfg(test)]
mod described_tests {
    use super::{described_count, described_keys, described_position};

    #[test]
    fn every_described_key_is_found_where_it_stands() {
        for (at, key) in described_keys().enumerate() {
            assert_eq!(described_position(&key), Some(at), "{key}");
        }
        assert_eq!(described_keys().count(), described_count());
        assert_eq!(described_position("stopping.title"), None);
        assert_eq!(described_position("stopping.in.no-such-input"), None);
        assert_eq!(described_position("no-such-calculator.in.m"), None);
        assert_eq!(described_position("site.title"), None);
    }
}
