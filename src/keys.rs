//! Declaring keys of the language tables in this crate.

/// `impacts_core::keys!` for this crate. Expanded here rather than in the
/// core, the compiler reports a module whose `KEYS` this walk leaves out as
/// dead code (it does not look into code that another crate's macro writes).
macro_rules! keys {
    ($($name:ident = $key:literal),+ $(,)?) => {
        $(pub(crate) const $name: ::impacts_core::message::Key =
            ::impacts_core::message::Key::declared($key);)+
        /// Every key declared here, for the walk over all keys.
        pub(crate) const KEYS: &[::impacts_core::message::Key] = &[$($name),+];
    };
}
pub(crate) use keys;
