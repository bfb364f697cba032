//! Independent derivations agree on every committed robot with dynamics: D
//! and G by the paper's Lagrange-Euler and by the emitted Newton-Euler
//! (unit-acceleration D); the inverse dynamics' derivatives by the
//! analytical recursion and by reverse-mode differentiation of Newton-Euler,
//! and d tau / d qd by the Christoffel identity and by reverse mode.

use dhgen_codegen::params::PARAMS_PER_JOINT;
use dhgen_codegen::rnea::{NeInputs, newton_euler};
use dhgen_codegen::rnea_derivatives::rnea_derivatives;
use dhgen_codegen::sym::{Graph, Id};
use dhgen_codegen::{Robot, dynamics, lagrange_euler};

/// The committed robots with inertial data.
fn robots_with_dynamics() -> Vec<(String, Robot)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots");
    dhgen_codegen::builder::yaml_files(dir)
        .unwrap()
        .into_iter()
        .map(|path| {
            (
                path.display().to_string(),
                dhgen_codegen::load(&path).unwrap().robot,
            )
        })
        .filter(|(_, robot)| robot.has_dynamics())
        .collect()
}

/// One value in [-2, 2) per variable of `g`, from the generator state `seed`.
fn random_values(g: &Graph, seed: &mut u64) -> Vec<f64> {
    (0..g.num_vars())
        .map(|_| {
            *seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
        })
        .collect()
}

/// Every entry of `a` equals `b`'s to `tol` of `b`'s largest.
fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= tol * scale,
            "{what}: entry {k}: {x} vs {y}"
        );
    }
}

#[test]
fn lagrange_euler_equals_newton_euler_on_every_robot() {
    let mut seed = 11u64;
    for (path, robot) in robots_with_dynamics() {
        let mut g = Graph::new();
        let ne = dynamics::derive(&mut g, &robot);
        let le = lagrange_euler::derive(&mut g, &robot, &ne.p);
        let mut outputs: Vec<_> = ne.mass_matrix.iter().flatten().copied().collect();
        outputs.extend(&ne.gravity);
        let mut other: Vec<_> = le.mass_matrix.iter().flatten().copied().collect();
        other.extend(&le.gravity);
        for _ in 0..50 {
            let vars = random_values(&g, &mut seed);
            assert_close(
                &g.eval(&outputs, &vars),
                &g.eval(&other, &vars),
                1e-11,
                &path,
            );
        }
    }
}

/// The recursion of Carpentier & Mansard equals reverse-mode differentiation
/// of Newton-Euler (friction included) at random states and parameters.
#[test]
fn analytical_derivatives_equal_differentiated_newton_euler() {
    let mut seed = 5u64;
    let robots = robots_with_dynamics();
    assert!(
        robots.len() >= 4,
        "only {} robots with dynamics",
        robots.len()
    );
    for (path, robot) in robots {
        let n = robot.dof();
        let mut g = Graph::new();
        let vars = |g: &mut Graph, name: &str, len: usize| -> Vec<Id> {
            (0..len).map(|i| g.var(&format!("{name}[{i}]"))).collect()
        };
        let x = NeInputs {
            q: vars(&mut g, "q", n),
            qd: vars(&mut g, "qd", n),
            qdd: vars(&mut g, "qdd", n),
            gravity: robot.gravity.map(|v| g.constant(v)),
            p: vars(&mut g, "p", PARAMS_PER_JOINT * n),
            friction: true,
        };
        let tau = newton_euler(&mut g, &robot, &x);
        let wrt: Vec<Id> = x.q.iter().chain(&x.qd).copied().collect();
        let reference = g.jacobian_reverse(&tau, &wrt).concat();
        let (dq, dqd) = rnea_derivatives(&mut g, &robot, &x);
        let ours: Vec<Id> = (0..n)
            .flat_map(|i| dq[i].iter().chain(&dqd[i]).copied().collect::<Vec<_>>())
            .collect();
        for _ in 0..20 {
            let values = random_values(&g, &mut seed);
            let (a, b) = (g.eval(&ours, &values), g.eval(&reference, &values));
            assert_close(&a, &b, 1e-10, &path);
        }
    }
}

/// `d tau / d qd` by the Christoffel identity (`2 C + dF/d qd`) equals
/// reverse-mode differentiation of the emitted inverse dynamics at random
/// states and parameters (not only physical ones: the identity is algebraic).
#[test]
fn christoffel_velocity_derivatives_equal_differentiated_inverse_dynamics() {
    let mut seed = 23u64;
    for (path, robot) in robots_with_dynamics() {
        let mut g = Graph::new();
        let dy = dynamics::derive(&mut g, &robot);
        let reference = g.jacobian_reverse(&dy.inverse_dynamics, &dy.qd).concat();
        let ours = dhgen_codegen::derivatives::velocity_derivatives_by_christoffel(&mut g, &dy);
        let ours = ours.concat();
        for _ in 0..20 {
            let values = random_values(&g, &mut seed);
            let (a, b) = (g.eval(&ours, &values), g.eval(&reference, &values));
            assert_close(&a, &b, 1e-10, &path);
        }
    }
}
