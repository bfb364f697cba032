//! Writes the arms for `eaik_bench.py`: per arm its product of exponentials
//! (as `Poe::of` reads it from the generated code), and 64 random targets
//! with their configurations, dhgen's solutions and those of them that
//! reach the whole pose (all of them but on a positioning arm). A seven-joint arm's held
//! joint takes one value for all its targets (EAIK fixes it when the robot
//! is built).
//!
//! `export OUT.json`

use dhgen_ik_peers::{
    Arm, Poe, five_joint_arms, frame_error, seven_joint_arms, six_joint_arms, targets,
    three_joint_arms,
};
use serde_json::{Value, json};

fn arm_json<const N: usize>(arm: &Arm<N>) -> Value {
    let poe = Poe::of(arm);
    let mut sample = targets(arm, 64, 11);
    if let Some(f) = arm.free {
        let held = 0.5 * (arm.limits[f][0] + arm.limits[f][1]) + 0.3;
        for (q, t) in &mut sample {
            q[f] = held;
            *t = (arm.fk)(q);
        }
    }
    let rows: Vec<Value> = sample
        .iter()
        .map(|(q, t)| {
            let free = arm.free.map_or(0.0, |f| q[f]);
            let all = (arm.ik)(t, free);
            let dhgen: Vec<Vec<f64>> = all.iter().map(|s| s.to_vec()).collect();
            // Those that reach the whole pose (a positioning arm's `ik`
            // places the tool origin only).
            let pose: Vec<Vec<f64>> = all
                .iter()
                .filter(|s| frame_error(&(arm.fk)(s), t) <= 1e-9)
                .map(|s| s.to_vec())
                .collect();
            json!({ "q": q.to_vec(), "target": t, "dhgen": dhgen, "dhgen_pose": pose })
        })
        .collect();
    json!({
        "arm": arm.name,
        "dof": N,
        "free": arm.free,
        "h": poe.h.to_vec(),
        "p": poe.p,
        "r0": poe.r0,
        "targets": rows,
    })
}

fn main() {
    let Some(out) = std::env::args().nth(1) else {
        eprintln!("usage: export OUT.json");
        std::process::exit(2);
    };
    let mut arms: Vec<Value> = six_joint_arms().iter().map(arm_json).collect();
    arms.extend(seven_joint_arms().iter().map(arm_json));
    arms.extend(three_joint_arms().iter().map(arm_json));
    arms.extend(five_joint_arms().iter().map(arm_json));
    let text = serde_json::to_string(&arms).expect("arms as JSON");
    if let Err(e) = std::fs::write(&out, text) {
        eprintln!("export: cannot write {out}: {e}");
        std::process::exit(1);
    }
}
