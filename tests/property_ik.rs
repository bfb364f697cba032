//! Property tests of the closed-form families: random robots of the UR type
//! (6R), of the paper's five-joint type, of the spherical-wrist types (PUMA
//! RRR and Stanford RRP) and planar chains, any dimensions, any alpha signs,
//! any joint offsets, in standard DH and rewritten in modified DH with a
//! random base twist and offset, are recognised from their DH table, and the
//! closed-form solver (the same dhgen-kernels code generated modules call)
//! round-trips random configurations through the reference model's fk.

mod common;

use dhgen_codegen::description::{Actuator, Convention, DhRow, Joint, JointKind, Robot};
use dhgen_codegen::ik::{Family, Solver, recognise};
use dhgen_runtime::DhChain;
use dhgen_runtime::ik::{
    IK_GENERAL_SOLUTIONS, IkGeneralTable, IkSolutionSet, ik_calibrated, ik_free, ik_general,
    ik_general_polish, ik_pieper, ik_pieper_five, ik_pieper_position, ik_pieper_position_roll,
    ik_planar, ik_three_parallel, ik_two_joint, ik_ur, ik_wrist,
};
use dhgen_runtime::nalgebra::SVector;
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

fn robot(n: usize, lengths: &[f64], signs: [bool; 3], offsets: &[f64], tool_d: f64) -> Robot {
    let sign = |b: bool| if b { FRAC_PI_2 } else { -FRAC_PI_2 };
    // Row 6's a and alpha are free (they move into the tool frame).
    let alpha = [
        sign(signs[0]),
        0.0,
        0.0,
        sign(signs[1]),
        sign(signs[2]),
        offsets[0] - offsets[1],
    ];
    let a = [
        0.0,
        lengths[0],
        lengths[1],
        0.0,
        0.0,
        lengths[2] - lengths[3],
    ];
    let d = [
        lengths[2], lengths[3], lengths[4], lengths[5], lengths[6], lengths[7],
    ];
    Robot {
        name: "random".into(),
        description: String::new(),
        convention: Convention::Standard,
        gravity: [0.0, 0.0, -9.81],
        joints: (0..n)
            .map(|i| Joint {
                name: format!("j{i}"),
                kind: JointKind::Revolute,
                dh: DhRow {
                    alpha: alpha[i],
                    a: a[i],
                    d: d[i],
                    theta: offsets[i],
                },
                home: 0.0,
                limits: None,
                inertia: None,
                actuator: Actuator::default(),
            })
            .collect(),
        tool: Some(DhRow {
            alpha: 0.0,
            a: 0.0,
            d: tool_d,
            theta: offsets[5],
        }),
        payload: None,
    }
}

/// A revolute robot in standard DH with the rows `(alpha, a, d, offsets)`
/// and the tool row `Rz(offsets[5]) Tz(tool_d)`.
fn dh_robot(alpha: &[f64], a: &[f64], d: &[f64], offsets: &[f64], tool_d: f64) -> Robot {
    let mut r = robot(6, &[0.0; 8], [true; 3], &[0.0; 6], 0.0);
    let template = r.joints[0].clone();
    r.joints = (0..alpha.len())
        .map(|i| Joint {
            name: format!("j{i}"),
            dh: DhRow {
                alpha: alpha[i],
                a: a[i],
                d: d[i],
                theta: offsets[i],
            },
            ..template.clone()
        })
        .collect();
    r.tool = Some(DhRow {
        alpha: 0.0,
        a: 0.0,
        d: tool_d,
        theta: offsets[5],
    });
    r
}

/// The reference model of `r`, straight from its description (any
/// convention, any joint kinds): independent of the IK tables.
fn chain_of<const N: usize>(r: &Robot) -> DhChain<N> {
    let rows = std::array::from_fn(|i| {
        let j = r.joints[i].dh;
        [j.alpha, j.a, j.d, j.theta]
    });
    let prismatic = std::array::from_fn(|i| r.joints[i].kind == JointKind::Prismatic);
    let t = r.tool.unwrap_or(DhRow {
        alpha: 0.0,
        a: 0.0,
        d: 0.0,
        theta: 0.0,
    });
    DhChain::<N>::new(
        r.convention == Convention::Modified,
        rows,
        prismatic,
        [t.alpha, t.a, t.d, t.theta],
    )
}

/// The same robot in modified DH (Craig), its chain behind a fixed
/// `Rx(alpha0) Tx(a0)`: row i holds alpha_{i-1}, a_{i-1}, d_i, theta_i, the
/// tool row alpha_n, a_n and the standard tool's d and theta. Standard rows
/// regroup into modified ones exactly when the tool row has a = alpha = 0
/// (`Rz Tz Tx Rx` per row, `Tx Rx` carried forward).
fn to_modified(r: &Robot, alpha0: f64, a0: f64) -> Robot {
    let tool = r.tool.expect("a tool row");
    assert!(tool.a == 0.0 && tool.alpha == 0.0);
    let mut m = r.clone();
    m.convention = Convention::Modified;
    let (mut alpha, mut a) = (alpha0, a0);
    for j in &mut m.joints {
        let (next_alpha, next_a) = (j.dh.alpha, j.dh.a);
        j.dh.alpha = alpha;
        j.dh.a = a;
        (alpha, a) = (next_alpha, next_a);
    }
    m.tool = Some(DhRow { alpha, a, ..tool });
    m
}

/// Near a singular configuration: the geometric Jacobian's smallest singular
/// value below 1e-5 (m or rad per unit of joint motion). There the pose pins
/// q down only to about 1e-16 / sigma_min, and a round trip to 1e-7 cannot be
/// asked for (the shoulder of a Stanford arm whose extension is 5e-5 m, for one).
fn near_singular<const N: usize>(chain: &DhChain<N>, q: &[f64; N]) -> bool {
    let j = chain.jacobian(&SVector::from(*q));
    let jtj = j.transpose() * j;
    // J^T J padded to 6 x 6 with ones: its smallest eigenvalue is sigma_min^2.
    let m = dhgen_runtime::nalgebra::Matrix6::<f64>::from_fn(|r, c| match (r < N, c < N) {
        (true, true) => jtj[(r, c)],
        _ => f64::from(u8::from(r == c)),
    });
    m.symmetric_eigen().eigenvalues.min() < 1e-10
}

/// True when one of `sols` equals `q` (1e-7), revolute joints up to whole turns.
fn contains<const N: usize>(r: &Robot, sols: &[[f64; N]], q: &[f64; N]) -> bool {
    let diff = |i: usize, d: f64| {
        if r.joints[i].kind == JointKind::Prismatic {
            return d.abs();
        }
        let d = d.rem_euclid(2.0 * std::f64::consts::PI);
        d.min(2.0 * std::f64::consts::PI - d)
    };
    sols.iter()
        .any(|s| (0..N).all(|i| diff(i, s[i] - q[i]) < 1e-7))
}

fn round_trip<const N: usize>(r: &Robot, q: &[f64]) -> Result<(), String> {
    let (family, solver) = recognise(r).map_err(|e| format!("not recognised: {e}"))?;
    let want = if N == 6 {
        Family::UrType
    } else {
        Family::PaperFiveJoint
    };
    let Solver::Ur(t) = solver else {
        return Err(format!("{family:?}"));
    };
    if family != want {
        return Err(format!("{family:?}"));
    }
    let chain = chain_of::<N>(r);
    let qv = SVector::<f64, N>::from_fn(|i, _| q[i]);
    let m = chain.fk(&qv);
    let target: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let sols = ik_ur::<N>(&t, &[[f64::NEG_INFINITY, f64::INFINITY]; N], &target);
    let cols = if N == 6 { 0..4 } else { 2..4 };
    for s in sols.as_slice() {
        let f = chain.fk(&SVector::from(*s));
        for row in 0..3 {
            for c in cols.clone() {
                if (f[(row, c)] - m[(row, c)]).abs() > 1e-9 {
                    return Err(format!("solution {s:?} off at ({row},{c})"));
                }
            }
        }
    }
    let qa: [f64; N] = std::array::from_fn(|i| q[i]);
    let near_singular = q[4].sin().abs() < 1e-6
        || q[2].sin().abs() < 1e-6
        || near_singular(&chain, &qa)
        || (N == 5 && near_singular_5d(&chain, &qa));
    if !near_singular
        && !contains(
            r,
            sols.as_slice(),
            &std::array::from_fn::<f64, N, _>(|i| q[i]),
        )
    {
        return Err(format!("q = {q:?} not among {:?}", sols.as_slice()));
    }
    Ok(())
}

