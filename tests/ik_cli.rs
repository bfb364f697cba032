//! `dhgen ik`: the planar 2R arm's two closed-form solutions are found, the
//! general six-joint arms' solutions reach their target, bad and
//! unreachable targets exit cleanly with a message.

use std::process::Command;

fn dhgen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run dhgen")
}

#[test]
fn planar_arm_full_pose_has_exactly_its_one_solution() {
    // planar2: a1 = 1 m, a2 = 0.8 m. q = (30, 45) deg reaches
    // x = cos 30 + 0.8 cos 75, y = sin 30 + 0.8 sin 75 with orientation 75 deg.
    // The mirrored elbow, q2' = -45, q1' = 30 + 2 atan2(0.8 sin 45, 1 + 0.8 cos 45),
    // reaches the same point with another orientation (q1' + q2' != 75), so a
    // full pose target has exactly one solution.
    let (q1, q2) = (30f64.to_radians(), 45f64.to_radians());
    let x = q1.cos() + 0.8 * (q1 + q2).cos();
    let y = q1.sin() + 0.8 * (q1 + q2).sin();
    let pose = [x, y, 0.0, 0.0, 0.0, 75.0].map(|v| v.to_string());
    let mut args = vec!["ik", "robots/planar2.yaml", "--pose"];
    args.extend(pose.iter().map(String::as_str));
    let o = dhgen(&args);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let q1_other = 30.0 + 2.0 * (0.8 * q2.sin()).atan2(1.0 + 0.8 * q2.cos()).to_degrees();
    assert!(stdout.contains("1 solution(s)"), "{stdout}");
    assert!(stdout.contains("   30.0000    45.0000"), "{stdout}");
    assert!(!stdout.contains(&format!("{q1_other:>10.4}")), "{stdout}");
}

#[test]
fn bad_and_unreachable_targets_exit_with_a_message() {
    let unreachable = dhgen(&[
        "ik",
        "robots/planar2.yaml",
        "--pose",
        "5",
        "0",
        "0",
        "0",
        "0",
        "0",
    ]);
    let stderr = String::from_utf8_lossy(&unreachable.stderr);
    assert_eq!(unreachable.status.code(), Some(1));
    assert!(stderr.contains("out of reach"), "{stderr}");
    let mut m = vec!["ik", "robots/ur5.yaml", "--matrix"];
    m.extend([
        "2", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1",
    ]);
    let bad = dhgen(&m);
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(bad.status.code(), Some(1));
    assert!(
        stderr.contains("not a rigid transform") && !stderr.contains("panicked"),
        "{stderr}"
    );
    let nan = dhgen(&[
        "ik",
        "robots/ur5.yaml",
        "--pose",
        "NaN",
        "0",
        "0",
        "0",
        "0",
        "0",
    ]);
    assert_eq!(
        nan.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&nan.stderr)
    );
}

