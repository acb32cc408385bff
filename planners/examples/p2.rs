//! Solves the paper's P1 -> P2 problem with every solver on every model and prints a table.
use cc_robot::{DEFAULT_TAYLOR_ORDER, DhModel, presets};
use planners::{IkOptions, IkTarget, Solver, solve};

fn main() {
    let robot = presets::paper_robot();
    let taylor = DhModel::taylor(&robot, DEFAULT_TAYLOR_ORDER).expect("valid order");
    let dh = DhModel::exact(&robot);
    let target = IkTarget::position(presets::PAPER_P2);
    let bent = [1e-3, 0.0, 1e-3, 0.0];
    for solver in Solver::ALL {
        let o = IkOptions::default();
        let a = solve(&robot, &target, None, solver, &o).expect("solve");
        let b = solve(&taylor, &target, None, solver, &o).expect("solve");
        let c = solve(&dh, &target, Some(&bent), solver, &o).expect("solve");
        for (name, r) in [("dq", a), ("dh-taylor", b), ("dh", c)] {
            println!(
                "{name:10} {:5} it {:6} err {:.3e} conv {} t {:?} q {:?}",
                solver.name(),
                r.iterations,
                r.position_error,
                r.converged,
                r.time,
                r.q
            );
        }
    }
}
