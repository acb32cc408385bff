//! `continuum_dq.DQ`: a dual quaternion, as the kinematics returns poses.

use dq_core::{DualQuaternion, Quaternion};
use numpy::{PyArray1, PyArray2, ToPyArray};
use pyo3::prelude::*;

use crate::arrays::{array1, fixed};
use crate::errors::{Failure, Outcome};

/// A dual quaternion ``r + eps d`` (a unit one is a rigid pose: rotation ``r``, translation
/// ``t`` with ``d = t r / 2``). Lengths in mm.
#[pyclass(frozen, module = "continuum_dq", name = "DQ")]
#[derive(Debug, Clone, Copy)]
pub struct Dq(pub DualQuaternion<f64>);

#[pymethods]
impl Dq {
    /// A dual quaternion from its eight numbers ``(rw, rx, ry, rz, dw, dx, dy, dz)``, or from
    /// anything with a ``vec8()`` method in that order (a DQ Robotics ``DQ``).
    #[new]
    fn new(vec8: &Bound<'_, PyAny>) -> Outcome<Self> {
        let python = |e: PyErr| Failure::input("vec8", e);
        if vec8.hasattr("vec8").map_err(python)? && !vec8.is_instance_of::<Self>() {
            let numbers = vec8.call_method0("vec8").map_err(python)?;
            return Ok(Self(DualQuaternion::from_array(fixed::<8>(&numbers, "vec8()")?)));
        }
        if let Ok(dq) = vec8.cast::<Self>() {
            return Ok(*dq.get());
        }
        Ok(Self(DualQuaternion::from_array(fixed::<8>(vec8, "vec8")?)))
    }

    /// The pose of ``rotation`` then ``translation`` (mm): ``rotation`` a unit quaternion
    /// ``(w, x, y, z)`` (scalar first, DQ Robotics' order) or a ``scipy.spatial.transform.Rotation``
    /// (read with its ``as_quat()``, which is scalar last, ``(x, y, z, w)``, and reordered).
    #[staticmethod]
    #[pyo3(signature = (rotation, translation = None))]
    fn from_rotation(rotation: &Bound<'_, PyAny>, translation: Option<&Bound<'_, PyAny>>) -> Outcome<Self> {
        let r = unit_quaternion(rotation, "rotation")?;
        let t = translation.map(|t| fixed::<3>(t, "translation")).transpose()?.unwrap_or([0.0; 3]);
        Ok(Self(DualQuaternion::from_rotation_translation(r, t)))
    }

    /// The primary part ``r`` as a dual quaternion (DQ Robotics' ``P``).
    #[allow(non_snake_case)] // DQ Robotics' name
    fn P(&self) -> Self {
        Self(DualQuaternion { real: self.0.real, dual: Quaternion::new(0.0, 0.0, 0.0, 0.0) })
    }

    /// The dual part ``d`` as a dual quaternion (DQ Robotics' ``D``).
    #[allow(non_snake_case)] // DQ Robotics' name
    fn D(&self) -> Self {
        Self(DualQuaternion { real: self.0.dual, dual: Quaternion::new(0.0, 0.0, 0.0, 0.0) })
    }

    /// The inverse ``x^-1`` (``x * x.inv()`` is 1); an error for a zero primary part.
    fn inv(&self) -> Outcome<Self> {
        self.0.try_inverse().map(Self).map_err(|e| Failure::input("DQ.inv", e))
    }

    /// The dual-number norm ``|r| + eps (r . d) / |r|`` as a dual quaternion (DQ Robotics'
    /// ``norm``: 1 for a rigid pose).
    fn norm(&self) -> Self {
        let n = self.0.norm();
        let scalar = |w: f64| Quaternion::new(w, 0.0, 0.0, 0.0);
        Self(DualQuaternion { real: scalar(n.re), dual: scalar(n.eps[0]) })
    }

    /// The unit dual quaternion nearest in direction (``x / |x|``); an error for a zero
    /// primary part.
    fn normalize(&self) -> Outcome<Self> {
        self.0.try_normalize().map(Self).map_err(|e| Failure::input("DQ.normalize", e))
    }

