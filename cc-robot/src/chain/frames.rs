//! Frames anywhere on the backbone, generic over the scalar: the pose of the point at arc
//! fraction `s` of a section (the exact power `x^s` of the section's screw), every
//! section's tip frame, and evenly spaced frames along the whole backbone. Forward AD
//! through them gives the Jacobian of any backbone point
//! ([`Jacobians::point_jacobian`](crate::Jacobians::point_jacobian)).

use dq_core::{DualQuaternion, Scalar};

use super::backbone::MAX_BACKBONE_POINTS;
use super::{Chain, Link};
use crate::error::{RobotError, check_configuration};

/// One frame on the backbone: section `section` (0-based) at arc fraction `s`.
///
/// ```
/// let robot = cc_robot::presets::paper_robot();
/// let frames = robot.backbone_frames(&[0.0_f64; 4], 3).unwrap();
/// assert_eq!((frames[1].section, frames[1].s), (0, 0.5));
/// assert_eq!(frames[1].pose.translation(), [0.0, 0.0, 240.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BackboneFrame<S> {
    /// The section (0-based, among sections).
    pub section: usize,
    /// The arc fraction in `[0, 1]`: 0 at the section's base, 1 at its tip.
    pub s: f64,
    /// The frame in the robot's base frame.
    pub pose: DualQuaternion<S>,
}

impl Chain {
    /// The number of sections.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().section_count(), 2);
    /// ```
    #[must_use]
    pub fn section_count(&self) -> usize {
        self.space.sections().len()
    }

    fn check_section(&self, section: usize) -> Result<(), RobotError> {
        let sections = self.section_count();
        if section < sections { Ok(()) } else { Err(RobotError::SectionIndex { index: section, sections }) }
    }

    /// The frame of the backbone point at arc fraction `s` in `[0, 1]` of section `section`
    /// (0-based), in the base frame: the frames of the sections and offsets before it, times
    /// the exact power `x^s` of the section's screw ([`Section::partial_pose`](crate::Section::partial_pose)).
    /// DQ Robotics' `fkm(q, i)` is `frame(q, i, 1.0)`. Generic over the scalar.
    ///
    /// Errors: the configuration's ([`RobotError::WrongDof`], [`RobotError::NonFinite`]),
    /// [`RobotError::SectionIndex`], and `s` outside `[0, 1]`.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let x = robot.frame(&[0.0_f64; 4], 1, 0.5).unwrap();
    /// assert_eq!(x.translation(), [0.0, 0.0, 720.0]);
    /// assert!(robot.frame(&[0.0_f64; 4], 2, 0.5).is_err());
    /// assert!(robot.frame(&[0.0_f64; 4], 0, 1.5).is_err());
    /// ```
    pub fn frame<S: Scalar>(&self, q: &[S], section: usize, s: S) -> Result<DualQuaternion<S>, RobotError> {
        check_configuration(q, self.space.dof())?;
        self.check_section(section)?;
        let mut x = self.base().map(S::from_f64);
        let (mut at, mut k) = (0, 0);
        for link in self.links() {
            match link {
                Link::Section(sec) => {
                    let qs = &q[at..at + sec.dof()];
                    if k == section {
                        return Ok(x * sec.partial_pose(qs, s)?);
                    }
                    x = x * sec.pose(qs)?;
                    at += sec.dof();
                    k += 1;
                }
                Link::Offset(o) => x = x * o.map(S::from_f64),
            }
        }
        Err(RobotError::SectionIndex { index: section, sections: k })
    }

    /// The tip frame of every section in the base frame (offsets before it included), base
    /// first. Generic over the scalar.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let frames = robot.section_frames(&[0.0_f64; 4]).unwrap();
    /// assert_eq!(frames[0].translation(), [0.0, 0.0, 480.0]);
    /// ```
    pub fn section_frames<S: Scalar>(&self, q: &[S]) -> Result<Vec<DualQuaternion<S>>, RobotError> {
        check_configuration(q, self.space.dof())?;
        let mut frames = Vec::with_capacity(self.section_count());
        self.fold_links(q, None, |link, x| {
            if matches!(link, Link::Section(_)) {
                frames.push(*x);
            }
        });
        Ok(frames)
    }

    /// `points` evenly spaced frames on every section, both ends included (`s = k / (points
    /// - 1)`; one point is the section's tip), section by section from the base. The tool
    /// frame is [`pose`](crate::Kinematics::pose). Generic over the scalar.
    ///
    /// Errors: the configuration's, and `points` outside `1..=100000`
    /// ([`RobotError::InvalidArgument`]).
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let frames = robot.backbone_frames(&[0.0_f64; 4], 5).unwrap();
    /// assert_eq!(frames.len(), 10);
    /// assert_eq!(frames[9].pose.translation(), [0.0, 0.0, 960.0]);
    /// assert!(robot.backbone_frames(&[0.0_f64; 4], 0).is_err());
    /// ```
    pub fn backbone_frames<S: Scalar>(&self, q: &[S], points: usize) -> Result<Vec<BackboneFrame<S>>, RobotError> {
        check_configuration(q, self.space.dof())?;
        if !(1..=MAX_BACKBONE_POINTS).contains(&points) {
            return Err(RobotError::InvalidArgument {
                name: "points",
                message: format!("must be 1 to {MAX_BACKBONE_POINTS} points per section, got {points}"),
            });
        }
        let fraction = |k: usize| if points == 1 { 1.0 } else { k as f64 / (points - 1) as f64 };
        let mut frames = Vec::with_capacity(points * self.section_count());
        let mut x = self.base().map(S::from_f64);
        let (mut at, mut section) = (0, 0);
        for link in self.links() {
            match link {
                Link::Section(sec) => {
                    let qs = &q[at..at + sec.dof()];
                    for k in 0..points {
                        let s = fraction(k);
                        frames.push(BackboneFrame { section, s, pose: x * sec.partial_pose(qs, S::from_f64(s))? });
                    }
                    x = x * sec.pose(qs)?;
                    at += sec.dof();
                    section += 1;
                }
                Link::Offset(o) => x = x * o.map(S::from_f64),
            }
        }
        Ok(frames)
    }
}
