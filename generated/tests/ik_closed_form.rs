//! Closed-form IK round trips: for 20,000 random configurations within the
//! limits, `ik(fk(q))` contains q (within 1e-7 after wrapping) and every
//! solution reproduces the target to 1e-9 (the full pose for six joints; the
//! tool point and axis for the five-joint excavator). Misses are counted and
//! must lie near a singularity.

use dhgen_generated::dhgen_runtime::SplitMix64;
use dhgen_generated::{excavator5, general6r, planar2, ur5, ur10e_calibrated};

const CONFIGS: usize = 20_000;

fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * std::f64::consts::PI);
    d.min(2.0 * std::f64::consts::PI - d)
}

fn max_diff(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4], cols: std::ops::Range<usize>) -> f64 {
    let mut m = 0.0f64;
    for r in 0..3 {
        for c in cols.clone() {
            m = m.max((a[r][c] - b[r][c]).abs());
        }
    }
    m
}

#[test]
fn excavator5_round_trip_on_5d_targets() {
    let mut rng = SplitMix64::new(0x0c2);
    let mut misses = 0;
    for _ in 0..CONFIGS {
        let q = rng.within(&excavator5::LIMITS, std::f64::consts::PI);
        let target = excavator5::fk(&q);
        let sols = excavator5::ik(&target);
        for (i, s) in sols.as_slice().iter().enumerate() {
            let t = excavator5::fk(s);
            // The 5-D target: tool point (column 3) and tool axis (column 2).
            let err = max_diff(&t, &target, 2..4);
            assert!(err < 1e-9, "solution {s:?} of {q:?} is off by {err:e}");
            assert!(sols.roll_error(i).unwrap().is_finite());
        }
        let hit = sols
            .as_slice()
            .iter()
            .position(|s| s.iter().zip(&q).all(|(a, b)| angle_diff(*a, *b) < 1e-7));
        match hit {
            Some(i) => assert!(
                sols.roll_error(i).unwrap().abs() < 1e-7,
                "the matching solution has roll error"
            ),
            None => {
                let near = q[4].sin().abs() < 1e-6 || q[2].sin().abs() < 1e-6;
                assert!(near, "ik(fk(q)) misses q = {q:?}: {:?}", sols.as_slice());
                misses += 1;
            }
        }
    }
    eprintln!("excavator5: {misses} misses in {CONFIGS}");
    assert!(misses as f64 <= 1e-4 * CONFIGS as f64);
}

#[test]
fn out_of_reach_nan_and_non_rigid_targets_give_no_solution() {
    let mut far = ur5::fk(&ur5::HOME);
    far[0][3] = 10.0;
    let mut nan = far;
    nan[1][3] = f64::NAN;
    let mut inf = far;
    inf[0][0] = f64::INFINITY;
    let mut sheared = ur5::fk(&[0.1, -0.5, 0.7, 0.2, 0.3, 0.4]);
    sheared[0][1] += 0.2;
    for t in [far, nan, inf, sheared] {
        assert!(ur5::ik(&t).is_empty());
        assert_eq!(ur5::ik(&t).as_slice().len(), 0);
    }
    let mut far5 = excavator5::fk(&excavator5::HOME);
    far5[2][3] = 20.0;
    assert!(excavator5::ik(&far5).is_empty());
}

