//! Frames anywhere on the backbone, generic over the scalar: the pose of the point at arc
//! fraction `s` of a section (the exact power `x^s` of the section's screw), every
//! section's tip frame, and evenly spaced frames along the whole backbone. Forward AD
//! through them gives the Jacobian of any backbone point
//! ([`Jacobians::point_jacobian`](crate::Jacobians::point_jacobian)).

use std::ops::Range;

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
                Link::Joint(j) => {
                    x = j.then(x, q[at]);
                    at += 1;
                }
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
        self.frames_at(q, &self.backbone_points(points, None)?)
    }

    /// The `(section, s)` of `points` evenly spaced points on every section (or only on
    /// `section`), both ends included (`s = k / (points - 1)`; one point is the section's
    /// tip), base first: the points of [`backbone_frames`](Self::backbone_frames).
    ///
    /// Errors: `points` outside `1..=100000` ([`RobotError::InvalidArgument`]) and
    /// [`RobotError::SectionIndex`].
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// assert_eq!(robot.backbone_points(3, Some(1)).unwrap(), [(1, 0.0), (1, 0.5), (1, 1.0)]);
    /// assert_eq!(robot.backbone_points(1, None).unwrap(), [(0, 1.0), (1, 1.0)]);
    /// ```
    pub fn backbone_points(&self, points: usize, section: Option<usize>) -> Result<Vec<(usize, f64)>, RobotError> {
        if !(1..=MAX_BACKBONE_POINTS).contains(&points) {
            return Err(RobotError::InvalidArgument {
                name: "points",
                message: format!("must be 1 to {MAX_BACKBONE_POINTS} points per section, got {points}"),
            });
        }
        let sections = match section {
            Some(i) => {
                self.check_section(i)?;
                i..i + 1
            }
            None => 0..self.section_count(),
        };
        let fraction = |k: usize| if points == 1 { 1.0 } else { k as f64 / (points - 1) as f64 };
        Ok(sections.flat_map(|i| (0..points).map(move |k| (i, fraction(k)))).collect())
    }

    /// Checks backbone points `(section, s)`: a section of this chain, `s` in `[0, 1]`.
    pub(crate) fn check_points(&self, at: &[(usize, f64)]) -> Result<(), RobotError> {
        for &(section, s) in at {
            self.check_section(section)?;
            if !(0.0..=1.0).contains(&s) {
                return Err(RobotError::InvalidArgument {
                    name: "s",
                    message: format!("an arc fraction must be in [0, 1], got {s}"),
                });
            }
        }
        Ok(())
    }

    /// The frames of the backbone points `at`, each `(section, s)` as in
    /// [`frame`](Self::frame), in one walk along the chain (`O(links + points)`, whatever
    /// their order), in the order given. Generic over the scalar.
    ///
    /// Errors: the configuration's, [`RobotError::SectionIndex`], and `s` outside `[0, 1]`.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let frames = robot.frames_at(&[0.0_f64; 4], &[(1, 0.5), (0, 1.0)]).unwrap();
    /// assert_eq!(frames[0].pose.translation(), [0.0, 0.0, 720.0]);
    /// assert_eq!((frames[1].section, frames[1].s), (0, 1.0));
    /// assert!(robot.frames_at(&[0.0_f64; 4], &[(0, 2.0)]).is_err());
    /// ```
    pub fn frames_at<S: Scalar>(&self, q: &[S], at: &[(usize, f64)]) -> Result<Vec<BackboneFrame<S>>, RobotError> {
        check_configuration(q, self.space.dof())?;
        self.check_points(at)?;
        let mut out = vec![None; at.len()];
        self.walk_points(
            at,
            self.base().map(S::from_f64),
            |i, x, section, qs| {
                let (k, s) = at[i];
                out[i] =
                    Some(BackboneFrame { section: k, s, pose: *x * section.partial_pose(&q[qs], S::from_f64(s))? });
                Ok(())
            },
            |x, section, qs| Ok(x * section.pose(&q[qs])?),
            |x, o| x * o.map(S::from_f64),
            |x, joint, i| Ok(joint.then(x, q[i])),
        )?;
        Ok(out.into_iter().flatten().collect())
    }

    /// The positions (mm, base frame) of the backbone points `at`, each `(section, s)` as in
    /// [`frame`](Self::frame), in one walk, in the order given: the translations of
    /// [`frames_at`](Self::frames_at) without the points' rotations (each point costs an arc's
    /// translation and one rotation by its section's base frame). Generic over the scalar.
    ///
    /// Errors: the configuration's, [`RobotError::SectionIndex`], and `s` outside `[0, 1]`.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let q = [0.3, 0.2, 0.5, -0.1];
    /// let p = robot.points_at(&q, &[(1, 0.5)]).unwrap();
    /// let x = robot.frames_at(&q, &[(1, 0.5)]).unwrap();
    /// assert!(p[0].iter().zip(x[0].pose.translation()).all(|(a, b)| (a - b).abs() < 1e-12));
    /// ```
    pub fn points_at<S: Scalar>(&self, q: &[S], at: &[(usize, f64)]) -> Result<Vec<[S; 3]>, RobotError> {
        check_configuration(q, self.space.dof())?;
        self.check_points(at)?;
        let mut out = vec![[S::from_f64(0.0); 3]; at.len()];
        // the state: the frame so far and, once per section, its translation
        let base = self.base().map(S::from_f64);
        let with_origin = |x: DualQuaternion<S>| (x, Some(x.translation()));
        self.walk_points(
            at,
            with_origin(base),
            |i, (x, origin): &(DualQuaternion<S>, Option<[S; 3]>), section, qs| {
                let local = section.partial_translation(&q[qs], S::from_f64(at[i].1))?;
                let o = origin.unwrap_or_else(|| x.translation());
                out[i] = dq_core::vec3::add(o, x.real.rotate(local));
                Ok(())
            },
            |(x, _), section, qs| Ok(with_origin(x * section.pose(&q[qs])?)),
            |(x, _), o| with_origin(x * o.map(S::from_f64)),
            |(x, _), joint, i| Ok(with_origin(joint.then(x, q[i]))),
        )?;
        Ok(out)
    }

    /// Walks the links once from the base with a state `x` (the frame so far, and what else
    /// the caller carries): `point(i, x, section, coordinates)` for every point `at[i]` on a
    /// section, with `x` at the section's base, then `past` carries `x` across the section,
    /// `offset` across an offset and `joint(x, joint, coordinate)` across a joint. Points are visited section by section, each section's
    /// in the order given (`O(links + points)`).
    pub(crate) fn walk_points<X>(
        &self,
        at: &[(usize, f64)],
        mut x: X,
        mut point: impl FnMut(usize, &X, &crate::model::Section, Range<usize>) -> Result<(), RobotError>,
        mut past: impl FnMut(X, &crate::model::Section, Range<usize>) -> Result<X, RobotError>,
        offset: impl Fn(X, &DualQuaternion<f64>) -> X,
        mut joint: impl FnMut(X, &crate::model::Joint, usize) -> Result<X, RobotError>,
    ) -> Result<(), RobotError> {
        let mut order: Vec<usize> = (0..at.len()).collect();
        order.sort_by_key(|&i| at[i].0);
        let mut next = order.into_iter().peekable();
        let (mut start, mut k) = (0, 0);
        for link in self.links() {
            match link {
                Link::Section(section) => {
                    let range = start..start + section.dof();
                    while let Some(i) = next.next_if(|&i| at[i].0 == k) {
                        point(i, &x, section, range.clone())?;
                    }
                    x = past(x, section, range.clone())?;
                    start = range.end;
                    k += 1;
                }
                Link::Offset(o) => x = offset(x, o),
                Link::Joint(j) => {
                    x = joint(x, j, start)?;
                    start += 1;
                }
            }
        }
        Ok(())
    }
}
