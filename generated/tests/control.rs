//! Closed-loop checks on the excavator with generated code: each controller
//! against its theory, and the plant's own physics.

use dhgen_generated::dhgen_runtime::control::{
    AccelerationSource, Adaptation, AdaptiveComputedTorque, ComputedTorque, Controller, Gains,
    Measurement, ModelState, ParameterSet, SlotineLi,
};
use dhgen_generated::dhgen_runtime::dhgen_kernels::params::{FC, FV};
use dhgen_generated::dhgen_runtime::nalgebra::SVector;
use dhgen_generated::dhgen_runtime::sim::{
    Noise, Plant, Sample, SimConfig, payload_direction, run,
};
use dhgen_generated::dhgen_runtime::trajectory::{Reference, Sinusoid};
use dhgen_generated::dhgen_runtime::{Dynamics, JointParams, ReferenceRobot, Robot};
use dhgen_generated::{Excavator5, excavator5};

const N: usize = 5;

fn trajectory() -> Sinusoid<N> {
    Sinusoid {
        center: excavator5::HOME,
        amplitude: [0.6, 0.4, 0.3, 0.3, 0.5],
        omega: [0.9, 1.3, 1.7, 2.1, 2.5],
        phase: [0.0; N],
    }
}

fn without_friction(mut p: [JointParams; N]) -> [JointParams; N] {
    for b in p.iter_mut() {
        b[FV] = 0.0;
        b[FC] = 0.0;
    }
    p
}

/// A friction-free excavator carrying `mass` kg at the tool, and its nominal model.
fn frictionless_plant(mass: f64) -> (Plant<N, Excavator5>, [JointParams; N]) {
    let mut plant = Plant::with_payload(Excavator5, mass, [0.0; 3]);
    plant.params = without_friction(plant.params);
    (plant, without_friction(Excavator5.params()))
}

fn max_error(plant: &Plant<N, Excavator5>, c: &mut impl Controller<N, Excavator5>, dt: f64) -> f64 {
    let cfg = SimConfig {
        dt,
        duration: 5.0,
        record_every: 1,
        ..Default::default()
    };
    let mut worst = 0.0f64;
    run(plant, c, &trajectory(), &cfg, |s| {
        worst = worst.max((s.reference.q - s.q).amax())
    })
    .unwrap();
    worst
}

#[test]
fn computed_torque_with_an_exact_model_tracks_to_the_integration_tolerance() {
    let (plant, nominal) = frictionless_plant(0.0);
    let gains = Gains::critically_damped(10.0);
    let coarse = max_error(
        &plant,
        &mut ComputedTorque {
            gains,
            params: nominal,
            state: ModelState::Measured,
        },
        1e-3,
    );
    let fine = max_error(
        &plant,
        &mut ComputedTorque {
            gains,
            params: nominal,
            state: ModelState::Measured,
        },
        5e-4,
    );
    // The only error left is the torque held over one control period: it
    // scales with the period and is far below the 10 % payload's effect.
    assert!(coarse < 2e-4, "max error {coarse} rad");
    assert!(
        fine < 0.6 * coarse,
        "halving the period: {coarse} -> {fine}"
    );
}

/// A Lyapunov function of a controller's closed loop.
type LyapunovFn<'a, C> = Box<dyn Fn(&C, &Measurement<N>, &Reference<N>) -> f64 + 'a>;

/// Wraps a controller and records its Lyapunov function before each step.
struct Watched<'a, C> {
    inner: &'a mut C,
    lyapunov: LyapunovFn<'a, C>,
    values: Vec<f64>,
}

impl<C: Controller<N, Excavator5>> Controller<N, Excavator5> for Watched<'_, C> {
    fn name(&self) -> &'static str {
        self.inner.name()
    }
    fn step(
        &mut self,
        r: &Excavator5,
        t: f64,
        dt: f64,
        m: &Measurement<N>,
        re: &Reference<N>,
    ) -> SVector<f64, N> {
        self.values.push((self.lyapunov)(self.inner, m, re));
        self.inner.step(r, t, dt, m, re)
    }
}