/// Targets whose translation is huge but finite (where `sqrt(a a + b b)`
/// overflows to infinity, from |x| = 1.4e154, and far below that) give no
/// solution from any closed form, never a wrong one; NaN and infinite
/// entries likewise.
#[test]
fn huge_and_non_finite_targets_give_no_solution() {
    type Ik = fn(&[[f64; 4]; 4]) -> usize;
    let arms: Vec<(&str, [[f64; 4]; 4], Ik)> = vec![
        ("ur5", ur5::fk(&ur5::HOME), |t| ur5::ik(t).len()),
        ("excavator5", excavator5::fk(&excavator5::HOME), |t| {
            excavator5::ik(t).len()
        }),
        ("puma560", dhgen_generated::puma560::fk(&[0.1; 6]), |t| {
            dhgen_generated::puma560::ik(t).len()
        }),
        (
            "stanford_rtb",
            dhgen_generated::stanford_rtb::fk(&[0.1, 0.2, 0.5, 0.1, 0.2, 0.3]),
            |t| dhgen_generated::stanford_rtb::ik(t).len(),
        ),
        (
            "shoulder6",
            dhgen_generated::shoulder6::fk(&[0.1; 6]),
            |t| dhgen_generated::shoulder6::ik(t).len(),
        ),
        (
            "wrist_general6",
            dhgen_generated::wrist_general6::fk(&[0.1; 6]),
            |t| dhgen_generated::wrist_general6::ik(t).len(),
        ),
        (
            "parallel_offset6",
            dhgen_generated::parallel_offset6::fk(&[0.1; 6]),
            |t| dhgen_generated::parallel_offset6::ik(t).len(),
        ),
        (
            "ur10e_calibrated",
            dhgen_generated::ur10e_calibrated::fk(&[0.1; 6]),
            |t| dhgen_generated::ur10e_calibrated::ik(t).len(),
        ),
        (
            "general6r",
            dhgen_generated::general6r::fk(&[0.1; 6]),
            |t| dhgen_generated::general6r::ik(t).len(),
        ),
        ("planar2", dhgen_generated::planar2::fk(&[0.1, 0.2]), |t| {
            dhgen_generated::planar2::ik(t).len()
        }),
        ("iiwa14", dhgen_generated::iiwa14::fk(&[0.1; 7]), |t| {
            dhgen_generated::iiwa14::ik_free(t, 0.1).len()
        }),
        ("scara", dhgen_generated::scara::fk(&[0.1; 4]), |t| {
            dhgen_generated::scara::ik(t).len()
        }),
        ("wrist5", dhgen_generated::wrist5::fk(&[0.1; 5]), |t| {
            dhgen_generated::wrist5::ik(t).len()
        }),
        ("oblique3", dhgen_generated::oblique3::fk(&[0.1; 3]), |t| {
            dhgen_generated::oblique3::ik(t).len()
        }),
    ];
    let qi = [0.1; 7];
    let ti = dhgen_generated::iiwa14::fk(&qi);
    for free in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(
            dhgen_generated::iiwa14::ik_free(&ti, free).is_empty(),
            "free = {free}"
        );
    }
    for (name, home, ik) in arms {
        assert!(ik(&home) > 0, "{name}: its own pose is solvable");
        for x in [
            1e7,
            1e100,
            1.4e154,
            1e200,
            f64::MAX,
            f64::INFINITY,
            f64::NAN,
        ] {
            for axis in 0..3 {
                let mut t = home;
                t[axis][3] = x;
                assert_eq!(ik(&t), 0, "{name}: translation {x:e} on axis {axis}");
                t[axis][3] = -x;
                assert_eq!(ik(&t), 0, "{name}: translation {:e} on axis {axis}", -x);
            }
        }
    }
}

#[test]
fn wrist_singularity_gives_a_valid_configuration() {
    // q5 = 0: the wrist axes 4 and 6 align; the answer keeps joint 6 at 0.
    let q = [0.4, -1.1, 1.3, 0.5, 0.0, 0.9];
    let target = ur5::fk(&q);
    let sols = ur5::ik(&target);
    assert!(!sols.is_empty());
    for s in sols.as_slice() {
        assert!(max_diff(&ur5::fk(s), &target, 0..4) < 1e-9, "{s:?}");
    }
    let q5 = [0.3, -0.9, 1.2, 0.4, 0.0];
    let t5 = excavator5::fk(&q5);
    let s5 = excavator5::ik(&t5);
    assert!(!s5.is_empty());
    for s in s5.as_slice() {
        assert!(max_diff(&excavator5::fk(s), &t5, 2..4) < 1e-9, "{s:?}");
    }
}

#[test]
fn solutions_carry_branches_limits_and_a_closest_choice() {
    let q = [0.4, -1.1, 1.3, 0.5, 0.7, 0.9];
    let sols = ur5::ik(&ur5::fk(&q));
    assert_eq!(sols.len(), 8);
    let mut seen = std::collections::HashSet::new();
    for i in 0..sols.len() {
        let b = sols.branch(i).unwrap();
        seen.insert((b.shoulder, b.wrist, b.elbow));
        assert!(sols.is_within_limits(i));
    }
    assert_eq!(seen.len(), 8, "eight distinct branches");
    let closest = sols.closest(&q).unwrap();
    assert!(closest.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9));
    assert_eq!(sols.within_limits().count(), 8);
}

