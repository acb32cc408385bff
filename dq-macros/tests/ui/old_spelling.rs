dq_macros::continuum_robot! {
    pub struct Old {
        section a { length: 100.0, tendons: 4, radius: 5.0, delta_range: [-1.0, 1.0], routing: per-section }
    }
}
fn main() {}
