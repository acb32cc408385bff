//! The integration tests of the workspace, in one binary (one link, and the generic code
//! they instantiate compiled once): a module per former test file.

mod architecture;
mod fuzz;
mod macro_robots;
mod python_fixtures;
