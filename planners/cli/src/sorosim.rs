//! SoRoSim's 500 equilibria of a steel rod (opencr-mujoco's reference data, MIT): the file,
//! read; each equilibrium solved by this project's Cosserat statics; the errors at every
//! station.
//!
//! How the file is read (established by which reading reproduces the numbers, see the
//! book's statics chapter): the rod lies along +x of the file's frame, so a file vector
//! `(x, y, z)` is `(y, z, x)` in the robot's base frame (the rod along +z; a proper rotation);
//! gravity is in m/s^2; each wrench's six numbers are `[moment (N m); force (N)]`, fixed in
//! the base frame, the first at the middle (0.3 m), the second at the tip; positions are in
//! metres, rounded to 0.1 mm (4 decimals), which bounds what any model can match.

use cc_robot::statics::{Load, PointLoad, Statics, StaticsModel, StaticsOptions};

use crate::AppError;

/// The reference file, compiled in (368 KB) so that `ccrobot reproduce` needs no files.
pub const STATICS_CSV: &str = include_str!("../data/sorosim-steel/statics.csv");

/// The robot of the reference: the steel rod in two halves of 300 mm (`tendons = 0`).
pub const ROD_TOML: &str = include_str!("../../../cc-robot/robots/sorosim_steel.toml");

/// One equilibrium of the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// Its label (`s001` ..).
    pub label: String,
    /// Gravity (m/s^2, robot base frame).
    pub gravity: [f64; 3],
    /// Moment (N mm) and force (N) at the middle, base frame.
    pub mid: ([f64; 3], [f64; 3]),
    /// Moment (N mm) and force (N) at the tip, base frame.
    pub tip: ([f64; 3], [f64; 3]),
    /// The stations: arc length (mm) and position (mm, base frame).
    pub stations: Vec<(f64, [f64; 3])>,
}

/// A file vector `(x, y, z)` in the robot's base frame: `(y, z, x)` (SoRoSim's rod lies
/// along its x; the robot's backbone along z). The release runs read theirs the same way.
pub(crate) fn to_base(v: [f64; 3]) -> [f64; 3] {
    [v[1], v[2], v[0]]
}

/// Reads the file: the arc lengths of row 2, then six rows per equilibrium.
///
/// ```
/// let all = ccrobot::sorosim::read(ccrobot::sorosim::STATICS_CSV).unwrap();
/// assert_eq!(all.len(), 500);
/// assert_eq!(all[0].stations.len(), 14);
/// assert_eq!(all[0].stations[13].0, 600.0);
/// ```
pub fn read(text: &str) -> Result<Vec<Equilibrium>, AppError> {
    let bad = |line: usize, why: &str| AppError::Data(format!("SoRoSim statics, line {}: {why}", line + 1));
    let rows: Vec<Vec<&str>> = text.lines().map(|l| l.split(',').collect()).collect();
    if rows.len() < 2 || rows[1].first() != Some(&"arclength") {
        return Err(bad(1, "the second row must be `arclength`"));
    }
    let number = |line: usize, cell: &str| cell.trim().parse::<f64>().map_err(|_| bad(line, "not a number"));
    let fractions: Vec<f64> = rows[1][4..].iter().map(|c| number(1, c)).collect::<Result<_, _>>()?;
    let half = 300.0;
    let arcs: Vec<f64> =
        fractions.iter().enumerate().map(|(k, f)| if k < 7 { half * f } else { half + half * f }).collect();
    let mut out = Vec::new();
    for (block, chunk) in rows[2..].chunks(6).enumerate() {
        let line = 2 + 6 * block;
        if chunk.len() != 6 || chunk.iter().any(|r| r.len() != 4 + arcs.len()) {
            return Err(bad(line, "an equilibrium needs six full rows (EulX, EulY, EulZ, Px, Py, Pz)"));
        }
        let label = chunk[0][0].strip_prefix("EulX_").unwrap_or(chunk[0][0]).to_owned();
        let column = |c: usize| -> Result<[f64; 6], AppError> {
            let mut v = [0.0; 6];
            for (k, row) in chunk.iter().enumerate() {
                v[k] = number(line + k, row[c])?;
            }
            Ok(v)
        };
        let g = column(1)?;
        let wrench = |w: [f64; 6]| (to_base([w[0], w[1], w[2]]).map(|m| m * 1e3), to_base([w[3], w[4], w[5]]));
        let stations = (0..arcs.len())
            .map(|k| {
                let p = column(4 + k)?;
                Ok((arcs[k], to_base([p[3], p[4], p[5]]).map(|x| x * 1e3)))
            })
            .collect::<Result<_, AppError>>()?;
        out.push(Equilibrium {
            label,
            gravity: to_base([g[3], g[4], g[5]]),
            mid: wrench(column(2)?),
            tip: wrench(column(3)?),
            stations,
        });
    }
    Ok(out)
}

