//! `dhgen simulate` end to end: a short sweep writes its CSVs, figures and
//! table; a description that was not compiled in runs on the reference model
//! and says so; bad arguments are refused cleanly.

use std::path::Path;
use std::process::Command;

fn dhgen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run dhgen")
}

fn temp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("dhgen-sim-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn a_short_sweep_writes_every_output() {
    let out = temp("sweep");
    let o = dhgen(&[
        "simulate",
        "--duration",
        "0.5",
        "--payload",
        "0,10",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        stdout.contains("excavator5: generated code (compiled in)"),
        "{stdout}"
    );
    for c in ["pd", "ct", "adaptive", "slotine-li"] {
        for p in [0, 10] {
            let csv = out.join(format!("excavator5_{c}_payload{p}.csv"));
            let text =
                std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{}: {e}", csv.display()));
            // 0.5 s recorded every 10 ms: 51 rows and a header.
            assert_eq!(text.lines().count(), 52, "{}", csv.display());
            assert!(out.join(format!("excavator5_{c}_payload{p}.png")).exists());
            assert!(stdout.contains(&format!("| {c}")), "{stdout}");
        }
    }
    for f in ["summary.png", "summary.svg", "estimates.png", "summary.md"] {
        assert!(out.join(f).exists(), "{f}");
    }
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_robot_not_compiled_in_runs_on_the_reference_model() {
    let out = temp("fallback");
    std::fs::create_dir_all(&out).unwrap();
    let yaml = out.join("other.yaml");
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/planar2.yaml"))
            .unwrap();
    std::fs::write(&yaml, text.replace("name: planar2", "name: other_arm")).unwrap();
    let o = dhgen(&[
        "simulate",
        yaml.to_str().unwrap(),
        "--duration",
        "0.2",
        "--payload",
        "0",
        "--controller",
        "ct,slotine-li",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        stdout.contains("running on the reference model"),
        "{stdout}"
    );
    assert!(out.join("other_arm_slotine-li_payload0.csv").exists());
    // The base-parameter form needs the generated base parameters.
    let base = dhgen(&[
        "simulate",
        yaml.to_str().unwrap(),
        "--adapt",
        "base",
        "--duration",
        "0.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&base.stderr);
    assert_eq!(base.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("not compiled in"), "{stderr}");
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn bad_arguments_are_refused_without_a_panic() {
    for args in [
        vec!["simulate", "--controller", "magic"],
        vec!["simulate", "--duration=-1"],
        vec!["simulate", "--payload=-5"],
        vec!["simulate", "--payload", "0,0"],
        vec!["simulate", "--payload", "1e20"],
        vec!["simulate", "--duration", "1e6"],
        vec!["simulate", "--duration", "-1"],
        vec!["simulate", "--controller", "pd,pd"],
        vec!["simulate", "--out", "/proc/no/such/dir"],
        vec!["simulate", "tests/malformed/nan.yaml"],
    ] {
        let o = dhgen(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.contains("error") && !stderr.contains("panicked"),
            "{args:?}: {stderr}"
        );
    }
}

/// A run that cannot go on (here the mass matrix of a massless arm is
/// singular at once) fails the command with a non-zero exit and a line
/// naming it, and the summary marks it, beside its payload.
#[test]
fn a_run_that_stops_early_fails_the_sweep_and_is_marked() {
    let out = temp("stopped");
    std::fs::create_dir_all(&out).unwrap();
    let robot = out.join("massless.yaml");
    let link = |name: &str| {
        format!(
            "  - {{name: {name}, alpha: 0, a: 0.5, d: 0, theta: 0, inertia: {{mass: 0, com: [0, 0, 0], tensor: {{xx: 0, yy: 0, zz: 0}}}}}}\n"
        )
    };
    std::fs::write(
        &robot,
        format!(
            "name: massless\nconvention: standard\njoints:\n{}{}",
            link("a"),
            link("b")
        ),
    )
    .unwrap();
    let o = dhgen(&[
        "simulate",
        robot.to_str().unwrap(),
        "--payload",
        "0",
        "--controller",
        "pd",
        "--duration",
        "0.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("1 of 1 runs stopped early"), "{stderr}");
    let summary = std::fs::read_to_string(out.join("summary.md")).expect("a summary");
    let row = summary
        .lines()
        .find(|l| l.starts_with("| pd"))
        .expect("the pd row");
    let cells: Vec<&str> = row.split('|').map(str::trim).collect();
    assert!(cells[3].starts_with("STOPPED"), "{summary}");
    std::fs::remove_dir_all(&out).ok();
}

/// A second sweep into the same directory removes the files the first one
/// wrote (and says so) but nothing else there.
#[test]
fn a_second_sweep_replaces_only_what_the_first_wrote() {
    let out = temp("again");
    let sweep = |payloads: &str| {
        dhgen(&[
            "simulate",
            "--duration",
            "0.05",
            "--controller",
            "pd",
            "--payload",
            payloads,
            "--out",
            out.to_str().unwrap(),
        ])
    };
    assert!(sweep("0,10").status.success());
    let mine = out.join("notes.txt");
    std::fs::write(&mine, "kept").unwrap();
    let second = sweep("4");
    let stderr = String::from_utf8_lossy(&second.stderr);
    assert!(second.status.success(), "{stderr}");
    assert!(stderr.contains("replacing the"), "{stderr}");
    assert!(
        !out.join("excavator5_pd_payload10.csv").exists(),
        "a stale file stayed"
    );
    assert!(out.join("excavator5_pd_payload4.csv").exists());
    assert_eq!(std::fs::read_to_string(&mine).unwrap(), "kept");
    std::fs::remove_dir_all(&out).ok();
}
