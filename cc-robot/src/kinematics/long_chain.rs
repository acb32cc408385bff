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

use crate::chain::{Chain, Link};
use crate::error::RobotError;
use crate::error::check_configuration;
use crate::kinematics::Kinematics;
use crate::kinematics::ad::angular;
use crate::model::Section;

/// Chains with more coordinates than this are differentiated section by section (below,
/// forward AD through the whole chain measures faster).
pub(crate) const SECTIONWISE_DOF: usize = 32;

/// A section differentiated alone, its `N` coordinates as the tangents: writes, per
/// coordinate, the section tip's velocity and angular velocity turned into the base frame by
/// `r` (the rotation of the frame before it); returns the section's pose.
#[inline(always)]
fn section_columns<const N: usize>(
    s: &Section,
    q: &[f64],
    r: &dq_core::Quaternion<f64>,
    columns: &mut [[f64; 6]],
) -> Result<DualQuaternion<f64>, RobotError> {
    let d: [DualVec<f64, N>; N] = std::array::from_fn(|i| DualVec::seeded(q[i], i));
    let local = s.pose(&d)?;
    let value = DualQuaternion::from_array(local.to_array().map(|c| c.re));
    let p = local.translation();
    for (i, column) in columns.iter_mut().enumerate() {
        let v = r.rotate([p[0].eps[i], p[1].eps[i], p[2].eps[i]]);
        let w = r.rotate(angular(&local.real, value.real, i));
        *column = [v[0], v[1], v[2], w[0], w[1], w[2]];
    }
    Ok(value)
}

impl Chain {
    /// The geometric Jacobian `[J_v; J_w]` by columns, section by section (`O(n)`, no heap
    /// beyond the caller's columns);
    /// returns the tip pose. While walking, a column holds `v - w x p_k` (`p_k` its
    /// section's tip), so that adding `w x p_tool` at the end gives `v + w x (p_tool - p_k)`.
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
        for link in self.links() {
            match link {
                Link::Section(s) => {
                    let n = s.dof();
                    let (qs, cols) = (&q[at..at + n], &mut columns[at..at + n]);
                    let value = match n {
                        2 => section_columns::<2>(s, qs, &x.real, cols)?,
                        3 => section_columns::<3>(s, qs, &x.real, cols)?,
                        _ => section_columns::<4>(s, qs, &x.real, cols)?,
                    };
                    x = x * value;
                    let tip = x.translation();
                    for column in cols.iter_mut() {
                        let moment = vec3::cross([column[3], column[4], column[5]], tip);
                        for (c, m) in column[..3].iter_mut().zip(moment) {
                            *c -= m;
                        }
                    }
                    at += n;
                }
                Link::Offset(o) => x = x * *o,
            }
        }
        let end = x * *self.tool();
        let tool = end.translation();
        for column in columns.iter_mut() {
            let carried = vec3::cross([column[3], column[4], column[5]], tool);
            for (c, e) in column[..3].iter_mut().zip(carried) {
                *c += e;
            }
        }
        Ok(end)
    }
}

#[cfg(test)]
mod tests {
    use crate::chain::Chain;
    use crate::kinematics::Kinematics;
    use crate::model::Section;
    use cc_description::TendonLayout;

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
                s = s.with_coordinates(crate::model::Coordinates::BendingVector);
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
        let xb = crate::kinematics::ad::geometric_into(&chain, &q, &mut b).unwrap();
        assert_eq!(xa.translation().map(|v| (v * 1e9).round()), xb.translation().map(|v| (v * 1e9).round()));
        for (ca, cb) in a.iter().zip(&b) {
            for (x, y) in ca.iter().zip(cb) {
                assert!((x - y).abs() < 1e-9 * (1.0 + y.abs()), "{ca:?} vs {cb:?}");
            }
        }
    }
}