/// A calibrated arm's solutions keep the nominal closed form's branch
/// names through the polish (eight distinct, the target away from the
/// nominal structure's singularities); the general solver's roots have none.
#[test]
fn calibrated_solutions_keep_their_branches_and_general_ones_have_none() {
    let q = [0.4, -1.1, 1.3, 0.5, 0.7, 0.9];
    let sols = ur10e_calibrated::ik(&ur10e_calibrated::fk(&q));
    assert_eq!(sols.len(), 8);
    let seen: std::collections::HashSet<_> = (0..8)
        .map(|i| {
            let b = sols.branch(i).expect("a branch name");
            (b.shoulder, b.wrist, b.elbow)
        })
        .collect();
    assert_eq!(seen.len(), 8, "eight distinct branches");
    let sols = general6r::ik(&general6r::fk(&q));
    assert!(!sols.is_empty());
    assert!((0..sols.len()).all(|i| sols.branch(i).is_none()));
}

#[test]
fn the_trait_gives_the_module_solutions() {
    use dhgen_generated::dhgen_runtime::ClosedFormIk;
    let q = [0.4, -1.1, 1.3, 0.5, 0.7, 0.9];
    let target = ur5::fk(&q);
    let via_trait = dhgen_generated::Ur5.ik(&dhgen_generated::pose(target));
    let direct = ur5::ik(&target);
    assert_eq!(via_trait.len(), direct.len());
    for (a, b) in via_trait.as_slice().iter().zip(direct.as_slice()) {
        assert!(a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12));
    }
}

#[test]
fn planar2_round_trip() {
    let mut rng = SplitMix64::new(0x0c3);
    let mut misses = 0;
    for _ in 0..CONFIGS {
        let q = rng.within(&planar2::LIMITS, std::f64::consts::PI);
        let target = planar2::fk(&q);
        let sols = planar2::ik(&target);
        for s in sols.as_slice() {
            assert!(max_diff(&planar2::fk(s), &target, 0..4) < 1e-9);
        }
        if !sols
            .as_slice()
            .iter()
            .any(|s| s.iter().zip(&q).all(|(a, b)| angle_diff(*a, *b) < 1e-7))
        {
            assert!(
                q[1].sin().abs() < 1e-6,
                "misses {q:?}: {:?}",
                sols.as_slice()
            );
            misses += 1;
        }
    }
    eprintln!("planar2: {misses} misses in {CONFIGS}");
    assert!(misses as f64 <= 1e-4 * CONFIGS as f64);
}

/// Near a singular configuration: the geometric Jacobian's smallest
/// singular value below 1e-5. There the pose pins q down only to about
/// 1e-16 / sigma_min, and a round trip to 1e-7 cannot be asked for.
fn near_singular(j: &[[f64; 6]; 6]) -> bool {
    let m = dhgen_generated::dhgen_runtime::nalgebra::Matrix6::<f64>::from_fn(|r, c| j[r][c]);
    (m.transpose() * m).symmetric_eigen().eigenvalues.min() < 1e-10
}

/// A six-joint arm's generated functions, for the round trip.
struct Arm {
    name: &'static str,
    limits: [[f64; 2]; 6],
    prismatic: [bool; 6],
    fk: fn(&[f64; 6]) -> [[f64; 4]; 4],
    jacobian: fn(&[f64; 6]) -> [[f64; 6]; 6],
    ik: fn(&[[f64; 4]; 4]) -> Vec<[f64; 6]>,
    /// Where a miss is allowed (by default: near a singularity).
    excused: fn(&[f64; 6], &[[f64; 6]; 6]) -> bool,
    /// The largest fraction of misses allowed.
    miss_rate: f64,
}

macro_rules! arm {
    ($m:ident) => {{
        use dhgen_generated::$m;
        Arm {
            name: stringify!($m),
            limits: $m::LIMITS,
            prismatic: $m::PRISMATIC,
            fk: $m::fk,
            jacobian: $m::jacobian,
            ik: |t| $m::ik(t).as_slice().to_vec(),
            excused: |_, j| near_singular(j),
            miss_rate: 1e-4,
        }
    }};
}

/// A general 6R arm: a root of the eliminant may be lost where two meet
/// (near a singularity, to within the polynomial's resolution), so a miss
/// is allowed anywhere, at most 1e-3 of them.
macro_rules! general_arm {
    ($m:ident) => {{
        let mut arm = arm!($m);
        arm.excused = |_, _| true;
        arm.miss_rate = 1e-3;
        arm
    }};
}

