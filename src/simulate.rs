//! `dhgen simulate`: the paper's payload experiment. Every controller tracks
//! the same exciting trajectory while the plant carries an unknown payload
//! (a fraction of the rated mass at the payload's centre in the tool frame).
//!
//! Compiled-in robots (the file is the one `dhgen-generated` was built from)
//! run on generated code; any other description runs on the reference model
//! (see [`crate::robots`]).

use std::path::{Path, PathBuf};

use dhgen_runtime::control::{
    AccelerationSource, Adaptation, AdaptiveComputedTorque, ComputedTorque, Controller, Gains,
    ModelState, PdGravity, SlotineLi,
};
use dhgen_runtime::nalgebra::SVector;
use dhgen_runtime::sim::{Plant, SimConfig, payload_direction, run};
use dhgen_runtime::trajectory::Sinusoid;
use dhgen_runtime::{Dynamics, JointParams};

use crate::error::CliError;
use crate::report::{self, Run};

/// The controllers a sweep can compare.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Kind {
    /// PD with gravity compensation.
    Pd,
    /// Computed torque with the nominal model.
    Ct,
    /// The paper's adaptive computed torque (Craig, Hsu & Sastry).
    Adaptive,
    /// Slotine-Li adaptive control.
    SlotineLi,
}

impl Kind {
    /// Every controller, in report order.
    pub const ALL: [Kind; 4] = [Kind::Pd, Kind::Ct, Kind::Adaptive, Kind::SlotineLi];
}

/// What `dhgen simulate` was asked for.
pub struct Options {
    /// The robot description.
    pub robot: PathBuf,
    /// Payloads, percent of the rated mass.
    pub payloads: Vec<f64>,
    /// Controllers to compare.
    pub controllers: Vec<Kind>,
    /// Length of each run, s.
    pub duration: f64,
    /// Output directory.
    pub out: PathBuf,
    /// What the adaptive laws estimate.
    pub adapt: AdaptForm,
    /// A description of the same arm whose inertial and friction values the
    /// controllers use instead of the robot's own (an identified model); the
    /// plant keeps the robot's.
    pub model: Option<PathBuf>,
}

/// What the adaptive laws estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum AdaptForm {
    /// One unknown, the payload mass, along its parallel-axis direction.
    Payload,
    /// The base parameters (generated robots only; see BASE_PARAM_INDICES).
    Base,
}

/// Bandwidth of the outer loops, rad/s: `Kp = w^2`, `Kv = 2 w`, `Lambda = w`.
const OMEGA: f64 = 10.0;
/// Adaptation gains of the payload form, per kg^2 of rated mass (the law's
/// gradients have different units: each value sits well inside the range
/// where its Lyapunov function is non-increasing, see generated/tests/control.rs).
const GAMMA_ADAPTIVE: f64 = 1e-3;
const GAMMA_SLOTINE_LI: f64 = 1e-4;
/// Slotine-Li's gain per form (payload, base): the base form spreads the
/// adaptation over many parameters and takes a larger gain (measured stable
/// and 0.38 deg RMS at 10 % payload, generated/tests/control.rs).
const GAMMA_SLOTINE_LI_BY_FORM: [f64; 2] = [GAMMA_SLOTINE_LI, 1e-3];

/// Everything a sweep needs besides the robot's functions.
struct Setup {
    label: String,
    joint_names: Vec<String>,
    revolute: Vec<bool>,
    rated_mass: f64,
    payload_com: [f64; 3],
    /// The controllers' standard parameters (13 per joint), when a `--model`
    /// replaces the robot's own.
    model: Option<Vec<f64>>,
}

/// The longest run, s.
const MAX_DURATION: f64 = 3600.0;
/// The largest payload, percent of the rated mass.
const MAX_PAYLOAD_PERCENT: f64 = 1000.0;
/// The most samples a run keeps (for its CSV, figures and statistics): one
/// every 10 ms, sparser for runs longer than 100 s, so that memory stays
/// bounded whatever the duration.
const MAX_SAMPLES: usize = 10_000;
/// The list of files the last sweep wrote into the output directory.
const MANIFEST: &str = ".dhgen-simulate";