/// A five-joint arm near a singular configuration of its 5-D target (the
/// tool point and the tool axis): the smallest singular value of the
/// position rows and the two angular rows square to the tool axis below
/// 1e-5.
fn near_singular_5d<const N: usize>(chain: &DhChain<N>, q: &[f64; N]) -> bool {
    let qv = SVector::from(*q);
    let j = chain.jacobian(&qv);
    let z = chain.fk(&qv).fixed_view::<3, 1>(0, 2).into_owned();
    let x = z.cross(&dhgen_runtime::nalgebra::Vector3::x());
    let x = if x.norm() > 0.1 {
        x
    } else {
        z.cross(&dhgen_runtime::nalgebra::Vector3::y())
    }
    .normalize();
    let y = z.cross(&x);
    let w = j.fixed_view::<3, N>(3, 0).into_owned();
    let mut j5 = dhgen_runtime::nalgebra::DMatrix::<f64>::zeros(5, N);
    j5.view_mut((0, 0), (3, N))
        .copy_from(&j.fixed_view::<3, N>(0, 0));
    j5.row_mut(3).copy_from(&(x.transpose() * w).row(0));
    j5.row_mut(4).copy_from(&(y.transpose() * w).row(0));
    j5.singular_values().min() < 1e-5
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_robots_of_each_family_round_trip(
        six in any::<bool>(),
        lengths in prop::collection::vec(prop_oneof![0.05f64..1.0, -1.0f64..-0.05], 8),
        signs in any::<[bool; 3]>(),
        offsets in prop::collection::vec(prop_oneof![(-2i32..=2).prop_map(|k| f64::from(k) * FRAC_PI_2), -3.0f64..3.0], 6),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
        base in (-3.0f64..3.0, -0.5f64..0.5),
    ) {
        let n = if six { 6 } else { 5 };
        let standard = robot(n, &lengths, signs, &offsets, lengths[7]);
        let modified = to_modified(&standard, base.0, base.1);
        for r in [&standard, &modified] {
            for q in &qs {
                let res = by_dof!(n, round_trip(r, q));
                prop_assert!(res.is_ok(), "{:?}: {}", r.convention, res.unwrap_err());
            }
        }
    }
}

/// A six-joint revolute table off every structure goes to the general
/// solver; the other failures are reported with a reason.
#[test]
fn other_geometries_get_the_general_solver_or_a_reason() {
    let lengths = [0.4, 0.3, 0.1, 0.0, 0.0, 0.1, 0.1, 0.1];
    let mut r = robot(6, &lengths, [true, true, false], &[0.0; 6], 0.1);
    r.joints[1].dh.alpha = 0.3;
    let (family, _) = recognise(&r).unwrap();
    assert!(matches!(family, Family::General { .. }), "{family:?}");
    let mut p = planar_robot(3, &[0.3, 0.2, 0.1], &[0.0; 3], (0.0, 0.0, 0.0));
    p.convention = Convention::Modified;
    p.joints[0].dh.a = 0.2;
    assert!(recognise(&p).unwrap_err().contains("base transform"));
    r.joints[1].kind = JointKind::Prismatic;
    let why = recognise(&r).unwrap_err();
    assert!(
        why.contains("revolute") && why.contains("parallel"),
        "{why}"
    );
}

/// A planar chain of `n` joints with random lengths, offsets and tool row.
fn planar_robot(n: usize, a: &[f64], offsets: &[f64], tool: (f64, f64, f64)) -> Robot {
    Robot {
        name: "planar".into(),
        description: String::new(),
        convention: Convention::Standard,
        gravity: [0.0, -9.81, 0.0],
        joints: (0..n)
            .map(|i| Joint {
                name: format!("j{i}"),
                kind: JointKind::Revolute,
                dh: DhRow {
                    alpha: 0.0,
                    a: a[i],
                    d: 0.1 * i as f64,
                    theta: offsets[i],
                },
                home: 0.0,
                limits: None,
                inertia: None,
                actuator: Actuator::default(),
            })
            .collect(),
        tool: Some(DhRow {
            alpha: 0.0,
            a: tool.0,
            d: tool.1,
            theta: tool.2,
        }),
        payload: None,
    }
}

