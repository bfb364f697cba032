//! Generated dynamics against the reference model (RNEA, CRBA, Christoffel C
//! from exact dD/dq) for excavator5, ur5, puma560 and iiwa14, in one run, and the
//! generated derivatives and D^-1 (their peer is Pinocchio,
//! `benches/peers/pinocchio`).
//!
//! `cargo bench -p dhgen-benches --bench dynamics`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dhgen_benches::IterKept;
use dhgen_generated::dhgen_runtime::SplitMix64;
use dhgen_generated::dhgen_runtime::dynamics as reference;
use dhgen_generated::dhgen_runtime::nalgebra::{SVector, Vector3};
use dhgen_generated::{Excavator5, Iiwa14, Puma560, Ur5, excavator5, iiwa14, puma560, ur5};

macro_rules! bench_robot {
    ($c:expr, $m:ident, $t:ident) => {{
        let mut rng = SplitMix64::new(3);
        let q = rng.within(&$m::LIMITS, std::f64::consts::PI);
        let qd: [f64; $m::DOF] = rng.array(-1.0, 1.0);
        let qdd: [f64; $m::DOF] = rng.array(-1.0, 1.0);
        let (qv, qdv, qddv) = (SVector::from(q), SVector::from(qd), SVector::from(qdd));
        let chain = $t::reference();
        let blocks = $t::param_blocks();
        let g = Vector3::from($m::GRAVITY);
        let p = $m::PARAMS;
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/inverse_dynamics"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| {
                $m::inverse_dynamics(
                    black_box(&q),
                    black_box(&qd),
                    black_box(&qdd),
                    black_box(&p),
                )
            })
        });
        grp.bench_function("nominal", |b| {
            b.iter_kept(|| {
                $m::inverse_dynamics_nominal(black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        grp.bench_function("reference", |b| {
            b.iter_kept(|| {
                reference::inverse_dynamics(
                    &chain,
                    black_box(&qv),
                    black_box(&qdv),
                    black_box(&qddv),
                    &blocks,
                    &g,
                )
            })
        });
        grp.finish();
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/gravity_torques"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| $m::gravity_torques(black_box(&q), black_box(&p)))
        });
        grp.bench_function("nominal", |b| {
            b.iter_kept(|| $m::gravity_torques_nominal(black_box(&q)))
        });
        grp.bench_function("reference", |b| {
            b.iter_kept(|| reference::gravity_torques(&chain, black_box(&qv), &blocks, &g))
        });
        grp.finish();
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/mass_matrix"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| $m::mass_matrix(black_box(&q), black_box(&p)))
        });
        grp.bench_function("nominal", |b| {
            b.iter_kept(|| $m::mass_matrix_nominal(black_box(&q)))
        });
        grp.bench_function("reference", |b| {
            b.iter_kept(|| reference::mass_matrix(&chain, black_box(&qv), &blocks))
        });
        grp.finish();
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/coriolis_matrix"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| $m::coriolis_matrix(black_box(&q), black_box(&qd), black_box(&p)))
        });
        grp.bench_function("reference", |b| {
            b.iter_kept(|| {
                reference::coriolis_matrix(&chain, black_box(&qv), black_box(&qdv), &blocks)
            })
        });
        grp.finish();
        let tau = $m::inverse_dynamics(&q, &qd, &qdd, &p);
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/inverse_dynamics_derivatives"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| {
                $m::inverse_dynamics_derivatives(
                    black_box(&q),
                    black_box(&qd),
                    black_box(&qdd),
                    black_box(&p),
                )
            })
        });
        grp.bench_function("nominal", |b| {
            b.iter_kept(|| {
                $m::inverse_dynamics_derivatives_nominal(
                    black_box(&q),
                    black_box(&qd),
                    black_box(&qdd),
                )
            })
        });
        grp.finish();
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/mass_matrix_inverse"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| $m::mass_matrix_inverse(black_box(&q), black_box(&p)))
        });
        grp.bench_function("nominal", |b| {
            b.iter_kept(|| $m::mass_matrix_inverse_nominal(black_box(&q)))
        });
        grp.finish();
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/forward_dynamics_derivatives"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| {
                $m::forward_dynamics_derivatives(
                    black_box(&q),
                    black_box(&qd),
                    black_box(&tau),
                    black_box(&p),
                )
            })
        });
        grp.bench_function("nominal", |b| {
            b.iter_kept(|| {
                $m::forward_dynamics_derivatives_nominal(
                    black_box(&q),
                    black_box(&qd),
                    black_box(&tau),
                )
            })
        });
        grp.finish();
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/forward_dynamics"));
        let tauv = SVector::from(tau);
        grp.bench_function("generated", |b| {
            b.iter_kept(|| {
                $m::forward_dynamics(
                    black_box(&q),
                    black_box(&qd),
                    black_box(&tau),
                    black_box(&p),
                )
            })
        });
        grp.bench_function("nominal", |b| {
            b.iter_kept(|| {
                $m::forward_dynamics_nominal(black_box(&q), black_box(&qd), black_box(&tau))
            })
        });
        grp.bench_function("reference", |b| {
            b.iter_kept(|| {
                let bias = reference::inverse_dynamics(
                    &chain,
                    black_box(&qv),
                    black_box(&qdv),
                    &SVector::zeros(),
                    &blocks,
                    &g,
                );
                reference::mass_matrix(&chain, black_box(&qv), &blocks)
                    .cholesky()
                    .map(|c| c.solve(&(black_box(tauv) - bias)))
            })
        });
        grp.finish();
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/regressor"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| $m::regressor(black_box(&q), black_box(&qd), black_box(&qdd)))
        });
        grp.bench_function("base", |b| {
            b.iter_kept(|| $m::base_regressor(black_box(&q), black_box(&qd), black_box(&qdd)))
        });
        grp.bench_function("reference", |b| {
            b.iter_kept(|| {
                reference::regressor(
                    &chain,
                    black_box(&qv),
                    black_box(&qdv),
                    black_box(&qddv),
                    &g,
                )
            })
        });
        grp.finish();
        let mut grp = $c.benchmark_group(concat!(stringify!($m), "/regressor_slotine_li"));
        grp.bench_function("generated", |b| {
            b.iter_kept(|| {
                $m::regressor_slotine_li(
                    black_box(&q),
                    black_box(&qd),
                    black_box(&qd),
                    black_box(&qdd),
                )
            })
        });
        grp.bench_function("reference", |b| {
            b.iter_kept(|| {
                reference::regressor_slotine_li(
                    &chain,
                    black_box(&qv),
                    black_box(&qdv),
                    black_box(&qdv),
                    black_box(&qddv),
                    &g,
                )
            })
        });
        grp.finish();
    }};
}

fn dynamics(c: &mut Criterion) {
    bench_robot!(c, excavator5, Excavator5);
    bench_robot!(c, ur5, Ur5);
    bench_robot!(c, puma560, Puma560);
    bench_robot!(c, iiwa14, Iiwa14);
}

criterion_group!(benches, dynamics);
criterion_main!(benches);
