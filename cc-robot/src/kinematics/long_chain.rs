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

use nalgebra::Matrix3xX;

use crate::chain::{BackboneFrame, Chain, Link};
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
fn columns_of<const N: usize>(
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

/// [`columns_of`] for the section's number of coordinates (2 to 4, one per column).
#[inline(always)]
fn section_columns(
    s: &Section,
    q: &[f64],
    r: &dq_core::Quaternion<f64>,
    columns: &mut [[f64; 6]],
) -> Result<DualQuaternion<f64>, RobotError> {
    match columns.len() {
        2 => columns_of::<2>(s, q, r, columns),
        3 => columns_of::<3>(s, q, r, columns),
        _ => columns_of::<4>(s, q, r, columns),
    }
}

/// Turns columns `(v, w)`, the velocity of point `p` and the angular velocity, into spatial
/// twists `(v - w x p, w)`: the velocity of the point at the origin.
fn to_origin(columns: &mut [[f64; 6]], p: [f64; 3]) {
    for column in columns {
        let moment = vec3::cross([column[3], column[4], column[5]], p);
        for (c, m) in column[..3].iter_mut().zip(moment) {
            *c -= m;
        }
    }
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
        // the chain's own fold gives every frame (so the pose is `pose`'s, bit for bit); each
        // link is differentiated alone from the frame before it
        let mut before = *self.base();
        let mut at = 0;
        let mut failed = None;
        let end = self.fold_links(q, None, |link, after: &DualQuaternion<f64>| {
            let (n, done) = match link {
                Link::Section(s) => {
                    let n = s.dof();
                    (n, section_columns(s, &q[at..at + n], &before.real, &mut columns[at..at + n]).map(drop))
                }
                Link::Joint(j) => {
                    columns[at] = j.velocity_column(&before, after.translation());
                    (1, Ok(()))
                }
                Link::Offset(_) => (0, Ok(())),
            };
            if let Err(e) = done {
                failed.get_or_insert(e);
            }
            let cols = &mut columns[at..at + n];
            to_origin(cols, after.translation());
            at += n;
            before = *after;
        });
        if let Some(e) = failed {
            return Err(e);
        }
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

/// The frame of the point at arc fraction `s` of `section`, in the section's base frame, and
/// its position's derivatives by the section's `N` coordinates.
#[inline(always)]
fn local_point<const N: usize>(
    section: &Section,
    q: &[f64],
    s: f64,
) -> Result<(DualQuaternion<f64>, [[f64; 3]; 4]), RobotError> {
    let d: [DualVec<f64, N>; N] = std::array::from_fn(|i| DualVec::seeded(q[i], i));
    let local = section.partial_pose(&d, DualVec::constant(s))?;
    let p = local.translation();
    let mut columns = [[0.0; 3]; 4];
    for (i, column) in columns.iter_mut().enumerate().take(N) {
        *column = [p[0].eps[i], p[1].eps[i], p[2].eps[i]];
    }
    Ok((DualQuaternion::from_array(local.to_array().map(|c| c.re)), columns))
}

impl Chain {
    /// Whether the Jacobians walk section by section (and joint by joint): long chains, and
    /// chains with joints, whose one-coordinate links are cheaper differentiated alone than
    /// carried through the whole chain on every tangent.
    pub(crate) fn walks_sectionwise(&self, dof: usize) -> bool {
        dof > SECTIONWISE_DOF || !self.space().joints().is_empty()
    }

    /// The 8 rows of `d x / d q` from the sectionwise geometric Jacobian: a column `(v, w)`
    /// (the tip's velocity and angular velocity) moves the pose as `x' = xi x / 2` with the
    /// spatial twist `xi = w + eps (v + t x w)`, `t` the tip. No heap up to 32 coordinates.
    pub(crate) fn sectionwise_dual_quaternion_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 8]],
    ) -> Result<DualQuaternion<f64>, RobotError> {
        self.sectionwise_columns_into(q, columns, |x, c| {
            let t = x.translation();
            let (v, w) = ([c[0], c[1], c[2]], [c[3], c[4], c[5]]);
            let d = vec3::add(v, vec3::cross(t, w));
            let xi = DualQuaternion::new(
                dq_core::Quaternion::new(0.0, w[0], w[1], w[2]),
                dq_core::Quaternion::new(0.0, d[0], d[1], d[2]),
            );
            (xi * *x).to_array().map(|e| 0.5 * e)
        })
    }

    /// The sectionwise geometric Jacobian's columns turned into `columns` by `map(tip,
    /// column)`; no heap up to 32 coordinates.
    pub(crate) fn sectionwise_columns_into<const M: usize>(
        &self,
        q: &[f64],
        columns: &mut [[f64; M]],
        map: impl Fn(&DualQuaternion<f64>, &[f64; 6]) -> [f64; M],
    ) -> Result<DualQuaternion<f64>, RobotError> {
        if columns.len() != q.len() {
            return Err(RobotError::OutputSize { expected: q.len(), got: columns.len() });
        }
        let mut stack = [[0.0; 6]; SECTIONWISE_DOF];
        let mut heap = Vec::new();
        let six: &mut [[f64; 6]] = if q.len() <= SECTIONWISE_DOF {
            &mut stack[..q.len()]
        } else {
            heap.resize(q.len(), [0.0; 6]);
            &mut heap
        };
        let x = self.sectionwise_geometric_into(q, six)?;
        for (column, c) in columns.iter_mut().zip(six.iter()) {
            *column = map(&x, c);
        }
        Ok(x)
    }
}

