//! Property test of the dynamics derivation, without compiling anything: for
//! random DH tables (1-8 joints, both conventions, mixed joint types, random
//! physical inertias, rotor inertia and friction), the symbolic Newton-Euler
//! evaluated on the graph equals the runtime's numerical RNEA, and the paper's
//! Lagrange-Euler D and G equal the reference CRBA and gravity (so the two
//! symbolic derivations agree with each other too). The derivatives of the
//! inverse and forward dynamics, and D^-1, equal differences of the
//! reference model. The generated functions that take the parameters
//! regrouped on the base parameters equal the plain derivation at any
//! parameter vector.

mod common;
#[path = "common/difference.rs"]
mod difference;
use difference::difference;

use dhgen_codegen::derivatives;
use dhgen_codegen::description::{Actuator, Convention, DhRow, Inertia, Joint, JointKind, Robot};
use dhgen_codegen::params::{self, JointParams, PARAMS_PER_JOINT, flat_index};
use dhgen_codegen::rnea::{self, NeInputs};
use dhgen_codegen::sym::{Graph, Id};
use dhgen_codegen::{dynamics, lagrange_euler};
use dhgen_runtime::nalgebra::{Matrix3, SVector, Vector3};
use dhgen_runtime::{DhChain, SplitMix64, dynamics as reference};
use proptest::prelude::*;

/// A random physical body: a box of random size, turned by a random rotation.
fn body(rng: &mut SplitMix64) -> Inertia {
    let mass = rng.uniform(0.5, 5.0);
    let [lx, ly, lz]: [f64; 3] = rng.array(0.05, 0.6);
    let principal = Matrix3::from_diagonal(&Vector3::new(
        mass * (ly * ly + lz * lz) / 12.0,
        mass * (lx * lx + lz * lz) / 12.0,
        mass * (lx * lx + ly * ly) / 12.0,
    ));
    let axis = Vector3::from(rng.array::<3>(-1.0, 1.0)).normalize();
    let r = dhgen_runtime::nalgebra::Rotation3::from_axis_angle(
        &dhgen_runtime::nalgebra::Unit::new_normalize(axis),
        rng.uniform(-3.0, 3.0),
    );
    let t = r.matrix() * principal * r.matrix().transpose();
    Inertia {
        mass,
        com: rng.array(-0.3, 0.3),
        tensor: std::array::from_fn(|i| std::array::from_fn(|j| t[(i, j)])),
    }
}

fn random_robot(seed: u64, n: usize, modified: bool) -> Robot {
    let mut rng = SplitMix64::new(seed);
    let angle = |rng: &mut SplitMix64| {
        if rng.unit() < 0.4 {
            (rng.uniform(-2.0, 2.0).round()) * std::f64::consts::FRAC_PI_2
        } else {
            rng.uniform(-3.2, 3.2)
        }
    };
    Robot {
        name: "random".into(),
        description: String::new(),
        convention: if modified {
            Convention::Modified
        } else {
            Convention::Standard
        },
        gravity: [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), -9.81],
        joints: (0..n)
            .map(|i| Joint {
                name: format!("j{i}"),
                kind: if rng.unit() < 0.25 {
                    JointKind::Prismatic
                } else {
                    JointKind::Revolute
                },
                dh: DhRow {
                    alpha: angle(&mut rng),
                    a: rng.uniform(-0.8, 0.8),
                    d: rng.uniform(-0.8, 0.8),
                    theta: angle(&mut rng),
                },
                home: 0.0,
                limits: None,
                inertia: Some(body(&mut rng)),
                actuator: Actuator {
                    inertia: rng.uniform(0.0, 0.5),
                    viscous: rng.uniform(0.0, 2.0),
                    coulomb: rng.uniform(0.0, 1.0),
                },
            })
            .collect(),
        tool: None,
        payload: None,
    }
}

fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// The robot's standard parameters (flat and per joint), its reference
/// chain and its gravity, for the reference model.
fn reference_of<const N: usize>(
    robot: &Robot,
) -> (Vec<f64>, [JointParams; N], DhChain<N>, Vector3<f64>) {
    let params = params::standard_params(robot).expect("inertia everywhere");
    let blocks: [JointParams; N] =
        std::array::from_fn(|j| std::array::from_fn(|k| params[flat_index(j, k)]));
    let chain = DhChain::<N>::new(
        robot.convention == Convention::Modified,
        std::array::from_fn(|i| {
            let r = robot.joints[i].dh;
            [r.alpha, r.a, r.d, r.theta]
        }),
        std::array::from_fn(|i| robot.joints[i].kind == JointKind::Prismatic),
        [0.0; 4],
    );
    let gv = Vector3::from(robot.gravity);
    (params, blocks, chain, gv)
}

