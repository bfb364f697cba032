//! The runtime's recursive least squares on the generated base regressor:
//! on noise-free simulated data it reaches the plant's base parameters, and
//! with forgetting it follows a payload picked up mid-run.

use dhgen_identification::fourier::Fourier;
use dhgen_identification::record::{Experiment, Recorded, record};
use dhgen_runtime::control::RecursiveLeastSquares;

fn run<const N: usize, R: dhgen_runtime::Dynamics<N> + Copy>(
    robot: R,
    prismatic: &[bool; N],
    payload: f64,
    duration: f64,
) -> Recorded<N> {
    let amplitude: Vec<f64> = prismatic
        .iter()
        .map(|&p| if p { 0.05 } else { 0.4 })
        .collect();
    let trajectory = Fourier::random(robot.home().as_slice().to_vec(), &amplitude, 5, 10.0, 5);
    let experiment = Experiment {
        duration,
        payload,
        encoder_bits: None,
        torque_noise: 0.0,
        with_derivatives: true,
        ..Experiment::default()
    };
    record(robot, prismatic, &trajectory, &experiment).unwrap()
}

macro_rules! rls_tests {
    ($m:ident, $t:ident) => {
        #[test]
        fn $m() {
            use dhgen_generated::$m;
            const NB: usize = $m::NUM_BASE_PARAMS;
            let robot = dhgen_generated::$t;
            let prior = $m::base_params(&$m::PARAMS);
            let mut rls = RecursiveLeastSquares::<NB>::new(prior, 1e6, 1.0);
            let feed = |rls: &mut RecursiveLeastSquares<NB>, r: &Recorded<{ $m::DOF }>| {
                let rec = &r.recording;
                let (qd, qdd) = (rec.qd.as_ref().unwrap(), rec.qdd.as_ref().unwrap());
                for k in 0..rec.len() {
                    let at = |s: &[Vec<f64>]| std::array::from_fn(|i| s[i][k]);
                    let y = $m::base_regressor(&at(&rec.q), &at(qd), &at(qdd));
                    rls.update(&y, &at(&rec.tau));
                }
            };
            let close = |theta: &[f64; NB], truth: &[f64; NB], tol: f64| {
                let big = truth.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                (0..NB).all(|j| (theta[j] - truth[j]).abs() <= tol * truth[j].abs().max(1e-3 * big))
            };
            let before = run(robot, &$m::PRISMATIC, 0.0, 10.0);
            let truth = $m::base_params(&before.params.as_flattened().try_into().unwrap());
            feed(&mut rls, &before);
            assert!(
                close(&rls.theta, &truth, 1e-6),
                "{:?} against {truth:?}",
                rls.theta
            );
            // A 2 kg payload: forgetting (a memory of 1000 samples) follows it.
            rls.forgetting = 0.999;
            let after = run(robot, &$m::PRISMATIC, 2.0, 60.0);
            let moved = $m::base_params(&after.params.as_flattened().try_into().unwrap());
            assert!(
                !close(&rls.theta, &moved, 1e-3),
                "the payload changes the parameters"
            );
            feed(&mut rls, &after);
            assert!(
                close(&rls.theta, &moved, 1e-4),
                "{:?} against {moved:?}",
                rls.theta
            );
            // A NaN sample is refused and changes nothing.
            let theta = rls.theta;
            rls.update(&[[f64::NAN; NB]; $m::DOF], &[0.0; $m::DOF]);
            assert_eq!((rls.theta, rls.rejected), (theta, 1));
        }
    };
}

rls_tests!(ur5, Ur5);
rls_tests!(planar2, Planar2);
rls_tests!(excavator5, Excavator5);
