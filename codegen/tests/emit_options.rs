//! What the emit options change in a module: `lean` leaves out exactly the
//! Coriolis matrix, the Slotine-Li regressor, the derivatives of the
//! dynamics and D^-1 (and their nominal variants), `library_trig` the batched
//! sine and cosine; the default batches the trigonometry of large functions
//! only.

use dhgen_codegen::{EmitOptions, emit_loaded, load};

fn ur5(options: EmitOptions) -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.yaml");
    emit_loaded(&load(path).unwrap(), options).source
}

/// The text of `pub fn name`, up to its closing brace in column 0.
fn body<'a>(source: &'a str, name: &str) -> &'a str {
    let start = source
        .find(&format!("pub fn {name}("))
        .unwrap_or_else(|| panic!("no {name}"));
    let rest = &source[start..];
    &rest[..rest.find("\n}\n").expect("a closing brace") + 2]
}

#[test]
fn lean_leaves_out_the_heaviest_functions_only() {
    let full = ur5(EmitOptions::default());
    let lean = ur5(EmitOptions {
        lean: true,
        ..EmitOptions::default()
    });
    for f in [
        "coriolis_matrix",
        "regressor_slotine_li",
        "inverse_dynamics_derivatives",
        "mass_matrix_inverse",
        "forward_dynamics_derivatives",
        "inverse_dynamics_derivatives_nominal",
        "mass_matrix_inverse_nominal",
        "forward_dynamics_derivatives_nominal",
    ] {
        assert!(full.contains(&format!("pub fn {f}(")), "{f}");
        assert!(!lean.contains(&format!("pub fn {f}(")), "{f}");
    }
    for f in [
        "fk",
        "jacobian",
        "mass_matrix",
        "gravity_torques",
        "inverse_dynamics",
        "regressor",
        "base_regressor",
        "forward_dynamics",
        "ik",
        "ik_numeric",
    ] {
        assert_eq!(body(&full, f), body(&lean, f), "{f}");
    }
    // Together they are about two thirds of the ur5 module.
    assert!(
        lean.len() * 10 < full.len() * 4,
        "{} vs {}",
        lean.len(),
        full.len()
    );
}

#[test]
fn trigonometry_is_batched_unless_asked_not_to() {
    let batched = ur5(EmitOptions::default());
    for f in ["fk", "jacobian", "inverse_dynamics", "mass_matrix"] {
        let b = body(&batched, f);
        assert!(b.contains("sin_cos_joints(["), "{f}");
        assert!(!b.contains(" sin_cos("), "{f}: a library call left");
        // An even number of lanes (the Jacobian needs five angles: one pad).
        let args = &b[b.find("sin_cos_joints([").unwrap() + 16..];
        let args = &args[..args.find("])").unwrap()];
        assert_eq!(
            args.split(',').filter(|a| !a.trim().is_empty()).count() % 2,
            0,
            "{f}: {args}"
        );
    }
    let library = ur5(EmitOptions {
        library_trig: true,
        ..EmitOptions::default()
    });
    assert!(!library.contains("sin_cos_joints"));
    for f in ["fk", "jacobian", "inverse_dynamics", "mass_matrix"] {
        assert!(body(&library, f).contains("sin_cos("), "{f}");
    }
}

/// A three-joint chain with every inertial parameter non-zero, as an
/// identified set has them: folding the parameters in saves next to nothing.
const DENSE3: &str = "
name: dense3
convention: standard
units: {length: m, angle: rad}
gravity: [0, 0, -9.81]
joints:
  - name: j1
    type: revolute
    alpha: 0.7
    a: 0.3
    d: 0.2
    theta: 0.4
    inertia:
      mass: 3.1
      com: [0.05, -0.04, 0.03]
      tensor: {xx: 0.05, yy: 0.06, zz: 0.07, xy: 0.004, xz: -0.003, yz: 0.002}
    actuator: {inertia: 0.05, viscous: 0.5, coulomb: 0.2}
  - name: j2
    type: revolute
    alpha: -0.9
    a: 0.25
    d: 0.15
    theta: 0.8
    inertia:
      mass: 2.2
      com: [-0.06, 0.02, 0.05]
      tensor: {xx: 0.04, yy: 0.03, zz: 0.05, xy: -0.002, xz: 0.003, yz: 0.001}
    actuator: {inertia: 0.04, viscous: 0.4, coulomb: 0.3}
  - name: j3
    type: revolute
    alpha: 1.1
    a: 0.2
    d: 0.1
    theta: 0.3
    inertia:
      mass: 1.4
      com: [0.03, 0.04, -0.02]
      tensor: {xx: 0.02, yy: 0.025, zz: 0.015, xy: 0.001, xz: 0.002, yz: -0.001}
    actuator: {inertia: 0.03, viscous: 0.3, coulomb: 0.1}
";

const NOMINAL: [(&str, &str); 7] = [
    ("mass_matrix_nominal", "mass_matrix(q, &PARAMS)"),
    ("gravity_torques_nominal", "gravity_torques(q, &PARAMS)"),
    (
        "inverse_dynamics_nominal",
        "inverse_dynamics(q, qd, qdd, &PARAMS)",
    ),
    (
        "forward_dynamics_nominal",
        "forward_dynamics(q, qd, tau, &PARAMS)",
    ),
    (
        "inverse_dynamics_derivatives_nominal",
        "inverse_dynamics_derivatives(q, qd, qdd, &PARAMS)",
    ),
    (
        "mass_matrix_inverse_nominal",
        "mass_matrix_inverse(q, &PARAMS)",
    ),
    (
        "forward_dynamics_derivatives_nominal",
        "forward_dynamics_derivatives(q, qd, tau, &PARAMS)",
    ),
];

#[test]
fn nominal_functions_that_would_save_little_call_their_twin() {
    // The ur5's many zero parameters fold away: every nominal function is
    // written out.
    let full = ur5(EmitOptions::default());
    for (f, call) in NOMINAL {
        assert!(!body(&full, f).contains(call), "ur5 {f}");
    }
    let loaded = dhgen_codegen::parse("dense3.yaml", DENSE3).expect("a valid description");
    let module = emit_loaded(
        &loaded,
        EmitOptions {
            standalone: true,
            ..EmitOptions::default()
        },
    );
    let cost = |name: &str| {
        module
            .functions
            .iter()
            .find(|s| s.name == name)
            .map(|s| s.ops.total())
            .expect("emitted")
    };
    let mut calls = 0;
    for (f, call) in NOMINAL {
        let (b, twin) = (
            body(&module.source, f),
            cost(f.trim_end_matches("_nominal")),
        );
        if b.contains(call) {
            // A call costs what its twin costs.
            calls += 1;
            assert_eq!(cost(f), twin, "{f}");
        } else {
            // Written out only where it saves at least 5 %.
            assert!(
                cost(f) * 100 < twin * 95,
                "dense3 {f}: {} of {twin}",
                cost(f)
            );
        }
    }
    // The derivatives at least gain too little here (the base parameters
    // zero a third of the three links' parameters, which the smaller
    // functions profit from).
    assert!(calls >= 2, "{calls} calls");
    dhgen_codegen::rustc::compile_standalone(&module.source, &["--emit=metadata"], "dense3")
        .expect("the module compiles");
}
