//! The integration tests of ccrobot, in one binary (one link, and the generic code
//! they instantiate compiled once): a module per former test file.

mod cli;
mod codegen;
mod fuzz_cli;
mod reference;
mod reproduce;
