//! Numeric inverse kinematics: damped least squares with Levenberg-Marquardt
//! damping on a robot's forward kinematics and geometric Jacobian, joint limits
//! enforced by clamping after every step. Every generated module's
//! `ik_numeric` runs it on the module's `fk` and `jacobian`; the runtime runs
//! it on any `Robot`.

use super::math::Math;
use super::rng::SplitMix64;

/// Why numeric inverse kinematics failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IkError {
    /// The target is not a finite rigid transform (rotation orthonormal to 1e-6,
    /// determinant +1, last row `0 0 0 1`).
    InvalidTarget,
    /// The seed is not finite.
    InvalidSeed,
    /// The iteration stalled with this pose error left (m and rad together):
    /// the target is out of reach, or a local minimum holds the solver.
    Unreachable {
        /// The remaining error.
        residual: f64,
    },
    /// `IK_MAX_ITERATIONS` iterations were not enough.
    IterationLimit {
        /// The remaining error.
        residual: f64,
    },
    /// The damped normal equations could not be solved (non-finite Jacobian).
    Singular,
}

/// Levenberg-Marquardt iterations of one window of an attempt of
/// [`ik_solve`]: an attempt goes on for another window (up to
/// `IK_MAX_WINDOWS`) only if its error fell tenfold during the last one,
/// so a slow but steady convergence (near a singularity) finishes while a
/// stuck attempt gives way to a restart early.
pub const IK_MAX_ITERATIONS: usize = 30;

/// Most windows of `IK_MAX_ITERATIONS` iterations one attempt may use.
pub const IK_MAX_WINDOWS: usize = 8;

/// Attempts after the first, each from a pseudo-random configuration within
/// the limits (a fixed sequence: results are deterministic), when an attempt
/// stalls in a local minimum or runs out of iterations.
pub const IK_RESTARTS: usize = 64;

/// Converged when the pose error (position in m, then rotation in rad, as one
/// 6-vector) has a norm below this.
pub const IK_TOLERANCE: f64 = 1e-10;

/// The largest translation (m, each coordinate) of an IK target. No arm the
/// description format admits reaches it (lengths and strokes are bounded by
/// 1e3 m, at most 12 joints), and below it no square or product the solvers
/// form overflows. Beyond it every solver returns no solution.
pub const IK_MAX_TRANSLATION: f64 = 1e6;

/// True for a finite rigid transform whose translation lies within
/// `IK_MAX_TRANSLATION`: the targets the IK solvers accept.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline]
pub fn ik_is_rigid(t: &[[f64; 4]; 4]) -> bool {
    if !t.iter().flatten().all(|x| x.is_finite()) {
        return false;
    }
    if !(0..3).all(|i| t[i][3].abs() <= IK_MAX_TRANSLATION) {
        return false;
    }
    if t[3] != [0.0, 0.0, 0.0, 1.0] {
        return false;
    }
    for i in 0..3 {
        for j in 0..3 {
            let dot = t[0][i] * t[0][j] + t[1][i] * t[1][j] + t[2][i] * t[2][j];
            let want = if i == j { 1.0 } else { 0.0 };
            if (dot - want).abs() > 1e-6 {
                return false;
            }
        }
    }
    let det = t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1])
        - t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0])
        + t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0]);
    (det - 1.0).abs() < 1e-6
}

/// The pose error of `current` from `target`: the position difference, then
/// the rotation vector of `R_target R_current^T` (its matrix logarithm), both
/// in the base frame: the quantity the geometric Jacobian maps joint rates to.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
pub fn ik_pose_error<M: Math>(current: &[[f64; 4]; 4], target: &[[f64; 4]; 4]) -> [f64; 6] {
    let mut e = [0.0; 6];
    for i in 0..3 {
        e[i] = target[i][3] - current[i][3];
    }
    // R = R_t R_c^T.
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = (0..3).map(|k| target[i][k] * current[j][k]).sum();
        }
    }
    let skew = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]];
    let cos = ((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0).clamp(-1.0, 1.0);
    let sin = M::sqrt(skew[0] * skew[0] + skew[1] * skew[1] + skew[2] * skew[2]) / 2.0;
    let angle = M::atan2(sin, cos);
    if sin > 1e-7 {
        for i in 0..3 {
            e[3 + i] = skew[i] * angle / (2.0 * sin);
        }
    } else if cos > 0.0 {
        // Small angle: log R = (R - R^T) / 2 to first order.
        for i in 0..3 {
            e[3 + i] = skew[i] / 2.0;
        }
    } else {
        // Near pi: the axis from the diagonal, its sign from the largest entry.
        let k = if r[0][0] >= r[1][1] && r[0][0] >= r[2][2] {
            0
        } else if r[1][1] >= r[2][2] {
            1
        } else {
            2
        };
        let mut axis = [0.0; 3];
        axis[k] = M::sqrt(((r[k][k] + 1.0) / 2.0).max(0.0));
        for i in 0..3 {
            if i != k {
                axis[i] = (r[k][i] + r[i][k]) / (4.0 * axis[k]);
            }
        }
        for i in 0..3 {
            e[3 + i] = axis[i] * angle;
        }
    }
    e
}

fn ik_norm<M: Math>(e: &[f64; 6]) -> f64 {
    M::sqrt(e.iter().map(|x| x * x).sum())
}

