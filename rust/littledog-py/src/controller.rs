//! `littledog.Controller`: the paper's three IK controllers for Python.

use littledog::controller::{
    Controller, ControllerKind, ControllerOptions, Gains, JointLimitOptions, MeasuredState,
    SwingTarget, TaskCommand,
};
use littledog::model::Model;
use littledog::pinv::PinvOptions;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{array1, joints, quaternion_wxyz, stance as stance_set, to_py, vector3};

/// One of the paper's IK controllers: `single_leg`, `workspace_centering` or `hybrid`.
///
/// Keyword options (defaults are the core's, documented there): `com_gain` (2 /s),
/// `swing_gain` (2 /s), `orientation_gain` (5 /s), `centering_gain` (2 /s), `position_limits`
/// (True), `limit_margin` (0.05 rad), `limit_gain` (20 /s), `speed_limits` (True),
/// `pinv_max_joint_rate` (7 rad/s).
#[pyclass(module = "littledog._core", name = "Controller", frozen)]
pub struct PyController {
    inner: Box<dyn Controller + Send + Sync>,
}

#[pymethods]
impl PyController {
    #[new]
    #[pyo3(signature = (kind = "hybrid", *, com_gain = None, swing_gain = None, orientation_gain = None,
        centering_gain = None, position_limits = None, limit_margin = None, limit_gain = None,
        speed_limits = None, pinv_max_joint_rate = None, consistent_motions = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        kind: &str,
        com_gain: Option<f64>,
        swing_gain: Option<f64>,
        orientation_gain: Option<f64>,
        centering_gain: Option<f64>,
        position_limits: Option<bool>,
        limit_margin: Option<f64>,
        limit_gain: Option<f64>,
        speed_limits: Option<bool>,
        pinv_max_joint_rate: Option<f64>,
        consistent_motions: Option<bool>,
    ) -> PyResult<Self> {
        let kind = kind.parse::<ControllerKind>().map_err(to_py)?;
        let g = Gains::default();
        let l = JointLimitOptions::default();
        let p = PinvOptions::default();
        let options = ControllerOptions {
            gains: Gains {
                com: com_gain.unwrap_or(g.com),
                swing: swing_gain.unwrap_or(g.swing),
                orientation: orientation_gain.unwrap_or(g.orientation),
                centering: centering_gain.unwrap_or(g.centering),
            },
            limits: JointLimitOptions {
                position_limits: position_limits.unwrap_or(l.position_limits),
                margin: limit_margin.unwrap_or(l.margin),
                gain: limit_gain.unwrap_or(l.gain),
                speed_limits: speed_limits.unwrap_or(l.speed_limits),
            },
            pinv: PinvOptions {
                max_joint_rate: pinv_max_joint_rate.unwrap_or(p.max_joint_rate),
            },
            posture: None,
            consistent_motions: consistent_motions.unwrap_or(false),
        };
        let inner = kind.build(&Model::littledog(), options).map_err(to_py)?;
        Ok(PyController { inner })
    }

    /// The controller's name.
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.kind().name()
    }

    /// One control step: joint rates for the commanded COM (and swing-foot) motion.
    ///
    /// Arguments (world frame, SI): `q` (12,), `base_position` (3,), `base_quaternion_wxyz` (4,),
    /// `stance` (4 bools, FL FR HL HR, at least 3 true), `com_position` and `com_velocity` (3,)
    /// desired, `swing_position` and `swing_velocity` (3,) desired for the lifted foot (required
    /// exactly when one foot is lifted), `body_yaw` desired yaw (rad).
    ///
    /// Returns a dict: `qdot` (12,), `com_velocity` and `swing_velocity` (3,) after feedback,
    /// `limited` (12,) bools of joints whose limit task was active, `speed_scale` float.
    #[pyo3(signature = (q, base_position, base_quaternion_wxyz, stance, com_position, com_velocity,
        swing_position = None, swing_velocity = None, body_yaw = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn solve<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        base_position: &Bound<'py, PyAny>,
        base_quaternion_wxyz: &Bound<'py, PyAny>,
        stance: &Bound<'py, PyAny>,
        com_position: &Bound<'py, PyAny>,
        com_velocity: &Bound<'py, PyAny>,
        swing_position: Option<&Bound<'py, PyAny>>,
        swing_velocity: Option<&Bound<'py, PyAny>>,
        body_yaw: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let state = MeasuredState {
            q: joints(q, "q")?,
            base_position: vector3(base_position, "base_position")?,
            base_orientation: quaternion_wxyz(base_quaternion_wxyz, "base_quaternion_wxyz")?,
        };
        let swing = match (swing_position, swing_velocity) {
            (Some(p), Some(v)) => Some(SwingTarget {
                position: vector3(p, "swing_position")?,
                velocity: vector3(v, "swing_velocity")?,
            }),
            (None, None) => None,
            _ => {
                return Err(PyValueError::new_err(
                    "swing_position and swing_velocity must be given together",
                ))
            }
        };
        let cmd = TaskCommand {
            stance: stance_set(stance, "stance")?,
            com_position: vector3(com_position, "com_position")?,
            com_velocity: vector3(com_velocity, "com_velocity")?,
            swing,
            body_yaw,
            stance_descent: [0.0; 4],
        };
        let sol = self.inner.solve(&cmd, &state).map_err(to_py)?;
        let d = PyDict::new(py);
        d.set_item("qdot", array1(py, sol.qdot.as_slice()))?;
        d.set_item("com_velocity", array1(py, sol.com_velocity.as_slice()))?;
        d.set_item("swing_velocity", array1(py, sol.swing_velocity.as_slice()))?;
        d.set_item("limited", sol.limited.to_vec())?;
        d.set_item("speed_scale", sol.speed_scale)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!("Controller({:?})", self.inner.kind().name())
    }
}
