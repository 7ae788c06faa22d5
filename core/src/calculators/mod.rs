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

/// A calculator's named parts, in order: its inputs, its outputs, its
/// presets, the options of its choice inputs and its plots, each as the word
/// of its kind and its id (an option's: its input's, then its own). The
/// language tables name each under the key `<calc>.<word>.<id>`
/// (`stopping.in.m`, `stopping.out.F_max`, `stopping.preset.<id>`,
/// `stopping.opt.case.spring`, `stopping.plot.<id>`).
fn named_parts(
    calc: &Calculator,
) -> impl Iterator<Item = (&'static str, &'static str, Option<&'static str>)> + '_ {
    let inputs = calc.inputs.iter().map(|i| ("in", i.id, None));
    let outputs = calc.outputs.iter().map(|o| ("out", o.id, None));
    let presets = calc.presets.iter().map(|p| ("preset", p.id, None));
    let options = calc.inputs.iter().flat_map(|i| {
        let options = match i.kind {
            crate::model::InputKind::Choice { options, .. } => options,
            _ => &[],
        };
        options.iter().map(|option| ("opt", i.id, Some(*option)))
    });
    let plots = calc.plots.iter().map(|plot| ("plot", *plot, None));
    inputs
        .chain(outputs)
        .chain(presets)
        .chain(options)
        .chain(plots)
}

/// The keys of the names of every calculator's parts, in a fixed order
/// (calculator by calculator, as [`named_parts`] lists them): the language
/// tables ship these texts in this order, without their keys
/// (tools/build.rs), and [`described_position`] finds one.
pub fn described_keys() -> impl Iterator<Item = String> {
    ALL.iter().flat_map(|calc| {
        named_parts(calc).map(move |(word, id, option)| match option {
            Some(option) => format!("{}.{word}.{id}.{option}", calc.id),
            None => format!("{}.{word}.{id}", calc.id),
        })
    })
}

/// How many [`described_keys`] there are.
pub fn described_count() -> usize {
    ALL.iter().map(|calc| named_parts(calc).count()).sum()
}

/// Where `key` stands in [`described_keys`], if it is one of them.
pub fn described_position(key: &str) -> Option<usize> {
    // Where each calculator's parts start, counted once.
    static STARTS: std::sync::OnceLock<Vec<usize>> = std::sync::OnceLock::new();
    let starts = STARTS.get_or_init(|| {
        ALL.iter()
            .scan(0, |start, calc| {
                let this = *start;
                *start += named_parts(calc).count();
                Some(this)
            })
            .collect()
    });
    let (calc_id, part) = key.split_once('.')?;
    let (word, id) = part.split_once('.')?;
    if !matches!(word, "in" | "out" | "preset" | "opt" | "plot") {
        return None;
    }
    let n = ALL.iter().position(|calc| calc.id == calc_id)?;
    let at = named_parts(ALL[n]).position(|(w, first, option)| {
        w == word
            && match option {
                Some(option) => id.split_once('.') == Some((first, option)),
                None => id == first,
            }
    })?;
    Some(starts[n] + at)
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
