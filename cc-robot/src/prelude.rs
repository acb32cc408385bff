//! `use cc_robot::prelude::*;` brings the model, the trait and the algebra into scope.
//!
//! ```
//! use cc_robot::prelude::*;
//! let robot: Chain = presets::paper_robot();
//! assert_eq!(robot.dof(), 4);
//! ```

pub use crate::{
    Chain, CoordinateKind, Coordinates, DhModel, DhVariant, Kinematics, Link, RobotError, RobotFile, Routing, Section,
    TendonLayout, presets,
};
pub use dq_core::{Dual, DualQuaternion, DualVec, Line, Quaternion, Scalar};
