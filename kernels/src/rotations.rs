//! Rotation helpers shared by the closed-form solvers: elementary rotations
//! applied to vectors from their (cos, sin) pairs, the fixed base and tool
//! frames (of a DH chain, and of a product-of-exponentials `IkChain`), the trigonometric equation a cos t + b sin t = k
//! and the wrist angles of Rz(a) Rx(+-90) Rz(b) Rx(+-90) Rz(c). Every angle is
//! carried as its (cos, sin) pair; atan2 is called once per output angle.

use super::math::Math;
use super::subproblems::{IkV3, ik_dot};
use super::tables::{IkChain, IkFrame};

/// A 3x3 rotation, row-major.
pub type IkM3 = [[f64; 3]; 3];

/// The identity `IkFrame`.
pub const IK_IDENTITY: IkFrame = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];

/// `Rz(-t) v` (the transpose) from `(cos t, sin t)`.
#[inline]
pub(crate) fn ik_rz_t(c: f64, s: f64, v: [f64; 3]) -> [f64; 3] {
    [c * v[0] + s * v[1], c * v[1] - s * v[0], v[2]]
}

/// `Rx(sigma 90 deg)^T v` for `sigma = +-1`, exactly.
#[inline]
pub(crate) fn ik_rx_quarter_t(sigma: f64, v: [f64; 3]) -> [f64; 3] {
    [v[0], sigma * v[2], -sigma * v[1]]
}

/// `B^-1 T F^-1` for a target `T`, given `B^-1` and `F^-1`: the pose of the
/// last DH frame of the standard chain in its base frame, as (R, p).
#[allow(clippy::needless_range_loop)]
// index loops over small fixed matrices
// Always inlined: the solver's constants (signs, identity frames) fold into it.
#[inline(always)]
pub(crate) fn ik_chain_pose(
    base_inv: &IkFrame,
    target: &[[f64; 4]; 4],
    tool_inv: &IkFrame,
) -> (IkM3, [f64; 3]) {
    // T F^-1 first, then B^-1 (T F^-1); identities skipped (a constant test
    // once the table is inlined).
    let mut tf = [[0.0; 4]; 3];
    if *tool_inv == IK_IDENTITY {
        tf.copy_from_slice(&target[..3]);
    } else {
        for i in 0..3 {
            for j in 0..4 {
                let mut x = target[i][0] * tool_inv[0][j]
                    + target[i][1] * tool_inv[1][j]
                    + target[i][2] * tool_inv[2][j];
                if j == 3 {
                    x += target[i][3];
                }
                tf[i][j] = x;
            }
        }
    }
    let mut r = [[0.0; 3]; 3];
    let mut p = [0.0; 3];
    if *base_inv == IK_IDENTITY {
        for i in 0..3 {
            r[i] = [tf[i][0], tf[i][1], tf[i][2]];
            p[i] = tf[i][3];
        }
        return (r, p);
    }
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] =
                base_inv[i][0] * tf[0][j] + base_inv[i][1] * tf[1][j] + base_inv[i][2] * tf[2][j];
        }
        p[i] = base_inv[i][0] * tf[0][3]
            + base_inv[i][1] * tf[1][3]
            + base_inv[i][2] * tf[2][3]
            + base_inv[i][3];
    }
    (r, p)
}

/// The pose a chain in product-of-exponentials form must reach, as `R_06`
/// (the target's rotation times `R_6T^T`) and the target's position: for a
/// chain read backwards, the target's inverse.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
pub(crate) fn ik_chain_target(chain: &IkChain, target: &[[f64; 4]; 4]) -> (IkM3, IkV3) {
    let (reversed, r6t) = (chain.reversed, &chain.r6t);
    let mut r = [[0.0; 3]; 3];
    let mut p = [0.0; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = if reversed { target[j][i] } else { target[i][j] };
        }
    }
    for i in 0..3 {
        p[i] = if reversed {
            -(r[i][0] * target[0][3] + r[i][1] * target[1][3] + r[i][2] * target[2][3])
        } else {
            target[i][3]
        };
    }
    let mut r06 = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            // The constant first: its zero entries drop out (see `subproblems`).
            r06[i][j] = ik_dot(r6t[j], r[i]);
        }
    }
    (r06, p)
}