/// Worst relative errors of (tau, D, G) against the reference model.
fn compare<const N: usize>(robot: &Robot, seed: u64) -> [f64; 3] {
    let mut g = Graph::new();
    let var = |g: &mut Graph, name: &str, len: usize| -> Vec<Id> {
        (0..len).map(|i| g.var(&format!("{name}[{i}]"))).collect()
    };
    let q = var(&mut g, "q", N);
    let qd = var(&mut g, "qd", N);
    let qdd = var(&mut g, "qdd", N);
    let p = var(&mut g, "p", PARAMS_PER_JOINT * N);
    let gravity = robot.gravity.map(|x| g.constant(x));
    let tau = rnea::newton_euler(
        &mut g,
        robot,
        &NeInputs {
            q,
            qd,
            qdd,
            gravity,
            p: p.clone(),
            friction: true,
        },
    );
    let le = lagrange_euler::derive(&mut g, robot, &p);

    let (params, blocks, chain, gv) = reference_of::<N>(robot);
    let mut rng = SplitMix64::new(seed ^ 0xabc);
    let mut worst = [0.0f64; 3];
    for _ in 0..5 {
        let (qs, qds, qdds): ([f64; N], [f64; N], [f64; N]) = (
            rng.array(-3.2, 3.2),
            rng.array(-1.5, 1.5),
            rng.array(-2.0, 2.0),
        );
        // Graph variables in creation order: q, qd, qdd, p.
        let vars: Vec<f64> = qs
            .iter()
            .chain(&qds)
            .chain(&qdds)
            .chain(&params)
            .copied()
            .collect();
        let got_tau = g.eval(&tau, &vars);
        let (qv, qdv, qddv) = (SVector::from(qs), SVector::from(qds), SVector::from(qdds));
        let want_tau = reference::inverse_dynamics(&chain, &qv, &qdv, &qddv, &blocks, &gv);
        worst[0] = worst[0].max(max_rel(&got_tau, want_tau.as_slice()));
        let d_flat: Vec<Id> = le.mass_matrix.iter().flatten().copied().collect();
        let got_d = g.eval(&d_flat, &vars);
        let want_d = reference::mass_matrix(&chain, &qv, &blocks).transpose();
        worst[1] = worst[1].max(max_rel(&got_d, want_d.as_slice()));
        let got_g = g.eval(&le.gravity, &vars);
        let want_g = reference::gravity_torques(&chain, &qv, &blocks, &gv);
        worst[2] = worst[2].max(max_rel(&got_g, want_g.as_slice()));
    }
    worst
}

/// Worst relative errors of (dID/dq, dID/dqd, dFD/dq, dFD/dqd, D^-1) on the
/// graph against differences of the reference model (and D^-1 against the
/// inverse of the reference D).
fn compare_derivatives<const N: usize>(robot: &Robot, seed: u64) -> [f64; 5] {
    let mut g = Graph::new();
    let dy = dynamics::derive(&mut g, robot);
    let (der, _) = derivatives::derive(&mut g, robot, &dy, &[]);
    let (params, blocks, chain, gv) = reference_of::<N>(robot);
    let id = |q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]| -> [f64; N] {
        let (q, qd, qdd) = (SVector::from(*q), SVector::from(*qd), SVector::from(*qdd));
        reference::inverse_dynamics(&chain, &q, &qd, &qdd, &blocks, &gv).into()
    };
    let fd = |q: &[f64; N], qd: &[f64; N], tau: &[f64; N]| -> [f64; N] {
        let d = reference::mass_matrix(&chain, &SVector::from(*q), &blocks);
        let rhs = SVector::from(*tau) - SVector::from(id(q, qd, &[0.0; N]));
        d.cholesky().expect("positive definite").solve(&rhs).into()
    };
    let cols = |f: &dyn Fn(&[f64; N]) -> [f64; N], x: &[f64; N]| -> Vec<f64> {
        let c: Vec<[f64; N]> = (0..N).map(|j| difference(f, x, j)).collect();
        (0..N)
            .flat_map(|i| c.iter().map(move |col| col[i]))
            .collect()
    };
    let mut rng = SplitMix64::new(seed ^ 0xdef);
    let mut worst = [0.0f64; 5];
    for _ in 0..3 {
        let q: [f64; N] = rng.array(-3.2, 3.2);
        // Away from sign(qd)'s jump.
        let qd: [f64; N] = rng
            .array(-1.5, 1.5)
            .map(|x: f64| if x.abs() < 0.05 { x + 0.1 } else { x });
        let qdd: [f64; N] = rng.array(-2.0, 2.0);
        let tau = id(&q, &qd, &qdd);
        // Graph variables in creation order: q, qd, qdd, p, v, a, tau.
        let vars: Vec<f64> = q
            .iter()
            .chain(&qd)
            .chain(&qdd)
            .chain(&params)
            .chain(&[0.0; N])
            .chain(&[0.0; N])
            .chain(&tau)
            .copied()
            .collect();
        let eval = |m: &[Vec<Id>]| g.eval(&m.concat(), &vars);
        let pairs = [
            (eval(&der.id_dq), cols(&|x| id(x, &qd, &qdd), &q)),
            (eval(&der.id_dqd), cols(&|x| id(&q, x, &qdd), &qd)),
            (eval(&der.fd_dq), cols(&|x| fd(x, &qd, &tau), &q)),
            (eval(&der.fd_dqd), cols(&|x| fd(&q, x, &tau), &qd)),
        ];
        for (k, (got, want)) in pairs.iter().enumerate() {
            worst[k] = worst[k].max(max_rel(got, want));
        }
        let d = reference::mass_matrix(&chain, &SVector::from(q), &blocks);
        let inv = d.try_inverse().expect("invertible").transpose();
        worst[4] = worst[4].max(max_rel(&eval(&der.mass_matrix_inverse), inv.as_slice()));
    }
    worst
}

