//! dhgen's generated inverse kinematics beside two peers on the same arms:
//! the `ik-geo` crate (Elias & Wen's IK-Geo in Rust) and EAIK (Ostermeier et
//! al., its pip wheel, driven by `eaik_bench.py`).
//!
//! Both peers take an arm as a product of exponentials: the joint axes `h_i`
//! and the offsets `p_{i-1,i}` between points on consecutive axes, all in the
//! base frame at the zero configuration, and an end frame whose rotation is
//! the identity there. [`Poe::of`] reads that description from dhgen's own
//! generated `fk` and `jacobian` at q = 0 (so both conventions, base and tool
//! rows come for free), and [`Poe::peer_target`] turns a dhgen target into
//! the peers' (the tool's zero-configuration rotation taken off).
//!
//! The answers are compared before anything is timed ([`agreement`]).

use dhgen_generated::{
    crx_type, elbow3, general6r, iiwa14, irb2400, jaco2, oblique3, panda, parallel_offset6,
    puma560, rx90, shoulder6, ur5, ur10e_calibrated, wrist_general6, wrist5,
};
use dhgen_kernels::solutions::ik_wrap;
use dhgen_kernels::subproblems::{ik_cross as cross, ik_dot as dot};

/// A homogeneous transform, row-major.
pub type Frame = [[f64; 4]; 4];

/// One arm as the benchmarks see it: dhgen's generated functions for an
/// `N`-joint module, with the joint held for seven-joint arms.
pub struct Arm<const N: usize> {
    /// The robot's name in `robots/`.
    pub name: &'static str,
    /// Generated forward kinematics.
    pub fk: fn(&[f64; N]) -> Frame,
    /// Generated geometric Jacobian (rows vx vy vz wx wy wz).
    pub jacobian: fn(&[f64; N]) -> [[f64; N]; 6],
    /// Joint limits (rad).
    pub limits: [[f64; 2]; N],
    /// The joint held by `ik` (seven joints), or `None` (six).
    pub free: Option<usize>,
    /// Every solution dhgen returns, with the free joint (if any) at `q[free]`.
    pub ik: fn(&Frame, f64) -> Vec<[f64; N]>,
    /// The number of dhgen's solutions only (what the timing loop calls).
    pub ik_count: fn(&Frame, f64) -> usize,
}

macro_rules! arm {
    ($m:ident, $n:literal) => {
        Arm::<$n> {
            name: stringify!($m),
            fk: $m::fk,
            jacobian: $m::jacobian,
            limits: $m::LIMITS,
            free: None,
            ik: |t, _| $m::ik(t).as_slice().to_vec(),
            ik_count: |t, _| $m::ik(t).len(),
        }
    };
}

macro_rules! seven {
    ($m:ident) => {
        Arm::<7> {
            name: stringify!($m),
            fk: $m::fk,
            jacobian: $m::jacobian,
            limits: $m::LIMITS,
            free: Some($m::IK_FREE_JOINT),
            ik: |t, f| $m::ik_free(t, f).as_slice().to_vec(),
            ik_count: |t, f| $m::ik_free(t, f).len(),
        }
    };
}

/// The six-joint revolute arms in `robots/` (ik-geo and EAIK take no
/// prismatic joint and no five-joint arm), closed-form structures first.
pub fn six_joint_arms() -> Vec<Arm<6>> {
    vec![
        arm!(ur5, 6),
        arm!(puma560, 6),
        arm!(irb2400, 6),
        arm!(rx90, 6),
        arm!(shoulder6, 6),
        arm!(wrist_general6, 6),
        arm!(parallel_offset6, 6),
        arm!(ur10e_calibrated, 6),
        arm!(crx_type, 6),
        arm!(jaco2, 6),
        arm!(general6r, 6),
    ]
}

/// The three-joint positioning arms: dhgen's `ik` gives every
/// configuration that places the tool origin (the rotation not used).
pub fn three_joint_arms() -> Vec<Arm<3>> {
    vec![arm!(elbow3, 3), arm!(oblique3, 3)]
}