/// Every argument checked before anything runs.
fn validate(o: &Options) -> Result<(), CliError> {
    if !o.duration.is_finite() || o.duration <= 0.0 || o.duration > MAX_DURATION {
        return Err(CliError::Argument(format!(
            "--duration must be a positive number of seconds, at most {MAX_DURATION}, got {}",
            o.duration
        )));
    }
    if let Some(p) = o
        .payloads
        .iter()
        .find(|p| !p.is_finite() || **p < 0.0 || **p > MAX_PAYLOAD_PERCENT)
    {
        return Err(CliError::Argument(format!(
            "payloads are percentages of the rated mass from 0 to {MAX_PAYLOAD_PERCENT}, got {p}"
        )));
    }
    for (i, p) in o.payloads.iter().enumerate() {
        if o.payloads[..i].contains(p) {
            return Err(CliError::Argument(format!(
                "payload {p} % is listed twice (each run writes one file per payload)"
            )));
        }
    }
    let mut seen = Vec::new();
    for c in &o.controllers {
        if seen.contains(c) {
            return Err(CliError::Argument(format!(
                "controller {c:?} is listed twice"
            )));
        }
        seen.push(*c);
    }
    // The output directory, before hours of simulation: it exists (or is
    // made) and takes a file.
    std::fs::create_dir_all(&o.out).map_err(CliError::write(&o.out))?;
    let probe = o.out.join(".dhgen-write-test");
    std::fs::write(&probe, b"").map_err(CliError::write(&probe))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// Removes the files an earlier sweep wrote into `out` (its manifest says
/// which; nothing else is touched), and says so.
fn clear_earlier(out: &Path) {
    let Ok(list) = std::fs::read_to_string(out.join(MANIFEST)) else {
        return;
    };
    let removed = list
        .lines()
        .filter(|name| !name.is_empty() && !name.contains('/') && !name.contains('\\'))
        .filter(|name| std::fs::remove_file(out.join(name)).is_ok())
        .count();
    if removed > 0 {
        eprintln!(
            "note: replacing the {removed} files an earlier sweep wrote in {}",
            out.display()
        );
    }
}

/// Runs the sweep; prints the table and where the files went.
pub fn run_command(o: &Options) -> Result<(), CliError> {
    validate(o)?;
    let loaded = crate::load(&o.robot)?;
    let robot = &loaded.robot;
    if o.adapt == AdaptForm::Base && crate::robots::with_dynamics(&loaded, BaseKnown).1.is_none() {
        return Err(CliError::Argument(
            "--adapt base needs the generated code's base parameters: this robot is not compiled in"
                .into(),
        ));
    }
    if !robot.has_dynamics() {
        return Err(CliError::Argument(format!(
            "{}: {}; simulation needs inertial data for every link",
            o.robot.display(),
            dhgen_codegen::model::dynamics_missing(robot).unwrap_or_default()
        )));
    }
    let payload = robot
        .payload
        .unwrap_or(dhgen_codegen::description::Payload {
            rated_mass: 0.0,
            com: [0.0; 3],
        });
    if robot.payload.is_none() {
        eprintln!(
            "note: {} has no `payload`: every run carries 0 kg",
            o.robot.display()
        );
    }
    let model = o
        .model
        .as_ref()
        .map(|path| model_params(robot, path))
        .transpose()?;
    let setup = Setup {
        model,
        label: robot.name.clone(),
        joint_names: robot.joints.iter().map(|j| j.name.clone()).collect(),
        revolute: robot
            .joints
            .iter()
            .map(|j| j.kind == dhgen_codegen::description::JointKind::Revolute)
            .collect(),
        rated_mass: payload.rated_mass,
        payload_com: payload.com,
    };
    let (source, runs) = crate::robots::with_dynamics(
        &loaded,
        Sweep {
            options: o,
            setup: &setup,
        },
    );
    crate::stdout::line(&source.describe(&robot.name));
    let runs = runs?;
    write_outputs(&runs, &o.out)?;
    let stopped: Vec<String> = runs
        .iter()
        .filter_map(|r| {
            r.stopped
                .as_ref()
                .map(|why| format!("{} at {} %: {why}", r.controller, r.payload_percent))
        })
        .collect();
    if stopped.is_empty() {
        Ok(())
    } else {
        Err(CliError::Failed(format!(
            "{} of {} runs stopped early (marked in summary.md): {}",
            stopped.len(),
            runs.len(),
            stopped.join("; ")
        )))
    }
}

/// The standard parameters of the description at `path`, which must be the
/// same arm as `robot` (joints, DH rows, convention, tool) with inertial data
/// for every link.
fn model_params(robot: &dhgen_codegen::Robot, path: &Path) -> Result<Vec<f64>, CliError> {
    let model = crate::load(path)?.robot;
    let geometry = |r: &dhgen_codegen::Robot| {
        (
            r.convention,
            r.tool,
            r.joints.iter().map(|j| (j.kind, j.dh)).collect::<Vec<_>>(),
        )
    };
    if geometry(&model) != geometry(robot) {
        return Err(CliError::Argument(format!(
            "--model {}: not the same arm (its joints, DH rows or tool differ from the robot's)",
            path.display()
        )));
    }
    dhgen_codegen::params::standard_params(&model).ok_or_else(|| {
        CliError::Argument(format!(
            "--model {}: every link needs inertial data",
            path.display()
        ))
    })
}

/// Whether the running code knows the base parameters.
struct BaseKnown;

impl crate::robots::DynamicsTask for BaseKnown {
    type Output = Option<()>;
    fn run<const N: usize, R: Dynamics<N> + Copy>(self, robot: R) -> Self::Output {
        (!robot.base_param_indices().is_empty()).then_some(())
    }
}

/// The sweep as a task over whichever code runs the robot.
struct Sweep<'a> {
    options: &'a Options,
    setup: &'a Setup,
}

