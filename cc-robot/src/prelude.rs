//! `use cc_robot::prelude::*;` brings the model, the trait and the algebra into scope, with
//! no name that collides with nalgebra's or std's.
//!
//! ```
//! use cc_robot::prelude::*;
//! let robot: Chain = presets::paper_robot();
//! assert_eq!(robot.dof(), 4);
//! ```

pub use crate::{
    Chain, ConfigurationSpace, CoordinateKind, CoordinateRole, Coordinates, DhModel, DhVariant, InBendingVector,
    Jacobians, Kinematics, Link, RobotError, Routing, Section, TendonLayout, presets,
};
pub use dq_core::{Dual, DualQuaternion, DualVec, Line, Quaternion, Scalar};
