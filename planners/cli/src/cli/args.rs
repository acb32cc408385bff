//! Options shared by the commands, and parsing of number lists.

use std::path::PathBuf;

use cc_robot::{Chain, CoordinateRole, Coordinates, DEFAULT_TAYLOR_ORDER, presets};
use clap::Args;

use super::CliError;
use planners::{AnyModel, ModelKind};

/// The robot and its coordinates.
#[derive(Debug, Clone, Args)]
pub struct RobotArgs {
    /// A TOML robot file, a URDF file (`.urdf`, with --tip-link), or a built-in robot by
    /// name: paper, paper_through, peer, lwr4, panda, catheter, lwr4_tdcr (default: paper, the
    /// paper's two-section robot).
    #[arg(long, value_name = "FILE")]
    pub robot: Option<PathBuf>,
    /// With a URDF --robot: the link where the chain ends (its joints from the base link to
    /// this one are the coordinates; lengths in the file's metres become mm).
    #[arg(long, value_name = "LINK")]
    pub tip_link: Option<String>,
    /// With a URDF --robot: the link where the chain starts (default: the tree's root).
    #[arg(long, value_name = "LINK")]
    pub base_link: Option<String>,
    /// Coordinates of --q and of the output, for every section: phi-delta or uv (default: the
    /// robot file's, per section; phi-delta for the built-in robot).
    #[arg(long, value_name = "phi-delta|uv")]
    pub coords: Option<String>,
}

impl RobotArgs {
    /// The robot, in the requested coordinates if `--coords` is given (else its own).
    pub fn chain(&self) -> Result<Chain, CliError> {
        let coords = match self.coords.as_deref() {
            None => None,
            // the command line keeps its hyphenated spelling; the file word is accepted too
            Some("phi-delta" | "phi_delta") => Some(Coordinates::PhiDelta),
            Some("uv") => Some(Coordinates::BendingVector),
            Some(other) => return Err(CliError::Input(format!("--coords must be phi-delta or uv, got {other:?}"))),
        };
        let urdf = self.robot.as_deref().is_some_and(is_urdf);
        let chain = match (&self.robot, self.tip_link.as_deref()) {
            (Some(path), Some(tip)) if urdf => Chain::from_urdf(path, self.base_link.as_deref(), tip)?,
            (Some(path), None) if urdf => {
                return Err(CliError::Input(format!(
                    "{}: a URDF robot needs --tip-link LINK, the link where the chain ends",
                    path.display()
                )));
            }
            _ if self.tip_link.is_some() || self.base_link.is_some() => {
                return Err(CliError::Input(
                    "--tip-link and --base-link go with a URDF --robot (a file ending in .urdf)".into(),
                ));
            }
            (Some(path), _) => robot(path)?,
            (None, _) => presets::paper_robot(),
        };
        Ok(match coords {
            Some(c) => chain.with_coordinates(c),
            None => chain,
        })
    }
}

/// Robot, coordinates, model and output format.
#[derive(Debug, Clone, Args)]
pub struct Common {
    /// The robot and its coordinates.
    #[command(flatten)]
    pub robot: RobotArgs,
    /// Kinematic model: dq, dh or dh-taylor.
    #[arg(long, default_value = "dq", value_name = "dq|dh|dh-taylor")]
    pub model: String,
    /// Truncation order of the dh-taylor model (highest power of phi kept).
    #[arg(long, default_value_t = DEFAULT_TAYLOR_ORDER)]
    pub taylor_order: u32,
    /// Print one JSON object on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
}

impl Common {
    /// The robot, in the requested coordinates if `--coords` is given (else its own).
    pub fn chain(&self) -> Result<Chain, CliError> {
        self.robot.chain()
    }

    /// The requested model of the robot.
    pub fn model(&self) -> Result<AnyModel, CliError> {
        self.model_of(&self.chain()?)
    }
    /// The requested model of `chain` (the robot of [`chain`](Self::chain), read once).
    pub fn model_of(&self, chain: &Chain) -> Result<AnyModel, CliError> {
        let kind = ModelKind::parse(&self.model)
            .ok_or_else(|| CliError::Input(format!("--model must be dq, dh or dh-taylor, got {:?}", self.model)))?;
        if kind != ModelKind::Dq
            && cc_robot::Kinematics::space(chain).kinds().iter().any(|k| k.role == CoordinateRole::U)
        {
            return Err(CliError::Input(
                "the DH models exist only in phi-delta coordinates: use --coords phi-delta".into(),
            ));
        }
        Ok(AnyModel::new(chain, kind, self.taylor_order)?)
    }
}

/// Whether `path` names a URDF file (it ends in `.urdf`, any case).
fn is_urdf(path: &std::path::Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
}

/// The robot of `--robot`: a built-in one by name (a name without a path or extension),
/// else the robot file at `path` (a URDF needs its tip link: [`RobotArgs`] takes one, a
/// command without `--tip-link` says to write a robot file with a `urdf` link).
pub fn robot(path: &std::path::Path) -> Result<Chain, CliError> {
    if is_urdf(path) {
        return Err(CliError::Input(format!(
            "{}: this command reads a URDF through a robot file: write one with a link `kind = \"urdf\"`, `file`, \
             `tip_link`",
            path.display()
        )));
    }
    let name = path.to_str().filter(|p| !p.contains(['/', '.']));
    match name.and_then(presets::by_name) {
        Some(chain) => Ok(chain),
        None => Ok(Chain::from_file(path)?),
    }
}

/// Parses `v1,v2,...` into finite numbers; `what` names the option in errors.
pub fn numbers(text: &str, what: &str) -> Result<Vec<f64>, CliError> {
    text.split(',')
        .map(|t| {
            let t = t.trim();
            match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(v) => Err(CliError::Input(format!("{what}: {v} is not finite"))),
                Err(_) => {
                    Err(CliError::Input(format!("{what}: {t:?} is not a number (expected comma-separated numbers)")))
                }
            }
        })
        .collect()
}

/// Parses exactly `n` numbers.
pub fn exactly(text: &str, n: usize, what: &str) -> Result<Vec<f64>, CliError> {
    let v = numbers(text, what)?;
    if v.len() == n {
        Ok(v)
    } else {
        Err(CliError::Input(format!("{what} needs {n} comma-separated numbers, got {}", v.len())))
    }
}