/// Round trip of a six-joint arm over `CONFIGS` configurations within its
/// limits: every solution reproduces the pose to 1e-9, and q is among them
/// (1e-7) except within 1e-5 of a singularity; at most 1e-4 misses.
fn six_joint_round_trip(arm: Arm, seed: u64) {
    // Revolute joints compare up to whole turns, prismatic ones as lengths.
    let diff = |j: usize, a: f64, b: f64| {
        if arm.prismatic[j] {
            (a - b).abs()
        } else {
            angle_diff(a, b)
        }
    };
    let mut rng = SplitMix64::new(seed);
    let mut misses = 0;
    let mut count = 0;
    for _ in 0..CONFIGS {
        let q = rng.within(&arm.limits, 2.0 * std::f64::consts::PI);
        let target = (arm.fk)(&q);
        let sols = (arm.ik)(&target);
        count += sols.len();
        for s in &sols {
            assert!(s.iter().all(|x| x.is_finite()), "{s:?}");
            let err = max_diff(&(arm.fk)(s), &target, 0..4);
            assert!(err < 1e-9, "{}: {s:?} for {q:?} off by {err:e}", arm.name);
        }
        if !sols
            .iter()
            .any(|s| (0..6).all(|j| diff(j, s[j], q[j]) < 1e-7))
        {
            assert!(
                (arm.excused)(&q, &(arm.jacobian)(&q)),
                "{}: misses {q:?}: {sols:?}",
                arm.name
            );
            misses += 1;
        }
    }
    eprintln!(
        "{}: {misses} misses in {CONFIGS}; {:.2} solutions per target",
        arm.name,
        count as f64 / CONFIGS as f64
    );
    assert!(misses as f64 <= arm.miss_rate * CONFIGS as f64);
}

#[test]
fn puma560_round_trip() {
    six_joint_round_trip(arm!(puma560), 0x0c4);
}

/// The RX-90 is described in modified DH: its closed form goes through the
/// rewriting as a standard chain.
#[test]
fn rx90_round_trip() {
    six_joint_round_trip(arm!(rx90), 0x90);
}

/// ABB's IRB 2400: a spherical wrist with a shoulder offset a1 = 0.1 m.
#[test]
fn irb2400_round_trip() {
    six_joint_round_trip(arm!(irb2400), 0x2400);
}

/// The Stanford arm: a spherical wrist on an RRP arm (joint 3 prismatic).
#[test]
fn stanford_round_trip() {
    six_joint_round_trip(arm!(stanford), 0x57a);
}

/// Robotics Toolbox's Stanford arm: its a3 = 0.0203 m keeps it off the
/// DH-aligned Stanford type; the general decomposition solves it.
#[test]
fn stanford_rtb_round_trip() {
    six_joint_round_trip(arm!(stanford_rtb), 0x57b);
}

/// A spherical shoulder: solved on the chain read backwards.
#[test]
fn shoulder6_round_trip() {
    six_joint_round_trip(arm!(shoulder6), 0x5d6);
}

/// A spherical wrist on an arm whose first three axes are in general
/// position: the meeting-axes decomposition's quartic split.
#[test]
fn wrist_general6_round_trip() {
    six_joint_round_trip(arm!(wrist_general6), 0x3e6);
}

/// Three parallel axes with an oblique offset wrist: the three-parallel
/// decomposition's quartic.
#[test]
fn parallel_offset6_round_trip() {
    six_joint_round_trip(arm!(parallel_offset6), 0x3a6);
}

/// Kinova's Jaco 2 (a curved wrist): the general 6R solver.
#[test]
fn jaco2_round_trip() {
    six_joint_round_trip(general_arm!(jaco2), 0x1ac0);
}

/// A CRX-type offset wrist: the general 6R solver.
#[test]
fn crx_type_round_trip() {
    six_joint_round_trip(general_arm!(crx_type), 0xc7c);
}

/// A 6R arm with no special structure: the general 6R solver.
#[test]
fn general6r_round_trip() {
    six_joint_round_trip(general_arm!(general6r), 0x6e6);
}

#[test]
fn ur5_round_trip() {
    six_joint_round_trip(arm!(ur5), 0x0c1);
}

