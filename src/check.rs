//! `dhgen check`: validation and a readable summary of a robot.

use std::fmt::Write as _;
use std::path::Path;

use dhgen_codegen::analysis::{Relation, axis_relations};
use dhgen_codegen::derivatives::{Costs, Counts, Mode, forward_mode_through_ldlt};
use dhgen_codegen::description::{Convention, JointKind, Robot};
use dhgen_codegen::{EmitOptions, Model, emit_derived};

use crate::error::CliError;

/// Runs the check and prints the summary; the error text on failure.
pub fn run(path: &Path) -> Result<(), CliError> {
    let loaded = crate::load(path)?;
    // Derived once: the module is rendered from it, and the derivatives'
    // candidate counts read it.
    let model = dhgen_codegen::derive(&loaded.robot);
    let module = emit_derived(&loaded, &model, EmitOptions::default());
    let mut out = summary(&loaded.robot, &path.display().to_string());
    let _ = writeln!(out, "generated functions (operations per call):");
    let width = module
        .functions
        .iter()
        .map(|f| f.name.len())
        .max()
        .unwrap_or(0);
    for f in &module.functions {
        let _ = writeln!(
            out,
            "  {:<width$} {} ({} temporaries)",
            f.name, f.ops, f.lets
        );
    }
    let _ = writeln!(
        out,
        "emitted module: {} lines",
        module.source.lines().count()
    );
    match &module.ik {
        Ok(family) => {
            let _ = writeln!(
                out,
                "inverse kinematics: {}; numeric solver too",
                family.describe()
            );
        }
        Err(why) => {
            let _ = writeln!(out, "inverse kinematics: numeric only ({why})");
        }
    }
    if let Some(why) = &module.dynamics_missing {
        let _ = writeln!(out, "{why}");
    }
    if let Some(costs) = &module.derivative_costs {
        derivative_report(&mut out, &model, costs);
    }
    if let Some(regrouped) = model.dynamics.as_ref().ok().map(|d| &d.regrouped)
        && !regrouped.is_empty()
    {
        let _ = writeln!(
            out,
            "on the base parameters (the fewer operations; p regrouped per call, Khalil & Kleinfinger): {}",
            regrouped.join(", ")
        );
    }
    if let Some(base) = &module.base_params {
        let total = dhgen_codegen::params::PARAMS_PER_JOINT * loaded.robot.dof();
        let _ = writeln!(out, "base parameters: {} of {total}", base.len());
        for b in base {
            let _ = writeln!(out, "  {b}");
        }
    }
    crate::stdout::write(&out);
    Ok(())
}

/// The candidate methods for the derivatives and their operation counts,
/// with the parameters symbolic and folded in; each function keeps its least.
fn derivative_report(out: &mut String, model: &Model, costs: &Costs) {
    let cell = |c: &Counts| {
        let mark = |m: Mode, v: usize| {
            if m == c.chosen {
                format!("{v} (kept)")
            } else {
                v.to_string()
            }
        };
        format!(
            "{} / {} / {} / {}",
            mark(Mode::Forward, c.forward),
            mark(Mode::Reverse, c.reverse),
            mark(Mode::Analytical, c.analytical),
            mark(Mode::Christoffel, c.christoffel)
        )
    };
    let _ = writeln!(
        out,
        "derivatives (operations by forward mode / reverse mode / the analytical \
         recursion of Carpentier-Mansard / forward mode with d tau/d qd = 2 C + dF/d qd; \
         parameters symbolic, then folded in):\n  \
         d tau/d(q, qd): {}; nominal {}\n  \
         d qdd/d(q, qd, tau) = -D^-1 d tau at qdd = FD: D^-1 and d tau at qdd = FD: {}; \
         nominal {} (then the product in a loop, {} multiply-adds)",
        cell(&costs.id),
        cell(&costs.id_nominal),
        cell(&costs.fd),
        cell(&costs.fd_nominal),
        2 * model.robot.dof().pow(3)
    );
    let dynamics = model.dynamics.as_ref().expect("the module has dynamics");
    let through = forward_mode_through_ldlt(&model.graph, &dynamics.terms);
    let _ = writeln!(
        out,
        "  d qdd/d(q, qd) by forward mode straight through the LDL^T solve: {through}"
    );
}

fn summary(robot: &Robot, file: &str) -> String {
    let mut out = String::new();
    let conv = match robot.convention {
        Convention::Standard => "standard",
        Convention::Modified => "modified",
    };
    let _ = writeln!(
        out,
        "{file}: robot `{}` (type {}), {} joints, {conv} DH, {}, {}",
        robot.name,
        robot.type_name(),
        robot.dof(),
        if robot.tool.is_some() {
            "with a tool row"
        } else {
            "no tool row"
        },
        if robot.has_dynamics() {
            "inertial data for every link"
        } else {
            "no inertial data (kinematics only)"
        }
    );
    let _ = writeln!(out, "joints:");
    for (i, j) in robot.joints.iter().enumerate() {
        let (kind, unit, scale) = match j.kind {
            JointKind::Revolute => ("revolute ", "deg", 180.0 / std::f64::consts::PI),
            JointKind::Prismatic => ("prismatic", "m", 1.0),
        };
        let limits = j.limits.map_or("unlimited".to_string(), |l| {
            format!("[{:.4}, {:.4}] {unit}", l.min * scale, l.max * scale)
        });
        let _ = writeln!(out, "  {:>2} {:<12} {kind} {limits}", i + 1, j.name);
    }
    let relations = axis_relations(robot);
    let _ = writeln!(out, "joint axes (1-based):");
    let mut any = false;
    for (i, j, rel) in relations {
        let word = match rel {
            Relation::Coincident => "coincide",
            Relation::Parallel => "are parallel",
            Relation::Intersecting => "intersect",
            Relation::Skew => continue,
        };
        any = true;
        let _ = writeln!(out, "  axes {} and {} {word}", i + 1, j + 1);
    }
    if !any {
        let _ = writeln!(out, "  no two axes are parallel or intersect");
    }
    out
}