fn assert_non_increasing(values: &[f64], label: &str) {
    assert!(values.len() > 1000);
    let v0 = values[0];
    // Integration error: the torque is held over each 1 ms period and the law
    // is integrated by explicit Euler one period late. Any single rise stays
    // below 1e-7 V(0) and all rises together below 1e-4 V(0), while V itself
    // falls to less than half (checked below).
    let mut total_rise = 0.0;
    for (k, w) in values.windows(2).enumerate() {
        let rise = (w[1] - w[0]).max(0.0);
        assert!(
            rise <= 1e-7 * v0,
            "{label}: V rose from {} to {} at step {k}",
            w[0],
            w[1]
        );
        total_rise += rise;
    }
    assert!(
        total_rise <= 1e-4 * v0,
        "{label}: V rose by {total_rise} in all"
    );
    assert!(
        values[values.len() - 1] < 0.5 * v0,
        "{label}: V did not decrease"
    );
}

#[test]
fn adaptive_computed_torque_lyapunov_function_is_non_increasing() {
    let (plant, nominal) = frictionless_plant(350.0);
    let truth = plant.params;
    let adaptation = Adaptation::payload(
        nominal,
        payload_direction(&Excavator5, [0.0; 3]),
        1e-3 * 3500.0 * 3500.0,
    );
    let mut c = AdaptiveComputedTorque::new(
        Gains::critically_damped(10.0),
        adaptation,
        1.0,
        1.0,
        AccelerationSource::Plant,
    );
    let mut w = Watched {
        inner: &mut c,
        lyapunov: Box::new(move |c: &AdaptiveComputedTorque<N>, m, r| {
            c.error_energy(&(r.q - m.q), &(r.qd - m.qd)) + c.adaptation.parameter_energy(&truth)
        }),
        values: Vec::new(),
    };
    let cfg = SimConfig {
        duration: 10.0,
        record_every: 1000,
        ..Default::default()
    };
    run(&plant, &mut w, &trajectory(), &cfg, |_| {}).unwrap();
    let values = std::mem::take(&mut w.values);
    drop(w);
    assert_non_increasing(&values, "adaptive");
    assert_eq!(c.adaptation.rejected, 0);
}

#[test]
fn slotine_li_lyapunov_function_is_non_increasing() {
    let (plant, nominal) = frictionless_plant(350.0);
    let truth = plant.params;
    let d0 = Excavator5.mass_matrix(&SVector::from(excavator5::HOME), &nominal);
    let mut c = SlotineLi {
        lambda: SVector::repeat(10.0),
        kd: SVector::from_fn(|i, _| 20.0 * d0[(i, i)]),
        adaptation: Adaptation::payload(
            nominal,
            payload_direction(&Excavator5, [0.0; 3]),
            std::env::var("G")
                .ok()
                .and_then(|x| x.parse().ok())
                .unwrap_or(1e-4)
                * 3500.0
                * 3500.0,
        ),
    };
    let mut w = Watched {
        inner: &mut c,
        // V = 1/2 s^T D s + 1/2 nu~^T Gamma^-1 nu~, D the true inertia.
        lyapunov: Box::new(move |c: &SlotineLi<N>, m, r| {
            let s = c.sliding(m, r);
            let d = Excavator5.mass_matrix(&m.q, &truth);
            0.5 * s.dot(&(d * s)) + 0.5 * c.adaptation.parameter_energy(&truth)
        }),
        values: Vec::new(),
    };
    let dt: f64 = std::env::var("DT")
        .ok()
        .and_then(|x| x.parse().ok())
        .unwrap_or(1e-3);
    let cfg = SimConfig {
        duration: 10.0,
        dt,
        record_every: 1000,
        ..Default::default()
    };
    let mut sat = 0;
    run(&plant, &mut w, &trajectory(), &cfg, |s| {
        if s.saturated {
            sat += 1
        }
    })
    .unwrap();
    let values = std::mem::take(&mut w.values);
    drop(w);
    eprintln!(
        "saturated {sat} rejected {} est {:?}",
        c.adaptation.rejected, c.adaptation.estimate[4]
    );
    eprintln!("truth {:?}", truth[4]);
    assert_non_increasing(&values, "slotine-li");
}

/// Zero torque.
struct Limp;
impl<R: Dynamics<N>> Controller<N, R> for Limp {
    fn name(&self) -> &'static str {
        "limp"
    }
    fn step(
        &mut self,
        _: &R,
        _: f64,
        _: f64,
        _: &Measurement<N>,
        _: &Reference<N>,
    ) -> SVector<f64, N> {
        SVector::zeros()
    }
}

