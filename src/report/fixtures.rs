//! Synthetic runs and scratch directories for the report tests.

use std::path::PathBuf;

use super::Run;

/// Rated payload of the synthetic robot, kg.
pub(crate) const RATED: f64 = 3500.0;

/// A run of a three-joint robot (two revolute, one prismatic) tracking
/// sinusoids for 5 s at `n` samples; the tracking error grows with the
/// payload, the torque saturates at its peaks, and "adaptive" controllers
/// carry a payload estimate converging to the true mass.
pub(crate) fn sinusoid_run(controller: &str, payload_percent: f64, n: usize) -> Run {
    let dt = 5.0 / (n.max(2) - 1) as f64;
    let w = 2.0 * std::f64::consts::PI * 0.4;
    let amp = [0.6, 0.4, 0.3];
    let gain = 1.0
        + payload_percent / 10.0
            * match controller {
                "pd" => 3.0,
                "ct" => 1.0,
                "adaptive" => 0.2,
                _ => 0.1,
            };
    let eps = [0.004 * gain, 0.003 * gain, 0.002 * gain];
    let mut run = Run {
        robot: "testbot".into(),
        controller: controller.into(),
        payload_percent,
        payload_mass: payload_percent / 100.0 * RATED,
        joint_names: vec!["boom".into(), "arm".into(), "telescope".into()],
        revolute: vec![true, true, false],
        t: Vec::new(),
        q: Vec::new(),
        q_des: Vec::new(),
        qd: Vec::new(),
        qd_des: Vec::new(),
        tau: Vec::new(),
        saturated: Vec::new(),
        payload_estimate: None,
        stopped: None,
    };
    let mut estimate = Vec::new();
    for i in 0..n {
        let t = i as f64 * dt;
        let mut q = Vec::new();
        let mut q_des = Vec::new();
        let mut qd = Vec::new();
        let mut qd_des = Vec::new();
        let mut tau = Vec::new();
        let mut sat = false;
        for j in 0..3 {
            let phase = j as f64;
            let qdes = amp[j] * (w * t + phase).sin();
            let vdes = amp[j] * w * (w * t + phase).cos();
            let e = eps[j] * (3.0 * w * t).sin() * (-0.3 * t).exp();
            let de = eps[j]
                * (3.0 * w * (3.0 * w * t).cos() - 0.3 * (3.0 * w * t).sin())
                * (-0.3 * t).exp();
            q_des.push(qdes);
            q.push(qdes - e);
            qd_des.push(vdes);
            qd.push(vdes - de);
            let raw =
                1000.0 * (1.0 + payload_percent / 20.0) * (w * t + phase).cos() / (1.0 + phase);
            let limit = 1200.0;
            sat |= raw.abs() > limit;
            tau.push(raw.clamp(-limit, limit));
        }
        run.t.push(t);
        run.q.push(q);
        run.q_des.push(q_des);
        run.qd.push(qd);
        run.qd_des.push(qd_des);
        run.tau.push(tau);
        run.saturated.push(sat);
        estimate.push(run.payload_mass * (1.0 - (-t / 0.8).exp()) + 30.0 * (-t).exp());
    }
    if controller == "adaptive" || controller == "slotine-li" {
        run.payload_estimate = Some(estimate);
    }
    run
}

/// A sweep: every controller at payloads 0, 10 and 20 %.
pub(crate) fn sweep(n: usize) -> Vec<Run> {
    let mut runs = Vec::new();
    for controller in ["pd", "ct", "adaptive", "slotine-li"] {
        for p in [0.0, 10.0, 20.0] {
            runs.push(sinusoid_run(controller, p, n));
        }
    }
    runs
}

/// A fresh, empty scratch directory for one test.
pub(crate) fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dhgen-report-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch directory");
    dir
}

/// Removes a scratch directory, unless `DHGEN_KEEP_FIGURES` is set (to look at them).
pub(crate) fn cleanup(dir: &std::path::Path) {
    if std::env::var_os("DHGEN_KEEP_FIGURES").is_none() {
        let _ = std::fs::remove_dir_all(dir);
    } else {
        eprintln!("kept {}", dir.display());
    }
}
