//! The paper's baselines: the Denavit-Hartenberg model of the same arcs (4x4 matrices) and
//! its Taylor-expanded variant.
//!
//! Each section is the Webster-Jones DH table (Webster & Jones 2010, Table 2):
//!
//! | joint | theta   | d                 | a | alpha  |
//! |-------|---------|-------------------|---|--------|
//! | 1     | delta   | 0                 | 0 | -pi/2  |
//! | 2     | phi/2   | 0                 | 0 | +pi/2  |
//! | 3     | 0       | 2 rho sin(phi/2)  | 0 | -pi/2  |
//! | 4     | phi/2   | 0                 | 0 | +pi/2  |
//! | 5     | -delta  | 0                 | 0 | 0      |
//!
//! (plus a joint `theta = tau` for a twisting section), with `A = Rz(theta) Tz(d) Tx(a) Rx(alpha)`
//! multiplied as full 4x4 matrices. The exact model uses the literal `rho = L / phi`, so it
//! is 0/0 = NaN at `phi = 0`: that is the singularity the paper's dual quaternions avoid,
//! and it is reported, not patched. The Taylor model replaces `2 rho sin(phi/2) = L sinc(phi/2)`
//! by its Taylor polynomial of a chosen order in `phi`, finite everywhere but truncated.

use dq_core::{DualQuaternion, Quaternion, Scalar};

use crate::chain::{Chain, Link};
use crate::error::RobotError;
use crate::error::check_configuration;
use crate::kinematics::Kinematics;
use crate::model::Coordinates;
use crate::space::ConfigurationSpace;

/// A homogeneous 4x4 matrix, row-major (named so as not to collide with nalgebra's `Matrix4`).
pub type HomogeneousMatrix<S> = [[S; 4]; 4];

/// Which DH model.
///
/// ```
/// assert_eq!(cc_robot::DhVariant::Taylor { order: 4 }.name(), "dh-taylor");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DhVariant {
    /// The literal model with `rho = L / phi` (NaN at `phi = 0`).
    Exact,
    /// `L sinc(phi/2)` replaced by its Taylor polynomial up to `phi^order`.
    Taylor {
        /// Highest power of `phi` kept.
        order: u32,
    },
}

impl DhVariant {
    /// `dh` or `dh-taylor`.
    ///
    /// ```
    /// assert_eq!(cc_robot::DhVariant::Exact.name(), "dh");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Exact => "dh",
            Self::Taylor { .. } => "dh-taylor",
        }
    }
}

/// The default truncation order of the DH-Taylor model: terms up to `phi^4`
/// (relative error of `sinc(phi/2)` below `(phi/2)^6 / 7!`, about 5e-5 at `phi = pi/2`).
pub const DEFAULT_TAYLOR_ORDER: u32 = 4;

/// A DH baseline model of a chain (always in `phi-delta` coordinates, as the DH table is).
///
/// ```
/// use cc_robot::{DhModel, Kinematics, presets};
/// let robot = presets::paper_robot();
/// let dh = DhModel::exact(&robot);
/// let q = [0.7_f64, 0.4, 0.3, -1.0];
/// let (a, b) = (dh.position(&q).unwrap(), robot.position(&q).unwrap());
/// assert!((0..3).all(|i| (a[i] - b[i]).abs() < 1e-9));
/// assert!(dh.position(&[0.0_f64; 4]).unwrap()[2].is_nan()); // 0/0 at straight
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DhModel {
    chain: Chain,
    variant: DhVariant,
}

impl DhModel {
    /// The literal DH model.
    ///
    /// ```
    /// let dh = cc_robot::DhModel::exact(&cc_robot::presets::paper_robot());
    /// assert_eq!(cc_robot::Kinematics::model_name(&dh), "dh");
    /// ```
    #[must_use]
    pub fn exact(chain: &Chain) -> Self {
        Self { chain: chain.with_coordinates(Coordinates::PhiDelta), variant: DhVariant::Exact }
    }

    /// The DH-Taylor model with terms up to `phi^order` (`order <= 30`).
    ///
    /// ```
    /// use cc_robot::{DhModel, Kinematics, presets};
    /// let t = DhModel::taylor(&presets::paper_robot(), 4).unwrap();
    /// assert_eq!(t.position(&[0.0; 4]).unwrap(), [0.0, 0.0, 960.0]); // finite at straight
    /// assert!(DhModel::taylor(&presets::paper_robot(), 99).is_err());
    /// ```
    pub fn taylor(chain: &Chain, order: u32) -> Result<Self, RobotError> {
        if order > 30 {
            return Err(cc_description::DescriptionError::new(
                "taylor order",
                format!("must be at most 30, got {order}"),
            )
            .into());
        }
        Ok(Self { chain: chain.with_coordinates(Coordinates::PhiDelta), variant: DhVariant::Taylor { order } })
    }

    /// The variant.
    ///
    /// ```
    /// let dh = cc_robot::DhModel::exact(&cc_robot::presets::paper_robot());
    /// assert_eq!(dh.variant(), cc_robot::DhVariant::Exact);
    /// ```
    #[must_use]
    pub fn variant(&self) -> DhVariant {
        self.variant
    }

