//! Every key of the language tables that this crate's own texts use: those
//! its modules declare with [`keys!`](crate::keys::keys), and those it derives from ids (the
//! calculators' parts, the chapters, the languages, the embed's parts),
//! which the tests walk beside the core's ([`impacts_core::catalog`]).

use impacts_core::message::Key;

use crate::{present, ui};

/// The keys this crate's modules declare.
pub fn all_keys() -> impl Iterator<Item = Key> {
    let modules: [&[Key]; 19] = [
        present::key::KEYS,
        present::formula::key::KEYS,
        ui::animation::key::KEYS,
        ui::app::key::KEYS,
        ui::embed::key::KEYS,
        ui::export::key::KEYS,
        ui::field::key::KEYS,
        ui::formulas::key::KEYS,
        ui::goal::key::KEYS,
        ui::index::key::KEYS,
        ui::language::key::KEYS,
        ui::offline::key::KEYS,
        ui::page::key::KEYS,
        ui::panel::key::KEYS,
        ui::pins::key::KEYS,
        ui::rows::key::KEYS,
        ui::scrub::key::KEYS,
        ui::share::key::KEYS,
        ui::sweep::key::KEYS,
    ];
    modules.into_iter().flatten().copied()
}
