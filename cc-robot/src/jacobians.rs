//! The Jacobians DQ Robotics users know, for every model, by forward AD through the model's
//! own generic code: pose (the dual-quaternion Jacobian), rotation, translation, a tool
//! axis as a Pluecker line, the squared distance to a point, the pose Jacobian's time
//! derivative (nested AD), backbone points and tendons.
//!
//! Owns the [`Jacobians`] extension trait (implemented for every [`Kinematics`] model) and
//! [`Matrix8xX`]. May use: `kinematics` (its AD core) and `error`; it never needs to know
//! which model it differentiates.

use dq_core::{Dual, DualQuaternion, Line};
use nalgebra::{DMatrix, Dyn, Matrix3xX, Matrix4xX, OMatrix, RowDVector, U8};

use crate::error::RobotError;
use crate::kinematics::Kinematics;
use crate::kinematics::ad::{D, dynamic_rows, vector_columns};

/// An 8 x n matrix: a dual-quaternion Jacobian, rows `rw, rx, ry, rz, dw, dx, dy, dz`.
pub type Matrix8xX = OMatrix<f64, U8, Dyn>;

/// `q_dot` of the model's length, finite.
fn check_rates(q_dot: &[f64], dof: usize) -> Result<(), RobotError> {
    if q_dot.len() != dof {
        return Err(RobotError::WrongDof { expected: dof, got: q_dot.len() });
    }
    match q_dot.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(RobotError::NonFinite { what: format!("q_dot[{i}] = {}", q_dot[i]) }),
        None => Ok(()),
    }
}

/// `q + q_dot eps`: the configuration moving along `q_dot`, for nested AD.
fn moving(q: &[f64], q_dot: &[f64]) -> Vec<Dual<f64>> {
    q.iter().zip(q_dot).map(|(&a, &b)| Dual::new(a, [b])).collect()
}

fn matrix<const R: usize>(columns: &[[f64; R]]) -> OMatrix<f64, nalgebra::Const<R>, Dyn> {
    OMatrix::<f64, nalgebra::Const<R>, Dyn>::from_fn(columns.len(), |i, j| columns[j][i])
}

/// The Jacobians of DQ Robotics (`pose_jacobian`, `rotation_jacobian`, ...) for every
/// [`Kinematics`] model, exact (forward AD through the model's `pose`). Implemented for
/// every model; `use cc_robot::prelude::*` brings it into scope.
///
/// ```
/// use cc_robot::{Jacobians, presets};
/// let robot = presets::paper_robot();
/// let (x, j) = robot.pose_jacobian(&[0.3, 0.2, 0.5, -0.1]).unwrap();
/// assert_eq!(j.shape(), (8, 4));
/// # let _ = x;
/// ```
pub trait Jacobians: Kinematics + Sized {
    /// The pose and its 8 x n dual-quaternion Jacobian `d x / d q` (DQ Robotics'
    /// `pose_jacobian`; rows `rw, rx, ry, rz, dw, dx, dy, dz`).
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let (_, j) = presets::paper_robot().pose_jacobian(&[0.0; 4]).unwrap();
    /// assert!(j.iter().all(|v| v.is_finite())); // exact at straight too
    /// ```
    fn pose_jacobian(&self, q: &[f64]) -> Result<(DualQuaternion<f64>, Matrix8xX), RobotError> {
        let mut columns = vec![[0.0; 8]; q.len()];
        let x = self.dual_quaternion_jacobian_into(q, &mut columns)?;
        Ok((x, matrix(&columns)))
    }

    /// The 4 x n Jacobian of the rotation quaternion `r` (DQ Robotics' `rotation_jacobian`:
    /// the first four rows of the pose Jacobian).
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let j = presets::paper_robot().rotation_jacobian(&[0.0; 4]).unwrap();
    /// assert_eq!(j[(2, 0)], 0.5); // d r_y / d u_1 = 1/2 at straight
    /// ```
    fn rotation_jacobian(&self, q: &[f64]) -> Result<Matrix4xX<f64>, RobotError> {
        Ok(self.pose_jacobian(q)?.1.fixed_rows::<4>(0).into_owned())
    }

