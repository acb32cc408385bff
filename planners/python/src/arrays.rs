//! numpy in and out: vectors and batches checked for dtype, shape, layout and finiteness
//! (never converted in a way that could change a value), and results as float64 arrays.

use numpy::{
    PyArray1, PyArray2, PyArrayDescrMethods, PyArrayMethods, PyReadonlyArray2, PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::prelude::*;

use crate::errors::{Failure, Outcome};

/// `value`'s numpy dtype when it is an array that is not float64 (`None` for float64 arrays
/// and for anything that is not an array).
fn foreign_dtype(value: &Bound<'_, PyAny>) -> Option<String> {
    let array = value.cast::<PyUntypedArray>().ok()?;
    let dtype = array.dtype();
    if dtype.is_equiv_to(&numpy::dtype::<f64>(value.py())) {
        return None;
    }
    Some(dtype.to_string())
}

/// The Python type's name of `value`, for messages.
fn type_name(value: &Bound<'_, PyAny>) -> String {
    value.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into())
}

fn dtype_failure(what: &str, dtype: &str) -> Failure {
    Failure::shape(
        what,
        format!("needs float64 values, got an array of {dtype} (convert it with np.asarray(x, dtype=np.float64))"),
    )
}

/// The values of `value`: a 1-D float64 numpy array or a sequence of numbers (Python
/// floats or ints), checked finite.
pub fn vector(value: &Bound<'_, PyAny>, what: &str) -> Outcome<Vec<f64>> {
    if let Some(dtype) = foreign_dtype(value) {
        return Err(dtype_failure(what, &dtype));
    }
    let values: Vec<f64> = if let Ok(array) = value.cast::<PyArray1<f64>>() {
        array.readonly().as_array().to_vec()
    } else if let Ok(array) = value.cast::<PyUntypedArray>() {
        return Err(Failure::shape(what, format!("needs a 1-D array, got shape {:?}", array.shape())));
    } else if value.is_instance_of::<pyo3::types::PyString>() {
        return Err(Failure::shape(what, "needs numbers, got a str"));
    } else {
        value.extract().map_err(|_| {
            Failure::shape(what, format!("needs a sequence of numbers or a float64 array, got {}", type_name(value)))
        })?
    };
    finite(&values, what)?;
    Ok(values)
}

/// [`vector`] of exactly `N` values.
pub fn fixed<const N: usize>(value: &Bound<'_, PyAny>, what: &str) -> Outcome<[f64; N]> {
    let values = vector(value, what)?;
    values.as_slice().try_into().map_err(|_| Failure::shape(what, format!("needs {N} values, got {}", values.len())))
}

/// An error naming the first value of `values` that is NaN or infinite.
pub fn finite(values: &[f64], what: &str) -> Outcome<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(Failure::input(what, format!("value {i} is {}: every value must be finite", values[i]))),
        None => Ok(()),
    }
}

/// A batch of `columns` values per row: a C-contiguous float64 array of shape
/// `(N, columns)`, borrowed without a copy.
pub fn batch<'py>(value: &Bound<'py, PyAny>, what: &str, columns: usize) -> Outcome<PyReadonlyArray2<'py, f64>> {
    if let Some(dtype) = foreign_dtype(value) {
        return Err(dtype_failure(what, &dtype));
    }
    let shape_needed = format!("(N, {columns})");
    let array = match value.cast::<PyArray2<f64>>() {
        Ok(array) => array,
        Err(_) => {
            return Err(match value.cast::<PyUntypedArray>() {
                Ok(a) => Failure::shape(what, format!("needs shape {shape_needed}, got {:?}", a.shape())),
                Err(_) => Failure::shape(
                    what,
                    format!("needs a float64 numpy array of shape {shape_needed}, got {}", type_name(value)),
                ),
            });
        }
    };
    if array.shape()[1] != columns {
        return Err(Failure::shape(what, format!("needs shape {shape_needed}, got {:?}", array.shape())));
    }
    if !array.is_c_contiguous() {
        return Err(Failure::shape(
            what,
            "needs a C-contiguous array (a slice or transpose is not; use np.ascontiguousarray(Q))",
        ));
    }
    array.try_readonly().map_err(|e| Failure::shape(what, format!("cannot be read: {e}")))
}

/// A float64 array of `values`.
pub fn array1<'py>(py: Python<'py>, values: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, values)
}

/// A `(rows.len(), N)` float64 array of `rows`.
pub fn array2<'py, const N: usize>(py: Python<'py>, rows: &[[f64; N]]) -> Bound<'py, PyArray2<f64>> {
    PyArray2::from_owned_array(py, numpy::ndarray::Array2::from_shape_fn((rows.len(), N), |(i, j)| rows[i][j]))
}
