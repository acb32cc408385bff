//! Declare your own robot at compile time and use it like any other model.
//!
//! Run: `cargo run -p cc-robot --example declare_robot`

use cc_robot::prelude::*;

cc_robot::continuum_robot! {
    /// A three-section robot with a spacer and an extensible, twisting tip section.
    pub struct Snake {
        section base_bend { length: 200.0, tendons: 3, radius: 8.0, routing: through }
        offset { translation: [0.0, 0.0, 15.0] }
        section mid_bend { length: 150.0, tendons: 4, radius: 7.0, coordinates: uv, max_bending: 1.2 }
        section tip_bend { length: 100.0, tendons: 3, radius: 6.0, extension: [80.0, 120.0], twist: [-0.5, 0.5] }
        tool { translation: [0.0, 0.0, 5.0] }
    }
}

fn main() -> Result<(), RobotError> {
    println!("{} coordinates: {:?}", Snake::DOF, Snake::COORDINATES);
    let q = SnakeConfiguration {
        base_bend_phi: 0.5,
        mid_bend_u: 0.2,
        tip_bend_length: 110.0,
        ..SnakeConfiguration::straight()
    };
    let tip = Snake.tip(&q);
    println!("tip position [mm]: {:?}", tip.translation());
    let (_, jacobian) = Snake.geometric_jacobian_fixed(&q.to_array())?;
    println!("geometric Jacobian (6 x {}):\n{jacobian:.3}", Snake::DOF);
    // the same robot as a runtime chain, e.g. to save it as a robot file
    print!("{}", Snake.to_chain().to_toml());
    Ok(())
}
