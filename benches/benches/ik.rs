//! Inverse kinematics: dhgen's closed form (all branches) for ur5, the
//! five-joint excavator, puma560 and rx90 (spherical wrist; rx90 in modified
//! DH), the general subproblem decomposition (stanford_rtb, shoulder6), the
//! positioning arms (pan_tilt, two joints; elbow3, oblique3), a SCARA, a five-joint
//! arm with a pitch-roll wrist (wrist5), the
//! seven-joint arms with a free joint (iiwa14, panda), the general 6R
//! solver (general6r, jaco2, crx_type) against k's numeric solver on the
//! same general arm, rs-opw-kinematics'
//! analytic solver on a comparable
//! 6R arm (its ABB IRB 2400 parameters: a spherical wrist, which OPW covers),
//! and numeric IK from a near and a far seed against k's JacobianIkSolver on
//! a k chain built from the same UR5 DH table, with the same tolerance; and
//! 256 random targets per arm for the solvers whose cost varies with the
//! target.
//!
//! The same arm on both sides, too: robots/irb2400.yaml is rs-opw's IRB
//! 2400 written as a DH table (fk checked equal before timing).
//!
//! `cargo bench -p dhgen-benches --bench ik`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dhgen_benches::IterKept;
use dhgen_generated::{
    crx_type, elbow3, excavator5, general6r, iiwa14, irb2400, jaco2, oblique3, pan_tilt, panda,
    parallel_offset6, puma560, rx90, scara, shoulder6, stanford_rtb, ur5, ur10e_calibrated,
    wrist_general6, wrist5,
};
use k::nalgebra as kna;
use rs_opw_kinematics::kinematic_traits::Kinematics;

fn iso(t: &[[f64; 4]; 4]) -> kna::Isometry3<f64> {
    let m = kna::Matrix3::from_fn(|r, c| t[r][c]);
    let rot = kna::UnitQuaternion::from_rotation_matrix(&kna::Rotation3::from_matrix_unchecked(m));
    kna::Isometry3::from_parts(kna::Translation3::new(t[0][3], t[1][3], t[2][3]), rot)
}

/// rs-opw's pose as a row-major 4x4 matrix (rotation from its unit quaternion).
fn opw_matrix(p: &rs_opw_kinematics::kinematic_traits::Pose) -> [[f64; 4]; 4] {
    let (x, y, z, w) = (p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w);
    let t = p.translation;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
            t.x,
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
            t.y,
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
            t.z,
        ],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// The same arm on both sides: dhgen's irb2400 (robots/irb2400.yaml, the OPW
/// parameters as a DH table) against rs-opw's `irb2400_10`, forward and
/// inverse kinematics, after checking that their forward kinematics agree.
fn same_arm(c: &mut Criterion) {
    let opw = rs_opw_kinematics::kinematics_impl::OPWKinematics::new(
        rs_opw_kinematics::parameters::opw_kinematics::Parameters::irb2400_10(),
    );
    let mut rng = dhgen_runtime::SplitMix64::new(2400);
    for _ in 0..100 {
        let q: [f64; 6] = rng.array(-3.0, 3.0);
        let (a, b) = (irb2400::fk(&q), opw_matrix(&opw.forward(&q)));
        let err = (0..3)
            .flat_map(|r| (0..4).map(move |k| (r, k)))
            .map(|(r, k)| (a[r][k] - b[r][k]).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-12, "dhgen and rs-opw disagree by {err:e} at {q:?}");
    }
    let q = [0.4, 0.6, -0.3, 0.5, 0.7, 0.9];
    let target = irb2400::fk(&q);
    let pose = opw.forward(&q);
    assert_eq!(irb2400::ik(&target).len(), 8);
    assert_eq!(opw.inverse(&pose).len(), 8);
    let mut g = c.benchmark_group("irb2400");
    g.bench_function("fk/dhgen", |b| b.iter_kept(|| irb2400::fk(black_box(&q))));
    g.bench_function("fk/rs_opw", |b| b.iter_kept(|| opw.forward(black_box(&q))));
    g.bench_function("ik_all_branches/dhgen", |b| {
        b.iter_kept(|| irb2400::ik(black_box(&target)))
    });
    g.bench_function("ik_all_branches/rs_opw", |b| {
        b.iter_kept(|| opw.inverse(black_box(&pose)))
    });
    // 256 different targets per iteration (random configurations within the
    // limits), so that no branch is learnt from one repeated pose.
    let qs: Vec<[f64; 6]> = (0..256)
        .map(|_| rng.within(&irb2400::LIMITS, 3.0))
        .collect();
    let targets: Vec<_> = qs.iter().map(irb2400::fk).collect();
    let poses: Vec<_> = qs.iter().map(|q| opw.forward(q)).collect();
    g.bench_function("ik_256_targets/dhgen", |b| {
        b.iter_kept(|| {
            black_box(&targets)
                .iter()
                .map(|t| irb2400::ik(t).len())
                .sum::<usize>()
        })
    });
    g.bench_function("ik_256_targets/rs_opw", |b| {
        b.iter_kept(|| {
            black_box(&poses)
                .iter()
                .map(|p| opw.inverse(p).len())
                .sum::<usize>()
        })
    });
    g.finish();
}

