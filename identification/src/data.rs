//! The measured motion: a CSV file with a header row and columns `t,
//! q1..qN, tau1..tauN` in SI units (s, rad or m, N m or N), optionally
//! `qd1..qdN` and `qdd1..qddN`, in any order. Every row is checked: the
//! right number of fields, finite numbers, time strictly increasing at a
//! uniform rate, positions within the joint limits. An error names the file
//! line and the column.

use std::path::Path;

/// A recording: one column per signal, one entry per sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Joint positions, `q[joint][sample]`.
    pub q: Vec<Vec<f64>>,
    /// Joint velocities, if measured.
    pub qd: Option<Vec<Vec<f64>>>,
    /// Joint accelerations, if measured.
    pub qdd: Option<Vec<Vec<f64>>>,
    /// Joint torques (forces for prismatic joints).
    pub tau: Vec<Vec<f64>>,
}

/// Why a recording was refused.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The reason.
        source: std::io::Error,
    },
    /// The header is missing a column, repeats one, or has one dhgen does not know.
    #[error("{path}: header: {message}")]
    Header {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A row is malformed or out of bounds.
    #[error("{path}:{line}: {message}")]
    Row {
        /// The file.
        path: String,
        /// The line in the file (1-based; the header is line 1).
        line: u64,
        /// What is wrong.
        message: String,
    },
    /// Too little data to identify anything.
    #[error("{path}: {message}")]
    TooShort {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
}

/// The largest relative deviation of a sample interval from the median one.
pub const SAMPLING_TOLERANCE: f64 = 0.01;

/// The fewest rows a recording may have.
pub const MIN_ROWS: usize = 16;

/// Which field of a row holds each signal.
struct Columns {
    t: usize,
    q: Vec<usize>,
    qd: Option<Vec<usize>>,
    qdd: Option<Vec<usize>>,
    tau: Vec<usize>,
}

/// The column of every signal of an `n`-joint recording in `header`.
fn columns(header: &csv::StringRecord, n: usize) -> Result<Columns, String> {
    let names: Vec<&str> = header.iter().map(str::trim).collect();
    for (i, a) in names.iter().enumerate() {
        if names[..i].contains(a) {
            return Err(format!("column `{a}` appears twice"));
        }
    }
    let find = |name: &str| names.iter().position(|c| *c == name);
    let group = |prefix: &str, required: bool| -> Result<Option<Vec<usize>>, String> {
        let found: Vec<Option<usize>> = (1..=n).map(|i| find(&format!("{prefix}{i}"))).collect();
        match found.iter().filter(|c| c.is_some()).count() {
            0 if !required => Ok(None),
            k if k == n => Ok(Some(found.into_iter().flatten().collect())),
            _ => {
                let missing: Vec<String> = (1..=n)
                    .filter(|&i| found[i - 1].is_none())
                    .map(|i| format!("{prefix}{i}"))
                    .collect();
                Err(format!("missing column(s) {}", missing.join(", ")))
            }
        }
    };
    let t = find("t").ok_or("missing column `t`")?;
    let q = group("q", true)?.unwrap_or_default();
    let qd = group("qd", false)?;
    let qdd = group("qdd", false)?;
    let tau = group("tau", true)?.unwrap_or_default();
    let known = |c: &str| {
        c == "t"
            || ["q", "qd", "qdd", "tau"].iter().any(|p| {
                c.strip_prefix(p)
                    .and_then(|i| i.parse::<usize>().ok())
                    .is_some_and(|i| (1..=n).contains(&i))
            })
    };
    if let Some(c) = names.iter().find(|c| !known(c)) {
        return Err(format!(
            "unknown column `{c}` (expected t, q1..q{n}, tau1..tau{n}, optionally qd1..qd{n}, qdd1..qdd{n})"
        ));
    }
    Ok(Columns { t, q, qd, qdd, tau })
}

impl Recording {
    /// Reads the recording of an `n`-joint robot from `path`; `limits` are
    /// the joint position limits (`[min, max]`, infinite where there are
    /// none).
    pub fn read(path: &Path, n: usize, limits: &[[f64; 2]]) -> Result<Self, DataError> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| DataError::Io {
            path: shown.clone(),
            source,
        })?;
        Self::parse(&text, &shown, n, limits)
    }

    /// Parses the text of a recording (`path` names it in errors).
    pub fn parse(text: &str, path: &str, n: usize, limits: &[[f64; 2]]) -> Result<Self, DataError> {
        let row_error = |line: u64, message: String| DataError::Row {
            path: path.to_string(),
            line,
            message,
        };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let header = reader.headers().map_err(|e| DataError::Header {
            path: path.to_string(),
            message: e.to_string(),
        })?;
        let cols = columns(header, n).map_err(|message| DataError::Header {
            path: path.to_string(),
            message,
        })?;
        let header_names: Vec<String> = header.iter().map(|s| s.trim().to_string()).collect();
        let width = header_names.len();
        let signal = || vec![Vec::new(); n];
        // Each sample's line in the file, for the sampling check's error.
        let mut lines = Vec::new();
        let mut out = Recording {
            t: Vec::new(),
            q: signal(),
            qd: cols.qd.as_ref().map(|_| signal()),
            qdd: cols.qdd.as_ref().map(|_| signal()),
            tau: signal(),
        };
        for record in reader.records() {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, csv::Position::line);
                let message = match e.kind() {
                    csv::ErrorKind::UnequalLengths { len, .. } => {
                        format!("{len} fields, the header has {width}")
                    }
                    _ => e.to_string(),
                };
                row_error(line, message)
            })?;
            let line = record.position().map_or(0, csv::Position::line);
            let value = |c: usize| -> Result<f64, DataError> {
                let field = &record[c];
                let v: f64 = field.parse().map_err(|_| {
                    row_error(
                        line,
                        format!("`{field}` in column `{}` is not a number", header_names[c]),
                    )
                })?;
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(row_error(
                        line,
                        format!(
                            "{v} in column `{}`: measurements must be finite",
                            header_names[c]
                        ),
                    ))
                }
            };
            let t = value(cols.t)?;
            if let Some(&last) = out.t.last()
                && t <= last
            {
                return Err(row_error(
                    line,
                    format!("t = {t} s does not follow the previous row's {last} s"),
                ));
            }
            out.t.push(t);
            lines.push(line);
            for i in 0..n {
                let q = value(cols.q[i])?;
                let [lo, hi] = limits
                    .get(i)
                    .copied()
                    .unwrap_or([f64::NEG_INFINITY, f64::INFINITY]);
                if q < lo || q > hi {
                    return Err(row_error(
                        line,
                        format!(
                            "q{} = {q} is outside joint {}'s limits [{lo}, {hi}]",
                            i + 1,
                            i + 1
                        ),
                    ));
                }
                out.q[i].push(q);
                out.tau[i].push(value(cols.tau[i])?);
                if let (Some(c), Some(s)) = (&cols.qd, out.qd.as_mut()) {
                    s[i].push(value(c[i])?);
                }
                if let (Some(c), Some(s)) = (&cols.qdd, out.qdd.as_mut()) {
                    s[i].push(value(c[i])?);
                }
            }
        }
        if out.t.len() < MIN_ROWS {
            return Err(DataError::TooShort {
                path: path.to_string(),
                message: format!(
                    "{} rows; identification needs at least {MIN_ROWS}",
                    out.t.len()
                ),
            });
        }
        out.check_sampling(path, &lines)?;
        Ok(out)
    }

    /// Refuses a recording whose sample interval is not uniform (the filter
    /// and the differences assume it), naming the first row (`lines[k]` is
    /// sample k's line) where it departs from the median interval.
    fn check_sampling(&self, path: &str, lines: &[u64]) -> Result<(), DataError> {
        let h = self.period();
        for (k, w) in self.t.windows(2).enumerate() {
            let dt = w[1] - w[0];
            if (dt - h).abs() > SAMPLING_TOLERANCE * h {
                return Err(DataError::Row {
                    path: path.to_string(),
                    line: lines[k + 1],
                    message: format!(
                        "the interval {dt:.6e} s since the previous row departs from the median {h:.6e} s: resample to a uniform rate first"
                    ),
                });
            }
        }
        Ok(())
    }

    /// The median sample interval, s.
    pub fn period(&self) -> f64 {
        let mut dt: Vec<f64> = self.t.windows(2).map(|w| w[1] - w[0]).collect();
        dt.sort_by(f64::total_cmp);
        dt.get(dt.len() / 2).copied().unwrap_or(f64::NAN)
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The number of joints.
    pub fn joints(&self) -> usize {
        self.q.len()
    }

    /// The CSV text of the recording (the format [`Recording::parse`] reads),
    /// every value written so that it reads back exactly.
    pub fn to_csv(&self) -> String {
        let n = self.joints();
        let mut header = vec!["t".to_string()];
        let names = |p: &'static str| (1..=n).map(move |i| format!("{p}{i}"));
        header.extend(names("q"));
        if self.qd.is_some() {
            header.extend(names("qd"));
        }
        if self.qdd.is_some() {
            header.extend(names("qdd"));
        }
        header.extend(names("tau"));
        let mut out = header.join(",");
        out.push('\n');
        for k in 0..self.len() {
            let mut row = vec![format!("{:?}", self.t[k])];
            let mut add = |s: &[Vec<f64>]| row.extend(s.iter().map(|c| format!("{:?}", c[k])));
            add(&self.q);
            if let Some(s) = &self.qd {
                add(s);
            }
            if let Some(s) = &self.qdd {
                add(s);
            }
            add(&self.tau);
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }
}
