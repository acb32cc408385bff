//! `continuum_dq.DQ`: a dual quaternion, as the kinematics returns poses.

use dq_core::DualQuaternion;
use numpy::{PyArray1, PyArray2, ToPyArray};
use pyo3::prelude::*;

use crate::arrays::{array1, fixed};
use crate::errors::Outcome;

/// A dual quaternion ``r + eps d`` (a unit one is a rigid pose: rotation ``r``, translation
/// ``t`` with ``d = t r / 2``). Lengths in mm.
#[pyclass(frozen, module = "continuum_dq", name = "DQ")]
#[derive(Debug, Clone, Copy)]
pub struct Dq(pub DualQuaternion<f64>);

#[pymethods]
impl Dq {
    /// A dual quaternion from its eight numbers ``(rw, rx, ry, rz, dw, dx, dy, dz)``.
    #[new]
    fn new(vec8: &Bound<'_, PyAny>) -> Outcome<Self> {
        Ok(Self(DualQuaternion::from_array(fixed::<8>(vec8, "vec8")?)))
    }

    /// The translation ``(x, y, z)`` in mm, shape (3,).
    fn translation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.0.translation())
    }

    /// The rotation quaternion ``(w, x, y, z)``, shape (4,).
    fn rotation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.0.real.to_array())
    }

    /// The 4 x 4 homogeneous matrix (translation in mm in the last column).
    fn matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.0.to_matrix4().to_pyarray(py)
    }

    /// The eight numbers ``(rw, rx, ry, rz, dw, dx, dy, dz)``, shape (8,) (DQ Robotics'
    /// ``vec8``).
    fn vec8<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.0.to_array())
    }

    /// The 8 x 8 matrix ``H+(x)`` with ``vec8(x * y) = H+(x) @ vec8(y)`` (DQ Robotics'
    /// ``hamiplus8``).
    fn hamiplus8<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.0.left_matrix().to_pyarray(py)
    }

    /// The 8 x 8 matrix ``H-(x)`` with ``vec8(y * x) = H-(x) @ vec8(y)`` (DQ Robotics'
    /// ``haminus8``).
    fn haminus8<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.0.right_matrix().to_pyarray(py)
    }

    /// The same pose with its translation in metres (DQ Robotics' and Pinocchio's unit; this
    /// package works in mm): the dual part times 1e-3.
    #[allow(clippy::wrong_self_convention)] // a Python method takes `&self`
    fn to_metres(&self) -> Self {
        Self(self.0.to_metres())
    }

    /// The same pose with its translation from metres to millimetres: the dual part times 1e3.
    #[allow(clippy::wrong_self_convention)] // a Python method takes `&self`
    fn to_millimetres(&self) -> Self {
        Self(self.0.to_millimetres())
    }

    /// The quaternion conjugate ``r* + eps d*`` (the inverse of a unit dual quaternion).
    fn conj(&self) -> Self {
        Self(self.0.conj())
    }

    /// The product ``self * other`` (``a * b`` is the pose ``b`` expressed in ``a``'s frame).
    fn __mul__(&self, other: &Self) -> Self {
        Self(self.0 * other.0)
    }

    fn __repr__(&self) -> String {
        let v = self.0.to_array();
        format!("DQ([{}])", v.map(|x| format!("{x:?}")).join(", "))
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.0.to_array() == other.0.to_array()
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Vec<f64>,))> {
        Ok((py.get_type::<Self>().into_any(), (self.0.to_array().to_vec(),)))
    }
}
