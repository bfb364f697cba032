//! `dhgen record` and `dhgen identify` through the binary: a noise-free
//! recording with its derivatives identifies the description's own base
//! parameters (the report's prior column, computed from the YAML by the
//! code generator's combinations), and bad recordings get located errors.

use std::process::{Command, Output};

fn dhgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .args(args)
        .output()
        .expect("dhgen runs")
}

fn robot(name: &str) -> String {
    format!("{}/robots/{name}.yaml", env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("identify_cli");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The report's rows: name, prior, OLS, its deviation, WLS, its deviation.
fn rows(report: &str) -> Vec<(String, [f64; 5])> {
    report
        .lines()
        .skip_while(|l| !l.starts_with("parameter"))
        .skip(1)
        .take_while(|l| !l.starts_with("residual"))
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            let v = |i: usize| f[i].parse::<f64>().unwrap();
            (f[0].to_string(), [v(1), v(2), v(3), v(4), v(5)])
        })
        .collect()
}

#[test]
fn a_noise_free_recording_identifies_the_descriptions_parameters() {
    let csv = scratch("planar2.csv");
    let out = dhgen(&[
        "record",
        &robot("planar2"),
        "-o",
        csv.to_str().unwrap(),
        "--duration",
        "10",
        "--encoder-bits",
        "0",
        "--torque-noise",
        "0",
        "--with-derivatives",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = dhgen(&["identify", &robot("planar2"), csv.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = String::from_utf8(out.stdout).unwrap();
    let rows = rows(&report);
    assert_eq!(rows.len(), 11, "{report}");
    for (name, [prior, ols, _, wls, _]) in &rows {
        // The report prints 7 significant digits.
        for v in [ols, wls] {
            assert!(
                (v - prior).abs() <= 1e-6 * prior.abs().max(1e-3),
                "{name}: {v} against {prior}\n{report}"
            );
        }
    }
}

#[test]
fn bad_recordings_are_refused_with_their_line() {
    let csv = scratch("bad.csv");
    let mut text = String::from("t,q1,q2,tau1,tau2\n");
    for k in 0..40 {
        text.push_str(&format!("{},0.1,0.2,1,2\n", k as f64 * 0.001));
    }
    text = text.replacen("0.005,0.1,0.2,1,2", "0.005,0.1,NaN,1,2", 1);
    std::fs::write(&csv, text).unwrap();
    let out = dhgen(&["identify", &robot("planar2"), csv.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.csv:7: NaN in column `q2`"), "{err}");
    let out = dhgen(&["identify", &robot("ur5"), csv.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("missing column(s) q3, q4, q5, q6"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `dhgen excite` writes a series that `dhgen record --excitation` replays,
/// better conditioned than its random start, and refuses nonsense options.
#[test]
fn an_excitation_is_written_and_replayed() {
    let dir = scratch("excite");
    let out = dhgen(&[
        "excite",
        &robot("planar2"),
        "--out",
        dir.to_str().unwrap(),
        "--evaluations",
        "200",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    // "... : C optimised (...), S for the random start ..."
    let numbers: Vec<f64> = text
        .split(|c: char| c.is_whitespace() || c == ',' || c == '(')
        .filter_map(|w| w.parse().ok())
        .collect();
    assert!(numbers[0] < numbers[2], "{text}");
    let csv = scratch("replayed.csv");
    let json = dir.join("excitation.json");
    let out = dhgen(&[
        "record",
        &robot("planar2"),
        "--excitation",
        json.to_str().unwrap(),
        "--duration",
        "2",
        "-o",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let period = std::fs::read_to_string(dir.join("excitation.csv")).unwrap();
    assert_eq!(
        period.lines().count(),
        10_001,
        "a 10 s period at 1 ms, and the header"
    );
    let out = dhgen(&["excite", &robot("planar2"), "--period", "-1"]);
    assert!(!out.status.success());
    let out = dhgen(&[
        "record",
        &robot("ur5"),
        "--excitation",
        json.to_str().unwrap(),
        "-o",
        csv.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("for a 6-joint robot"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
