//! The identification pipeline end to end on simulated experiments, on
//! every compiled-in robot with inertial data: the plant (the description's
//! parameters with a payload) is recorded along a Fourier excitation, and
//! the estimate is compared with the plant's base parameters computed by
//! the generated `base_params` (an independent computation: the code
//! generator's symbolic combinations).

use dhgen_identification::consistent::{
    combination_matrix, consistent, identified_robot, pseudo_inertia,
};
use dhgen_identification::estimate::{Method, estimate, observation};
use dhgen_identification::excite::{Limits, Options as ExciteOptions, optimise};
use dhgen_identification::filter::{Preprocess, prepare};
use dhgen_identification::fourier::Fourier;
use dhgen_identification::record::{Experiment, record};
use dhgen_runtime::{Dynamics, Robot};

/// A random excitation around the robot's home, 0.4 rad (0.05 m) each way.
fn excitation<const N: usize, R: Robot<N>>(robot: &R, prismatic: &[bool; N], seed: u64) -> Fourier {
    let amplitude: Vec<f64> = prismatic
        .iter()
        .map(|&p| if p { 0.05 } else { 0.4 })
        .collect();
    Fourier::random(robot.home().as_slice().to_vec(), &amplitude, 5, 10.0, seed)
}

/// An excitation optimised for the base regressor (`excite`) within 0.4 rad
/// (0.05 m) of home and 20 rad/s^2, from the random one of `seed`.
fn optimised_excitation<const N: usize, R: Dynamics<N>>(
    robot: &R,
    prismatic: &[bool; N],
    independent: &[usize],
    seed: u64,
) -> Fourier {
    let start = excitation(robot, prismatic, seed);
    let limits = Limits {
        position: (0..N)
            .map(|i| {
                let a = if prismatic[i] { 0.05 } else { 0.4 };
                [start.offset[i] - a, start.offset[i] + a]
            })
            .collect(),
        velocity: vec![f64::INFINITY; N],
        acceleration: vec![20.0; N],
        effort: robot.effort_limits().to_vec(),
    };
    let options = ExciteOptions {
        evaluations: 300,
        ..ExciteOptions::default()
    };
    optimise(robot, independent, &limits, &start, &options).trajectory
}

