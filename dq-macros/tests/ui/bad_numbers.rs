dq_macros::continuum_robot! {
    pub struct BadNumbers {
        section a { length: 1e400, tendons: 4, radius: 5.0 mm, max_bending: pi / 0, max_travel: 30 deg }
        offset { axis: [1e200, 1e200, 0.0], angle: 2.0f64 }
    }
}
fn main() {}
