//! Newton refinement of closed-form solutions on the exact arm. A
//! calibrated arm's table lies near a solvable structure but not on it: the
//! closed form of the nearest structure gives every branch to about the size
//! of the calibration offsets, and Newton's method on the real forward
//! kinematics (with its geometric Jacobian) takes each branch to the exact
//! solution. A branch that does not converge is dropped, never returned.
//! The general six-joint solver (`raghavan_roth`) ends the same way, and the
//! five-joint solver where the closed form of its padded chain is inexact.

use super::dense::{IkLu, ik_lu, ik_qr};
use super::math::Math;
use super::rotations::IkM3;
use super::solutions::{IkSolutionSet, ik_wrap};
use super::subproblems::{IkV3, ik_axpy, ik_cross, ik_rot, ik_sub};
use super::tables::IkChain;

/// Newton iterations per branch at most.
pub const IK_POLISH_ITERATIONS: usize = 24;

/// The largest joint step of one Newton iteration (rad, or m): near a
/// singular configuration the full step overshoots into another basin.
pub const IK_POLISH_STEP: f64 = 0.5;

/// The pose error below which a branch has converged: the largest entry of
/// `ik_error`'s vector (m for the position, rad for the rotation).
pub const IK_POLISH_TOLERANCE: f64 = 1e-12;

/// The error of pose `c` from target `t`: the position difference and half
/// the skew part of `R_t R_c^T` (the rotation vector to first order; the
/// iteration's fixed point is exact all the same), and its largest entry
/// (infinite for a non-finite pose, which makes the vector NaN or
/// infinite). The skew part vanishes at a half turn as well as at the
/// target: an error below `IK_POLISH_TOLERANCE` counts only where the trace
/// of `R_t R_c^T` also says the rotations agree (it is 3 there, -1 at a
/// half turn).
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
pub(crate) fn ik_error(c: &[[f64; 4]; 4], t: &[[f64; 4]; 4]) -> ([f64; 6], f64) {
    let mut e = [0.0; 6];
    for i in 0..3 {
        e[i] = t[i][3] - c[i][3];
    }
    let r = |i: usize, j: usize| t[i][0] * c[j][0] + t[i][1] * c[j][1] + t[i][2] * c[j][2];
    e[3] = 0.5 * (r(2, 1) - r(1, 2));
    e[4] = 0.5 * (r(0, 2) - r(2, 0));
    e[5] = 0.5 * (r(1, 0) - r(0, 1));
    // A comparison per entry (`f64::max` spends several on NaN), and the
    // sum for NaN or an infinity anywhere.
    let mut worst = 0.0f64;
    for x in e {
        let a = x.abs();
        worst = if a > worst { a } else { worst };
    }
    if !e.iter().sum::<f64>().is_finite() {
        worst = f64::INFINITY;
    }
    if worst < IK_POLISH_TOLERANCE && r(0, 0) + r(1, 1) + r(2, 2) < 1.0 {
        worst = f64::INFINITY;
    }
    (e, worst)
}

/// The pose error below which `ik_newton` keeps the Jacobian it has (the
/// chord method): calibration-sized (the nominal branches start at about
/// 1e-4), where the Jacobian moves by about the error between iterates.
pub const IK_CHORD_ERROR: f64 = 1e-3;

/// The least contraction of the error by a step on a kept Jacobian: a
/// smaller one (near a singular configuration, where the Jacobian turns
/// fast) has the Jacobian computed afresh.
pub const IK_CHORD_RATE: f64 = 1e-2;

