//! `dhgen identify`: the base parameters and friction of a robot from a
//! recording of its motion (`t, q1..qN, tau1..tauN`, optionally `qd`,
//! `qdd`), by ordinary and weighted least squares on the base regressor,
//! with standard deviations, the parameters the data leave poorly excited or
//! undetermined, the physically consistent full parameter set (written as an
//! identified robot YAML with `-o`), and (with `--validate`) the torque
//! prediction error on another recording.

use std::fmt::Write as _;
use std::path::PathBuf;

use dhgen_identification::Recording;
use dhgen_identification::consistent::{
    Consistent, combination_matrix, consistent, identified_robot,
};
use dhgen_identification::estimate::{Estimate, Method, estimate, observation};
use dhgen_identification::filter::{Preprocess, Samples, prepare};
use dhgen_runtime::Dynamics;
use dhgen_runtime::nalgebra::{DMatrix, DVector};

use crate::error::CliError;
use crate::report::plot::Points;

/// What `dhgen identify` was asked for.
pub struct Options {
    /// The robot description (geometry and prior).
    pub robot: PathBuf,
    /// The recording to identify from.
    pub data: PathBuf,
    /// A recording to validate the estimate on.
    pub validate: Option<PathBuf>,
    /// Where the identified robot goes (YAML).
    pub output: Option<PathBuf>,
    /// Where the report (report.md) and, with a validation recording, its
    /// figure (validation.png, .svg) go.
    pub out: PathBuf,
    /// Filtering and decimation.
    pub preprocess: Preprocess,
    /// Relative standard deviation (percent) above which a parameter is
    /// reported as poorly excited.
    pub warn_above: f64,
}

/// Identifies and prints the report.
pub fn run(o: &Options) -> Result<(), CliError> {
    let loaded = crate::load(&o.robot)?;
    let robot = &loaded.robot;
    let base = dhgen_codegen::model::base_params(robot).map_err(|why| {
        CliError::Argument(format!(
            "{}: {why}; identification needs inertial data for every link (a prior)",
            o.robot.display()
        ))
    })?;
    let n = robot.dof();
    let limits: Vec<[f64; 2]> = robot.joints.iter().map(|j| j.position_limits()).collect();
    let read = |path: &PathBuf| -> Result<Samples, CliError> {
        let rec =
            Recording::read(path, n, &limits).map_err(|e| CliError::Argument(e.to_string()))?;
        prepare(&rec, &o.preprocess)
            .map_err(|e| CliError::Argument(format!("{}: {e}", path.display())))
    };
    let data = read(&o.data)?;
    let check = o.validate.as_ref().map(read).transpose()?;
    let prior_full = dhgen_codegen::params::standard_params(robot).unwrap_or_default();
    let prior = base.values(&prior_full);
    let k = combination_matrix(&base.combinations, prior_full.len());
    let (source, result) = crate::robots::with_dynamics(
        &loaded,
        Task {
            independent: &base.independent,
            data: &data,
            check: check.as_ref(),
            prior: &prior,
            prior_full: &prior_full,
            k: &k,
        },
    );
    crate::stdout::line(&source.describe(&robot.name));
    let outcome = result?;
    let names = base.names();
    let text = report(&names, &prior, &outcome, o, data.len());
    crate::stdout::write(&text);
    std::fs::create_dir_all(&o.out).map_err(CliError::write(&o.out))?;
    let report_path = o.out.join("report.md");
    std::fs::write(
        &report_path,
        format!("# Identification of {}\n\n```\n{text}```\n", robot.name),
    )
    .map_err(CliError::write(&report_path))?;
    if let Some(curves) = &outcome.predicted {
        let panels = curves
            .iter()
            .enumerate()
            .map(|(i, [y, w, c])| crate::report::plot::SeriesPanel {
                caption: format!("joint {} ({})", i + 1, robot.joints[i].name),
                y_desc: match robot.joints[i].kind {
                    dhgen_codegen::description::JointKind::Revolute => "tau (N·m)".into(),
                    dhgen_codegen::description::JointKind::Prismatic => "tau (N)".into(),
                },
                lines: vec![
                    ("measured (filtered)".into(), y.clone(), false),
                    ("WLS".into(), w.clone(), true),
                    ("consistent".into(), c.clone(), true),
                ],
            })
            .collect();
        crate::report::plot::series_figure(
            &o.out,
            "validation",
            &format!(
                "{} · validation torques, measured and predicted",
                robot.name
            ),
            panels,
        )
        .map_err(CliError::Failed)?;
    }
    crate::stdout::line(&format!("report in {}", o.out.display()));
    if let Some(path) = &o.output {
        let mut identified = identified_robot(robot, &outcome.consistent.params);
        identified.description = format!(
            "Identified by dhgen identify from {} ({} samples after a {} Hz zero-phase filter and 1-in-{} decimation): weighted least squares on the base regressor, then the physically consistent full parameter set (every pseudo-inertia positive semi-definite) nearest the data and, where the data say nothing, the prior. Geometry and the prior from {}: {}",
            o.data.display(),
            data.len(),
            o.preprocess.cutoff,
            o.preprocess.decimate,
            o.robot.display(),
            robot.description
        );
        std::fs::write(path, dhgen_codegen::yaml::to_yaml(&identified))
            .map_err(CliError::write(path))?;
        crate::stdout::line(&format!("wrote {}", path.display()));
    }
    Ok(())
}

