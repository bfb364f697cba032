//! The summary table: one row per controller and payload.

use super::Run;
use super::stats::{
    error, final_estimate, joint_count, max_abs, peak_tau, rms as stats_rms, saturation_time, unit,
};

/// Root mean square of `e`; NaN for an empty slice or when any value is NaN.
pub fn rms(e: &[f64]) -> f64 {
    stats_rms(e)
}

/// A plain-text table, also valid Markdown, summarising `runs`.
///
/// Rows are grouped by controller (in order of first appearance) and sorted
/// by payload within a controller; a `robot` column comes first when the
/// runs are of more than one robot. Columns: controller, payload %, RMS
/// tracking error (`q_des - q`) of every joint (deg for revolute joints, m
/// for prismatic), max |error| of joints 1 and 2, peak |tau| over joints and
/// time (N·m, or N for prismatic joints), time saturated (saturated samples
/// times the mean sample interval, s) and the final payload estimate (kg,
/// `-` for runs without one); when any run stopped early, a `run` column
/// after the payload says which (`STOPPED: why, at t = ... s`) and which
/// ran complete. Missing joints read `-`; a NaN in a run's data
/// shows as `NaN` in the statistics it enters. An empty `runs` gives the
/// header alone.
pub fn summary_table(runs: &[Run]) -> String {
    let joints = runs.iter().map(joint_count).max().unwrap_or(0);
    let many_robots = runs.iter().any(|r| r.robot != runs[0].robot);
    // Unit of each joint column: from the first run that has that joint.
    let unit_of = |j: usize| {
        runs.iter()
            .find(|r| joint_count(r) > j)
            .map_or("-", |r| unit(r, j).pos)
    };

    let mut header: Vec<String> = Vec::new();
    if many_robots {
        header.push("robot".into());
    }
    header.push("controller".into());
    header.push("payload %".into());
    // Beside the payload, where a stopped run's statistics cannot be
    // mistaken for a complete run's.
    let any_stopped = runs.iter().any(|r| r.stopped.is_some());
    if any_stopped {
        header.push("run".into());
    }
    for j in 0..joints {
        header.push(format!("RMS e{} ({})", j + 1, unit_of(j)));
    }
    for j in 0..joints.min(2) {
        header.push(format!("max abs e{} ({})", j + 1, unit_of(j)));
    }
    let units: Vec<&str> = (0..joints).map(unit_of).collect();
    let force = if units.iter().all(|u| *u == "deg") {
        "N·m"
    } else if units.iter().all(|u| *u == "m") {
        "N"
    } else {
        "N·m or N"
    };
    header.push(format!("peak abs tau ({force})"));
    header.push("saturated (s)".into());
    header.push("final payload estimate (kg)".into());
    let left = if many_robots { 2 } else { 1 }; // left-aligned text columns

    let mut rows: Vec<Vec<String>> = Vec::new();
    for run in ordered(runs) {
        let mut row = Vec::new();
        if many_robots {
            row.push(run.robot.clone());
        }
        row.push(run.controller.clone());
        row.push(format!("{}", run.payload_percent));
        if any_stopped {
            row.push(
                run.stopped
                    .as_ref()
                    .map_or("complete".into(), |why| format!("STOPPED: {why}")),
            );
        }
        let n = joint_count(run);
        let errors: Vec<Vec<f64>> = (0..n).map(|j| error(run, j)).collect();
        for j in 0..joints {
            row.push(errors.get(j).map_or("-".into(), |e| number(rms(e))));
        }
        for j in 0..joints.min(2) {
            row.push(
                errors
                    .get(j)
                    .map_or("-".into(), |e| number(max_abs(e.iter().copied()))),
            );
        }
        row.push(number(peak_tau(run)));
        row.push(format!("{:.3}", saturation_time(run)));
        row.push(final_estimate(run).map_or("-".into(), number));
        rows.push(row);
    }
    render(&header, &rows, left)
}