/// The load of an equilibrium on the rod (both wrenches fixed in the base frame).
#[must_use]
pub fn load(e: &Equilibrium) -> Load {
    Load::tensions(Vec::new())
        .with_gravity(e.gravity)
        .with_point_load(PointLoad::new(300.0, e.mid.1, e.mid.0))
        .with_point_load(PointLoad::new(600.0, e.tip.1, e.tip.0))
}

/// One equilibrium compared: the largest and every station's distance (mm).
#[derive(Debug, Clone, PartialEq)]
pub struct Compared {
    /// The reference's label.
    pub label: String,
    /// Distance of each station from the reference's (mm), in the file's order.
    pub errors: Vec<f64>,
    /// Computed station positions (mm, base frame).
    pub computed: Vec<[f64; 3]>,
    /// Newton iterations.
    pub iterations: usize,
}

/// Solves every equilibrium in `all` with the Cosserat model and compares the stations.
///
/// ```
/// let all = ccrobot::sorosim::read(ccrobot::sorosim::STATICS_CSV).unwrap();
/// let c = ccrobot::sorosim::compare(&all[..3]).unwrap();
/// assert!(c.iter().all(|e| e.errors.iter().all(|d| *d < 0.5)));
/// ```
pub fn compare(all: &[Equilibrium]) -> Result<Vec<Compared>, AppError> {
    let statics = rod()?;
    all.iter().map(|e| compare_one(&statics, e)).collect()
}

/// The rod of the reference, prepared for statics.
fn rod() -> Result<Statics, AppError> {
    Ok(Statics::new(&cc_robot::Chain::from_toml(ROD_TOML)?)?)
}

/// One equilibrium solved on `statics` and compared.
fn compare_one(statics: &Statics, e: &Equilibrium) -> Result<Compared, AppError> {
    let arcs: Vec<f64> = e.stations.iter().map(|(s, _)| *s).collect();
    let shape = statics.solve_with_stations(&load(e), StaticsModel::Cosserat, &StaticsOptions::default(), &arcs)?;
    let computed: Vec<[f64; 3]> = shape.stations.iter().map(cc_robot::statics::Station::position).collect();
    let errors = computed.iter().zip(&e.stations).map(|(c, (_, r))| dq_core::vec3::distance(*c, *r)).collect();
    Ok(Compared { label: e.label.clone(), errors, computed, iterations: shape.iterations })
}

/// What [`reproduce`] found: the errors over all stations, and the files written.
#[derive(Debug, Clone, PartialEq)]
pub struct SorosimReport {
    /// Equilibria solved (all converge, or the reproduction fails).
    pub equilibria: usize,
    /// Largest station error (mm).
    pub max_error_mm: f64,
    /// Median station error (mm).
    pub median_error_mm: f64,
    /// Equilibria with a station more than 0.5 mm from the reference.
    pub over_half_mm: usize,
    /// Median solve time of one equilibrium (s).
    pub median_time_s: f64,
    /// `sorosim.csv`, `sorosim.png`.
    pub files: Vec<std::path::PathBuf>,
}

