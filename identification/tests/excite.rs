//! The excitation search: within the limits at every instant (checked on a
//! fine grid, independently of the amplitude bounds the search uses), and
//! better conditioned than the random series it starts from and than the
//! best of twenty others with the same limits.

use dhgen_identification::excite::{Limits, Options, condition, optimise};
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
            let options = Options {
                evaluations: 1500,
                ..Options::default()
            };
            let e = optimise(&robot, &$m::BASE_PARAM_INDICES, &limits, &start, &options);
            let randoms: Vec<f64> = (0..20u64)
                .map(|seed| {
                    let mut f = Fourier::random(
                        robot.home().as_slice().to_vec(),
                        &vec![1.0; n],
                        5,
                        10.0,
                        100 + seed,
                    );
                    dhgen_identification::excite::fit(&mut f, &limits);
                    condition(&robot, &$m::BASE_PARAM_INDICES, &f, options.samples)
                })
                .collect();
            let mut sorted = randoms.clone();
            sorted.sort_by(f64::total_cmp);
            eprintln!(
                "{}: random: best {:.1}, median {:.1}, worst {:.1}",
                stringify!($m),
                sorted[0],
                sorted[10],
                sorted[19]
            );
            eprintln!(
                "{}: condition {:.1} from {:.1}",
                stringify!($m),
                e.condition,
                e.start_condition
            );
            // Better than the start, and than the best of twenty random
            // series fitted to the same limits.
            assert!(e.condition < e.start_condition);
            assert!(
                e.condition <= 0.8 * sorted[0],
                "{} against the best random {}",
                e.condition,
                sorted[0]
            );
            // The reported figure is the criterion's, recomputed.
            let again = condition(
                &robot,
                &$m::BASE_PARAM_INDICES,
                &e.trajectory,
                options.samples,
            );
            assert!((again / e.condition - 1.0).abs() < 1e-9);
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
    };
}

excite_tests!(ur5, Ur5);
excite_tests!(scara, Scara);
excite_tests!(planar2, Planar2);