/// `R v` for a rotation `R` and a constant `v` (the constant first in each
/// product, so its zero entries drop out).
#[inline(always)]
pub(crate) fn ik_apply(r: &IkM3, v: IkV3) -> IkV3 {
    [ik_dot(v, r[0]), ik_dot(v, r[1]), ik_dot(v, r[2])]
}

/// `R^T v`.
#[inline(always)]
pub(crate) fn ik_apply_t(r: &IkM3, v: IkV3) -> IkV3 {
    core::array::from_fn(|j| r[0][j] * v[0] + r[1][j] * v[1] + r[2][j] * v[2])
}

/// Column `j` of a rotation matrix.
#[inline]
pub(crate) fn ik_column(r: &IkM3, j: usize) -> [f64; 3] {
    [r[0][j], r[1][j], r[2][j]]
}

/// Room for the atan2 evaluations of one closed-form query. At most: the
/// spherical wrist 32 (2 for theta1, 3 per theta1 for the elbow, and for
/// each of the 4 arms 3, or 6 at the wrist singularity), the UR family 26.
pub(crate) const IK_MAX_ANGLES: usize = 36;

/// `atan(k / 4)` for k = 1..4 (correctly rounded), as increments.
const IK_ATAN_STEPS: [f64; 4] = [
    0.24497866312686414,
    0.4636476090008061 - 0.24497866312686414,
    0.6435011087932844 - 0.4636476090008061,
    core::f64::consts::FRAC_PI_4 - 0.6435011087932844,
];

/// The atan2 arguments of one query, evaluated together at the end. In these
/// solvers every angle is a leaf: what follows it needs only its (cos, sin)
/// pair, so the angles can wait for one branch-free loop that the compiler
/// vectorises, instead of a chain of library calls.
pub(crate) struct IkAngles {
    y: [f64; IK_MAX_ANGLES],
    x: [f64; IK_MAX_ANGLES],
    len: usize,
}

impl IkAngles {
    #[inline]
    pub(crate) fn new() -> Self {
        Self {
            y: [0.0; IK_MAX_ANGLES],
            x: [1.0; IK_MAX_ANGLES],
            len: 0,
        }
    }

    /// Queues `atan2(y, x)`; its index in `solve`'s result.
    #[inline]
    pub(crate) fn add(&mut self, y: f64, x: f64) -> usize {
        debug_assert!(
            self.len < IK_MAX_ANGLES,
            "more atan2 lanes than IK_MAX_ANGLES"
        );
        let i = self.len.min(IK_MAX_ANGLES - 1);
        self.y[i] = y;
        self.x[i] = x;
        self.len = i + 1;
        i
    }

    /// Every queued angle, written over its `y`. One lane: the octant by
    /// comparisons, `atan(n / d)` with `n / d` in [0, 1] reduced by the
    /// nearest `c = k / 4` to `t = (n - c d) / (d + c n)`, `|t| <= 1/8`, one
    /// division for both, and the Taylor series of `atan t / t` to `t^16`
    /// (the first term left out is below 3e-18 relative). A batch with a
    /// zero, huge, infinite or NaN argument (the singular configurations)
    /// goes to the library's `atan2` as a whole. The runtime's tests hold it
    /// to the library's within 1e-15 (2 ulp of pi).
    #[allow(clippy::needless_range_loop)] // lanes of three parallel arrays
    #[inline]
    pub(crate) fn solve<M: Math>(&mut self) -> &[f64; IK_MAX_ANGLES] {
        let n = self.len;
        let special = self.y[..n].iter().zip(&self.x[..n]).any(|(y, x)| {
            let d = x.abs().max(y.abs());
            !(d > 0.0 && d < 1e300)
        });
        if special {
            for i in 0..n {
                self.y[i] = M::atan2(self.y[i], self.x[i]);
            }
            return &self.y;
        }
        for i in 0..n {
            let (y, x) = (self.y[i], self.x[i]);
            let (ax, ay) = (x.abs(), y.abs());
            let swap = ay > ax;
            let n = if swap { ax } else { ay };
            let d = if swap { ay } else { ax };
            let f = |b: bool| if b { 1.0 } else { 0.0 };
            let (f1, f2, f3, f4) = (
                f(n > 0.125 * d),
                f(n > 0.375 * d),
                f(n > 0.625 * d),
                f(n > 0.875 * d),
            );
            let c = 0.25 * (f1 + f2 + f3 + f4);
            let base = f1 * IK_ATAN_STEPS[0]
                + f2 * IK_ATAN_STEPS[1]
                + f3 * IK_ATAN_STEPS[2]
                + f4 * IK_ATAN_STEPS[3];
            let t = (n - c * d) / (d + c * n);
            let z = t * t;
            // atan t = t (1 - z/3 + z^2/5 - ... + z^8/17), by Estrin's scheme.
            let z2 = z * z;
            let z4 = z2 * z2;
            let p01 = 1.0 - z * (1.0 / 3.0);
            let p23 = 1.0 / 5.0 - z * (1.0 / 7.0);
            let p45 = 1.0 / 9.0 - z * (1.0 / 11.0);
            let p67 = 1.0 / 13.0 - z * (1.0 / 15.0);
            let p = (p01 + z2 * p23) + z4 * ((p45 + z2 * p67) + z4 * (1.0 / 17.0));
            let r = base + t * p;
            let r = if swap {
                core::f64::consts::FRAC_PI_2 - r
            } else {
                r
            };
            let r = if x < 0.0 {
                core::f64::consts::PI - r
            } else {
                r
            };
            self.y[i] = r.copysign(y);
        }
        &self.y
    }
}

