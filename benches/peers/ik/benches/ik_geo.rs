//! dhgen's generated IK against the `ik-geo` crate on the same arms, in the
//! same run.
//!
//! For every arm, each of ik-geo's eight decompositions is tried on 40
//! random targets; the first (closed forms before 1-D and 2-D searches) that
//! finds the target's own configuration on at least 95 % of them, with no
//! exact solution off the target, is the one timed. Its agreement with dhgen
//! (equal solution sets, hits, off-target solutions) is written to
//! `build/ik_geo_agreement.json` before any timing. Each timed call solves
//! one target of 64, in turn.
//!
//! `bash benches/peers/ik/run.sh` (it installs cmake for nlopt first).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dhgen_ik_peers::{
    Agreement, Arm, Frame, Poe, agreement, five_joint_arms, seven_joint_arms, six_joint_arms,
    targets, three_joint_arms,
};
use ik_geo::inverse_kinematics::{self as geo, auxiliary::Kinematics};
use ik_geo::nalgebra::{Matrix3, Vector3};

/// One of ik-geo's solvers for six joints.
type GeoSolver = fn(
    &Matrix3<f64>,
    &Vector3<f64>,
    &Kinematics<6, 7>,
) -> (Vec<ik_geo::nalgebra::Vector6<f64>>, Vec<bool>);

/// ik-geo's decompositions, closed forms first (its README's table).
const SOLVERS: [(&str, GeoSolver); 8] = [
    ("spherical_two_parallel", geo::spherical_two_parallel),
    (
        "spherical_two_intersecting",
        geo::spherical_two_intersecting,
    ),
    ("spherical", geo::spherical),
    (
        "three_parallel_two_intersecting",
        geo::three_parallel_two_intersecting,
    ),
    ("three_parallel", geo::three_parallel),
    ("two_parallel (1-D search)", geo::two_parallel),
    ("two_intersecting (1-D search)", geo::two_intersecting),
    ("gen_six_dof (2-D search)", geo::gen_six_dof),
];

fn kinematics<const N: usize, const M: usize>(poe: &Poe<N>) -> Kinematics<N, M> {
    let mut k = Kinematics::<N, M>::new();
    for i in 0..N {
        k.h.set_column(i, &Vector3::from(poe.h[i]));
    }
    for (i, p) in poe.p.iter().enumerate() {
        k.p.set_column(i, &Vector3::from(*p));
    }
    k
}

fn peer_pose<const N: usize>(poe: &Poe<N>, t: &Frame) -> (Matrix3<f64>, Vector3<f64>) {
    let (r, p) = poe.peer_target(t);
    (Matrix3::from_fn(|a, b| r[a][b]), Vector3::from(p))
}

/// The solutions of `solver` with their least-squares flags.
fn solve6(
    solver: GeoSolver,
    kin: &Kinematics<6, 7>,
    r: &Matrix3<f64>,
    p: &Vector3<f64>,
) -> Vec<([f64; 6], bool)> {
    let (qs, ls) = solver(r, p, kin);
    qs.iter()
        .zip(ls)
        .map(|(q, ls)| (core::array::from_fn(|i| q[i]), ls))
        .collect()
}

/// A seven-joint arm with joint `n` held at `free`: ik-geo's own reduction
/// (`forward_kinematics_partial`), then `solver` on the six joints left.
fn solve7(
    solver: GeoSolver,
    kin: &Kinematics<7, 8>,
    n: usize,
    free: f64,
    r: &Matrix3<f64>,
    p: &Vector3<f64>,
) -> Vec<([f64; 7], bool)> {
    let (kin6, r_6t) = kin.forward_kinematics_partial(free, n, &Matrix3::identity());
    solve6(solver, &kin6, &(r * r_6t.transpose()), p)
        .into_iter()
        .map(|(q6, ls)| {
            let q = core::array::from_fn(|i| match i.cmp(&n) {
                core::cmp::Ordering::Less => q6[i],
                core::cmp::Ordering::Equal => free,
                core::cmp::Ordering::Greater => q6[i - 1],
            });
            (q, ls)
        })
        .collect()
}

/// The first solver that solves the arm (see the module comment), with its
/// agreement with dhgen; failing that, the one that finds most of the
/// targets' configurations without an off-target solution.
fn choose<const N: usize>(
    arm: &Arm<N>,
    sample: &[([f64; N], Frame)],
    mut peer: impl FnMut(GeoSolver, &Frame, &[f64; N]) -> Vec<([f64; N], bool)>,
) -> Option<(usize, Agreement)> {
    let mut best: Option<(usize, Agreement)> = None;
    for (k, (_, solver)) in SOLVERS.iter().enumerate() {
        // ik-geo's searches can panic (an unwrap in `search_1d`) on an arm
        // outside their structure: such a solver counts as not solving it.
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let tried = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            agreement(arm, sample, |t, q| peer(*solver, t, q))
        }));
        std::panic::set_hook(hook);
        let Ok(a) = tried else { continue };
        if std::env::var_os("IK_GEO_VERBOSE").is_some() {
            eprintln!("{} {}: {a:?}", arm.name, SOLVERS[k].0);
        }
        if a.peer_off_target > 0 {
            continue;
        }
        if a.peer_hits * 100 >= a.targets * 95 {
            return Some((k, a));
        }
        if a.peer_hits > best.as_ref().map_or(0, |b| b.1.peer_hits) {
            best = Some((k, a));
        }
    }
    best
}

