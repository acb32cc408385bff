//! The integration tests of planners, in one binary (one link, and the generic code
//! they instantiate compiled once): a module per former test file.

mod ik;
mod ik_targets;
mod joints;
mod obstacles;
mod one_motion;
mod qp_restarts;
mod trajectory;
