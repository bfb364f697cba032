//! Generated kinematics against fixtures written by Pinocchio
//! (`tests/fixtures/make_fixtures.py`, its pinned requirements beside it).

use serde_json::Value;

fn fixture(name: &str) -> Value {
    let path = format!(
        "{}/../tests/fixtures/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).expect("fixture JSON")
}

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(a) => a.iter().flat_map(numbers).collect(),
        Value::Number(n) => vec![n.as_f64().expect("f64")],
        other => panic!("not a number: {other}"),
    }
}

fn check(label: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{label}: shape");
    let scale = want.iter().fold(1e-300f64, |m, x| m.max(x.abs()));
    let err = got
        .iter()
        .zip(want)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        / scale;
    assert!(err < tol, "{label}: relative error {err:e}");
}

macro_rules! fixture_tests {
    ($m:ident, $t:ident) => {
        #[test]
        fn $m() {
            use dhgen_generated::$m;
            let fx = fixture(stringify!($m));
            assert_eq!(fx["robot"], stringify!($m));
            assert_eq!(fx["library"]["name"], "pinocchio");
            let states = fx["states"].as_array().expect("states");
            assert!(states.len() >= 20);
            for s in states {
                let q: [f64; $m::DOF] = numbers(&s["q"]).try_into().expect("q length");
                check(
                    "fk",
                    &numbers(&serde_json::json!($m::fk(&q))),
                    &numbers(&s["fk"]),
                    1e-12,
                );
                check(
                    "link_frames",
                    &numbers(&serde_json::json!($m::link_frames(&q))),
                    &numbers(&s["link_frames"]),
                    1e-12,
                );
                check(
                    "jacobian",
                    &numbers(&serde_json::json!($m::jacobian(&q))),
                    &numbers(&s["jacobian"]),
                    1e-12,
                );
            }
        }
    };
}

dhgen_generated::for_each_robot!(fixture_tests);