fn record(
    rows: &mut Vec<serde_json::Value>,
    name: &str,
    solver: Option<usize>,
    a: Option<&Agreement>,
) {
    let mut row = serde_json::json!({ "arm": name, "solver": solver.map(|k| SOLVERS[k].0) });
    if let Some(a) = a {
        row["targets"] = a.targets.into();
        row["dhgen_hits"] = a.dhgen_hits.into();
        row["peer_hits"] = a.peer_hits.into();
        row["equal_sets"] = a.equal_sets.into();
        row["dhgen_off_target"] = a.dhgen_off_target.into();
        row["peer_off_target"] = a.peer_off_target.into();
        row["solutions"] = serde_json::json!([a.solutions.0, a.solutions.1]);
    }
    println!("{row}");
    rows.push(row);
}

/// Chooses ik-geo's solver for `arm`, records the agreement, then times
/// dhgen and (if it has a solver for the arm) ik-geo on the same 64 targets. `solve(solver, pose, free)` is
/// ik-geo's solutions as full configurations, with their least-squares flags.
fn compare<const N: usize>(
    c: &mut Criterion,
    rows: &mut Vec<serde_json::Value>,
    arm: &Arm<N>,
    poe: &Poe<N>,
    solve: impl Fn(GeoSolver, &(Matrix3<f64>, Vector3<f64>), f64) -> Vec<([f64; N], bool)>,
) {
    let free = |q: &[f64; N]| arm.free.map_or(0.0, |f| q[f]);
    let sample = targets(arm, 40, 7);
    let chosen = choose(arm, &sample, |s, t, q| {
        solve(s, &peer_pose(poe, t), free(q))
    });
    record(
        rows,
        arm.name,
        chosen.as_ref().map(|c| c.0),
        chosen.as_ref().map(|c| &c.1),
    );
    let timed: Vec<_> = targets(arm, 64, 11)
        .into_iter()
        .map(|(q, t)| (t, peer_pose(poe, &t), free(&q)))
        .collect();
    let mut g = c.benchmark_group(format!("ik_geo/{}", arm.name));
    let mut i = 0;
    g.bench_function("dhgen", |b| {
        b.iter(|| {
            i = (i + 1) % timed.len();
            (arm.ik_count)(black_box(&timed[i].0), timed[i].2)
        })
    });
    if let Some((k, _)) = chosen {
        let solver = SOLVERS[k].1;
        if k >= 5 {
            g.sample_size(10);
        }
        let mut i = 0;
        g.bench_function("ik_geo", |b| {
            b.iter(|| {
                i = (i + 1) % timed.len();
                solve(solver, black_box(&timed[i].1), timed[i].2).len()
            })
        });
    }
    g.finish();
}

/// dhgen alone on an arm ik-geo does not take (fewer than six joints),
/// timed as in `compare`.
fn dhgen_alone<const N: usize>(c: &mut Criterion, rows: &mut Vec<serde_json::Value>, arm: &Arm<N>) {
    record(rows, arm.name, None, None);
    let timed = targets(arm, 64, 11);
    let mut g = c.benchmark_group(format!("ik_geo/{}", arm.name));
    let mut i = 0;
    g.bench_function("dhgen", |b| {
        b.iter(|| {
            i = (i + 1) % timed.len();
            (arm.ik_count)(black_box(&timed[i].1), 0.0)
        })
    });
    g.finish();
}

fn bench(c: &mut Criterion) {
    let mut rows = Vec::new();
    for arm in six_joint_arms() {
        let poe = Poe::of(&arm);
        let kin = kinematics::<6, 7>(&poe);
        compare(c, &mut rows, &arm, &poe, |s, (r, p), _| {
            solve6(s, &kin, r, p)
        });
    }
    for arm in seven_joint_arms() {
        let poe = Poe::of(&arm);
        let kin = kinematics::<7, 8>(&poe);
        let n = arm.free.expect("seven-joint arms hold a joint");
        compare(c, &mut rows, &arm, &poe, |s, (r, p), free| {
            solve7(s, &kin, n, free, r, p)
        });
    }
    // The short arms: ik-geo has no solver for them; dhgen's figure for the
    // EAIK table.
    for arm in three_joint_arms() {
        dhgen_alone(c, &mut rows, &arm);
    }
    for arm in five_joint_arms() {
        dhgen_alone(c, &mut rows, &arm);
    }
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("build");
    std::fs::create_dir_all(&out).expect("create build/");
    std::fs::write(
        out.join("ik_geo_agreement.json"),
        serde_json::to_string_pretty(&rows).expect("json"),
    )
    .expect("write build/ik_geo_agreement.json");
}

criterion_group!(benches, bench);
criterion_main!(benches);