/// The runs grouped by robot and controller (order of first appearance), by payload within.
fn ordered(runs: &[Run]) -> Vec<&Run> {
    let first = |f: &dyn Fn(&Run) -> bool| runs.iter().position(f).unwrap_or(0);
    let mut sorted: Vec<&Run> = runs.iter().collect();
    sorted.sort_by(|a, b| {
        let ka = (
            first(&|r| r.robot == a.robot),
            first(&|r| r.controller == a.controller),
        );
        let kb = (
            first(&|r| r.robot == b.robot),
            first(&|r| r.controller == b.controller),
        );
        ka.cmp(&kb)
            .then(a.payload_percent.total_cmp(&b.payload_percent))
    });
    sorted
}

/// A statistic with about four significant digits: `1.000`, `0.01234`,
/// `123.4`, `12346`, `1.234e-5`, `NaN`.
fn number(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e15).contains(&a) {
        format!("{x:.3e}")
    } else if a >= 1e3 {
        format!("{x:.0}")
    } else {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        format!("{x:.decimals$}")
    }
}

/// Renders an aligned Markdown table; the first `left` columns are
/// left-aligned, the rest right-aligned.
fn render(header: &[String], rows: &[Vec<String>], left: usize) -> String {
    let width = |s: &str| s.chars().count();
    let widths: Vec<usize> = (0..header.len())
        .map(|c| {
            rows.iter()
                .map(|r| width(&r[c]))
                .chain([width(&header[c]), 3])
                .max()
                .unwrap_or(3)
        })
        .collect();
    let line = |cells: &[String]| {
        let mut s = String::from("|");
        for (c, cell) in cells.iter().enumerate() {
            let pad = " ".repeat(widths[c] - width(cell));
            if c < left {
                s += &format!(" {cell}{pad} |");
            } else {
                s += &format!(" {pad}{cell} |");
            }
        }
        s + "\n"
    };
    let mut out = line(header);
    out.push('|');
    for (c, w) in widths.iter().enumerate() {
        if c < left {
            out += &format!(" {} |", "-".repeat(*w));
        } else {
            out += &format!(" {}: |", "-".repeat(w - 1));
        }
    }
    out.push('\n');
    for row in rows {
        out += &line(row);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::fixtures::{sinusoid_run, sweep};

    /// The cells of the table's body rows.
    fn body(table: &str) -> Vec<Vec<String>> {
        table
            .lines()
            .skip(2)
            .map(|l| {
                l.trim_matches('|')
                    .split('|')
                    .map(|c| c.trim().to_string())
                    .collect()
            })
            .collect()
    }

    fn header(table: &str) -> Vec<String> {
        body(&format!("\n\n{}", table.lines().next().unwrap())).remove(0)
    }

    #[test]
    fn known_constant_errors() {
        let deg = std::f64::consts::PI / 180.0;
        let mut run = sinusoid_run("adaptive", 10.0, 11); // t = 0, 0.5, ..., 5
        for i in 0..11 {
            run.q[i][0] = run.q_des[i][0] - 1.0 * deg;
            run.q[i][1] = run.q_des[i][1] + 2.0 * deg;
            run.q[i][2] = run.q_des[i][2] - 0.5;
            run.tau[i] = vec![10.0, -250.0, 3.0];
            run.saturated[i] = i < 3;
        }
        run.payload_estimate.as_mut().unwrap()[10] = 42.5;
        let table = summary_table(&[run]);
        assert_eq!(
            header(&table),
            [
                "controller",
                "payload %",
                "RMS e1 (deg)",
                "RMS e2 (deg)",
                "RMS e3 (m)",
                "max abs e1 (deg)",
                "max abs e2 (deg)",
                "peak abs tau (N·m or N)",
                "saturated (s)",
                "final payload estimate (kg)",
            ]
        );
        assert_eq!(
            body(&table),
            [[
                "adaptive", "10", "1.000", "2.000", "0.5000", "1.000", "2.000", "250.0", "1.500",
                "42.50",
            ]]
        );
        assert!(table.lines().nth(1).unwrap().starts_with("| ---"));
    }

    #[test]
    fn statistics_match_an_independent_computation() {
        let runs = sweep(501);
        let table = summary_table(&runs);
        let rows = body(&table);
        assert_eq!(rows.len(), runs.len());
        // Grouped by controller, payload ascending.
        let order: Vec<(String, String)> =
            rows.iter().map(|r| (r[0].clone(), r[1].clone())).collect();
        assert_eq!(order[0], ("pd".to_string(), "0".to_string()));
        assert_eq!(order[2], ("pd".to_string(), "20".to_string()));
        assert_eq!(order[3], ("ct".to_string(), "0".to_string()));
        for row in &rows {
            let run = runs
                .iter()
                .find(|r| r.controller == row[0] && format!("{}", r.payload_percent) == row[1])
                .unwrap();
            let n = run.t.len() as f64;
            for j in 0..3 {
                let scale = if j < 2 {
                    180.0 / std::f64::consts::PI
                } else {
                    1.0
                };
                let sum: f64 = (0..run.t.len())
                    .map(|i| ((run.q_des[i][j] - run.q[i][j]) * scale).powi(2))
                    .sum();
                let expected = (sum / n).sqrt();
                let got: f64 = row[2 + j].parse().unwrap();
                assert!(
                    (got - expected).abs() <= 1e-3 * expected,
                    "{got} vs {expected}"
                );
            }
            let peak = run
                .tau
                .iter()
                .flatten()
                .fold(0.0_f64, |m, x| m.max(x.abs()));
            let got: f64 = row[7].parse().unwrap();
            assert!((got - peak).abs() <= 1e-3 * peak);
            let saturated = run.saturated.iter().filter(|s| **s).count() as f64 * 0.01;
            let got: f64 = row[8].parse().unwrap();
            assert!((got - saturated).abs() < 1e-3, "{got} vs {saturated}");
            match &run.payload_estimate {
                Some(e) => {
                    let got: f64 = row[9].parse().unwrap();
                    let last = *e.last().unwrap();
                    assert!((got - last).abs() <= 1e-3 * last.abs().max(1.0));
                }
                None => assert_eq!(row[9], "-"),
            }
        }
    }

    #[test]
    fn empty_nan_one_sample_and_several_robots() {
        let empty = summary_table(&[]);
        assert_eq!(empty.lines().count(), 2);
        assert!(empty.starts_with("| controller | payload % |"));

        let mut nan = sinusoid_run("pd", 4.0, 20);
        nan.q[5][0] = f64::NAN;
        nan.tau[2][1] = f64::NAN;
        let mut one = sinusoid_run("ct", 0.0, 1);
        one.robot = "other".into();
        let mut none = sinusoid_run("ct", 2.0, 0);
        none.joint_names.clear();
        none.revolute.clear();
        let table = summary_table(&[nan, one, none]);
        let rows = body(&table);
        assert_eq!(header(&table)[0], "robot");
        assert_eq!(rows[0][3], "NaN"); // RMS e1 of the NaN run
        assert!(rows[0][4].parse::<f64>().unwrap().is_finite()); // RMS e2
        assert_eq!(rows[0][8], "NaN"); // peak tau
        assert_eq!(rows[1][0], "testbot"); // grouped by robot first
        assert_eq!(rows[1][3], "-"); // no joints at all
        assert_eq!(rows[2][0], "other");
        assert_eq!(rows[2][9], "0.000"); // one sample: no interval
    }

    #[test]
    fn columns_line_up() {
        let table = summary_table(&sweep(101));
        eprintln!("{table}");
        let widths: Vec<usize> = table.lines().map(|l| l.chars().count()).collect();
        assert!(widths.iter().all(|w| *w == widths[0]), "{widths:?}");
        assert_eq!(table.lines().count(), 2 + 12);
    }

    #[test]
    fn numbers_have_four_significant_digits() {
        assert_eq!(number(1.0), "1.000");
        assert_eq!(number(0.012345), "0.01235");
        assert_eq!(number(123.44), "123.4");
        assert_eq!(number(54321.0), "54321");
        assert_eq!(number(-2.5e-5), "-2.500e-5");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(f64::NAN), "NaN");
        assert!((rms(&[3.0, -3.0]) - 3.0).abs() < 1e-15);
    }
}
