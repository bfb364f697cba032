//! Generated dynamics against the reference model (RNEA, CRBA, Christoffel C
//! of `dhgen_runtime::dynamics`) on 1,000 random states per robot, and the
//! regressor identities.

use dhgen_generated::dhgen_runtime::dhgen_kernels::params::{FC, FV, M, MX, MZ, flat_index};
use dhgen_generated::dhgen_runtime::dynamics as reference;
use dhgen_generated::dhgen_runtime::nalgebra::{SMatrix, SVector, Vector3};
use dhgen_generated::dhgen_runtime::{Dynamics, SplitMix64};

const STATES: usize = 1000;
const TOL: f64 = 1e-10;

mod common;
use common::rel_err;
#[path = "../../tests/common/difference.rs"]
mod difference;
use difference::difference;

fn flat2<const R: usize, const C: usize>(m: &[[f64; C]; R]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

fn times<const R: usize, const C: usize>(y: &[[f64; C]; R], p: &[f64; C]) -> [f64; R] {
    std::array::from_fn(|i| y[i].iter().zip(p).map(|(a, b)| a * b).sum())
}

macro_rules! dynamics_tests {
    ($m:ident, $t:ident) => {
        mod $m {
            use super::*;
            use dhgen_generated::{$m, $t};
            const N: usize = $m::DOF;

            fn state(rng: &mut SplitMix64) -> ([f64; N], [f64; N], [f64; N]) {
                (
                    rng.within(&$m::LIMITS, std::f64::consts::PI),
                    rng.array(-1.5, 1.5),
                    rng.array(-2.0, 2.0),
                )
            }

            #[test]
            fn every_term_matches_the_reference_model() {
                let chain = $t::reference();
                let blocks = $t::param_blocks();
                let g = Vector3::from($m::GRAVITY);
                let p = &$m::PARAMS;
                let mut rng = SplitMix64::new(0xd1);
                let mut worst = [0.0f64; 5];
                for _ in 0..STATES {
                    let (q, qd, qdd) = state(&mut rng);
                    let (qv, qdv, qddv) = (SVector::from(q), SVector::from(qd), SVector::from(qdd));
                    let d = reference::mass_matrix(&chain, &qv, &blocks);
                    worst[0] = worst[0].max(rel_err(
                        &flat2(&$m::mass_matrix(&q, p)),
                        d.transpose().as_slice(),
                    ));
                    let c = reference::coriolis_matrix(&chain, &qv, &qdv, &blocks);
                    // C is compared relative to its own largest entry, or D's when C is tiny.
                    let cg = flat2(&$m::coriolis_matrix(&q, &qd, p));
                    let cs = c.amax().max(d.amax());
                    worst[1] = worst[1].max(
                        cg.iter()
                            .zip(c.transpose().as_slice())
                            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
                            / cs,
                    );
                    let gr = reference::gravity_torques(&chain, &qv, &blocks, &g);
                    worst[2] = worst[2].max(rel_err(&$m::gravity_torques(&q, p), gr.as_slice()));
                    let fr = reference::friction_torques(&qdv, &blocks);
                    worst[3] = worst[3].max(rel_err(&$m::friction_torques(&qd, p), fr.as_slice()));
                    let id = reference::inverse_dynamics(&chain, &qv, &qdv, &qddv, &blocks, &g);
                    worst[4] = worst[4].max(rel_err(
                        &$m::inverse_dynamics(&q, &qd, &qdd, p),
                        id.as_slice(),
                    ));
                }
                assert!(
                    worst.iter().all(|&e| e < TOL),
                    "D, C, G, F, tau errors {worst:?}"
                );
            }

            /// The `_nominal` functions (the description's parameters folded
            /// into the code) against the reference model at `PARAMS`.
            #[test]
            fn nominal_functions_match_the_reference_model() {
                let chain = $t::reference();
                let blocks = $t::param_blocks();
                let g = Vector3::from($m::GRAVITY);
                let mut rng = SplitMix64::new(0x90);
                let mut worst = [0.0f64; 4];
                for _ in 0..STATES {
                    let (q, qd, qdd) = state(&mut rng);
                    let (qv, qdv, qddv) = (SVector::from(q), SVector::from(qd), SVector::from(qdd));
                    let d = reference::mass_matrix(&chain, &qv, &blocks);
                    worst[0] = worst[0].max(rel_err(
                        &flat2(&$m::mass_matrix_nominal(&q)),
                        d.transpose().as_slice(),
                    ));
                    let gr = reference::gravity_torques(&chain, &qv, &blocks, &g);
                    worst[1] =
                        worst[1].max(rel_err(&$m::gravity_torques_nominal(&q), gr.as_slice()));
                    let id = reference::inverse_dynamics(&chain, &qv, &qdv, &qddv, &blocks, &g);
                    worst[2] = worst[2].max(rel_err(
                        &$m::inverse_dynamics_nominal(&q, &qd, &qdd),
                        id.as_slice(),
                    ));
                    // Forward dynamics: back to qdd through the reference's tau.
                    let tau: [f64; N] = id.into();
                    worst[3] =
                        worst[3].max(rel_err(&$m::forward_dynamics_nominal(&q, &qd, &tau), &qdd));
                }
                assert!(
                    worst[..3].iter().all(|&e| e < TOL),
                    "D, G, tau errors {worst:?}"
                );
                assert!(worst[3] < 1e-8, "forward dynamics error {worst:?}");
            }

            #[test]
            fn regressors_match_the_reference_model() {
                let chain = $t::reference();
                let g = Vector3::from($m::GRAVITY);
                let mut rng = SplitMix64::new(0xd5);
                let mut worst = [0.0f64; 2];
                for _ in 0..STATES {
                    let (q, qd, qdd) = state(&mut rng);
                    let (v, a) = (rng.array::<N>(-1.0, 1.0), rng.array::<N>(-1.0, 1.0));
                    let (qv, qdv) = (SVector::from(q), SVector::from(qd));
                    let flat_ref = |y: [[[f64; 13]; N]; N]| -> Vec<f64> {
                        y.iter().flatten().flatten().copied().collect()
                    };
                    let y = reference::regressor(&chain, &qv, &qdv, &SVector::from(qdd), &g);
                    worst[0] =
                        worst[0].max(rel_err(&flat2(&$m::regressor(&q, &qd, &qdd)), &flat_ref(y)));
                    let ysl = reference::regressor_slotine_li(
                        &chain,
                        &qv,
                        &qdv,
                        &SVector::from(v),
                        &SVector::from(a),
                        &g,
                    );
                    worst[1] = worst[1].max(rel_err(
                        &flat2(&$m::regressor_slotine_li(&q, &qd, &v, &a)),
                        &flat_ref(ysl),
                    ));
                }
                assert!(
                    worst.iter().all(|&e| e < TOL),
                    "regressor, Slotine-Li regressor errors {worst:?}"
                );
            }

            #[test]
            fn regressors_reproduce_the_dynamics() {
                let p = &$m::PARAMS;
                let mut rng = SplitMix64::new(0xd2);
                let mut worst = [0.0f64; 4];
                for _ in 0..STATES {
                    let (q, qd, qdd) = state(&mut rng);
                    let tau = $m::inverse_dynamics(&q, &qd, &qdd, p);
                    worst[0] =
                        worst[0].max(rel_err(&times(&$m::regressor(&q, &qd, &qdd), p), &tau));
                    let yb = $m::base_regressor(&q, &qd, &qdd);
                    worst[1] = worst[1].max(rel_err(&times(&yb, &$m::base_params(p)), &tau));
                    // Slotine-Li at v = qd, a = qdd is the plain regressor.
                    let ysl = $m::regressor_slotine_li(&q, &qd, &qd, &qdd);
                    worst[2] =
                        worst[2].max(rel_err(&flat2(&ysl), &flat2(&$m::regressor(&q, &qd, &qdd))));
                    // and in general it is D a + C v + G + F(qd).
                    let (v, a) = (rng.array::<N>(-1.0, 1.0), rng.array::<N>(-1.0, 1.0));
                    let d = SMatrix::<f64, N, N>::from_fn(|r, c| $m::mass_matrix(&q, p)[r][c]);
                    let c = SMatrix::<f64, N, N>::from_fn(|r, cc| {
                        $m::coriolis_matrix(&q, &qd, p)[r][cc]
                    });
                    let want = d * SVector::from(a)
                        + c * SVector::from(v)
                        + SVector::from($m::gravity_torques(&q, p))
                        + SVector::from($m::friction_torques(&qd, p));
                    worst[3] = worst[3].max(rel_err(
                        &times(&$m::regressor_slotine_li(&q, &qd, &v, &a), p),
                        want.as_slice(),
                    ));
                }
                assert!(
                    worst.iter().all(|&e| e < TOL),
                    "Y p, Yb beta, Y_SL(qd, qdd), Y_SL errors {worst:?}"
                );
            }

            #[test]
            fn mass_matrix_is_spd_and_ddot_minus_2c_is_skew() {
                let p = &$m::PARAMS;
                let mut rng = SplitMix64::new(0xd3);
                for _ in 0..100 {
                    let (q, qd, _) = state(&mut rng);
                    let d = SMatrix::<f64, N, N>::from_fn(|r, c| $m::mass_matrix(&q, p)[r][c]);
                    assert_eq!(d, d.transpose());
                    assert!(d.cholesky().is_some(), "D not positive definite at {q:?}");
                    // dD/dt by a central difference along qd.
                    let h = 1e-6;
                    let shift =
                        |s: f64| -> [f64; N] { std::array::from_fn(|i| q[i] + s * h * qd[i]) };
                    let dp =
                        SMatrix::<f64, N, N>::from_fn(|r, c| $m::mass_matrix(&shift(1.0), p)[r][c]);
                    let dm = SMatrix::<f64, N, N>::from_fn(|r, c| {
                        $m::mass_matrix(&shift(-1.0), p)[r][c]
                    });
                    let ddot = (dp - dm) / (2.0 * h);
                    let c = SMatrix::<f64, N, N>::from_fn(|r, cc| {
                        $m::coriolis_matrix(&q, &qd, p)[r][cc]
                    });
                    let s = ddot - 2.0 * c;
                    let asym = (s + s.transpose()).amax();
                    assert!(
                        asym < 1e-6 * d.amax().max(1.0),
                        "dD/dt - 2C not skew: {asym:e}"
                    );
                }
            }

            #[test]
            fn gravity_is_the_gradient_of_the_potential_energy() {
                // V(q) = -sum_i g . (m_i o_i + R_i h_i), from the generated link
                // frames and the first moments h = m * com in frame i.
                let p = &$m::PARAMS;
                let potential = |q: &[f64; N]| -> f64 {
                    let frames = $m::link_frames(q);
                    let mut v = 0.0;
                    for (i, t) in frames.iter().enumerate() {
                        let (h, m) = (
                            &p[flat_index(i, MX)..=flat_index(i, MZ)],
                            p[flat_index(i, M)],
                        );
                        for r in 0..3 {
                            let c = m * t[r][3] + t[r][0] * h[0] + t[r][1] * h[1] + t[r][2] * h[2];
                            v -= $m::GRAVITY[r] * c;
                        }
                    }
                    v
                };
                let mut rng = SplitMix64::new(0xd4);
                for _ in 0..100 {
                    let (q, _, _) = state(&mut rng);
                    let gq = $m::gravity_torques(&q, p);
                    let scale = gq.iter().fold(1.0f64, |m, x| m.max(x.abs()));
                    for i in 0..N {
                        let h = 1e-6;
                        let (mut qp, mut qm) = (q, q);
                        qp[i] += h;
                        qm[i] -= h;
                        let fd = (potential(&qp) - potential(&qm)) / (2.0 * h);
                        assert!(
                            (fd - gq[i]).abs() < 1e-6 * scale,
                            "G[{i}] = {} but dV/dq = {fd}",
                            gq[i]
                        );
                    }
                }
            }

            #[test]
            fn forward_dynamics_inverts_inverse_dynamics() {
                let p = &$m::PARAMS;
                let mut rng = SplitMix64::new(0xd6);
                let mut worst = 0.0f64;
                for _ in 0..STATES {
                    let (q, qd, qdd) = state(&mut rng);
                    let tau = $m::inverse_dynamics(&q, &qd, &qdd, p);
                    worst = worst.max(rel_err(&$m::forward_dynamics(&q, &qd, &tau, p), &qdd));
                }
                assert!(worst < 1e-8, "forward(inverse(qdd)) error {worst:e}");
                // Non-physical parameters (negative masses and inertias): a defined NaN result.
                let bad: [f64; $m::NUM_PARAMS] = std::array::from_fn(|k| -p[k].abs() - 1.0);
                let out = $m::forward_dynamics(&$m::HOME, &[0.0; N], &[0.0; N], &bad);
                assert!(out.iter().all(|x| x.is_nan()), "{out:?}");
                assert!(
                    dhgen_generated::dhgen_runtime::Dynamics::forward_dynamics(
                        &$t,
                        &SVector::from($m::HOME),
                        &SVector::zeros(),
                        &SVector::zeros(),
                        &$t::param_blocks_of(&bad)
                    )
                    .is_none()
                );
            }

            /// The derivatives against a fourth-order central difference (error
            /// O(h^4), h = 4e-4) of the reference model's inverse dynamics and of
            /// its forward dynamics (Cholesky of the reference D), and the
            /// nominal variants against the parametrised ones.
            #[test]
            fn derivatives_match_differences_of_the_reference_model() {
                let chain = $t::reference();
                let blocks = $t::param_blocks();
                let g = Vector3::from($m::GRAVITY);
                let p = &$m::PARAMS;
                let id = |q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]| -> [f64; N] {
                    let (q, qd, qdd) = (SVector::from(*q), SVector::from(*qd), SVector::from(*qdd));
                    reference::inverse_dynamics(&chain, &q, &qd, &qdd, &blocks, &g).into()
                };
                let fd = |q: &[f64; N], qd: &[f64; N], tau: &[f64; N]| -> [f64; N] {
                    let d = reference::mass_matrix(&chain, &SVector::from(*q), &blocks);
                    let bias = SVector::from(id(q, qd, &[0.0; N]));
                    let rhs = SVector::from(*tau) - bias;
                    d.cholesky()
                        .expect("D is positive definite")
                        .solve(&rhs)
                        .into()
                };
                let mut rng = SplitMix64::new(0xde);
                let mut worst = [0.0f64; 5];
                for _ in 0..40 {
                    let (q, mut qd, qdd) = state(&mut rng);
                    // Away from sign(qd)'s jump.
                    for x in &mut qd {
                        if x.abs() < 0.05 {
                            *x += 0.1;
                        }
                    }
                    let tau = $m::inverse_dynamics(&q, &qd, &qdd, p);
                    let (dq, dqd) = $m::inverse_dynamics_derivatives(&q, &qd, &qdd, p);
                    let (fq, fqd, ftau) = $m::forward_dynamics_derivatives(&q, &qd, &tau, p);
                    let cols = |f: &dyn Fn(&[f64; N]) -> [f64; N], x: &[f64; N]| -> [[f64; N]; N] {
                        let c: [[f64; N]; N] = std::array::from_fn(|j| difference(f, x, j));
                        std::array::from_fn(|i| std::array::from_fn(|j| c[j][i]))
                    };
                    let pairs = [
                        (dq, cols(&|x| id(x, &qd, &qdd), &q)),
                        (dqd, cols(&|x| id(&q, x, &qdd), &qd)),
                        (fq, cols(&|x| fd(x, &qd, &tau), &q)),
                        (fqd, cols(&|x| fd(&q, x, &tau), &qd)),
                        (ftau, cols(&|x| fd(&q, &qd, x), &tau)),
                    ];
                    for (k, (got, want)) in pairs.iter().enumerate() {
                        worst[k] = worst[k].max(rel_err(&flat2(got), &flat2(want)));
                    }
                    // The nominal variants fold the same parameters in.
                    let nominal = [
                        (
                            flat2(&dq),
                            flat2(&$m::inverse_dynamics_derivatives_nominal(&q, &qd, &qdd).0),
                        ),
                        (
                            flat2(&dqd),
                            flat2(&$m::inverse_dynamics_derivatives_nominal(&q, &qd, &qdd).1),
                        ),
                        (
                            flat2(&fq),
                            flat2(&$m::forward_dynamics_derivatives_nominal(&q, &qd, &tau).0),
                        ),
                        (flat2(&ftau), flat2(&$m::mass_matrix_inverse_nominal(&q))),
                    ];
                    for (a, b) in &nominal {
                        assert!(rel_err(b, a) < 1e-12, "nominal variant: {b:?} vs {a:?}");
                    }
                }
                assert!(
                    worst.iter().all(|&e| e < 1e-9),
                    "dID/dq, dID/dqd, dFD/dq, dFD/dqd, dFD/dtau against differences: {worst:?}"
                );
            }

            /// D^-1 D = I, and a non-physical parameter vector gives NaN.
            #[test]
            fn mass_matrix_inverse_inverts_the_mass_matrix() {
                let p = &$m::PARAMS;
                let mut rng = SplitMix64::new(0xd7);
                let mut worst = 0.0f64;
                for _ in 0..STATES {
                    let (q, _, _) = state(&mut rng);
                    let (d, inv) = ($m::mass_matrix(&q, p), $m::mass_matrix_inverse(&q, p));
                    for i in 0..N {
                        for j in 0..N {
                            let x: f64 = (0..N).map(|k| inv[i][k] * d[k][j]).sum();
                            let want = if i == j { 1.0 } else { 0.0 };
                            worst = worst.max((x - want).abs());
                        }
                    }
                }
                assert!(worst < 1e-12, "D^-1 D - I: {worst:e}");
                let bad: [f64; $m::NUM_PARAMS] = std::array::from_fn(|k| -p[k].abs() - 1.0);
                let inv = $m::mass_matrix_inverse(&$m::HOME, &bad);
                assert!(inv.iter().flatten().all(|x| x.is_nan()), "{inv:?}");
                let (a, b, c) =
                    $m::forward_dynamics_derivatives(&$m::HOME, &[0.0; N], &[0.0; N], &bad);
                assert!(
                    [a, b, c].iter().flatten().flatten().all(|x| x.is_nan()),
                    "{a:?} {b:?} {c:?}"
                );
            }

            #[test]
            fn trait_matches_module_functions() {
                let r = $t;
                let q = SVector::from($m::HOME);
                let qd = SVector::from([0.3; N]);
                let tau = r.inverse_dynamics(&q, &qd, &qd, &r.params());
                let want = $m::inverse_dynamics(&$m::HOME, &[0.3; N], &[0.3; N], &$m::PARAMS);
                assert_eq!(tau.as_slice(), &want);
            }
        }
    };
}

