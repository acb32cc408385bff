//! SoRoSim's ten tip-release runs of the steel rod (opencr-mujoco's reference data, MIT): the
//! rod clamped, bent under gravity by a wrench at its middle and one at its tip, let go at
//! `t = 0` and sampled at 200 Hz for 10 s; each run simulated by this project's
//! [`Simulation`] and compared at the reference's samples.
//!
//! How a file is read (`data/sorosim-steel/dynamics/tip_release_K.txt`, tab-separated, 13
//! columns): line 1 holds the run's damping `d` (s) and its gravity (m/s^2, last three
//! columns); line 2 the wrenches held until `t = 0`, `[moment (N m); force (N)]` at the middle
//! (columns 2-7) and at the tip (8-13), fixed in space; then per sample the time and the
//! middle's and the tip's pose (three Euler angles, then the position in m, rounded to 0.1
//! mm). File vectors `(x, y, z)` are `(y, z, x)` in the robot's base frame, as for the statics
//! ([`crate::sorosim`]). The damping is `B = d K` ([`Damping::ratio`]).

use std::path::Path;

use cc_robot::Chain;
use cc_robot::dynamics::{Damping, HeldLoad, Scenario, Simulation};
use cc_robot::statics::PointLoad;
use dq_core::vec3;

use crate::AppError;
use crate::sorosim::to_base;

/// The ten runs, compiled in (1.9 MB) so that `ccrobot reproduce` needs no files.
pub const RUNS: [&str; 10] = [
    include_str!("../data/sorosim-steel/dynamics/tip_release_1.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_2.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_3.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_4.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_5.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_6.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_7.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_8.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_9.txt"),
    include_str!("../data/sorosim-steel/dynamics/tip_release_10.txt"),
];

/// The reference's sampling interval (s): 200 Hz.
pub const SAMPLE_INTERVAL: f64 = 0.005;

/// One reference run.
#[derive(Debug, Clone, PartialEq)]
pub struct Release {
    /// The damping `d` (s): `B = d K`.
    pub damping_ratio: f64,
    /// Gravity (m/s^2, base frame).
    pub gravity: [f64; 3],
    /// Moment (N mm) and force (N) held at the middle (300 mm), base frame.
    pub mid: ([f64; 3], [f64; 3]),
    /// Moment (N mm) and force (N) held at the tip (600 mm), base frame.
    pub tip: ([f64; 3], [f64; 3]),
    /// The samples: time (s), the middle's and the tip's position (mm, base frame).
    pub samples: Vec<(f64, [f64; 3], [f64; 3])>,
}

/// Reads one run.
///
/// ```
/// let run = ccrobot::sorosim_release::read(ccrobot::sorosim_release::RUNS[0]).unwrap();
/// assert_eq!(run.damping_ratio, 0.0041);
/// assert_eq!(run.samples.len(), 2001); // 10 s at 200 Hz
/// assert!((run.samples[0].2[2] - 538.4).abs() < 1e-9); // the tip, bent, at t = 0 (mm)
/// ```
pub fn read(text: &str) -> Result<Release, AppError> {
    let bad = |line: usize, why: &str| AppError::Data(format!("SoRoSim tip release, line {line}: {why}"));
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let v: Vec<f64> = line
            .split('\t')
            .map(|c| c.trim().parse::<f64>().map_err(|_| bad(i + 1, "not a number")))
            .collect::<Result<_, _>>()?;
        if v.len() != 13 || v.iter().any(|x| !x.is_finite()) {
            return Err(bad(i + 1, "13 finite numbers expected"));
        }
        rows.push(v);
    }
    if rows.len() < 3 {
        return Err(bad(rows.len() + 1, "a damping line, a wrench line and samples expected"));
    }
    let three = |v: &[f64]| to_base([v[0], v[1], v[2]]);
    let wrench = |v: &[f64]| (three(v).map(|m| m * 1e3), three(&v[3..]));
    let samples = rows[2..].iter().map(|r| (r[0], three(&r[4..]).map(|x| x * 1e3), three(&r[10..]).map(|x| x * 1e3)));
    Ok(Release {
        damping_ratio: rows[0][0],
        gravity: three(&rows[0][10..]),
        mid: wrench(&rows[1][1..7]),
        tip: wrench(&rows[1][7..13]),
        samples: samples.collect(),
    })
}