/// The five-joint arm with a two-axis wrist: dhgen's `ik` reaches the pose.
pub fn five_joint_arms() -> Vec<Arm<5>> {
    vec![arm!(wrist5, 5)]
}

/// The seven-joint arms, one joint held (dhgen's `IK_FREE_JOINT`).
pub fn seven_joint_arms() -> Vec<Arm<7>> {
    vec![seven!(iiwa14), seven!(panda)]
}

/// An arm as a product of exponentials at the zero configuration.
#[derive(Clone, Debug)]
pub struct Poe<const N: usize> {
    /// Unit joint axes, base frame.
    pub h: [[f64; 3]; N],
    /// `p[0]`: base origin to a point on axis 1; `p[i]`: from that point on
    /// axis i to the one on axis i + 1; `p[N]`: axis N's point to the tool
    /// origin.
    pub p: Vec<[f64; 3]>,
    /// The tool's rotation at q = 0 (the peers' end frame is the identity there).
    pub r0: [[f64; 3]; 3],
}

/// Where the lines `a + s u` and `b + t v` meet (unit directions), if they
/// are not parallel and pass within 1e-10 m of each other.
fn intersection(a: [f64; 3], u: [f64; 3], b: [f64; 3], v: [f64; 3]) -> Option<[f64; 3]> {
    let n = cross(u, v);
    let nn = dot(n, n);
    let w: [f64; 3] = core::array::from_fn(|k| b[k] - a[k]);
    if nn < 1e-16 || dot(w, n).abs() > 1e-10 * nn.sqrt() {
        return None;
    }
    let s = dot(cross(w, v), n) / nn;
    Some(core::array::from_fn(|k| a[k] + s * u[k]))
}

impl<const N: usize> Poe<N> {
    /// The arm's axes and offsets from its Jacobian at q = 0: column i has
    /// angular part h_i and linear part v_i = h_i x (p_e - o_i) for any point
    /// o_i on the axis, so o_i = p_e + h_i x v_i is one (|h_i| = 1).
    pub fn of(arm: &Arm<N>) -> Self {
        let zero = [0.0; N];
        let t = (arm.fk)(&zero);
        let j = (arm.jacobian)(&zero);
        let pe = [t[0][3], t[1][3], t[2][3]];
        let h: [[f64; 3]; N] = core::array::from_fn(|i| [j[3][i], j[4][i], j[5][i]]);
        let mut points: Vec<[f64; 3]> = (0..N)
            .map(|i| {
                let hv = cross(h[i], [j[0][i], j[1][i], j[2][i]]);
                core::array::from_fn(|k| pe[k] + hv[k])
            })
            .collect();
        // Both peers read intersecting consecutive axes from a zero offset
        // between their points (a spherical wrist is p45 = p56 = 0), so the
        // point of an axis that meets the next one is their intersection.
        // Three axes through one point first (wrist, shoulder), then pairs.
        let mut fixed = vec![false; N];
        for i in 0..N.saturating_sub(2) {
            let a = intersection(points[i], h[i], points[i + 1], h[i + 1]);
            let b = intersection(points[i + 1], h[i + 1], points[i + 2], h[i + 2]);
            if let (Some(x), Some(y)) = (a, b)
                && (0..3).all(|k| (x[k] - y[k]).abs() < 1e-10)
            {
                for o in i..i + 3 {
                    points[o] = x;
                    fixed[o] = true;
                }
            }
        }
        for i in 0..N - 1 {
            if let Some(x) = intersection(points[i], h[i], points[i + 1], h[i + 1]) {
                for o in [i, i + 1] {
                    if !fixed[o] {
                        points[o] = x;
                        fixed[o] = true;
                    }
                }
            }
        }
        let mut p = Vec::with_capacity(N + 1);
        p.push(points[0]);
        for i in 1..N {
            p.push(core::array::from_fn(|k| points[i][k] - points[i - 1][k]));
        }
        p.push(core::array::from_fn(|k| pe[k] - points[N - 1][k]));
        let r0 = core::array::from_fn(|r| core::array::from_fn(|c| t[r][c]));
        Poe { h, p, r0 }
    }

