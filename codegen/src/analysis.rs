//! Structure of a chain: which joint axes are parallel, which intersect.
//!
//! Relations are decided numerically on the symbolic model evaluated at
//! several pseudo-random configurations: a relation holds only if it holds at
//! every sample (to `TOLERANCE`), so configuration-dependent coincidences are
//! not reported.

use crate::description::{Convention, Robot};
use crate::kinematics;
use crate::sym::Graph;

/// Absolute tolerance (m, or sine of the angle between axes).
pub const TOLERANCE: f64 = 1e-9;

/// How two joint axes relate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// Same line.
    Coincident,
    /// Parallel, distinct lines.
    Parallel,
    /// Meet in one point.
    Intersecting,
    /// Neither parallel nor intersecting.
    Skew,
}

/// The relation of every pair of joint axes `(i, j, relation)`, `i < j`, 0-based.
pub fn axis_relations(robot: &Robot) -> Vec<(usize, usize, Relation)> {
    let mut g = Graph::new();
    let kin = kinematics::derive(&mut g, robot);
    let n = robot.dof();
    let mut outputs = Vec::new();
    for i in 0..n {
        let f = match robot.convention {
            Convention::Standard if i == 0 => None,
            Convention::Standard => Some(kin.link_frames[i - 1]),
            Convention::Modified => Some(kin.link_frames[i]),
        };
        match f {
            Some(f) => {
                outputs.extend(f.z_axis());
                outputs.extend(f.p);
            }
            None => {
                let (z, o) = (g.zero(), g.one());
                outputs.extend([z, z, o, z, z, z]);
            }
        }
    }
    let mut rng = dhgen_kernels::SplitMix64::new(0x9e37_79b9_7f4a_7c15);
    let mut samples = Vec::new();
    for _ in 0..5 {
        let q: Vec<f64> = (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect();
        samples.push(g.eval(&outputs, &q));
    }
    let mut out = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let rel = samples
                .iter()
                .map(|v| relation(&v[6 * i..6 * i + 6], &v[6 * j..6 * j + 6]))
                .reduce(|a, b| if a == b { a } else { Relation::Skew })
                .unwrap_or(Relation::Skew);
            out.push((i, j, rel));
        }
    }
    out
}

fn relation(a: &[f64], b: &[f64]) -> Relation {
    let (da, pa) = ([a[0], a[1], a[2]], [a[3], a[4], a[5]]);
    let (db, pb) = ([b[0], b[1], b[2]], [b[3], b[4], b[5]]);
    let w = [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]];
    let c = cross(da, db);
    let sin = norm(c);
    if sin < TOLERANCE {
        // Distance between parallel lines: |w x da|.
        if norm(cross(w, da)) < TOLERANCE {
            Relation::Coincident
        } else {
            Relation::Parallel
        }
    } else if (dot(w, c) / sin).abs() < TOLERANCE {
        Relation::Intersecting
    } else {
        Relation::Skew
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::parse;

    #[test]
    fn planar_axes_are_parallel_and_a_wrist_intersects() {
        let text = "name: t\nconvention: standard\nunits: {length: m, angle: deg}\njoints:\n  - {name: a, alpha: 0, a: 1, d: 0, theta: 0}\n  - {name: b, alpha: 90, a: 0, d: 0, theta: 0}\n  - {name: c, alpha: 0, a: 0, d: 0, theta: 0}\n";
        let r = parse("t.yaml", text).unwrap().robot;
        let rel = axis_relations(&r);
        assert_eq!(rel[0], (0, 1, Relation::Parallel));
        assert_eq!(rel[2], (1, 2, Relation::Intersecting));
    }
}