macro_rules! pipeline_tests {
    ($m:ident, $t:ident) => {
        mod $m {
            use super::*;
            use dhgen_generated::$m;

            /// Noise-free data with the true q' and q'': the base parameters
            /// to 1e-6 relative (of the largest where a parameter is small).
            #[test]
            fn noise_free_data_give_the_base_parameters() {
                let robot = dhgen_generated::$t;
                let prismatic = $m::PRISMATIC;
                let experiment = Experiment {
                    duration: 10.0,
                    payload: 0.5,
                    encoder_bits: None,
                    torque_noise: 0.0,
                    with_derivatives: true,
                    ..Experiment::default()
                };
                let run = record(
                    robot,
                    &prismatic,
                    &excitation(&robot, &prismatic, 7),
                    &experiment,
                )
                .expect("the experiment runs");
                let truth = $m::base_params(&run.params.as_flattened().try_into().unwrap());
                let prior = $m::base_params(&$m::PARAMS);
                let data = prepare(&run.recording, &Preprocess::default()).unwrap();
                let obs = observation(&robot, &$m::BASE_PARAM_INDICES, &data);
                let e = estimate(&obs, Method::Ols, &prior).unwrap();
                let big = truth.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                for (j, (&b, &t)) in e.beta.iter().zip(&truth).enumerate() {
                    assert!(
                        (b - t).abs() <= 1e-6 * t.abs().max(1e-3 * big),
                        "{}: {} against {} (estimate {e:?})",
                        $m::BASE_PARAM_NAMES[j],
                        b,
                        t
                    );
                }
                assert!(e.identified.iter().all(|&x| x), "{:?}", e.identified);
            }

            /// Realistic noise (encoder 2^-20 rev, torque noise 1 % of the
            /// peak, 60 s at 1 kHz, q and tau only): the parameters the
            /// deviations call well excited (under 1 %) within 5 %, and the
            /// torques of another experiment predicted within 1.2 times the
            /// noise.
            #[test]
            fn noisy_data_give_the_well_excited_parameters_and_predict_torques() {
                let robot = dhgen_generated::$t;
                let prismatic = $m::PRISMATIC;
                let experiment = Experiment {
                    payload: 0.5,
                    ..Experiment::default()
                };
                let run = record(
                    robot,
                    &prismatic,
                    &optimised_excitation(&robot, &prismatic, &$m::BASE_PARAM_INDICES, 7),
                    &experiment,
                )
                .expect("the experiment runs");
                let truth = $m::base_params(&run.params.as_flattened().try_into().unwrap());
                let prior = $m::base_params(&$m::PARAMS);
                let options = Preprocess {
                    decimate: 10,
                    ..Preprocess::default()
                };
                let data = prepare(&run.recording, &options).unwrap();
                let obs = observation(&robot, &$m::BASE_PARAM_INDICES, &data);
                for method in [Method::Ols, Method::Wls] {
                    let e = estimate(&obs, method, &prior).unwrap();
                    let rel = e.relative_std();
                    let mut checked = 0;
                    for j in 0..truth.len() {
                        if rel[j] < 1.0 {
                            checked += 1;
                            assert!(
                                (e.beta[j] - truth[j]).abs() <= 0.05 * truth[j].abs(),
                                "{method:?} {}: {} against {} (deviation {} %)",
                                $m::BASE_PARAM_NAMES[j],
                                e.beta[j],
                                truth[j],
                                rel[j]
                            );
                        }
                    }
                    eprintln!(
                        "{}: {method:?} {checked} of {} well excited, condition {:.1}",
                        stringify!($m),
                        truth.len(),
                        e.condition
                    );
                }
                // Validation on another experiment: the prediction error of
                // the estimate against the noise floor, the prediction error
                // of the plant's true parameters through the same processing.
                let e = estimate(&obs, Method::Wls, &prior).unwrap();
                let other = Experiment {
                    seed: 99,
                    ..experiment
                };
                let check = record(
                    robot,
                    &prismatic,
                    &excitation(&robot, &prismatic, 8),
                    &other,
                )
                .unwrap();
                let vdata = prepare(&check.recording, &options).unwrap();
                let vobs = observation(&robot, &$m::BASE_PARAM_INDICES, &vdata);
                let n = prismatic.len();
                let at = |t: f64| (t / experiment.dt).round() as usize;
                let rms = |beta: &[f64], i: usize| {
                    let predicted =
                        &vobs.w * dhgen_runtime::nalgebra::DVector::from_column_slice(beta);
                    let m = vdata.len();
                    // Against the measured (unfiltered) torques at the kept samples.
                    ((0..m)
                        .map(|k| {
                            (check.recording.tau[i][at(vdata.t[k])] - predicted[n * k + i]).powi(2)
                        })
                        .sum::<f64>()
                        / m as f64)
                        .sqrt()
                };
                for i in 0..n {
                    let (error, floor) = (rms(&e.beta, i), rms(&truth, i));
                    eprintln!(
                        "{}: joint {}: validation rms {error:.4e}, noise floor {floor:.4e}",
                        stringify!($m),
                        i + 1
                    );
                    assert!(
                        error <= 1.2 * floor,
                        "joint {}: {error:e} against the floor {floor:e}",
                        i + 1
                    );
                }
                // The physically consistent estimate: every pseudo-inertia
                // positive semi-definite (its eigenvalues computed here), and
                // the validation error within 1.1 times the OLS estimate's
                // and the WLS estimate's.
                let description = dhgen_codegen::load(std::path::Path::new(concat!(
                    env!("CARGO_MANIFEST_DIR"),
                    "/../robots/",
                    stringify!($m),
                    ".yaml"
                )))
                .unwrap();
                let base = dhgen_codegen::model::base_params(&description.robot).unwrap();
                assert_eq!(base.independent, $m::BASE_PARAM_INDICES);
                let k = combination_matrix(&base.combinations, $m::NUM_PARAMS);
                let started = std::time::Instant::now();
                let c = consistent(&obs, &e.sigma, &k, &$m::PARAMS);
                eprintln!(
                    "{}: consistent estimate in {} iterations, {:.2} s",
                    stringify!($m),
                    c.iterations,
                    started.elapsed().as_secs_f64()
                );
                for i in 0..n {
                    let j = pseudo_inertia(&c.params[13 * i..13 * i + 10]);
                    let lowest = j.symmetric_eigen().eigenvalues.min();
                    assert!(
                        lowest >= -1e-12 * j.trace().abs(),
                        "link {}: eigenvalue {lowest:e}",
                        i + 1
                    );
                }
                // Written as a robot description and read back: the same base
                // parameters.
                let identified = identified_robot(&description.robot, &c.params);
                let back = dhgen_codegen::parse(
                    "identified.yaml",
                    &dhgen_codegen::yaml::to_yaml(&identified),
                )
                .unwrap();
                let again =
                    base.values(&dhgen_codegen::params::standard_params(&back.robot).unwrap());
                let big = c.beta.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                for (a, b) in again.iter().zip(&c.beta) {
                    assert!(
                        (a - b).abs() <= 1e-9 * big,
                        "{again:?} against {:?}",
                        c.beta
                    );
                }
                let ols = estimate(&obs, Method::Ols, &prior).unwrap();
                for i in 0..n {
                    // OLS's error, and the weighted estimate's where it is lower.
                    let (error, reference) =
                        (rms(&c.beta, i), rms(&ols.beta, i).min(rms(&e.beta, i)));
                    eprintln!(
                        "{}: joint {}: consistent validation rms {error:.4e}, OLS {reference:.4e}",
                        stringify!($m),
                        i + 1
                    );
                    assert!(
                        error <= 1.1 * reference,
                        "joint {}: {error:e} against OLS {reference:e}",
                        i + 1
                    );
                }
            }
        }
    };
}

dhgen_generated::for_each_robot_with_dynamics!(pipeline_tests);