/// The excavator as a reference model with the given gravity and friction.
fn reference_excavator(gravity: [f64; 3], friction: bool) -> ReferenceRobot<N> {
    let params = Excavator5::param_blocks();
    ReferenceRobot {
        name: "excavator5",
        joint_names: excavator5::JOINT_NAMES,
        chain: Excavator5::reference(),
        params: if friction {
            params
        } else {
            without_friction(params)
        },
        gravity,
        home: excavator5::HOME,
        limits: excavator5::LIMITS,
        effort_limits: [f64::INFINITY; N],
    }
}

fn energies(plant: &Plant<N, ReferenceRobot<N>>) -> Vec<f64> {
    let cfg = SimConfig {
        duration: 10.0,
        record_every: 10,
        ..Default::default()
    };
    let mut e = Vec::new();
    run(plant, &mut Limp, &trajectory(), &cfg, |s| {
        e.push(plant.kinetic_energy(&s.q, &s.qd) + plant.potential_energy(&s.q))
    })
    .unwrap();
    e
}

#[test]
fn without_torque_friction_or_gravity_energy_is_conserved() {
    let robot = reference_excavator([0.0; 3], false);
    let plant = Plant {
        robot,
        params: robot.params,
    };
    let e = energies(&plant);
    let drift = e.iter().fold(0.0f64, |m, x| m.max((x - e[0]).abs())) / e[0];
    // RK4 at 1 ms: local error O(h^5); over 10 s the drift stays below 1e-9.
    assert!(drift < 1e-9, "relative energy drift {drift:e}");
}

#[test]
fn with_friction_energy_never_increases() {
    let robot = reference_excavator([0.0, 0.0, -9.81], true);
    let plant = Plant {
        robot,
        params: robot.params,
    };
    let e = energies(&plant);
    let scale = e.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for w in e.windows(2) {
        assert!(
            w[1] <= w[0] + 1e-9 * scale,
            "energy rose from {} to {}",
            w[0],
            w[1]
        );
    }
    assert!(e[e.len() - 1] < e[0]);
}

fn recorded(noise: Option<Noise>) -> Vec<Sample<N>> {
    let plant = Plant::with_payload(Excavator5, 350.0, [0.0; 3]);
    let mut c = SlotineLi {
        lambda: SVector::repeat(10.0),
        kd: SVector::repeat(500.0),
        adaptation: Adaptation::new(
            Excavator5.params(),
            ParameterSet::LastLink,
            1e-4,
            3500.0,
            0.15,
        ),
    };
    let cfg = SimConfig {
        duration: 2.0,
        noise,
        ..Default::default()
    };
    let mut out = Vec::new();
    run(&plant, &mut c, &trajectory(), &cfg, |s| out.push(*s)).unwrap();
    out
}

#[test]
fn runs_are_bit_for_bit_deterministic_with_and_without_noise() {
    assert_eq!(recorded(None), recorded(None));
    let noise = Some(Noise {
        q: 1e-4,
        qd: 1e-3,
        seed: 9,
    });
    let (a, b) = (recorded(noise), recorded(noise));
    assert_eq!(a, b);
    assert_ne!(a, recorded(None));
    assert!(a.iter().all(|s| s.q.iter().all(|x| x.is_finite())));
}

/// Asks for more torque than any joint has, in alternating directions.
struct Greedy;
impl<R: Dynamics<N>> Controller<N, R> for Greedy {
    fn name(&self) -> &'static str {
        "greedy"
    }
    fn step(
        &mut self,
        _: &R,
        t: f64,
        _: f64,
        _: &Measurement<N>,
        _: &Reference<N>,
    ) -> SVector<f64, N> {
        SVector::from_fn(|i, _| {
            if (i + (t * 1000.0) as usize).is_multiple_of(2) {
                1e9
            } else {
                -1e9
            }
        })
    }
}

#[test]
fn torque_saturates_at_the_effort_limits_and_is_reported() {
    let plant = Plant::with_payload(Excavator5, 0.0, [0.0; 3]);
    let cfg = SimConfig {
        duration: 0.05,
        record_every: 1,
        ..Default::default()
    };
    let limits = Excavator5.effort_limits();
    let mut samples = 0;
    run(&plant, &mut Greedy, &trajectory(), &cfg, |s| {
        samples += 1;
        assert!(s.saturated);
        for (tau, limit) in s.tau.iter().zip(&limits) {
            assert_eq!(tau.abs(), *limit);
        }
    })
    .unwrap();
    assert_eq!(samples, 51);
}

