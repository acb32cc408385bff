//! The numbers the Python package's tests compare against (`planners/python/tests/
//! rust_results.json`): IK, plans and statics computed here, by the Rust library, for the
//! same inputs. The checked-in file must equal what this computes now
//! (`UPDATE_GENERATED=1` rewrites it).

use cc_robot::presets;
use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
use planners::trajectory::{PlanOptions, plan_task_space};
use planners::{IkOptions, IkTarget, Solver, solve};
use serde_json::{Value, json};

const PATH: &str = "../planners/python/tests/rust_results.json";

fn ik_cases() -> Value {
    let robot = presets::paper_robot();
    let mut cases = Vec::new();
    for solver in [Solver::Qp, Solver::Pinv, Solver::Dls] {
        let r = solve(&robot, &IkTarget::position(presets::PAPER_P2), None, solver, &IkOptions::default()).unwrap();
        cases.push(json!({"target": presets::PAPER_P2, "solver": solver.name(), "q": r.q,
            "iterations": r.iterations, "converged": r.converged, "stop": r.stop.name(),
            "position_error": r.position_error}));
    }
    let direction = [0.5268902989992946, 0.7511814611956571, 0.3976342857153936];
    let position = [362.1180399169115, 261.2271995045028, 783.7403384130591];
    let target = IkTarget::pointing(position, direction).unwrap();
    let r = solve(&robot, &target, None, Solver::Qp, &IkOptions::default()).unwrap();
    cases.push(json!({"target": position, "direction": direction, "solver": "qp", "q": r.q,
        "iterations": r.iterations, "converged": r.converged, "stop": r.stop.name(),
        "position_error": r.position_error}));
    json!(cases)
}

fn plan_case() -> Value {
    let robot = presets::paper_robot();
    let t = plan_task_space(&robot, None, &IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
    let rows = |f: fn(&planners::trajectory::TrajectoryPoint) -> &Vec<f64>| -> Vec<&Vec<f64>> {
        t.points.iter().map(f).collect()
    };
    json!({"target": presets::PAPER_P2, "steps": t.points.len(), "converged": t.converged,
        "t": t.points.iter().map(|p| p.t).collect::<Vec<_>>(), "q": rows(|p| &p.q), "qd": rows(|p| &p.qd),
        "tendons": rows(|p| &p.tendons), "tendons_dd": rows(|p| &p.tendons_dd)})
}

fn statics_cases() -> Value {
    let statics = Statics::new(&presets::peer_robot()).unwrap();
    let mut cases = Vec::new();
    for model in [StaticsModel::Cosserat, StaticsModel::ConstantCurvature] {
        let tensions = vec![2.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let load = Load::tensions(tensions.clone()).with_tip_force([0.0, 0.1, 0.0]);
        let shape = statics.solve(&load, model, &StaticsOptions::default()).unwrap();
        cases.push(json!({"tensions": tensions, "tip_force": [0.0, 0.1, 0.0], "model": model.name(),
            "tip_position": shape.tip_position(), "disk_positions": shape.disk_positions(),
            "iterations": shape.iterations}));
    }
    json!(cases)
}

#[test]
fn the_python_tests_compare_against_current_rust_results() {
    let text =
        serde_json::to_string_pretty(&json!({"ik": ik_cases(), "plan": plan_case(), "statics": statics_cases()}))
            .unwrap()
            + "\n";
    let path = format!("{}/{PATH}", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        std::fs::write(&path, &text).unwrap();
        return;
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(text == checked_in, "{PATH} is stale: rerun this test with UPDATE_GENERATED=1");
}
