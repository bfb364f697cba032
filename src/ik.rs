//! `dhgen ik ROBOT.yaml --pose x y z roll pitch yaw` (or `--matrix` with 16
//! row-major numbers): every inverse-kinematics solution found, with its limit
//! status. The numeric solver runs from the home configuration and from a
//! fixed set of further seeds, and distinct solutions are listed.

use std::fmt::Write as _;

use dhgen_codegen::ik::Solver;
use dhgen_runtime::ik::{
    IK_GENERAL_CANDIDATES, IK_GENERAL_SOLUTIONS, IkBranch, IkGeneralTable, IkSolutionSet,
    ik_calibrated, ik_free, ik_general, ik_general_polish, ik_is_rigid, ik_pieper, ik_pieper_five,
    ik_pieper_position, ik_pieper_position_roll, ik_planar, ik_three_parallel, ik_two_joint, ik_ur,
    ik_wrist,
};
use dhgen_runtime::nalgebra::{Matrix4, Rotation3, SVector};
use dhgen_runtime::{Robot, SplitMix64};

use crate::error::CliError;

/// Seeds tried after the home configuration.
const EXTRA_SEEDS: usize = 31;

/// The target from `--pose` (m, degrees; R = Rz(yaw) Ry(pitch) Rx(roll)) or `--matrix`.
pub fn target(pose: Option<&[f64]>, matrix: Option<&[f64]>) -> Result<Matrix4<f64>, CliError> {
    match (pose, matrix) {
        (Some(p), None) if p.len() == 6 => {
            let r = Rotation3::from_euler_angles(
                p[3].to_radians(),
                p[4].to_radians(),
                p[5].to_radians(),
            );
            let mut t = Matrix4::identity();
            t.fixed_view_mut::<3, 3>(0, 0).copy_from(r.matrix());
            t[(0, 3)] = p[0];
            t[(1, 3)] = p[1];
            t[(2, 3)] = p[2];
            Ok(t)
        }
        (None, Some(m)) if m.len() == 16 => Ok(Matrix4::from_row_slice(m)),
        (Some(p), None) => Err(CliError::Argument(format!(
            "--pose takes 6 numbers (x y z roll pitch yaw), got {}",
            p.len()
        ))),
        (None, Some(m)) => Err(CliError::Argument(format!(
            "--matrix takes 16 numbers (row-major 4x4), got {}",
            m.len()
        ))),
        _ => Err(CliError::Argument(
            "give the target with --pose x y z roll pitch yaw, or --matrix (16 numbers)"
                .to_string(),
        )),
    }
}

/// Runs the command and prints the solutions.
pub fn run(
    path: &std::path::Path,
    target: Matrix4<f64>,
    free: Option<f64>,
) -> Result<(), CliError> {
    let loaded = crate::load(path)?;
    let revolute: Vec<bool> = loaded
        .robot
        .joints
        .iter()
        .map(|j| j.kind == dhgen_codegen::description::JointKind::Revolute)
        .collect();
    let family = dhgen_codegen::ik::recognise(&loaded.robot);
    let table = family.as_ref().ok().map(|(_, solver)| solver.clone());
    if free.is_some() && !matches!(table, Some(Solver::Free(_))) {
        return Err(CliError::Argument(
            "--free is for seven-joint arms with a closed form (dhgen check tells)".into(),
        ));
    }
    let task = Solve {
        target,
        revolute: &revolute,
        table,
        free,
    };
    let (source, result) = crate::robots::with_kinematics(&loaded, task);
    crate::stdout::line(&source.describe(&loaded.robot.name));
    match &family {
        Ok((f, _)) => crate::stdout::line(&format!("closed form: {}", f.describe())),
        Err(why) => crate::stdout::line(&format!(
            "numeric only ({why}): damped least squares from {} seeds",
            EXTRA_SEEDS + 1
        )),
    }
    crate::stdout::write(&result?);
    Ok(())
}

struct Solve<'a> {
    target: Matrix4<f64>,
    revolute: &'a [bool],
    /// The closed-form solver, when the robot has one.
    table: Option<Solver>,
    /// The free joint's angle (rad), seven joints.
    free: Option<f64>,
}