macro_rules! dynamics_fixture_tests {
    ($m:ident, $t:ident) => {
        mod $m {
            use super::*;
            use dhgen_generated::$m;

            #[test]
            fn dynamics_match_pinocchio() {
                let fx = fixture(stringify!($m));
                assert_eq!(fx["friction_included"], false);
                let p = &$m::PARAMS;
                for s in fx["states"].as_array().expect("states") {
                    let q: [f64; $m::DOF] = numbers(&s["q"]).try_into().unwrap();
                    let qd: [f64; $m::DOF] = numbers(&s["qd"]).try_into().unwrap();
                    let qdd: [f64; $m::DOF] = numbers(&s["qdd"]).try_into().unwrap();
                    let d = $m::mass_matrix(&q, p);
                    check(
                        "crba",
                        &numbers(&serde_json::json!(d)),
                        &numbers(&s["mass_matrix"]),
                        1e-10,
                    );
                    check(
                        "gravity",
                        &$m::gravity_torques(&q, p),
                        &numbers(&s["gravity"]),
                        1e-10,
                    );
                    // Pinocchio's rnea has no friction: subtract ours.
                    let tau = $m::inverse_dynamics(&q, &qd, &qdd, p);
                    let f = $m::friction_torques(&qd, p);
                    let rigid: Vec<f64> = tau.iter().zip(&f).map(|(a, b)| a - b).collect();
                    check("rnea", &rigid, &numbers(&s["rnea"]), 1e-10);
                    // aba has no friction: add ours to the torque it was given.
                    let tau_rand: [f64; $m::DOF] = numbers(&s["tau_random"]).try_into().unwrap();
                    let with_friction: [f64; $m::DOF] = std::array::from_fn(|i| tau_rand[i] + f[i]);
                    check(
                        "aba",
                        &$m::forward_dynamics(&q, &qd, &with_friction, p),
                        &numbers(&s["aba"]),
                        1e-9,
                    );
                    // Pinocchio's C is another factorisation: compare C qd.
                    let c = $m::coriolis_matrix(&q, &qd, p);
                    let cqd: Vec<f64> = c
                        .iter()
                        .map(|row| row.iter().zip(&qd).map(|(a, b)| a * b).sum())
                        .collect();
                    let want = numbers(&s["coriolis_times_qd"]);
                    let scale = numbers(&s["rnea"])
                        .iter()
                        .fold(1.0f64, |m, x| m.max(x.abs()));
                    for (a, b) in cqd.iter().zip(&want) {
                        assert!((a - b).abs() < 1e-10 * scale, "C qd: {a} vs {b}");
                    }
                }
            }

            /// Against Pinocchio's computeRNEADerivatives, computeABADerivatives
            /// and computeMinverse (analytical recursive algorithms): dhgen's
            /// friction added to theirs, d(FV qd + FC sign qd)/dqd = diag(FV).
            #[test]
            fn derivatives_match_pinocchio() {
                const N: usize = $m::DOF;
                let fx = fixture(stringify!($m));
                let p = &$m::PARAMS;
                let fv: [f64; N] = std::array::from_fn(|i| {
                    p[i * $m::PARAMS_PER_JOINT + dhgen_kernels::params::FV]
                });
                let flat =
                    |m: &[[f64; N]; N]| -> Vec<f64> { m.iter().flatten().copied().collect() };
                for s in fx["states"].as_array().expect("states") {
                    let q: [f64; N] = numbers(&s["q"]).try_into().unwrap();
                    let qd: [f64; N] = numbers(&s["qd"]).try_into().unwrap();
                    let qdd: [f64; N] = numbers(&s["qdd"]).try_into().unwrap();
                    let (dq, mut dqd) = $m::inverse_dynamics_derivatives(&q, &qd, &qdd, p);
                    for i in 0..N {
                        dqd[i][i] -= fv[i];
                    }
                    check("rnea dq", &flat(&dq), &numbers(&s["rnea_dq"]), 1e-9);
                    check("rnea dqd", &flat(&dqd), &numbers(&s["rnea_dqd"]), 1e-9);
                    let (dq_n, _) = $m::inverse_dynamics_derivatives_nominal(&q, &qd, &qdd);
                    check(
                        "rnea dq (nominal)",
                        &flat(&dq_n),
                        &numbers(&s["rnea_dq"]),
                        1e-9,
                    );
                    let minv = $m::mass_matrix_inverse(&q, p);
                    check(
                        "minv",
                        &flat(&minv),
                        &numbers(&s["mass_matrix_inverse"]),
                        1e-9,
                    );
                    check(
                        "minv (nominal)",
                        &flat(&$m::mass_matrix_inverse_nominal(&q)),
                        &numbers(&s["mass_matrix_inverse"]),
                        1e-9,
                    );
                    // aba was given tau_random without friction: ours gets it added,
                    // and its velocity derivative loses -D^-1 diag(FV).
                    let tau_rand: [f64; N] = numbers(&s["tau_random"]).try_into().unwrap();
                    let f = $m::friction_torques(&qd, p);
                    let tau: [f64; N] = std::array::from_fn(|i| tau_rand[i] + f[i]);
                    let (fq, mut fqd, ftau) = $m::forward_dynamics_derivatives(&q, &qd, &tau, p);
                    for i in 0..N {
                        for j in 0..N {
                            fqd[i][j] += ftau[i][j] * fv[j];
                        }
                    }
                    check("aba dq", &flat(&fq), &numbers(&s["aba_dq"]), 1e-9);
                    check("aba dqd", &flat(&fqd), &numbers(&s["aba_dqd"]), 1e-9);
                    check(
                        "aba dtau",
                        &flat(&ftau),
                        &numbers(&s["mass_matrix_inverse"]),
                        1e-9,
                    );
                    let (fq_n, _, _) = $m::forward_dynamics_derivatives_nominal(&q, &qd, &tau);
                    check(
                        "aba dq (nominal)",
                        &flat(&fq_n),
                        &numbers(&s["aba_dq"]),
                        1e-9,
                    );
                }
            }
        }
    };
}

dhgen_generated::for_each_robot_with_dynamics!(dynamics_fixture_tests);