/// The largest relative difference, over random states and a random
/// parameter vector (the robot's own scaled per entry by a factor in [0.5,
/// 1.5]: not the one the grouping was found at), between the functions the
/// model emits with the parameters as an argument (some regrouped on the
/// base parameters) and the plain derivation on the standard parameters.
/// The forward dynamics' terms only where D stays positive definite.
fn regrouped_against_plain(robot: &Robot, seed: u64) -> f64 {
    let model = dhgen_codegen::derive(robot);
    let dm = model.dynamics.as_ref().expect("inertia everywhere");
    let g = &model.graph;
    let mut plain = Graph::new();
    let dy = dynamics::derive(&mut plain, robot);
    let (der, _) = derivatives::derive(&mut plain, robot, &dy, &[]);
    let params = params::standard_params(robot).expect("inertia everywhere");
    let mut rng = SplitMix64::new(seed ^ 0xba5e);
    let mut worst = 0.0f64;
    for _ in 0..3 {
        let n = robot.dof();
        let mut value = std::collections::HashMap::new();
        for name in ["q", "qd", "qdd", "tau", "v", "a"] {
            for i in 0..n {
                value.insert(format!("{name}[{i}]"), rng.unit() * 4.0 - 2.0);
            }
        }
        for (k, x) in params.iter().enumerate() {
            value.insert(format!("p[{k}]"), x * (0.5 + rng.unit()));
        }
        let vars = |g: &Graph| -> Vec<f64> {
            (0..g.num_vars())
                .map(|i| value[g.var_name(i as u32)])
                .collect()
        };
        let (va, vb) = (vars(g), vars(&plain));
        let mut pair = |a: &[Id], b: &[Id]| {
            worst = worst.max(max_rel(&g.eval(a, &va), &plain.eval(b, &vb)));
        };
        let (t, d) = (&dm.terms, &dm.derivatives);
        pair(&t.inverse_dynamics, &dy.inverse_dynamics);
        pair(&t.gravity, &dy.gravity);
        pair(&t.mass_matrix.concat(), &dy.mass_matrix.concat());
        pair(&t.coriolis_matrix.concat(), &dy.coriolis_matrix.concat());
        pair(&d.id_outputs(), &der.id_outputs());
        let pivots_positive = plain.eval(&dy.pivots, &vb).iter().all(|&x| x > 0.0);
        if pivots_positive {
            pair(&t.forward_dynamics, &dy.forward_dynamics);
            pair(
                &d.mass_matrix_inverse.concat(),
                &der.mass_matrix_inverse.concat(),
            );
            pair(&d.fd_outputs(), &der.fd_outputs());
        }
    }
    worst
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn symbolic_derivatives_equal_differences_of_the_reference_model(seed in any::<u64>(), n in 1usize..=7, modified in any::<bool>()) {
        let robot = random_robot(seed, n, modified);
        let worst = by_dof!(n, compare_derivatives(&robot, seed));
        prop_assert!(worst.iter().all(|&e| e < 1e-9), "dID/dq, dID/dqd, dFD/dq, dFD/dqd, D^-1 errors {:?}", worst);
    }

    #[test]
    fn symbolic_dynamics_equal_the_reference_model(seed in any::<u64>(), n in 1usize..=8, modified in any::<bool>()) {
        let robot = random_robot(seed, n, modified);
        let worst = by_dof!(n, compare(&robot, seed));
        prop_assert!(worst.iter().all(|&e| e < 1e-10), "tau, D (Lagrange-Euler), G (Lagrange-Euler) errors {:?}", worst);
    }

    #[test]
    fn regrouped_functions_equal_the_plain_derivation(seed in any::<u64>(), n in 1usize..=6, modified in any::<bool>()) {
        let robot = random_robot(seed, n, modified);
        let worst = regrouped_against_plain(&robot, seed);
        prop_assert!(worst < 1e-10, "largest relative difference {worst:e}");
    }
}
