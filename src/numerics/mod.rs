//! Small numerical tools used by the physics modules: an adaptive ODE
//! integrator with dense output and event location, Brent root finding and
//! the principal branch of the Lambert W function. Pure Rust, no allocation
//! beyond the optional step history of the integrator.

pub mod lambert_w;
pub mod ode;
pub mod roots;
