//! `dhgen record` and `dhgen identify` through the binary: a noise-free
//! recording with its derivatives identifies the description's own base
//! parameters (the report's prior column, computed from the YAML by the
//! code generator's combinations), and bad recordings get located errors.

use std::process::{Command, Output};

fn dhgen(args: &[&str]) -> Output {
    let mut args: Vec<&str> = args.to_vec();
    // Reports into the test's scratch directory, not the working copy's target/.
    let out = scratch("report");
    if args.first() == Some(&"identify") && !args.contains(&"--out") {
        args.extend(["--out", out.to_str().unwrap()]);
    }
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

/// A noise-free 10 s recording of planar2 with its derivatives, at `name`.
fn noise_free_planar2(name: &str) -> std::path::PathBuf {
    let csv = scratch(name);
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
    csv
}

#[test]
fn a_noise_free_recording_identifies_the_descriptions_parameters() {
    let csv = noise_free_planar2("planar2.csv");
    let written = scratch("planar2_identified.yaml");
    let report_dir = scratch("planar2_report");
    let out = dhgen(&[
        "identify",
        &robot("planar2"),
        csv.to_str().unwrap(),
        "--validate",
        csv.to_str().unwrap(),
        "-o",
        written.to_str().unwrap(),
        "--out",
        report_dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = String::from_utf8(out.stdout).unwrap();
    // The identified robot loads without warnings (every link a rigid body)
    // and has the description's base parameters.
    let original = dhgen_codegen::load(robot("planar2")).unwrap().robot;
    let identified = dhgen_codegen::load(&written).unwrap();
    assert!(
        identified.warnings.is_empty(),
        "{}",
        identified.render_warnings()
    );
    let base = dhgen_codegen::model::base_params(&original).unwrap();
    let want = base.values(&dhgen_codegen::params::standard_params(&original).unwrap());
    let got = base.values(&dhgen_codegen::params::standard_params(&identified.robot).unwrap());
    for (g, w) in got.iter().zip(&want) {
        assert!(
            (g - w).abs() <= 1e-6 * w.abs().max(1e-3),
            "{got:?} against {want:?}"
        );
    }
    for f in ["report.md", "validation.png", "validation.svg"] {
        assert!(report_dir.join(f).exists(), "{f}");
    }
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
    // "condition number ... (columns scaled ...): C optimised, S for the random start ..."
    let improved = |stdout: Vec<u8>, which: &str| {
        let text = String::from_utf8(stdout).unwrap();
        let line = text.lines().find(|l| l.contains(which)).unwrap();
        let numbers: Vec<f64> = line
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter_map(|w| w.parse().ok())
            .collect();
        assert!(numbers[0] < numbers[1], "{text}");
    };
    improved(out.stdout, "columns scaled");
    let unscaled = dhgen(&[
        "excite",
        &robot("planar2"),
        "--out",
        scratch("excite-unscaled").to_str().unwrap(),
        "--evaluations",
        "200",
        "--criterion",
        "unscaled",
    ]);
    assert!(unscaled.status.success());
    improved(unscaled.stdout, "unscaled, SI");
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
    assert!(dir.join("excitation.png").exists() && dir.join("excitation.svg").exists());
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

/// The identified model in the controllers: on the payload experiment,
/// computed torque and the paper's adaptive law started from a model
/// identified with the payload on track better than from the description.
#[test]
fn an_identified_model_serves_the_controllers() {
    let csv = scratch("excavator5.csv");
    let robot = robot("excavator5");
    // 10 % of the rated 3500 kg, as in the payload experiment's 10 % run.
    let out = dhgen(&[
        "record",
        &robot,
        "-o",
        csv.to_str().unwrap(),
        "--duration",
        "30",
        "--payload",
        "350",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let model = scratch("excavator5_identified.yaml");
    let out = dhgen(&[
        "identify",
        &robot,
        csv.to_str().unwrap(),
        "-o",
        model.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rms = |with_model: bool| -> Vec<(String, f64)> {
        let dir = scratch(if with_model {
            "sim_identified"
        } else {
            "sim_nominal"
        });
        let mut args = vec![
            "simulate",
            &robot,
            "--payload",
            "10",
            "--controller",
            "ct,adaptive",
            "--duration",
            "5",
            "--out",
            dir.to_str().unwrap(),
        ];
        if with_model {
            args.extend(["--model", model.to_str().unwrap()]);
        }
        let out = dhgen(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let summary = std::fs::read_to_string(dir.join("summary.md")).unwrap();
        summary
            .lines()
            .filter(|l| l.starts_with("| ct ") || l.starts_with("| adaptive "))
            .map(|l| {
                let cells: Vec<&str> = l.split('|').map(str::trim).collect();
                // | controller | payload % | RMS e1 | ... : the RMS of joints 1-5.
                let e: f64 = cells[3..8]
                    .iter()
                    .map(|c| c.parse::<f64>().unwrap().powi(2))
                    .sum();
                (cells[1].to_string(), e.sqrt())
            })
            .collect()
    };
    let (nominal, identified) = (rms(false), rms(true));
    assert_eq!(nominal.len(), 2, "{nominal:?}");
    for ((c, a), (_, b)) in nominal.iter().zip(&identified) {
        eprintln!(
            "{c}: RMS error {a:.4} deg from the description, {b:.4} deg from the identified model"
        );
        assert!(*b < 0.5 * a, "{c}: {b} against {a}");
    }
}

/// A joint that never moves: the parameters only its motion reveals are
/// named as not determined by the data, and keep the description's values.
#[test]
fn a_joint_that_never_moves_is_named() {
    let csv = noise_free_planar2("still.csv");
    // Hold joint 2: q2 at 0, qd2 and qdd2 zero.
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let held: Vec<usize> = ["q2", "qd2", "qdd2"]
        .iter()
        .map(|c| header.iter().position(|h| h == c).unwrap())
        .collect();
    let mut still = header.join(",") + "\n";
    for l in lines {
        let mut f: Vec<String> = l.split(',').map(String::from).collect();
        for &c in &held {
            f[c] = "0.0".into();
        }
        still.push_str(&(f.join(",") + "\n"));
    }
    std::fs::write(&csv, still).unwrap();
    let out = dhgen(&["identify", &robot("planar2"), csv.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = String::from_utf8(out.stdout).unwrap();
    let warning = report
        .lines()
        .find(|l| l.starts_with("warning: the data do not determine"))
        .unwrap_or_else(|| panic!("no warning:\n{report}"));
    for name in ["IA2", "FV2", "FC2"] {
        assert!(warning.contains(name), "{warning}");
    }
}
