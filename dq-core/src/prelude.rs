//! Everything a user of the algebra usually needs: `use dq_core::prelude::*;`.
//!
//! ```
//! use dq_core::prelude::*;
//! let x: DualQuaternion<f64> = DualQuaternion::identity();
//! assert!(x.is_unit(0.0));
//! ```

pub use crate::{DqError, Dual, DualQuaternion, DualVec, Line, Quaternion, Scalar, Vec3};
