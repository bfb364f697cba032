//! `dhgen stats` prints a row per chain and the growth exponents, and
//! refuses a bad range.

use std::process::Command;

#[test]
fn stats_reports_every_chain_and_the_growth() {
    let out = Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .args(["stats", "--max", "4"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for n in 2..=4 {
        assert!(stdout.contains(&format!("\n| {n} | ")), "{stdout}");
    }
    let growth = stdout
        .lines()
        .find(|l| l.starts_with("| growth exponent"))
        .expect("growth row");
    // Newton-Euler inverse dynamics grows about linearly, the Coriolis matrix faster.
    let cells: Vec<f64> = growth
        .split('|')
        .filter_map(|c| c.trim().parse().ok())
        .collect();
    // Generation, lines and ten functions' operation counts.
    assert_eq!(cells.len(), 12, "{growth}");
    let (id, coriolis) = (cells[4], cells[6]);
    assert!(id < 1.6 && coriolis > id, "{growth}");
    let bad = Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .args(["stats", "--max", "20"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(1));
}

/// `--build` compiles each emitted module alone with `rustc -O`: the module
/// must stand on its own (standalone emission), and the time column appears.
#[test]
fn stats_build_compiles_the_emitted_module_alone() {
    let out = Command::new(env!("CARGO_BIN_EXE_dhgen"))
        .args(["stats", "--max", "2", "--build"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let header = stdout.lines().next().expect("a header");
    assert!(header.contains("rustc"), "{header}");
}
