//! The identification pipeline end to end on simulated experiments, on
//! every compiled-in robot with inertial data: the plant (the description's
//! parameters with a payload) is recorded along a Fourier excitation, and
//! the estimate is compared with the plant's base parameters computed by
//! the generated `base_params` (an independent computation: the code
//! generator's symbolic combinations).

use dhgen_identification::estimate::{Method, estimate, observation};
use dhgen_identification::filter::{Preprocess, prepare};
use dhgen_identification::fourier::Fourier;
use dhgen_identification::record::{Experiment, flatten, record};
use dhgen_runtime::Robot;

/// A random excitation around the robot's home, 0.4 rad (0.05 m) each way.
fn excitation<const N: usize, R: Robot<N>>(robot: &R, prismatic: &[bool; N], seed: u64) -> Fourier {
    let amplitude: Vec<f64> = prismatic
        .iter()
        .map(|&p| if p { 0.05 } else { 0.4 })
        .collect();
    Fourier::random(robot.home().as_slice().to_vec(), &amplitude, 5, 10.0, seed)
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
                let truth = $m::base_params(&flatten(&run.params).try_into().unwrap());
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
        }
    };
}

dhgen_generated::for_each_robot_with_dynamics!(pipeline_tests);
