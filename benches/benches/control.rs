//! One control step of each controller on excavator5, generated code against
//! the same controller on the reference model, and the closed-loop
//! simulation's real-time factor (10 s of plant and controller at 1 kHz).
//!
//! `cargo bench -p dhgen-benches --bench control`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dhgen_benches::IterKept;
use dhgen_generated::dhgen_runtime::control::{
    AccelerationSource, Adaptation, AdaptiveComputedTorque, ComputedTorque, Controller, Gains,
    Measurement, ModelState, PdGravity, SlotineLi,
};
use dhgen_generated::dhgen_runtime::nalgebra::SVector;
use dhgen_generated::dhgen_runtime::sim::{Plant, SimConfig, payload_direction, run};
use dhgen_generated::dhgen_runtime::trajectory::{Sinusoid, Trajectory};
use dhgen_generated::dhgen_runtime::{Dynamics, ReferenceRobot};
use dhgen_generated::{Excavator5, excavator5};

const N: usize = 5;

fn reference_robot() -> ReferenceRobot<N> {
    ReferenceRobot {
        name: "excavator5",
        joint_names: excavator5::JOINT_NAMES,
        chain: Excavator5::reference(),
        params: Excavator5::param_blocks(),
        gravity: excavator5::GRAVITY,
        home: excavator5::HOME,
        limits: excavator5::LIMITS,
        effort_limits: excavator5::EFFORT_LIMITS,
    }
}

fn trajectory() -> Sinusoid<N> {
    Sinusoid {
        center: excavator5::HOME,
        amplitude: [0.6, 0.4, 0.3, 0.3, 0.5],
        omega: [0.9, 1.3, 1.7, 2.1, 2.5],
        phase: [0.0; N],
    }
}

fn controllers<R: Dynamics<N>>(robot: &R) -> Vec<(&'static str, Box<dyn Controller<N, R>>)> {
    let nominal = robot.params();
    let gains = Gains::critically_damped(10.0);
    let direction = payload_direction(robot, [0.0; 3]);
    vec![
        (
            "pd",
            Box::new(PdGravity {
                gains,
                params: nominal,
            }),
        ),
        (
            "ct",
            Box::new(ComputedTorque {
                gains,
                params: nominal,
                state: ModelState::Measured,
            }),
        ),
        (
            "adaptive",
            Box::new(AdaptiveComputedTorque::new(
                gains,
                Adaptation::payload(nominal, direction, 1e-3 * 3500.0 * 3500.0),
                1.0,
                1.0,
                AccelerationSource::Plant,
            )),
        ),
        (
            "slotine-li",
            Box::new(SlotineLi {
                lambda: SVector::repeat(10.0),
                kd: SVector::repeat(500.0),
                adaptation: Adaptation::payload(nominal, direction, 1e-4 * 3500.0 * 3500.0),
            }),
        ),
    ]
}

fn step<R: Dynamics<N>>(c: &mut Criterion, label: &str, robot: R) {
    let r = trajectory().at(0.7);
    let m = Measurement {
        q: r.q + SVector::repeat(0.01),
        qd: r.qd,
        qdd_previous: Some(r.qdd),
    };
    for (name, mut ctrl) in controllers(&robot) {
        // Prime the controllers that keep the previous instant.
        ctrl.step(&robot, 0.0, 1e-3, &m, &r);
        let mut g = c.benchmark_group(format!("excavator5/step/{name}"));
        g.bench_function(label, |b| {
            b.iter_kept(|| ctrl.step(&robot, 0.7, 1e-3, black_box(&m), black_box(&r)))
        });
        g.finish();
    }
}

fn steps(c: &mut Criterion) {
    step(c, "generated", Excavator5);
    step(c, "reference", reference_robot());
}

fn real_time(c: &mut Criterion) {
    let plant = Plant::with_payload(Excavator5, 350.0, [0.0; 3]);
    let mut g = c.benchmark_group("excavator5/simulate_10s_slotine_li");
    g.sample_size(10);
    g.bench_function("generated", |b| {
        b.iter_kept(|| {
            let mut ctrl = SlotineLi {
                lambda: SVector::repeat(10.0),
                kd: SVector::repeat(500.0),
                adaptation: Adaptation::payload(
                    Excavator5.params(),
                    payload_direction(&Excavator5, [0.0; 3]),
                    1225.0,
                ),
            };
            let cfg = SimConfig {
                duration: 10.0,
                ..Default::default()
            };
            run(&plant, &mut ctrl, &trajectory(), &cfg, |_| {}).unwrap();
        })
    });
    g.finish();
}

criterion_group!(benches, steps, real_time);
criterion_main!(benches);
