//! `dhgen`: check a robot description, emit its generated Rust.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::error::CliError;

mod check;
mod error;
mod excite;
mod identify;
mod ik;
mod record;
mod report;
mod robots;
mod simulate;
mod stats;
mod stdout;

/// dhgen turns a robot's DH table (YAML) into specialised Rust.
#[derive(Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a robot file and summarise it: joints, axes, generated operation counts.
    Check {
        /// The robot description (YAML).
        robot: PathBuf,
    },
    /// The paper's payload experiment: every controller tracks the same
    /// trajectory while the plant carries an unknown payload.
    Simulate {
        /// The robot description (YAML); the paper's excavator by default.
        #[arg(default_value = "robots/excavator5.yaml")]
        robot: PathBuf,
        /// Payloads, percent of the rated mass.
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "0,2,4,6,8,10",
            allow_hyphen_values = true
        )]
        payload: Vec<f64>,
        /// Controllers to compare (`all`, or a comma-separated list).
        #[arg(long, value_delimiter = ',', default_value = "all")]
        controller: Vec<String>,
        /// Length of each run, s.
        #[arg(long, default_value_t = 20.0, allow_hyphen_values = true)]
        duration: f64,
        /// Output directory (CSV, PNG, SVG, summary.md).
        #[arg(long, default_value = "target/simulate")]
        out: PathBuf,
        /// What the adaptive laws estimate: the payload mass, or the base parameters.
        #[arg(long, value_enum, default_value = "payload")]
        adapt: simulate::AdaptForm,
        /// The controllers' model: a description of the same arm (e.g. from
        /// `dhgen identify -o`) whose inertial and friction values replace the
        /// robot's own in the controllers; the plant keeps the robot's.
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Inverse kinematics: every solution found for a target pose.
    Ik {
        /// The robot description (YAML).
        robot: PathBuf,
        /// Target as x y z (m) roll pitch yaw (deg), R = Rz(yaw) Ry(pitch) Rx(roll).
        #[arg(long, num_args = 6, allow_hyphen_values = true)]
        pose: Option<Vec<f64>>,
        /// Target as a row-major 4x4 homogeneous matrix (16 numbers).
        #[arg(long, num_args = 16, allow_hyphen_values = true)]
        matrix: Option<Vec<f64>>,
        /// Seven joints: the angle (deg) the closed form holds its free joint
        /// at (default: the joint's home).
        #[arg(long, allow_hyphen_values = true)]
        free: Option<f64>,
    },
    /// An excitation trajectory for identification: a Fourier series per joint
    /// optimised for the base regressor's condition number within the limits.
    Excite {
        /// The robot description (YAML).
        robot: PathBuf,
        /// Output directory (excitation.json, excitation.csv).
        #[arg(long, default_value = "target/excite")]
        out: PathBuf,
        /// Harmonics per joint.
        #[arg(long, default_value_t = 5)]
        harmonics: usize,
        /// Base period, s.
        #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
        period: f64,
        /// Largest |qdd| per joint, rad/s^2 (m/s^2 for prismatic joints).
        #[arg(long, default_value_t = f64::INFINITY, allow_hyphen_values = true)]
        max_acceleration: f64,
        /// Criterion evaluations.
        #[arg(long, default_value_t = 1000)]
        evaluations: usize,
        /// What the search minimises.
        #[arg(long, value_enum, default_value_t = excite::CriterionArg::Scaled)]
        criterion: excite::CriterionArg,
        /// Sampling period of the written CSV, s.
        #[arg(long, default_value_t = 1e-3, allow_hyphen_values = true)]
        dt: f64,
        /// Seed of the random start and of the search.
        #[arg(long, default_value_t = 7)]
        seed: u64,
    },
    /// The simulator's recording mode: the plant (friction, payload) tracks a
    /// random Fourier excitation; encoder-quantised q and noisy tau go to a CSV.
    Record {
        /// The robot description (YAML).
        robot: PathBuf,
        /// The CSV to write.
        #[arg(short, long)]
        output: PathBuf,
        /// Length, s.
        #[arg(long, default_value_t = 60.0, allow_hyphen_values = true)]
        duration: f64,
        /// Sampling (and control) period, s.
        #[arg(long, default_value_t = 1e-3, allow_hyphen_values = true)]
        dt: f64,
        /// Payload, kg, at the description's payload centre (the tool origin without one).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        payload: f64,
        /// Encoder resolution, bits per revolution (0: exact positions).
        #[arg(long, default_value_t = 20)]
        encoder_bits: u32,
        /// Torque noise, standard deviation as a fraction of each joint's peak.
        #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
        torque_noise: f64,
        /// Also write the true qd and qdd.
        #[arg(long)]
        with_derivatives: bool,
        /// Harmonics of the excitation.
        #[arg(long, default_value_t = 5)]
        harmonics: usize,
        /// Base period of the excitation, s.
        #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
        period: f64,
        /// Largest excursion of each joint from home, rad (a tenth of it in m for prismatic joints).
        #[arg(long, default_value_t = 0.4, allow_hyphen_values = true)]
        amplitude: f64,
        /// Seed of the excitation and of the noise.
        #[arg(long, default_value_t = 7)]
        seed: u64,
        /// Track this excitation (JSON from `dhgen excite`) instead of a random one.
        #[arg(long)]
        excitation: Option<PathBuf>,
    },
    /// Base parameters and friction from a recording (t, q1..qN, tau1..tauN):
    /// OLS and WLS with deviations, and the prediction error on another recording.
    Identify {
        /// The robot description (YAML): geometry and prior.
        robot: PathBuf,
        /// The recording (CSV).
        data: PathBuf,
        /// A second recording to validate the estimate on.
        #[arg(long)]
        validate: Option<PathBuf>,
        /// Write the identified robot (the physically consistent estimate) as YAML.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Directory of the report (report.md) and the validation figure.
        #[arg(long, default_value = "target/identify")]
        out: PathBuf,
        /// Low-pass cutoff for q and tau, Hz.
        #[arg(long, default_value_t = 20.0, allow_hyphen_values = true)]
        cutoff: f64,
        /// Seconds left out around each velocity reversal of any joint.
        #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
        reversal_window: f64,
        /// Keep one sample in this many after filtering.
        #[arg(long, default_value_t = 10)]
        decimate: usize,
        /// The torques are sampled at each row's time (torque sensors), not
        /// commands held until the next row.
        #[arg(long)]
        sampled_torque: bool,
        /// Relative deviation, percent, above which a parameter is reported poorly excited.
        #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
        warn_above: f64,
    },
    /// How generation scales with the number of joints (random general chains).
    Stats {
        /// Largest chain, 2..=12.
        #[arg(long, default_value_t = 12)]
        max: usize,
        /// Also time `rustc -O` on each emitted module.
        #[arg(long)]
        build: bool,
    },
    /// Print (or write) the generated Rust module of a robot.
    Emit {
        /// The robot description (YAML).
        robot: PathBuf,
        /// Write to this file instead of standard output.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Use libm for trigonometry (for #![no_std] crates).
        #[arg(long)]
        no_std: bool,
        /// One library sin_cos call per joint angle instead of the batched
        /// sin_cos_joints (which agrees with the library to 2.3e-16).
        #[arg(long)]
        library_trig: bool,
        /// Leave out coriolis_matrix, regressor_slotine_li and the derivatives
        /// (the largest functions; most of the build time).
        #[arg(long)]
        lean: bool,
        /// Fused multiply-adds (f64::mul_add, libm::fma with --no-std): only
        /// for targets with hardware FMA (aarch64, x86-64 with +fma); a
        /// software routine elsewhere, much slower.
        #[arg(long)]
        fma: bool,
        /// Carry the kernels' source in the module (one file needing only
        /// core, and libm with --no-std) instead of calling dhgen-kernels.
        #[arg(long)]
        standalone: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Check { robot } => check::run(&robot),
        Command::Stats { max, build } => stats::run(max, build),
        Command::Excite {
            robot,
            out,
            harmonics,
            period,
            max_acceleration,
            evaluations,
            criterion,
            dt,
            seed,
        } => excite::run(&excite::Options {
            robot,
            out,
            harmonics,
            period,
            acceleration: max_acceleration,
            search: dhgen_identification::excite::Options {
                evaluations,
                criterion: criterion.into(),
                seed,
                ..Default::default()
            },
            dt,
        }),
        Command::Record {
            robot,
            output,
            duration,
            dt,
            payload,
            encoder_bits,
            torque_noise,
            with_derivatives,
            harmonics,
            period,
            amplitude,
            seed,
            excitation,
        } => record::run(&record::Options {
            robot,
            output,
            experiment: dhgen_identification::record::Experiment {
                duration,
                dt,
                payload,
                encoder_bits: (encoder_bits > 0).then_some(encoder_bits),
                torque_noise,
                with_derivatives,
                seed,
                ..Default::default()
            },
            harmonics,
            period,
            amplitude,
            seed,
            excitation,
        }),
        Command::Identify {
            robot,
            data,
            validate,
            output,
            out,
            cutoff,
            decimate,
            sampled_torque,
            reversal_window,
            warn_above,
        } => identify::run(&identify::Options {
            robot,
            data,
            validate,
            output,
            out,
            preprocess: dhgen_identification::filter::Preprocess {
                cutoff,
                decimate,
                zero_order_hold: !sampled_torque,
                reversal_window,
            },
            warn_above,
        }),
        Command::Ik {
            robot,
            pose,
            matrix,
            free,
        } => ik::target(pose.as_deref(), matrix.as_deref())
            .and_then(|t| ik::run(&robot, t, free.map(f64::to_radians))),
        Command::Simulate {
            robot,
            payload,
            controller,
            duration,
            out,
            adapt,
            model,
        } => controllers(&controller).and_then(|controllers| {
            simulate::run_command(&simulate::Options {
                robot,
                payloads: payload,
                controllers,
                duration,
                out,
                adapt,
                model,
            })
        }),
        Command::Emit {
            robot,
            output,
            no_std,
            library_trig,
            lean,
            fma,
            standalone,
        } => emit(
            &robot,
            output,
            dhgen_codegen::EmitOptions {
                no_std,
                library_trig,
                lean,
                fma,
                standalone,
                free_joint: None,
            },
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // Located diagnostics carry their own `error:` labels.
        Err(CliError::Robot(e)) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Parses `--controller`: `all` or names of [`simulate::Kind`].
fn controllers(names: &[String]) -> Result<Vec<simulate::Kind>, CliError> {
    use clap::ValueEnum;
    let mut out = Vec::new();
    for n in names {
        if n == "all" {
            out.extend(simulate::Kind::ALL);
        } else {
            out.push(simulate::Kind::from_str(n, true).map_err(|_| {
                CliError::Argument(format!(
                    "unknown controller `{n}` (all, pd, ct, adaptive, slotine-li)"
                ))
            })?);
        }
    }
    Ok(out)
}

/// Loads a description, printing its warnings to stderr.
pub(crate) fn load(path: &std::path::Path) -> Result<dhgen_codegen::Loaded, CliError> {
    let loaded = dhgen_codegen::load(path)?;
    eprint!("{}", loaded.render_warnings());
    Ok(loaded)
}

fn emit(
    robot: &std::path::Path,
    output: Option<PathBuf>,
    options: dhgen_codegen::EmitOptions,
) -> Result<(), CliError> {
    let loaded = load(robot)?;
    let module = dhgen_codegen::emit_loaded(&loaded, options);
    match output {
        Some(path) => std::fs::write(&path, &module.source).map_err(CliError::write(&path)),
        None => {
            stdout::write(&module.source);
            Ok(())
        }
    }
}
