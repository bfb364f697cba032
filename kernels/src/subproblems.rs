//! The Paden-Kahan subproblems, the geometric building blocks of
//! closed-form inverse kinematics in product-of-exponentials form
//! (Paden 1985; Murray, Li & Sastry 1994, sec. 3.3; stated and solved as in
//! Elias & Wen 2022, "IK-Geo", sec. III):
//!
//! - **SP1** `rot(k, t) p1 = p2`: one angle;
//! - **SP2** `rot(k1, t1) p1 = rot(k2, t2) p2`: up to two angle pairs;
//! - **SP3** `|rot(k, t) p1 - p2| = d`: up to two angles;
//! - **SP4** `h . rot(k, t) p = d`: up to two angles;
//! - two ellipses `o1 + M1 (cos t1, sin t1) = o3 + M3 (cos t3, sin t3)` in the
//!   plane: up to four angle pairs, from a quartic (the core of IK-Geo's SP5
//!   and SP6).
//!
//! Axes are unit vectors. Every angle is returned as its `(cos, sin)` pair, so
//! a solver chains rotations without trigonometric calls and takes one atan2
//! per output angle at the end. A subproblem without an isolated solution
//! (a vector on the rotation axis: every angle solves it) gives the angle 0,
//! `(1, 0)`; one without a solution gives none.

use super::math::Math;
use super::polynomial::{IK_MAX_ROOTS, ik_real_roots_quartic};

/// A vector in R^3.
pub type IkV3 = [f64; 3];

/// A unit angle `(cos t, sin t)`.
pub type IkTrig = (f64, f64);

/// Up to two roots of a subproblem, and how many there are.
pub type IkRoots<T> = ([T; 2], usize);

/// Relative tolerance of a tangency: a subproblem whose equation misses its
/// range by less than this (relative to the range) has the one double root.
pub const IK_TANGENCY: f64 = 1e-10;

/// How near a singular configuration of the structure a subproblem may
/// come (the sine of the angle, as in `ik_sp4_doubtful`) before its roots
/// are taken as rough: SP4's angle is accurate to about `eps / sine` there
/// (an axis nearly along another, so that the equation hardly depends on
/// the angle) or `eps / sine` of the two roots' half-difference (nearly a
/// tangency), and at 1e-5 that is 1e-11, the most an exact solution may
/// carry into the pose before the pose misses the target by 1e-9.
pub const IK_ROUGH: f64 = 1e-5;

/// What the subproblems of one closed-form solve noted about their
/// equations on the way.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IkNotes {
    /// A calibrated arm's nominal table (`slack > 0`) came near a singular
    /// configuration of its structure (`ik_sp4_doubtful`): its solution set
    /// is marked doubtful (`IkSolutionSet::is_doubtful`).
    pub doubt: bool,
    /// A subproblem of an exact table (`slack` 0) came within `IK_ROUGH` of
    /// a singular configuration, where its roots carry more rounding error
    /// than the pose may: the solver refines its solutions on the chain
    /// (`polish::ik_refine`). A calibrated arm's nominal table never sets it:
    /// its solutions are polished on the real table anyway.
    pub rough: bool,
}

impl IkNotes {
    /// Notes SP4 `h . rot(k, t) p = d` (doubt as `ik_sp4_doubtful`, rough as
    /// `IK_ROUGH`).
    #[inline(always)]
    fn sp4<M: Math>(&mut self, h: IkV3, k: IkV3, p: IkV3, d: f64, slack: f64) {
        self.doubt |= ik_sp4_doubtful::<M>(h, k, p, d, slack);
        let (_, _, b, n, scale) = ik_sp4_equation(h, k, p, d);
        let sine2 = IK_ROUGH * IK_ROUGH;
        self.rough |= slack <= 0.0 && (n < sine2 * scale || (n - b * b).abs() < sine2 * n);
    }
}

// The products below skip a factor of the axis (or first argument) that is
// exactly zero. Axes and offsets come from a constant table, most of whose
// entries are 0 for an arm drawn along its base axes; the compiler may not
// drop `0 * x` itself (x might be NaN or infinite), but once the table is
// inlined these tests fold and the zero terms vanish from the code.