/// A backbone point's frame and its 3 x n position Jacobian (rows x, y, z), as
/// [`Chain::point_jacobians`] returns them.
///
/// ```
/// let robot = cc_robot::presets::paper_robot();
/// let points: Vec<cc_robot::PointJacobian> = robot.point_jacobians(&[0.0; 4], &[(0, 1.0)]).unwrap();
/// assert_eq!(points[0].1.shape(), (3, 4));
/// ```
pub type PointJacobian = (BackboneFrame<f64>, Matrix3xX<f64>);

/// The frame so far and the spatial twists `(v - w x p_k, w)` of the coordinates passed.
struct Walk {
    x: DualQuaternion<f64>,
    twists: Vec<[f64; 6]>,
}

impl Chain {
    /// The frames of the backbone points `at` (each `(section, s)` as in
    /// [`frame`](Chain::frame)) and their 3 x n position Jacobians, in the order given, in one
    /// walk: each section differentiated alone, the coordinates before it through their
    /// twists (`dp / dq_j = v_j + w_j x p`). `O(links + points n)`: the size of the output.
    /// Equal to [`Jacobians::point_jacobian`](crate::Jacobians::point_jacobian) point by point
    /// (which costs `O(n^2)` each on a long chain).
    ///
    /// Errors: the configuration's, [`RobotError::SectionIndex`], and `s` outside `[0, 1]`.
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let robot = presets::paper_robot();
    /// let q = [0.3, 0.2, 0.5, -0.1];
    /// let points = robot.point_jacobians(&q, &[(1, 0.5), (0, 0.25)]).unwrap();
    /// let (p, j) = robot.point_jacobian(&q, 1, 0.5).unwrap();
    /// assert_eq!(points[0].0.pose.translation().map(|v| (v * 1e9).round()), p.map(|v| (v * 1e9).round()));
    /// assert!((&points[0].1 - j).abs().max() < 1e-9);
    /// ```
    pub fn point_jacobians(&self, q: &[f64], at: &[(usize, f64)]) -> Result<Vec<PointJacobian>, RobotError> {
        check_configuration(q, self.space().dof())?;
        self.check_points(at)?;
        let mut out = vec![None; at.len()];
        let start = Walk { x: *self.base(), twists: Vec::with_capacity(q.len()) };
        self.walk_points(
            at,
            start,
            |i, walk, section, range| {
                let (k, s) = at[i];
                let qs = &q[range.clone()];
                let (local, own) = match section.dof() {
                    2 => local_point::<2>(section, qs, s)?,
                    3 => local_point::<3>(section, qs, s)?,
                    _ => local_point::<4>(section, qs, s)?,
                };
                let pose = walk.x * local;
                let p = pose.translation();
                let mut j = Matrix3xX::zeros(q.len());
                for (c, t) in walk.twists.iter().enumerate() {
                    let d = vec3::add([t[0], t[1], t[2]], vec3::cross([t[3], t[4], t[5]], p));
                    j.column_mut(c).copy_from_slice(&d);
                }
                for (c, d) in range.zip(own) {
                    j.column_mut(c).copy_from_slice(&walk.x.real.rotate(d));
                }
                out[i] = Some((BackboneFrame { section: k, s, pose }, j));
                Ok(())
            },
            |mut walk, section, range| {
                walk.twists.resize(range.end, [0.0; 6]);
                let (qs, columns) = (&q[range.clone()], &mut walk.twists[range]);
                let value = section_columns(section, qs, &walk.x.real, columns)?;
                walk.x = walk.x * value;
                let tip = walk.x.translation();
                to_origin(columns, tip);
                Ok(walk)
            },
            |walk, o| Walk { x: walk.x * *o, ..walk },
            |mut walk, joint, i| {
                walk.twists.resize(i + 1, [0.0; 6]);
                let column = &mut walk.twists[i];
                let next = joint.then(walk.x, q[i]);
                *column = joint.velocity_column(&walk.x, next.translation());
                walk.x = next;
                to_origin(std::slice::from_mut(column), walk.x.translation());
                Ok(walk)
            },
        )?;
        Ok(out.into_iter().flatten().collect())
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
            if k == 3 || k == 9 {
                use cc_description::{DhRow, JointMotion, JointPlacement, JointSpec};
                let row = DhRow { theta: 0.3, d: 20.0, a: 5.0, alpha: 0.7 };
                let (motion, placement) = if k == 3 {
                    (JointMotion::Revolute, JointPlacement::ModifiedDh(row))
                } else {
                    (JointMotion::Prismatic, JointPlacement::Axis([0.6, 0.0, 0.8]))
                };
                let spec = JointSpec::new(format!("j{k}"), motion, [-3.0, 3.0]).with_placement(placement);
                b = b.joint(crate::model::Joint::new(spec).unwrap());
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
        // every backbone point's Jacobian, in one walk, equals forward AD through the chain
        let at: Vec<(usize, f64)> =
            (0..chain.section_count()).rev().flat_map(|k| [(k, 0.0), (k, 0.37), (k, 1.0)]).collect();
        let frames = chain.frames_at(&q, &at).unwrap();
        for (((k, s), (frame, j)), f) in at.iter().zip(chain.point_jacobians(&q, &at).unwrap()).zip(&frames) {
            let (p, expected) = crate::Jacobians::point_jacobian(&chain, &q, *k, *s).unwrap();
            assert_eq!((frame.section, frame.s), (*k, *s));
            assert_eq!(frame.pose, chain.frame(&q, *k, *s).unwrap());
            assert_eq!(f.pose, frame.pose);
            assert!(dq_core::vec3::distance(frame.pose.translation(), p) < 1e-9);
            assert!((&j - &expected).abs().max() < 1e-9 * (1.0 + expected.abs().max()), "section {k} at {s}");
        }
        // the pose Jacobian from the sectionwise twists equals forward AD through the chain
        let (mut a8, mut b8) = (vec![[0.0; 8]; n], vec![[0.0; 8]; n]);
        chain.sectionwise_dual_quaternion_into(&q, &mut a8).unwrap();
        crate::kinematics::ad::dual_quaternion_into(&chain, &q, &mut b8).unwrap();
        for (ca, cb) in a8.iter().zip(&b8) {
            for (x, y) in ca.iter().zip(cb) {
                assert!((x - y).abs() < 1e-9 * (1.0 + y.abs()), "{ca:?} vs {cb:?}");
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