/// The estimates and, with a validation recording, their per-joint
/// prediction RMS.
struct Outcome {
    ols: Estimate,
    wls: Estimate,
    consistent: Consistent,
    /// Per joint: the WLS and consistent estimates' prediction RMS, and the torque RMS.
    validation: Option<Vec<[f64; 3]>>,
    /// Per joint: the validation torques, measured and predicted by the WLS
    /// and the consistent estimates, against time.
    predicted: Option<Vec<[Points; 3]>>,
}

/// The estimates as a task over whichever code runs the robot.
struct Task<'a> {
    independent: &'a [usize],
    data: &'a Samples,
    check: Option<&'a Samples>,
    prior: &'a [f64],
    prior_full: &'a [f64],
    k: &'a DMatrix<f64>,
}

impl crate::robots::DynamicsTask for Task<'_> {
    type Output = Result<Outcome, CliError>;
    fn run<const N: usize, R: Dynamics<N> + Copy>(self, robot: R) -> Self::Output {
        let obs = observation(&robot, self.independent, self.data);
        let fail =
            |e: dhgen_identification::estimate::EstimateError| CliError::Failed(e.to_string());
        let ols = estimate(&obs, Method::Ols, self.prior).map_err(fail)?;
        let wls = estimate(&obs, Method::Wls, self.prior).map_err(fail)?;
        let consistent = consistent(&obs, &wls.sigma, self.k, self.prior_full);
        let checked = self.check.map(|c| {
            let v = observation(&robot, self.independent, c);
            // Each prediction once: its error RMS and its curve.
            let (pw, pc) = (v.predict(&wls.beta), v.predict(&consistent.beta));
            let (w, p, y) = (
                v.joint_rms(&(&v.y - &pw)),
                v.joint_rms(&(&v.y - &pc)),
                v.joint_rms(&v.y),
            );
            let errors: Vec<[f64; 3]> = (0..N).map(|i| [w[i], p[i], y[i]]).collect();
            let series = |x: &DVector<f64>, i: usize| -> Points {
                c.t.iter()
                    .enumerate()
                    .map(|(k, &t)| (t, x[N * k + i]))
                    .collect()
            };
            let curves: Vec<[Points; 3]> = (0..N)
                .map(|i| [series(&v.y, i), series(&pw, i), series(&pc, i)])
                .collect();
            (errors, curves)
        });
        let (validation, predicted) = match checked {
            Some((e, c)) => (Some(e), Some(c)),
            None => (None, None),
        };
        Ok(Outcome {
            ols,
            wls,
            consistent,
            validation,
            predicted,
        })
    }
}

