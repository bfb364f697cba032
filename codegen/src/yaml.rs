//! A checked description written back as YAML in the format
//! `description::parse` reads (docs/robot-format.md), in SI units (`length:
//! m`, `angle: rad`), every number in the shortest form that reads back to
//! the same double. `dhgen identify` writes identified robots with it.

use std::fmt::Write as _;

use crate::description::{Convention, DhRow, JointKind, Robot};

/// `s` as a YAML double-quoted scalar.
fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A number that reads back exactly.
fn num(x: f64) -> String {
    format!("{x:?}")
}

fn row(r: &DhRow) -> String {
    format!(
        "alpha: {}, a: {}, d: {}, theta: {}",
        num(r.alpha),
        num(r.a),
        num(r.d),
        num(r.theta)
    )
}

/// The YAML text of `robot`.
pub fn to_yaml(robot: &Robot) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "name: {}", robot.name);
    let _ = writeln!(s, "description: {}", quoted(&robot.description));
    let convention = match robot.convention {
        Convention::Standard => "standard",
        Convention::Modified => "modified",
    };
    let _ = writeln!(s, "convention: {convention}");
    let _ = writeln!(s, "units: {{length: m, angle: rad}}");
    let g = robot.gravity;
    let _ = writeln!(s, "gravity: [{}, {}, {}]", num(g[0]), num(g[1]), num(g[2]));
    let _ = writeln!(s, "joints:");
    for j in &robot.joints {
        let _ = writeln!(s, "  - name: {}", quoted(&j.name));
        let kind = match j.kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        };
        let _ = writeln!(s, "    type: {kind}");
        let r = &j.dh;
        for (k, v) in [
            ("alpha", r.alpha),
            ("a", r.a),
            ("d", r.d),
            ("theta", r.theta),
            ("home", j.home),
        ] {
            let _ = writeln!(s, "    {k}: {}", num(v));
        }
        if let Some(l) = j.limits {
            let mut parts = vec![
                format!("min: {}", num(l.min)),
                format!("max: {}", num(l.max)),
            ];
            if let Some(v) = l.velocity {
                parts.push(format!("velocity: {}", num(v)));
            }
            if let Some(e) = l.effort {
                parts.push(format!("effort: {}", num(e)));
            }
            let _ = writeln!(s, "    limits: {{{}}}", parts.join(", "));
        }
        if let Some(i) = j.inertia {
            let t = i.tensor;
            let _ = writeln!(s, "    inertia:");
            let _ = writeln!(s, "      mass: {}", num(i.mass));
            let _ = writeln!(
                s,
                "      com: [{}, {}, {}]",
                num(i.com[0]),
                num(i.com[1]),
                num(i.com[2])
            );
            let _ = writeln!(
                s,
                "      tensor: {{xx: {}, yy: {}, zz: {}, xy: {}, xz: {}, yz: {}}}",
                num(t[0][0]),
                num(t[1][1]),
                num(t[2][2]),
                num(t[0][1]),
                num(t[0][2]),
                num(t[1][2])
            );
        }
        let a = j.actuator;
        let _ = writeln!(
            s,
            "    actuator: {{inertia: {}, viscous: {}, coulomb: {}}}",
            num(a.inertia),
            num(a.viscous),
            num(a.coulomb)
        );
    }
    if let Some(t) = &robot.tool {
        let _ = writeln!(s, "tool: {{{}}}", row(t));
    }
    if let Some(p) = robot.payload {
        let _ = writeln!(
            s,
            "payload: {{rated_mass: {}, com: [{}, {}, {}]}}",
            num(p.rated_mass),
            num(p.com[0]),
            num(p.com[1]),
            num(p.com[2])
        );
    }
    s
}
