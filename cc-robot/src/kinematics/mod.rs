//! The one trait of every model, and the dual-quaternion model itself.
//!
//! Owns [`Kinematics`] (a pose generic over the scalar; exact Jacobians by forward-mode AD
//! through it, in `ad`), its implementation for [`Chain`](crate::Chain) with the fast
//! Jacobian walks of chains (`plain`: arc by arc from each arc's twist, with an AVX2 copy;
//! `long_chain`: section by section, `O(n)`), and [`InBendingVector`], the view of a model in
//! `(u, v)` that the solvers iterate in.
//!
//! May use: `chain`, `space`, `model`, `error` and `cpu`. What is built on the trait (the
//! DQ Robotics family of Jacobians, batches, baselines, statics, code generation, the
//! front ends) sits above and is reached from here only in docs.

use std::borrow::Cow;

use dq_core::{DualQuaternion, Scalar};
use nalgebra::{Matrix6xX, SMatrix};

use crate::error::RobotError;
use crate::space::ConfigurationSpace;

pub(crate) mod ad;
mod bending_vector;
mod chain;
pub(crate) mod long_chain;
pub(crate) mod plain;

pub use bending_vector::InBendingVector;

/// A forward-kinematics model of a continuum robot: the dual-quaternion [`Chain`](crate::Chain), robots
/// declared with [`continuum_robot!`](crate::continuum_robot), and the DH and DH-Taylor
/// baselines ([`DhModel`](crate::DhModel)).
///
/// Implementors write [`pose`](Self::pose) once, generic over the scalar; the same code
/// then gives values (`f64`) and exact Jacobians (forward-mode AD), with no heap
/// allocation for chains of up to 32 coordinates. What a model has besides its pose (the
/// meaning, labels and limits of its coordinates, its tendons) is its
/// [`ConfigurationSpace`], built once and handed out by reference: solvers read it and
/// evaluate the model only through its own `pose`.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let robot = presets::paper_robot();
/// let q = [0.50077283_f64, 0.84570048, 1.037373, 0.63563323];
/// let p = robot.position(&q).unwrap();
/// assert!((p[0] - 369.8146).abs() < 1e-3);
/// let j = robot.geometric_jacobian(&q).unwrap(); // 6 x 4: [J_v; J_w]
/// assert_eq!(j.shape(), (6, 4));
/// ```
pub trait Kinematics {
    /// The model's name: `dq`, `dh`, `dh-taylor`, or a declared robot's type name.
    fn model_name(&self) -> &str;

    /// The coordinates, their limits and the tendons.
    fn space(&self) -> &ConfigurationSpace;

    /// Number of coordinates.
    fn dof(&self) -> usize {
        self.space().dof()
    }

    /// The tip frame in the base frame, for coordinates `q` (length [`dof`](Self::dof)).
    ///
    /// Errors: [`RobotError::WrongDof`] for a wrong length, [`RobotError::NonFinite`] for NaN
    /// or infinite coordinates.
    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError>;

    /// The tip position (mm) in the base frame. Models whose native output is a matrix
    /// override this to skip the conversion to a dual quaternion.
    fn position<S: Scalar>(&self, q: &[S]) -> Result<[S; 3], RobotError> {
        Ok(self.pose(q)?.translation())
    }

    /// The model as a runtime chain of sections, when it is one: chains and robots declared
    /// with [`continuum_robot!`](crate::continuum_robot) (the same description; the DH
    /// baselines are not). The frames along the backbone are computed on it.
    ///
    /// ```
    /// use cc_robot::{DhModel, Kinematics, examples::PaperRobot, presets};
    /// assert!(PaperRobot.as_chain().is_some());
    /// assert!(DhModel::exact(&presets::paper_robot()).as_chain().is_none());
    /// ```
    fn as_chain(&self) -> Option<&crate::chain::Chain> {
        None
    }

    /// The frame of the backbone point at arc fraction `s` in `[0, 1]` of section `section`
    /// (0-based), in the base frame, generic over the scalar (so AD gives its Jacobian:
    /// [`Jacobians::point_jacobian`](crate::Jacobians::point_jacobian)); see
    /// [`Chain::frame`](crate::Chain::frame).
    ///
    /// Errors: [`RobotError::NoBackbone`] for models that are not chains of sections, and
    /// those of `Chain::frame` (section index, `s` outside `[0, 1]`, the configuration).
    ///
    /// ```
    /// use cc_robot::{Kinematics, examples::PaperRobot};
    /// let x = PaperRobot.frame(&[0.0_f64; 4], 0, 1.0).unwrap();
    /// assert_eq!(x.translation(), [0.0, 0.0, 480.0]);
    /// ```
    fn frame<S: Scalar>(&self, q: &[S], section: usize, s: S) -> Result<DualQuaternion<S>, RobotError> {
        match self.as_chain() {
            Some(chain) => chain.frame(q, section, s),
            None => Err(RobotError::NoBackbone { model: self.model_name().to_owned() }),
        }
    }

    /// The straight configuration: no bending, no twist, rest lengths.
    ///
    /// ```
    /// use cc_robot::{Kinematics, examples::PaperRobot};
    /// assert_eq!(PaperRobot.straight_configuration(), vec![0.0; 4]);
    /// ```
    fn straight_configuration(&self) -> Vec<f64> {
        self.space().straight()
    }

