//! Newton refinement of closed-form solutions on the exact arm. A
//! calibrated arm's table lies near a solvable structure but not on it: the
//! closed form of the nearest structure gives every branch to about the size
//! of the calibration offsets, and Newton's method on the real forward
//! kinematics (with its geometric Jacobian) takes each branch to the exact
//! solution. A branch that does not converge is dropped, never returned.
//! The general six-joint solver (`raghavan_roth`) ends the same way.

use super::dense::ik_lu;
use super::solutions::{IkSolutionSet, ik_wrap};

/// Newton iterations per branch at most.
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

/// Every solution in `nominal` (a closed form of the nearest solvable
/// structure) refined by Newton's method on the arm's forward kinematics
/// (`fk`) and its geometric Jacobian (`fk_jacobian` gives both at one
/// configuration) until its pose is within `IK_POLISH_TOLERANCE` of
/// `target`; the others are dropped, and those that converge to one already
/// found (the output holds `MO`: the general solver's candidates are more
/// than its solutions). Branch flags are kept; angles are wrapped into the
/// limits.
///
/// Every step uses the Jacobian at the current configuration, so the error
/// squares from one step to the next: a branch that starts within
/// calibration distance (1e-4) converges in two steps. Once the error is
/// below 1e-7 the next one is predicted below the tolerance, and that pose
/// is evaluated without the Jacobian (which is computed only if it is still
/// needed).
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
pub fn ik_polish_to<const MI: usize, const MO: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: &IkSolutionSet<6, MI>,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, MO> {
    let mut out = IkSolutionSet::empty();
    for k in 0..nominal.len() {
        let mut q = nominal.as_slice()[k];
        let mut converged = false;
        let mut last = f64::INFINITY;
        for _ in 0..IK_POLISH_ITERATIONS {
            let (pose, jacobian) = if last < 1e-7 {
                (fk(&q), None)
            } else {
                let (pose, jacobian) = fk_jacobian(&q);
                (pose, Some(jacobian))
            };
            let (e, worst) = ik_error(&pose, target);
            if worst < IK_POLISH_TOLERANCE {
                converged = true;
                break;
            }
            let jacobian = jacobian.unwrap_or_else(|| fk_jacobian(&q).1);
            let Some(f) = ik_lu(jacobian) else { break };
            let dq = f.solve(&e);
            for j in 0..6 {
                q[j] += dq[j];
            }
            last = worst;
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

/// `ik_polish_to` into a set of the nominal one's capacity.
#[inline(always)]
pub fn ik_polish<const M: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: &IkSolutionSet<6, M>,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, M> {
    ik_polish_to(fk, fk_jacobian, limits, prismatic, nominal, target)
}
