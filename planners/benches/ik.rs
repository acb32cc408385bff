//! IK benches.
fn main() {}