impl crate::robots::DynamicsTask for Sweep<'_> {
    type Output = Result<Vec<Run>, CliError>;
    fn run<const N: usize, R: Dynamics<N> + Copy>(self, robot: R) -> Self::Output {
        sweep(robot, self.options, self.setup)
    }
}

/// The exciting default trajectory: a sinusoid per joint about the home
/// configuration, joints 1 and 2 with the largest amplitudes (as the paper's
/// figures show), distinct frequencies so that the payload is excited in
/// every direction; amplitudes shrink to stay within the joint limits.
fn trajectory<const N: usize>(home: [f64; N], limits: [[f64; 2]; N]) -> Sinusoid<N> {
    const AMPLITUDE: [f64; 5] = [0.6, 0.4, 0.3, 0.3, 0.5];
    let amplitude = std::array::from_fn(|i| {
        let room = (home[i] - limits[i][0]).min(limits[i][1] - home[i]) * 0.9;
        AMPLITUDE.get(i).copied().unwrap_or(0.3).min(room.max(0.0))
    });
    Sinusoid {
        center: home,
        amplitude,
        omega: std::array::from_fn(|i| 0.9 + 0.4 * i as f64),
        phase: [0.0; N],
    }
}

fn controller<const N: usize, R: Dynamics<N>>(
    kind: Kind,
    robot: &R,
    setup: &Setup,
    nominal: [JointParams; N],
    form: AdaptForm,
) -> Box<dyn Controller<N, R>> {
    let d = robot.mass_matrix(&robot.home(), &nominal);
    let inertia = SVector::<f64, N>::from_fn(|i, _| d[(i, i)]);
    let gains = Gains::critically_damped(OMEGA);
    let m2 = setup.rated_mass.max(1.0).powi(2);
    let direction = payload_direction(robot, setup.payload_com);
    // Base form: the same gains per kg^2, scaled per parameter kind (m, m L, m L^2
    // with L the tool's reach from the last frame, at least 0.1 m).
    let reach = {
        let t = robot.link_frames(&robot.home())[N - 1]
            .try_inverse()
            .unwrap_or_default()
            * robot.fk(&robot.home());
        (t[(0, 3)].powi(2) + t[(1, 3)].powi(2) + t[(2, 3)].powi(2))
            .sqrt()
            .max(0.1)
    };
    let adaptation = |gamma: f64| match form {
        AdaptForm::Payload => Adaptation::payload(nominal, direction, gamma * m2),
        AdaptForm::Base => Adaptation::base(
            nominal,
            robot.base_param_indices(),
            gamma,
            setup.rated_mass.max(1.0),
            reach,
        ),
    };
    match kind {
        Kind::Pd => Box::new(PdGravity {
            gains: Gains {
                kp: inertia * (OMEGA * OMEGA),
                kv: inertia * (2.0 * OMEGA),
            },
            params: nominal,
        }),
        Kind::Ct => Box::new(ComputedTorque {
            gains,
            params: nominal,
            state: ModelState::Measured,
        }),
        Kind::Adaptive => Box::new(AdaptiveComputedTorque::new(
            gains,
            adaptation(GAMMA_ADAPTIVE),
            1.0,
            1.0,
            AccelerationSource::Plant,
        )),
        Kind::SlotineLi => Box::new(SlotineLi {
            lambda: SVector::repeat(OMEGA),
            kd: inertia * (2.0 * OMEGA),
            adaptation: adaptation(GAMMA_SLOTINE_LI_BY_FORM[form as usize]),
        }),
    }
}

/// Adapts a boxed controller to the generic closed loop.
struct Boxed<'a, const N: usize, R>(&'a mut dyn Controller<N, R>);

impl<const N: usize, R: Dynamics<N>> Controller<N, R> for Boxed<'_, N, R> {
    fn name(&self) -> &'static str {
        self.0.name()
    }
    fn step(
        &mut self,
        robot: &R,
        t: f64,
        dt: f64,
        m: &dhgen_runtime::control::Measurement<N>,
        r: &dhgen_runtime::trajectory::Reference<N>,
    ) -> SVector<f64, N> {
        self.0.step(robot, t, dt, m, r)
    }
    fn payload_estimate(&self) -> Option<f64> {
        self.0.payload_estimate()
    }
}

