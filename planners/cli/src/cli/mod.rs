//! The `ccrobot` command-line program: `fk`, `jacobian`, `tendons`, `frames`, `ik`, `plan`, `workspace`,
//! `statics`, `simulate`, `reproduce`, `bench`, `codegen`, `view`. Bad input exits with status 2 and one line on stderr.

mod args;
mod bench;
mod calibrate;
mod codegen;
mod commands;
mod frames;
mod obstacles;
mod simulate;
mod statics;
mod view;
mod workspace;

use std::ffi::OsString;

use clap::{Parser, Subcommand};

pub use args::Common;
pub use codegen::generate;

/// Exact, fast kinematics of tendon-driven continuum robots (mm, rad).
#[derive(Debug, Parser)]
#[command(
    name = "ccrobot",
    version,
    about = "Exact, fast kinematics of tendon-driven continuum robots with dual quaternions (mm, rad)",
    propagate_version = true
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Forward kinematics: the tip frame in the base frame.
    Fk(commands::FkArgs),
    /// The geometric Jacobian [J_v; J_w] (6 x n), rows vx, vy, vz, wx, wy, wz.
    Jacobian(commands::FkArgs),
    /// Tendon shortening from a configuration, or a configuration from tendon shortenings.
    Tendons(commands::TendonArgs),
    /// The frame after every joint (joint, label) and frames evenly spaced along the
    /// backbone (section, arc fraction s), in the order of the links: position, rotation,
    /// optionally each frame's position Jacobian.
    Frames(frames::FramesArgs),
    /// Inverse kinematics (exit status 3 when not converged).
    Ik(commands::IkArgs),
    /// A quintic task-space trajectory to a target: CSV, PNG and a summary.
    Plan(commands::PlanArgs),
    /// The reachable workspace: seeded samples inside every limit, tip positions in parallel,
    /// density maps of the x-z, y-z and x-y projections (PNG), throughput.
    Workspace(workspace::WorkspaceArgs),
    /// Reproduce the paper's Table 1, Fig. 5 and Fig. 6 (CSV, Markdown, PNG).
    Reproduce(commands::ReproduceArgs),
    /// Time the core operations in-process (median of repeated runs).
    Bench(bench::BenchArgs),
    /// The tip pose or geometric Jacobian as straight-line Rust, C, JavaScript or LaTeX.
    Codegen(codegen::CodegenArgs),
    /// One self-contained web page of the robot: 3-D view, a slider per coordinate, a
    /// draggable IK target, the scene, plan playback (works offline from file://).
    View(view::ViewArgs),
    /// The shape under tendon tensions and a tip load: constant curvature or Cosserat rod
    /// (exit status 3 when not converged).
    Statics(statics::StaticsArgs),
    /// A robot in time under a scenario file (Cosserat-rod dynamics, BDF-alpha): CSV, PNG
    /// and a summary (exit status 3 when a step does not converge).
    Simulate(simulate::SimulateArgs),
    /// Fit a robot's parameters to a recording of the real robot (tendon pulls and a
    /// measured point), judged on another recording; writes the calibrated robot file.
    Calibrate(calibrate::CalibrateArgs),
    /// From a recording that pulls one actuator at a time: which actuator each pull moved,
    /// and where the measured point went (the direction of each tendon).
    Identify(calibrate::IdentifyArgs),
    /// Every backbone sample point's distance to a scene's obstacles, and the nearest (exit
    /// status 3 when a point is inside the margin).
    Clearance(obstacles::ClearanceArgs),
    /// A closed-loop QP controller run to a target, among a scene's obstacles (exit status 3
    /// when the target is not reached).
    Control(obstacles::ControlArgs),
}

/// A failure of a command: bad input (exit 2) or a failed operation (exit 1).
#[derive(Debug)]
pub enum CliError {
    /// Bad input: exit status 2.
    Input(String),
    /// Something failed while running: exit status 1.
    Failed(String),
}

