//! The plant: the robot's true dynamics (nominal parameters plus a payload
//! the controller is not told about), forward dynamics by Cholesky of D,
//! fixed-step RK4 with the torque held over each control period, and the
//! closed loop that runs a controller against it.

use nalgebra::{SVector, Vector3};

use crate::control::{Controller, Measurement, saturate};
use crate::robot::{Dynamics, JointParams};
use crate::trajectory::{Reference, Trajectory};
use dhgen_kernels::SplitMix64;
use dhgen_kernels::params::{M, MX, MY, MZ, PARAMS_PER_JOINT, XX, XY, XZ, YY, YZ, ZZ};

/// Why a simulation stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SimError {
    /// D(q) was not positive definite at time `t` (parameters not physical).
    SingularMassMatrix {
        /// Simulation time, s.
        t: f64,
    },
    /// The state stopped being finite at time `t`.
    NonFinite {
        /// Simulation time, s.
        t: f64,
    },
}

impl core::fmt::Display for SimError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            SimError::SingularMassMatrix { t } => {
                write!(f, "the mass matrix is not positive definite at t = {t} s")
            }
            SimError::NonFinite { t } => write!(f, "the state is not finite at t = {t} s"),
        }
    }
}

/// The true system a controller drives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant<const N: usize, R> {
    /// The robot (its functions evaluate the dynamics).
    pub robot: R,
    /// The true parameters: nominal plus payload.
    pub params: [JointParams; N],
}

/// Adds a point mass `mass` at `com_tool` (tool frame) to the last link's
/// parameters by the parallel-axis theorem; `tool` is the last link frame to
/// tool transform (rotation row-major, translation).
pub fn add_payload<const N: usize>(
    params: &mut [JointParams; N],
    mass: f64,
    com_tool: [f64; 3],
    tool_rotation: [[f64; 3]; 3],
    tool_translation: [f64; 3],
) {
    if N == 0 {
        return;
    }
    let c: [f64; 3] = core::array::from_fn(|i| {
        tool_translation[i]
            + (0..3)
                .map(|k| tool_rotation[i][k] * com_tool[k])
                .sum::<f64>()
    });
    let p = &mut params[N - 1];
    // A point mass has no inertia about its own centre: I_o = m (|c|^2 1 - c c^T).
    p[XX] += mass * (c[1] * c[1] + c[2] * c[2]);
    p[XY] -= mass * c[0] * c[1];
    p[XZ] -= mass * c[0] * c[2];
    p[YY] += mass * (c[0] * c[0] + c[2] * c[2]);
    p[YZ] -= mass * c[1] * c[2];
    p[ZZ] += mass * (c[0] * c[0] + c[1] * c[1]);
    p[MX] += mass * c[0];
    p[MY] += mass * c[1];
    p[MZ] += mass * c[2];
    p[M] += mass;
}

/// How a payload at `com_tool` (tool frame) changes the last link's
/// parameters per kilogram: the direction the payload form of adaptation uses.
pub fn payload_direction<const N: usize, R: Dynamics<N>>(
    robot: &R,
    com_tool: [f64; 3],
) -> JointParams {
    let mut p = [[0.0; PARAMS_PER_JOINT]; N];
    add_payload_to(robot, &mut p, 1.0, com_tool);
    if N == 0 {
        [0.0; PARAMS_PER_JOINT]
    } else {
        p[N - 1]
    }
}

/// [`add_payload`] with the robot's own (constant) tool transform,
/// `(base -> frame n)^-1 (base -> tool)`.
fn add_payload_to<const N: usize, R: Dynamics<N>>(
    robot: &R,
    params: &mut [JointParams; N],
    mass: f64,
    com_tool: [f64; 3],
) {
    if N == 0 {
        return;
    }
    let q = robot.home();
    let frames = robot.link_frames(&q);
    let tool = frames[N - 1]
        .try_inverse()
        .unwrap_or_else(nalgebra::Matrix4::identity)
        * robot.fk(&q);
    let rot = core::array::from_fn(|i| core::array::from_fn(|j| tool[(i, j)]));
    let tr = core::array::from_fn(|i| tool[(i, 3)]);
    add_payload(params, mass, com_tool, rot, tr);
}

impl<const N: usize, R: Dynamics<N>> Plant<N, R> {
    /// The nominal robot carrying `mass` kg at `com_tool` in the tool frame.
    pub fn with_payload(robot: R, mass: f64, com_tool: [f64; 3]) -> Self {
        let mut params = robot.params();
        add_payload_to(&robot, &mut params, mass, com_tool);
        Self { robot, params }
    }

    /// `q'' = D^-1 (tau - C q' - G - F)` with the true parameters (the
    /// robot's own forward dynamics: generated code for compiled-in robots).
    pub fn forward_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> Option<SVector<f64, N>> {
        self.robot.forward_dynamics(q, qd, tau, &self.params)
    }