/// `a cos t + b sin t = k`: up to two roots `(cos t, sin t)`, merged when
/// tangent. With `phi = atan2(b, a)` and `delta = acos(k / r)` the roots are
/// `phi +- delta`; their cosines and sines come from the angle-sum formulas.
/// With `slack > 0` (a calibrated arm's nominal table) `|k| / r` may exceed
/// 1 by up to `slack`: it is reflected about 1 (`2 - |k| / r`), which splits
/// the double root by about what the real arm's two roots are apart.
#[inline]
pub(crate) fn ik_trig<M: Math>(a: f64, b: f64, k: f64, slack: f64) -> ([(f64, f64); 2], usize) {
    let r = M::sqrt(a * a + b * b);
    if r < 1e-12 || k.abs() > r * (1.0 + 1e-12 + slack) || k.is_nan() {
        return ([(1.0, 0.0); 2], 0);
    }
    let (cp, sp) = (a / r, b / r);
    let cd = ik_reflect(k / r, slack);
    let sd = M::sqrt((1.0 - cd * cd).max(0.0));
    let plus = (cp * cd - sp * sd, sp * cd + cp * sd);
    let minus = (cp * cd + sp * sd, sp * cd - cp * sd);
    ([plus, minus], if sd == 0.0 { 1 } else { 2 })
}

/// A cosine `c` clamped into [-1, 1]; with `slack > 0`, reflected about
/// +-1 instead (`+-2 - c`), for the starting points of a calibrated arm.
#[inline]
pub(crate) fn ik_reflect(c: f64, slack: f64) -> f64 {
    if slack > 0.0 && c.abs() > 1.0 {
        2.0f64.copysign(c) - c
    } else {
        c.clamp(-1.0, 1.0)
    }
}

/// `atan2(-y, -x)` from `atan2(y, x)`: the angle plus or minus pi, in (-pi, pi].
#[inline]
pub(crate) fn ik_flip(x: f64) -> f64 {
    let pi = core::f64::consts::PI;
    if x > 0.0 { x - pi } else { x + pi }
}

/// One solution of a wrist rotation: `(cos a, sin a)` and the lanes of
/// `a`, `b`, `c` in the query's `IkAngles` batch.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct IkWristRoot {
    #[allow(dead_code)] // the UR family reads them, the spherical wrist does not
    pub(crate) ca: f64,
    #[allow(dead_code)] // see `ca`
    pub(crate) sa: f64,
    pub(crate) lanes: [usize; 3],
    /// The twin `(a + pi, -b, c + pi)` of the first root, read off its lanes.
    pub(crate) twin: bool,
}