    /// The logarithm of a unit dual quaternion (half the screw: ``exp(log(x)) == x``); an error
    /// for one that is not unit.
    fn log(&self) -> Outcome<Self> {
        self.0.ln().map(Self).map_err(|e| Failure::input("DQ.log", e))
    }

    /// The exponential of a pure dual quaternion (``exp(log(x)) == x``).
    fn exp(&self) -> Self {
        Self(self.0.exp())
    }

    /// Whether every one of the eight numbers is within ``tol`` of ``other``'s (a DQ or
    /// anything ``DQ(...)`` takes); ``x == y`` compares them exactly.
    #[pyo3(signature = (other, tol = 1e-12))]
    fn isclose(&self, other: &Bound<'_, PyAny>, tol: f64) -> Outcome<bool> {
        let other = Self::new(other)?;
        Ok(self.0.to_array().iter().zip(other.0.to_array()).all(|(a, b)| (a - b).abs() <= tol))
    }

    /// ``np.asarray(x)``: the eight numbers, a float64 array of shape (8,).
    #[pyo3(signature = (dtype = None, copy = None))]
    fn __array__<'py>(
        &self,
        py: Python<'py>,
        dtype: Option<&Bound<'py, PyAny>>,
        copy: Option<bool>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let _ = copy; // always a new array
        let a = array1(py, &self.0.to_array()).into_any();
        match dtype {
            Some(d) => a.call_method1("astype", (d,)),
            None => Ok(a),
        }
    }

    fn __add__(&self, other: &Self) -> Self {
        Self(self.0 + other.0)
    }

    fn __sub__(&self, other: &Self) -> Self {
        Self(self.0 - other.0)
    }

    fn __neg__(&self) -> Self {
        Self(-self.0)
    }

    fn __truediv__<'py>(&self, py: Python<'py>, k: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        match k.extract::<f64>() {
            Ok(k) => Ok(Self(self.0.scale(1.0 / k)).into_pyobject(py)?.into_any().unbind()),
            Err(_) => Ok(py.NotImplemented()),
        }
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

    /// The product ``self * other`` (``a * b`` is the pose ``b`` expressed in ``a``'s frame),
    /// or every number times a float.
    fn __mul__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        let product = if let Ok(o) = other.cast::<Self>() {
            self.0 * o.get().0
        } else if let Ok(k) = other.extract::<f64>() {
            self.0.scale(k)
        } else {
            return Ok(py.NotImplemented());
        };
        Ok(Self(product).into_pyobject(py)?.into_any().unbind())
    }

    /// ``k * x``: every number times a float.
    fn __rmul__<'py>(&self, py: Python<'py>, k: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        match k.extract::<f64>() {
            Ok(k) => Ok(Self(self.0.scale(k)).into_pyobject(py)?.into_any().unbind()),
            Err(_) => Ok(py.NotImplemented()),
        }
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

/// A unit quaternion from ``(w, x, y, z)`` or from a scipy ``Rotation`` (its ``as_quat()``
/// is ``(x, y, z, w)``); `what` names it in errors.
pub fn unit_quaternion(value: &Bound<'_, PyAny>, what: &str) -> Outcome<Quaternion<f64>> {
    let python = |e: PyErr| Failure::input(what, e);
    let q = if value.hasattr("as_quat").map_err(python)? {
        let xyzw = value.call_method0("as_quat").map_err(python)?;
        let [x, y, z, w] = fixed::<4>(&xyzw, &format!("{what}.as_quat()"))?;
        Quaternion::new(w, x, y, z)
    } else {
        let [w, x, y, z] = fixed::<4>(value, what)?;
        Quaternion::new(w, x, y, z)
    };
    let n = q.norm();
    if (n - 1.0).abs() > 1e-6 {
        return Err(Failure::input(
            what,
            format!("must be a unit quaternion (w, x, y, z), scalar first, or a scipy Rotation; got norm {n}"),
        ));
    }
    Ok(q)
}
