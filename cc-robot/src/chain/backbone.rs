//! What a chain's configuration looks like: section frames, backbone points, and the
//! paper's Pluecker lines of the tip frame (Eq. 11-12).

use dq_core::{DualQuaternion, Line, Scalar};

use super::{Chain, Link};
use crate::error::{RobotError, check_configuration};

/// Most backbone points per section that [`Chain::backbone`] draws.
pub const MAX_BACKBONE_POINTS: usize = 100_000;

/// What a point of [`Chain::backbone`] is.
///
/// ```
/// let layout = cc_robot::presets::lwr4_tdcr().backbone_layout(1).unwrap();
/// assert!(layout.contains(&cc_robot::BackbonePoint::Joint { joint: 0 }));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BackbonePoint {
    /// The robot's base frame.
    Base,
    /// The point at arc fraction `s` of section `section` (0-based, among sections).
    Section {
        /// The section.
        section: usize,
        /// The arc fraction, in `(0, 1]`.
        s: f64,
    },
    /// The frame after an offset.
    Offset,
    /// The frame after joint `joint` (0-based, among joints).
    Joint {
        /// The joint.
        joint: usize,
    },
}

impl Chain {
    /// Points along the backbone (mm, base frame), `per_section` intervals on each section,
    /// from the base to the tip (for drawing): the translations of
    /// [`backbone_poses`](Self::backbone_poses).
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let pts = robot.backbone(&[0.0; 4], 4).unwrap();
    /// assert_eq!(pts.len(), 9);
    /// assert_eq!(pts[8], [0.0, 0.0, 960.0]);
    /// ```
    pub fn backbone(&self, q: &[f64], per_section: usize) -> Result<Vec<[f64; 3]>, RobotError> {
        Ok(self.backbone_poses(q, per_section)?.into_iter().map(|x| x.translation()).collect())
    }

    /// The frames of the points of [`backbone`](Self::backbone), in the order of
    /// [`backbone_layout`](Self::backbone_layout): the base, `per_section` frames on each
    /// section (`s = k / per_section`, `k = 1..=per_section`), and the frame after every
    /// offset and joint. Generic over the scalar (the page of `ccrobot view` draws from its
    /// generated code).
    ///
    /// Errors: the configuration's, and `per_section` above 100000.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let x = robot.backbone_poses(&[0.0_f64; 4], 2).unwrap();
    /// assert_eq!(x.len(), 5);
    /// assert_eq!(x[3].translation(), [0.0, 0.0, 720.0]);
    /// ```
    pub fn backbone_poses<S: Scalar>(&self, q: &[S], per_section: usize) -> Result<Vec<DualQuaternion<S>>, RobotError> {
        check_configuration(q, self.space.dof())?;
        let n = Self::intervals(per_section)?;
        let mut x = self.base().map(S::from_f64);
        let mut poses = vec![x];
        let mut at = 0;
        for link in self.links() {
            match link {
                Link::Section(s) => {
                    let qs = &q[at..at + s.dof()];
                    for k in 1..=n {
                        poses.push(x * s.partial_pose(qs, S::from_f64(k as f64 / n as f64))?);
                    }
                    x = x * s.pose(qs)?;
                    at += s.dof();
                }
                Link::Offset(o) => {
                    x = x * o.map(S::from_f64);
                    poses.push(x);
                }
                Link::Joint(j) => {
                    x = j.then(x, q[at]);
                    poses.push(x);
                    at += 1;
                }
            }
        }
        Ok(poses)
    }

    /// What each point of [`backbone`](Self::backbone) and
    /// [`backbone_poses`](Self::backbone_poses) is, in their order.
    ///
    /// Errors: `per_section` above 100000.
    ///
    /// ```
    /// use cc_robot::BackbonePoint;
    /// let layout = cc_robot::presets::paper_robot().backbone_layout(2).unwrap();
    /// assert_eq!(layout[0], BackbonePoint::Base);
    /// assert_eq!(layout[3], BackbonePoint::Section { section: 1, s: 0.5 });
    /// ```
    pub fn backbone_layout(&self, per_section: usize) -> Result<Vec<BackbonePoint>, RobotError> {
        let n = Self::intervals(per_section)?;
        let mut layout = vec![BackbonePoint::Base];
        let (mut section, mut joint) = (0, 0);
        for link in self.links() {
            match link {
                Link::Section(_) => {
                    layout.extend((1..=n).map(|k| BackbonePoint::Section { section, s: k as f64 / n as f64 }));
                    section += 1;
                }
                Link::Offset(_) => layout.push(BackbonePoint::Offset),
                Link::Joint(_) => {
                    layout.push(BackbonePoint::Joint { joint });
                    joint += 1;
                }
            }
        }
        Ok(layout)
    }

    fn intervals(per_section: usize) -> Result<usize, RobotError> {
        let n = per_section.max(1);
        if n > MAX_BACKBONE_POINTS {
            return Err(RobotError::Description(cc_description::DescriptionError::new(
                "per_section",
                format!("at most {MAX_BACKBONE_POINTS} points per section, got {n}"),
            )));
        }
        Ok(n)
    }

    /// The paper's lines `L_E` and `P_E` (Eq. 11-12): the z and y axes of the tip frame as
    /// Pluecker lines in the base frame; they meet at the tip.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let (z, y) = robot.tip_lines(&[0.0; 4]).unwrap();
    /// assert_eq!(z.direction, [0.0, 0.0, 1.0]);
    /// assert_eq!(y.closest_point_to_origin(), [0.0, 0.0, 960.0]);
    /// ```
    pub fn tip_lines(&self, q: &[f64]) -> Result<(Line<f64>, Line<f64>), RobotError> {
        let x = self.evaluate::<f64, false>(q)?;
        let origin = [0.0; 3];
        let z = Line { direction: [0.0, 0.0, 1.0], moment: origin };
        let y = Line { direction: [0.0, 1.0, 0.0], moment: origin };
        Ok((z.transform(&x), y.transform(&x)))
    }
}