fn planar_round_trip<const N: usize>(r: &Robot, q: &[f64]) -> Result<(), String> {
    let (family, solver) = recognise(r).map_err(|e| format!("not recognised: {e}"))?;
    let Solver::Planar(p) = solver else {
        return Err(format!("{family:?}"));
    };
    let chain = chain_of::<N>(r);
    let fk = |q: &[f64; N]| {
        let m = chain.fk(&SVector::from(*q));
        std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
    };
    let qa: [f64; N] = std::array::from_fn(|i| q[i]);
    let target = fk(&qa);
    let sols = ik_planar::<N>(&p, &[[f64::NEG_INFINITY, f64::INFINITY]; N], fk, &target);
    let near_singular = q[1].sin().abs() < 1e-6;
    if !near_singular && !contains(r, sols.as_slice(), &qa) {
        return Err(format!("q = {q:?} not among {:?}", sols.as_slice()));
    }
    if N == 3 && !near_singular && sols.len() != 2 {
        return Err(format!("3R should have 2 branches, got {}", sols.len()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_planar_chains_round_trip(
        three in any::<bool>(),
        a in prop::collection::vec(prop_oneof![0.1f64..1.5, -1.5f64..-0.1], 3),
        offsets in prop::collection::vec(-3.0f64..3.0, 3),
        tool in (-0.5f64..0.5, -0.3f64..0.3, -3.0f64..3.0),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 3), 20),
    ) {
        let n = if three { 3 } else { 2 };
        let r = planar_robot(n, &a, &offsets, tool);
        for q in &qs {
            let res = by_dof!(n, planar_round_trip(&r, q));
            prop_assert!(res.is_ok(), "{}", res.unwrap_err());
        }
    }
}

/// A spherical-wrist arm with random lengths, offsets and twist signs: PUMA
/// type (RRR), or Stanford type (RRP: joint 3 slides along z2) when
/// `stanford`. The shoulder offset a1 and row 6's a and alpha are random too;
/// a1 is 0 in about half the cases (the PUMA arm's mirrored second theta1
/// root).
fn wrist_robot(lengths: &[f64], signs: [bool; 4], offsets: &[f64], stanford: bool) -> Robot {
    let sign = |b: bool| if b { FRAC_PI_2 } else { -FRAC_PI_2 };
    let a1 = if lengths[4] < 0.0 {
        0.0
    } else {
        lengths[2] - lengths[4]
    };
    let (alpha, a) = if stanford {
        (
            [
                sign(signs[0]),
                sign(signs[1]),
                0.0,
                sign(signs[2]),
                sign(signs[3]),
                offsets[1],
            ],
            [a1, 0.0, 0.0, 0.0, 0.0, lengths[1]],
        )
    } else {
        (
            [
                sign(signs[0]),
                0.0,
                sign(signs[1]),
                sign(signs[2]),
                sign(signs[3]),
                offsets[1],
            ],
            [a1, lengths[0], lengths[1], 0.0, 0.0, lengths[0]],
        )
    };
    let d = [
        lengths[2], lengths[3], lengths[4], lengths[5], 0.0, lengths[6],
    ];
    let mut r = dh_robot(&alpha, &a, &d, offsets, 0.1);
    if stanford {
        r.joints[2].kind = JointKind::Prismatic;
    }
    r
}

fn wrist_round_trip(r: &Robot, q: &[f64]) -> Result<(), String> {
    let (family, solver) = recognise(r).map_err(|e| format!("not recognised: {e}"))?;
    let Solver::Wrist(w) = solver else {
        return Err(format!("{family:?}"));
    };
    let stanford = r.joints[2].kind == JointKind::Prismatic;
    let want = if stanford {
        Family::StanfordWrist
    } else {
        Family::SphericalWrist
    };
    if family != want {
        return Err(format!("{family:?}"));
    }
    let chain = chain_of::<6>(r);
    let qa: [f64; 6] = std::array::from_fn(|i| q[i]);
    let m = chain.fk(&SVector::from(qa));
    let target: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let sols = ik_wrist(&w, &[[f64::NEG_INFINITY, f64::INFINITY]; 6], &target);
    for s in sols.as_slice() {
        let f = chain.fk(&SVector::from(*s));
        if (f - m).amax() > 1e-9 {
            return Err(format!("solution {s:?} off by {:e}", (f - m).amax()));
        }
    }
    // Singular: the wrist (sin theta5 = 0) and, Stanford type, the wrist centre
    // on the axis of joint 2 (extension q3 + d3 + d4 = 0).
    let extension = q[2] + w.d[2] + w.d[3];
    let near = q[4].sin().abs() < 1e-6
        || (stanford && extension.abs() < 1e-6)
        || near_singular(&chain, &qa);
    if !near && !contains(r, sols.as_slice(), &qa) {
        return Err(format!("q = {q:?} not among {:?}", sols.as_slice()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_spherical_wrist_arms_round_trip(
        stanford in any::<bool>(),
        lengths in prop::collection::vec(prop_oneof![0.05f64..1.0, -1.0f64..-0.05], 7),
        signs in any::<[bool; 4]>(),
        offsets in prop::collection::vec(prop_oneof![(-2i32..=2).prop_map(|k| f64::from(k) * FRAC_PI_2), -3.0f64..3.0], 6),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
        base in (-3.0f64..3.0, -0.5f64..0.5),
    ) {
        let standard = wrist_robot(&lengths, signs, &offsets, stanford);
        let modified = to_modified(&standard, base.0, base.1);
        for r in [&standard, &modified] {
            for q in &qs {
                let res = wrist_round_trip(r, q);
                prop_assert!(res.is_ok(), "{:?}: {}", r.convention, res.unwrap_err());
            }
        }
    }
}

/// A six-joint arm with three consecutive axes meeting in a point and
/// otherwise random geometry (twists anywhere in (0.3, 2.8) rad either way,
/// random lengths and offsets), in standard DH. At the wrist (`shoulder`
/// false): a4 = a5 = d5 = 0, and `kind` relates the first three axes: 0 axes
/// 2 and 3 parallel (alpha2 = 0), 1 axes 1 and 2 meeting (a1 = 0), 2 axes 1
/// and 2 parallel (alpha1 = 0), 3 axes 2 and 3 meeting (a2 = 0), 4 as 1 with
/// joint 3 prismatic, 5 no relation (the general position problem). At the
/// shoulder: a1 = a2 = d2 = 0, and `kind` relates the last three the same
/// way, mirrored.
fn pieper_robot(
    kind: u8,
    twists: &[f64],
    lengths: &[f64],
    offsets: &[f64],
    shoulder: bool,
) -> Robot {
    let mut alpha: [f64; 6] = std::array::from_fn(|i| twists[i]);
    let mut a: [f64; 6] = std::array::from_fn(|i| lengths[i]);
    let mut d: [f64; 6] = std::array::from_fn(|i| lengths[i + 2]);
    if shoulder {
        (a[0], a[1], d[1]) = (0.0, 0.0, 0.0);
        match kind {
            0 => alpha[3] = 0.0,
            2 => alpha[4] = 0.0,
            3 => a[3] = 0.0,
            5 => {}
            _ => a[4] = 0.0,
        }
    } else {
        (a[3], a[4], d[4]) = (0.0, 0.0, 0.0);
        match kind {
            0 => alpha[1] = 0.0,
            2 => alpha[0] = 0.0,
            3 => a[1] = 0.0,
            5 => {}
            _ => a[0] = 0.0,
        }
    }
    let mut r = dh_robot(&alpha, &a, &d, offsets, lengths[7]);
    if kind == 4 && !shoulder {
        r.joints[2].kind = JointKind::Prismatic;
    }
    r
}

/// Round trip of a six-joint robot through the subproblem solver `solve`
/// picks from its recognised solver (`None`: not the solver expected).
fn subproblem_round_trip<const N: usize>(
    r: &Robot,
    q: &[f64],
    solve: impl Fn(&Solver, &[[f64; 4]; 4]) -> Option<Vec<[f64; N]>>,
) -> Result<(), String> {
    let (family, solver) = recognise(r).map_err(|e| format!("not recognised: {e}"))?;
    let chain = chain_of::<N>(r);
    let qa: [f64; N] = std::array::from_fn(|i| q[i]);
    let m = chain.fk(&SVector::from(qa));
    let target: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let sols = solve(&solver, &target).ok_or_else(|| format!("{family:?}"))?;
    for s in &sols {
        let f = chain.fk(&SVector::from(*s));
        if (f - m).amax() > 1e-9 {
            return Err(format!(
                "{family:?}: solution {s:?} off by {:e}",
                (f - m).amax()
            ));
        }
    }
    if !near_singular(&chain, &qa) && !contains(r, &sols, &qa) {
        return Err(format!("{family:?}: q = {q:?} not among {sols:?}"));
    }
    Ok(())
}

const FREE: [[f64; 2]; 6] = [[f64::NEG_INFINITY, f64::INFINITY]; 6];

fn pieper_round_trip(r: &Robot, q: &[f64]) -> Result<(), String> {
    subproblem_round_trip(r, q, |s, t| match s {
        Solver::Pieper(p) => Some(ik_pieper(p, &FREE, t).as_slice().to_vec()),
        _ => None,
    })
}

fn parallel_round_trip(r: &Robot, q: &[f64]) -> Result<(), String> {
    subproblem_round_trip(r, q, |s, t| match s {
        Solver::Parallel(p) => Some(ik_three_parallel(p, &FREE, t).as_slice().to_vec()),
        _ => None,
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_arms_with_three_meeting_axes_round_trip(
        kind in 0u8..6,
        shoulder in any::<bool>(),
        twists in prop::collection::vec(prop_oneof![0.3f64..2.8, -2.8f64..-0.3], 6),
        lengths in prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 8),
        offsets in prop::collection::vec(-3.0f64..3.0, 6),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
        base in (-3.0f64..3.0, -0.5f64..0.5),
    ) {
        let standard = pieper_robot(kind, &twists, &lengths, &offsets, shoulder);
        let modified = to_modified(&standard, base.0, base.1);
        for r in [&standard, &modified] {
            for q in &qs {
                let res = pieper_round_trip(r, q);
                prop_assert!(res.is_ok(), "{:?}: {}", r.convention, res.unwrap_err());
            }
        }
    }
}

/// A six-joint arm with three consecutive parallel axes, 2-4 (`late` false:
/// alpha2 = alpha3 = 0) or 3-5 (alpha3 = alpha4 = 0), and otherwise random
/// geometry; with `meet`, the two axes beyond them meet (a5 = 0, or a1 = 0
/// for 3-5). `flip` turns either parallel twist to 180 degrees (an axis
/// anti-parallel to the others).
fn parallel_robot(
    twists: &[f64],
    lengths: &[f64],
    offsets: &[f64],
    (meet, late): (bool, bool),
    flip: [bool; 2],
) -> Robot {
    let twist = |f: bool| if f { std::f64::consts::PI } else { 0.0 };
    let mut alpha: [f64; 6] = std::array::from_fn(|i| twists[i]);
    let mut a: [f64; 6] = std::array::from_fn(|i| lengths[i]);
    let d: [f64; 6] = std::array::from_fn(|i| lengths[i + 2]);
    if late {
        (alpha[2], alpha[3]) = (twist(flip[0]), twist(flip[1]));
        if meet {
            a[0] = 0.0;
        }
    } else {
        (alpha[1], alpha[2]) = (twist(flip[0]), twist(flip[1]));
        if meet {
            a[4] = 0.0;
        }
    }
    dh_robot(&alpha, &a, &d, offsets, lengths[7])
}

/// Random arms with three parallel axes (`parallel_robot`: axes 5 and 6
/// meeting or not, the parallel axes 2-4 or 3-5, either sign of each
/// parallel twist; other twists anywhere in (0.3, 2.8) rad either way,
/// random lengths and offsets).
fn parallel_arm() -> impl Strategy<Value = Robot> {
    (
        any::<bool>(),
        any::<bool>(),
        any::<[bool; 2]>(),
        prop::collection::vec(prop_oneof![0.3f64..2.8, -2.8f64..-0.3], 6),
        prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 8),
        prop::collection::vec(-3.0f64..3.0, 6),
    )
        .prop_map(|(meet, late, flip, twists, lengths, offsets)| {
            parallel_robot(&twists, &lengths, &offsets, (meet, late), flip)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_arms_with_three_parallel_axes_round_trip(
        standard in parallel_arm(),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
        base in (-3.0f64..3.0, -0.5f64..0.5),
    ) {
        let modified = to_modified(&standard, base.0, base.1);
        for r in [&standard, &modified] {
            for q in &qs {
                let res = parallel_round_trip(r, q);
                prop_assert!(res.is_ok(), "{:?}: {}", r.convention, res.unwrap_err());
            }
        }
    }
}

/// A seven-joint arm with random twists and lengths: `srs` an S-R-S arm
/// (axes 1-3 meet at the shoulder, 3-5 at the elbow, 5-7 at the wrist, as
/// on KUKA's iiwa: a = 0, d2 = d4 = d6 = 0), otherwise a Panda-like arm
/// (axes 1-3 meet, axes 5 and 6 meet, offsets a3, a4, a6).
fn seven_joint_robot(srs: bool, twists: &[f64], lengths: &[f64], offsets: &[f64]) -> Robot {
    let (mut a, mut d) = ([0.0; 7], [0.0; 7]);
    for i in 0..7 {
        if srs {
            d[i] = if i % 2 == 1 { 0.0 } else { lengths[i] };
        } else {
            a[i] = if matches!(i, 2 | 3 | 5) {
                lengths[i + 1]
            } else {
                0.0
            };
            d[i] = if i == 1 { 0.0 } else { lengths[i] };
        }
    }
    let theta: Vec<f64> = (0..7).map(|i| offsets[i % 6]).collect();
    dh_robot(&twists[..7], &a, &d, &theta, lengths[7])
}

fn free_joint_round_trip(r: &Robot, q: &[f64], srs: bool) -> Result<(), String> {
    let (family, solver) = recognise(r).map_err(|e| format!("not recognised: {e}"))?;
    let Solver::Free(t) = solver else {
        return Err(format!("{family:?}"));
    };
    // Joint 3 held on an S-R-S arm, joint 7 on the Panda-like one.
    if t.free != if srs { 2 } else { 6 } {
        return Err(format!("{family:?}: free joint {}", t.free));
    }
    let chain = chain_of::<7>(r);
    let qa: [f64; 7] = std::array::from_fn(|i| q[i]);
    let m = chain.fk(&SVector::from(qa));
    let target: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let sols = ik_free(
        &t,
        &[[f64::NEG_INFINITY, f64::INFINITY]; 7],
        &target,
        q[t.free],
    );
    for s in sols.as_slice() {
        let f = chain.fk(&SVector::from(*s));
        if (f - m).amax() > 1e-9 {
            return Err(format!("{family:?}: {s:?} off by {:e}", (f - m).amax()));
        }
    }
    // Near-singular for the six joints left: the Jacobian without column f.
    let j = chain.jacobian(&SVector::from(qa));
    let six = dhgen_runtime::nalgebra::Matrix6::<f64>::from_fn(|r, c| {
        j[(r, if c < t.free { c } else { c + 1 })]
    });
    let singular = (six.transpose() * six).symmetric_eigen().eigenvalues.min() < 1e-10;
    if !singular && !contains(r, sols.as_slice(), &qa) {
        return Err(format!(
            "{family:?}: q = {q:?} not among {:?}",
            sols.as_slice()
        ));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn random_seven_joint_arms_round_trip_with_a_free_joint(
        srs in any::<bool>(),
        twists in prop::collection::vec(prop_oneof![0.3f64..2.8, -2.8f64..-0.3], 7),
        lengths in prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 8),
        offsets in prop::collection::vec(-3.0f64..3.0, 6),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 7), 10),
        base in (-3.0f64..3.0, -0.5f64..0.5),
    ) {
        let standard = seven_joint_robot(srs, &twists, &lengths, &offsets);
        let modified = to_modified(&standard, base.0, base.1);
        for r in [&standard, &modified] {
            for q in &qs {
                let res = free_joint_round_trip(r, q, srs);
                prop_assert!(res.is_ok(), "{:?}: {}", r.convention, res.unwrap_err());
            }
        }
    }
}

/// `r` with every DH entry moved: `cal` holds (alpha, a, d) of each joint
/// in turn.
fn calibrate(r: &mut Robot, cal: &[f64]) {
    for (i, j) in r.joints.iter_mut().enumerate() {
        j.dh.alpha += cal[3 * i];
        j.dh.a += cal[3 * i + 1];
        j.dh.d += cal[3 * i + 2];
    }
}

/// Calibrated arms (every DH entry of a UR-type, Pieper-type or
/// three-parallel arm moved by up to 2e-4): the nominal structure's closed
/// form polished on the real table, and the general solver on the real table
/// where the nominal set is in doubt or lost a branch (`ik_calibrated`).
/// Every solution returned is exact; q is found in at least 19 of every 20
/// configurations.
fn calibrated_round_trip(r: &Robot, qs: &[Vec<f64>]) -> Result<(), String> {
    polished_round_trip(r, qs, 19, calibrated_solutions)
}

/// The calibrated solver's solutions for `target` (`None`: `solver` is not a
/// calibrated arm with a nominal structure it polishes).
fn calibrated_solutions(
    solver: &Solver,
    fk: &dyn Fn(&[f64; 6]) -> [[f64; 4]; 4],
    jacobian: &dyn Fn(&[f64; 6]) -> [[f64; 6]; 6],
    target: &[[f64; 4]; 4],
) -> Option<Vec<[f64; 6]>> {
    let Solver::Calibrated(nominal, general) = solver else {
        return None;
    };
    // The nominal structure's closed form at any target.
    let at: Box<NominalAt> = match nominal.as_ref() {
        Solver::Ur(t) => Box::new(move |x| ik_ur::<6>(t, &FREE, x)),
        Solver::Pieper(t) => Box::new(move |x| ik_pieper(t, &FREE, x)),
        Solver::Parallel(t) => Box::new(move |x| ik_three_parallel(t, &FREE, x)),
        _ => return None,
    };
    Some(calibrated(
        fk,
        jacobian,
        at,
        general.as_deref(),
        nominal.calibrated_nudge(),
        target,
    ))
}

/// A nominal closed form at any target.
type NominalAt<'a> = dyn Fn(&[[f64; 4]; 4]) -> IkSolutionSet<6> + 'a;

/// `ik_calibrated` from the nominal closed form `nominal`, on the reference model.
fn calibrated<const MI: usize>(
    fk: &dyn Fn(&[f64; 6]) -> [[f64; 4]; 4],
    jacobian: &dyn Fn(&[f64; 6]) -> [[f64; 6]; 6],
    nominal: impl Fn(&[[f64; 4]; 4]) -> IkSolutionSet<6, MI>,
    general: Option<&IkGeneralTable>,
    nudge: bool,
    target: &[[f64; 4]; 4],
) -> Vec<[f64; 6]> {
    let sols: IkSolutionSet<6, IK_GENERAL_SOLUTIONS> = ik_calibrated(
        fk,
        |q| (fk(q), jacobian(q)),
        &FREE,
        &[false; 6],
        nominal,
        general,
        nudge,
        target,
    );
    sols.as_slice().to_vec()
}

/// The reference model's fk of `chain` as an array.
fn reference_fk(chain: &DhChain<6>) -> impl Fn(&[f64; 6]) -> [[f64; 4]; 4] + '_ {
    |q: &[f64; 6]| {
        let m = chain.fk(&SVector::from(*q));
        std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
    }
}

/// The reference model's Jacobian of `chain` as an array.
fn reference_jacobian(chain: &DhChain<6>) -> impl Fn(&[f64; 6]) -> [[f64; 6]; 6] + '_ {
    |q: &[f64; 6]| {
        let j = chain.jacobian(&SVector::from(*q));
        std::array::from_fn(|i| std::array::from_fn(|c| j[(i, c)]))
    }
}

/// The closed form `solve` picks from `r`'s recognised solver (`None`: not
/// the solver expected), given the reference model's fk and Jacobian, on
/// each configuration of `qs`: every solution exact, q found in at least
/// `per_20` of every 20 (or the configuration near singular).
fn polished_round_trip(
    r: &Robot,
    qs: &[Vec<f64>],
    per_20: usize,
    solve: impl Fn(
        &Solver,
        &dyn Fn(&[f64; 6]) -> [[f64; 4]; 4],
        &dyn Fn(&[f64; 6]) -> [[f64; 6]; 6],
        &[[f64; 4]; 4],
    ) -> Option<Vec<[f64; 6]>>,
) -> Result<(), String> {
    let (family, solver) = recognise(r).map_err(|e| format!("not recognised: {e}"))?;
    let chain = chain_of::<6>(r);
    let (fk, jacobian) = (reference_fk(&chain), reference_jacobian(&chain));
    let mut hits = 0;
    for q in qs {
        let qa: [f64; 6] = std::array::from_fn(|i| q[i]);
        let target = fk(&qa);
        let sols = solve(&solver, &fk, &jacobian, &target).ok_or_else(|| format!("{family:?}"))?;
        for s in &sols {
            let err = (0..3)
                .flat_map(|i| (0..4).map(move |j| (i, j)))
                .map(|(i, j)| (fk(s)[i][j] - target[i][j]).abs())
                .fold(0.0, f64::max);
            if err > 1e-9 {
                return Err(format!("{family:?}: {s:?} off by {err:e}"));
            }
        }
        if contains(r, &sols, &qa) || near_singular(&chain, &qa) {
            hits += 1;
        }
    }
    if hits * 20 < qs.len() * per_20 {
        return Err(format!("{family:?}: {hits} of {} found", qs.len()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    #[test]
    fn random_calibrated_arms_round_trip(
        kind in prop_oneof![0u8..4, Just(5u8)],
        shoulder in any::<bool>(),
        // No twist within 0.02 rad of 90 degrees: it would be snapped too, a
        // larger offset than the calibration this test is about.
        twists in prop::collection::vec(
            prop_oneof![0.3f64..1.5508, 1.5908f64..2.8, -2.8f64..-1.5908, -1.5508f64..-0.3],
            6,
        ),
        lengths in prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 8),
        offsets in prop::collection::vec(-3.0f64..3.0, 6),
        offsets_cal in prop::collection::vec(prop_oneof![1e-5f64..2e-4, -2e-4f64..-1e-5], 18),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
    ) {
        let mut r = pieper_robot(kind, &twists, &lengths, &offsets, shoulder);
        calibrate(&mut r, &offsets_cal);
        let res = calibrated_round_trip(&r, &qs);
        prop_assert!(res.is_ok(), "{}", res.unwrap_err());
    }

    /// Random arms with three parallel axes (axes 2-4 or 3-5, any wrist
    /// offsets: axes 5 and 6 meeting, one SP4 each for q1 and q5, or not,
    /// the quartic of two ellipses), every DH entry moved by a
    /// calibration-sized amount.
    #[test]
    fn random_calibrated_three_parallel_arms_round_trip(
        mut r in parallel_arm(),
        offsets_cal in prop::collection::vec(prop_oneof![1e-5f64..2e-4, -2e-4f64..-1e-5], 18),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
    ) {
        prop_assume!(r.joints.iter().all(|j| (j.dh.alpha.abs() - FRAC_PI_2).abs() > 0.02));
        calibrate(&mut r, &offsets_cal);
        let res = calibrated_round_trip(&r, &qs);
        prop_assert!(res.is_ok(), "{}", res.unwrap_err());
    }

    /// Random UR-type arms (both signs of every right angle, any lengths
    /// and offsets), every DH entry moved by a calibration-sized amount.
    #[test]
    fn random_calibrated_ur_arms_round_trip(
        lengths in prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 8),
        signs in (any::<bool>(), any::<bool>(), any::<bool>()),
        offsets in prop::collection::vec(-3.0f64..3.0, 6),
        offsets_cal in prop::collection::vec(prop_oneof![1e-5f64..2e-4, -2e-4f64..-1e-5], 18),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
    ) {
        let mut r = robot(6, &lengths, [signs.0, signs.1, signs.2], &offsets, lengths[7]);
        calibrate(&mut r, &offsets_cal);
        let res = calibrated_round_trip(&r, &qs);
        prop_assert!(res.is_ok(), "{}", res.unwrap_err());
    }
}

/// Round trip of a general six-joint arm through Raghavan and Roth's
/// elimination and the polish on the reference model: every solution is
/// exact, and q is found in at least 19 of every 20 configurations (a root
/// pair that meets near a singularity may be lost, never returned wrong).
fn general_round_trip(r: &Robot, qs: &[Vec<f64>]) -> Result<(), String> {
    general_round_trip_with(r, qs, true)
}

/// `general_round_trip`, with the generator's mirror map (where it found
/// one) left out when `mirror` is false: an even eliminant then takes its
/// own path (half the valleys' windows fitted, window and global roots
/// mirrored, every root's candidates solved) and must find every solution
/// as well.
fn general_round_trip_with(r: &Robot, qs: &[Vec<f64>], mirror: bool) -> Result<(), String> {
    polished_round_trip(r, qs, 19, |solver, fk, jacobian, target| {
        let Solver::General(table) = solver else {
            return None;
        };
        let table = &IkGeneralTable {
            mirror: table.mirror.filter(|_| mirror),
            ..**table
        };
        let raw = ik_general(table, &FREE, target);
        // With the mirror images (an arm with a mirror symmetry), each on the
        // target as the round trip checks.
        let sols: IkSolutionSet<6, IK_GENERAL_SOLUTIONS> = ik_general_polish(
            fk,
            |q| (fk(q), jacobian(q)),
            &FREE,
            &[false; 6],
            table,
            &raw,
            target,
        );
        Some(sols.as_slice().to_vec())
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// Random six-joint revolute tables with no twist near 0 or 180 degrees
    /// and no length near 0 (so no structure a subproblem solver takes), in
    /// both conventions.
    #[test]
    fn random_general_arms_round_trip(
        twists in prop::collection::vec(prop_oneof![0.3f64..2.8, -2.8f64..-0.3], 6),
        a in prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 6),
        d in prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 6),
        offsets in prop::collection::vec(-3.0f64..3.0, 6),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
        base in (-3.0f64..3.0, -0.5f64..0.5),
    ) {
        let standard = dh_robot(&twists, &a, &d, &offsets, 0.1);
        let modified = to_modified(&standard, base.0, base.1);
        for r in [&standard, &modified] {
            let res = general_round_trip(r, &qs);
            prop_assert!(res.is_ok(), "{:?}: {}", r.convention, res.unwrap_err());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// CRX-type arms (axes 1 and 2 meeting, 2 and 3 parallel, an offset
    /// wrist), any lengths and offsets but joint 2's (which puts the arm's
    /// mirror symmetry at q2 = 0): their solutions come in pairs mirrored in
    /// joint 2, so det S is even in it; the generator must find that (the
    /// solver then fits half the windows and mirrors their roots), and the
    /// round trip must hold on that path.
    #[test]
    fn random_crx_type_arms_round_trip(
        upper in 0.2f64..0.8,
        fore in prop_oneof![0.2f64..0.8, -0.8f64..-0.2],
        wrist in prop_oneof![0.05f64..0.3, -0.3f64..-0.05],
        flange in prop_oneof![0.05f64..0.3, -0.3f64..-0.05],
        offsets in prop::collection::vec(-3.0f64..3.0, 6),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 6), 20),
    ) {
        // Standard DH rows of the CRX-10iA's modified table (robots/crx_type.yaml).
        let alpha = [-FRAC_PI_2, PI, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0];
        let a = [0.0, upper, 0.0, 0.0, 0.0, 0.0];
        let d = [0.0, 0.0, 0.0, fore, wrist, 0.0];
        let theta = [offsets[0], -FRAC_PI_2, offsets[2], offsets[3], offsets[4], offsets[5]];
        let r = to_modified(&dh_robot(&alpha, &a, &d, &theta, flange), 0.0, 0.0);
        let (_, solver) = recognise(&r).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let Solver::General(table) = &solver else {
            return Err(TestCaseError::fail(format!("not the general solver: {solver:?}")));
        };
        prop_assert!(table.even, "det S not found even on a CRX-type arm");
        prop_assert!(table.mirror.is_some(), "no mirror symmetry found on a CRX-type arm");
        // A set holding q alone gains q's image: the other pose-preserving
        // configuration with joint 2 negated, on the target.
        let chain = chain_of::<6>(&r);
        let (fk, jacobian) = (reference_fk(&chain), reference_jacobian(&chain));
        let q0: [f64; 6] = std::array::from_fn(|i| qs[0][i]);
        let target = fk(&q0);
        let mut seed: IkSolutionSet<6, IK_GENERAL_SOLUTIONS> = IkSolutionSet::empty();
        seed.push(q0, None, 0.0, true);
        let one: IkSolutionSet<6, IK_GENERAL_SOLUTIONS> =
            ik_general_polish(&fk, |q| (fk(q), jacobian(q)), &FREE, &[false; 6], table, &seed, &target);
        prop_assert_eq!(one.len(), 2, "q0 {:?}", q0);
        let image = one.as_slice()[1];
        let err = (0..3).flat_map(|i| (0..4).map(move |j| (i, j)))
            .map(|(i, j)| (fk(&image)[i][j] - target[i][j]).abs())
            .fold(0.0, f64::max);
        prop_assert!(err < 1e-9, "image {image:?} off the target by {err:e}");
        prop_assert!(contains(&r, &[[image[1]]], &[-q0[1]]), "image {image:?} of {q0:?}");
        let res = general_round_trip(&r, &qs);
        prop_assert!(res.is_ok(), "{}", res.unwrap_err());
        let res = general_round_trip_with(&r, &qs, false);
        prop_assert!(res.is_ok(), "without the mirror map: {}", res.unwrap_err());
    }
}

/// A three-joint chain of one of the position splits: `kind` 0 axes 2 and 3
/// parallel, 1 axes 1 and 2 parallel, 2 axes 1 and 2 meeting, 3 axes 2 and 3
/// meeting, 4 none of these (the quartic), 5 axes 1 and 2 meeting with joint
/// 3 prismatic, 6 axes 1 and 2 parallel with joint 3 prismatic along them (a
/// SCARA); other dimensions random, a tool offset.
fn positioning_robot(kind: u8, twists: &[f64], lengths: &[f64], offsets: &[f64]) -> Robot {
    let mut alpha = [twists[0], twists[1], twists[2]];
    let mut a = [lengths[0], lengths[1], lengths[2]];
    let mut d = [lengths[3], lengths[4], lengths[5]];
    match kind {
        0 => alpha[1] = 0.0,
        1 => alpha[0] = 0.0,
        // Axes 1 and 2 meet: no common normal length, no offset along axis 2.
        2 | 5 => {
            a[0] = 0.0;
            d[1] = 0.0;
        }
        3 => {
            a[1] = 0.0;
            d[2] = 0.0;
        }
        // A SCARA: axes 1 and 2 parallel, joint 3 sliding along them.
        6 => {
            alpha[0] = 0.0;
            alpha[1] = 0.0;
        }
        _ => {}
    }
    let mut r = dh_robot(
        &alpha,
        &a,
        &d,
        &[offsets[0], offsets[1], offsets[2], 0.0, 0.0, offsets[3]],
        lengths[6],
    );
    if kind == 5 || kind == 6 {
        r.joints[2].kind = JointKind::Prismatic;
    }
    // A tool row off every axis: the point to place is not on axis 3.
    r.tool = Some(DhRow {
        alpha: 0.0,
        a: 0.0,
        d: lengths[6],
        theta: offsets[3],
    });
    r.joints.iter_mut().for_each(|j| j.limits = None);
    r
}

fn positioning_round_trip(r: &Robot, q: &[f64]) -> Result<(), String> {
    let (family, solver) = recognise(r).map_err(|e| format!("not recognised: {e}"))?;
    let Solver::Positioning(table) = &solver else {
        return Err(format!("{family:?}"));
    };
    let chain = chain_of::<3>(r);
    let qa: [f64; 3] = std::array::from_fn(|i| q[i]);
    let m = chain.fk(&SVector::from(qa));
    let target: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let sols = ik_pieper_position(table, &[[f64::NEG_INFINITY, f64::INFINITY]; 3], &target);
    for s in sols.as_slice() {
        let f = chain.fk(&SVector::from(*s));
        let err = (0..3).fold(0.0f64, |e, i| e.max((f[(i, 3)] - m[(i, 3)]).abs()));
        if err > 1e-9 {
            return Err(format!(
                "{family:?}: solution {s:?} off the position by {err:e}"
            ));
        }
    }
    // The position Jacobian (the linear rows) near singular: two solutions
    // merge on a workspace boundary, and q is pinned down only to ~sqrt(eps).
    let j = chain.jacobian(&SVector::from(qa));
    let jv = j.fixed_view::<3, 3>(0, 0).into_owned();
    let scale = (0..3).map(|c| jv.column(c).norm()).product::<f64>();
    if jv.determinant().abs() > 1e-3 * scale && !contains(r, sols.as_slice(), &qa) {
        return Err(format!(
            "{family:?}: q = {q:?} not among {:?}",
            sols.as_slice()
        ));
    }
    Ok(())
}

/// `round_trip` on `standard` and on its modified-DH form (base twist and
/// offset `base`) at every configuration of `qs`.
fn both_conventions(
    standard: &Robot,
    base: (f64, f64),
    qs: &[Vec<f64>],
    round_trip: fn(&Robot, &[f64]) -> Result<(), String>,
) -> Result<(), String> {
    let modified = to_modified(standard, base.0, base.1);
    for r in [standard, &modified] {
        for q in qs {
            round_trip(r, q).map_err(|e| format!("{:?}: {e}", r.convention))?;
        }
    }
    Ok(())
}

/// A four-joint arm whose tool origin lies on axis 4: the first three
/// joints of `positioning_robot`'s split `kind`, then a revolute joint with
/// `a4 = 0`, any twist and offset, and no tool offset.
fn roll_robot(kind: u8, twists: &[f64], lengths: &[f64], offsets: &[f64]) -> Robot {
    let three = positioning_robot(kind, twists, lengths, offsets);
    let rows: Vec<DhRow> = three.joints.iter().map(|j| j.dh).collect();
    let alpha = [rows[0].alpha, rows[1].alpha, rows[2].alpha, twists[3]];
    let a = [rows[0].a, rows[1].a, rows[2].a, 0.0];
    let d = [rows[0].d, rows[1].d, rows[2].d, lengths[7]];
    let theta = [
        rows[0].theta,
        rows[1].theta,
        rows[2].theta,
        offsets[4],
        0.0,
        offsets[3],
    ];
    let mut r = dh_robot(&alpha, &a, &d, &theta, 0.0);
    r.joints[2].kind = three.joints[2].kind;
    r.joints.iter_mut().for_each(|j| j.limits = None);
    r
}

fn roll_round_trip(r: &Robot, q: &[f64]) -> Result<(), String> {
    subproblem_round_trip::<4>(r, q, |s, t| match s {
        Solver::PositionRoll(p) => Some(
            ik_pieper_position_roll(p, &[[f64::NEG_INFINITY, f64::INFINITY]; 4], t)
                .as_slice()
                .to_vec(),
        ),
        _ => None,
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Random three-joint positioning arms of every split of the position
    /// problem, the same arms with a fourth joint whose axis passes through
    /// the tool origin (SCARAs among them), and with a fourth and fifth whose
    /// axes meet, in both conventions: every solution places the tool origin
    /// (three joints) or reaches the target pose (four, five), and the
    /// configuration is among them.
    #[test]
    fn random_positioning_and_roll_arms_round_trip(
        kind in 0u8..7,
        twists in prop::collection::vec(prop_oneof![0.3f64..2.8, -2.8f64..-0.3], 4),
        lengths in prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 8),
        offsets in prop::collection::vec(-3.0f64..3.0, 5),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 4), 20),
        qs5 in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 5), 20),
        base in (-3.0f64..3.0, -0.5f64..0.5),
    ) {
        let three = both_conventions(&positioning_robot(kind, &twists, &lengths, &offsets), base, &qs, positioning_round_trip);
        prop_assert!(three.is_ok(), "three joints, kind {kind}: {}", three.unwrap_err());
        let four = both_conventions(&roll_robot(kind, &twists, &lengths, &offsets), base, &qs, roll_round_trip);
        prop_assert!(four.is_ok(), "four joints, kind {kind}: {}", four.unwrap_err());
        let five = both_conventions(&five_robot(kind, &twists, &lengths, &offsets), base, &qs5, five_round_trip);
        prop_assert!(five.is_ok(), "five joints, kind {kind}: {}", five.unwrap_err());
    }
}