    /// One RK4 step of length `h` with `tau` held constant.
    pub fn rk4(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
        h: f64,
    ) -> Option<(SVector<f64, N>, SVector<f64, N>)> {
        let k1v = self.forward_dynamics(q, qd, tau)?;
        let k1q = *qd;
        let k2v = self.forward_dynamics(&(q + k1q * (h / 2.0)), &(qd + k1v * (h / 2.0)), tau)?;
        let k2q = qd + k1v * (h / 2.0);
        let k3v = self.forward_dynamics(&(q + k2q * (h / 2.0)), &(qd + k2v * (h / 2.0)), tau)?;
        let k3q = qd + k2v * (h / 2.0);
        let k4v = self.forward_dynamics(&(q + k3q * h), &(qd + k3v * h), tau)?;
        let k4q = qd + k3v * h;
        Some((
            q + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0),
            qd + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0),
        ))
    }

    /// Kinetic energy `1/2 q'^T D q'`.
    pub fn kinetic_energy(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64 {
        0.5 * qd.dot(&(self.robot.mass_matrix(q, &self.params) * qd))
    }

    /// Potential energy `-sum_i g . (m_i o_i + R_i h_i)`, from the link frames.
    pub fn potential_energy(&self, q: &SVector<f64, N>) -> f64 {
        let g: Vector3<f64> = self.robot.gravity();
        let frames = self.robot.link_frames(q);
        let mut v = 0.0;
        for (i, t) in frames.iter().enumerate() {
            let p = &self.params[i];
            let h = Vector3::new(p[6], p[7], p[8]);
            let o = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
            let r = t.fixed_view::<3, 3>(0, 0);
            v -= g.dot(&(o * p[9] + r * h));
        }
        v
    }
}

/// Measurement noise (Gaussian, by Box-Muller on SplitMix64).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Noise {
    /// Standard deviation of the measured q.
    pub q: f64,
    /// Standard deviation of the measured q'.
    pub qd: f64,
    /// Seed of the generator (runs are deterministic).
    pub seed: u64,
}

/// How a closed-loop run is carried out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimConfig<const N: usize> {
    /// Control period, s (1 kHz by default).
    pub dt: f64,
    /// RK4 sub-steps of the plant per control period.
    pub substeps: usize,
    /// Length of the run, s.
    pub duration: f64,
    /// Record every this many control periods.
    pub record_every: usize,
    /// Measurement noise, if any.
    pub noise: Option<Noise>,
    /// A torque disturbance added to the applied torque.
    pub disturbance: [f64; N],
}

impl<const N: usize> Default for SimConfig<N> {
    fn default() -> Self {
        Self {
            dt: 1e-3,
            substeps: 1,
            duration: 10.0,
            record_every: 10,
            noise: None,
            disturbance: [0.0; N],
        }
    }
}

/// One recorded instant of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<const N: usize> {
    /// Time, s.
    pub t: f64,
    /// True joint positions.
    pub q: SVector<f64, N>,
    /// True joint velocities.
    pub qd: SVector<f64, N>,
    /// The reference.
    pub reference: Reference<N>,
    /// Applied torque (after saturation).
    pub tau: SVector<f64, N>,
    /// Whether any joint saturated.
    pub saturated: bool,
    /// The controller's payload estimate, if it makes one.
    pub payload_estimate: Option<f64>,
}

/// A standard normal sample (Box-Muller on two uniform draws of `rng`).
pub fn gaussian(rng: &mut SplitMix64) -> f64 {
    let u1 = rng.unit().max(f64::MIN_POSITIVE);
    let u2 = rng.unit();
    libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(2.0 * core::f64::consts::PI * u2)
}

/// Runs `controller` on `plant` along `trajectory`, starting on the
/// trajectory at t = 0; `record` sees every `record_every`-th sample.
/// The controller is told the plant's acceleration at the previous control
/// instant (under the torque applied then).
pub fn run<const N: usize, R, C, T>(
    plant: &Plant<N, R>,
    controller: &mut C,
    trajectory: &T,
    config: &SimConfig<N>,
    mut record: impl FnMut(&Sample<N>),
) -> Result<(), SimError>
where
    R: Dynamics<N>,
    C: Controller<N, R>,
    T: Trajectory<N>,
{
    let start = trajectory.at(0.0);
    let (mut q, mut qd) = (start.q, start.qd);
    let mut qdd_previous = None;
    let mut rng = config.noise.map(|n| SplitMix64::new(n.seed));
    let limits = plant.robot.effort_limits();
    let steps = libm::round(config.duration / config.dt) as usize;
    let substeps = config.substeps.max(1);
    let h = config.dt / substeps as f64;
    let disturbance = SVector::from(config.disturbance);
    for k in 0..=steps {
        let t = k as f64 * config.dt;
        let reference = trajectory.at(t);
        let mut m = Measurement {
            q,
            qd,
            qdd_previous,
        };
        if let (Some(n), Some(rng)) = (config.noise, rng.as_mut()) {
            for i in 0..N {
                m.q[i] += n.q * gaussian(rng);
                m.qd[i] += n.qd * gaussian(rng);
            }
        }
        let raw = controller.step(&plant.robot, t, config.dt, &m, &reference);
        let (tau, saturated) = saturate(&raw, &limits);
        if k % config.record_every.max(1) == 0 {
            record(&Sample {
                t,
                q,
                qd,
                reference,
                tau,
                saturated,
                payload_estimate: controller.payload_estimate(),
            });
        }
        if k == steps {
            break;
        }
        let applied = tau + disturbance;
        qdd_previous = Some(
            plant
                .forward_dynamics(&q, &qd, &applied)
                .ok_or(SimError::SingularMassMatrix { t })?,
        );
        for _ in 0..substeps {
            let (nq, nqd) = plant
                .rk4(&q, &qd, &applied, h)
                .ok_or(SimError::SingularMassMatrix { t })?;
            q = nq;
            qd = nqd;
        }
        if !(q.iter().chain(qd.iter()).all(|x| x.is_finite())) {
            return Err(SimError::NonFinite { t });
        }
    }
    Ok(())
}
