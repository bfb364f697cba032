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
