//! Every file in tests/malformed/ is rejected by `dhgen check` with exit code
//! 1 and a message naming the line(s) its `# expect-line:` comments give;
//! none makes the program panic.

use std::path::Path;
use std::process::Command;

#[test]
fn every_malformed_file_is_rejected_at_the_right_line() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/malformed");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/malformed")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    files.sort();
    assert!(files.len() >= 20, "only {} malformed files", files.len());
    let mut failures = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).expect("read");
        let expected: Vec<u64> = text
            .lines()
            .filter_map(|l| l.strip_prefix("# expect-line:"))
            .map(|n| n.trim().parse().expect("line number"))
            .collect();
        assert!(
            !expected.is_empty(),
            "{} has no # expect-line",
            file.display()
        );
        let out = Command::new(env!("CARGO_BIN_EXE_dhgen"))
            .arg("check")
            .arg(file)
            .output()
            .expect("run dhgen");
        let stderr = String::from_utf8_lossy(&out.stderr);
        let name = file.file_name().unwrap().to_string_lossy();
        if out.status.code() != Some(1) {
            failures.push(format!("{name}: exit code {:?}", out.status.code()));
        }
        if stderr.contains("panicked") {
            failures.push(format!("{name}: panicked\n{stderr}"));
        }
        // The YAML library's advice to its programmers is not for our users.
        for advice in ["DuplicateKeyPolicy", "Options", "from_str", "Option<"] {
            if stderr.contains(advice) {
                failures.push(format!("{name}: library advice `{advice}`:\n{stderr}"));
            }
        }
        for line in &expected {
            if !stderr.contains(&format!("{name}:{line}:")) {
                failures.push(format!("{name}: no error at line {line}:\n{stderr}"));
            }
        }
        let errors = stderr.lines().filter(|l| l.starts_with("error:")).count();
        if errors != expected.len() {
            failures.push(format!(
                "{name}: {errors} errors, expected {}:\n{stderr}",
                expected.len()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn committed_robots_pass_the_check() {
    for robot in ["excavator5", "ur5", "puma560", "scara", "planar2"] {
        let out = Command::new(env!("CARGO_BIN_EXE_dhgen"))
            .args(["check", &format!("robots/{robot}.yaml")])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("run dhgen");
        assert!(
            out.status.success(),
            "{robot}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            stdout.contains("fk") && stdout.contains("jacobian"),
            "{stdout}"
        );
    }
}

#[test]
fn emit_prints_what_the_builder_writes() {
    let dir = std::env::temp_dir().join(format!("dhgen-emit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for no_std in [false, true] {
        let generated = dhgen_codegen::Builder::new()
            .robot(root.join("robots/ur5.yaml"))
            .out_dir(&dir)
            .no_std(no_std)
            .quiet(true)
            .generate()
            .expect("generate");
        let written = std::fs::read_to_string(&generated[0].path).unwrap();
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_dhgen"));
        cmd.args(["emit", "robots/ur5.yaml"]).current_dir(root);
        if no_std {
            cmd.arg("--no-std");
        }
        let out = cmd.output().unwrap();
        assert!(out.status.success());
        assert_eq!(String::from_utf8_lossy(&out.stdout), written);
        assert_eq!(written.contains("libm::"), no_std);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn kinematics_only_robot_gets_no_dynamics_and_check_says_why() {
    let dir = std::env::temp_dir().join(format!("dhgen-kin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("kin_only.yaml");
    std::fs::write(
        &file,
        "name: kin_only\nconvention: standard\njoints:\n  - {name: a, alpha: 90, a: 0, d: 0.3, theta: 0}\n  - {name: b, alpha: 0, a: 0.5, d: 0, theta: 0}\n",
    )
    .unwrap();
    let check = Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .arg("check")
        .arg(&file)
        .output()
        .unwrap();
    assert!(check.status.success());
    let stdout = String::from_utf8_lossy(&check.stdout);
    assert!(
        stdout.contains("no dynamics emitted: joint(s) a, b have no `inertia` data"),
        "{stdout}"
    );
    let emit = Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .arg("emit")
        .arg(&file)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&emit.stdout);
    assert!(text.contains("pub fn jacobian") && !text.contains("pub fn mass_matrix"));
    std::fs::remove_dir_all(&dir).ok();
}