/// Solves all 500 equilibria, writes `sorosim.csv` (one row per equilibrium: its largest and
/// mean station error, Newton iterations, time) and `sorosim.png` (four equilibria: the
/// computed backbone as a line, the reference stations as circles, to scale) into `out`.
pub fn reproduce(out: &std::path::Path) -> Result<SorosimReport, AppError> {
    use std::fmt::Write as _;
    let all = read(STATICS_CSV)?;
    let statics = rod()?;
    let mut times = Vec::with_capacity(all.len());
    let mut compared = Vec::with_capacity(all.len());
    for e in &all {
        let start = std::time::Instant::now();
        compared.push(compare_one(&statics, e)?);
        times.push(start.elapsed().as_secs_f64());
    }
    let mut csv = String::from("label,max_error_mm,mean_error_mm,iterations,time_s\n");
    let mut errors = Vec::new();
    for (c, t) in compared.iter().zip(&times) {
        let max = c.errors.iter().copied().fold(0.0, f64::max);
        let mean = c.errors.iter().sum::<f64>() / c.errors.len() as f64;
        let _ = writeln!(csv, "{},{max},{mean},{},{t}", c.label, c.iterations);
        errors.extend(c.errors.iter().copied());
    }
    errors.sort_by(f64::total_cmp);
    times.sort_by(f64::total_cmp);
    let csv_path = out.join("sorosim.csv");
    std::fs::write(&csv_path, csv)
        .map_err(|e| AppError::Output { path: csv_path.display().to_string(), message: e.to_string() })?;
    let png_path = out.join("sorosim.png");
    figure(&png_path, &statics, &all[..4])?;
    Ok(SorosimReport {
        equilibria: compared.len(),
        max_error_mm: errors.last().copied().unwrap_or(0.0),
        median_error_mm: errors.get(errors.len() / 2).copied().unwrap_or(0.0),
        over_half_mm: compared.iter().filter(|c| c.errors.iter().any(|d| *d > 0.5)).count(),
        median_time_s: times.get(times.len() / 2).copied().unwrap_or(0.0),
        files: vec![csv_path, png_path],
    })
}

/// The backbones of `shown` (computed at 61 stations) over their reference stations.
fn figure(path: &std::path::Path, statics: &Statics, shown: &[Equilibrium]) -> Result<(), AppError> {
    use crate::plot::{Marker, Panel, Series, Stroke, line_charts};
    let dense: Vec<f64> = (0..=60).map(|k| 10.0 * f64::from(k)).collect();
    let mut curves = Vec::new();
    for e in shown {
        let shape =
            statics.solve_with_stations(&load(e), StaticsModel::Cosserat, &StaticsOptions::default(), &dense)?;
        curves.push(shape.stations.iter().map(cc_robot::statics::Station::position).collect::<Vec<_>>());
    }
    let projection = |axis: usize, title: &str, x_label: &str, named: bool| {
        let mut series = Vec::new();
        for (k, (e, curve)) in shown.iter().zip(&curves).enumerate() {
            let name = |text: String| if named { text } else { String::new() };
            series.push(
                Series::new(
                    name(format!("{}: this project", e.label)),
                    curve.iter().map(|p| (p[axis], p[2])).collect(),
                )
                .with_color(k),
            );
            series.push(
                Series::new(
                    name(format!("{}: SoRoSim stations", e.label)),
                    e.stations.iter().map(|(_, p)| (p[axis], p[2])).collect(),
                )
                .with_color(k)
                .with_stroke(Stroke::None)
                .with_marker(Marker::Circle),
            );
        }
        Panel::new(title, x_label, "z [mm]", series).equal_axes()
    };
    let panels = [
        projection(0, "steel rod under gravity and two wrenches, x-z projection", "x [mm]", false),
        projection(1, "y-z projection: Cosserat statics (lines), SoRoSim (circles)", "y [mm]", true),
    ];
    line_charts(path, &panels, 2, (1500, 800))
}
