dq_macros::continuum_robot! {
    pub struct Robot {
        section a { length: 100.0, tendons: 3, radius: 5.0, youngs_modulus: 54000.0, poisson: 0.7, backbone_radius: 0.7, disks: 10 }
        section b { length: 100.0, tendons: 3, radius: 5.0, routing: through, youngs_modulus: 54000.0, poisson: 0.3, backbone_radius: 0.7, disks: 2.5 }
    }
}
fn main() {}
