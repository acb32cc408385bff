//! What `ccrobot simulate` writes: the scenario file read with its robot, the states as CSV
//! (units in every header), and the figure (stations against time, and the backbone at a few
//! instants, to scale).

use std::path::Path;

use cc_robot::Chain;
use cc_robot::dynamics::{ScenarioFile, Snapshot};

use crate::AppError;

/// A scenario file read from `path`, and its robot: `robot` names a robot file (relative to
/// the scenario file) or a built-in robot; `robot_override` (a path or a name) replaces it.
///
/// Errors: [`AppError::Input`] for a file that cannot be read, a scenario that does not
/// parse or check, no robot, or a robot that does not load.
pub fn read_scenario(path: &Path, robot_override: Option<&Path>) -> Result<(Chain, ScenarioFile), AppError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| AppError::Input(format!("cannot read the scenario {}: {e}", path.display())))?;
    let file = ScenarioFile::from_toml(&text).map_err(|e| AppError::Input(format!("{}: {e}", path.display())))?;
    let robot = match (robot_override, &file.robot) {
        (Some(r), _) => r.to_path_buf(),
        (None, Some(r)) => {
            let named = Path::new(r);
            let is_name = !r.contains(['/', '.']);
            if is_name { named.to_path_buf() } else { path.parent().unwrap_or(Path::new(".")).join(named) }
        }
        (None, None) => {
            return Err(AppError::Input(format!(
                "{}: the scenario names no `robot` (a robot file or a built-in robot), and no --robot is given",
                path.display()
            )));
        }
    };
    let name = robot.to_str().filter(|p| !p.contains(['/', '.']));
    let chain = match name.and_then(cc_robot::presets::by_name) {
        Some(chain) => chain,
        None => Chain::from_file(&robot).map_err(AppError::Robot)?,
    };
    Ok((chain, file))
}

/// The CSV of `states`: time (s); each station's position (mm) and rotation (quaternion
/// w, x, y, z); the tip's position; each tendon's tension (N), by label; the rod's kinetic,
/// strain and gravitational energy (N mm = mJ).
///
/// ```
/// let state = cc_robot::dynamics::Snapshot { tensions: vec![0.5], ..Default::default() };
/// let csv = ccrobot::simulation_output::csv(&[state], &["l1.1".to_owned()]);
/// assert_eq!(
///     csv,
///     "t_s,tip_x_mm,tip_y_mm,tip_z_mm,l1.1_tension_N,kinetic_Nmm,strain_Nmm,gravity_Nmm\n0,0,0,0,0.5,0,0,0\n"
/// );
/// ```
#[must_use]
pub fn csv(states: &[Snapshot], labels: &[String]) -> String {
    use std::fmt::Write;
    let mut out = String::from("t_s");
    if let Some(first) = states.first() {
        for s in &first.stations {
            for c in ["x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz"] {
                let _ = write!(out, ",s{}_{c}", s.s);
            }
        }
    }
    out.push_str(",tip_x_mm,tip_y_mm,tip_z_mm");
    for l in labels {
        let _ = write!(out, ",{l}_tension_N");
    }
    out.push_str(",kinetic_Nmm,strain_Nmm,gravity_Nmm\n");
    for state in states {
        let _ = write!(out, "{}", state.t);
        for s in &state.stations {
            let (p, q) = (s.position(), s.rotation());
            for v in p.iter().chain(&q) {
                let _ = write!(out, ",{v}");
            }
        }
        for v in state.tip_position() {
            let _ = write!(out, ",{v}");
        }
        for t in &state.tensions {
            let _ = write!(out, ",{t}");
        }
        let e = &state.energy;
        let _ = writeln!(out, ",{},{},{}", e.kinetic, e.strain, e.gravity);
    }
    out
}

/// Writes `text` to `path`.
pub fn write(path: &Path, text: &str) -> Result<(), AppError> {
    std::fs::write(path, text)
        .map_err(|e| AppError::Output { path: path.display().to_string(), message: e.to_string() })
}

/// The figure: each station's (and the tip's) x, y and z against time, and the backbone at
/// the given instants in the x-z plane, to scale.
pub fn plot(path: &Path, states: &[Snapshot], shapes: &[(f64, Vec<[f64; 3]>)]) -> Result<(), AppError> {
    use crate::plot::{Panel, Series, line_chart_rows};
    let mut series = Vec::new();
    let count = states.first().map_or(0, |s| s.stations.len());
    for axis in 0..3 {
        let name = ["x", "y", "z"][axis];
        for k in 0..count {
            let s = states[0].stations[k].s;
            let points = states.iter().map(|st| (st.t, st.stations[k].position()[axis])).collect();
            series.push((axis, Series::new(format!("{name} at s = {s} mm"), points)));
        }
        let tip = states.iter().map(|st| (st.t, st.tip_position()[axis])).collect();
        series.push((axis, Series::new(format!("tip {name}"), tip)));
    }
    let mut panels: Vec<Panel> = (0..3)
        .map(|axis| {
            let mine: Vec<Series> =
                series.iter().filter(|(a, _)| *a == axis).enumerate().map(|(i, (_, s))| s.clone().styled(i)).collect();
            Panel::new(
                format!("{} against time", ["x", "y", "z"][axis]),
                "t [s]",
                format!("{} [mm]", ["x", "y", "z"][axis]),
                mine,
            )
        })
        .collect();
    let backbones = shapes
        .iter()
        .enumerate()
        .map(|(i, (t, nodes))| {
            Series::new(format!("t = {t} s"), nodes.iter().map(|p| (p[0], p[2])).collect()).styled(i)
        })
        .collect();
    panels
        .push(Panel::new("the backbone at a few instants (x-z, to scale)", "x [mm]", "z [mm]", backbones).equal_axes());
    line_chart_rows(path, &panels, 2, 1500, &[450, 900])
}
