//! `dhgen excite`: an excitation trajectory for identification, a Fourier
//! series per joint optimised for the conditioning of the base regressor
//! within the joint limits. Writes its coefficients (JSON, which `dhgen
//! record --excitation` and any controller can replay), one period sampled
//! at the control rate (CSV), a figure of it (PNG, SVG) and prints the
//! condition numbers against the random series it started from.

use std::path::PathBuf;

use dhgen_identification::excite::{
    Criterion, Excitation, Limits, Options as SearchOptions, optimise,
};
use dhgen_identification::fourier::Fourier;
use dhgen_runtime::Dynamics;

use crate::error::CliError;

/// The criterion `dhgen excite --criterion` optimises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum CriterionArg {
    /// The condition number with the regressor's columns scaled to unit
    /// norm (independent of the parameters' units).
    Scaled,
    /// The condition number of the regressor in SI units, as in Swevers et
    /// al. 1997 and FloBaRoID.
    Unscaled,
    /// D-optimality: the log-determinant of the scaled information matrix.
    DOptimal,
}

impl From<CriterionArg> for Criterion {
    fn from(c: CriterionArg) -> Self {
        match c {
            CriterionArg::Scaled => Criterion::Condition,
            CriterionArg::Unscaled => Criterion::UnscaledCondition,
            CriterionArg::DOptimal => Criterion::DOptimal,
        }
    }
}

/// What `dhgen excite` was asked for.
pub struct Options {
    /// The robot description.
    pub robot: PathBuf,
    /// Output directory.
    pub out: PathBuf,
    /// Harmonics per joint.
    pub harmonics: usize,
    /// Base period, s.
    pub period: f64,
    /// Largest |q''| per joint (rad/s^2 or m/s^2; infinite: none).
    pub acceleration: f64,
    /// The search.
    pub search: SearchOptions,
    /// The control rate the CSV is sampled at, s.
    pub dt: f64,
}

/// Optimises and writes the excitation.
pub fn run(o: &Options) -> Result<(), CliError> {
    let loaded = crate::load(&o.robot)?;
    let robot = &loaded.robot;
    let base = dhgen_codegen::model::base_params(robot).map_err(|why| {
        CliError::Argument(format!(
            "{}: {why}; excitation needs inertial data for every link",
            o.robot.display()
        ))
    })?;
    if !(o.period > 0.0 && o.period.is_finite() && o.dt > 0.0 && o.dt < o.period) {
        return Err(CliError::Argument(format!(
            "--period {} and --dt {}: both positive, dt below the period",
            o.period, o.dt
        )));
    }
    if o.harmonics == 0 || o.harmonics > 50 {
        return Err(CliError::Argument(format!(
            "--harmonics {}: 1 to 50",
            o.harmonics
        )));
    }
    if o.acceleration.is_nan() || o.acceleration <= 0.0 {
        return Err(CliError::Argument(format!(
            "--max-acceleration {}: must be positive",
            o.acceleration
        )));
    }
    let joints = &robot.joints;
    let limits = Limits {
        position: joints.iter().map(|j| j.position_limits()).collect(),
        velocity: joints.iter().map(|j| j.velocity_limit()).collect(),
        acceleration: vec![o.acceleration; joints.len()],
        effort: joints.iter().map(|j| j.effort_limit()).collect(),
    };
    let home: Vec<f64> = joints.iter().map(|j| j.home).collect();
    let start = Fourier::random(
        home,
        &vec![std::f64::consts::PI; joints.len()],
        o.harmonics,
        o.period,
        o.search.seed,
    );
    let (source, e) = crate::robots::with_dynamics(
        &loaded,
        Task {
            independent: &base.independent,
            limits: &limits,
            start: &start,
            search: &o.search,
        },
    );
    crate::stdout::line(&source.describe(&robot.name));
    std::fs::create_dir_all(&o.out).map_err(CliError::write(&o.out))?;
    let json = o.out.join("excitation.json");
    std::fs::write(&json, e.trajectory.to_json()).map_err(CliError::write(&json))?;
    let csv = o.out.join("excitation.csv");
    std::fs::write(&csv, period_csv(&e.trajectory, o.dt)).map_err(CliError::write(&csv))?;
    let figure = crate::report::plot::series_figure(
        &o.out,
        "excitation",
        &format!("{} · excitation over one period", robot.name),
        period_panels(robot, &e.trajectory),
    )
    .map_err(CliError::Failed)?;
    let criterion = match o.search.criterion {
        Criterion::Condition => "scaled condition number",
        Criterion::UnscaledCondition => "unscaled condition number",
        Criterion::DOptimal => "D-optimality",
    };
    crate::stdout::line(&format!(
        "optimised for the {criterion} ({} evaluations)",
        o.search.evaluations
    ));
    for (what, a, b) in [
        (
            "columns scaled to unit norm",
            e.condition.scaled,
            e.start_condition.scaled,
        ),
        (
            "unscaled, SI",
            e.condition.unscaled,
            e.start_condition.unscaled,
        ),
    ] {
        crate::stdout::line(&format!(
            "condition number of the base regressor ({what}): {a:.2} optimised, {b:.2} for the random start with the same limits ({:.1}x)",
            b / a
        ));
    }
    crate::stdout::line(&format!(
        "wrote {}, {} and {}",
        json.display(),
        csv.display(),
        figure
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    ));
    Ok(())
}

/// One panel per joint: q over one period (deg, or m for prismatic joints).
fn period_panels(
    robot: &dhgen_codegen::Robot,
    f: &Fourier,
) -> Vec<crate::report::plot::SeriesPanel> {
    let samples = 1000;
    let states: Vec<(f64, Vec<f64>)> = (0..=samples)
        .map(|k| {
            let t = f.period * k as f64 / samples as f64;
            (t, f.state(t).q)
        })
        .collect();
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let revolute = j.kind == dhgen_codegen::description::JointKind::Revolute;
            let scale = if revolute {
                180.0 / std::f64::consts::PI
            } else {
                1.0
            };
            crate::report::plot::SeriesPanel {
                caption: format!("joint {} ({})", i + 1, j.name),
                y_desc: if revolute {
                    "q (deg)".into()
                } else {
                    "q (m)".into()
                },
                lines: vec![(
                    "q".into(),
                    states.iter().map(|(t, q)| (*t, q[i] * scale)).collect(),
                    false,
                )],
            }
        })
        .collect()
}

/// One period of `f` at `dt`: `t, q1..qN, qd1..qdN, qdd1..qddN`.
fn period_csv(f: &Fourier, dt: f64) -> String {
    let n = f.joints();
    let names = |p: &str| {
        (1..=n)
            .map(|i| format!("{p}{i}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    let mut s = format!("t,{},{},{}\n", names("q"), names("qd"), names("qdd"));
    let steps = (f.period / dt).round() as usize;
    for k in 0..steps {
        let t = k as f64 * dt;
        let st = f.state(t);
        let row: Vec<String> = std::iter::once(t)
            .chain(st.q)
            .chain(st.qd)
            .chain(st.qdd)
            .map(|x| format!("{x:?}"))
            .collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}

/// The search as a task over whichever code runs the robot.
struct Task<'a> {
    independent: &'a [usize],
    limits: &'a Limits,
    start: &'a Fourier,
    search: &'a SearchOptions,
}

impl crate::robots::DynamicsTask for Task<'_> {
    type Output = Excitation;
    fn run<const N: usize, R: Dynamics<N> + Copy>(self, robot: R) -> Self::Output {
        optimise(
            &robot,
            self.independent,
            self.limits,
            self.start,
            self.search,
        )
    }
}