/// `x + a b`, unchanged when `a` is 0.
#[inline(always)]
fn ik_fma(x: f64, a: f64, b: f64) -> f64 {
    if a == 0.0 { x } else { x + a * b }
}

/// `a b - c d`, the terms whose first factor is 0 left out.
#[inline(always)]
fn ik_det(a: f64, b: f64, c: f64, d: f64) -> f64 {
    match (a == 0.0, c == 0.0) {
        (true, true) => 0.0,
        (true, false) => -(c * d),
        (false, true) => a * b,
        (false, false) => a * b - c * d,
    }
}

/// `a . b`, terms with a zero component of `a` left out.
#[inline(always)]
pub fn ik_dot(a: IkV3, b: IkV3) -> f64 {
    let first = if a[0] == 0.0 { 0.0 } else { a[0] * b[0] };
    ik_fma(ik_fma(first, a[1], b[1]), a[2], b[2])
}

/// `a x b`, terms with a zero component of `a` left out.
#[inline(always)]
pub fn ik_cross(a: IkV3, b: IkV3) -> IkV3 {
    [
        ik_det(a[1], b[2], a[2], b[1]),
        ik_det(a[2], b[0], a[0], b[2]),
        ik_det(a[0], b[1], a[1], b[0]),
    ]
}

/// `a + s b`.
#[inline(always)]
pub fn ik_axpy(a: IkV3, s: f64, b: IkV3) -> IkV3 {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

/// `a - b`.
#[inline(always)]
pub fn ik_sub(a: IkV3, b: IkV3) -> IkV3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `rot(k, t) p` by Rodrigues' formula, from `(cos t, sin t)`:
/// `c p + s (k x p) + (1 - c)(k . p) k`. For an axis along a base axis (a
/// constant of the table) it folds to a plane rotation.
#[inline(always)]
pub fn ik_rot(k: IkV3, (c, s): IkTrig, p: IkV3) -> IkV3 {
    let kxp = ik_cross(k, p);
    let w = (1.0 - c) * ik_dot(k, p);
    let mut out = [0.0; 3];
    for i in 0..3 {
        // Component i of k x p vanishes when k's other two components do.
        let (j, l) = ((i + 1) % 3, (i + 2) % 3);
        let x = if k[j] == 0.0 && k[l] == 0.0 {
            c * p[i]
        } else {
            c * p[i] + s * kxp[i]
        };
        out[i] = ik_fma(x, k[i], w);
    }
    out
}

/// `rot(k, -t) v`, the transpose.
#[inline(always)]
pub fn ik_rot_t(k: IkV3, (c, s): IkTrig, v: IkV3) -> IkV3 {
    ik_rot(k, (c, -s), v)
}

/// `-v`.
#[inline(always)]
pub fn ik_neg(v: IkV3) -> IkV3 {
    [-v[0], -v[1], -v[2]]
}

/// `|v|`.
#[inline(always)]
pub fn ik_norm<M: Math>(v: IkV3) -> f64 {
    M::sqrt(ik_dot(v, v))
}

/// `(a + ib)(c + id)`: the angle sum of two (cos, sin) pairs.
#[inline(always)]
pub fn ik_cmul(x: IkTrig, y: IkTrig) -> IkTrig {
    (x.0 * y.0 - x.1 * y.1, x.0 * y.1 + x.1 * y.0)
}

/// `(a, b) / |(a, b)|`, or the angle 0 for the zero vector.
#[inline(always)]
pub fn ik_unit<M: Math>(c: f64, s: f64) -> IkTrig {
    let n = M::sqrt(c * c + s * s);
    if n > 0.0 {
        let inv = 1.0 / n;
        (c * inv, s * inv)
    } else {
        (1.0, 0.0)
    }
}

/// SP1: the angle `t` with `rot(k, t) p1 = p2`, in the least-squares sense
/// (the angle between the components of `p1` and `p2` normal to `k`).
#[inline(always)]
pub fn ik_sp1<M: Math>(k: IkV3, p1: IkV3, p2: IkV3) -> IkTrig {
    let (c, s) = ik_sp1_scaled(k, p1, p2);
    ik_unit::<M>(c, s)
}

/// SP1 as `(r cos t, r sin t)` for some `r >= 0`, without the normalisation:
/// enough for an angle that only goes to atan2.
#[inline(always)]
pub fn ik_sp1_scaled(k: IkV3, p1: IkV3, p2: IkV3) -> IkTrig {
    // rot(k, t) p1 = (k.p1) k + c p1_perp + s (k x p1).
    let kxp = ik_cross(k, p1);
    let perp = ik_axpy(p1, -ik_dot(k, p1), k);
    (ik_dot(perp, p2), ik_dot(kxp, p2))
}

/// SP4: every `t` with `h . rot(k, t) p = d`. The degeneracy test is
/// relative to `|h| |p|`. `slack` is 0 for an exact table; for a calibrated
/// arm's nominal table an equation beyond its range by up to `slack`
/// (relative) still gives two roots, its gap reflected back into range, as
/// starting points for Newton's method on the real arm.
#[inline(always)]
pub fn ik_sp4<M: Math>(h: IkV3, k: IkV3, p: IkV3, d: f64, slack: f64) -> IkRoots<IkTrig> {
    let (a_c, a_s, b, n, scale) = ik_sp4_equation(h, k, p, d);
    if n <= 1e-24 * scale {
        // The left side does not depend on t: every angle or none.
        return if b * b <= 1e-20 * scale.max(1e-300) {
            ([(1.0, 0.0); 2], 1)
        } else {
            ([(1.0, 0.0); 2], 0)
        };
    }
    let gap = n - b * b;
    if gap < -(IK_TANGENCY + slack) * n {
        return ([(1.0, 0.0); 2], 0);
    }
    // (c, s) = (a_c b -+ a_s xi, a_s b +- a_c xi) / n, xi = sqrt(n - b^2):
    // unit vectors exactly (up to rounding), so one division serves both.
    // Reflected (|gap|) with slack: then b^2 > n and the pair is renormalised.
    let xi = M::sqrt(if slack > 0.0 { gap.abs() } else { gap.max(0.0) });
    if slack > 0.0 && gap < 0.0 {
        let b = b.signum() * M::sqrt(n + gap);
        let one = ik_unit::<M>(a_c * b - a_s * xi, a_s * b + a_c * xi);
        let two = ik_unit::<M>(a_c * b + a_s * xi, a_s * b - a_c * xi);
        return ([one, two], 2);
    }
    let inv = 1.0 / n;
    let one = ((a_c * b - a_s * xi) * inv, (a_s * b + a_c * xi) * inv);
    if xi == 0.0 {
        // At a tangency b^2 may exceed n by the tolerance: renormalise.
        return ([ik_unit::<M>(one.0, one.1); 2], 1);
    }
    let two = ((a_c * b + a_s * xi) * inv, (a_s * b - a_c * xi) * inv);
    ([one, two], 2)
}

/// SP4's equation `h . rot(k, t) p = d` as `a_c cos t + a_s sin t = b`:
/// `(a_c, a_s, b, n = a_c^2 + a_s^2, |h|^2 |p|^2)`.
#[inline(always)]
fn ik_sp4_equation(h: IkV3, k: IkV3, p: IkV3, d: f64) -> (f64, f64, f64, f64, f64) {
    // h . rot(k, t) p = (h.k)(k.p) + c h.p_perp + s h.(k x p) = d.
    let kp = ik_dot(k, p);
    let perp = ik_axpy(p, -kp, k);
    let a_c = ik_dot(h, perp);
    let a_s = ik_dot(h, ik_cross(k, p));
    let b = d - ik_dot(h, k) * kp;
    (
        a_c,
        a_s,
        b,
        a_c * a_c + a_s * a_s,
        ik_dot(h, h) * ik_dot(p, p),
    )
}

/// How near (the sine of the angle) a calibrated arm's nominal table may come
/// to a singular configuration of its structure (shoulder, elbow or wrist)
/// before its solution set is marked doubtful (`IkSolutionSet::is_doubtful`):
/// there the calibration offsets move the real branches by far more than
/// they are, and Newton's method from the nominal ones may lose some.
pub const IK_CALIBRATED_DOUBT: f64 = 0.02;

/// How far beyond the reach of a calibrated arm's nominal table a target may
/// lie (relative, in units of the table's `slack`) before the empty branch is
/// believed: closer than this its solution set is marked doubtful, since the
/// real arm may still reach it.
pub const IK_CALIBRATED_REACH: f64 = 3.0;

/// For a calibrated arm's nominal table (`slack > 0`; always `false` at 0):
/// whether the real arm may have roots of SP4 `h . rot(k, t) p = d`, or of
/// the subproblems solved after it, that the nominal solve gives no
/// starting point for (`ik_calibrated_doubtful` with the scale `|h|^2
/// |p|^2`). Its roots count as starting points only away from a fold: an
/// error `db` of `b` (a small fraction of `sqrt(scale)`) moves them by `db /
/// sqrt(n - b^2)`, and the subproblems after this one are solved at the
/// nominal root, so `n - b^2` within `IK_CALIBRATED_DOUBT^2` of `scale` (two
/// roots nearly one, the stretched elbow, or a short lever `sqrt(n)` and
/// roots not far apart) is in doubt. (The UR family carries that error into
/// its later equations instead, `ur::ik_ur`.)
#[inline(always)]
fn ik_sp4_doubtful<M: Math>(h: IkV3, k: IkV3, p: IkV3, d: f64, slack: f64) -> bool {
    if slack <= 0.0 {
        return false;
    }
    let (_, _, b, n, scale) = ik_sp4_equation(h, k, p, d);
    let seeded = n - b * b >= IK_CALIBRATED_DOUBT * IK_CALIBRATED_DOUBT * scale;
    ik_calibrated_doubtful::<M>(n, b * b, scale, slack, seeded)
}

/// For a calibrated nominal table (`slack` its slack): whether the real arm
/// may have roots of the equation `a_c cos t + a_s sin t = b` (`n = a_c^2 +
/// a_s^2`, `b2 = b^2`; `scale` the square of the size its terms are made of,
/// as `|h|^2 |p|^2` of SP4) that the nominal solve gives no starting point
/// for (`seeded`: it gave the equation's roots, or their pair reflected into
/// range, and the caller takes them as starting points), so that its
/// solution set is in doubt and the general solver runs on the real table
/// too (`calibrated::ik_calibrated`):
/// - its left side nearly independent of `t` (an axis alignment, as the
///   wrist's sin q5 = 0), where the nominal's solutions are a continuum:
///   `n` within `IK_CALIBRATED_DOUBT^2` of `scale`;
/// - not seeded, but the range `sqrt(n)` missed by less than
///   `IK_CALIBRATED_REACH` slacks of `sqrt(scale)`: the calibration's error
///   of `b` is a fraction of the terms' size, not of the range, which a short
///   lever makes far smaller.
///
/// Near a fold with its roots given (two roots nearly one, the stretched
/// elbow) the real arm has there the two roots the polish starts from, or
/// none, and a branch the polish loses (no convergence, or two merged)
/// brings in the general solver all the same; but the roots' error is large
/// there, and the equations solved after this one inherit it: the UR
/// shoulder counts its roots as seeded and carries the error into its wrist
/// and elbow tests, SP4 (`ik_sp4_doubtful`) does not count them.
#[inline(always)]
pub fn ik_calibrated_doubtful<M: Math>(
    n: f64,
    b2: f64,
    scale: f64,
    slack: f64,
    seeded: bool,
) -> bool {
    if n < IK_CALIBRATED_DOUBT * IK_CALIBRATED_DOUBT * scale {
        return true;
    }
    if seeded {
        return false;
    }
    // No root: within reach of the real arm while |b| < sqrt(n) +
    // IK_CALIBRATED_REACH slack sqrt(scale).
    let reach = M::sqrt(n) + IK_CALIBRATED_REACH * slack * M::sqrt(scale);
    b2 < reach * reach
}

/// SP3: every `t` with `|rot(k, t) p1 - p2| = d` (`slack` as for SP4). It
/// is SP4 with `h = p2`:
/// `p2 . rot(k, t) p1 = (|p1|^2 + |p2|^2 - d^2) / 2`.
#[inline(always)]
pub fn ik_sp3<M: Math>(k: IkV3, p1: IkV3, p2: IkV3, d: f64, slack: f64) -> IkRoots<IkTrig> {
    ik_sp4::<M>(p2, k, p1, ik_sp3_rhs(p1, p2, d), slack)
}

/// SP3's right side as SP4's.
#[inline(always)]
fn ik_sp3_rhs(p1: IkV3, p2: IkV3, d: f64) -> f64 {
    0.5 * (ik_dot(p1, p1) + ik_dot(p2, p2) - d * d)
}

/// `ik_sp4`, noting in `notes` where the equation is near a singular
/// configuration: of a calibrated arm's nominal table (`IkNotes::doubt`, see
/// `ik_sp4_doubtful`; never with `slack` 0), or of an exact table within
/// `IK_ROUGH` of one (`IkNotes::rough`).
#[inline(always)]
pub fn ik_sp4_noted<M: Math>(
    h: IkV3,
    k: IkV3,
    p: IkV3,
    d: f64,
    slack: f64,
    notes: &mut IkNotes,
) -> IkRoots<IkTrig> {
    notes.sp4::<M>(h, k, p, d, slack);
    ik_sp4::<M>(h, k, p, d, slack)
}

/// `ik_sp3`, noting as `ik_sp4_noted`.
#[inline(always)]
pub fn ik_sp3_noted<M: Math>(
    k: IkV3,
    p1: IkV3,
    p2: IkV3,
    d: f64,
    slack: f64,
    notes: &mut IkNotes,
) -> IkRoots<IkTrig> {
    ik_sp4_noted::<M>(p2, k, p1, ik_sp3_rhs(p1, p2, d), slack, notes)
}

/// `ik_sp2`, noting as `ik_sp4_noted` (either of its two SP4).
#[inline(always)]
pub fn ik_sp2_noted<M: Math>(
    k1: IkV3,
    p1: IkV3,
    k2: IkV3,
    p2: IkV3,
    slack: f64,
    notes: &mut IkNotes,
) -> IkRoots<(IkTrig, IkTrig)> {
    notes.sp4::<M>(k2, k1, p1, ik_dot(k2, p2), slack);
    notes.sp4::<M>(k1, k2, p2, ik_dot(k1, p1), slack);
    ik_sp2::<M>(k1, p1, k2, p2, slack)
}

/// `ik_ellipses`, and `IkNotes::doubt` set for a calibrated arm's nominal
/// table (`slack > 0`) whose quartic has fewer than four real roots: the
/// quartic does not say how near its missing ones are, so a real arm may
/// have them.
#[inline(always)]
pub fn ik_ellipses_noted<M: Math>(
    m1: [[f64; 2]; 2],
    o1: [f64; 2],
    m3: [[f64; 2]; 2],
    o3: [f64; 2],
    slack: f64,
    notes: &mut IkNotes,
) -> ([(IkTrig, IkTrig); IK_MAX_ROOTS + 1], usize) {
    let (pairs, n) = ik_ellipses::<M>(m1, o1, m3, o3);
    notes.doubt |= slack > 0.0 && n < 4;
    (pairs, n)
}

/// SP2: every `(t1, t2)` with `rot(k1, t1) p1 = rot(k2, t2) p2` (`|p1| = |p2|`
/// up to rounding). Both sides lie on the two circles' intersection
/// `x = a k1 + b k2 +- g (k1 x k2)`: `t1` solves `k2 . rot(k1, t1) p1 = k2 . p2`
/// and `t2` solves `k1 . rot(k2, t2) p2 = k1 . p1` (SP4 each). The first root
/// of SP4 `h . rot(k, t) p = d` puts `rot(k, t) p` on the `+(k x h)` side
/// (its component there is `+sqrt(n - b^2)`), so `t1`'s first root (side
/// `+(k1 x k2)`) pairs with `t2`'s second (side `-(k2 x k1)`), and the other
/// way round. With `p1` on `k1` (or `p2` on `k2`) that angle is held at 0.
/// `slack` as for SP4.
#[inline(always)]
pub fn ik_sp2<M: Math>(
    k1: IkV3,
    p1: IkV3,
    k2: IkV3,
    p2: IkV3,
    slack: f64,
) -> IkRoots<(IkTrig, IkTrig)> {
    let (t1, n1) = ik_sp4::<M>(k2, k1, p1, ik_dot(k2, p2), slack);
    let (t2, n2) = ik_sp4::<M>(k1, k2, p2, ik_dot(k1, p1), slack);
    let mut out = [((1.0, 0.0), (1.0, 0.0)); 2];
    // A tangency may be seen on one side only (rounding): it pairs with both.
    let n = if n1 == 0 || n2 == 0 { 0 } else { n1.max(n2) };
    for i in 0..n {
        out[i] = (t1[i.min(n1 - 1)], t2[if n2 == 2 { 1 - i } else { 0 }]);
    }
    (out, n)
}

/// Every `(t1, t3)` with `o1 + M1 (cos t1, sin t1) = o3 + M3 (cos t3, sin t3)`
/// (2x2 matrices, row-major), `M3` invertible: `z = M3^-1 (o1 - o3 + M1 (c1,
/// s1))` must be a unit vector, `(cos t3, sin t3)`; with `t = tan(t1 / 2)`,
/// `(|z|^2 - 1)(1 + t^2)^2` is a quartic in `t`. `t1 = pi` (t infinite) is a
/// root when the quartic's leading coefficient vanishes. Up to 4 pairs (5
/// slots: a root at infinity may come on top of a degenerate quartic's).
#[inline(always)]
pub fn ik_ellipses<M: Math>(
    m1: [[f64; 2]; 2],
    o1: [f64; 2],
    m3: [[f64; 2]; 2],
    o3: [f64; 2],
) -> ([(IkTrig, IkTrig); IK_MAX_ROOTS + 1], usize) {
    let mut out = [((1.0, 0.0), (1.0, 0.0)); IK_MAX_ROOTS + 1];
    let det3 = m3[0][0] * m3[1][1] - m3[0][1] * m3[1][0];
    let inv3 = [
        [m3[1][1] / det3, -m3[0][1] / det3],
        [-m3[1][0] / det3, m3[0][0] / det3],
    ];
    let mul = |m: &[[f64; 2]; 2], v: [f64; 2]| {
        [
            m[0][0] * v[0] + m[0][1] * v[1],
            m[1][0] * v[0] + m[1][1] * v[1],
        ]
    };
    // z(c, s) = a + B (c, s); |z|^2 - 1 = al + be c + ga s + de c^2 + ep c s + ze s^2.
    let a = mul(&inv3, [o1[0] - o3[0], o1[1] - o3[1]]);
    let bc = mul(&inv3, [m1[0][0], m1[1][0]]);
    let bs = mul(&inv3, [m1[0][1], m1[1][1]]);
    let dot2 = |x: [f64; 2], y: [f64; 2]| x[0] * y[0] + x[1] * y[1];
    let (al, be, ga) = (dot2(a, a) - 1.0, 2.0 * dot2(a, bc), 2.0 * dot2(a, bs));
    let (de, ep, ze) = (dot2(bc, bc), 2.0 * dot2(bc, bs), dot2(bs, bs));
    // Times (1 + t^2)^2, with c = (1 - t^2)/(1 + t^2), s = 2t/(1 + t^2).
    let poly = [
        al + be + de,
        2.0 * (ga + ep),
        2.0 * (al - de) + 4.0 * ze,
        2.0 * (ga - ep),
        al - be + de,
    ];
    let (ts, nt) = ik_real_roots_quartic::<M>(&poly);
    let mut t1s = [(1.0, 0.0); IK_MAX_ROOTS + 1];
    let mut n1 = 0;
    for &t in &ts[..nt] {
        let d = 1.0 / (1.0 + t * t);
        t1s[n1] = ((1.0 - t * t) * d, 2.0 * t * d);
        n1 += 1;
    }
    let size = poly.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if poly[4].abs() <= 1e-10 * size {
        t1s[n1] = (-1.0, 0.0);
        n1 += 1;
    }
    let mut n = 0;
    for &t1 in &t1s[..n1] {
        // (c3, s3) = a + B (c1, s1), a unit vector up to rounding.
        let z = [
            a[0] + bc[0] * t1.0 + bs[0] * t1.1,
            a[1] + bc[1] * t1.0 + bs[1] * t1.1,
        ];
        let nz = M::sqrt(z[0] * z[0] + z[1] * z[1]);
        if nz.is_nan() || nz <= 0.0 {
            continue;
        }
        out[n] = (t1, (z[0] / nz, z[1] / nz));
        n += 1;
    }
    (out, n)
}