    /// Checks `q` against every limit (boxes, bending discs, tendon travel); see
    /// [`ConfigurationSpace::check`].
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert!(presets::paper_robot().check_limits(&[2.0, 0.0, 0.0, 0.0]).is_err());
    /// ```
    fn check_limits(&self, q: &[f64]) -> Result<(), RobotError> {
        self.space().check(q)
    }

    /// The shortening (mm) of every tendon, grouped by section; see
    /// [`ConfigurationSpace::tendon_shortening`].
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let dl = presets::paper_robot().tendon_shortening(&[0.5, 0.0, 0.0, 0.0]).unwrap();
    /// assert!((dl[0][0] - 5.0).abs() < 1e-12);
    /// ```
    fn tendon_shortening(&self, q: &[f64]) -> Result<Vec<Vec<f64>>, RobotError> {
        self.space().tendon_shortening(q)
    }

    /// The configuration that best matches tendon shortenings; see
    /// [`ConfigurationSpace::configuration_from_tendons`].
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let sol = presets::paper_robot().configuration_from_tendons(&[vec![5.0, 0.0, -5.0, 0.0], vec![0.0; 4]]).unwrap();
    /// assert!((sol.q[0] - 0.5).abs() < 1e-12);
    /// ```
    fn configuration_from_tendons(&self, shortening: &[Vec<f64>]) -> Result<crate::space::TendonSolution, RobotError> {
        self.space().configuration_from_tendons(shortening)
    }

    /// `true` when the model can be evaluated with every section in bending-vector
    /// coordinates `(u, v)` ([`pose_bending_vector`](Self::pose_bending_vector)), where it
    /// is analytic at the straight configuration. Solvers iterate there
    /// ([`InBendingVector`](crate::InBendingVector)) and convert back. The DH baselines
    /// exist only in `(phi, delta)`.
    fn has_bending_vector_form(&self) -> bool {
        false
    }

    /// [`space`](Self::space) with every section in bending-vector coordinates `(u, v)`:
    /// the space of [`pose_bending_vector`](Self::pose_bending_vector). Chains (and the
    /// declared robots, through [`as_chain`](Self::as_chain)) keep it, built once; other
    /// models build it on each call.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().bending_vector_space().labels()[1], "v1");
    /// ```
    fn bending_vector_space(&self) -> Cow<'_, ConfigurationSpace> {
        match self.as_chain() {
            Some(chain) => chain.bending_vector_space(),
            None => Cow::Owned(self.space().in_coordinates(crate::model::Coordinates::BendingVector)),
        }
    }

    /// The tip frame for coordinates `q` read with every section in `(u, v)` (the layout of
    /// `space().in_coordinates(Coordinates::BendingVector)`).
    ///
    /// Errors: [`RobotError::NoBendingVectorForm`] unless
    /// [`has_bending_vector_form`](Self::has_bending_vector_form), and the errors of `pose`.
    fn pose_bending_vector<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        let _ = q;
        Err(RobotError::NoBendingVectorForm { model: self.model_name().to_owned() })
    }

    /// The geometric Jacobian `J = [J_v; J_w]` (6 x n, columns in the order of the
    /// coordinates): tip linear velocity over angular velocity, both in the base frame.
    /// Writes column `j` to `columns[j]` and returns the pose; no heap allocation for up to
    /// 32 coordinates.
    fn geometric_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 6]]) -> Result<DualQuaternion<f64>, RobotError>
    where
        Self: Sized,
    {
        ad::geometric_into(self, q, columns)
    }

    /// The geometric Jacobian as a 6 x n nalgebra matrix.
    fn geometric_jacobian(&self, q: &[f64]) -> Result<Matrix6xX<f64>, RobotError>
    where
        Self: Sized,
    {
        let mut cols = vec![[0.0; 6]; q.len()];
        self.geometric_jacobian_into(q, &mut cols)?;
        Ok(Matrix6xX::from_fn(q.len(), |i, j| cols[j][i]))
    }

    /// The geometric Jacobian of a robot with a compile-time number of coordinates, in one
    /// AD pass with `N` tangents (plain chains: arc by arc), no heap at all.
    fn geometric_jacobian_fixed<const N: usize>(
        &self,
        q: &[f64; N],
    ) -> Result<(DualQuaternion<f64>, SMatrix<f64, 6, N>), RobotError>
    where
        Self: Sized,
    {
        ad::geometric_fixed(self, q)
    }

    /// The 3 x n position Jacobian `d p / d q` (columns to `columns`); returns the position.
    fn position_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 3]]) -> Result<[f64; 3], RobotError>
    where
        Self: Sized,
    {
        ad::position_into(self, q, columns)
    }

    /// The 8 x n dual-quaternion Jacobian `d x / d q` (the paper's Eq. 24-27 stacked:
    /// rows `rw, rx, ry, rz, dw, dx, dy, dz`); returns the pose.
    fn dual_quaternion_jacobian_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 8]],
    ) -> Result<DualQuaternion<f64>, RobotError>
    where
        Self: Sized,
    {
        ad::dual_quaternion_into(self, q, columns)
    }
}