/// The settings of a comparison: time step (s), spatial nodes, BDF-alpha, simulated time (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Time step (s); a divisor of the 5 ms sampling interval.
    pub dt: f64,
    /// Spatial nodes.
    pub nodes: usize,
    /// BDF-alpha's `alpha`.
    pub alpha: f64,
    /// Simulated time (s), at most the run's 10 s.
    pub duration: f64,
}

impl Default for Settings {
    /// 1 ms (the issue's coarsest), 21 nodes (21 and 81 nodes differ by under 0.01 mm here),
    /// BDF2, the whole 10 s.
    fn default() -> Self {
        Self { dt: 0.001, nodes: 21, alpha: 0.0, duration: 10.0 }
    }
}

/// The steel rod of the reference (the statics' robot file).
///
/// ```
/// assert_eq!(ccrobot::sorosim_release::rod().unwrap().sections().count(), 2); // two halves of 300 mm
/// ```
pub fn rod() -> Result<Chain, AppError> {
    Ok(Chain::from_toml(crate::sorosim::ROD_TOML)?)
}

/// The run as a scenario: its gravity, damping and two wrenches held until `t = 0`, the
/// middle and the tip as stations.
///
/// ```
/// use ccrobot::sorosim_release::{read, scenario, Settings, RUNS};
/// let s = scenario(&read(RUNS[0]).unwrap(), &Settings::default());
/// assert_eq!((s.steps(), s.stations.clone(), s.damping.ratio), (10_000, vec![300.0, 600.0], 0.0041));
/// ```
#[must_use]
pub fn scenario(run: &Release, settings: &Settings) -> Scenario {
    let held = |at: f64, (moment, force): ([f64; 3], [f64; 3])| HeldLoad {
        load: PointLoad::new(at, force, moment),
        until: Some(0.0),
    };
    Scenario {
        duration: settings.duration,
        dt: settings.dt,
        nodes: settings.nodes,
        alpha: settings.alpha,
        gravity: run.gravity,
        damping: Damping { ratio: run.damping_ratio, ..Damping::default() },
        stations: vec![300.0, 600.0],
        loads: vec![held(300.0, run.mid), held(600.0, run.tip)],
        ..Scenario::default()
    }
}

/// One sample of a comparison: this project's positions at a reference sample's time and
/// their distances from the reference's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// The middle (mm, base frame).
    pub mid: [f64; 3],
    /// The tip (mm, base frame).
    pub tip: [f64; 3],
    /// Distance of the middle from the reference's (mm).
    pub mid_distance: f64,
    /// Distance of the tip from the reference's (mm).
    pub tip_distance: f64,
}

/// One run simulated and compared at the reference's samples.
#[derive(Debug, Clone, PartialEq)]
pub struct ReleaseComparison {
    /// RMS distance of the middle (mm) over the samples compared.
    pub mid_rms: f64,
    /// RMS distance of the tip (mm).
    pub tip_rms: f64,
    /// Mean distance of the tip (mm): opencr-mujoco's measure.
    pub tip_mean: f64,
    /// Largest distance of the middle and of the tip (mm).
    pub worst: (f64, f64),
    /// Per reference sample, from `t = 0`.
    pub samples: Vec<Sample>,
    /// Simulated time (s).
    pub simulated: f64,
    /// Wall time of the simulation (s).
    pub seconds: f64,
}

