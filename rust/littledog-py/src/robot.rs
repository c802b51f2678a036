//! `littledog.Robot` and `littledog.whole_body_jacobians`: the model, its kinematics and the
//! whole-body Jacobians for Python.

use littledog::kinematics::Kinematics;
use littledog::leg_ik::leg_ik;
use littledog::model::{Leg, Model, NUM_JOINTS, NUM_LEGS};
use numpy::{PyArray1, PyArrayDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{array1, array_nd, joints, quaternion_wxyz, real_array, to_py, vector3};

/// The LittleDog robot model: parameters, URDF, kinematics.
///
/// Joint order everywhere: FL, FR, HL, HR legs, each (hip_roll, hip_pitch, knee). Positions
/// are in the body frame (x forward, y left, z up, origin at the centre of the hip-roll
/// joints), in metres.
#[pyclass(module = "littledog._core", name = "Robot", frozen)]
pub struct Robot {
    model: Model,
}

fn leg_arg(obj: &Bound<'_, PyAny>) -> PyResult<Leg> {
    if let Ok(name) = obj.extract::<String>() {
        return name.parse::<Leg>().map_err(crate::convert::to_py);
    }
    match obj.extract::<i64>() {
        Ok(i) if (0..NUM_LEGS as i64).contains(&i) => Ok(Leg::ALL[i as usize]),
        _ => Err(PyValueError::new_err(
            "leg must be one of 'FL', 'FR', 'HL', 'HR' or an index 0..3",
        )),
    }
}

#[pymethods]
impl Robot {
    #[new]
    fn new() -> Self {
        Robot {
            model: Model::littledog(),
        }
    }

    /// The robot as a URDF document (root link `body`, joints named as `joint_names()`).
    fn urdf(&self) -> String {
        littledog::urdf::to_urdf(&self.model)
    }

    /// The home (standing) pose, shape (12,), rad.
    fn home_pose<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, self.model.home_pose().as_slice())
    }

    /// The 12 joint names in public order (`FL_hip_roll`, …, `HR_knee`).
    fn joint_names(&self) -> Vec<String> {
        self.model.joint_names()
    }

    /// Joint limits as a dict of (12,) arrays: `lower`, `upper` (rad), `velocity` (rad/s),
    /// `effort` (N·m).
    fn joint_limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("lower", array1(py, self.model.lower_limits().as_slice()))?;
        d.set_item("upper", array1(py, self.model.upper_limits().as_slice()))?;
        d.set_item(
            "velocity",
            array1(py, self.model.speed_limit_vector().as_slice()),
        )?;
        d.set_item(
            "effort",
            array1(py, &[self.model.servo.torque_limit; NUM_JOINTS]),
        )?;
        Ok(d)
    }

    /// Total mass of the robot, kg.
    #[getter]
    fn total_mass(&self) -> f64 {
        self.model.total_mass()
    }

    /// Radius of the spherical feet, m.
    #[getter]
    fn foot_radius(&self) -> f64 {
        self.model.foot_radius
    }

    /// Foot-centre positions P_L in the body frame, shape (4, 3), for joint angles `q` (12,).
    fn foot_positions<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let kin = Kinematics::new(&self.model, &joints(q, "q")?);
        array_nd(
            py,
            kin.feet.iter().flat_map(|f| f.iter().copied()).collect(),
            &[NUM_LEGS, 3],
        )
    }

    /// Body-frame centre of mass X_ML of all 13 links, shape (3,).
    fn com<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let kin = Kinematics::new(&self.model, &joints(q, "q")?);
        Ok(array1(py, kin.com.as_slice()))
    }

    /// ∂X_ML/∂q, shape (3, 12), m/rad.
    fn com_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let kin = Kinematics::new(&self.model, &joints(q, "q")?);
        array_nd(
            py,
            row_major(kin.com_jacobian.as_slice(), 3, NUM_JOINTS),
            &[3, NUM_JOINTS],
        )
    }

    /// Leg Jacobians ∂P_L,i/∂q_i, shape (4, 3, 3) (leg, foot coordinate, leg joint), m/rad.
    fn leg_jacobians<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let kin = Kinematics::new(&self.model, &joints(q, "q")?);
        let values = kin
            .leg_jacobians
            .iter()
            .flat_map(|j| row_major(j.as_slice(), 3, 3))
            .collect();
        array_nd(py, values, &[NUM_LEGS, 3, 3])
    }

    /// Closed-form leg IK: the (roll, pitch, knee) angles putting `leg`'s foot centre at
    /// `foot_position` (body frame), within the joint limits, closest to `seed` (default: the
    /// home pose). Raises ValueError when the target is out of reach.
    #[pyo3(signature = (leg, foot_position, seed=None))]
    fn leg_ik<'py>(
        &self,
        py: Python<'py>,
        leg: &Bound<'py, PyAny>,
        foot_position: &Bound<'py, PyAny>,
        seed: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let leg = leg_arg(leg)?;
        let target = vector3(foot_position, "foot_position")?;
        let seed = match seed {
            Some(s) => {
                let v = real_array(s, "seed", &[3])?;
                Some([v[0], v[1], v[2]])
            }
            None => None,
        };
        let q = leg_ik(self.model.leg(leg), &target, seed).map_err(to_py)?;
        Ok(array1(py, &q))
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, ())> {
        Ok((slf.get_type().into_any(), ()))
    }

    fn __repr__(&self) -> String {
        format!("Robot(littledog, {:.4} kg)", self.model.total_mass())
    }
}

