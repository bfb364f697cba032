//! Identification of a 6-joint arm (ur5, generated code) from 60 s at 1 kHz
//! of simulated measurements (encoder 2^-20 rev, torque noise 1 % of the
//! peak): filtering, differentiation and decimation, the observation
//! matrix, and the estimates: OLS, WLS, and the physically consistent one.
//!
//! `cargo bench -p dhgen-benches --bench identification`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dhgen_generated::dhgen_runtime::Robot;
use dhgen_generated::{Ur5, ur5};
use dhgen_identification::consistent::{combination_matrix, consistent};
use dhgen_identification::estimate::{Method, estimate, observation};
use dhgen_identification::filter::{Preprocess, prepare};
use dhgen_identification::fourier::Fourier;
use dhgen_identification::record::{Experiment, record};

fn bench(c: &mut Criterion) {
    let robot = Ur5;
    let trajectory = Fourier::random(robot.home().as_slice().to_vec(), &[0.4; 6], 5, 10.0, 7);
    let run = record(robot, &ur5::PRISMATIC, &trajectory, &Experiment::default()).unwrap();
    let options = Preprocess {
        decimate: 10,
        ..Preprocess::default()
    };
    let prior = ur5::base_params(&ur5::PARAMS);
    let base = dhgen_codegen::model::base_params(
        &dhgen_codegen::load(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.yaml"))
            .unwrap()
            .robot,
    )
    .unwrap();
    let k = combination_matrix(&base.combinations, ur5::NUM_PARAMS);
    let mut g = c.benchmark_group("ur5/identify_60s");
    g.sample_size(10);
    g.bench_function("ols", |b| {
        b.iter(|| {
            let data = prepare(black_box(&run.recording), &options).unwrap();
            let obs = observation(&robot, &ur5::BASE_PARAM_INDICES, &data);
            estimate(&obs, Method::Ols, &prior).unwrap()
        })
    });
    g.bench_function("wls", |b| {
        b.iter(|| {
            let data = prepare(black_box(&run.recording), &options).unwrap();
            let obs = observation(&robot, &ur5::BASE_PARAM_INDICES, &data);
            estimate(&obs, Method::Wls, &prior).unwrap()
        })
    });
    g.bench_function("consistent", |b| {
        b.iter(|| {
            let data = prepare(black_box(&run.recording), &options).unwrap();
            let obs = observation(&robot, &ur5::BASE_PARAM_INDICES, &data);
            let wls = estimate(&obs, Method::Wls, &prior).unwrap();
            consistent(&obs, &wls.sigma, &k, &ur5::PARAMS)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