/// Simulates `run` with `settings` and compares the middle and the tip at every reference
/// sample up to `settings.duration`.
///
/// ```
/// use ccrobot::sorosim_release::{compare, read, Settings, RUNS};
/// let settings = Settings { dt: 0.005, duration: 0.05, ..Settings::default() };
/// let c = compare(&read(RUNS[0]).unwrap(), &settings).unwrap();
/// assert_eq!(c.samples.len(), 11);
/// assert!(c.samples[0].tip_distance < 0.2); // the held equilibrium (the file rounds to 0.1 mm)
/// ```
pub fn compare(run: &Release, settings: &Settings) -> Result<ReleaseComparison, AppError> {
    let per_sample = (SAMPLE_INTERVAL / settings.dt).round();
    if !(per_sample >= 1.0 && (per_sample * settings.dt - SAMPLE_INTERVAL).abs() < 1e-12) {
        return Err(AppError::Data(format!(
            "the time step {} s must divide the reference's 5 ms sampling interval",
            settings.dt
        )));
    }
    let per_sample = per_sample as usize;
    let scenario = scenario(run, settings);
    let start = std::time::Instant::now();
    let mut sim = Simulation::new(&rod()?, &scenario).map_err(|e| AppError::Data(e.to_string()))?;
    let mut ours = vec![positions(sim.snapshot())];
    let mut step = 0;
    while !sim.is_done() {
        let snap = sim.step().map_err(|e| AppError::Data(e.to_string()))?;
        step += 1;
        if step % per_sample == 0 {
            ours.push(positions(snap));
        }
    }
    let seconds = start.elapsed().as_secs_f64();
    let samples: Vec<Sample> = run
        .samples
        .iter()
        .zip(&ours)
        .map(|((t, mid, tip), (m, p))| Sample {
            t: *t,
            mid: *m,
            tip: *p,
            mid_distance: vec3::distance(*mid, *m),
            tip_distance: vec3::distance(*tip, *p),
        })
        .collect();
    let n = samples.len().max(1) as f64;
    let rms = |pick: fn(&Sample) -> f64| (samples.iter().map(|s| pick(s).powi(2)).sum::<f64>() / n).sqrt();
    let worst = |pick: fn(&Sample) -> f64| samples.iter().map(pick).fold(0.0, f64::max);
    Ok(ReleaseComparison {
        mid_rms: rms(|s| s.mid_distance),
        tip_rms: rms(|s| s.tip_distance),
        tip_mean: samples.iter().map(|s| s.tip_distance).sum::<f64>() / n,
        worst: (worst(|s| s.mid_distance), worst(|s| s.tip_distance)),
        simulated: step as f64 * settings.dt,
        seconds,
        samples,
    })
}

/// The middle's and the tip's positions of a snapshot (the scenario's two stations).
fn positions(snap: &cc_robot::dynamics::Snapshot) -> ([f64; 3], [f64; 3]) {
    let at = |k: usize| snap.stations.get(k).map_or([f64::NAN; 3], cc_robot::statics::Station::position);
    (at(0), at(1))
}

/// What `ccrobot reproduce` found over the runs.
#[derive(Debug, Clone, PartialEq)]
pub struct ReleaseReport {
    /// Per run (1 to 10): the comparison.
    pub runs: Vec<ReleaseComparison>,
    /// The median over the runs of the tip's RMS distance (mm).
    pub median_tip_rms: f64,
    /// The median of the middle's RMS distance (mm).
    pub median_mid_rms: f64,
    /// Simulated over wall time, all runs together.
    pub real_time_factor: f64,
    /// Lines for the terminal.
    pub lines: Vec<String>,
    /// `sorosim_release.csv`, `sorosim_release.png`.
    pub files: Vec<std::path::PathBuf>,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// `ccrobot reproduce`'s part: every run at the default [`Settings`] (`quick`: the first
/// 0.25 s of each, the first swing), `sorosim_release.csv` (per run: damping, RMS, mean and largest distances
/// of the middle and the tip, wall time) and `sorosim_release.png` (the run with the largest
/// tip RMS: its tip against the reference's; every run's tip distance against time).
pub fn reproduce(out: &Path, quick: bool) -> Result<ReleaseReport, AppError> {
    use std::fmt::Write as _;
    let settings = Settings { duration: if quick { 0.25 } else { 10.0 }, ..Settings::default() };
    let mut runs = Vec::new();
    let mut releases = Vec::new();
    for text in RUNS {
        let run = read(text)?;
        runs.push(compare(&run, &settings)?);
        releases.push(run);
    }
    let mut csv =
        String::from("run,damping_s,mid_rms_mm,tip_rms_mm,tip_mean_mm,mid_max_mm,tip_max_mm,simulated_s,wall_s\n");
    for (k, (c, r)) in runs.iter().zip(&releases).enumerate() {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{}",
            k + 1,
            r.damping_ratio,
            c.mid_rms,
            c.tip_rms,
            c.tip_mean,
            c.worst.0,
            c.worst.1,
            c.simulated,
            c.seconds
        );
    }
    let csv_path = out.join("sorosim_release.csv");
    crate::simulation_output::write(&csv_path, &csv)?;
    let png_path = out.join("sorosim_release.png");
    plot(&png_path, &runs, &releases)?;
    let median_tip_rms = median(runs.iter().map(|c| c.tip_rms).collect());
    let median_mid_rms = median(runs.iter().map(|c| c.mid_rms).collect());
    let simulated: f64 = runs.iter().map(|c| c.simulated).sum();
    let wall: f64 = runs.iter().map(|c| c.seconds).sum();
    let real_time_factor = simulated / wall;
    let tip_worst = runs.iter().map(|c| c.tip_rms).fold(0.0, f64::max);
    let mid_worst = runs.iter().map(|c| c.mid_rms).fold(0.0, f64::max);
    let mean_tip = runs.iter().map(|c| c.tip_mean).sum::<f64>() / runs.len() as f64;
    let line = format!(
        "dynamics (SoRoSim's 10 tip releases, {} s each, 1 ms, 21 nodes): tip RMS median {median_tip_rms:.2} mm (largest {tip_worst:.2}), middle median {median_mid_rms:.2} mm (largest {mid_worst:.2}); mean tip distance {mean_tip:.2} mm; {real_time_factor:.0}x faster than real time",
        settings.duration
    );
    Ok(ReleaseReport {
        runs,
        median_tip_rms,
        median_mid_rms,
        real_time_factor,
        lines: vec![line],
        files: vec![csv_path, png_path],
    })
}

