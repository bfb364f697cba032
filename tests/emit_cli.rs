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
        !lean.contains("pub fn coriolis_matrix(")
            && !lean.contains("pub fn regressor_slotine_li(")
            && !lean.contains("pub fn inverse_dynamics_derivatives(")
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

/// A reader that closes the pipe early (`dhgen emit ... | head -1`) ends the
/// program quietly: exit status 0 and nothing on stderr. `emit` writes about
/// a megabyte, far more than a pipe buffers.
#[test]
fn a_closed_pipe_ends_the_program_quietly() {
    use std::io::Read;
    let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur5.yaml");
    let mut child = Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .args(["emit", robot])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("dhgen runs");
    let mut first = [0u8; 16];
    child
        .stdout
        .take()
        .expect("a pipe")
        .read_exact(&mut first)
        .expect("some output");
    // The read end is dropped here, before the program has written all.
    let out = child.wait_with_output().expect("dhgen ends");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{:?} {stderr}", out.status);
    assert!(stderr.is_empty(), "{stderr}");
}
