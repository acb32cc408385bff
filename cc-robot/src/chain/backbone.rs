//! What a chain's configuration looks like: section frames, backbone points, and the
//! paper's Pluecker lines of the tip frame (Eq. 11-12).

use dq_core::Line;

use super::{Chain, Link};
use crate::error::{RobotError, check_configuration};

/// Most backbone points per section that [`Chain::backbone`] draws.
pub const MAX_BACKBONE_POINTS: usize = 100_000;

impl Chain {
    /// Points along the backbone (mm, base frame), `per_section` intervals on each section,
    /// from the base to the tip (for drawing).
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let pts = robot.backbone(&[0.0; 4], 4).unwrap();
    /// assert_eq!(pts.len(), 9);
    /// assert_eq!(pts[8], [0.0, 0.0, 960.0]);
    /// ```
    pub fn backbone(&self, q: &[f64], per_section: usize) -> Result<Vec<[f64; 3]>, RobotError> {
        check_configuration(q, self.space.dof())?;
        let n = per_section.max(1);
        if n > MAX_BACKBONE_POINTS {
            return Err(RobotError::Description(cc_description::DescriptionError::new(
                "per_section",
                format!("at most {MAX_BACKBONE_POINTS} points per section, got {n}"),
            )));
        }
        let mut x = *self.base();
        let mut points = vec![x.translation()];
        let mut at = 0;
        for link in self.links() {
            match link {
                Link::Section(s) => {
                    let qs = &q[at..at + s.dof()];
                    for k in 1..=n {
                        points.push((x * s.partial_pose(qs, k as f64 / n as f64)?).translation());
                    }
                    x = x * s.pose(qs)?;
                    at += s.dof();
                }
                Link::Offset(o) => {
                    x = x * *o;
                    points.push(x.translation());
                }
                Link::Joint(j) => {
                    x = j.then(x, q[at]);
                    points.push(x.translation());
                    at += 1;
                }
            }
        }
        Ok(points)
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
