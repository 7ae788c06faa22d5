//! Every key of the language tables that the core can emit: the keys each
//! module declares with [`keys!`](crate::keys), and each calculator's own
//! (its description's `keys`, and those derived from its ids).

use crate::calculators::ALL;
use crate::message::Key;
use crate::{explore, form, model, physics, plot, query, units};

/// The keys the core's modules declare, calculators' included.
pub fn all_keys() -> impl Iterator<Item = Key> {
    let modules: [&[Key]; 23] = [
        explore::key::KEYS,
        form::key::KEYS,
        model::key::KEYS,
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
    modules
        .into_iter()
        .chain(ALL.iter().map(|calc| calc.keys))
        .flatten()
        .copied()
}
