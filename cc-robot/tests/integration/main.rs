//! The integration tests of cc-robot, in one binary (one link, and the generic code
//! they instantiate compiled once): a module per former test file.

mod batches;
mod common;
mod dynamics;
mod forward_kinematics;
mod jacobians;
mod joints;
mod loads;
mod robot_files;
mod scene;
mod statics;
mod task_jacobians;
mod tendon_maps;
mod urdf;
