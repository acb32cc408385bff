//! The algebra of rigid motions, generic over the scalar.
//!
//! Owns [`Quaternion`] and [`DualQuaternion`] (products, conjugates, rigid motion of points,
//! paper Eq. 1-5), their exponentials, logarithms, powers and ScLERP (`quaternion_exp`,
//! `dual_quaternion_exp`: finite and accurate at the identity and at half turns), Pluecker
//! [`Line`]s, the 8x8 Hamilton matrices (`hamilton`) and small 3-vector helpers ([`vec3`]).
//!
//! May use: `scalar`, `ad` (the dual numbers that the dual unit shares with forward-mode
//! AD) and `error`. It knows no robot and no outside library except `num-traits`.

mod dual_quaternion;
mod dual_quaternion_exp;
mod hamilton;
mod line;
mod quaternion;
mod quaternion_exp;
pub mod vec3;

pub use dual_quaternion::DualQuaternion;
pub use dual_quaternion_exp::UNIT_TOLERANCE;
pub use hamilton::{Matrix8, Vector8};
pub use line::Line;
pub use quaternion::Quaternion;
pub use vec3::Vec3;