impl IkWristRoot {
    /// `[a, b, c]` from the evaluated batch. The lanes are read one by one:
    /// `lanes.map(..)` was left out of line in the generated crate, a call
    /// per root.
    #[inline]
    pub(crate) fn angles(&self, angle: &[f64; IK_MAX_ANGLES]) -> [f64; 3] {
        let [a, b, c] = [
            angle[self.lanes[0]],
            angle[self.lanes[1]],
            angle[self.lanes[2]],
        ];
        if self.twin {
            [ik_flip(a), -b, ik_flip(c)]
        } else {
            [a, b, c]
        }
    }
}

/// The rotation `R = Rz(a) Rx(s4 90) Rz(b) Rx(s5 90) Rz(c)` (`s4, s5 = +-1`)
/// from its z column `v = R e_z` and x column `w = R e_x`: up to two
/// solutions, `sin b >= 0` first, their atan2 arguments queued in `angles`.
/// From `R e_z = Rz(a) (s5 sin b, 0, -s4 s5 cos b)` come `b` and `a`;
/// `Rz(c) e_x = (Rx Rz(b) Rx)^T Rz(-a) w` gives `c`. The second solution is
/// the twin `(a + pi, -b, c + pi)`, since `Rz(pi) Rx(s4 90) Rz(-b) Rx(s5 90)
/// Rz(pi) = Rx(s4 90) Rz(b) Rx(s5 90)`. Where `|sin b| < 1e-10` (the wrist
/// singularity) `c` is `c_singular` and `a` takes the whole rotation about
/// the common axis.
// Always inlined: the solver's constants (signs, identity frames) fold into it.
#[inline(always)]
pub(crate) fn ik_wrist_angles<M: Math>(
    v: [f64; 3],
    w: [f64; 3],
    s4: f64,
    s5: f64,
    c_singular: f64,
    angles: &mut IkAngles,
) -> ([IkWristRoot; 2], usize) {
    let mut out = [IkWristRoot::default(); 2];
    let cb = -s4 * s5 * v[2];
    if cb.abs() > 1.0 + 1e-12 || cb.is_nan() {
        return (out, 0);
    }
    let cb = cb.clamp(-1.0, 1.0);
    // |sin b| = |v_xy|: accurate near the singularity, where sqrt(1 - cos^2 b)
    // turns a rounding error of 1e-16 in cos b into 1e-8.
    let rho = M::sqrt(v[0] * v[0] + v[1] * v[1]);
    if rho >= 1e-10 {
        // v_xy = Rz(a) (s5 sin b, 0).
        let k = s5 / rho;
        let (ca, sa) = (k * v[0], k * v[1]);
        // Rz(c) e_x = Rx(s5)^T Rz(-b) Rx(s4)^T Rz(-a) w.
        let e = ik_rx_quarter_t(
            s5,
            ik_rz_t(cb, rho, ik_rx_quarter_t(s4, ik_rz_t(ca, sa, w))),
        );
        let lanes = [
            angles.add(sa, ca),
            angles.add(rho, cb),
            angles.add(e[1], e[0]),
        ];
        out[0] = IkWristRoot {
            ca,
            sa,
            lanes,
            twin: false,
        };
        out[1] = IkWristRoot {
            ca: -ca,
            sa: -sa,
            lanes,
            twin: true,
        };
        return (out, 2);
    }
    let mut len = 0;
    for i in 0..(if rho == 0.0 { 1 } else { 2 }) {
        let sb = if i == 0 { rho } else { -rho };
        // Rz(a) e_x = R Rz(-c) K^T e_x, K^T e_x = (cos b, 0, s5 sin b).
        let (cc, sc) = (M::cos(c_singular), M::sin(c_singular));
        let m = [cc * cb, -sc * cb, s5 * sb];
        let y = [
            v[1] * w[2] - v[2] * w[1],
            v[2] * w[0] - v[0] * w[2],
            v[0] * w[1] - v[1] * w[0],
        ];
        let x0 = m[0] * w[0] + m[1] * y[0] + m[2] * v[0];
        let x1 = m[0] * w[1] + m[1] * y[1] + m[2] * v[1];
        let n = M::sqrt(x0 * x0 + x1 * x1);
        if n == 0.0 {
            continue;
        }
        let (ca, sa) = (x0 / n, x1 / n);
        let lanes = [angles.add(sa, ca), angles.add(sb, cb), angles.add(sc, cc)];
        out[len] = IkWristRoot {
            ca,
            sa,
            lanes,
            twin: false,
        };
        len += 1;
    }
    (out, len)
}