dhgen_generated::for_each_robot_with_dynamics!(dynamics_tests);

/// `f` at `x` with entry `j` set to `v`.
fn at(f: &dyn Fn(&[f64]) -> Vec<f64>, x: &[f64], j: usize, v: f64) -> Vec<f64> {
    let mut y = x.to_vec();
    y[j] = v;
    f(&y)
}

/// NaN in, NaN out where the output depends on the input: output i depends
/// on argument j when moving argument j moves output i (at either of two
/// random points), and then a NaN there must give a NaN in output i, never a
/// finite number. An output that does not move keeps its value or turns NaN
/// (a dependence that cancels in exact arithmetic, as in sin^2 + cos^2, still
/// carries the NaN through the generated expression).
fn nan_follows_dependence(name: &str, dim: usize, f: &dyn Fn(&[f64]) -> Vec<f64>) {
    let mut rng = SplitMix64::new(0x4e614e);
    let points: Vec<Vec<f64>> = (0..2)
        .map(|_| (0..dim).map(|_| rng.uniform(-1.0, 1.0)).collect())
        .collect();
    for j in 0..dim {
        let depends: Vec<bool> = {
            let mut d = vec![false; f(&points[0]).len()];
            for x in &points {
                let (a, b) = (f(x), at(f, x, j, x[j] + 0.1));
                for (k, flag) in d.iter_mut().enumerate() {
                    *flag |= (a[k] - b[k]).abs() > 1e-12 * (1.0 + a[k].abs());
                }
            }
            d
        };
        let base = f(&points[0]);
        let with_nan = at(f, &points[0], j, f64::NAN);
        for (k, &dep) in depends.iter().enumerate() {
            if dep {
                assert!(
                    with_nan[k].is_nan(),
                    "{name}: output {k} depends on input {j} but is {}",
                    with_nan[k]
                );
            } else {
                assert!(
                    with_nan[k].is_nan() || with_nan[k].to_bits() == base[k].to_bits(),
                    "{name}: output {k} does not depend on input {j} yet changed to {}",
                    with_nan[k]
                );
            }
        }
    }
}