fn plot(path: &Path, runs: &[ReleaseComparison], releases: &[Release]) -> Result<(), AppError> {
    use crate::plot::{Marker, Panel, Series, Stroke, line_charts};
    let worst = (0..runs.len()).max_by(|&a, &b| runs[a].tip_rms.total_cmp(&runs[b].tip_rms)).unwrap_or(0);
    let (run, reference) = (&runs[worst], &releases[worst]);
    // the first second (or less, as simulated), where the swing is largest (it has decayed
    // to a few mm by 6 s)
    let span = run.simulated.min(1.0);
    let shown = |t: f64| t <= span + 1e-9;
    let mut tip = Vec::new();
    for (axis, name) in [(0, "x"), (1, "y")] {
        tip.push(
            Series::new(
                format!("SoRoSim tip {name}"),
                reference.samples.iter().step_by(2).filter(|s| shown(s.0)).map(|s| (s.0, s.2[axis])).collect(),
            )
            .with_color(axis)
            .with_stroke(Stroke::None)
            .with_marker(Marker::Circle),
        );
        tip.push(
            Series::new(
                format!("this project, tip {name}"),
                run.samples.iter().filter(|s| shown(s.t)).map(|s| (s.t, s.tip[axis])).collect(),
            )
            .with_color(axis),
        );
    }
    let by_damping = |pick: fn(&ReleaseComparison) -> f64| -> Vec<(f64, f64)> {
        runs.iter().zip(releases).map(|(c, r)| (r.damping_ratio * 1e3, pick(c))).collect()
    };
    let errors = vec![
        Series::new("tip", by_damping(|c| c.tip_rms))
            .with_color(0)
            .with_stroke(Stroke::None)
            .with_marker(Marker::Circle),
        Series::new("middle", by_damping(|c| c.mid_rms))
            .with_color(1)
            .with_stroke(Stroke::None)
            .with_marker(Marker::Circle),
    ];
    let panels = [
        Panel::new(
            format!("run {} (the largest error), first {span} s: tip, base frame", worst + 1),
            "t [s]",
            "tip [mm]",
            tip,
        )
        .note(format!("over {} s: tip RMS {:.2} mm, largest {:.2} mm", run.simulated, run.tip_rms, run.worst.1)),
        Panel::new(
            format!("RMS distance from SoRoSim over {} s, each run (1 ms, 21 nodes)", runs[0].simulated),
            "damping d [ms]",
            "RMS distance [mm]",
            errors,
        ),
    ];
    line_charts(path, &panels, 2, (1500, 600))
}