/// Round trip of a seven-joint arm with its free joint held at the
/// configuration's own value: every solution keeps that joint, reproduces the
/// pose to 1e-9, and q is among them except where the other six joints'
/// Jacobian is singular (1e-5).
macro_rules! seven_joint_round_trip {
    ($m:ident, $seed:expr) => {{
        use dhgen_generated::$m;
        let f = $m::IK_FREE_JOINT;
        let mut rng = SplitMix64::new($seed);
        let (mut misses, mut count) = (0, 0);
        for _ in 0..CONFIGS {
            let q = rng.within(&$m::LIMITS, 2.0 * std::f64::consts::PI);
            let target = $m::fk(&q);
            let sols = $m::ik_free(&target, q[f]);
            count += sols.len();
            for s in sols.as_slice() {
                assert_eq!(s[f], q[f]);
                let err = max_diff(&$m::fk(s), &target, 0..4);
                assert!(err < 1e-9, "{s:?} for {q:?} off by {err:e}");
            }
            let found = sols
                .as_slice()
                .iter()
                .any(|s| s.iter().zip(&q).all(|(a, b)| angle_diff(*a, *b) < 1e-7));
            if !found {
                let j = $m::jacobian(&q);
                let six: [[f64; 6]; 6] = std::array::from_fn(|r| {
                    std::array::from_fn(|c| j[r][if c < f { c } else { c + 1 }])
                });
                assert!(near_singular(&six), "misses {q:?}: {:?}", sols.as_slice());
                misses += 1;
            }
        }
        eprintln!(
            "{}: {misses} misses in {CONFIGS}; {:.2} solutions per target",
            stringify!($m),
            count as f64 / CONFIGS as f64
        );
        assert!(misses as f64 <= 1e-4 * CONFIGS as f64);
    }};
}

/// KUKA LBR iiwa 14: joint 3 held.
#[test]
fn iiwa14_round_trip_with_joint_3_held() {
    assert_eq!(dhgen_generated::iiwa14::IK_FREE_JOINT, 2);
    seven_joint_round_trip!(iiwa14, 0x14);
}

/// Franka Panda: joint 7 held.
#[test]
fn panda_round_trip_with_joint_7_held() {
    assert_eq!(dhgen_generated::panda::IK_FREE_JOINT, 6);
    seven_joint_round_trip!(panda, 0xfa);
}

/// A calibrated UR10e (every DH entry off by up to 2e-4): the nominal UR
/// closed form polished by Newton's method on the real table, and near the
/// nominal structure's singularities the general solver on the real table
/// as well. Held to the closed forms' standard: misses only near a singular
/// configuration, at most 1 in 10,000.
#[test]
fn ur10e_calibrated_round_trip() {
    six_joint_round_trip(arm!(ur10e_calibrated), 0x10e);
}

/// Each module says which structure its closed form was derived from.
#[test]
fn modules_state_their_method() {
    use dhgen_generated::{crx_type, iiwa14, jaco2, shoulder6, stanford_rtb, ur10e_calibrated};
    assert!(ur5::IK_METHOD.starts_with("UR type"), "{}", ur5::IK_METHOD);
    for m in [jaco2::IK_METHOD, crx_type::IK_METHOD] {
        assert!(m.contains("Raghavan-Roth"), "{m}");
    }
    assert_eq!(jaco2::MAX_IK_SOLUTIONS, 16);
    assert_eq!(ur5::MAX_IK_SOLUTIONS, 8);
    assert!(stanford_rtb::IK_METHOD.contains("joint 3 prismatic"));
    assert!(shoulder6::IK_METHOD.contains("spherical shoulder"));
    assert!(iiwa14::IK_METHOD.contains("joint 3 held"));
    assert!(ur10e_calibrated::IK_METHOD.starts_with("calibrated"));
}

