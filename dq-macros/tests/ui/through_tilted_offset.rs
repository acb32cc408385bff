dq_macros::continuum_robot! {
    pub struct Tilted {
        section a { length: 100.0, tendons: 4, radius: 5.0 }
        offset { translation: [0.0, 0.0, 20.0], axis: [1.0, 0.0, 0.0], angle: 0.3 }
        section b { length: 100.0, tendons: 3, radius: 4.0, routing: through }
    }
}
fn main() {}