#[test]
fn payload_adds_a_point_mass_at_the_tool() {
    // An independent check of the parallel-axis bookkeeping: a point mass m at
    // the tool origin adds m Jv^T Jv to D, Jv the linear rows of the tool Jacobian.
    let m = 350.0;
    let plant = Plant::with_payload(Excavator5, m, [0.0; 3]);
    let mut rng = dhgen_generated::dhgen_runtime::SplitMix64::new(4);
    for _ in 0..50 {
        let q = SVector::from(rng.within(&excavator5::LIMITS, 3.0));
        let d_plant = Excavator5.mass_matrix(&q, &plant.params);
        let d_nominal = Excavator5.mass_matrix(&q, &Excavator5.params());
        let jv = Excavator5.jacobian(&q).fixed_rows::<3>(0).into_owned();
        let want = d_nominal + jv.transpose() * jv * m;
        assert!(
            (d_plant - want).amax() < 1e-9 * want.amax(),
            "{d_plant} vs {want}"
        );
    }
}

#[test]
fn adaptive_law_with_a_filtered_acceleration_estimate_also_learns_the_payload() {
    let plant = Plant::with_payload(Excavator5, 350.0, [0.0; 3]);
    let adaptation = Adaptation::payload(
        Excavator5.params(),
        payload_direction(&Excavator5, [0.0; 3]),
        1e-3 * 3500.0 * 3500.0,
    );
    let mut c = AdaptiveComputedTorque::new(
        Gains::critically_damped(10.0),
        adaptation,
        1.0,
        1.0,
        AccelerationSource::Filtered(0.01),
    );
    let cfg = SimConfig {
        duration: 10.0,
        ..Default::default()
    };
    let mut last = 0.0;
    run(&plant, &mut c, &trajectory(), &cfg, |s| {
        last = s.payload_estimate.unwrap()
    })
    .unwrap();
    // Moving towards the true 350 kg, not there yet (the paper's law is slow here).
    assert!(last > 50.0 && last < 400.0, "estimate {last}");
}

#[test]
fn base_parameter_form_tracks_the_unknown_payload() {
    // 10 % payload, friction on: Slotine-Li adapting only the base parameters
    // (BASE_PARAM_INDICES) holds the tracking error far below nominal computed torque.
    let plant = Plant::with_payload(Excavator5, 350.0, [0.0; 3]);
    let nominal = Excavator5.params();
    let d0 = Excavator5.mass_matrix(&SVector::from(excavator5::HOME), &nominal);
    let rms = |c: &mut dyn Controller<N, Excavator5>| {
        struct B<'a>(&'a mut dyn Controller<N, Excavator5>);
        impl Controller<N, Excavator5> for B<'_> {
            fn name(&self) -> &'static str {
                self.0.name()
            }
            fn step(
                &mut self,
                r: &Excavator5,
                t: f64,
                dt: f64,
                m: &Measurement<N>,
                re: &Reference<N>,
            ) -> SVector<f64, N> {
                self.0.step(r, t, dt, m, re)
            }
        }
        let cfg = SimConfig {
            duration: 20.0,
            ..Default::default()
        };
        let (mut se, mut n) = (0.0, 0.0);
        run(&plant, &mut B(c), &trajectory(), &cfg, |s| {
            if s.t > 5.0 {
                let e = s.reference.q - s.q;
                se += e[0] * e[0] + e[1] * e[1];
                n += 1.0;
            }
        })
        .unwrap();
        (se / n).sqrt()
    };
    let ct = rms(&mut ComputedTorque {
        gains: Gains::critically_damped(10.0),
        params: nominal,
        state: ModelState::Measured,
    });
    let mut sl = SlotineLi {
        lambda: SVector::repeat(10.0),
        kd: SVector::from_fn(|i, _| 20.0 * d0[(i, i)]),
        adaptation: Adaptation::base(nominal, &excavator5::BASE_PARAM_INDICES, 1e-3, 3500.0, 0.15),
    };
    assert_eq!(Controller::<N, Excavator5>::payload_estimate(&sl), None);
    let base = rms(&mut sl);
    assert!(
        base < 0.3 * ct,
        "base form {base} rad against computed torque {ct} rad"
    );
    // Here the projection engages: some updates would make D^ indefinite and
    // are refused (about 8 % of the 20,000 steps when this was written).
    assert!(
        sl.adaptation.rejected < 20_000 / 4,
        "{} rejected",
        sl.adaptation.rejected
    );
}