/// Bad and degenerate targets on the subproblem solvers: a target out of
/// reach or with NaN gives no solution; a singular configuration (two joint
/// axes aligned) gives a finite set on the target, without near-duplicates
/// (no two solutions within 1e-6 on every joint). Near one (the axes 1e-9
/// to 1e-6 rad from aligned), where a subproblem's roots lose digits, every
/// solution still reaches the target to 1e-12 (the solvers refine them on
/// the chain: the closed form alone is up to 1.3e-8 off there).
#[test]
fn subproblem_solvers_on_bad_and_singular_targets() {
    use dhgen_generated::{iiwa14, shoulder6, stanford_rtb};
    fn rows<const N: usize>(set: &[[f64; N]]) -> Vec<Vec<f64>> {
        set.iter().map(|s| s.to_vec()).collect()
    }
    let check_to = |tolerance: f64,
                    name: &str,
                    sols: &[Vec<f64>],
                    target: &[[f64; 4]; 4],
                    fk: &dyn Fn(&[f64]) -> [[f64; 4]; 4]| {
        assert!(
            !sols.is_empty(),
            "{name}: the configuration itself is a solution"
        );
        for (i, s) in sols.iter().enumerate() {
            assert!(s.iter().all(|x| x.is_finite()), "{name}: {s:?}");
            let off = max_diff(&fk(s), target, 0..4);
            assert!(off < tolerance, "{name}: {s:?} off target by {off:e}");
            for t in &sols[..i] {
                let far = s.iter().zip(t).any(|(a, b)| angle_diff(*a, *b) > 1e-6);
                assert!(far, "{name}: near-duplicates {s:?} and {t:?}");
            }
        }
    };
    let check =
        |name: &str,
         sols: &[Vec<f64>],
         target: &[[f64; 4]; 4],
         fk: &dyn Fn(&[f64]) -> [[f64; 4]; 4]| { check_to(1e-9, name, sols, target, fk) };
    let far_and_nan = |t: [[f64; 4]; 4]| {
        let mut far = t;
        far[0][3] += 10.0;
        let mut nan = t;
        nan[2][3] = f64::NAN;
        [far, nan]
    };
    // Stanford (RTB): q5 = 0 aligns the wrist's first and last axes.
    let q = [0.3, 0.5, 0.6, 0.4, 0.0, 0.2];
    let t = stanford_rtb::fk(&q);
    let sols: Vec<Vec<f64>> = stanford_rtb::ik(&t)
        .as_slice()
        .iter()
        .map(|s| s.to_vec())
        .collect();
    check("stanford_rtb", &sols, &t, &|s| {
        stanford_rtb::fk(&s.try_into().unwrap())
    });
    // The prism reaches any distance: 10 m away the solutions exist but lie
    // outside its travel.
    let [far, nan] = far_and_nan(t);
    assert_eq!(stanford_rtb::ik(&far).within_limits().count(), 0);
    assert!(stanford_rtb::ik(&nan).is_empty());
    // Spherical shoulder: q2 = 0 aligns axes 1 and 3.
    let q = [0.3, 0.0, 0.6, 0.4, 0.7, 0.2];
    let t = shoulder6::fk(&q);
    let sols: Vec<Vec<f64>> = shoulder6::ik(&t)
        .as_slice()
        .iter()
        .map(|s| s.to_vec())
        .collect();
    check("shoulder6", &sols, &t, &|s| {
        shoulder6::fk(&s.try_into().unwrap())
    });
    for bad in far_and_nan(t) {
        assert!(shoulder6::ik(&bad).is_empty());
    }
    // iiwa with joint 3 held: q2 = 0 and q6 = 0 align axes 1, 3 and 5, 7.
    let q = [0.3, 0.0, 0.4, -1.0, 0.5, 0.0, 0.2];
    let t = iiwa14::fk(&q);
    let sols = rows(iiwa14::ik_free(&t, q[2]).as_slice());
    check("iiwa14", &sols, &t, &|s| iiwa14::fk(&s.try_into().unwrap()));
    for bad in far_and_nan(t) {
        assert!(iiwa14::ik_free(&bad, q[2]).is_empty());
    }
    assert!(iiwa14::ik_free(&t, f64::NAN).is_empty());
    // The same configurations with the aligned joints a little off.
    for eps in [1e-9, 3e-8, 1e-7, 1e-6] {
        let q = [0.3, 0.5, 0.6, 0.4, eps, 0.2];
        let t = stanford_rtb::fk(&q);
        let sols = rows(stanford_rtb::ik(&t).as_slice());
        check_to(1e-12, "stanford_rtb near", &sols, &t, &|s| {
            stanford_rtb::fk(&s.try_into().unwrap())
        });
        let q = [0.3, eps, 0.6, 0.4, 0.7, 0.2];
        let t = shoulder6::fk(&q);
        let sols = rows(shoulder6::ik(&t).as_slice());
        check_to(1e-12, "shoulder6 near", &sols, &t, &|s| {
            shoulder6::fk(&s.try_into().unwrap())
        });
        let q = [0.3, eps, 0.4, -1.0, 0.5, eps, 0.2];
        let t = iiwa14::fk(&q);
        let sols = rows(iiwa14::ik_free(&t, q[2]).as_slice());
        check_to(1e-12, "iiwa14 near", &sols, &t, &|s| {
            iiwa14::fk(&s.try_into().unwrap())
        });
    }
}

