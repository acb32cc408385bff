//! # cc-robot
//!
//! Tendon-driven constant-curvature continuum robots with dual quaternions.
//!
//! - [`Section`], [`TendonLayout`], [`Chain`]: the robot; [`presets::paper_robot`] is the
//!   paper's two-section robot; [`RobotFile`] reads and writes TOML descriptions.
//! - [`Kinematics`]: the one trait of every model, generic over the scalar, with exact
//!   Jacobians by forward-mode AD ([`Kinematics::geometric_jacobian`]).
//! - [`DhModel`]: the paper's DH and DH-Taylor baselines.
//! - [`continuum_robot!`]: declare a robot type at compile time.
//!
//! Units: mm and rad. The section pose (paper Eq. 10, see [`arc`]) is analytic in the
//! bending vector `(u, v)`, so kinematics and Jacobians are exact at the straight
//! configuration.
//!
//! ```
//! use cc_robot::prelude::*;
//! let robot = presets::paper_robot();
//! let q = [0.7, 0.4, 0.0, 0.0];
//! let tip = robot.pose(&q).unwrap();
//! let j = robot.geometric_jacobian(&q).unwrap();
//! assert_eq!(j.ncols(), 4);
//! # let _ = tip;
//! ```

#![warn(missing_docs)]

// The macro expansion names `::cc_robot::...`; this makes it work inside this crate too.
extern crate self as cc_robot;

pub mod arc;
mod chain;
mod coordinates;
mod dh;
mod error;
pub mod examples;
mod geometry;
mod jacobian;
mod kinematics;
pub mod macro_support;
pub mod prelude;
pub mod presets;
pub mod reference;
mod robot_file;
mod section;
mod tendon_map;
mod tendons;

pub use chain::{Chain, ChainBuilder, Link};
pub use coordinates::{CoordinateKind, Coordinates};
pub use dh::{DEFAULT_TAYLOR_ORDER, DhModel, DhVariant, Matrix4};
pub use dq_core;
pub use dq_macros::continuum_robot;
pub use error::RobotError;
pub use kinematics::Kinematics;
pub use robot_file::{LinkSpec, PoseSpec, RobotFile, SectionSpec, TendonSpec};
pub use section::Section;
pub use tendon_map::{TendonRow, TendonSolution};
pub use tendons::{Routing, TendonLayout};
