//! The integration tests of dq-core, in one binary (one link, and the generic code
//! they instantiate compiled once): a module per former test file.

mod algebra_laws;
mod common;
mod derivative_rules;
mod edge_cases;
mod matrix_ad;
mod sin_cos_kernel;
mod symbolic;