fn closed_form(c: &mut Criterion) {
    let q = [0.4, -1.1, 1.3, 0.5, 0.7, 0.9];
    let target = ur5::fk(&q);
    assert_eq!(ur5::ik(&target).len(), 8);
    let q5 = [0.3, -0.9, 1.2, 0.4, 0.6];
    let target5 = excavator5::fk(&q5);
    assert!(!excavator5::ik(&target5).is_empty());
    let opw = rs_opw_kinematics::kinematics_impl::OPWKinematics::new(
        rs_opw_kinematics::parameters::opw_kinematics::Parameters::irb2400_10(),
    );
    let pose = opw.forward(&q);
    assert!(!opw.inverse(&pose).is_empty());
    let mut g = c.benchmark_group("ik/closed_form_all_branches");
    g.bench_function("dhgen_ur5", |b| b.iter_kept(|| ur5::ik(black_box(&target))));
    g.bench_function("dhgen_excavator5", |b| {
        b.iter_kept(|| excavator5::ik(black_box(&target5)))
    });
    let qp = [0.4, 0.6, -0.3, 0.5, 0.7, 0.9];
    let target_p = puma560::fk(&qp);
    assert_eq!(puma560::ik(&target_p).len(), 8);
    g.bench_function("dhgen_puma560", |b| {
        b.iter_kept(|| puma560::ik(black_box(&target_p)))
    });
    // The RX-90 is described in modified DH: the same solver behind a rewriting.
    let qr = [0.4, 0.6, -0.3, 0.5, 0.7, 0.9];
    let target_r = rx90::fk(&qr);
    assert_eq!(rx90::ik(&target_r).len(), 8);
    g.bench_function("dhgen_rx90", |b| {
        b.iter_kept(|| rx90::ik(black_box(&target_r)))
    });
    // The general decomposition (three axes meeting, product of exponentials):
    // Robotics Toolbox's Stanford arm (prismatic joint 3 with an offset) and a
    // spherical shoulder (solved on the reversed chain).
    let qs = [0.4, 0.6, 0.7, 0.5, 0.7, 0.9];
    let target_s = stanford_rtb::fk(&qs);
    assert_eq!(stanford_rtb::ik(&target_s).len(), 8);
    g.bench_function("dhgen_stanford_rtb", |b| {
        b.iter_kept(|| stanford_rtb::ik(black_box(&target_s)))
    });
    let target_h = shoulder6::fk(&qp);
    assert_eq!(shoulder6::ik(&target_h).len(), 8);
    g.bench_function("dhgen_shoulder6", |b| {
        b.iter_kept(|| shoulder6::ik(black_box(&target_h)))
    });
    // Every branch of one target, checked non-empty before timing.
    macro_rules! bench_ik {
        ($m:ident, $q:expr) => {{
            let target = $m::fk(&$q);
            assert!(!$m::ik(&target).is_empty());
            g.bench_function(concat!("dhgen_", stringify!($m)), |b| {
                b.iter_kept(|| $m::ik(black_box(&target)))
            });
        }};
    }
    // The quartic splits: a spherical wrist on an oblique arm (axes 1-3 in
    // general position) and three parallel axes with an offset wrist.
    bench_ik!(wrist_general6, qp);
    bench_ik!(parallel_offset6, q);
    // Three-joint positioning arms (the tool origin placed; the position
    // split of the spherical-wrist solver): parallel axes 2-3, and oblique
    // axes (the quartic).
    bench_ik!(elbow3, [0.3, -0.8, 1.2]);
    // A pan-tilt head (two joints, the tool origin placed on its surface).
    bench_ik!(pan_tilt, [0.4, -0.3]);
    bench_ik!(oblique3, [0.3, -0.8, 1.2]);
    // A SCARA (four joints, the tool origin on axis 4): the position split
    // for joints 1-3, joint 4 by SP1.
    bench_ik!(scara, [0.3, 0.5, 0.1, 0.2]);
    // Five joints with a pitch-roll wrist: the six-joint solver with a
    // virtual sixth axis held at 0.
    bench_ik!(wrist5, [0.3, 0.5, -0.4, 0.6, 0.2]);
    // A calibrated UR10e: the nominal UR closed form, every branch polished
    // by Newton's method on the real table.
    let target_c = ur10e_calibrated::fk(&q);
    assert_eq!(ur10e_calibrated::ik(&target_c).len(), 8);
    g.bench_function("dhgen_ur10e_calibrated", |b| {
        b.iter_kept(|| ur10e_calibrated::ik(black_box(&target_c)))
    });
    g.bench_function("rs_opw_irb2400", |b| {
        b.iter_kept(|| opw.inverse(black_box(&pose)))
    });
    g.finish();
}