/// Newton's method from `q` until the pose is within `IK_POLISH_TOLERANCE`
/// of `target` (`None` if it is not after `IK_POLISH_ITERATIONS` steps or
/// the Jacobian is singular).
///
/// The first step uses the Jacobian at `q`; while the error stays below
/// `IK_CHORD_ERROR` the steps after it keep that Jacobian and its
/// factorisation (the chord method, Ortega & Rheinboldt 1970, sec. 7.1),
/// and only the pose is evaluated. From a branch within calibration distance
/// `d` (1e-4) of the solution the first step leaves an error of order
/// `d^2`, and each kept-Jacobian step multiplies it by about `d`; once the
/// last chord step's contraction times the error is far below the
/// tolerance, the step is taken without evaluating the pose it leads to: one Jacobian, one
/// factorisation and two more poses, where full Newton needs two of each
/// and a pose. A step that contracts the error by less than
/// `IK_CHORD_RATE` has the Jacobian refreshed.
///
/// With solutions in `away`, the steps are those of Newton's method on the
/// error deflated by them, `f(q) / prod_k |q - a_k|` (Brown & Gearhart 1971;
/// Allgower & Georg 1990, sec. 11.5): the plain step `dq` divided by
/// `1 + sum_k u_k . dq`, `u_k = (q - a_k) / |q - a_k|^2` (angles wrapped),
/// which repels the iteration from the roots already found and leaves the
/// others' quadratic convergence intact. Every step is held to
/// `IK_POLISH_STEP` in each joint.
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
fn ik_newton(
    fk: &impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: &impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    prismatic: &[bool; 6],
    mut q: [f64; 6],
    target: &[[f64; 4]; 4],
    away: &[[f64; 6]],
) -> Option<[f64; 6]> {
    let mut last = f64::INFINITY;
    // The factorised Jacobian of an earlier iterate.
    let mut lu: Option<IkLu<6>> = None;
    // The step that led here kept its Jacobian (a chord step).
    let mut chord_before = false;
    for _ in 0..IK_POLISH_ITERATIONS {
        let chord = lu.is_some() && last < IK_CHORD_ERROR;
        let (pose, jacobian) = if chord {
            (fk(&q), None)
        } else {
            let (pose, jacobian) = fk_jacobian(&q);
            (pose, Some(jacobian))
        };
        let (e, worst) = ik_error(&pose, target);
        if worst < IK_POLISH_TOLERANCE {
            return Some(q);
        }
        // The contraction of the last step, where it and this one are chord
        // steps on the same Jacobian. A Newton step's contraction (the first
        // step, quadratic) says nothing of the chord steps after it: near a
        // singular configuration a Newton step from 4e-5 left 6e-10 and the
        // chord step after it 1e-9.
        let mut rate = f64::INFINITY;
        let mut chord_step = false;
        let factor = match (jacobian, lu) {
            (Some(j), _) => lu.insert(ik_lu(j)?),
            // The last step contracted the error as it should.
            (None, Some(kept)) if worst <= IK_CHORD_RATE * last => {
                if chord_before {
                    rate = worst / last;
                }
                chord_step = true;
                lu.insert(kept)
            }
            _ => lu.insert(ik_lu(fk_jacobian(&q).1)?),
        };
        let mut dq = factor.solve(&e);
        let mut scale = 1.0;
        if !away.is_empty() {
            let mut along = 0.0;
            for a in away {
                let mut d = [0.0; 6];
                for j in 0..6 {
                    d[j] = if prismatic[j] {
                        q[j] - a[j]
                    } else {
                        ik_wrap(q[j] - a[j], f64::NEG_INFINITY, f64::INFINITY)
                    };
                }
                let dd: f64 = d.iter().map(|x| x * x).sum();
                if dd > 0.0 {
                    along += (0..6).map(|j| d[j] * dq[j]).sum::<f64>() / dd;
                }
            }
            scale = 1.0 / (1.0 + along);
        }
        let big = dq.iter().fold(0.0f64, |m, x| m.max((x * scale).abs()));
        if big > IK_POLISH_STEP {
            scale *= IK_POLISH_STEP / big;
        }
        if scale != 1.0 {
            dq.iter_mut().for_each(|x| *x *= scale);
        }
        for j in 0..6 {
            q[j] += dq[j];
        }
        // A step on a kept Jacobian multiplies the error by about the last
        // one's contraction (linear convergence, the rate about the
        // distance from the Jacobian's point, and within a factor of 3
        // from one step to the next on the calibrated arms): predicted ten
        // times below the tolerance, the pose need not be evaluated to know
        // it.
        if scale == 1.0 && rate * worst < 1e-1 * IK_POLISH_TOLERANCE {
            return Some(q);
        }
        last = worst;
        chord_before = chord_step && scale == 1.0;
    }
    None
}

/// Every solution in `nominal` (a closed form of the nearest solvable
/// structure) refined by Newton's method on the arm's forward kinematics
/// (`fk`) and its geometric Jacobian (`fk_jacobian` gives both at one
/// configuration) until its pose is within `IK_POLISH_TOLERANCE` of
/// `target` (`ik_newton`); the others are dropped, and those that converge
/// to one already found (the output holds `MO`: the general solver's
/// candidates are more than its solutions). Branch flags are kept; angles
/// are wrapped into the limits.
#[inline(always)]
pub fn ik_polish_to<const MI: usize, const MO: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: &IkSolutionSet<6, MI>,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, MO> {
    ik_polish_deflating(fk, fk_jacobian, limits, prismatic, nominal, target, false)
}