/// A five-joint arm whose axes 4 and 5 meet: the first three joints of
/// `positioning_robot`'s split `kind`, then joint 4 with `a4 = 0` (so that
/// axis 5 passes through axis 4), any twist and offset, and joint 5 with a
/// tool offset.
fn five_robot(kind: u8, twists: &[f64], lengths: &[f64], offsets: &[f64]) -> Robot {
    let three = positioning_robot(kind, twists, lengths, offsets);
    let rows: Vec<DhRow> = three.joints.iter().map(|j| j.dh).collect();
    let alpha = [
        rows[0].alpha,
        rows[1].alpha,
        rows[2].alpha,
        twists[3],
        twists[0],
    ];
    let a = [rows[0].a, rows[1].a, rows[2].a, 0.0, lengths[1]];
    let d = [rows[0].d, rows[1].d, rows[2].d, lengths[7], 0.0];
    let theta = [
        rows[0].theta,
        rows[1].theta,
        rows[2].theta,
        offsets[4],
        offsets[2],
        offsets[3],
    ];
    let mut r = dh_robot(&alpha, &a, &d, &theta, lengths[6]);
    r.joints[2].kind = three.joints[2].kind;
    r.joints.iter_mut().for_each(|j| j.limits = None);
    r
}

fn five_round_trip(r: &Robot, q: &[f64]) -> Result<(), String> {
    subproblem_round_trip::<5>(r, q, |s, t| match s {
        Solver::FiveJoint(p) => Some(
            ik_pieper_five(p, &[[f64::NEG_INFINITY, f64::INFINITY]; 5], t)
                .as_slice()
                .to_vec(),
        ),
        _ => None,
    })
}

