//! The front ends that make robots: TOML robot files ([`robot_file`]), the items that
//! [`continuum_robot!`](crate::continuum_robot) expansions name ([`macro_support`]), the
//! built-in robots ([`presets`]), robots declared with the macro ([`examples`]) and the
//! rigid joints of URDF files ([`urdf`]).
//!
//! Each reads or writes the one description of `cc-description`, which holds every rule;
//! nothing here validates a robot on its own. May use every folder below: `kinematics`
//! (the macro's generated impls), `chain`, `space`, `model` and `error`.

pub mod examples;
mod limited_read;
pub mod macro_support;
pub mod presets;
pub mod robot_file;
pub mod urdf;
