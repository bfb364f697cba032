//! dhgen's numbers at the fixture states, for the Pinocchio peer benchmark.
//!
//! `dhgen-peer-values FIXTURE_DIR OUT.json`: for every robot compiled into
//! dhgen-generated with inertial data, reads `FIXTURE_DIR/<robot>.json` (its
//! states: q, qd, qdd, tau_random) and writes what the generated code gives
//! there (the derivatives and D^-1 included). The parameters are the YAML's (`PARAMS`) with the friction
//! coefficients FV and FC set to zero, because Pinocchio models no friction;
//! the actuator inertia IA stays (Pinocchio's armature).

use dhgen_generated::dhgen_runtime::dhgen_kernels::params::{FC, FV, flat_index};
use serde_json::{Value, json};

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(a) => a.iter().flat_map(numbers).collect(),
        Value::Number(n) => vec![n.as_f64().expect("f64")],
        other => panic!("not a number: {other}"),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: {} FIXTURE_DIR OUT.json", args[0]);
        std::process::exit(2);
    }
    let (fixtures, out_path) = (&args[1], &args[2]);
    let mut out = serde_json::Map::new();

    macro_rules! dump {
        ($m:ident, $t:ident) => {{
            use dhgen_generated::$m;
            const N: usize = $m::DOF;
            let path = format!("{fixtures}/{}.json", stringify!($m));
            let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
            let fx: Value = serde_json::from_str(&text).expect("fixture JSON");
            let mut p = $m::PARAMS;
            for j in 0..N {
                p[flat_index(j, FV)] = 0.0;
                p[flat_index(j, FC)] = 0.0;
            }
            let mut states = Vec::new();
            for s in fx["states"].as_array().expect("states") {
                let q: [f64; N] = numbers(&s["q"]).try_into().expect("q");
                let qd: [f64; N] = numbers(&s["qd"]).try_into().expect("qd");
                let qdd: [f64; N] = numbers(&s["qdd"]).try_into().expect("qdd");
                let tau: [f64; N] = numbers(&s["tau_random"]).try_into().expect("tau_random");
                let c = $m::coriolis_matrix(&q, &qd, &p);
                let cqd: Vec<f64> = c
                    .iter()
                    .map(|row| row.iter().zip(&qd).map(|(a, b)| a * b).sum())
                    .collect();
                let y = $m::regressor(&q, &qd, &qdd);
                let yp: Vec<f64> = y
                    .iter()
                    .map(|row| row.iter().zip(&p).map(|(a, b)| a * b).sum())
                    .collect();
                let (dq, dqd) = $m::inverse_dynamics_derivatives(&q, &qd, &qdd, &p);
                let (fq, fqd, ftau) = $m::forward_dynamics_derivatives(&q, &qd, &tau, &p);
                states.push(json!({
                    "q": q, "qd": qd, "qdd": qdd, "tau": tau,
                    "fk": $m::fk(&q),
                    "jacobian": $m::jacobian(&q),
                    "mass_matrix": $m::mass_matrix(&q, &p),
                    "gravity": $m::gravity_torques(&q, &p),
                    "rnea": $m::inverse_dynamics(&q, &qd, &qdd, &p),
                    "coriolis_times_qd": cqd,
                    "regressor_times_params": yp,
                    "forward_dynamics": $m::forward_dynamics(&q, &qd, &tau, &p),
                    "rnea_dq": dq, "rnea_dqd": dqd,
                    "mass_matrix_inverse": $m::mass_matrix_inverse(&q, &p),
                    "aba_dq": fq, "aba_dqd": fqd, "aba_dtau": ftau,
                }));
            }
            out.insert(
                stringify!($m).to_string(),
                json!({ "dof": N, "source_hash": $m::SOURCE_HASH, "states": states }),
            );
        }};
    }
    dhgen_generated::for_each_robot_with_dynamics!(dump);

    let text = serde_json::to_string(&Value::Object(out)).expect("serialise");
    std::fs::write(out_path, text).unwrap_or_else(|e| panic!("{out_path}: {e}"));
    eprintln!("wrote {out_path}");
}
