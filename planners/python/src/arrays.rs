//! numpy in and out: vectors and batches checked for dtype, shape, layout and finiteness
//! (converted only where float64 holds every value exactly: integers up to 2^53, float16 and
//! float32, lists of rows), and results as float64 arrays.

use numpy::{
    PyArray1, PyArray2, PyArrayDescrMethods, PyArrayMethods, PyReadonlyArray2, PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::prelude::*;

use crate::errors::{Failure, Outcome};

/// The largest integer magnitude whose conversion to float64 is exact for every smaller one.
const EXACT_INTEGERS: f64 = 9_007_199_254_740_992.0; // 2^53

/// `value` as a C-contiguous float64 numpy array when it is an array of another dtype whose
/// values float64 holds exactly (integers up to 2^53 in magnitude, float16 and float32);
/// `None` for a float64 array and for anything that is not an array; an error naming the fix
/// for the others (complex, bool, object, integers beyond 2^53, extended floats).
fn exact_float64<'py>(value: &Bound<'py, PyAny>, what: &str) -> Outcome<Option<Bound<'py, PyAny>>> {
    let Ok(array) = value.cast::<PyUntypedArray>() else { return Ok(None) };
    let dtype = array.dtype();
    if dtype.is_equiv_to(&numpy::dtype::<f64>(value.py())) {
        return Ok(None);
    }
    let (kind, size) = (dtype.kind(), dtype.itemsize());
    let refuse =
        |fix: &str| Err(Failure::shape(what, format!("needs float64 values, got an array of {dtype} ({fix})")));
    match kind {
        b'i' | b'u' => {}
        b'f' if size < 8 => {}
        b'c' => return refuse("complex: pass x.real if the imaginary parts are 0"),
        b'b' => return refuse("bool: a configuration is numbers"),
        _ => return refuse("convert it with np.asarray(x, dtype=np.float64)"),
    }
    let python = |e: PyErr| Failure::shape(what, e);
    let numpy = value.py().import("numpy").map_err(python)?;
    let converted = numpy.call_method1("ascontiguousarray", (value, "float64")).map_err(python)?;
    if matches!(kind, b'i' | b'u') {
        let largest: f64 = numpy
            .call_method1("abs", (&converted,))
            .and_then(|a| a.call_method0("max"))
            .and_then(|m| m.extract())
            .unwrap_or(0.0);
        if largest > EXACT_INTEGERS {
            return refuse("integers beyond 2^53 do not convert to float64 exactly");
        }
    }
    Ok(Some(converted))
}

/// The Python type's name of `value`, for messages.
fn type_name(value: &Bound<'_, PyAny>) -> String {
    value.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into())
}

/// The values of `value`: a 1-D float64 numpy array or a sequence of numbers (Python
/// floats or ints), checked finite.
pub fn vector(value: &Bound<'_, PyAny>, what: &str) -> Outcome<Vec<f64>> {
    let converted = exact_float64(value, what)?;
    let value = converted.as_ref().unwrap_or(value);
    let values: Vec<f64> = if let Ok(array) = value.cast::<PyArray1<f64>>() {
        array.readonly().as_array().to_vec()
    } else if let Ok(array) = value.cast::<PyUntypedArray>() {
        let hint = if array.ndim() == 2 {
            " (a batch of configurations, one per row, goes to the *_batch methods, e.g. positions_batch)"
        } else {
            ""
        };
        return Err(Failure::shape(what, format!("needs a 1-D array, got shape {:?}{hint}", array.shape())));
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
    let converted = match exact_float64(value, what)? {
        Some(array) => Some(array),
        // a list of lists (of Python floats or ints): one float64 array, copied once
        None if value.cast::<PyUntypedArray>().is_err() && value.is_instance_of::<pyo3::types::PyList>() => Some(
            value
                .py()
                .import("numpy")
                .and_then(|np| np.call_method1("ascontiguousarray", (value, "float64")))
                .map_err(|e| Failure::shape(what, format!("a list that is not rows of numbers: {e}")))?,
        ),
        None => None,
    };
    let value = converted.as_ref().unwrap_or(value);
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
