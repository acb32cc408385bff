//! Instructions per call of the benches' forward kinematics and Jacobians, counted by
//! callgrind (deterministic, whatever else the machine does):
//!
//! ```sh
//! cargo build --release -p ccrobot --example instructions
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/instructions fk/dq 1000
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/instructions fk/dq 2000
//! ```
//!
//! The difference of the two "Collected" totals over 1000 is the count per call (start-up
//! cancels).

use std::hint::black_box;

use cc_robot::{Kinematics, presets};

const Q: [f64; 4] = [0.50077283, 0.84570048, 1.037373, 0.63563323];

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let robot = presets::paper_robot();
    let macro_robot = cc_robot::examples::PaperRobot;
    let names = ["fk/dq", "fk/closed-form", "fk/macro", "fk/generated", "jacobian/geometric-ad", "jacobian/generated"];
    let (Some(name), Some(calls)) = (args.get(1), args.get(2).and_then(|n| n.parse::<usize>().ok())) else {
        eprintln!("usage: instructions NAME CALLS, NAME one of {}", names.join(", "));
        std::process::exit(2);
    };
    // the name is matched once, each arm repeats its own call (no string compare per call)
    match name.as_str() {
        "fk/dq" => repeat(calls, || robot.pose(black_box(&Q))),
        "fk/closed-form" => repeat(calls, || ccrobot::reference_fk::paper_tip_dual_quaternion(black_box(&Q))),
        "fk/macro" => repeat(calls, || macro_robot.pose(black_box(&Q))),
        "fk/generated" => repeat(calls, || ccrobot::generated::paper_fk(black_box(&Q))),
        "jacobian/geometric-ad" => repeat(calls, || robot.geometric_jacobian_fixed(black_box(&Q))),
        "jacobian/generated" => repeat(calls, || ccrobot::generated::paper_jacobian(black_box(&Q))),
        other => {
            eprintln!("unknown name {other:?}: one of {}", names.join(", "));
            std::process::exit(2);
        }
    }
}

/// Calls `f` `calls` times, each result kept (`black_box`).
fn repeat<T>(calls: usize, f: impl Fn() -> T) {
    for _ in 0..calls {
        black_box(f());
    }
}
