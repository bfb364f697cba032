//! Newton refinement of closed-form solutions on the exact arm. A
//! calibrated arm's table lies near a solvable structure but not on it: the
//! closed form of the nearest structure gives every branch to about the size
//! of the calibration offsets, and Newton's method on the real forward
//! kinematics (with its geometric Jacobian) takes each branch to the exact
//! solution. A branch that does not converge is dropped, never returned.

use super::solutions::{IkSolutionSet, ik_wrap};

/// Newton iterations per branch at most. The Jacobian and its factorisation
/// are kept from one iteration to the next while the error falls at least a
/// hundredfold per step (the chord method), and refreshed otherwise.
pub const IK_POLISH_ITERATIONS: usize = 24;

/// The pose error below which a branch has converged: the largest entry of
/// the difference of the two poses' top three rows (m for the position,
/// dimensionless for the rotation).
pub const IK_POLISH_TOLERANCE: f64 = 1e-12;

/// The error of pose `c` from target `t`: the position difference and half
/// the skew part of `R_t R_c^T` (the rotation vector to first order; the
/// iteration's fixed point is exact all the same), and the largest entry of
/// `t - c`.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
fn ik_error(c: &[[f64; 4]; 4], t: &[[f64; 4]; 4]) -> ([f64; 6], f64) {
    let mut e = [0.0; 6];
    let mut worst = 0.0f64;
    for i in 0..3 {
        e[i] = t[i][3] - c[i][3];
        for j in 0..4 {
            worst = worst.max((t[i][j] - c[i][j]).abs());
        }
    }
    let r = |i: usize, j: usize| t[i][0] * c[j][0] + t[i][1] * c[j][1] + t[i][2] * c[j][2];
    e[3] = 0.5 * (r(2, 1) - r(1, 2));
    e[4] = 0.5 * (r(0, 2) - r(2, 0));
    e[5] = 0.5 * (r(1, 0) - r(0, 1));
    // NaN never compares below the tolerance.
    if !worst.is_finite() {
        worst = f64::INFINITY;
    }
    (e, worst)
}

/// The LU factorisation (partial pivoting) of a 6x6 matrix, or `None` when
/// it is singular to working precision.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
fn ik_lu(mut a: [[f64; 6]; 6]) -> Option<([[f64; 6]; 6], [usize; 6])> {
    let mut perm = [0, 1, 2, 3, 4, 5];
    let scale = a.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    for k in 0..6 {
        let mut p = k;
        for i in k + 1..6 {
            if a[i][k].abs() > a[p][k].abs() {
                p = i;
            }
        }
        if a[p][k].abs() <= 1e-14 * scale {
            return None;
        }
        a.swap(k, p);
        perm.swap(k, p);
        let inv = 1.0 / a[k][k];
        for i in k + 1..6 {
            let f = a[i][k] * inv;
            a[i][k] = f;
            for j in k + 1..6 {
                a[i][j] -= f * a[k][j];
            }
        }
    }
    Some((a, perm))
}

/// Solves `A x = b` from `ik_lu`'s factors.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
fn ik_lu_solve(lu: &([[f64; 6]; 6], [usize; 6]), b: &[f64; 6]) -> [f64; 6] {
    let (a, perm) = lu;
    let mut x = [0.0; 6];
    for i in 0..6 {
        let mut s = b[perm[i]];
        for j in 0..i {
            s -= a[i][j] * x[j];
        }
        x[i] = s;
    }
    for i in (0..6).rev() {
        let mut s = x[i];
        for j in i + 1..6 {
            s -= a[i][j] * x[j];
        }
        x[i] = s / a[i][i];
    }
    x
}

/// Every solution in `nominal` (a closed form of the nearest solvable
/// structure) refined by Newton's method on the arm's `fk` and `jacobian`
/// until its pose is within `IK_POLISH_TOLERANCE` of `target`; the others
/// are dropped. Branch flags are kept; angles are wrapped into the limits.
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
pub fn ik_polish(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    jacobian: impl Fn(&[f64; 6]) -> [[f64; 6]; 6],
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: &IkSolutionSet<6>,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6> {
    let mut out = IkSolutionSet::empty();
    for k in 0..nominal.len() {
        let mut q = nominal.as_slice()[k];
        let mut lu = None;
        let mut converged = false;
        let mut last = f64::INFINITY;
        for _ in 0..IK_POLISH_ITERATIONS {
            let (e, worst) = ik_error(&fk(&q), target);
            if worst < IK_POLISH_TOLERANCE {
                converged = true;
                break;
            }
            if lu.is_none() || worst > 1e-2 * last {
                lu = ik_lu(jacobian(&q));
            }
            last = worst;
            let Some(f) = &lu else { break };
            let dq = ik_lu_solve(f, &e);
            for j in 0..6 {
                q[j] += dq[j];
            }
        }
        if !converged {
            continue;
        }
        let mut within = true;
        for j in 0..6 {
            let [lo, hi] = limits[j];
            if !prismatic[j] {
                q[j] = ik_wrap(q[j], lo, hi);
            }
            within &= q[j] >= lo && q[j] <= hi;
        }
        out.push(q, nominal.branch(k).unwrap_or_default(), 0.0, within);
    }
    out
}
