//! Generated fk and jacobian against the reference model (excavator5, ur5),
//! and the generation time of fk + jacobian for a 12-joint chain.
//!
//! `cargo bench -p dhgen-benches --bench kinematics`; ratios are computed from
//! the medians criterion reports in the same run (see BENCHMARKS.md).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dhgen_benches::IterKept;
use dhgen_codegen::description::{
    Actuator, Convention, DhRow, Joint, JointKind, Robot as Description,
};
use dhgen_generated::dhgen_runtime::SplitMix64;
use dhgen_generated::dhgen_runtime::nalgebra::SVector;
use dhgen_generated::{Excavator5, Puma560, Ur5, excavator5, puma560, ur5};

macro_rules! bench_robot {
    ($c:expr, $m:ident, $t:ident) => {{
        let mut rng = SplitMix64::new(42);
        let q = rng.within(&$m::LIMITS, std::f64::consts::PI);
        let qv = SVector::from(q);
        let reference = $t::reference();
        let mut g = $c.benchmark_group(concat!(stringify!($m), "/fk"));
        g.bench_function("generated", |b| b.iter_kept(|| $m::fk(black_box(&q))));
        g.bench_function("reference", |b| {
            b.iter_kept(|| reference.fk(black_box(&qv)))
        });
        g.finish();
        let mut g = $c.benchmark_group(concat!(stringify!($m), "/jacobian"));
        g.bench_function("generated", |b| b.iter_kept(|| $m::jacobian(black_box(&q))));
        g.bench_function("reference", |b| {
            b.iter_kept(|| reference.jacobian(black_box(&qv)))
        });
        g.finish();
    }};
}

/// The same UR5 in k 0.32 (a peer): forward kinematics of the tool.
fn k_peer(c: &mut Criterion) {
    let chain = dhgen_benches::ur5_k_chain();
    let mut rng = SplitMix64::new(42);
    let q = rng.within(&ur5::LIMITS, std::f64::consts::PI);
    chain.set_joint_positions(&q).unwrap();
    let t = chain.end_transform();
    let g = ur5::fk(&q);
    assert!(
        (t.translation.vector[0] - g[0][3]).abs() < 1e-12,
        "k and dhgen disagree"
    );
    let mut grp = c.benchmark_group("ur5/fk");
    grp.bench_function("k", |b| {
        b.iter_kept(|| {
            chain.set_joint_positions_unchecked(black_box(&q));
            chain.end_transform()
        })
    });
    grp.finish();
}

fn kinematics(c: &mut Criterion) {
    bench_robot!(c, excavator5, Excavator5);
    bench_robot!(c, ur5, Ur5);
    bench_robot!(c, puma560, Puma560);
}

/// A general 12-joint chain: no right angles, no zero lengths, mixed joints.
fn chain12() -> Description {
    let mut rng = SplitMix64::new(12);
    Description {
        name: "chain12".into(),
        description: String::new(),
        convention: Convention::Standard,
        gravity: [0.0, 0.0, -9.81],
        joints: (0..12)
            .map(|i| Joint {
                name: format!("j{i}"),
                kind: if i % 4 == 3 {
                    JointKind::Prismatic
                } else {
                    JointKind::Revolute
                },
                dh: DhRow {
                    alpha: rng.uniform(-3.0, 3.0),
                    a: rng.uniform(0.1, 0.5),
                    d: rng.uniform(0.1, 0.5),
                    theta: rng.uniform(-3.0, 3.0),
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
            d: 0.1,
            theta: 0.0,
        }),
        payload: None,
    }
}

fn generation(c: &mut Criterion) {
    let robot = chain12();
    let origin = dhgen_codegen::render::Origin {
        label: "chain12.yaml",
        text: "",
    };
    c.bench_function("generate/chain12_fk_jacobian", |b| {
        b.iter_kept(|| {
            let model = dhgen_codegen::derive(black_box(&robot));
            dhgen_codegen::render(&model, origin, Default::default())
        })
    });
}

criterion_group!(benches, kinematics, k_peer, generation);
criterion_main!(benches);
