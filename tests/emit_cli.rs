//! `dhgen emit` and its options, through the binary: `--fma`, `--no-std`,
//! `--lean`, `--library-trig` and `--standalone` change what is printed as
//! documented.

use std::process::Command;

fn emit(extra: &[&str]) -> String {
    let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur5.yaml");
    let out = Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .arg("emit")
        .arg(robot)
        .args(extra)
        .output()
        .expect("dhgen runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 source")
}

#[test]
fn emit_options_reach_the_printed_module() {
    let plain = emit(&[]);
    assert!(plain.contains("pub fn coriolis_matrix("));
    assert!(plain.contains("sin_cos_joints(["));
    assert!(!plain.contains("mul_add") && !plain.contains("libm::"));
    assert!(plain.contains("use dhgen_kernels as kernels;") && !plain.contains("mod kernels"));

    let fma = emit(&["--fma"]);
    assert!(fma.contains("f64::mul_add("));
    assert!(
        fma.len() < plain.len(),
        "fused products need no temporaries"
    );

    let fma_no_std = emit(&["--fma", "--no-std"]);
    assert!(fma_no_std.contains("libm::fma(") && !fma_no_std.contains("f64::mul_add("));

    let lean = emit(&["--lean"]);
    assert!(
        !lean.contains("pub fn coriolis_matrix(") && !lean.contains("pub fn regressor_slotine_li(")
    );
    assert!(lean.contains("pub fn mass_matrix("));

    let library = emit(&["--library-trig"]);
    assert!(!library.contains("sin_cos_joints(["));

    // Standalone: every kernel module's text, no dependency on the crate.
    let standalone = emit(&["--standalone"]);
    assert!(standalone.contains("mod kernels {") && !standalone.contains("dhgen_kernels as"));
    for (name, text) in dhgen_kernels::SOURCES {
        assert!(
            standalone.contains(&format!("pub mod {name} {{\n{text}}}")),
            "{name}"
        );
    }
}
