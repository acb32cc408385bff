//! Batches: many configurations in one call, read from the caller's array without a copy,
//! computed with the GIL released on every core (SIMD lanes where the robot has them).

use cc_robot::{Chain, Kinematics, Parallelism, RobotError};
use dq_core::DualQuaternion;
use numpy::{PyArray2, PyArray3, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::arrays::{batch, finite};
use crate::errors::{Failure, Outcome};
use crate::robot::Robot;

/// A batch of the library that writes `dof` columns of `R` rows per configuration.
type ColumnBatch<const R: usize> = fn(&Chain, &[f64], &mut [[f64; R]], Parallelism) -> Result<(), RobotError>;

impl Robot {
    /// The `(N, R, n)` array of `columns` over the rows of `Q`, computed with the GIL released
    /// (the library writes columns; numpy's layout is row-major).
    #[allow(non_snake_case)]
    fn column_batch<'py, const R: usize>(
        &self,
        py: Python<'py>,
        Q: &Bound<'py, PyAny>,
        columns: ColumnBatch<R>,
    ) -> Outcome<Bound<'py, PyArray3<f64>>> {
        let dof = self.chain.dof();
        let qs = batch(Q, "Q", dof)?;
        let flat = self.rows(&qs)?;
        let n = qs.shape()[0];
        let out = PyArray3::<f64>::zeros(py, [n, R, dof], false);
        let mut writer = out.readwrite();
        let values = writer.as_slice_mut().map_err(|e| Failure::shape("output", e))?;
        let chain = &self.chain;
        py.detach(|| {
            let mut cols = vec![[0.0; R]; n * dof];
            columns(chain, flat, &mut cols, Parallelism::AllCores)?;
            for (matrix, cols) in values.chunks_exact_mut(R * dof).zip(cols.chunks_exact(dof)) {
                for (j, col) in cols.iter().enumerate() {
                    for (i, v) in col.iter().enumerate() {
                        matrix[i * dof + j] = *v;
                    }
                }
            }
            Ok::<_, Failure>(())
        })?;
        drop(writer);
        Ok(out)
    }

    /// The configurations of `qs` as one flat slice, every value finite.
    fn rows<'a>(&self, qs: &'a numpy::PyReadonlyArray2<'_, f64>) -> Outcome<&'a [f64]> {
        let flat = qs.as_slice().map_err(|e| Failure::shape("Q", e))?;
        finite(flat, "Q")?;
        Ok(flat)
    }
}

#[pymethods]
impl Robot {
    /// The tip pose of every row of ``Q`` (shape (N, n), float64, C-contiguous) as ``vec8``
    /// rows, shape (N, 8).
    #[allow(non_snake_case)]
    fn fkm_batch<'py>(&self, py: Python<'py>, Q: &Bound<'py, PyAny>) -> Outcome<Bound<'py, PyArray2<f64>>> {
        let qs = batch(Q, "Q", self.chain.dof())?;
        let flat = self.rows(&qs)?;
        let n = qs.shape()[0];
        let out = PyArray2::<f64>::zeros(py, [n, 8], false);
        let mut writer = out.readwrite();
        let values = writer.as_slice_mut().map_err(|e| Failure::shape("output", e))?;
        let chain = &self.chain;
        py.detach(|| {
            let mut poses = vec![DualQuaternion::identity(); n];
            cc_robot::poses_batch(chain, flat, &mut poses, Parallelism::AllCores)?;
            for (row, x) in values.chunks_exact_mut(8).zip(&poses) {
                row.copy_from_slice(&x.to_array());
            }
            Ok::<_, Failure>(())
        })?;
        drop(writer);
        Ok(out)
    }

    /// The tip position (mm) of every row of ``Q`` (shape (N, n)), shape (N, 3).
    #[allow(non_snake_case)]
    fn positions_batch<'py>(&self, py: Python<'py>, Q: &Bound<'py, PyAny>) -> Outcome<Bound<'py, PyArray2<f64>>> {
        let qs = batch(Q, "Q", self.chain.dof())?;
        let flat = self.rows(&qs)?;
        let n = qs.shape()[0];
        let out = PyArray2::<f64>::zeros(py, [n, 3], false);
        let mut writer = out.readwrite();
        let values = writer.as_slice_mut().map_err(|e| Failure::shape("output", e))?;
        let (points, _) = values.as_chunks_mut::<3>();
        let chain = &self.chain;
        py.detach(|| cc_robot::positions_batch(chain, flat, points, Parallelism::AllCores))?;
        drop(writer);
        Ok(out)
    }

    /// The pose Jacobian ``d vec8(x) / d q`` (DQ Robotics' ``pose_jacobian``) of every row of
    /// ``Q`` (shape (N, n)), shape (N, 8, n).
    #[allow(non_snake_case)]
    fn pose_jacobians_batch<'py>(&self, py: Python<'py>, Q: &Bound<'py, PyAny>) -> Outcome<Bound<'py, PyArray3<f64>>> {
        self.column_batch::<8>(py, Q, cc_robot::pose_jacobians_batch)
    }

    /// The tendon Jacobian ``d l / d q`` (mm per coordinate unit, rows in the order of
    /// ``tendon_labels``) of every row of ``Q`` (shape (N, n)), shape (N, m, n).
    #[allow(non_snake_case)]
    fn tendon_jacobians_batch<'py>(
        &self,
        py: Python<'py>,
        Q: &Bound<'py, PyAny>,
    ) -> Outcome<Bound<'py, PyArray3<f64>>> {
        let dof = self.chain.dof();
        let tendons = self.chain.space().tendon_rows().len();
        if tendons == 0 {
            return Err(Failure::input("tendon_jacobians_batch", "the robot has no tendons"));
        }
        let qs = batch(Q, "Q", dof)?;
        let flat = self.rows(&qs)?;
        let n = qs.shape()[0];
        let out = PyArray3::<f64>::zeros(py, [n, tendons, dof], false);
        let mut writer = out.readwrite();
        let values = writer.as_slice_mut().map_err(|e| Failure::shape("output", e))?;
        let chain = &self.chain;
        py.detach(|| cc_robot::tendon_jacobians_batch(chain, flat, values, Parallelism::AllCores))?;
        drop(writer);
        Ok(out)
    }

    /// The geometric Jacobian ``[J_v; J_w]`` of every row of ``Q`` (shape (N, n)), shape
    /// (N, 6, n).
    #[allow(non_snake_case)]
    fn jacobians_batch<'py>(&self, py: Python<'py>, Q: &Bound<'py, PyAny>) -> Outcome<Bound<'py, PyArray3<f64>>> {
        self.column_batch::<6>(py, Q, cc_robot::jacobians_batch)
    }
}