/// Seven joints: every solution with the free joint held (iiwa 14: joint 3;
/// Panda: joint 7), the six-joint table built per call.
fn free_joint(c: &mut Criterion) {
    let qi = [0.3, 0.6, -0.4, -1.1, 0.5, 0.8, 0.2];
    let target_i = iiwa14::fk(&qi);
    assert_eq!(
        iiwa14::ik_free(&target_i, qi[iiwa14::IK_FREE_JOINT]).len(),
        8
    );
    let qp = [0.3, -0.5, 0.2, -2.0, 0.4, 1.6, 0.7];
    let target_p = panda::fk(&qp);
    assert!(!panda::ik_free(&target_p, qp[panda::IK_FREE_JOINT]).is_empty());
    let mut g = c.benchmark_group("ik/free_joint_all_branches");
    g.bench_function("dhgen_iiwa14", |b| {
        b.iter_kept(|| iiwa14::ik_free(black_box(&target_i), black_box(qi[2])))
    });
    g.bench_function("dhgen_panda", |b| {
        b.iter_kept(|| panda::ik_free(black_box(&target_p), black_box(qp[6])))
    });
    g.finish();
}

fn numeric(c: &mut Criterion) {
    let q = [0.4, -1.1, 1.3, 0.5, 0.7, 0.9];
    let target = ur5::fk(&q);
    let near = q.map(|x| x + 0.05);
    // Far: about 1 rad from the solution on every joint, away from singular
    // poses (k's solver fails at the UR5's home, where the Jacobian is singular).
    let far = [-0.6, -2.1, 0.3, -0.5, 1.7, -0.1];
    let chain = dhgen_benches::ur5_k_chain();
    // The k chain is the same arm: same pose at q.
    chain.set_joint_positions(&q).unwrap();
    let kt = chain.end_transform();
    assert!(
        (kt.translation.vector - kna::Vector3::new(target[0][3], target[1][3], target[2][3]))
            .norm()
            < 1e-12
    );
    // Tolerances: dhgen stops below 1e-10 on the 6-vector (m, rad); k gets
    // 1e-10 m and 1e-10 rad, and as many iterations as one dhgen attempt.
    let solver = k::JacobianIkSolver::new(1e-10, 1e-10, 0.5, 100);
    let goal = iso(&target);
    use k::InverseKinematicsSolver;
    chain.set_joint_positions(&near).unwrap();
    solver
        .solve(&chain, &goal)
        .expect("k converges from the near seed");
    assert!(ur5::ik_numeric(&target, &near).is_ok() && ur5::ik_numeric(&target, &far).is_ok());
    chain.set_joint_positions(&far).unwrap();
    solver
        .solve(&chain, &goal)
        .expect("k converges from the far seed");
    let mut g = c.benchmark_group("ik/numeric_ur5");
    g.bench_function("dhgen_near_seed", |b| {
        b.iter_kept(|| ur5::ik_numeric(black_box(&target), black_box(&near)))
    });
    g.bench_function("dhgen_far_seed", |b| {
        b.iter_kept(|| ur5::ik_numeric(black_box(&target), black_box(&far)))
    });
    g.bench_function("k_near_seed", |b| {
        b.iter_kept(|| {
            chain.set_joint_positions_unchecked(&near);
            solver.solve(&chain, black_box(&goal))
        })
    });
    g.bench_function("k_far_seed", |b| {
        b.iter_kept(|| {
            chain.set_joint_positions_unchecked(&far);
            solver.solve(&chain, black_box(&goal))
        })
    });
    g.finish();
}

