//! Small numerical tools used by the physics modules: an adaptive ODE
//! integrator with dense output and event location, Brent root finding, the
//! principal branch of the Lambert W function and the eigen-decomposition of
//! a symmetric tridiagonal matrix. Pure Rust.

pub mod lambert_w;
pub mod ode;
pub mod roots;
pub mod tridiagonal;