impl From<cc_robot::RobotError> for CliError {
    fn from(e: cc_robot::RobotError) -> Self {
        Self::Input(e.to_string())
    }
}

impl From<cc_robot::SceneError> for CliError {
    fn from(e: cc_robot::SceneError) -> Self {
        Self::Input(e.to_string())
    }
}

impl From<planners::PlanError> for CliError {
    fn from(e: planners::PlanError) -> Self {
        match e {
            planners::PlanError::Qp { .. } => Self::Failed(e.to_string()),
            other => Self::Input(other.to_string()),
        }
    }
}

impl From<crate::AppError> for CliError {
    fn from(e: crate::AppError) -> Self {
        match e {
            crate::AppError::Plan(p) => p.into(),
            crate::AppError::Robot(r) => r.into(),
            crate::AppError::Input(m) => Self::Input(m),
            // an output path that cannot be written is the user's to fix: bad input
            e @ crate::AppError::Output { .. } => Self::Input(e.to_string()),
            other => Self::Failed(other.to_string()),
        }
    }
}

/// Runs the program on `args` (the first is the program name) and returns the exit status.
///
/// ```
/// let status = ccrobot::cli::run(["ccrobot", "fk", "--q=0,0,0,0", "--json"]);
/// assert_eq!(status, 0);
/// assert_eq!(ccrobot::cli::run(["ccrobot", "fk", "--q=1,2"]), 2);
/// ```
pub fn run<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    use clap::{CommandFactory as _, FromArgMatches as _};
    // a negative number is a value (`--duration -1` gets the option's range message, not
    // "unexpected argument"); no option of ccrobot's is spelled like a number
    let parsed = Cli::command()
        .mut_subcommands(|c| c.allow_negative_numbers(true))
        .try_get_matches_from(args)
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    let _ = e.print();
                    0
                }
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    // bad input: one line, as everywhere
                    eprintln!(
                        "ccrobot: a command is needed: fk, jacobian, tendons, frames, ik, plan, control, clearance, workspace, statics, calibrate, identify, reproduce, bench, codegen or view (see 'ccrobot --help')"
                    );
                    2
                }
                _ => {
                    // clap's first paragraph, on one line (it names the offending argument)
                    let text = e.to_string();
                    let first: Vec<&str> = text.lines().take_while(|l| !l.trim().is_empty()).map(str::trim).collect();
                    let line = first.join(" ");
                    eprintln!("ccrobot: {} (see 'ccrobot --help')", line.trim_start_matches("error: "));
                    2
                }
            };
        }
    };
    let outcome = match cli.command {
        Command::Fk(a) => commands::fk(&a),
        Command::Jacobian(a) => commands::jacobian(&a),
        Command::Tendons(a) => commands::tendons(&a),
        Command::Frames(a) => frames::frames(&a),
        Command::Ik(a) => commands::ik(&a),
        Command::Plan(a) => commands::plan(&a),
        Command::Workspace(a) => workspace::workspace(&a),
        Command::Reproduce(a) => commands::reproduce(&a),
        Command::Bench(a) => bench::bench(&a),
        Command::Codegen(a) => codegen::codegen(&a),
        Command::View(a) => view::view(&a),
        Command::Statics(a) => statics::statics(&a),
        Command::Simulate(a) => simulate::simulate(&a),
        Command::Calibrate(a) => calibrate::calibrate(&a),
        Command::Identify(a) => calibrate::identify(&a),
        Command::Clearance(a) => obstacles::clearance(&a),
        Command::Control(a) => obstacles::control(&a),
    };
    match outcome {
        Ok(status) => status,
        Err(CliError::Input(m)) => {
            eprintln!("ccrobot: {}", m.replace('\n', " "));
            2
        }
        Err(CliError::Failed(m)) => {
            eprintln!("ccrobot: {}", m.replace('\n', " "));
            1
        }
    }
}