/// General six-joint arms (Raghavan-Roth elimination, every real solution,
/// polished): a 6R table with no structure, RTB's Jaco 2 (curved wrist) and a
/// CRX-type offset wrist; against k's numeric solver (one solution, from a
/// seed 0.05 rad away) on the same general arm.
fn general(c: &mut Criterion) {
    let q = [0.4, -1.1, 1.3, 0.5, 0.7, 0.9];
    let target = general6r::fk(&q);
    let sols = general6r::ik(&target);
    let close = |s: &[f64; 6], q: &[f64; 6]| {
        s.iter().zip(q).all(|(a, b)| {
            let d = (a - b).rem_euclid(2.0 * std::f64::consts::PI);
            d.min(2.0 * std::f64::consts::PI - d) < 1e-9
        })
    };
    assert!(sols.as_slice().iter().any(|s| close(s, &q)));
    let target_j = jaco2::fk(&q);
    assert!(jaco2::ik(&target_j).as_slice().iter().any(|s| close(s, &q)));
    let target_c = crx_type::fk(&q);
    assert!(
        crx_type::ik(&target_c)
            .as_slice()
            .iter()
            .any(|s| close(s, &q))
    );
    // k on the same table: the same pose at q, and its answer among ours.
    let chain = dhgen_benches::k_chain(&general6r::DH);
    chain.set_joint_positions(&q).unwrap();
    let kt = chain.end_transform();
    assert!(
        (kt.translation.vector - kna::Vector3::new(target[0][3], target[1][3], target[2][3]))
            .norm()
            < 1e-12
    );
    let solver = k::JacobianIkSolver::new(1e-10, 1e-10, 0.5, 100);
    let goal = iso(&target);
    let near = q.map(|x| x + 0.05);
    use k::InverseKinematicsSolver;
    chain.set_joint_positions(&near).unwrap();
    solver
        .solve(&chain, &goal)
        .expect("k converges from the near seed");
    let kq: Vec<f64> = chain.joint_positions();
    assert!(
        close(&std::array::from_fn(|i| kq[i]), &q)
            || kq.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6)
    );
    let mut g = c.benchmark_group("ik/general_6r_all_solutions");
    g.bench_function("dhgen_general6r", |b| {
        b.iter_kept(|| general6r::ik(black_box(&target)))
    });
    g.bench_function("dhgen_jaco2", |b| {
        b.iter_kept(|| jaco2::ik(black_box(&target_j)))
    });
    g.bench_function("dhgen_crx_type", |b| {
        b.iter_kept(|| crx_type::ik(black_box(&target_c)))
    });
    g.bench_function("k_general6r_near_seed", |b| {
        b.iter_kept(|| {
            chain.set_joint_positions_unchecked(&near);
            solver.solve(&chain, black_box(&goal))
        })
    });
    g.finish();
}

/// 256 random configurations within the limits per arm, every solution of
/// each target: the average over targets of every kind, for the solvers
/// whose cost depends on the target (the calibrated arm runs the general
/// solver too where its nominal set is in doubt, near the nominal
/// structure's singularities; the quartic splits find 0 to 4 roots; the
/// general solver's cost grows with the valleys of its determinant).
fn random_targets(c: &mut Criterion) {
    let mut g = c.benchmark_group("ik/random_targets_256");
    macro_rules! bench_targets {
        ($m:ident) => {{
            let mut rng = dhgen_runtime::SplitMix64::new(256);
            let targets: Vec<[[f64; 4]; 4]> = (0..256)
                .map(|_| $m::fk(&rng.within(&$m::LIMITS, std::f64::consts::PI)))
                .collect();
            // Every target was reached by a configuration: a solution each.
            assert!(targets.iter().all(|t| !$m::ik(t).is_empty()));
            g.bench_function(concat!("dhgen_", stringify!($m)), |b| {
                b.iter_kept(|| {
                    black_box(&targets)
                        .iter()
                        .map(|t| $m::ik(t).len())
                        .sum::<usize>()
                })
            });
        }};
    }
    bench_targets!(ur5);
    bench_targets!(wrist_general6);
    bench_targets!(ur10e_calibrated);
    bench_targets!(general6r);
    bench_targets!(jaco2);
    bench_targets!(crx_type);
    g.finish();
}

criterion_group!(
    benches,
    same_arm,
    closed_form,
    free_joint,
    general,
    numeric,
    random_targets
);
criterion_main!(benches);
