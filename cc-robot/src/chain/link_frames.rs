//! The frame after every moving link (each joint and each section), generic over the
//! scalar: DQ Robotics' `fkm(q, i)` for arms and hybrids alike.

use dq_core::{DualQuaternion, Scalar};

use super::{Chain, Link};
use crate::error::{RobotError, check_configuration};

/// Which link a [`LinkFrame`] follows.
///
/// ```
/// use cc_robot::LinkKind;
/// assert_ne!(LinkKind::Joint(0), LinkKind::Section(0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinkKind {
    /// The `i`-th joint (from 0, among joints).
    Joint(usize),
    /// The `i`-th section (from 0, among sections): its tip frame.
    Section(usize),
}

/// The frame after one moving link, in the robot's base frame.
///
/// ```
/// let arm = cc_robot::presets::kuka_lwr4();
/// let frames = arm.link_frames(&[0.0_f64; 7]).unwrap();
/// assert_eq!(frames.len(), 7);
/// assert_eq!(frames[0].kind, cc_robot::LinkKind::Joint(0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkFrame<S> {
    /// The link.
    pub kind: LinkKind,
    /// Its frame (after the link: a joint's frame moved by its coordinate, a section's tip).
    pub pose: DualQuaternion<S>,
}

impl Chain {
    /// The frame after every joint and every section, base first, in the order of the links
    /// (rigid offsets are carried into the next frame, not listed). The `i`-th is DQ
    /// Robotics' `fkm(q, i)` (0-based), except that the last carries no tool: the tool frame
    /// is [`pose`](crate::Kinematics::pose). Generic over the scalar (duals give their
    /// Jacobians).
    ///
    /// Errors: the configuration's ([`RobotError::WrongDof`], [`RobotError::NonFinite`]).
    ///
    /// ```
    /// use cc_robot::{Kinematics, LinkKind};
    /// let hybrid = cc_robot::presets::lwr4_tdcr();
    /// let q = vec![0.1; hybrid.space().dof()];
    /// let frames = hybrid.link_frames(&q).unwrap();
    /// // seven joints, then the TDCR's two sections
    /// assert_eq!(frames.len(), 9);
    /// assert_eq!(frames[7].kind, LinkKind::Section(0));
    /// let tip = hybrid.section_frames(&q).unwrap()[1];
    /// assert_eq!(frames[8].pose, tip);
    /// ```
    pub fn link_frames<S: Scalar>(&self, q: &[S]) -> Result<Vec<LinkFrame<S>>, RobotError> {
        check_configuration(q, self.space.dof())?;
        let mut frames = Vec::with_capacity(self.links().len());
        let (mut joints, mut sections) = (0, 0);
        self.fold_links(q, None, |link, x| {
            let kind = match link {
                Link::Joint(_) => {
                    joints += 1;
                    LinkKind::Joint(joints - 1)
                }
                Link::Section(_) => {
                    sections += 1;
                    LinkKind::Section(sections - 1)
                }
                Link::Offset(_) => return,
            };
            frames.push(LinkFrame { kind, pose: *x });
        });
        Ok(frames)
    }
}

#[cfg(test)]
mod tests {
    use crate::presets;

    /// The LWR4's joint frames against its DH table multiplied as 4 x 4 matrices, an
    /// independent formula (standard DH: `Rz(theta) Tz(d) Tx(a) Rx(alpha)`).
    #[test]
    fn the_arms_joint_frames_are_its_dh_products() {
        let arm = presets::kuka_lwr4();
        // the KUKA LWR4 (DQ Robotics' values, mm): theta offset, d, a, alpha per joint
        let dh: [(f64, f64, f64, f64); 7] = [
            (0.0, 310.0, 0.0, std::f64::consts::FRAC_PI_2),
            (0.0, 0.0, 0.0, -std::f64::consts::FRAC_PI_2),
            (0.0, 400.0, 0.0, -std::f64::consts::FRAC_PI_2),
            (0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2),
            (0.0, 390.0, 0.0, std::f64::consts::FRAC_PI_2),
            (0.0, 0.0, 0.0, -std::f64::consts::FRAC_PI_2),
            (0.0, 0.0, 0.0, 0.0),
        ];
        let q = [0.3, -0.7, 1.1, 0.4, -0.2, 0.9, -1.3];
        let frames = arm.link_frames(&q).unwrap();
        let mut m = nalgebra::Matrix4::<f64>::identity();
        for (i, &(offset, d, a, alpha)) in dh.iter().enumerate() {
            let (st, ct) = (q[i] + offset).sin_cos();
            let (sa, ca) = alpha.sin_cos();
            #[rustfmt::skip]
            let step = nalgebra::Matrix4::new(
                ct, -st * ca, st * sa, a * ct,
                st, ct * ca, -ct * sa, a * st,
                0.0, sa, ca, d,
                0.0, 0.0, 0.0, 1.0,
            );
            m *= step;
            let p = frames[i].pose.translation();
            for r in 0..3 {
                assert!((p[r] - m[(r, 3)]).abs() < 1e-9, "joint {i}: {p:?} against {:?}", m.column(3));
            }
            let rot = frames[i].pose.real.to_rotation_matrix();
            for r in 0..3 {
                for c in 0..3 {
                    assert!((rot[r][c] - m[(r, c)]).abs() < 1e-12, "joint {i} rotation");
                }
            }
        }
    }
}
