//! # ccrobot
//!
//! The `ccrobot` application on top of the libraries: the command line ([`cli`]), the
//! reproduction of the paper's Table 1, Fig. 5 and Fig. 6 ([`reproduce`]), the plots
//! ([`plot`]) and the in-process benchmark harness (`ccrobot bench`). It is its own package
//! so that `planners` stays a lean library: a crate that needs IK and planning does not
//! compile clap, plotters, indicatif or serde_json.
//!
//! ```
//! assert_eq!(ccrobot::cli::run(["ccrobot", "fk", "--q=0,0,0,0", "--json"]), 0);
//! ```

pub mod calibration_plot;
pub mod cli;
mod error;
pub mod figures;
/// The generated Rust of the paper's robot (`ccrobot codegen --lang rust --what all`):
/// `paper_fk` and `paper_jacobian`, compiled in for `ccrobot bench` and checked by the tests
/// against the generic path.
pub mod generated {
    include!("generated/paper.rs");
}
pub mod obstacles_plot;
pub mod plot;
pub mod reference_fk;
pub mod reproduce;
pub mod simulation_output;
pub mod sorosim;
pub mod sorosim_release;
pub mod statics_plot;
pub mod till;
pub mod trajectory_plot;
pub mod view;
pub mod workspace;

pub use error::AppError;