/// The report: the estimates with deviations, the residuals, the warnings.
fn report(
    names: &[String],
    prior: &[f64],
    outcome: &Outcome,
    o: &Options,
    samples: usize,
) -> String {
    let (ols, wls, c) = (&outcome.ols, &outcome.wls, &outcome.consistent);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} samples after filtering ({} Hz) and decimation (1 in {}); condition number {:.1} (OLS), {:.1} (WLS)",
        samples, o.preprocess.cutoff, o.preprocess.decimate, ols.condition, wls.condition
    );
    let width = names.iter().map(String::len).max().unwrap_or(4).max(9);
    let _ = writeln!(
        s,
        "{:width$}  {:>13}  {:>13}  {:>11}  {:>13}  {:>11}  {:>8}  {:>13}",
        "parameter", "prior", "OLS", "std", "WLS", "std", "std %", "consistent"
    );
    let wls_rel = wls.relative_std();
    for (j, name) in names.iter().enumerate() {
        let _ = writeln!(
            s,
            "{name:width$}  {:>13.6e}  {:>13.6e}  {:>11.3e}  {:>13.6e}  {:>11.3e}  {:>8.2}  {:>13.6e}{}",
            prior[j],
            ols.beta[j],
            ols.std[j],
            wls.beta[j],
            wls.std[j],
            wls_rel[j],
            c.beta[j],
            if wls.identified[j] {
                ""
            } else {
                "  (not determined: prior kept)"
            }
        );
    }
    let _ = writeln!(s, "residual RMS per joint (WLS):");
    for (i, r) in wls.residual_rms.iter().enumerate() {
        let _ = writeln!(
            s,
            "  joint {}: {r:.4e} (noise estimate {:.4e})",
            i + 1,
            wls.sigma[i]
        );
    }
    let _ = writeln!(
        s,
        "physically consistent estimate: {} iterations ({}), smallest pseudo-inertia eigenvalue per link {}",
        c.iterations,
        if c.converged {
            "converged"
        } else {
            "at the cap, still approaching the boundary of the PSD cone"
        },
        c.min_eigenvalue
            .iter()
            .map(|x| format!("{x:.3e}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    if let Some(v) = &outcome.validation {
        let _ = writeln!(
            s,
            "validation ({}): prediction error RMS of the WLS and the consistent estimates, of the torque RMS:",
            o.validate
                .as_ref()
                .map_or(String::new(), |p| p.display().to_string())
        );
        for (i, [w, p, y]) in v.iter().enumerate() {
            let _ = writeln!(
                s,
                "  joint {}: {w:.4e} ({:.2} %), {p:.4e} ({:.2} %), of {y:.4e}",
                i + 1,
                100.0 * w / y,
                100.0 * p / y
            );
        }
    }
    // Above the threshold: a parameter within two deviations of zero is
    // reported as indistinguishable from zero (it may simply be zero, as
    // products of inertia and friction often are); the others as poorly
    // excited.
    let loose = |j: usize| wls.identified[j] && (wls_rel[j] > o.warn_above || wls_rel[j].is_nan());
    let near_zero = |j: usize| wls.beta[j].abs() <= 2.0 * wls.std[j];
    let list = |keep: &dyn Fn(usize) -> bool| -> Vec<&str> {
        names
            .iter()
            .enumerate()
            .filter(|&(j, _)| keep(j))
            .map(|(_, n)| n.as_str())
            .collect()
    };
    let poor = list(&|j| loose(j) && !near_zero(j));
    if !poor.is_empty() {
        let _ = writeln!(
            s,
            "warning: poorly excited (relative deviation above {} %): {}",
            o.warn_above,
            poor.join(", ")
        );
    }
    let zero = list(&|j| loose(j) && near_zero(j));
    if !zero.is_empty() {
        let _ = writeln!(
            s,
            "note: within two deviations of zero (zero, or too weakly excited to tell): {}",
            zero.join(", ")
        );
    }
    let undetermined: Vec<&str> = names
        .iter()
        .enumerate()
        .filter(|&(j, _)| !wls.identified[j])
        .map(|(_, n)| n.as_str())
        .collect();
    if !undetermined.is_empty() {
        let _ = writeln!(
            s,
            "warning: the data do not determine {} (kept at the prior)",
            undetermined.join(", ")
        );
    }
    s
}
