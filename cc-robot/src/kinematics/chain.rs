//! The dual-quaternion model: [`Kinematics`] for [`Chain`], its poses composed by the chain
//! (`chain::compose`), its Jacobians by the walks of this folder.

use std::borrow::Cow;

use dq_core::{DualQuaternion, Scalar};

use super::Kinematics;
use super::ad;
use crate::chain::Chain;
use crate::error::RobotError;
use crate::space::ConfigurationSpace;

impl Kinematics for Chain {
    fn model_name(&self) -> &str {
        "dq"
    }

    fn space(&self) -> &ConfigurationSpace {
        self.configuration_space()
    }

    fn bending_vector_space(&self) -> Cow<'_, ConfigurationSpace> {
        Cow::Borrowed(self.configuration_space_uv())
    }

    #[inline(always)]
    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        self.evaluate::<S, false>(q)
    }

    fn has_bending_vector_form(&self) -> bool {
        true
    }

    fn as_chain(&self) -> Option<&Chain> {
        Some(self)
    }

    /// Plain chains (sections of two coordinates, no offsets, up to 16 sections) arc by arc,
    /// from each arc's twist; other chains by forward AD through the chain up to 32
    /// coordinates, link by link (`O(n)`) beyond and for chains with joints. No heap on any
    /// path.
    fn geometric_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 6]]) -> Result<DualQuaternion<f64>, RobotError> {
        if let Some(x) = self.plain_geometric_into(q, columns, None)? {
            return Ok(x);
        }
        if self.walks_sectionwise(q.len()) {
            self.sectionwise_geometric_into(q, columns)
        } else {
            ad::geometric_into(self, q, columns)
        }
    }

    /// As the trait's, but a plain chain (sections of two coordinates, no offsets) takes the
    /// arcs' twists (see `geometric_jacobian_into`).
    #[inline]
    fn geometric_jacobian_fixed<const N: usize>(
        &self,
        q: &[f64; N],
    ) -> Result<(DualQuaternion<f64>, nalgebra::SMatrix<f64, 6, N>), RobotError> {
        let mut m = nalgebra::SMatrix::<f64, 6, N>::zeros();
        match self.plain_geometric_fixed(q, &mut m)? {
            Some(x) => Ok((x, m)),
            None => ad::geometric_fixed(self, q),
        }
    }

    /// As [`geometric_jacobian_into`](Self::geometric_jacobian_into), position rows.
    fn position_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 3]]) -> Result<[f64; 3], RobotError> {
        if let Some(p) = self.plain_position_into(q, columns, None)? {
            return Ok(p);
        }
        if self.walks_sectionwise(q.len()) {
            let x = self.sectionwise_columns_into(q, columns, |_, f| [f[0], f[1], f[2]])?;
            Ok(x.translation())
        } else {
            ad::position_into(self, q, columns)
        }
    }

    /// As [`geometric_jacobian_into`](Self::geometric_jacobian_into), the 8 rows of `d x / d q`.
    fn dual_quaternion_jacobian_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 8]],
    ) -> Result<DualQuaternion<f64>, RobotError> {
        match self.plain_dual_quaternion_into(q, columns, None)? {
            Some(x) => Ok(x),
            None if self.walks_sectionwise(q.len()) => self.sectionwise_dual_quaternion_into(q, columns),
            None => ad::dual_quaternion_into(self, q, columns),
        }
    }

    #[inline]
    fn pose_bending_vector<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        self.evaluate::<S, true>(q)
    }
}
