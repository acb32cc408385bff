//! Jacobians of long chains in `O(n)`: each section differentiated alone by forward AD (its
//! own 2 to 4 coordinates as the tangents), and its twists carried to the tip by the rigid
//! motion of the distal chain. Forward AD through the whole chain carries every tangent
//! through every section, `O(n^2)`; this is the same exact derivative, composed.
//!
//! For coordinate `j` of section `k`, with `R` the rotation of the frame before the section,
//! `(v_j, w_j)` the velocity of the section's tip and its angular velocity in that frame
//! (from AD of the section's own pose), and `p_k` the section's tip:
//!
//! ```text
//! w = R w_j,   v = R v_j + w x (p_tool - p_k)
//! ```

use dq_core::{DualQuaternion, DualVec, vec3};

use crate::jacobian::angular;
use crate::kinematics::check_configuration;
use crate::{Chain, Kinematics, Link, RobotError};

/// Chains with more coordinates than this are differentiated section by section.
pub(crate) const SECTIONWISE_DOF: usize = 32;

type D4 = DualVec<f64, 4>;

impl Chain {
    /// The geometric Jacobian `[J_v; J_w]` by columns, section by section (`O(n)`); returns
    /// the tip pose.
    pub(crate) fn sectionwise_geometric_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 6]],
    ) -> Result<DualQuaternion<f64>, RobotError> {
        check_configuration(q, self.space().dof())?;
        if columns.len() != q.len() {
            return Err(RobotError::OutputSize { expected: q.len(), got: columns.len() });
        }
        let mut x = *self.base();
        let mut at = 0;
        // (first coordinate, coordinates, tip position) of each section
        let mut tips = Vec::with_capacity(self.links().len());
        for link in self.links() {
            match link {
                Link::Section(s) => {
                    let n = s.dof();
                    let mut d = [D4::constant(0.0); 4];
                    for (i, di) in d.iter_mut().enumerate().take(n) {
                        *di = D4::seeded(q[at + i], i);
                    }
                    let local = s.pose(&d[..n])?;
                    let value = DualQuaternion::from_array(local.to_array().map(|c| c.re));
                    let p = local.translation();
                    let r = x.real;
                    for (i, column) in columns[at..at + n].iter_mut().enumerate() {
                        let v = r.rotate([p[0].eps[i], p[1].eps[i], p[2].eps[i]]);
                        let w = r.rotate(angular(&local.real, value.real, i));
                        *column = [v[0], v[1], v[2], w[0], w[1], w[2]];
                    }
                    x = x * value;
                    tips.push((at, n, x.translation()));
                    at += n;
                }
                Link::Offset(o) => x = x * *o,
            }
        }
        let end = x * *self.tool();
        let tool = end.translation();
        for (at, n, tip) in tips {
            let lever = vec3::sub(tool, tip);
            for column in &mut columns[at..at + n] {
                let carried = vec3::cross([column[3], column[4], column[5]], lever);
                for (c, e) in column[..3].iter_mut().zip(carried) {
                    *c += e;
                }
            }
        }
        Ok(end)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Chain, Kinematics, Section, TendonLayout};

    #[test]
    fn sectionwise_jacobians_equal_forward_ad_through_the_chain() {
        let tendons = TendonLayout::evenly_spaced(3, 5.0).unwrap();
        let mut b = Chain::builder("long").base(dq_core::DualQuaternion::from_translation([1.0, 2.0, 3.0]));
        for k in 0..12 {
            let mut s = Section::new(format!("s{k}"), 50.0 + k as f64, tendons.clone()).unwrap();
            if k % 3 == 1 {
                s = s.with_extension(40.0, 80.0).unwrap();
            }
            if k % 4 == 2 {
                s = s.with_twist(-1.0, 1.0).unwrap();
            }
            if k % 5 == 3 {
                s = s.with_coordinates(crate::Coordinates::BendingVector);
            }
            b = b.section(s);
            if k == 6 {
                let turn = dq_core::Quaternion::from_axis_angle([0.0, 0.0, 1.0], 0.4);
                b = b.offset(dq_core::DualQuaternion::from_rotation_translation(turn, [0.0, 0.0, 7.0]));
            }
        }
        let chain = b.tool(dq_core::DualQuaternion::from_translation([0.0, 0.0, 9.0])).build().unwrap();
        let n = chain.dof();
        let q: Vec<f64> = (0..n).map(|i| 0.1 + 0.37 * ((i * 7 % 11) as f64 / 11.0)).collect();
        let mut q = q;
        for (at, s) in chain.space().sections().to_vec() {
            if let Some(i) = s.layout().length_index() {
                q[at + i] = 55.0;
            }
        }
        let (mut a, mut b) = (vec![[0.0; 6]; n], vec![[0.0; 6]; n]);
        let xa = chain.sectionwise_geometric_into(&q, &mut a).unwrap();
        let xb = crate::jacobian::geometric_into(&chain, &q, &mut b).unwrap();
        assert_eq!(xa.translation().map(|v| (v * 1e9).round()), xb.translation().map(|v| (v * 1e9).round()));
        for (ca, cb) in a.iter().zip(&b) {
            for (x, y) in ca.iter().zip(cb) {
                assert!((x - y).abs() < 1e-9 * (1.0 + y.abs()), "{ca:?} vs {cb:?}");
            }
        }
    }
}
