//! `dhgen record`: the simulator's recording mode. The plant (the
//! description's robot, friction included, carrying a payload at the
//! description's payload centre) tracks a
//! Fourier excitation (random, or from `dhgen excite`) under computed torque; the encoder-quantised
//! positions and the noisy torques are written as the CSV `dhgen identify`
//! reads.

use std::path::PathBuf;

use dhgen_identification::fourier::Fourier;
use dhgen_identification::record::{Experiment, record};
use dhgen_runtime::Dynamics;

use crate::error::CliError;

/// What `dhgen record` was asked for.
pub struct Options {
    /// The robot description.
    pub robot: PathBuf,
    /// Where the CSV goes.
    pub output: PathBuf,
    /// The experiment.
    pub experiment: Experiment,
    /// The excitation's harmonics and base period (s).
    pub harmonics: usize,
    /// The excitation's base period, s.
    pub period: f64,
    /// Each joint's largest excursion from home (rad, or m for prismatic joints).
    pub amplitude: f64,
    /// The excitation's seed.
    pub seed: u64,
    /// An excitation to track (JSON from `dhgen excite`) instead of a random one.
    pub excitation: Option<PathBuf>,
}

/// Runs the experiment and writes the recording.
pub fn run(o: &Options) -> Result<(), CliError> {
    let loaded = crate::load(&o.robot)?;
    let robot = &loaded.robot;
    if let Some(why) = dhgen_codegen::model::dynamics_missing(robot) {
        return Err(CliError::Argument(format!(
            "{}: {why}; recording needs inertial data for every link",
            o.robot.display()
        )));
    }
    let e = &dhgen_identification::record::Experiment {
        payload_com: robot.payload.map_or([0.0; 3], |p| p.com),
        ..o.experiment
    };
    let positive = |name: &str, v: f64| {
        if v > 0.0 && v.is_finite() {
            Ok(())
        } else {
            Err(CliError::Argument(format!(
                "--{name} {v}: must be positive and finite"
            )))
        }
    };
    positive("duration", e.duration)?;
    positive("dt", e.dt)?;
    positive("period", o.period)?;
    positive("amplitude", o.amplitude)?;
    let not_negative = |v: f64| v >= 0.0 && v.is_finite();
    if !(not_negative(e.payload) && not_negative(e.torque_noise)) {
        return Err(CliError::Argument(
            "--payload and --torque-noise must be finite and not negative".into(),
        ));
    }
    if e.duration / e.dt > 1e7 {
        return Err(CliError::Argument(format!(
            "{} s at {} s per sample is more than 10^7 samples",
            e.duration, e.dt
        )));
    }
    let prismatic: Vec<bool> = robot
        .joints
        .iter()
        .map(|j| j.kind == dhgen_codegen::description::JointKind::Prismatic)
        .collect();
    let amplitude: Vec<f64> = robot
        .joints
        .iter()
        .zip(&prismatic)
        .map(|(j, &p)| {
            let a = if p { 0.1 * o.amplitude } else { o.amplitude };
            // Within the limits where they are tighter.
            j.limits
                .map_or(a, |l| a.min(0.9 * (j.home - l.min).min(l.max - j.home)))
        })
        .collect();
    let home: Vec<f64> = robot.joints.iter().map(|j| j.home).collect();
    let trajectory = match &o.excitation {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError::Argument(format!("{}: {e}", path.display())))?;
            Fourier::from_json(&text, robot.dof())
                .map_err(|e| CliError::Argument(format!("{}: {e}", path.display())))?
        }
        None => Fourier::random(home, &amplitude, o.harmonics.max(1), o.period, o.seed),
    };
    let (source, recording) = crate::robots::with_dynamics(
        &loaded,
        Task {
            trajectory: &trajectory,
            experiment: e,
            prismatic: &prismatic,
        },
    );
    crate::stdout::line(&source.describe(&robot.name));
    let recording = recording?;
    std::fs::write(&o.output, recording.to_csv()).map_err(CliError::write(&o.output))?;
    crate::stdout::line(&format!(
        "{} samples over {} s written to {}",
        recording.len(),
        e.duration,
        o.output.display()
    ));
    Ok(())
}

/// The experiment as a task over whichever code runs the robot.
struct Task<'a> {
    trajectory: &'a Fourier,
    experiment: &'a Experiment,
    prismatic: &'a [bool],
}

impl crate::robots::DynamicsTask for Task<'_> {
    type Output = Result<dhgen_identification::Recording, CliError>;
    fn run<const N: usize, R: Dynamics<N> + Copy>(self, robot: R) -> Self::Output {
        let prismatic = std::array::from_fn(|i| self.prismatic[i]);
        record(robot, &prismatic, self.trajectory, self.experiment)
            .map(|r| r.recording)
            .map_err(|e| CliError::Failed(format!("the experiment stopped: {e}")))
    }
}
