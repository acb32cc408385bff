//! One section of a continuum robot: its coordinates and its pose.
//!
//! Owns the constant-curvature arc as a unit dual quaternion (paper Eq. 10, analytic in the
//! bending vector `(u, v)`; [`arc`]), the coordinate kinds a section can be read in
//! ([`Coordinates`], [`CoordinateKind`]), and [`Section`]: a validated section description
//! with its pose, partial pose `x^s` and twist.
//!
//! May use: `dq-core`, `cc-description` and the crate's `error`. Nothing of the chain, the
//! configuration space or the solvers: everything else is built from these parts.

pub mod arc;
mod coordinates;
pub(crate) mod joint;
mod section;

pub use coordinates::{CoordinateKind, CoordinateRole, Coordinates, phi_delta_to_uv, uv_to_phi_delta};
pub use joint::Joint;
pub use section::Section;
pub(crate) use section::{arc_in, twisted};