/// `ik_polish_to`; with `deflate`, a branch whose iteration stalls or
/// reaches a solution already found is started again with its steps
/// deflated by the solutions found so far (`ik_newton`). Near a singular
/// configuration of the nominal arm two of its branches lie close together,
/// and on the real arm both may run to the same root; the deflated restart
/// finds the other.
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
pub(crate) fn ik_polish_deflating<const MI: usize, const MO: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: &IkSolutionSet<6, MI>,
    target: &[[f64; 4]; 4],
    deflate: bool,
) -> IkSolutionSet<6, MO> {
    let mut out = IkSolutionSet::empty();
    let wrapped = |mut q: [f64; 6]| {
        let mut within = true;
        for j in 0..6 {
            let [lo, hi] = limits[j];
            if !prismatic[j] {
                q[j] = ik_wrap(q[j], lo, hi);
            }
            within &= q[j] >= lo && q[j] <= hi;
        }
        (q, within)
    };
    for k in 0..nominal.len() {
        let start = nominal.as_slice()[k];
        let mut found = ik_newton(&fk, &fk_jacobian, prismatic, start, target, &[]).map(wrapped);
        let lost = found.is_none_or(|(q, _)| out.contains(&q));
        if deflate && lost && !out.is_empty() {
            found = ik_newton(&fk, &fk_jacobian, prismatic, start, target, out.as_slice())
                .map(wrapped)
                .or(found);
        }
        if let Some((q, within)) = found {
            out.push(q, nominal.branch(k), 0.0, within);
        }
    }
    out
}

/// `ik_polish_to` into a set of the nominal one's capacity, for a
/// calibrated arm: a branch lost near a singular configuration of the
/// nominal arm (its iteration stalls or joins another branch's root) is
/// started again, deflated by the roots found (`ik_newton`).
#[inline(always)]
pub fn ik_polish<const M: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: &IkSolutionSet<6, M>,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, M> {
    ik_polish_deflating(fk, fk_jacobian, limits, prismatic, nominal, target, true)
}

/// The pose of a chain in product-of-exponentials form (`tables::IkChain`,
/// read forwards) at `q`, as `R_06` and the tool position `p_0T`, with its
/// geometric Jacobian (rows: velocity of the tool point, then angular
/// velocity; joint `j`'s column 0 where `j >= n`). `p_0T = p_01 + R_1 p_12 +
/// R_1 R_2 p_23 + ... + R_06 p_6T`, a prismatic joint adding `q_i h_i`
/// after the rotations before it.
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
pub(crate) fn ik_chain_pose<M: Math>(
    c: &IkChain,
    prismatic: &[bool; 6],
    q: &[f64; 6],
) -> (IkM3, IkV3, [[f64; 6]; 6]) {
    // R as its three columns (the images of the unit vectors).
    let mut cols = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let apply = |cols: &[IkV3; 3], v: IkV3| -> IkV3 {
        core::array::from_fn(|i| cols[0][i] * v[0] + cols[1][i] * v[1] + cols[2][i] * v[2])
    };
    let mut p = c.p[0];
    let mut axes = [[0.0; 3]; 6];
    let mut points = [[0.0; 3]; 6];
    for i in 0..6 {
        let axis = apply(&cols, c.h[i]);
        axes[i] = axis;
        points[i] = p;
        if prismatic[i] {
            p = ik_axpy(p, q[i], axis);
        } else {
            let t = M::sin_cos(q[i]);
            let t = (t.1, t.0);
            // R R_i: every column rotated about R h_i.
            cols = core::array::from_fn(|j| ik_rot(axis, t, cols[j]));
        }
        p = ik_axpy(p, 1.0, apply(&cols, c.p[i + 1]));
    }
    let mut jacobian = [[0.0; 6]; 6];
    for i in 0..6 {
        let (v, w) = if prismatic[i] {
            (axes[i], [0.0; 3])
        } else {
            (ik_cross(axes[i], ik_sub(p, points[i])), axes[i])
        };
        for r in 0..3 {
            jacobian[r][i] = v[r];
            jacobian[r + 3][i] = w[r];
        }
    }
    let r = core::array::from_fn(|i| [cols[0][i], cols[1][i], cols[2][i]]);
    (r, p, jacobian)
}

