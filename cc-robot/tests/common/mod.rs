//! An independent homogeneous-matrix model of constant-curvature sections (nalgebra).
#![allow(dead_code)]

use nalgebra::{Matrix4, Rotation3, Vector3};

/// `Rz(delta) [Ry(phi), p] Rz(-delta)` with
/// `p = (L/phi)(1 - cos phi)(cos delta, sin delta, 0) + (0, 0, (L/phi) sin phi)`,
/// written with `1 - cos phi = 2 sin^2(phi/2)` so that tiny angles keep their accuracy.
pub fn section_matrix(phi: f64, delta: f64, length: f64, twist: f64) -> Matrix4<f64> {
    let rz = |a: f64| Rotation3::from_axis_angle(&Vector3::z_axis(), a);
    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), phi);
    let (radial, axial) = if phi == 0.0 {
        (0.0, length)
    } else {
        let h = (phi / 2.0).sin();
        (length / phi * 2.0 * h * h, length / phi * phi.sin())
    };
    let p = Vector3::new(radial * delta.cos(), radial * delta.sin(), axial);
    let r = rz(delta) * ry * rz(-delta) * rz(twist);
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(r.matrix());
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
    m
}

/// The tip of a chain of (phi, delta, L) sections.
pub fn chain_matrix(sections: &[(f64, f64, f64)]) -> Matrix4<f64> {
    sections.iter().fold(Matrix4::identity(), |m, &(phi, delta, l)| m * section_matrix(phi, delta, l, 0.0))
}

/// Deterministic pseudo-random numbers in [lo, hi) (SplitMix64).
pub struct Rng(pub u64);
impl Rng {
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

pub fn max_abs_diff(a: &Matrix4<f64>, b: &Matrix4<f64>) -> (f64, f64) {
    let rot = (a.fixed_view::<3, 3>(0, 0) - b.fixed_view::<3, 3>(0, 0)).abs().max();
    let pos = (a.fixed_view::<3, 1>(0, 3) - b.fixed_view::<3, 1>(0, 3)).abs().max();
    (pos, rot)
}
