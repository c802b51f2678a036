//! Conversions between Python values and the core's types, with errors that name the
//! argument: array-likes of any real dtype are accepted (lists, float32, float64), shapes and
//! finiteness are checked, and results come back as fresh float64 numpy arrays.

use littledog::model::{JointVector, NUM_JOINTS, NUM_LEGS};
use littledog::{Error, StanceSet};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyBool;

/// Relative tolerance on a quaternion's norm before it is normalised; beyond it the
/// quaternion is rejected as not a rotation.
const QUATERNION_NORM_TOLERANCE: f64 = 1e-6;

pyo3::create_exception!(
    littledog,
    InvalidArgument,
    PyValueError,
    "An argument out of its documented domain (wrong type, shape or size, NaN, out of range, \
     unknown name); `argument` names it. A ValueError: nothing was changed."
);

/// A core error as a Python exception: [`Error::Invalid`] as `InvalidArgument` (a
/// `ValueError`) with the argument's name in its `argument` attribute, the others as
/// `ValueError`.
pub fn to_py(e: Error) -> PyErr {
    match &e {
        Error::Invalid { what, .. } => argument_error(what, e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// An `InvalidArgument` for argument `name` with message `msg`.
pub fn argument_error(name: &str, msg: String) -> PyErr {
    let err = InvalidArgument::new_err(msg);
    Python::attach(|py| {
        let _ = err.value(py).setattr("argument", name);
    });
    err
}

/// `obj` as a flat float64 vector of `shape`, or a `ValueError` naming `name`.
pub fn real_array(obj: &Bound<'_, PyAny>, name: &str, shape: &[usize]) -> PyResult<Vec<f64>> {
    // Fast paths: a contiguous float64 or float32 numpy array of the right shape (what
    // policies pass), copied straight from its buffer (`to_vec`, without the borrow
    // registration `readonly` does: the single env's step calls this every step).
    let fast: Option<Vec<f64>> = if let Ok(array) = obj.cast::<PyArrayDyn<f64>>() {
        (array.shape() == shape)
            .then(|| array.to_vec().ok())
            .flatten()
    } else if let Ok(array) = obj.cast::<PyArrayDyn<f32>>() {
        (array.shape() == shape)
            .then(|| {
                array
                    .to_vec()
                    .ok()
                    .map(|v| v.into_iter().map(f64::from).collect())
            })
            .flatten()
    } else {
        None
    };
    if let Some(values) = fast {
        if values.iter().any(|x| !x.is_finite()) {
            return Err(argument_error(
                name,
                format!("{name} contains NaN or infinite values"),
            ));
        }
        return Ok(values);
    }
    let np = obj.py().import("numpy")?;
    if np.call_method1("iscomplexobj", (obj,))?.is_truthy()? {
        return Err(argument_error(
            name,
            format!("{name} must be real-valued, got complex values"),
        ));
    }
    let converted = np
        .call_method1("asarray", (obj, "float64"))
        .map_err(|e| argument_error(name, format!("{name} must be a real-valued array: {e}")))?;
    let array = converted
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| argument_error(name, format!("{name} must be a real-valued array")))?;
    if array.shape() != shape {
        return Err(argument_error(
            name,
            format!("{name} must have shape {shape:?}, got {:?}", array.shape()),
        ));
    }
    let values: Vec<f64> = array.readonly().as_array().iter().copied().collect();
    if values.iter().any(|x| !x.is_finite()) {
        return Err(argument_error(
            name,
            format!("{name} contains NaN or infinite values"),
        ));
    }
    Ok(values)
}

/// A 12-vector of joint values.
pub fn joints(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<JointVector> {
    Ok(JointVector::from_column_slice(&real_array(
        obj,
        name,
        &[NUM_JOINTS],
    )?))
}

/// A 3-vector.
pub fn vector3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vector3<f64>> {
    Ok(Vector3::from_column_slice(&real_array(obj, name, &[3])?))
}

/// A (w, x, y, z) unit quaternion (normalised if within tolerance of unit norm).
pub fn quaternion_wxyz(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<UnitQuaternion<f64>> {
    let v = real_array(obj, name, &[4])?;
    let q = Quaternion::new(v[0], v[1], v[2], v[3]);
    let norm = q.norm();
    if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
        return Err(argument_error(
            name,
            format!("{name} must be a unit quaternion (w, x, y, z), got norm {norm}"),
        ));
    }
    Ok(UnitQuaternion::new_normalize(q))
}

/// A stance set from a sequence of 4 bools in FL, FR, HL, HR order.
pub fn stance(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<StanceSet> {
    let err = || {
        argument_error(
            name,
            format!("{name} must be a sequence of 4 bools (FL, FR, HL, HR)"),
        )
    };
    if obj.is_instance_of::<pyo3::types::PyString>() {
        return Err(err());
    }
    let items: Vec<Bound<'_, PyAny>> = obj
        .try_iter()
        .map_err(|_| err())?
        .collect::<PyResult<_>>()?;
    if items.len() != NUM_LEGS {
        return Err(argument_error(
            name,
            format!(
                "{name} must have 4 entries (FL, FR, HL, HR), got {}",
                items.len()
            ),
        ));
    }
    let mut flags = [false; NUM_LEGS];
    for (i, item) in items.iter().enumerate() {
        // Python bools and numpy.bool_ both convert; numbers and strings do not.
        if item.is_instance_of::<PyBool>()
            || matches!(
                item.get_type().name()?.to_string().as_str(),
                "bool" | "bool_"
            )
        {
            flags[i] = item.is_truthy()?;
        } else {
            return Err(err());
        }
    }
    Ok(StanceSet::from_flags(flags))
}

/// A fresh 1-D float64 array.
pub fn array1<'py>(py: Python<'py>, values: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, values)
}

/// A fresh float64 array of `shape` from row-major values.
pub fn array_nd<'py>(
    py: Python<'py>,
    values: Vec<f64>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    PyArray1::from_vec(py, values).reshape(shape.to_vec())
}