/// `dhgen ik` on general six-joint arms (no subproblem structure: the
/// Raghavan-Roth elimination, polished on the reference model): it names the
/// method, lists solutions, and each listed configuration reaches the
/// target on an independent model of the file (the reference DH chain), to
/// the printed precision.
#[test]
fn general_arms_list_solutions_that_reach_the_target() {
    use dhgen_codegen::description::{Convention, JointKind, load};
    use dhgen_runtime::DhChain;
    use dhgen_runtime::nalgebra::{Rotation3, SVector};
    for file in ["robots/general6r.yaml", "robots/jaco2.yaml"] {
        let pose: [f64; 6] = [0.3, 0.2, 0.4, 10.0, 20.0, 30.0];
        let text: Vec<String> = pose.iter().map(|v| v.to_string()).collect();
        let mut args = vec!["ik", file, "--pose"];
        args.extend(text.iter().map(String::as_str));
        let o = dhgen(&args);
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert!(
            o.status.success(),
            "{file}: {stdout}{}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(stdout.contains("Raghavan-Roth"), "{stdout}");
        let r = load(env!("CARGO_MANIFEST_DIR").to_string() + "/" + file)
            .unwrap()
            .robot;
        let rows = std::array::from_fn(|i| {
            let j = r.joints[i].dh;
            [j.alpha, j.a, j.d, j.theta]
        });
        let prismatic = std::array::from_fn(|i| r.joints[i].kind == JointKind::Prismatic);
        let tool = r.tool.map_or([0.0; 4], |t| [t.alpha, t.a, t.d, t.theta]);
        let chain = DhChain::<6>::new(r.convention == Convention::Modified, rows, prismatic, tool);
        let rot = Rotation3::from_euler_angles(
            pose[3].to_radians(),
            pose[4].to_radians(),
            pose[5].to_radians(),
        );
        let mut count = 0;
        for line in stdout.lines().filter(|l| {
            l.trim_start()
                .split(':')
                .next()
                .is_some_and(|k| k.parse::<usize>().is_ok())
        }) {
            let q: Vec<f64> = line
                .split(':')
                .nth(1)
                .unwrap()
                .split_whitespace()
                .take(6)
                .map(|v| v.parse::<f64>().unwrap().to_radians())
                .collect();
            let m = chain.fk(&SVector::<f64, 6>::from_column_slice(&q));
            for i in 0..3 {
                assert!(
                    (m[(i, 3)] - pose[i]).abs() < 1e-5,
                    "{file}: {line}: position {i}"
                );
                for j in 0..3 {
                    assert!(
                        (m[(i, j)] - rot[(i, j)]).abs() < 1e-5,
                        "{file}: {line}: rotation"
                    );
                }
            }
            count += 1;
        }
        assert!(
            count > 0 && stdout.contains(&format!("{count} solution(s)")),
            "{stdout}"
        );
    }
}

/// Negative numbers in every notation a user pastes (`-1.5e-3`, `-.5`, and a
/// matrix printed with `{:e}`) are values, and a target 1e200 m away has no solution rather than bogus ones.
#[test]
fn negative_numbers_and_absurd_targets() {
    let pose = dhgen(&[
        "ik",
        "robots/ur5.yaml",
        "--pose",
        "0.3",
        "-1.5e-3",
        "0.4",
        "-.5",
        "-0",
        "1e1",
    ]);
    let stdout = String::from_utf8_lossy(&pose.stdout);
    assert!(
        pose.status.success(),
        "{}",
        String::from_utf8_lossy(&pose.stderr)
    );
    assert!(stdout.contains("solution(s)"), "{stdout}");
    // A pose of the arm printed with {:e}, pasted back as --matrix.
    let q = [0.4, -1.1, 1.3, 0.5, 0.7, 0.9];
    let robot = dhgen_codegen::load("robots/ur5.yaml")
        .expect("ur5 loads")
        .robot;
    let chain = dhgen_runtime::DhChain::<6>::new(
        false,
        std::array::from_fn(|i| robot.joints[i].dh.to_array()),
        [false; 6],
        [0.0; 4],
    );
    let t = chain.fk(&dhgen_runtime::nalgebra::SVector::from(q));
    let printed: Vec<String> = (0..16)
        .map(|k| format!("{:e}", t[(k / 4, k % 4)]))
        .collect();
    assert!(printed.iter().any(|s| s.starts_with('-')), "{printed:?}");
    let mut args = vec!["ik", "robots/ur5.yaml", "--matrix"];
    args.extend(printed.iter().map(String::as_str));
    let m = dhgen(&args);
    let stdout = String::from_utf8_lossy(&m.stdout);
    assert!(m.status.success(), "{}", String::from_utf8_lossy(&m.stderr));
    let first = q.map(|x| format!("{:.4}", x.to_degrees()));
    assert!(
        stdout
            .lines()
            .any(|l| first.iter().all(|a| l.contains(a.as_str()))),
        "the configuration {first:?} is not among\n{stdout}"
    );
    let far = dhgen(&[
        "ik",
        "robots/ur5.yaml",
        "--pose",
        "1e200",
        "0",
        "0",
        "0",
        "0",
        "0",
    ]);
    let stderr = String::from_utf8_lossy(&far.stderr);
    assert_eq!(
        far.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&far.stdout)
    );
    assert!(
        stderr.contains("within 1e6 m") && !stderr.contains("panicked"),
        "{stderr}"
    );
}

/// Positioning arms (three joints, and a two-joint pan-tilt head): `dhgen
/// check` names the solver, and every configuration `dhgen ik` lists puts
/// the tool origin at the target's position on the reference DH chain (its
/// rotation is not used: an identity rotation is given, which the arm does
/// not reach).
#[test]
fn positioning_arms_place_the_tool_origin() {
    places_the_tool_origin("robots/oblique3.yaml", [0.3, -0.8, 1.2], "positioning arm");
    places_the_tool_origin("robots/pan_tilt.yaml", [0.4, -0.3], "two-joint chain");
}

fn places_the_tool_origin<const N: usize>(file: &str, q: [f64; N], solver: &str) {
    let check = dhgen(&["check", file]);
    let stdout = String::from_utf8_lossy(&check.stdout);
    assert!(stdout.contains(solver), "{stdout}");
    let robot = dhgen_codegen::load(file).expect("loads").robot;
    let chain = dhgen_runtime::DhChain::<N>::new(
        robot.convention == dhgen_codegen::description::Convention::Modified,
        std::array::from_fn(|i| robot.joints[i].dh.to_array()),
        [false; N],
        robot.tool.expect("a tool row").to_array(),
    );
    let t = chain.fk(&dhgen_runtime::nalgebra::SVector::from(q));
    let (x, y, z) = (t[(0, 3)], t[(1, 3)], t[(2, 3)]);
    let pose = [x, y, z, 0.0, 0.0, 0.0].map(|v| format!("{v:e}"));
    let mut args = vec!["ik", file, "--pose"];
    args.extend(pose.iter().map(String::as_str));
    let out = dhgen(&args);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<[f64; N]> = stdout
        .lines()
        .filter(|l| {
            l.trim_start()
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_digit())
                && l.contains(':')
        })
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split(':')
                .nth(1)?
                .split_whitespace()
                .take(N)
                .filter_map(|w| w.parse().ok())
                .collect();
            (v.len() == N).then(|| std::array::from_fn(|i| v[i].to_radians()))
        })
        .collect();
    assert!(!rows.is_empty(), "{stdout}");
    for s in &rows {
        let f = chain.fk(&dhgen_runtime::nalgebra::SVector::from(*s));
        let err = [(0, x), (1, y), (2, z)]
            .iter()
            .fold(0.0f64, |e, &(i, v)| e.max((f[(i, 3)] - v).abs()));
        // The listing rounds angles to 1e-4 deg: about 1e-6 m of position.
        assert!(err < 1e-5, "{s:?} misses the position by {err:e}\n{stdout}");
    }
    let want = q.map(|v| format!("{:.4}", v.to_degrees()));
    assert!(
        stdout
            .lines()
            .any(|l| want.iter().all(|w| l.contains(w.as_str()))),
        "{want:?} not among\n{stdout}"
    );
}