impl crate::robots::KinematicsTask for Solve<'_> {
    type Output = Result<String, CliError>;

    fn run<const N: usize, R: Robot<N> + Copy>(self, robot: R) -> Self::Output {
        let limits = robot.limits();
        if let Some(table) = &self.table {
            return closed_form::<N, R>(&robot, table, &self.target, self.revolute, self.free);
        }
        let mut rng = SplitMix64::new(0x5eed5);
        let mut seeds = vec![robot.home()];
        for _ in 0..EXTRA_SEEDS {
            seeds.push(SVector::from(rng.within(&limits, std::f64::consts::PI)));
        }
        let mut found: Vec<SVector<f64, N>> = Vec::new();
        let mut last_error = None;
        for seed in &seeds {
            match robot.ik_numeric(&self.target, seed) {
                Ok(q) => {
                    if !found.iter().any(|f| (f - q).amax() < 1e-6) {
                        found.push(q);
                    }
                }
                Err(dhgen_runtime::ik::IkError::InvalidTarget) => {
                    return Err(not_rigid());
                }
                Err(e) => last_error = Some(e),
            }
        }
        let mut out = String::new();
        if found.is_empty() {
            use dhgen_runtime::ik::IkError;
            let why = match last_error {
                Some(IkError::Unreachable { residual } | IkError::IterationLimit { residual }) => {
                    format!(
                        "the target seems out of reach (closest pose error {residual:.3e} m/rad)"
                    )
                }
                Some(e) => format!("{e:?}"),
                None => "no seed converged".into(),
            };
            return Err(CliError::NoSolution(format!("no solution found: {why}")));
        }
        found.sort_by(|a, b| {
            a.iter()
                .zip(b.iter())
                .map(|(x, y)| x.total_cmp(y))
                .find(|o| o.is_ne())
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let _ = writeln!(
            out,
            "{} solution(s); angles in deg, lengths in m:",
            found.len()
        );
        for (k, q) in found.iter().enumerate() {
            let values: Vec<String> = (0..N)
                .map(|i| {
                    let v = if self.revolute[i] {
                        q[i].to_degrees()
                    } else {
                        q[i]
                    };
                    format!("{v:>10.4}")
                })
                .collect();
            let within = (0..N).all(|i| q[i] >= limits[i][0] && q[i] <= limits[i][1]);
            let err = (robot.fk(q) - self.target).amax();
            let status = if within {
                "within limits"
            } else {
                "OUTSIDE limits"
            };
            let _ = writeln!(
                out,
                "  {:>2}: {}  {status}, pose error {err:.1e}",
                k + 1,
                values.join(" ")
            );
        }
        Ok(out)
    }
}

/// Formats one solution: joint values, limit status, pose error.
fn line<const N: usize>(
    k: usize,
    q: &[f64; N],
    revolute: &[bool],
    within: bool,
    extra: &str,
) -> String {
    let values: Vec<String> = (0..N)
        .map(|i| {
            let v = if revolute[i] { q[i].to_degrees() } else { q[i] };
            format!("{v:>10.4}")
        })
        .collect();
    let status = if within {
        "within limits"
    } else {
        "OUTSIDE limits"
    };
    format!("  {:>2}: {}  {status}{extra}\n", k + 1, values.join(" "))
}

/// The robot's limits as a `K`-joint table's (the last joint's repeated
/// where `K` exceeds the robot's joints).
fn limits_as<const K: usize, const N: usize, R: Robot<N>>(robot: &R) -> [[f64; 2]; K] {
    std::array::from_fn(|i| robot.limits()[i.min(N - 1)])
}

/// Every closed-form branch, with its limit status (and roll error for 5 joints).
fn closed_form<const N: usize, R: Robot<N>>(
    robot: &R,
    solver: &Solver,
    target: &Matrix4<f64>,
    revolute: &[bool],
    free: Option<f64>,
) -> Result<String, CliError> {
    let t: [[f64; 4]; 4] = std::array::from_fn(|r| std::array::from_fn(|c| target[(r, c)]));
    if !ik_is_rigid(&t) {
        return Err(not_rigid());
    }
    let limits6 = || limits_as::<6, N, R>(robot);
    // The six-joint solvers, as a set of six-joint solutions.
    let six_at = |solver: &Solver, t: &[[f64; 4]; 4]| match solver {
        Solver::Ur(table) => Some(ik_ur::<6>(table, &limits6(), t)),
        Solver::Wrist(table) => Some(ik_wrist(table, &limits6(), t)),
        Solver::Pieper(table) => Some(ik_pieper(table, &limits6(), t)),
        Solver::Parallel(table) => Some(ik_three_parallel(table, &limits6(), t)),
        _ => None,
    };
    let six = |solver: &Solver| six_at(solver, &t);
    match solver {
        Solver::Ur(table) if N == 5 => report(&ik_ur::<N>(table, &robot.limits(), &t), revolute),
        Solver::Ur(_) | Solver::Wrist(_) | Solver::Pieper(_) | Solver::Parallel(_) => report(
            &six(solver).unwrap_or(IkSolutionSet::<6>::empty()),
            revolute,
        ),
        Solver::Calibrated(nominal, general) => {
            let at = |x: &[[f64; 4]; 4]| six_at(nominal, x).unwrap_or(IkSolutionSet::empty());
            let sols: IkSolutionSet<6, IK_GENERAL_SOLUTIONS> = polish(
                robot,
                &t,
                revolute,
                Polish::Calibrated(general.as_deref(), &at, nominal.calibrated_nudge()),
            );
            report(&sols, revolute)
        }
        Solver::General(table) => {
            let raw = ik_general(table, &limits6(), &t);
            let sols: IkSolutionSet<6, IK_GENERAL_SOLUTIONS> =
                polish(robot, &t, revolute, Polish::General(table, &raw));
            report(&sols, revolute)
        }
        Solver::Free(table) => {
            let limits7 = limits_as::<7, N, R>(robot);
            let value = free.unwrap_or(robot.home()[table.free.min(N - 1)]);
            let head = format!(
                "joint {} held at {:.4} deg{}\n",
                table.free + 1,
                value.to_degrees(),
                if free.is_none() {
                    " (its home; --free sets it)"
                } else {
                    ""
                }
            );
            report(&ik_free(table, &limits7, &t, value), revolute).map(|r| head + &r)
        }
        Solver::FiveJoint(table) => {
            let limits5 = limits_as::<5, N, R>(robot);
            report(&ik_pieper_five(table, &limits5, &t), revolute)
        }
        Solver::PositionRoll(table) => {
            let limits4 = limits_as::<4, N, R>(robot);
            report(&ik_pieper_position_roll(table, &limits4, &t), revolute)
        }
        Solver::TwoJoint(table) => {
            let limits2 = limits_as::<2, N, R>(robot);
            report(&ik_two_joint(table, &limits2, &t), revolute)
        }
        Solver::Positioning(table) => {
            let limits3 = limits_as::<3, N, R>(robot);
            report(&ik_pieper_position(table, &limits3, &t), revolute)
        }
        Solver::Planar(table) => {
            let fk = |q: &[f64; N]| {
                let m = robot.fk(&SVector::from(*q));
                std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)]))
            };
            report(&ik_planar::<N>(table, &robot.limits(), fk, &t), revolute)
        }
    }
}