/// Solves `A x = b` for a symmetric positive definite `A` (Cholesky).
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
fn ik_cholesky_solve<M: Math, const N: usize>(
    mut a: [[f64; N]; N],
    mut b: [f64; N],
) -> Option<[f64; N]> {
    for j in 0..N {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let d = M::sqrt(d);
        a[j][j] = d;
        for i in j + 1..N {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s / d;
        }
    }
    for i in 0..N {
        for k in 0..i {
            b[i] -= a[i][k] * b[k];
        }
        b[i] /= a[i][i];
    }
    for i in (0..N).rev() {
        for k in i + 1..N {
            b[i] -= a[k][i] * b[k];
        }
        b[i] /= a[i][i];
    }
    b.iter().all(|x| x.is_finite()).then_some(b)
}

/// Levenberg-Marquardt from `seed` towards `target`, q kept within `limits`,
/// with up to `IK_RESTARTS` restarts (see there).
///
/// Each iteration solves `(J^T J + lambda diag(J^T J + 1e-9)) dq = J^T e`; a
/// step that lowers the error is taken and lambda shrinks threefold, one that
/// does not is refused and lambda grows fourfold. Converged below
/// `IK_TOLERANCE`; an attempt stalls when lambda passes 1e9. When every
/// attempt stalled the error is `Unreachable`, otherwise `IterationLimit`;
/// both carry the smallest error reached.
pub fn ik_solve<M: Math, const N: usize>(
    fk: impl Fn(&[f64; N]) -> [[f64; 4]; 4],
    jacobian: impl Fn(&[f64; N]) -> [[f64; N]; 6],
    limits: &[[f64; 2]; N],
    target: &[[f64; 4]; 4],
    seed: &[f64; N],
) -> Result<[f64; N], IkError> {
    if !ik_is_rigid(target) {
        return Err(IkError::InvalidTarget);
    }
    if !seed.iter().all(|x| x.is_finite()) {
        return Err(IkError::InvalidSeed);
    }
    let mut best = f64::INFINITY;
    let mut all_stalled = true;
    let mut rng = SplitMix64::new(0x9e37_79b9_7f4a_7c15);
    let mut start = *seed;
    for attempt in 0..=IK_RESTARTS {
        if attempt > 0 {
            start = rng.within(limits, 3.2);
        }
        match ik_attempt::<M, N>(&fk, &jacobian, limits, target, &start) {
            Ok(q) => return Ok(q),
            Err((IkError::Singular, _)) => return Err(IkError::Singular),
            Err((e, residual)) => {
                best = best.min(residual);
                all_stalled &= matches!(e, IkError::Unreachable { .. });
            }
        }
    }
    if all_stalled {
        Err(IkError::Unreachable { residual: best })
    } else {
        Err(IkError::IterationLimit { residual: best })
    }
}

/// One Levenberg-Marquardt attempt; on failure the error and the residual.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
fn ik_attempt<M: Math, const N: usize>(
    fk: &impl Fn(&[f64; N]) -> [[f64; 4]; 4],
    jacobian: &impl Fn(&[f64; N]) -> [[f64; N]; 6],
    limits: &[[f64; 2]; N],
    target: &[[f64; 4]; 4],
    seed: &[f64; N],
) -> Result<[f64; N], (IkError, f64)> {
    let clamp = |q: &mut [f64; N]| {
        for i in 0..N {
            q[i] = q[i].clamp(limits[i][0], limits[i][1]);
        }
    };
    let mut q = *seed;
    clamp(&mut q);
    let mut e = ik_pose_error::<M>(&fk(&q), target);
    let mut err = ik_norm::<M>(&e);
    let mut lambda = 1e-3;
    let mut checkpoint = err;
    for iteration in 0..IK_MAX_ITERATIONS * IK_MAX_WINDOWS {
        if err < IK_TOLERANCE {
            return Ok(q);
        }
        if iteration > 0 && iteration % IK_MAX_ITERATIONS == 0 {
            if err > 0.1 * checkpoint {
                break;
            }
            checkpoint = err;
        }
        let j = jacobian(&q);
        let mut a = [[0.0; N]; N];
        let mut g = [0.0; N];
        for r in 0..N {
            for c in 0..N {
                a[r][c] = (0..6).map(|k| j[k][r] * j[k][c]).sum();
            }
            g[r] = (0..6).map(|k| j[k][r] * e[k]).sum();
        }
        loop {
            let mut damped = a;
            for r in 0..N {
                damped[r][r] += lambda * (a[r][r] + 1e-9);
            }
            let Some(dq) = ik_cholesky_solve::<M, N>(damped, g) else {
                return Err((IkError::Singular, err));
            };
            let mut next = q;
            for i in 0..N {
                next[i] += dq[i];
            }
            clamp(&mut next);
            let e_next = ik_pose_error::<M>(&fk(&next), target);
            let err_next = ik_norm::<M>(&e_next);
            if err_next < err {
                q = next;
                e = e_next;
                err = err_next;
                lambda = (lambda / 3.0).max(1e-12);
                break;
            }
            lambda *= 4.0;
            if lambda > 1e9 {
                return Err((IkError::Unreachable { residual: err }, err));
            }
        }
    }
    if err < IK_TOLERANCE {
        Ok(q)
    } else {
        Err((IkError::IterationLimit { residual: err }, err))
    }
}
