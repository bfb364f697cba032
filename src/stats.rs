//! `dhgen stats [--max N] [--build]`: how generation scales. For random
//! general chains of 2..=N revolute joints (no right angles, no zero lengths,
//! physical inertias everywhere) it reports the generation time of the full
//! module, its lines, the operation count of each function and, with
//! `--build`, the time `rustc -O` takes to compile the emitted module alone;
//! then the growth exponent of each column (least squares on log-log).

use std::fmt::Write as _;
use std::time::Instant;

use dhgen_codegen::derive;
use dhgen_codegen::description::{Actuator, Convention, DhRow, Inertia, Joint, JointKind, Robot};
use dhgen_codegen::render::{Origin, render};

use crate::error::CliError;
use dhgen_runtime::SplitMix64;

/// A random general chain of `n` joints.
fn chain(n: usize) -> Robot {
    let mut rng = SplitMix64::new(0x57a7 + n as u64);
    Robot {
        name: format!("chain{n}"),
        description: String::new(),
        convention: Convention::Standard,
        gravity: [0.0, 0.0, -9.81],
        joints: (0..n)
            .map(|i| {
                let m = rng.uniform(1.0, 5.0);
                let [a, b, c]: [f64; 3] = rng.array(0.01, 0.1);
                Joint {
                    name: format!("j{i}"),
                    kind: JointKind::Revolute,
                    dh: DhRow {
                        alpha: rng.uniform(0.2, 1.3),
                        a: rng.uniform(0.1, 0.5),
                        d: rng.uniform(0.1, 0.5),
                        theta: rng.uniform(0.2, 1.3),
                    },
                    home: 0.0,
                    limits: None,
                    inertia: Some(Inertia {
                        mass: m,
                        com: rng.array(-0.1, 0.1),
                        tensor: [[b + c, 0.0, 0.0], [0.0, a + c, 0.0], [0.0, 0.0, a + b]],
                    }),
                    actuator: Actuator {
                        inertia: 0.1,
                        viscous: 1.0,
                        coulomb: 0.5,
                    },
                }
            })
            .collect(),
        tool: Some(DhRow {
            alpha: 0.0,
            a: 0.0,
            d: 0.1,
            theta: 0.0,
        }),
        payload: None,
    }
}

/// The slope of log y against log x (the growth exponent).
fn exponent(xs: &[f64], ys: &[f64]) -> f64 {
    let pts: Vec<(f64, f64)> = xs
        .iter()
        .zip(ys)
        .filter(|(_, y)| **y > 0.0)
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    let k = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / k, sy / k);
    let (num, den) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    num / den
}

/// Runs the report and prints it as Markdown.
pub fn run(max: usize, build: bool) -> Result<(), CliError> {
    if !(2..=12).contains(&max) {
        return Err(CliError::Argument(format!(
            "--max must be in 2..=12, got {max}"
        )));
    }
    let columns = [
        "fk",
        "jacobian",
        "inverse_dynamics",
        "mass_matrix",
        "coriolis_matrix",
        "regressor",
        "regressor_slotine_li",
        "forward_dynamics",
        "inverse_dynamics_derivatives",
        "forward_dynamics_derivatives",
    ];
    let mut out = String::from("| joints | generation (ms) | lines |");
    for c in columns {
        let _ = write!(out, " {c} (ops) |");
    }
    if build {
        out.push_str(" rustc -O (s) |");
    }
    out.push('\n');
    out.push_str(&"|---".repeat(3 + columns.len() + usize::from(build)));
    out.push_str("|\n");
    let mut series: Vec<Vec<f64>> = vec![Vec::new(); 3 + columns.len()];
    let mut ns = Vec::new();
    for n in 2..=max {
        let robot = chain(n);
        let start = Instant::now();
        let module = render(
            &derive(&robot),
            Origin {
                label: "stats",
                text: "",
            },
            // One file that rustc compiles on its own (`--build`).
            dhgen_codegen::EmitOptions {
                standalone: true,
                ..Default::default()
            },
        );
        let ms = start.elapsed().as_secs_f64() * 1e3;
        let lines = module.source.lines().count();
        let _ = write!(out, "| {n} | {ms:.1} | {lines} |");
        ns.push(n as f64);
        series[0].push(ms);
        series[1].push(lines as f64);
        for (k, c) in columns.iter().enumerate() {
            let ops = module
                .functions
                .iter()
                .find(|f| f.name == *c)
                .map_or(0, |f| f.ops.total());
            let _ = write!(out, " {ops} |");
            series[3 + k].push(ops as f64);
        }
        if build {
            let s = dhgen_codegen::rustc::compile_standalone(
                &module.source,
                &["-C", "opt-level=3"],
                &format!("stats-{n}"),
            )
            .map_err(CliError::Failed)?;
            let _ = write!(out, " {s:.1} |");
            series[2].push(s);
        }
        out.push('\n');
        eprintln!("{n} joints done");
    }
    let _ = write!(
        out,
        "| growth exponent | {:.2} | {:.2} |",
        exponent(&ns, &series[0]),
        exponent(&ns, &series[1])
    );
    for k in 0..columns.len() {
        let _ = write!(out, " {:.2} |", exponent(&ns, &series[3 + k]));
    }
    if build {
        let _ = write!(out, " {:.2} |", exponent(&ns, &series[2]));
    }
    out.push('\n');
    crate::stdout::write(&out);
    Ok(())
}
