//! Simulation options with their documented defaults.

use crate::error::Error;

/// How the 12 leg joints are modelled in rapier3d.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum JointModel {
    /// A reduced-coordinate multibody rooted at the body (exact joints; rapier rebuilds the
    /// multibody's mass matrix at every substep). The default.
    #[default]
    Multibody,
    /// Maximal coordinates: every link is a free rigid body held to its parent by an impulse
    /// revolute joint (cheaper per substep; the joints are constraints solved iteratively, so
    /// they can drift or give under load). An experiment, not a replacement: about 5x the
    /// steps/s of the multibody at 1 ms / 4 iterations, but with the light hip-roll links and
    /// feet the iterative solve is too soft (standing sags about 10 mm) and every controller
    /// falls in every case of `littledog cases`, even at 16 solver iterations.
    Impulse,
}

impl JointModel {
    /// Both, the default first.
    pub const ALL: [JointModel; 2] = [JointModel::Multibody, JointModel::Impulse];

    /// Public name: `multibody` or `impulse` (what [`str::parse`] takes).
    pub fn name(self) -> &'static str {
        match self {
            JointModel::Multibody => "multibody",
            JointModel::Impulse => "impulse",
        }
    }
}

crate::names::public_names!(JointModel, "joints");

/// How often the multibody's mass matrix is assembled and factored.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MassMatrixUpdate {
    /// Once per physics step, at its first substep; the later substeps keep it (and its
    /// factorizations) with their own poses, Jacobians, velocities and forces, as an
    /// integrator that computes the mass matrix once per step does (MuJoCo's). The default:
    /// project choice, from `littledog cases --sweep` (docs/cases/sweep.csv,
    /// docs/PERFORMANCE.md "The mass matrix once per step"): at the default 5 ms step of five
    /// 1 ms substeps the table is that of every substep's, and a step is 1.38–1.46× faster.
    #[default]
    Step,
    /// At every substep (rapier's own behaviour).
    Substep,
}

impl MassMatrixUpdate {
    /// Both, the default first.
    pub const ALL: [MassMatrixUpdate; 2] = [MassMatrixUpdate::Step, MassMatrixUpdate::Substep];

    /// Public name: `step` or `substep` (what [`str::parse`] takes).
    pub fn name(self) -> &'static str {
        match self {
            MassMatrixUpdate::Step => "step",
            MassMatrixUpdate::Substep => "substep",
        }
    }
}

crate::names::public_names!(MassMatrixUpdate, "mass_matrix");

/// Smallest accepted physics step, s: below it a 10 ms control step takes more than a thousand
/// physics steps, which no study here needs (the finest setting measured is 0.5 ms).
pub const MIN_PHYSICS_DT: f64 = 1e-5;
/// Largest accepted physics step, s.
pub const MAX_PHYSICS_DT: f64 = 0.02;

/// How the rapier3d world is stepped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimOptions {
    /// Physics step, s: how often rapier runs collision detection and rebuilds the contacts;
    /// the integration step is `physics_dt / solver_iterations`. Default 0.005 (5 ms, of 5
    /// substeps: rapier integrates at 1 ms). Project choice, from `littledog cases --sweep`
    /// (docs/cases/sweep.csv, docs/PERFORMANCE.md "The solver"): with 1 ms substeps of 4 PGS
    /// sweeps the case table is that of the finest setting (0.5 ms, 4 substeps) within
    /// 0.2 mm whether contacts are rebuilt every 1, 2, 5 or 10 ms, and rebuilding them every
    /// 5 ms instead of every 1 ms is 1.2× the steps/s; 5 ms keeps control rates of 200, 100,
    /// 50, 40 Hz … possible (1/control_hz a multiple of it).
    pub physics_dt: f64,
    /// Control period, s: targets are held for `control_dt / physics_dt` physics steps.
    /// Default 0.01 (100 Hz, what LittleDog's host computer ran). Must be a whole multiple
    /// of `physics_dt`.
    pub control_dt: f64,
    /// rapier's `num_solver_iterations`: substeps per physics step, each of which rebuilds
    /// the constraints (and the mass matrix, with [`MassMatrixUpdate::Substep`]). Default 5
    /// (1 ms substeps, see [`Self::physics_dt`]). Project choice, with [`Self::pgs_iterations`], from
    /// `littledog cases` at each setting (docs/PERFORMANCE.md, "The solver"): 1 ms substeps
    /// of 4 PGS sweeps give the case table of the finest setting, as 0.25 ms substeps of 1
    /// sweep (rapier's default) did, at about 3× the speed; the cheaper settings had lost the
    /// table because the solver had not converged, not because of the time step.
    pub solver_iterations: usize,
    /// rapier's `num_internal_pgs_iterations`: projected Gauss-Seidel sweeps over the
    /// constraints inside each substep. Default 4 (see [`Self::solver_iterations`]).
    pub pgs_iterations: usize,
    /// Foot-ground friction coefficient. Default: the model's (1.0).
    pub friction: Option<f64>,
    /// How the leg joints are modelled. Default [`JointModel::Multibody`].
    pub joints: JointModel,
    /// How often the multibody's mass matrix is rebuilt. Default [`MassMatrixUpdate::Step`].
    pub mass_matrix: MassMatrixUpdate,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            physics_dt: 0.005,
            control_dt: 0.01,
            solver_iterations: 5,
            pgs_iterations: 4,
            friction: None,
            joints: JointModel::Multibody,
            mass_matrix: MassMatrixUpdate::Step,
        }
    }
}

impl SimOptions {
    /// Physics steps per control step.
    pub fn substeps(&self) -> usize {
        (self.control_dt / self.physics_dt).round() as usize
    }

    /// Fails on values out of their domain.
    pub fn validate(&self) -> Result<(), Error> {
        let dt = self.physics_dt;
        if !(dt.is_finite() && (MIN_PHYSICS_DT..=MAX_PHYSICS_DT).contains(&dt)) {
            return Err(Error::invalid(
                "physics_dt",
                format!("must be in [{MIN_PHYSICS_DT}, {MAX_PHYSICS_DT}] s, got {dt}"),
            ));
        }
        if !(self.control_dt.is_finite()
            && self.control_dt >= self.physics_dt
            && self.control_dt <= 1.0)
        {
            return Err(Error::invalid(
                "control_dt",
                format!("must be in [physics_dt, 1] s, got {}", self.control_dt),
            ));
        }
        let ratio = self.control_dt / self.physics_dt;
        if (ratio - ratio.round()).abs() > 1e-6 * ratio {
            return Err(Error::invalid(
                "control_dt",
                format!(
                    "must be a whole multiple of physics_dt ({} / {})",
                    self.control_dt, self.physics_dt
                ),
            ));
        }
        if !(1..=64).contains(&self.solver_iterations) {
            return Err(Error::invalid("solver_iterations", "must be in 1..=64"));
        }
        if !(1..=64).contains(&self.pgs_iterations) {
            return Err(Error::invalid("pgs_iterations", "must be in 1..=64"));
        }
        if let Some(f) = self.friction {
            if !(f.is_finite() && (0.0..=10.0).contains(&f)) {
                return Err(Error::invalid(
                    "friction",
                    format!("must be in [0, 10], got {f}"),
                ));
            }
        }
        Ok(())
    }
}