    /// The peers' target for dhgen's `target`: rotation `R R0^T`, same origin.
    pub fn peer_target(&self, target: &Frame) -> ([[f64; 3]; 3], [f64; 3]) {
        let r = core::array::from_fn(|a| {
            core::array::from_fn(|b| (0..3).map(|k| target[a][k] * self.r0[b][k]).sum())
        });
        (r, [target[0][3], target[1][3], target[2][3]])
    }
}

/// Random targets within the joint limits (the configurations they come from
/// and dhgen's frames), the same for every peer.
pub fn targets<const N: usize>(arm: &Arm<N>, count: usize, seed: u64) -> Vec<([f64; N], Frame)> {
    let mut rng = dhgen_kernels::SplitMix64::new(seed);
    (0..count)
        .map(|_| {
            let q = rng.within(&arm.limits, core::f64::consts::PI);
            (q, (arm.fk)(&q))
        })
        .collect()
}

/// Largest element difference of two frames (rotation and translation).
pub fn frame_error(a: &Frame, b: &Frame) -> f64 {
    (0..3)
        .flat_map(|r| (0..4).map(move |c| (a[r][c] - b[r][c]).abs()))
        .fold(0.0, f64::max)
}

/// Largest wrapped angle difference between two configurations.
pub fn angle_distance<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    (0..N)
        .map(|i| ik_wrap(a[i] - b[i], -core::f64::consts::PI, core::f64::consts::PI).abs())
        .fold(0.0, f64::max)
}

/// How two solvers' answers compare on a set of targets.
#[derive(Clone, Debug, Default)]
pub struct Agreement {
    /// Targets tried.
    pub targets: usize,
    /// Targets whose configuration is among dhgen's solutions (1e-6).
    pub dhgen_hits: usize,
    /// Targets whose configuration is among the peer's solutions.
    pub peer_hits: usize,
    /// Targets where both sets are equal (each solution within 1e-6 of one
    /// of the other's).
    pub equal_sets: usize,
    /// Solutions the peer called exact that miss the target by more than 1e-6.
    pub peer_off_target: usize,
    /// Solutions from dhgen that miss the target by more than 1e-9.
    pub dhgen_off_target: usize,
    /// Solutions in total: dhgen's, the peer's that reach the target.
    pub solutions: (usize, usize),
}

/// Compares dhgen's solutions with a peer's on every target. `peer` returns
/// the peer's solutions as full configurations (the held joint included),
/// each with the peer's least-squares flag. A solution counts as the peer's
/// answer when it reaches the target (1e-6), whatever its flag (EAIK flags
/// every solution of its search-based families), and as off-target when it
/// is flagged exact and does not.
pub fn agreement<const N: usize>(
    arm: &Arm<N>,
    targets: &[([f64; N], Frame)],
    mut peer: impl FnMut(&Frame, &[f64; N]) -> Vec<([f64; N], bool)>,
) -> Agreement {
    let close = |a: &[f64; N], set: &[[f64; N]]| set.iter().any(|b| angle_distance(a, b) < 1e-6);
    let mut out = Agreement {
        targets: targets.len(),
        ..Agreement::default()
    };
    for (q, t) in targets {
        let free = arm.free.map_or(0.0, |f| q[f]);
        let ours = (arm.ik)(t, free);
        let mut theirs = Vec::new();
        for (s, least_squares) in peer(t, q) {
            let reaches = s.iter().all(|v| v.is_finite()) && frame_error(&(arm.fk)(&s), t) <= 1e-6;
            if reaches {
                theirs.push(s);
            } else if !least_squares {
                out.peer_off_target += 1;
            }
        }
        out.dhgen_hits += usize::from(close(q, &ours));
        out.peer_hits += usize::from(close(q, &theirs));
        let equal =
            ours.iter().all(|a| close(a, &theirs)) && theirs.iter().all(|a| close(a, &ours));
        out.equal_sets += usize::from(equal);
        out.dhgen_off_target += ours
            .iter()
            .filter(|s| frame_error(&(arm.fk)(s), t) > 1e-9)
            .count();
        out.solutions.0 += ours.len();
        out.solutions.1 += theirs.len();
    }
    out
}
