//! The excitation search, for both condition numbers on every robot with
//! inertial data: within the limits at every instant (checked on a fine
//! grid, independently of the amplitude bounds the search uses), and better
//! conditioned than the random series it starts from and than the best of
//! twenty others with the same limits. It prints the figures
//! docs/identification.md quotes (`--nocapture`).

use dhgen_identification::excite::{Conditioning, Criterion, Limits, Options, optimise};
use dhgen_identification::fourier::Fourier;
use dhgen_runtime::{Dynamics, Robot};

macro_rules! excite_tests {
    ($m:ident, $t:ident) => {
        #[test]
        fn $m() {
            use dhgen_generated::$m;
            let robot = dhgen_generated::$t;
            let n = $m::DOF;
            let limits = Limits {
                position: $m::LIMITS.to_vec(),
                velocity: $m::VELOCITY_LIMITS.to_vec(),
                acceleration: vec![20.0; n],
                effort: robot.effort_limits().to_vec(),
            };
            let home = robot.home().as_slice().to_vec();
            let start = Fourier::random(home, &vec![1.0; n], 5, 10.0, 11);
            for criterion in [Criterion::Condition, Criterion::UnscaledCondition] {
            let options = Options {
                evaluations: 1500,
                criterion,
                ..Options::default()
            };
            let e = optimise(&robot, &$m::BASE_PARAM_INDICES, &limits, &start, &options);
            // Twenty random series within the same limits: their
            // coefficients uniform, each joint's position amplitude 1 rad,
            // or pi (which fills the tightest of its limits), then shrunk to
            // the limits; (best, median, worst).
            let random = |amplitude: f64| {
                let mut c: Vec<f64> = (0..20u64)
                    .map(|seed| {
                        let mut f = Fourier::random(
                            robot.home().as_slice().to_vec(),
                            &vec![amplitude; n],
                            5,
                            10.0,
                            100 + seed,
                        );
                        dhgen_identification::excite::fit(&mut f, &limits);
                        Conditioning::of(&robot, &$m::BASE_PARAM_INDICES, &f, options.samples)
                            .of_criterion(criterion)
                    })
                    .collect();
                c.sort_by(f64::total_cmp);
                (c[0], c[10], c[19])
            };
            let (optimised, started) = (
                e.condition.of_criterion(criterion),
                e.start_condition.of_criterion(criterion),
            );
            let small = random(1.0);
            let full = random(std::f64::consts::PI);
            eprintln!(
                "{} {criterion:?}: optimised {optimised:.2} from {started:.2} ({:.1}x); twenty random (best, median, worst): 1 rad {:.2}, {:.2} ({:.1}x), {:.2}; filling {:.2}, {:.2} ({:.1}x), {:.2}",
                stringify!($m),
                started / optimised,
                small.0,
                small.1,
                small.1 / optimised,
                small.2,
                full.0,
                full.1,
                full.1 / optimised,
                full.2,
            );
            // Better than the start, than the best of twenty random series
            // of the start's kind, and than the best of twenty that fill the
            // limits.
            assert!(optimised < started);
            assert!(
                optimised <= 0.8 * small.0,
                "{optimised} against the best random {}",
                small.0
            );
            assert!(
                optimised < full.0,
                "{optimised} against the best random filling the limits {}",
                full.0
            );
            // The reported figure is the criterion's, recomputed.
            let again =
                Conditioning::of(&robot, &$m::BASE_PARAM_INDICES, &e.trajectory, options.samples);
            assert!((again.of_criterion(criterion) / optimised - 1.0).abs() < 1e-9);
            let params = robot.params();
            for k in 0..=20_000 {
                let s = e
                    .trajectory
                    .state(e.trajectory.period * k as f64 / 20_000.0);
                for i in 0..n {
                    let [lo, hi] = limits.position[i];
                    assert!(
                        s.q[i] >= lo && s.q[i] <= hi,
                        "q{} = {} outside [{lo}, {hi}]",
                        i + 1,
                        s.q[i]
                    );
                    assert!(s.qd[i].abs() <= limits.velocity[i] * (1.0 + 1e-12));
                    assert!(s.qdd[i].abs() <= limits.acceleration[i] * (1.0 + 1e-12));
                }
                if k % 100 == 0 {
                    let v = |x: &[f64]| {
                        dhgen_runtime::nalgebra::SVector::<f64, { $m::DOF }>::from_fn(|i, _| x[i])
                    };
                    let tau = robot.inverse_dynamics(&v(&s.q), &v(&s.qd), &v(&s.qdd), &params);
                    // Between the samples the search checked, within 5 %.
                    for i in 0..n {
                        assert!(
                            tau[i].abs() <= 1.05 * limits.effort[i],
                            "tau{} = {}",
                            i + 1,
                            tau[i]
                        );
                    }
                }
            }
            }
        }
    };
}

dhgen_generated::for_each_robot_with_dynamics!(excite_tests);
