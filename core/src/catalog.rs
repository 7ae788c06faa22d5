//! Every key of the language tables that the core can emit: the keys each
//! module declares with [`keys!`](crate::keys), calculators' included (the
//! keys derived from a calculator's ids come from its description). Only
//! the tests walk this list, so that none of it is shipped.

use crate::message::Key;
use crate::{
    calculators, explore, form, formula, goal, model, numerics, physics, plot, query, units,
};

/// The keys the core's modules declare, calculators' included.
pub fn all_keys() -> impl Iterator<Item = Key> {
    let modules: [&[Key]; 27] = [
        explore::key::KEYS,
        form::key::KEYS,
        formula::key::KEYS,
        goal::key::KEYS,
        model::key::KEYS,
        numerics::ode::key::KEYS,
        numerics::roots::key::KEYS,
        physics::key::KEYS,
        physics::absorbers::key::KEYS,
        physics::bending::key::KEYS,
        physics::collision::key::KEYS,
        physics::contact::key::KEYS,
        physics::dimensional::key::KEYS,
        physics::fracture::key::KEYS,
        physics::gas_cushion::key::KEYS,
        physics::hydraulic_damper::key::KEYS,
        physics::materials::key::KEYS,
        physics::modes::key::KEYS,
        physics::network::key::KEYS,
        physics::rings::key::KEYS,
        physics::springs::key::KEYS,
        physics::stopping::key::KEYS,
        physics::waves::key::KEYS,
        plot::key::KEYS,
        query::key::KEYS,
        units::key::KEYS,
        units::expression::key::KEYS,
    ];
    let calculators: [&[Key]; 38] = [
        calculators::absorber::key::KEYS,
        calculators::ball_on_beam::key::KEYS,
        calculators::bar_impact::key::KEYS,
        calculators::beam_vibration::key::KEYS,
        calculators::buckingham::key::KEYS,
        calculators::buckling::key::KEYS,
        calculators::cellular::key::KEYS,
        calculators::collision::key::KEYS,
        calculators::damped_vibration::key::KEYS,
        calculators::forced_vibration::key::KEYS,
        calculators::fracture::key::KEYS,
        calculators::free_vibration::key::KEYS,
        calculators::gas_cushion::key::KEYS,
        calculators::hammer::key::KEYS,
        calculators::homogeneity::key::KEYS,
        calculators::hydraulic_damper::key::KEYS,
        calculators::hydraulic_shock::key::KEYS,
        calculators::hysteresis::key::KEYS,
        calculators::material_tests::key::KEYS,
        calculators::modes::key::KEYS,
        calculators::network::key::KEYS,
        calculators::oblique::key::KEYS,
        calculators::plastic_bending::key::KEYS,
        calculators::ring::key::KEYS,
        calculators::road_excitation::key::KEYS,
        calculators::scaling::key::KEYS,
        calculators::section_moduli::key::KEYS,
        calculators::shaft::key::KEYS,
        calculators::shock_absorber_sizing::key::KEYS,
        calculators::spring_impact::key::KEYS,
        calculators::springs::key::KEYS,
        calculators::springs_limited::key::KEYS,
        calculators::stopping::key::KEYS,
        calculators::stopping_compare::key::KEYS,
        calculators::stress_strain::key::KEYS,
        calculators::tube::key::KEYS,
        calculators::viscoelastic::key::KEYS,
        calculators::zigzag::key::KEYS,
    ];
    modules.into_iter().chain(calculators).flatten().copied()
}