    /// The 4 x n Jacobian of the translation as a pure quaternion `t = (0, x, y, z)` (DQ
    /// Robotics' `translation_jacobian`: its first row is zero).
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let j = presets::paper_robot().translation_jacobian(&[0.0; 4]).unwrap();
    /// assert_eq!(j.row(0).iter().copied().fold(0.0, f64::max), 0.0);
    /// assert_eq!(j.shape(), (4, 4));
    /// ```
    fn translation_jacobian(&self, q: &[f64]) -> Result<Matrix4xX<f64>, RobotError> {
        let mut columns = vec![[0.0; 4]; q.len()];
        vector_columns(self, q, &mut columns, |m, d| {
            let p = m.position(d)?;
            Ok([D::constant(0.0), p[0], p[1], p[2]])
        })?;
        Ok(matrix(&columns))
    }

    /// The tool axis `axis` (a direction in the tip frame, normalised) as a Pluecker line
    /// `l + eps m` in the base frame, and its 8 x n Jacobian (DQ Robotics' `line_jacobian`;
    /// rows `0, lx, ly, lz, 0, mx, my, mz`).
    ///
    /// Errors: those of the configuration, and an axis that is zero or not finite.
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let (line, j) = presets::paper_robot().line_jacobian(&[0.0; 4], [0.0, 0.0, 1.0]).unwrap();
    /// assert_eq!(line.direction, [0.0, 0.0, 1.0]);
    /// assert_eq!(j.shape(), (8, 4));
    /// ```
    fn line_jacobian(&self, q: &[f64], axis: [f64; 3]) -> Result<(Line<f64>, Matrix8xX), RobotError> {
        let norm = dq_core::vec3::norm(axis);
        if !(norm.is_finite() && norm > 0.0) {
            return Err(RobotError::InvalidArgument {
                name: "axis",
                message: format!("must be a finite, non-zero direction, got {axis:?}"),
            });
        }
        let axis = axis.map(|c| c / norm);
        let mut columns = vec![[0.0; 8]; q.len()];
        let value = vector_columns(self, q, &mut columns, |m, d| {
            let x = m.pose(d)?;
            let line = Line { direction: axis.map(D::constant), moment: [D::constant(0.0); 3] }.transform(&x);
            Ok(line.to_dual_quaternion().to_array())
        })?;
        let line = Line { direction: [value[1], value[2], value[3]], moment: [value[5], value[6], value[7]] };
        Ok((line, matrix(&columns)))
    }

    /// The squared distance from the tip to `point` (mm^2) and its 1 x n Jacobian (DQ
    /// Robotics' `point_to_point_distance_jacobian`, which also uses the squared distance:
    /// smooth where the distance is zero).
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let (d2, j) = presets::paper_robot().distance_jacobian(&[0.0; 4], [0.0, 0.0, 1000.0]).unwrap();
    /// assert_eq!(d2, 1600.0);
    /// assert_eq!(j.ncols(), 4);
    /// ```
    fn distance_jacobian(&self, q: &[f64], point: [f64; 3]) -> Result<(f64, RowDVector<f64>), RobotError> {
        if point.iter().any(|v| !v.is_finite()) {
            return Err(RobotError::NonFinite { what: format!("the point {point:?}") });
        }
        let mut columns = vec![[0.0; 1]; q.len()];
        let [d2] = vector_columns(self, q, &mut columns, |m, d| {
            let p = m.position(d)?;
            let e = [p[0] - point[0], p[1] - point[1], p[2] - point[2]];
            Ok([e[0] * e[0] + e[1] * e[1] + e[2] * e[2]])
        })?;
        Ok((d2, RowDVector::from_fn(q.len(), |_, j| columns[j][0])))
    }

