//! # cc-robot
//!
//! Tendon-driven constant-curvature continuum robots with dual quaternions.
//!
//! - [`Section`], [`TendonLayout`], [`Joint`], [`Chain`]: the robot, sections and rigid
//!   joints (insertion stages, arms given by DH tables) in one chain, built from the one
//!   [`description`] that robot files ([`robot_file`]) and [`continuum_robot!`] share;
//!   [`presets::paper_robot`] is the paper's two-section robot, [`presets::catheter`] the
//!   same on an insertion stage, [`presets::kuka_lwr4`] and [`presets::franka_panda`] two arms.
//! - [`Kinematics`]: the one trait of every model, generic over the scalar, with exact
//!   Jacobians by forward-mode AD ([`Kinematics::geometric_jacobian`]); its
//!   [`ConfigurationSpace`] holds the coordinates, limits and tendons.
//! - [`InBendingVector`]: a model in singularity-free `(u, v)` coordinates.
//! - [`DhModel`]: the paper's DH and DH-Taylor baselines.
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

// The folders, lowest concern first; each `mod.rs` says what it owns and what it may use,
// and `ARCHITECTURE.md` draws the map (a test keeps imports pointing down it).
#[cfg(target_arch = "x86_64")]
mod cpu;
mod error;

mod baselines;
mod batch;
mod chain;
pub mod codegen;
pub mod dynamics;
mod files;
mod jacobians;
mod kinematics;
mod model;
mod scene;
mod space;
pub mod statics;

pub mod prelude;

/// The robot description shared by the macro, robot files and builders (the
/// `cc-description` crate).
pub use cc_description as description;
pub use cc_description::{Mechanics, Routing, TendonLayout};

pub use baselines::reference;
pub use baselines::{DEFAULT_TAYLOR_ORDER, DhModel, DhVariant, HomogeneousMatrix};
pub use batch::{
    Parallelism, jacobians_batch, pose_jacobians_batch, poses_batch, positions_batch, tendon_jacobians_batch,
};
pub use chain::{BackboneFrame, BackbonePoint, Chain, ChainBuilder, Link, LinkFrame, LinkKind, MAX_BACKBONE_POINTS};
pub use dq_core;
pub use dq_macros::continuum_robot;
pub use error::{LimitViolation, RobotError};
pub use files::{examples, macro_support, presets, robot_file, urdf};
pub use jacobians::{Jacobians, Matrix8xX};
pub use kinematics::long_chain::PointJacobian;
pub use kinematics::{InBendingVector, Kinematics};
pub use model::arc;
pub use model::{CoordinateKind, CoordinateRole, Coordinates, Joint, Section, phi_delta_to_uv, uv_to_phi_delta};
pub use scene::{
    Clearance, DistanceRow, MAX_POINTS_PER_SECTION, Obstacle, PairDistance, SAMPLING_TOLERANCE, SamplePoint, Scene,
    SceneError,
};
pub use space::{ConfigurationSpace, LIMIT_TOLERANCE, TendonMotion, TendonRow, TendonSolution, wrap_angle};
