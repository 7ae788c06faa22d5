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