/// Bad and degenerate targets on the general 6R solver: out of reach,
/// absurdly far (1e200 m), NaN or not a rigid transform gives no solution;
/// the CRX-type wrist singularity (q5 = 0: axes 4 and 6 parallel, the
/// self-motion of q4 + q6) gives a finite set on the target without
/// near-duplicates.
#[test]
fn general_solver_on_bad_and_singular_targets() {
    use dhgen_generated::{crx_type, general6r, jaco2};
    type Fk = fn(&[f64; 6]) -> [[f64; 4]; 4];
    type Ik = fn(&[[f64; 4]; 4]) -> Vec<[f64; 6]>;
    let arms: [(&str, Fk, Ik); 3] = [
        ("general6r", general6r::fk, |t| {
            general6r::ik(t).as_slice().to_vec()
        }),
        ("jaco2", jaco2::fk, |t| jaco2::ik(t).as_slice().to_vec()),
        ("crx_type", crx_type::fk, |t| {
            crx_type::ik(t).as_slice().to_vec()
        }),
    ];
    let q = [0.3, -0.7, 1.1, 0.4, 0.9, -0.5];
    for (name, fk, ik) in arms {
        let t = fk(&q);
        let mut far = t;
        far[0][3] += 10.0;
        let mut absurd = t;
        absurd[1][3] = 1e200;
        let mut nan = t;
        nan[2][1] = f64::NAN;
        let mut sheared = t;
        sheared[0][1] += 0.1;
        for (what, bad) in [
            ("far", far),
            ("absurd", absurd),
            ("nan", nan),
            ("sheared", sheared),
        ] {
            assert!(
                ik(&bad).is_empty(),
                "{name}: {what} target gave {:?}",
                ik(&bad)
            );
        }
    }
    let q = [0.3, -0.7, 1.1, 0.4, 0.0, -0.5];
    let t = crx_type::fk(&q);
    let sols = crx_type::ik(&t).as_slice().to_vec();
    assert!(!sols.is_empty(), "the singular configuration has solutions");
    for (i, s) in sols.iter().enumerate() {
        assert!(s.iter().all(|x| x.is_finite()), "{s:?}");
        let err = max_diff(&crx_type::fk(s), &t, 0..4);
        assert!(err < 1e-9, "{s:?} off target by {err:e}");
        for u in &sols[..i] {
            let apart = s.iter().zip(u).any(|(a, b)| angle_diff(*a, *b) > 1e-6);
            assert!(apart, "near-duplicates {s:?} and {u:?}");
        }
    }
}

/// `short_arm_round_trip` on a generated module.
macro_rules! short_arm {
    ($m:ident, $what:expr, $seed:expr) => {{
        use dhgen_generated::$m as m;
        let ik = |t: &[[f64; 4]; 4]| m::ik(t).as_slice().to_vec();
        short_arm_round_trip(
            stringify!($m),
            &m::LIMITS,
            &m::PRISMATIC,
            m::fk,
            m::jacobian,
            ik,
            $what,
            $seed,
        );
    }};
}

/// What the closed form of a short arm reaches.
#[derive(Clone, Copy, PartialEq)]
enum Target {
    /// The tool origin only (a three-joint positioning arm).
    Position,
    /// The whole pose (a SCARA, five joints with a two-axis wrist).
    Pose,
}

