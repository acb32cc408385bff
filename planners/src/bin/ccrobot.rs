//! The ccrobot CLI.
fn main() {}