    /// `d = 2 rho sin(phi/2)` of joint 3, literal or Taylor-expanded.
    #[inline]
    fn chord<S: Scalar>(&self, phi: S, length: S) -> S {
        let half = phi * S::from_f64(0.5);
        match self.variant {
            DhVariant::Exact => {
                let rho = length / phi;
                S::from_f64(2.0) * rho * half.sin()
            }
            DhVariant::Taylor { order } => {
                // L * sum_{2k <= order} (-1)^k (phi/2)^(2k) / (2k+1)!
                let x2 = half * half;
                let (mut term, mut sum) = (S::one(), S::one());
                for k in 1..=order / 2 {
                    let k = f64::from(k);
                    term = -(term * x2) / S::from_f64((2.0 * k) * (2.0 * k + 1.0));
                    sum += term;
                }
                length * sum
            }
        }
    }

    /// The tip frame as a 4x4 homogeneous matrix, computed the DH way (the baseline's native
    /// output; [`Kinematics::pose`] converts it to a dual quaternion).
    ///
    /// ```
    /// let dh = cc_robot::DhModel::exact(&cc_robot::presets::paper_robot());
    /// let m = dh.tip_matrix(&[0.7, 0.4, 0.0001, 0.0]).unwrap();
    /// assert!((m[3][3] - 1.0_f64).abs() < 1e-15);
    /// ```
    pub fn tip_matrix<S: Scalar>(&self, q: &[S]) -> Result<HomogeneousMatrix<S>, RobotError> {
        check_configuration(q, self.chain.dof())?;
        let (zero, one) = (S::zero(), S::one());
        let mut m = to_matrix(self.chain.base());
        let mut at = 0;
        for link in self.chain.links() {
            match link {
                Link::Section(s) => {
                    let layout = s.layout();
                    let (phi, delta) = (q[at], q[at + 1]);
                    let length = s.length_of(&q[at..at + s.dof()]);
                    let half = phi * S::from_f64(0.5);
                    // (theta, d, cos alpha, sin alpha); alpha in {0, +-pi/2}, exact constants
                    let rows = [
                        (delta, zero, zero, -one),
                        (half, zero, zero, one),
                        (zero, self.chord(phi, length), zero, -one),
                        (half, zero, zero, one),
                        (-delta, zero, one, zero),
                    ];
                    for (theta, d, ca, sa) in rows {
                        m = mul(&m, &dh_matrix(theta, d, ca, sa));
                    }
                    if let Some(i) = layout.twist_index() {
                        m = mul(&m, &dh_matrix(q[at + i], zero, one, zero));
                    }
                    at += s.dof();
                }
                Link::Offset(o) => m = mul(&m, &to_matrix(o)),
                // a rigid joint has no DH approximation to make: its exact transform
                Link::Joint(j) => {
                    m = mul(&m, &dq_matrix(j.pose(q[at])));
                    at += 1;
                }
            }
        }
        Ok(mul(&m, &to_matrix(self.chain.tool())))
    }
}

/// `Rz(theta) Tz(d) Rx(alpha)` (a = 0) given `cos alpha`, `sin alpha`.
#[inline]
fn dh_matrix<S: Scalar>(theta: S, d: S, ca: S, sa: S) -> HomogeneousMatrix<S> {
    let (st, ct) = theta.sin_cos();
    let (zero, one) = (S::zero(), S::one());
    [[ct, -st * ca, st * sa, zero], [st, ct * ca, -ct * sa, zero], [zero, sa, ca, d], [zero, zero, zero, one]]
}

/// The homogeneous matrix of a unit dual quaternion, generic over the scalar.
fn dq_matrix<S: Scalar>(x: DualQuaternion<S>) -> HomogeneousMatrix<S> {
    let r = x.real.to_rotation_matrix();
    let t = x.translation();
    let (zero, one) = (S::zero(), S::one());
    [
        [r[0][0], r[0][1], r[0][2], t[0]],
        [r[1][0], r[1][1], r[1][2], t[1]],
        [r[2][0], r[2][1], r[2][2], t[2]],
        [zero, zero, zero, one],
    ]
}

/// The full 4x4 product.
#[inline]
fn mul<S: Scalar>(a: &HomogeneousMatrix<S>, b: &HomogeneousMatrix<S>) -> HomogeneousMatrix<S> {
    let mut c = [[S::zero(); 4]; 4];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, cij) in row.iter_mut().enumerate() {
            *cij = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
        }
    }
    c
}

/// A fixed pose's matrix, computed in `f64` and lifted to the scalar.
fn to_matrix<S: Scalar>(x: &DualQuaternion<f64>) -> HomogeneousMatrix<S> {
    dq_matrix(*x).map(|row| row.map(S::from_f64))
}

impl Kinematics for DhModel {
    fn space(&self) -> &ConfigurationSpace {
        self.chain.space()
    }

    fn model_name(&self) -> &str {
        self.variant.name()
    }

    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        let m = self.tip_matrix(q)?;
        let r = [[m[0][0], m[0][1], m[0][2]], [m[1][0], m[1][1], m[1][2]], [m[2][0], m[2][1], m[2][2]]];
        Ok(DualQuaternion::from_rotation_translation(Quaternion::from_rotation_matrix(r), [m[0][3], m[1][3], m[2][3]]))
    }

    #[inline]
    fn position<S: Scalar>(&self, q: &[S]) -> Result<[S; 3], RobotError> {
        let m = self.tip_matrix(q)?;
        Ok([m[0][3], m[1][3], m[2][3]])
    }
}
