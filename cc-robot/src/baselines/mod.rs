//! Models to compare the dual-quaternion model against.
//!
//! Owns the paper's Denavit-Hartenberg and DH-Taylor baselines ([`DhModel`], `dh`: each
//! section as five DH joints multiplied as 4x4 matrices, implementing
//! [`Kinematics`](crate::Kinematics) in `(phi, delta)` only), and the independent
//! homogeneous-matrix reference ([`reference`]) that the tests and the Fig. 5 reproduction
//! compare every model with. Neither shares code with the dual-quaternion model.
//!
//! May use: `kinematics`, `chain`, `space`, `model` and `error`.

mod dh;
pub mod reference;

pub use dh::{DEFAULT_TAYLOR_ORDER, DhModel, DhVariant, HomogeneousMatrix};