/// An arm of fewer than six joints: 20,000 random configurations within the
/// limits; every solution reaches the target (its position, or its whole
/// pose) to 1e-9, and the configuration is among them (1e-7) except near a
/// singular one (the smallest singular value of the Jacobian's rows that
/// matter below 1e-5).
#[allow(clippy::too_many_arguments)]
fn short_arm_round_trip<const N: usize>(
    name: &str,
    limits: &[[f64; 2]; N],
    prismatic: &[bool; N],
    fk: fn(&[f64; N]) -> [[f64; 4]; 4],
    jacobian: fn(&[f64; N]) -> [[f64; N]; 6],
    ik: impl Fn(&[[f64; 4]; 4]) -> Vec<[f64; N]>,
    what: Target,
    seed: u64,
) {
    use dhgen_generated::dhgen_runtime::nalgebra::Matrix6;
    let mut rng = SplitMix64::new(seed);
    let (mut misses, mut count) = (0, 0);
    for _ in 0..CONFIGS {
        let q = rng.within(limits, 2.0 * std::f64::consts::PI);
        let target = fk(&q);
        let sols = ik(&target);
        count += sols.len();
        for s in &sols {
            let cols = if what == Target::Position { 3..4 } else { 0..4 };
            let err = max_diff(&fk(s), &target, cols);
            assert!(err < 1e-9, "{name}: {s:?} for {q:?} off by {err:e}");
        }
        let hit = sols.iter().any(|s| {
            (0..N).all(|j| {
                if prismatic[j] {
                    (s[j] - q[j]).abs() < 1e-7
                } else {
                    angle_diff(s[j], q[j]) < 1e-7
                }
            })
        });
        if !hit {
            // J^T J padded to 6 x 6 with ones: its smallest eigenvalue is
            // sigma_min^2 (below 1).
            let j = jacobian(&q);
            let rows = if what == Target::Position { 0..3 } else { 0..6 };
            let jtj = Matrix6::<f64>::from_fn(|r, c| {
                if r < N && c < N {
                    rows.clone().map(|k| j[k][r] * j[k][c]).sum()
                } else {
                    f64::from(u8::from(r == c))
                }
            });
            let sigma = jtj.symmetric_eigen().eigenvalues.min().max(0.0).sqrt();
            assert!(
                sigma < 1e-5,
                "{name}: misses {q:?} (sigma_min {sigma:e}): {sols:?}"
            );
            misses += 1;
        }
    }
    eprintln!(
        "{name}: {misses} misses in {CONFIGS}; {:.2} solutions per target",
        count as f64 / CONFIGS as f64
    );
    assert!(
        misses as f64 <= 1e-4 * CONFIGS as f64,
        "{name}: {misses} misses"
    );
}

/// The SCARA (four joints, the tool origin on axis 4), and a rotation it
/// cannot reach (a tilt of the tool axis) without solution.
#[test]
fn scara_round_trip() {
    short_arm!(scara, Target::Pose, 33);
    use dhgen_generated::scara as m;
    let mut tilted = m::fk(&[0.3, 0.5, 0.1, 0.2]);
    let (c, s) = (0.1f64.cos(), 0.1f64.sin());
    let r: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| tilted[i][j]));
    for i in 0..3 {
        tilted[i][1] = c * r[i][1] - s * r[i][2];
        tilted[i][2] = s * r[i][1] + c * r[i][2];
    }
    assert!(m::ik(&tilted).is_empty(), "{:?}", m::ik(&tilted).as_slice());
}

/// Five joints with a pitch-roll wrist (axes 4 and 5 meeting).
#[test]
fn wrist5_round_trip() {
    short_arm!(wrist5, Target::Pose, 34);
}

#[test]
fn oblique3_round_trip() {
    short_arm!(oblique3, Target::Position, 31);
}

#[test]
fn elbow3_round_trip() {
    short_arm!(elbow3, Target::Position, 32);
}

/// A pan-tilt head (two joints, axes square and apart): the tool origin
/// placed on the surface it reaches; a translation moved off that surface
/// (along its normal, the cross product of the Jacobian's position columns)
/// has no solution, and one moved along it still has.
#[test]
fn pan_tilt_round_trip() {
    short_arm!(pan_tilt, Target::Position, 35);
    use dhgen_generated::pan_tilt as m;
    let q = [0.4, -0.3];
    let j = m::jacobian(&q);
    let (u, v) = ([j[0][0], j[1][0], j[2][0]], [j[0][1], j[1][1], j[2][1]]);
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let norm = n.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut off = m::fk(&q);
    for i in 0..3 {
        off[i][3] += 1e-6 * n[i] / norm;
    }
    assert!(m::ik(&off).is_empty(), "{:?}", m::ik(&off).as_slice());
    assert!(!m::ik(&m::fk(&q)).is_empty());
}