/// How `polish` refines its starting points.
enum Polish<'a> {
    /// Newton's method on each of the general solver's candidates, then the
    /// mirror images of the solutions where the arm has a mirror symmetry
    /// (`ik_general_polish`).
    General(
        &'a IkGeneralTable,
        &'a IkSolutionSet<6, IK_GENERAL_CANDIDATES>,
    ),
    /// A calibrated arm's nominal closed form (at any target), polished as
    /// the generated module does (`ik_calibrated`, with the real table's
    /// general-solver table where there is one, and whether to nudge).
    Calibrated(
        Option<&'a IkGeneralTable>,
        &'a dyn Fn(&[[f64; 4]; 4]) -> IkSolutionSet<6>,
        bool,
    ),
}

/// Six-joint solutions refined by Newton's method on the robot's own fk and
/// Jacobian, as `how` says; the branches that do not converge dropped.
fn polish<const N: usize, const C: usize, R: Robot<N>>(
    robot: &R,
    t: &[[f64; 4]; 4],
    revolute: &[bool],
    how: Polish,
) -> IkSolutionSet<6, C> {
    let pad = |q: &[f64; 6]| SVector::<f64, N>::from_fn(|i, _| q[i.min(5)]);
    let fk = |q: &[f64; 6]| {
        let m = robot.fk(&pad(q));
        std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)]))
    };
    let jacobian = |q: &[f64; 6]| {
        let j = robot.jacobian(&pad(q));
        std::array::from_fn(|r| std::array::from_fn(|c| j[(r, c.min(N - 1))]))
    };
    let prismatic: [bool; 6] = std::array::from_fn(|i| !revolute[i.min(N - 1)]);
    let limits = limits_as::<6, N, R>(robot);
    match how {
        Polish::Calibrated(general, nominal, nudge) => ik_calibrated(
            fk,
            |q| (fk(q), jacobian(q)),
            &limits,
            &prismatic,
            nominal,
            general,
            nudge,
            t,
        ),
        Polish::General(table, raw) => ik_general_polish(
            fk,
            |q| (fk(q), jacobian(q)),
            &limits,
            &prismatic,
            table,
            raw,
            t,
        ),
    }
}

/// The solutions as text, one line each; five joints add the roll error.
fn report<const M: usize, const C: usize>(
    sols: &IkSolutionSet<M, C>,
    revolute: &[bool],
) -> Result<String, CliError> {
    if sols.is_empty() {
        return Err(out_of_reach());
    }
    let mut out = format!("{} solution(s); angles in deg, lengths in m:\n", sols.len());
    for (k, q) in sols.as_slice().iter().enumerate() {
        // The general solver's roots have no branch names.
        let mut extra = sols.branch(k).map(branch_words).unwrap_or_default();
        if M == 5 {
            extra += &format!(
                ", roll about the tool axis off by {:.4} deg",
                sols.roll_error(k).unwrap_or(0.0).to_degrees()
            );
        }
        out += &line(k, q, revolute, sols.is_within_limits(k), &extra);
    }
    Ok(out)
}

/// The branch in words.
fn branch_words(b: IkBranch) -> String {
    format!(
        ", shoulder {}, wrist {}, elbow {}",
        if b.shoulder { "right" } else { "left" },
        if b.wrist { "down" } else { "up" },
        if b.elbow { "down" } else { "up" }
    )
}

fn not_rigid() -> CliError {
    CliError::Argument(
        "the target is not a rigid transform within reach of any arm (orthonormal rotation, last row 0 0 0 1, translation within 1e6 m)".into(),
    )
}

fn out_of_reach() -> CliError {
    CliError::NoSolution("no solution: the target is out of reach".into())
}
