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
mod bar_impact;
mod hydraulic_shock;
mod wave_speeds;

// Chapter 5 modules
mod ball_on_beam;
mod buckling;
mod fracture;
mod material_tests;
mod notch;
mod plastic_bending;
mod section_moduli;
mod stress_strain;
mod viscoelastic;

// Chapter 6 modules
mod cellular;
mod gas_cushion;
mod hydraulic_damper;
mod representable;
mod ring;
mod shock_absorber_sizing;
mod tube;
mod zigzag;

// Chapter 7 modules
mod absorber;
mod beam_vibration;
mod damped_vibration;
mod forced_vibration;
mod free_vibration;
mod hysteresis;
mod modes;
mod network;
mod road_excitation;
mod shaft;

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
