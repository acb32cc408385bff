//! # dq-core
//!
//! Dual numbers, quaternions and dual quaternions, generic over the scalar type, with
//! forward-mode automatic differentiation.
//!
//! - [`Scalar`]: one trait for `f64`, the AD types and symbolic expressions, with the elementary functions
//!   and the special functions of the kinematics ([`special`]), exact in value and
//!   derivative at zero.
//! - [`DualVec`] / [`Dual`]: forward-mode AD with `N` tangents on the stack; [`jacobian`].
//! - [`Quaternion`], [`DualQuaternion`], [`Line`]: rigid motions of points and Pluecker
//!   lines, exp/log/ScLERP that stay finite at the identity and at half turns, the 8x8
//!   Hamilton matrices, conversions to nalgebra, `Display`, and the `approx` traits
//!   (`AbsDiffEq`, `RelativeEq`) for comparisons with a tolerance.
//!
//! The dual unit of a dual quaternion and the tangent of forward-mode AD are the same
//! algebra (`eps^2 = 0`): `f(a + eps b) = f(a) + eps f'(a) b`.
//!
//! ```
//! use dq_core::prelude::*;
//! // A rigid motion, and the exact derivative of a transformed point w.r.t. the angle.
//! let (p, dp) = dq_core::derivative(
//!     |angle: Dual<f64>| {
//!         let c = |v: f64| Dual::from_f64(v);
//!         let r = Quaternion::from_axis_angle([c(0.0), c(0.0), c(1.0)], angle);
//!         DualQuaternion::from_rotation(r).transform_point([c(1.0), c(0.0), c(0.0)])[1]
//!     },
//!     0.0_f64,
//! );
//! assert_eq!((p, dp), (0.0, 1.0)); // y = sin(angle), dy/dangle = cos(0)
//! ```

#![warn(missing_docs)]

// The folders, lowest first; each `mod.rs` says what it owns and what it may use, and
// `ARCHITECTURE.md` draws the map (a test keeps imports pointing down it).
pub mod ad;
mod algebra;
mod error;
mod interop;
mod scalar;
pub mod simd;
pub mod symbolic;

pub mod prelude;

pub use ad::{Dual, DualVec, derivative, gradient, jacobian, variables, variables_from};
pub use algebra::vec3;
pub use algebra::{DualQuaternion, Line, Matrix8, Quaternion, UNIT_TOLERANCE, Vec3, Vector8};
pub use error::DqError;
pub use scalar::Scalar;
pub use scalar::special;