#[test]
fn nan_input_gives_nan_wherever_the_output_depends_on_it() {
    use dhgen_generated::{excavator5, ur5};
    macro_rules! check {
        ($m:ident) => {{
            const N: usize = $m::DOF;
            let arr = |x: &[f64], k: usize| -> [f64; N] { std::array::from_fn(|i| x[k * N + i]) };
            // Coulomb friction alone: the viscous term would hide a sign(NaN) of 0.
            let mut p = $m::PARAMS;
            for i in 0..N {
                p[flat_index(i, FV)] = 0.0;
                p[flat_index(i, FC)] = 3.0;
            }
            let name = stringify!($m);
            nan_follows_dependence(&format!("{name} fk"), N, &|x| flat2(&$m::fk(&arr(x, 0))));
            nan_follows_dependence(&format!("{name} jacobian"), N, &|x| {
                flat2(&$m::jacobian(&arr(x, 0)))
            });
            nan_follows_dependence(&format!("{name} mass_matrix"), N, &|x| {
                flat2(&$m::mass_matrix(&arr(x, 0), &$m::PARAMS))
            });
            nan_follows_dependence(&format!("{name} gravity_torques"), N, &|x| {
                $m::gravity_torques(&arr(x, 0), &$m::PARAMS).to_vec()
            });
            nan_follows_dependence(&format!("{name} friction_torques"), N, &|x| {
                $m::friction_torques(&arr(x, 0), &p).to_vec()
            });
            nan_follows_dependence(&format!("{name} inverse_dynamics"), 3 * N, &|x| {
                $m::inverse_dynamics(&arr(x, 0), &arr(x, 1), &arr(x, 2), &p).to_vec()
            });
            nan_follows_dependence(&format!("{name} forward_dynamics"), 3 * N, &|x| {
                $m::forward_dynamics(&arr(x, 0), &arr(x, 1), &arr(x, 2), &p).to_vec()
            });
            nan_follows_dependence(
                &format!("{name} inverse_dynamics_derivatives"),
                3 * N,
                &|x| {
                    let (a, b) =
                        $m::inverse_dynamics_derivatives(&arr(x, 0), &arr(x, 1), &arr(x, 2), &p);
                    [flat2(&a), flat2(&b)].concat()
                },
            );
            nan_follows_dependence(
                &format!("{name} forward_dynamics_derivatives"),
                3 * N,
                &|x| {
                    let (a, b, c) =
                        $m::forward_dynamics_derivatives(&arr(x, 0), &arr(x, 1), &arr(x, 2), &p);
                    [flat2(&a), flat2(&b), flat2(&c)].concat()
                },
            );
            nan_follows_dependence(&format!("{name} mass_matrix_inverse"), N, &|x| {
                flat2(&$m::mass_matrix_inverse(&arr(x, 0), &p))
            });
            nan_follows_dependence(&format!("{name} regressor"), 3 * N, &|x| {
                flat2(&$m::regressor(&arr(x, 0), &arr(x, 1), &arr(x, 2)))
            });
        }};
    }
    check!(excavator5);
    check!(ur5);
}
