//! `ccrobot view`: the robot as one self-contained web page.

use std::path::PathBuf;

use clap::Args;

use super::CliError;
use super::args::RobotArgs;
use crate::view::{PlanData, SimulationData, page, simulation_page};

/// `view`.
#[derive(Debug, Args)]
pub struct ViewArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// A scene file (TOML): its obstacles are drawn.
    #[arg(long, value_name = "FILE")]
    scene: Option<PathBuf>,
    /// A plan to play back: the JSON that `ccrobot plan --json` prints, for the same robot
    /// and coordinates.
    #[arg(long, value_name = "FILE.json", conflicts_with = "simulation")]
    plan: Option<PathBuf>,
    /// A simulation to play back: the JSON that `ccrobot simulate --json` prints (its
    /// backbones, drawn as they were computed), for the robot given with --robot.
    #[arg(long, value_name = "FILE.json")]
    simulation: Option<PathBuf>,
    /// The page to write.
    #[arg(long, value_name = "FILE.html", default_value = "robot.html")]
    out: PathBuf,
}

/// `ccrobot view`.
pub fn view(a: &ViewArgs) -> Result<i32, CliError> {
    let chain = a.robot.chain()?;
    let scene = a.scene.as_deref().map(super::obstacles::scene).transpose()?;
    let plan = match &a.plan {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError::Input(format!("cannot read the plan {}: {e}", path.display())))?;
            let plan = PlanData::from_json(&text).map_err(|e| CliError::Input(format!("{}: {e}", path.display())))?;
            Some(plan)
        }
        None => None,
    };
    let html = match &a.simulation {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError::Input(format!("cannot read the simulation {}: {e}", path.display())))?;
            let sim =
                SimulationData::from_json(&text).map_err(|e| CliError::Input(format!("{}: {e}", path.display())))?;
            simulation_page(&chain, scene.as_ref(), &sim)?
        }
        None => page(&chain, scene.as_ref(), plan.as_ref())?,
    };
    std::fs::write(&a.out, &html).map_err(|e| CliError::Input(format!("cannot write {}: {e}", a.out.display())))?;
    println!("wrote {} ({} kB): open it in a browser, no server needed", a.out.display(), html.len().div_ceil(1000));
    Ok(0)
}