/// A two-joint chain: `kind` 0 general, 1 axes parallel, 2 axes meeting, 3
/// axes square; joint `i` prismatic where `prismatic[i]`; a tool offset off
/// both axes (twist 2 random, so the tool origin leaves any plane).
fn two_joint_robot(
    kind: u8,
    prismatic: [bool; 2],
    twists: &[f64],
    lengths: &[f64],
    offsets: &[f64],
) -> Robot {
    let mut alpha = [twists[0], twists[1]];
    let mut a = [lengths[0], lengths[1]];
    let d = [lengths[2], lengths[3]];
    match kind {
        1 => alpha[0] = 0.0,
        2 => a[0] = 0.0,
        3 => alpha[0] = FRAC_PI_2,
        _ => {}
    }
    let mut r = dh_robot(
        &alpha,
        &a,
        &d,
        &[offsets[0], offsets[1], 0.0, 0.0, 0.0, offsets[2]],
        lengths[4],
    );
    for (j, &p) in r.joints.iter_mut().zip(&prismatic) {
        if p {
            j.kind = JointKind::Prismatic;
        }
        j.limits = None;
    }
    r
}

fn two_joint_round_trip(r: &Robot, q: &[f64]) -> Result<(), String> {
    let (family, solver) = recognise(r).map_err(|e| format!("not recognised: {e}"))?;
    let Solver::TwoJoint(table) = &solver else {
        return Err(format!("{family:?}"));
    };
    let chain = chain_of::<2>(r);
    let qa = [q[0], q[1]];
    let m = chain.fk(&SVector::from(qa));
    let target: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let sols = ik_two_joint(table, &[[f64::NEG_INFINITY, f64::INFINITY]; 2], &target);
    for s in sols.as_slice() {
        let f = chain.fk(&SVector::from(*s));
        let err = (0..3).fold(0.0f64, |e, i| e.max((f[(i, 3)] - m[(i, 3)]).abs()));
        if err > 1e-9 {
            return Err(format!("solution {s:?} off the position by {err:e}"));
        }
    }
    // Where the position's Jacobian is near rank 1 (a fold of the surface,
    // two solutions merging), q is pinned down to ~sqrt(eps) only.
    let j = chain.jacobian(&SVector::from(qa));
    let (u, v) = (j.fixed_view::<3, 1>(0, 0), j.fixed_view::<3, 1>(0, 1));
    if u.cross(&v).norm() > 1e-3 * u.norm() * v.norm() && !contains(r, sols.as_slice(), &qa) {
        return Err(format!("q = {q:?} not among {:?}", sols.as_slice()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Random two-joint chains (revolute or prismatic joints, axes general,
    /// parallel, meeting or square), in both conventions: every solution
    /// places the tool origin, and the configuration is among them. Two
    /// prismatic joints on parallel axes move the tool along a line: no
    /// closed form, and `recognise` says so.
    #[test]
    fn random_two_joint_chains_round_trip(
        kind in 0u8..4,
        prismatic in (any::<bool>(), any::<bool>()),
        twists in prop::collection::vec(prop_oneof![0.3f64..2.8, -2.8f64..-0.3], 2),
        lengths in prop::collection::vec(prop_oneof![0.05f64..0.6, -0.6f64..-0.05], 5),
        offsets in prop::collection::vec(-3.0f64..3.0, 3),
        qs in prop::collection::vec(prop::collection::vec(-3.1f64..3.1, 2), 20),
        base in (-3.0f64..3.0, -0.5f64..0.5),
    ) {
        let prismatic = [prismatic.0, prismatic.1];
        let r = two_joint_robot(kind, prismatic, &twists, &lengths, &offsets);
        if kind == 1 && prismatic == [true, true] {
            let why = recognise(&r).unwrap_err();
            prop_assert!(why.contains("curve"), "{why}");
        } else {
            let res = both_conventions(&r, base, &qs, two_joint_round_trip);
            prop_assert!(res.is_ok(), "kind {kind}, prismatic {prismatic:?}: {}", res.unwrap_err());
        }
    }
}

/// Each of `qs` found by the calibrated solver on `r` (reference model).
fn calibrated_finds(r: &Robot, qs: &[[f64; 6]]) {
    let res = calibrated_round_trip(r, &qs.iter().map(|q| q.to_vec()).collect::<Vec<_>>());
    assert!(res.is_ok(), "{}", res.unwrap_err());
    let (_, solver) = recognise(r).unwrap();
    let chain = chain_of::<6>(r);
    let (fk, jacobian) = (reference_fk(&chain), reference_jacobian(&chain));
    for q in qs {
        let sols = calibrated_solutions(&solver, &fk, &jacobian, &fk(q))
            .unwrap_or_else(|| panic!("not a calibrated arm: {solver:?}"));
        assert!(contains(r, &sols, q), "{q:?} not among {sols:?}");
    }
}

/// A calibrated three-parallel arm (axes 3-5, solved reversed) where the
/// nominal q1 has a short lever: a 1.8e-4 rad tilt of axis 5 moves it by
/// 0.015 rad, and the nominal elbow misses by 15 %; the set must be doubted
/// and the general solver find both configurations.
#[test]
fn calibrated_three_parallel_arm_with_a_sensitive_first_joint() {
    let alpha = [0.3, -0.784284672104296, 0.0, 0.0, 0.3, 0.3];
    let a = [
        0.0,
        0.428623222194429,
        -0.588109026771916,
        -0.069207502588355,
        0.409905599797180,
        0.05,
    ];
    let d = [
        -0.588109026771916,
        -0.069207502588355,
        0.409905599797180,
        0.05,
        0.371009376224146,
        0.05,
    ];
    let theta = [
        0.0,
        0.0,
        0.27586293491962,
        1.520226796179733,
        -0.705387039179957,
        0.0,
    ];
    let mut r = dh_robot(&alpha, &a, &d, &theta, 0.05);
    let mut cal = [1e-5; 18];
    (cal[1], cal[9]) = (-2.8479242052849243e-5, -1.8428006050003043e-4);
    calibrate(&mut r, &cal);
    calibrated_finds(
        &r,
        &[
            [
                0.0,
                1.5252815696006368,
                0.7147632519161372,
                1.5419094418820642,
                -1.7653001184439705,
                0.0,
            ],
            [
                0.0,
                -0.5344039261105465,
                -2.163691488171779,
                -1.599620508730657,
                -0.8081104516012263,
                0.0,
            ],
        ],
    );
}

/// A calibrated PUMA-type arm (ABB IRB 2400's table, every twist, `a` and
/// `d` moved by 1.1e-4 to 1.6e-4): solved on its nominal structure by the
/// subproblem solver, whose doubt near the structure's singularities brings
/// in the general solver on the real table. Of 2,000 configurations every
/// one away from a singular configuration is found but at most 2 (the
/// DH-aligned spherical-wrist kernel, which has no doubt, missed 0.5 %, near
/// the stretched elbow), and every solution is exact.
#[test]
fn calibrated_puma_type_arm_round_trip() {
    let deg = std::f64::consts::PI / 180.0;
    let alpha = [-90.0 * deg, 0.0, -90.0 * deg, 90.0 * deg, -90.0 * deg, 0.0];
    let a = [0.1, 0.705, 0.135, 0.0, 0.0, 0.0];
    let d = [0.615, 0.0, 0.0, 0.755, 0.0, 0.085];
    let theta = [0.0, -90.0 * deg, 0.0, 0.0, 0.0, 0.0];
    let mut r = dh_robot(&alpha, &a, &d, &theta, 0.0);
    let cal = [
        1.4e-4, 1.2e-4, -1.1e-4, 1.6e-4, -1.4e-4, 1.1e-4, -1.8e-4, 1.7e-4, -1.4e-4, 1.3e-4, 1.3e-4,
        -1.2e-4, -1.6e-4, -1.6e-4, 1.2e-4, 1.2e-4, 0.9e-4, 0.7e-4,
    ];
    calibrate(&mut r, &cal);
    let (_, solver) = recognise(&r).unwrap();
    let chain = chain_of::<6>(&r);
    let (fk, jacobian) = (reference_fk(&chain), reference_jacobian(&chain));
    let mut state = 0x1234_5678_9abc_def0_u64;
    let mut uniform = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 6.2 - 3.1
    };
    let mut missed = Vec::new();
    for _ in 0..2_000 {
        let q: [f64; 6] = std::array::from_fn(|_| uniform());
        let target = fk(&q);
        let sols = calibrated_solutions(&solver, &fk, &jacobian, &target)
            .unwrap_or_else(|| panic!("not a calibrated arm it polishes: {solver:?}"));
        for s in &sols {
            let (f, t) = (fk(s), &target);
            let err = (0..3)
                .flat_map(|i| (0..4).map(move |j| (f[i][j] - t[i][j]).abs()))
                .fold(0.0, f64::max);
            assert!(err <= 1e-9, "{s:?} off by {err:e}");
        }
        if !contains(&r, &sols, &q) && !near_singular(&chain, &q) {
            missed.push(q);
        }
    }
    assert!(missed.len() <= 2, "{} missed: {missed:?}", missed.len());
}

/// A calibrated UR-type arm near its shoulder tangency: the wrist point's
/// coordinate across the arm plane is uncertain by far more than the
/// offsets, the nominal elbow misses (c3 -1.05 and -1.12) where the real arm
/// has two solutions each; the set must be doubted.
#[test]
fn calibrated_ur_arm_near_its_shoulder_tangency() {
    let lengths = [
        -0.05,
        0.3131902266207167,
        0.2459175583387647,
        0.05,
        0.39505426574221597,
        0.05,
        0.5132716496364336,
        0.05,
    ];
    let offsets = [
        0.0,
        -0.4339645056533608,
        -1.891515417092348,
        2.6782039092634236,
        -1.8618852716340342,
        0.0,
    ];
    let mut r = robot(6, &lengths, [false, true, false], &offsets, lengths[7]);
    let mut cal = [1e-5; 18];
    (cal[3], cal[9], cal[13]) = (-1.9105308444112068e-4, -1e-5, 1.0521153930862016e-4);
    calibrate(&mut r, &cal);
    calibrated_finds(
        &r,
        &[
            [
                0.0,
                0.6505374330038196,
                -1.190847890967927,
                2.604580995496832,
                -2.8507370027655163,
                0.0,
            ],
            [
                0.0,
                3.0089868875258716,
                -1.380763675625792,
                -2.4776690210405317,
                1.7165641568640377,
                0.0,
            ],
        ],
    );
}