/// A solution of the first `N` joints of a chain whose last `6 - N` are
/// virtual (held at 0), refined by Gauss-Newton steps (least squares by QR
/// on the `6 x N` Jacobian) until its pose `(R_06, p_0T)` is within
/// `IK_POLISH_TOLERANCE` of `(r06, p)`; `None` when it does not converge
/// (the arm cannot reach the target exactly near `q`). The padded solvers
/// (`pieper::ik_pieper_five`, `pieper::ik_pieper_position_roll`) use it
/// where the six-joint closed form meets the virtual joints' 0 only to
/// rounding: near a double root of its position split its joints are
/// accurate to `sqrt(eps)`, while the arm's own Jacobian is well
/// conditioned.
#[inline(never)]
pub(crate) fn ik_polish_padded<M: Math, const N: usize>(
    c: &IkChain,
    prismatic: &[bool; 6],
    mut q: [f64; 6],
    r06: &IkM3,
    p: IkV3,
) -> Option<[f64; 6]> {
    q[N..].fill(0.0);
    let (q, worst) = ik_gauss_newton::<M, N>(c, prismatic, q, r06, p, 0.0);
    (worst < IK_POLISH_TOLERANCE).then_some(q)
}

/// The damping of `ik_refine`'s steps, relative to the Jacobian's largest
/// column: directions the Jacobian scales by less than this are left alone.
pub const IK_REFINE_DAMPING: f64 = 1e-8;

/// A closed-form solution of a six-joint chain computed near a singular
/// configuration of its structure (`subproblems::IK_ROUGH`: a root accurate
/// to worse than 1e-11), refined by damped Gauss-Newton steps (Levenberg
/// 1944: least squares on `[J; lambda I]`, `lambda` = `IK_REFINE_DAMPING`
/// of the largest column) until its pose is within `IK_POLISH_TOLERANCE` of
/// `(r06, p)`. The damping keeps the steps finite where the Jacobian is
/// singular, in whose null directions the pose does not move to first
/// order. The best configuration met is returned: never a worse one than
/// `q`.
#[inline(never)]
pub(crate) fn ik_refine<M: Math>(
    c: &IkChain,
    prismatic: &[bool; 6],
    q: [f64; 6],
    r06: &IkM3,
    p: IkV3,
) -> [f64; 6] {
    ik_gauss_newton::<M, 6>(c, prismatic, q, r06, p, IK_REFINE_DAMPING).0
}

/// Gauss-Newton on the first `N` joints of a chain (the others as given)
/// towards the pose `(r06, p)`, each step the least-squares solution of
/// `[J; lambda I] dq = [e; 0]` (`lambda` = `damping` times the Jacobian's
/// largest column norm), until the pose is within `IK_POLISH_TOLERANCE` or
/// after `IK_POLISH_ITERATIONS` steps: the best configuration met and its
/// error (the largest entry of the poses' difference).
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
fn ik_gauss_newton<M: Math, const N: usize>(
    c: &IkChain,
    prismatic: &[bool; 6],
    mut q: [f64; 6],
    r06: &IkM3,
    p: IkV3,
    damping: f64,
) -> ([f64; 6], f64) {
    let mut target = [[0.0, 0.0, 0.0, 1.0]; 4];
    for i in 0..3 {
        target[i] = [r06[i][0], r06[i][1], r06[i][2], p[i]];
    }
    let mut best = (q, f64::INFINITY);
    for _ in 0..IK_POLISH_ITERATIONS {
        let (r, pos, jacobian) = ik_chain_pose::<M>(c, prismatic, &q);
        let mut pose = [[0.0, 0.0, 0.0, 1.0]; 4];
        for i in 0..3 {
            pose[i] = [r[i][0], r[i][1], r[i][2], pos[i]];
        }
        let (e, worst) = ik_error(&pose, &target);
        if worst < best.1 {
            best = (q, worst);
        }
        if worst < IK_POLISH_TOLERANCE {
            break;
        }
        // [J; lambda I] (12 x N): the lower rows are zero without damping.
        let mut a = [[0.0; N]; 12];
        let mut big = 0.0f64;
        for j in 0..N {
            let mut norm2 = 0.0;
            for i in 0..6 {
                a[i][j] = jacobian[i][j];
                norm2 += jacobian[i][j] * jacobian[i][j];
            }
            big = big.max(norm2);
        }
        let lambda = damping * M::sqrt(big);
        for j in 0..N {
            a[6 + j][j] = lambda;
        }
        let mut x = [0.0; 12];
        x[..6].copy_from_slice(&e);
        let qr = ik_qr::<M, 12, N>(a);
        qr.apply_t(&mut x);
        let Some(dq) = qr.solve_upper(&core::array::from_fn(|j| x[j])) else {
            break;
        };
        for j in 0..N {
            q[j] += dq[j];
        }
    }
    best
}