fn sweep<const N: usize, R: Dynamics<N> + Copy>(
    robot: R,
    o: &Options,
    setup: &Setup,
) -> Result<Vec<Run>, CliError> {
    let nominal: [JointParams; N] = match &setup.model {
        Some(p) => std::array::from_fn(|i| std::array::from_fn(|k| p[13 * i + k])),
        None => robot.params(),
    };
    let home: [f64; N] = robot.home().into();
    let traj = trajectory(home, robot.limits());
    let defaults = SimConfig::<N>::default();
    let steps = (o.duration / defaults.dt).round() as usize;
    let config = SimConfig::<N> {
        duration: o.duration,
        record_every: defaults.record_every.max(steps.div_ceil(MAX_SAMPLES)),
        ..defaults
    };
    let total = (o.payloads.len() * o.controllers.len()) as u64;
    let bar = indicatif::ProgressBar::new(total).with_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let mut runs = Vec::new();
    for &percent in &o.payloads {
        let mass = setup.rated_mass * percent / 100.0;
        let plant = Plant::with_payload(robot, mass, setup.payload_com);
        for &kind in &o.controllers {
            bar.set_message(format!("{kind:?} at {percent} %"));
            let mut c = controller(kind, &robot, setup, nominal, o.adapt);
            let name = c.name().to_string();
            let mut r = Run {
                robot: setup.label.clone(),
                controller: name,
                payload_percent: percent,
                payload_mass: mass,
                joint_names: setup.joint_names.clone(),
                revolute: setup.revolute.clone(),
                t: Vec::new(),
                q: Vec::new(),
                q_des: Vec::new(),
                qd: Vec::new(),
                qd_des: Vec::new(),
                tau: Vec::new(),
                saturated: Vec::new(),
                payload_estimate: c.payload_estimate().map(|_| Vec::new()),
                stopped: None,
            };
            let result = run(&plant, &mut Boxed(c.as_mut()), &traj, &config, |s| {
                r.t.push(s.t);
                r.q.push(s.q.as_slice().to_vec());
                r.q_des.push(s.reference.q.as_slice().to_vec());
                r.qd.push(s.qd.as_slice().to_vec());
                r.qd_des.push(s.reference.qd.as_slice().to_vec());
                r.tau.push(s.tau.as_slice().to_vec());
                r.saturated.push(s.saturated);
                if let (Some(v), Some(e)) = (r.payload_estimate.as_mut(), s.payload_estimate) {
                    v.push(e);
                }
            });
            if let Err(e) = result {
                bar.println(format!(
                    "{} at {percent} %: stopped early: {e}",
                    r.controller
                ));
                r.stopped = Some(e.to_string());
            }
            runs.push(r);
            bar.inc(1);
        }
    }
    bar.finish_and_clear();
    Ok(runs)
}

fn write_outputs(runs: &[Run], out: &Path) -> Result<(), CliError> {
    std::fs::create_dir_all(out).map_err(CliError::write(out))?;
    clear_earlier(out);
    let mut written: Vec<std::path::PathBuf> = Vec::new();
    let result = write_files(runs, out, &mut written);
    // The manifest lists what was written, even when a figure failed.
    let names: Vec<String> = written
        .iter()
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    let manifest = out.join(MANIFEST);
    std::fs::write(&manifest, names.join("\n") + "\n").map_err(CliError::write(&manifest))?;
    result?;
    let table = report::table::summary_table(runs);
    crate::stdout::line(&table);
    crate::stdout::line(&format!("{} files in {}", written.len(), out.display()));
    Ok(())
}

/// Every output file of the sweep; each path is added to `written` as soon
/// as it exists.
fn write_files(
    runs: &[Run],
    out: &Path,
    written: &mut Vec<std::path::PathBuf>,
) -> Result<(), CliError> {
    for r in runs {
        let name = format!(
            "{}_{}_payload{}.csv",
            r.robot, r.controller, r.payload_percent
        );
        let path = out.join(name);
        report::csv::write_run(r, &path).map_err(CliError::write(&path))?;
        written.push(path);
        written.extend(report::plot::run_figure(r, out).map_err(CliError::Failed)?);
    }
    let mut payloads: Vec<f64> = Vec::new();
    for r in runs {
        if !payloads.contains(&r.payload_percent) {
            payloads.push(r.payload_percent);
        }
    }
    for p in payloads {
        written.extend(report::plot::payload_figure(runs, out, p).map_err(CliError::Failed)?);
    }
    written.extend(report::plot::estimate_figure(runs, out).map_err(CliError::Failed)?);
    written.extend(report::plot::summary_figure(runs, out).map_err(CliError::Failed)?);
    let summary = out.join("summary.md");
    std::fs::write(&summary, report::table::summary_table(runs))
        .map_err(CliError::write(&summary))?;
    written.push(summary);
    Ok(())
}
