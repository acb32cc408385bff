//! `ccrobot simulate`: a robot in time under a scenario file (Cosserat-rod dynamics).

use std::path::PathBuf;
use std::time::Instant;

use cc_robot::dynamics::{DynamicsError, Simulation};
use clap::Args;
use serde_json::json;

use super::CliError;

/// `simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The scenario file (TOML: robot, duration s, dt s, nodes, alpha, gravity m/s^2,
    /// damping SI, stations mm, [[loads]], [[tendons]]; see the book's dynamics chapter).
    #[arg(value_name = "SCENARIO.toml")]
    scenario: PathBuf,
    /// A robot file or built-in robot name instead of the scenario's `robot`.
    #[arg(long, value_name = "FILE")]
    robot: Option<PathBuf>,
    /// Directory for simulation.csv and simulation.png.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// One JSON object on stdout: "converged", "t" (s), "stations" (per station, per step,
    /// position in mm), "tip" (mm), "tensions" (N, per tendon label), "energy" (kinetic,
    /// strain, gravity: N mm per step), "steps", "wall_time_s", "real_time_factor", and
    /// "playback" ("t" and "backbone": at most 1000 frames of at most 61 points, mm) for
    /// `ccrobot view --simulation`.
    #[arg(long)]
    json: bool,
}

/// `ccrobot simulate`.
pub fn simulate(a: &SimulateArgs) -> Result<i32, CliError> {
    use indicatif::{ProgressBar, ProgressStyle};
    let (chain, file) = crate::simulation_output::read_scenario(&a.scenario, a.robot.as_deref())?;
    let scenario = file.scenario;
    std::fs::create_dir_all(&a.out)
        .map_err(|e| CliError::Input(format!("cannot create the output directory {}: {e}", a.out.display())))?;
    let start = Instant::now();
    let mut sim = Simulation::new(&chain, &scenario).map_err(|e| match e {
        DynamicsError::StepNotConverged { .. } => CliError::Failed(format!("the initial equilibrium: {e}")),
        e => CliError::Input(e.to_string()),
    })?;
    let labels = sim.tendon_labels();
    // indicatif draws only when stderr is a terminal
    let bar = ProgressBar::new(scenario.steps() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} steps, t = {msg} s")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    // the backbone at five instants for the figure
    let instants: Vec<usize> = (0..5).map(|k| k * scenario.steps() / 4).collect();
    let mut shapes = vec![(0.0, sim.backbone())];
    let mut states = vec![sim.snapshot().clone()];
    // the playback's frames: every k-th step, and each frame's backbone thinned
    let frames = crate::view::thinned(scenario.steps() + 1, crate::view::MAX_FRAMES);
    let points = crate::view::thinned(shapes[0].1.len(), crate::view::MAX_POINTS);
    let thin = |b: Vec<[f64; 3]>| points.iter().map(|&i| b[i]).collect::<Vec<_>>();
    let mut playback = if a.json { vec![(0.0, thin(sim.backbone()))] } else { Vec::new() };
    let mut next_frame = 1;
    let mut failure = None;
    while !sim.is_done() {
        match sim.step() {
            Ok(s) => states.push(s.clone()),
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
        let k = states.len() - 1;
        bar.set_position(k as u64);
        bar.set_message(format!("{:.3}", states[k].t));
        if k > 0 && instants[1..].contains(&k) {
            shapes.push((states[k].t, sim.backbone()));
        }
        if a.json && frames.get(next_frame) == Some(&k) {
            playback.push((states[k].t, thin(sim.backbone())));
            next_frame += 1;
        }
    }
    bar.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();
    let simulated = states.last().map_or(0.0, |s| s.t);
    let factor = if seconds > 0.0 { simulated / seconds } else { f64::INFINITY };
    let csv_path = a.out.join("simulation.csv");
    crate::simulation_output::write(&csv_path, &crate::simulation_output::csv(&states, &labels))?;
    let png = a.out.join("simulation.png");
    crate::simulation_output::plot(&png, &states, &shapes)?;
    let converged = failure.is_none();
    if a.json {
        let stations: Vec<_> = (0..scenario.stations.len())
            .map(|k| {
                let positions: Vec<[f64; 3]> = states.iter().map(|s| s.stations[k].position()).collect();
                json!({"s": scenario.stations[k], "positions": positions})
            })
            .collect();
        let t: Vec<f64> = states.iter().map(|s| s.t).collect();
        let tip: Vec<[f64; 3]> = states.iter().map(|s| s.tip_position()).collect();
        let tensions: serde_json::Map<String, serde_json::Value> = labels
            .iter()
            .enumerate()
            .map(|(i, l)| (l.clone(), json!(states.iter().map(|s| s.tensions[i]).collect::<Vec<f64>>())))
            .collect();
        let energy = json!({
            "kinetic": states.iter().map(|s| s.energy.kinetic).collect::<Vec<f64>>(),
            "strain": states.iter().map(|s| s.energy.strain).collect::<Vec<f64>>(),
            "gravity": states.iter().map(|s| s.energy.gravity).collect::<Vec<f64>>(),
        });
        let (frame_t, backbones): (Vec<f64>, Vec<Vec<[f64; 3]>>) = playback.into_iter().unzip();
        let mut out = json!({
            "converged": converged, "t": t, "stations": stations, "tip": tip, "tensions": tensions,
            "energy": energy, "steps": states.len() - 1, "wall_time_s": seconds,
            "playback": {"t": frame_t, "backbone": backbones},
        });
        if factor.is_finite() {
            out["real_time_factor"] = json!(factor);
        }
        println!("{out}");
    } else {
        let last = states.last().map(|s| s.tip_position()).unwrap_or_default();
        println!(
            "{} steps of {} s to t = {simulated} s in {:.3} s ({:.1}x real time), {} nodes",
            states.len() - 1,
            scenario.dt,
            seconds,
            factor,
            scenario.nodes
        );
        println!("tip at the end [mm] {:>12.4} {:>12.4} {:>12.4}", last[0], last[1], last[2]);
        println!("wrote {} and {}", csv_path.display(), png.display());
    }
    if let Some(e) = failure {
        eprintln!("ccrobot: {e} (the states up to t = {simulated} s are written)");
        return Ok(3);
    }
    Ok(0)
}