/// Column-major nalgebra storage to row-major values.
pub fn row_major(col_major: &[f64], rows: usize, cols: usize) -> Vec<f64> {
    (0..rows * cols)
        .map(|k| col_major[(k % cols) * rows + k / cols])
        .collect()
}

/// The paper's whole-body Jacobians, eqs. (8)–(16), as a dict of numpy arrays.
///
/// - `cob` (3, 12): ∂X_B/∂q, eq. (10);
/// - `rotation` (12, 3, 3): ∂R_B/∂q_j for each joint j, eq. (12);
/// - `com` (3, 12): ∂X_MG/∂q (world COM), eq. (14);
/// - `swing` (3, 12): ∂P_G,sw/∂q for the swing foot, eq. (16), only when one foot swings.
///
/// `q` (12,) joint angles; `base_position` (3,) world position of the body frame's origin;
/// `base_quaternion_wxyz` (4,) body orientation (w, x, y, z), unit norm; `stance` 4 bools in
/// FL, FR, HL, HR order, at least 3 true. Raises ValueError naming the bad argument.
#[pyfunction]
pub fn whole_body_jacobians<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    base_position: &Bound<'py, PyAny>,
    base_quaternion_wxyz: &Bound<'py, PyAny>,
    stance: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let model = Model::littledog();
    let q = joints(q, "q")?;
    let _ = vector3(base_position, "base_position")?; // validated; the Jacobians do not depend on it
    let r = quaternion_wxyz(base_quaternion_wxyz, "base_quaternion_wxyz")?;
    let stance = crate::convert::stance(stance, "stance")?;
    let kin = Kinematics::new(&model, &q);
    let r_b = *r.to_rotation_matrix().matrix();
    let jac = littledog::whole_body_jacobians(&kin, &r_b, stance).map_err(|e| match e {
        littledog::Error::Stance(msg) => PyValueError::new_err(format!("invalid stance: {msg}")),
        other => to_py(other),
    })?;
    let d = PyDict::new(py);
    d.set_item(
        "cob",
        array_nd(
            py,
            row_major(jac.cob.as_slice(), 3, NUM_JOINTS),
            &[3, NUM_JOINTS],
        )?,
    )?;
    let rot = jac
        .rotation
        .iter()
        .flat_map(|m| row_major(m.as_slice(), 3, 3))
        .collect();
    d.set_item("rotation", array_nd(py, rot, &[NUM_JOINTS, 3, 3])?)?;
    d.set_item(
        "com",
        array_nd(
            py,
            row_major(jac.com.as_slice(), 3, NUM_JOINTS),
            &[3, NUM_JOINTS],
        )?,
    )?;
    if let Some((_, j)) = jac.swing {
        d.set_item(
            "swing",
            array_nd(py, row_major(j.as_slice(), 3, NUM_JOINTS), &[3, NUM_JOINTS])?,
        )?;
    }
    Ok(d)
}
