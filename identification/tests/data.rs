//! Reading recordings: a written recording reads back exactly, and every
//! kind of bad file gets an error naming its line and column.

use dhgen_identification::data::{DataError, Recording};

const LIMITS: [[f64; 2]; 2] = [[-3.0, 3.0], [-2.0, 2.0]];

fn rows(k: usize) -> String {
    let mut s = String::from("t,q1,q2,tau1,tau2\n");
    for i in 0..k {
        let t = i as f64 * 0.001;
        s.push_str(&format!(
            "{t},{},{},{},{}\n",
            0.1 * t,
            -0.2 * t,
            1.0 + t,
            2.0 - t
        ));
    }
    s
}

fn error(text: &str) -> String {
    Recording::parse(text, "data.csv", 2, &LIMITS)
        .unwrap_err()
        .to_string()
}

#[test]
fn a_written_recording_reads_back_exactly() {
    let r = Recording::parse(&rows(40), "data.csv", 2, &LIMITS).unwrap();
    let with = Recording {
        qd: Some(r.q.clone()),
        qdd: Some(r.tau.clone()),
        ..r.clone()
    };
    for rec in [r, with] {
        let back = Recording::parse(&rec.to_csv(), "again.csv", 2, &LIMITS).unwrap();
        assert_eq!(back, rec);
    }
}

#[test]
fn columns_may_come_in_any_order() {
    let text = rows(40)
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            format!("{},{},{},{},{}\n", f[3], f[0], f[4], f[2], f[1])
        })
        .collect::<String>();
    let a = Recording::parse(&rows(40), "a", 2, &LIMITS).unwrap();
    let b = Recording::parse(&text, "b", 2, &LIMITS).unwrap();
    assert_eq!(a, b);
}

#[test]
fn bad_files_name_the_line_and_the_column() {
    let mut lines: Vec<String> = rows(40).lines().map(String::from).collect();
    let with = |i: usize, row: &str| {
        let mut l = lines.clone();
        l[i] = row.to_string();
        l.join("\n")
    };
    let cases = [
        (with(5, "0.004,NaN,0,1,2"), "data.csv:6: NaN in column `q1`"),
        (
            with(5, "0.004,0,0,1"),
            "data.csv:6: 4 fields, the header has 5",
        ),
        (
            with(7, "0.006,0,x,1,2"),
            "data.csv:8: `x` in column `q2` is not a number",
        ),
        (
            with(9, "0.008,0,2.5,1,2"),
            "data.csv:10: q2 = 2.5 is outside joint 2's limits [-2, 2]",
        ),
        (with(9, "0.0075,0,0,1,2"), "data.csv:10: the interval"),
        (
            with(9, "0.001,0,0,1,2"),
            "data.csv:10: t = 0.001 s does not follow",
        ),
        (
            with(0, "t,q1,q2,tau1"),
            "data.csv: header: missing column(s) tau2",
        ),
        (
            with(0, "t,q1,q2,tau1,tau2,qd1"),
            "data.csv: header: missing column(s) qd2",
        ),
        (
            with(0, "t,q1,q1,tau1,tau2"),
            "data.csv: header: column `q1` appears twice",
        ),
        (
            with(0, "t,q1,q2,tau1,tau2,torque2"),
            "data.csv: header: unknown column `torque2`",
        ),
        (
            rows(5),
            "data.csv: 5 rows; identification needs at least 16",
        ),
    ];
    for (text, want) in &cases {
        let got = error(text);
        assert!(got.starts_with(want), "got `{got}`, want `{want}`");
    }
    lines.push("1,0,0,1,2,3".into());
    assert!(matches!(
        Recording::parse(&lines.join("\n"), "data.csv", 2, &LIMITS),
        Err(DataError::Row { line: 42, .. })
    ));
}
