//! Small numerical tools used by the physics modules: an adaptive ODE
//! integrator with dense output and event location, Brent root finding, the
//! principal branch of the Lambert W function, the eigen-decomposition of
//! a symmetric tridiagonal matrix, and complex solves at many frequencies
//! (a Hessenberg reduction, a tridiagonal solve). Pure Rust.

pub mod lambert_w;
pub mod ode;
pub mod roots;
pub mod shifted;
pub mod tridiagonal;