    /// The time derivative `J_dot(q, q_dot)` of the 8 x n pose Jacobian along `q_dot`
    /// (DQ Robotics' `pose_jacobian_derivative`), by nested forward AD: exact.
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let robot = presets::paper_robot();
    /// let jd = robot.pose_jacobian_derivative(&[0.3, 0.2, 0.5, -0.1], &[0.0; 4]).unwrap();
    /// assert!(jd.iter().all(|v| *v == 0.0)); // at rest the Jacobian does not change
    /// ```
    fn pose_jacobian_derivative(&self, q: &[f64], q_dot: &[f64]) -> Result<Matrix8xX, RobotError> {
        check_rates(q_dot, self.dof())?;
        let mut columns = vec![[Dual::constant(0.0); 8]; q.len()];
        vector_columns(self, &moving(q, q_dot), &mut columns, |m, d| Ok(m.pose(d)?.to_array()))?;
        Ok(Matrix8xX::from_fn(q.len(), |i, j| columns[j][i].eps[0]))
    }

    /// The position of the backbone point at arc fraction `s` of section `section` and its
    /// 3 x n Jacobian (the Jacobian of DQ Robotics' `fkm(q, i)`, anywhere on the backbone).
    ///
    /// Errors: those of [`Kinematics::frame`].
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let robot = presets::paper_robot();
    /// let (p, j) = robot.point_jacobian(&[0.0; 4], 0, 0.5).unwrap();
    /// assert_eq!(p, [0.0, 0.0, 240.0]);
    /// assert_eq!(j[(0, 0)], 60.0); // d x / d u_1 = s^2 L / 2 at straight
    /// assert_eq!(j[(0, 2)], 0.0); // the distal section does not move it
    /// ```
    fn point_jacobian(&self, q: &[f64], section: usize, s: f64) -> Result<([f64; 3], Matrix3xX<f64>), RobotError> {
        let mut columns = vec![[0.0; 3]; q.len()];
        let p = vector_columns(self, q, &mut columns, |m, d| Ok(m.frame(d, section, D::constant(s))?.translation()))?;
        Ok((p, matrix(&columns)))
    }

    /// The tendon Jacobian `d l / d q` (mm per coordinate unit): one row per tendon in the
    /// order of [`ConfigurationSpace::tendon_rows`](crate::ConfigurationSpace::tendon_rows)
    /// (section by section), one column per coordinate; dense, from the sparse rows of
    /// [`ConfigurationSpace::tendon_jacobian_rows`](crate::ConfigurationSpace::tendon_jacobian_rows).
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let j = presets::paper_robot().tendon_jacobian(&[0.0; 4]).unwrap();
    /// assert_eq!(j.shape(), (8, 4));
    /// assert_eq!(j[(0, 0)], 10.0); // d l_1 / d u_1 = R: exact at straight
    /// ```
    fn tendon_jacobian(&self, q: &[f64]) -> Result<DMatrix<f64>, RobotError> {
        let rows = self.space().tendon_jacobian_rows(q)?;
        let mut j = DMatrix::zeros(rows.len(), q.len());
        for (i, row) in rows.iter().enumerate() {
            for &(c, value) in row {
                j[(i, c)] = value;
            }
        }
        Ok(j)
    }

    /// The time derivative of the tendon Jacobian along `q_dot`, by nested forward AD.
    ///
    /// ```
    /// use cc_robot::{Jacobians, presets};
    /// let robot = presets::paper_robot();
    /// // in (u, v) the tendon map is linear: its Jacobian never changes
    /// let uv = robot.with_coordinates(cc_robot::Coordinates::BendingVector);
    /// let jd = uv.tendon_jacobian_derivative(&[0.3, 0.2, 0.5, -0.1], &[1.0; 4]).unwrap();
    /// assert!(jd.iter().all(|v| v.abs() < 1e-15));
    /// ```
    fn tendon_jacobian_derivative(&self, q: &[f64], q_dot: &[f64]) -> Result<DMatrix<f64>, RobotError> {
        check_rates(q_dot, self.dof())?;
        let n = self.space().tendon_rows().len();
        let (_, rows) = dynamic_rows(self, &moving(q, q_dot), |m, d| {
            let mut out = vec![D::constant(Dual::constant(0.0)); n];
            m.space().tendon_shortenings_into(d, &mut out)?;
            Ok(out)
        })?;
        Ok(DMatrix::from_fn(n, q.len(), |i, j| rows[i][j].eps[0]))
    }
}

impl<K: Kinematics> Jacobians for K {}
