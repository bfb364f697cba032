//! The simulator's recording mode: an identification experiment on the
//! simulated plant. The plant (the description's robot with its friction,
//! carrying a payload) tracks an excitation trajectory under computed torque
//! with the description's model evaluated on the reference
//! (`ModelState::Reference`); every control period the joint positions
//! are read through an encoder (quantised) and the applied torques with
//! Gaussian noise. The result is a [`Recording`], written as the CSV that
//! `dhgen identify` reads.

use dhgen_runtime::control::{ComputedTorque, Gains, ModelState};
use dhgen_runtime::sim::{self, Plant, SimConfig, SimError};
use dhgen_runtime::{Dynamics, JointParams, SplitMix64};

use crate::data::Recording;
use crate::fourier::{Fourier, FourierTrajectory};

/// How the experiment is run and measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    /// Length, s.
    pub duration: f64,
    /// Control and sampling period, s.
    pub dt: f64,
    /// Payload mass, kg.
    pub payload: f64,
    /// Where the payload sits, tool frame, m.
    pub payload_com: [f64; 3],
    /// Encoder resolution in bits per revolution (prismatic joints: a
    /// resolution of `2^-bits` m); `None`: exact positions.
    pub encoder_bits: Option<u32>,
    /// Torque noise: the standard deviation as a fraction of each joint's
    /// peak torque over the run (0: none).
    pub torque_noise: f64,
    /// Write the true q' and q'' as well (the identification then uses them
    /// instead of differentiating q).
    pub with_derivatives: bool,
    /// The noise generator's seed.
    pub seed: u64,
    /// Bandwidth of the computed-torque loop, rad/s.
    pub bandwidth: f64,
}

impl Default for Experiment {
    fn default() -> Self {
        Self {
            duration: 60.0,
            dt: 1e-3,
            payload: 0.0,
            payload_com: [0.0; 3],
            encoder_bits: Some(20),
            torque_noise: 0.01,
            with_derivatives: false,
            seed: 0x1d,
            bandwidth: 20.0,
        }
    }
}

/// A recorded experiment: the measurements and the plant's true parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded<const N: usize> {
    /// What the sensors gave.
    pub recording: Recording,
    /// The plant's standard parameters (the description's, payload added).
    pub params: [JointParams; N],
}

/// Runs `experiment` on `robot` (whose joints `prismatic` are) along
/// `trajectory`.
pub fn record<const N: usize, R: Dynamics<N> + Copy>(
    robot: R,
    prismatic: &[bool; N],
    trajectory: &Fourier,
    experiment: &Experiment,
) -> Result<Recorded<N>, SimError> {
    let plant = Plant::with_payload(robot, experiment.payload, experiment.payload_com);
    let mut controller = ComputedTorque {
        gains: Gains::critically_damped(experiment.bandwidth),
        params: robot.params(),
        state: ModelState::Reference,
    };
    let config = SimConfig::<N> {
        dt: experiment.dt,
        substeps: 1,
        duration: experiment.duration,
        record_every: 1,
        noise: None,
        disturbance: [0.0; N],
    };
    let signal = || vec![Vec::new(); N];
    let mut rec = Recording {
        t: Vec::new(),
        q: signal(),
        qd: Some(signal()),
        qdd: Some(signal()),
        tau: signal(),
    };
    let mut failed = None;
    sim::run(
        &plant,
        &mut controller,
        &FourierTrajectory::<N>(trajectory.clone()),
        &config,
        |s| {
            // The acceleration the applied torque gives at this instant.
            let Some(qdd) = plant.forward_dynamics(&s.q, &s.qd, &s.tau) else {
                failed.get_or_insert(SimError::SingularMassMatrix { t: s.t });
                return;
            };
            rec.t.push(s.t);
            for i in 0..N {
                rec.q[i].push(s.q[i]);
                rec.tau[i].push(s.tau[i]);
                if let (Some(a), Some(b)) = (rec.qd.as_mut(), rec.qdd.as_mut()) {
                    a[i].push(s.qd[i]);
                    b[i].push(qdd[i]);
                }
            }
        },
    )?;
    if let Some(e) = failed {
        return Err(e);
    }
    measure(&mut rec, prismatic, experiment);
    if !experiment.with_derivatives {
        rec.qd = None;
        rec.qdd = None;
    }
    Ok(Recorded {
        recording: rec,
        params: plant.params,
    })
}

/// The sensors: positions rounded to the encoder's resolution, torques with
/// Gaussian noise of `torque_noise` times each joint's peak.
fn measure<const N: usize>(rec: &mut Recording, prismatic: &[bool; N], e: &Experiment) {
    if let Some(bits) = e.encoder_bits {
        let steps = f64::from(2u32.pow(bits.min(31)));
        for (i, q) in rec.q.iter_mut().enumerate() {
            let resolution = if prismatic[i] {
                1.0 / steps
            } else {
                2.0 * std::f64::consts::PI / steps
            };
            for x in q.iter_mut() {
                *x = (*x / resolution).round() * resolution;
            }
        }
    }
    if e.torque_noise > 0.0 {
        let mut rng = SplitMix64::new(e.seed);
        for tau in rec.tau.iter_mut() {
            let peak = tau.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for x in tau.iter_mut() {
                *x += e.torque_noise * peak * sim::gaussian(&mut rng);
            }
        }
    }
}
