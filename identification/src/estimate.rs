//! Least-squares estimates of the base parameters (Khalil & Dombre,
//! *Modeling, Identification and Control of Robots*, ch. 12.4-12.5).
//!
//! The base regressor `W_s` (the regressor's columns of the base set) is
//! stacked over the samples into the observation matrix `W` (row `N k + i`
//! is joint `i` at sample `k`), and the torques into `y`: `y = W beta + rho`.
//!
//! - Ordinary least squares: `beta = argmin |y - W beta|`, by Householder QR
//!   of `W` with its columns scaled to unit norm (the scaling changes the
//!   conditioning, not the solution). The noise variance is `sigma^2 =
//!   |rho|^2 / (r - c)` (r rows, c parameters), the covariance `sigma^2 (W^T
//!   W)^-1` and the standard deviations its diagonal's square roots.
//! - Weighted least squares (Gautier & Poignet 2001): the rows of joint `j`
//!   are divided by `sigma_j`, the deviation of joint j's residual,
//!   `sigma_j^2 = |rho_j|^2 / (r_j - c / N)`, starting from the OLS residual
//!   and iterated on the weighted fit's until the weights settle; the
//!   covariance is `(W^T Sigma^-1 W)^-1`.
//! - A column the data leave undetermined (a joint that never moves leaves
//!   its friction columns zero) is found by QR with column pivoting: columns
//!   past the numerical rank are held at the prior's value and reported.

use dhgen_runtime::dhgen_kernels::params::PARAMS_PER_JOINT;
use dhgen_runtime::nalgebra::{DMatrix, DVector, SVector};
use dhgen_runtime::{Dynamics, JointParams};

use crate::filter::Samples;

/// The estimator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Ordinary least squares.
    Ols,
    /// Least squares weighted by each joint's noise estimate.
    Wls,
}

/// The relative size (to the largest) of a pivot of the column-pivoted QR
/// below which the remaining columns count as undetermined by the data.
pub const RANK_TOLERANCE: f64 = 1e-9;

/// Reweightings of the weighted estimate at most.
pub const WLS_ITERATIONS: usize = 20;

/// The stacked base regressor and torques of a recording.
#[derive(Clone, Debug, PartialEq)]
pub struct Observation {
    /// `W`: row `N k + i` is joint `i` at sample `k`, one column per base parameter.
    pub w: DMatrix<f64>,
    /// `y`: the torques in the same order.
    pub y: DVector<f64>,
    /// The number of joints `N`.
    pub joints: usize,
}

impl Observation {
    /// The torques `W beta` predicts, stacked like `y`.
    pub fn predict(&self, beta: &[f64]) -> DVector<f64> {
        &self.w * DVector::from_column_slice(beta)
    }

    /// Per joint: the sum of squares of its rows of a stacked vector `v`.
    pub fn joint_sum_squares(&self, v: &DVector<f64>) -> Vec<f64> {
        let n = self.joints;
        (0..n)
            .map(|i| v.iter().skip(i).step_by(n).map(|x| x * x).sum())
            .collect()
    }

    /// Per joint: the RMS of its rows of a stacked vector `v`.
    pub fn joint_rms(&self, v: &DVector<f64>) -> Vec<f64> {
        let samples = (v.len() / self.joints.max(1)).max(1) as f64;
        self.joint_sum_squares(v)
            .iter()
            .map(|s| (s / samples).sqrt())
            .collect()
    }
}

/// `w` and `y` with each joint's rows divided by its deviation `sigma[i]`
/// (row `r` is joint `r % joints`); a joint without a positive finite
/// deviation (exact data) keeps unit weight.
pub fn weighted(
    w: &DMatrix<f64>,
    y: &DVector<f64>,
    sigma: &[f64],
    joints: usize,
) -> (DMatrix<f64>, DVector<f64>) {
    let weight: Vec<f64> = sigma
        .iter()
        .map(|&s| {
            if s > 0.0 && s.is_finite() {
                1.0 / s
            } else {
                1.0
            }
        })
        .collect();
    let (mut ww, mut yw) = (w.clone(), y.clone());
    for r in 0..ww.nrows() {
        ww.row_mut(r).scale_mut(weight[r % joints]);
        yw[r] *= weight[r % joints];
    }
    (ww, yw)
}

/// An estimate of the base parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    /// How it was made.
    pub method: Method,
    /// The base parameters.
    pub beta: Vec<f64>,
    /// Their standard deviations (0 for those held at the prior).
    pub std: Vec<f64>,
    /// Which parameters the data determine; the others keep the prior's value.
    pub identified: Vec<bool>,
    /// The RMS of each joint's residual `tau - W beta`.
    pub residual_rms: Vec<f64>,
    /// Each joint's noise deviation: from the OLS residual, or (WLS) from
    /// the last weighted fit's (the weights).
    pub sigma: Vec<f64>,
    /// The condition number of the observation matrix (columns scaled to unit norm).
    pub condition: f64,
}

impl Estimate {
    /// `100 std / |beta|`: the relative standard deviation, percent.
    pub fn relative_std(&self) -> Vec<f64> {
        self.beta
            .iter()
            .zip(&self.std)
            .map(|(b, s)| 100.0 * s / b.abs())
            .collect()
    }
}

/// The observation matrix of `data` for `robot`, with the base parameters
/// kept in the standard columns `independent`.
pub fn observation<const N: usize, R: Dynamics<N>>(
    robot: &R,
    independent: &[usize],
    data: &Samples,
) -> Observation {
    let m = data.len();
    let nb = independent.len();
    let (qd, qdd) = (&data.qd, &data.qdd);
    let mut w = DMatrix::zeros(m * N, nb);
    let mut y = DVector::zeros(m * N);
    for k in 0..m {
        let v = |s: &[Vec<f64>]| SVector::<f64, N>::from_fn(|i, _| s[i][k]);
        let reg: [[JointParams; N]; N] = robot.regressor(&v(&data.q), &v(qd), &v(qdd));
        for (i, row_params) in reg.iter().enumerate() {
            let row = N * k + i;
            for (c, &s) in independent.iter().enumerate() {
                w[(row, c)] = row_params[s / PARAMS_PER_JOINT][s % PARAMS_PER_JOINT];
            }
            y[row] = data.tau[i][k];
        }
    }
    Observation { w, y, joints: N }
}

/// Why no estimate could be made.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum EstimateError {
    /// Fewer rows than parameters to estimate.
    #[error("{rows} equations for {params} parameters: record more samples")]
    TooFewRows {
        /// Rows of the observation matrix.
        rows: usize,
        /// Parameters left to estimate.
        params: usize,
    },
    /// The observation matrix has non-finite entries.
    #[error("the regressor is not finite at sample {sample}")]
    NonFinite {
        /// The first sample where it is not.
        sample: usize,
    },
}

/// The estimate of `method` from `obs`; `prior` (the description's base
/// parameters) gives the value of those the data do not determine.
pub fn estimate(
    obs: &Observation,
    method: Method,
    prior: &[f64],
) -> Result<Estimate, EstimateError> {
    if let Some(bad) = (0..obs.w.nrows())
        .find(|&r| !obs.y[r].is_finite() || obs.w.row(r).iter().any(|x| !x.is_finite()))
    {
        return Err(EstimateError::NonFinite {
            sample: bad / obs.joints,
        });
    }
    let identified = determined(&obs.w);
    let cols: Vec<usize> = (0..obs.w.ncols()).filter(|&c| identified[c]).collect();
    let rows = obs.w.nrows();
    if rows <= cols.len() {
        return Err(EstimateError::TooFewRows {
            rows,
            params: cols.len(),
        });
    }
    // The undetermined columns at the prior move to the left-hand side.
    let mut y = obs.y.clone();
    for c in (0..obs.w.ncols()).filter(|&c| !identified[c]) {
        y.axpy(-prior[c], &obs.w.column(c), 1.0);
    }
    let w = obs.w.select_columns(&cols);
    let ols = least_squares(&w, &y);
    let residual = &y - &w * &ols.x;
    let n = obs.joints;
    let samples = rows / n;
    let dof_per_joint = samples as f64 - cols.len() as f64 / n as f64;
    let deviations = |r: &DVector<f64>| -> Vec<f64> {
        obs.joint_sum_squares(r)
            .iter()
            .map(|s| (s / dof_per_joint).sqrt())
            .collect()
    };
    let sigma = deviations(&residual);
    let (x, cov_scale, solved, sigma) = match method {
        Method::Ols => {
            let s2 = residual.norm_squared() / (rows - cols.len()) as f64;
            (ols.x.clone(), s2, ols, sigma)
        }
        Method::Wls => {
            // Iterated: each joint's deviation from the residual of the
            // previous weighted fit (the OLS residual of a joint with little
            // torque is mostly other joints' noise, fitted through shared
            // parameters), until the weights settle.
            let (mut sig, mut s) = (sigma, ols);
            for _ in 0..WLS_ITERATIONS {
                let (ww, yw) = weighted(&w, &y, &sig, n);
                s = least_squares(&ww, &yw);
                let next = deviations(&(&y - &w * &s.x));
                let settled = next
                    .iter()
                    .zip(&sig)
                    .all(|(a, b)| (a - b).abs() <= 1e-3 * b.abs());
                sig = next;
                if settled {
                    break;
                }
            }
            (s.x.clone(), 1.0, s, sig)
        }
    };
    let residual = &y - &w * &x;
    let nb = obs.w.ncols();
    let mut beta = prior.to_vec();
    let mut std = vec![0.0; nb];
    for (j, &c) in cols.iter().enumerate() {
        beta[c] = x[j];
        std[c] = (cov_scale * solved.covariance_diagonal[j]).sqrt();
    }
    Ok(Estimate {
        method,
        beta,
        std,
        identified,
        residual_rms: obs.joint_rms(&residual),
        sigma,
        condition: solved.condition,
    })
}

/// A least-squares solution with the diagonal of `(W^T W)^-1` and the
/// condition number of `W` with unit-norm columns.
struct Solution {
    x: DVector<f64>,
    covariance_diagonal: Vec<f64>,
    condition: f64,
}

/// `argmin |y - W x|` by QR of `W` with its columns scaled to unit norm.
fn least_squares(w: &DMatrix<f64>, y: &DVector<f64>) -> Solution {
    let scale: Vec<f64> = w
        .column_iter()
        .map(|c| {
            let n = c.norm();
            if n > 0.0 { 1.0 / n } else { 1.0 }
        })
        .collect();
    let mut ws = w.clone();
    for (j, s) in scale.iter().enumerate() {
        ws.column_mut(j).scale_mut(*s);
    }
    let c = ws.ncols();
    let qr = ws.qr();
    let mut qty = y.clone();
    qr.q_tr_mul(&mut qty);
    let r = qr.r();
    let rhs = qty.rows(0, c).into_owned();
    let z = r
        .solve_upper_triangular(&rhs)
        .unwrap_or_else(|| DVector::from_element(c, f64::NAN));
    // (W^T W)^-1 = S (R^T R)^-1 S: the squared row norms of S R^-1.
    let rinv = r
        .clone()
        .try_inverse()
        .unwrap_or_else(|| DMatrix::from_element(c, c, f64::NAN));
    let covariance_diagonal = (0..c)
        .map(|j| rinv.row(j).norm_squared() * scale[j] * scale[j])
        .collect();
    let sv = r.singular_values();
    let condition = sv.max() / sv.min();
    Solution {
        x: DVector::from_iterator(c, z.iter().zip(&scale).map(|(a, s)| a * s)),
        covariance_diagonal,
        condition,
    }
}

/// Which columns of `w` the data determine: QR with column pivoting of `w`
/// with unit-norm columns; a zero column, or one whose pivot falls below
/// `RANK_TOLERANCE` of the first, is not determined.
fn determined(w: &DMatrix<f64>) -> Vec<bool> {
    let c = w.ncols();
    let norms: Vec<f64> = w.column_iter().map(|col| col.norm()).collect();
    let largest = norms.iter().fold(0.0f64, |m, &x| m.max(x));
    let mut out: Vec<bool> = norms.iter().map(|&x| x > 1e-12 * largest).collect();
    let live: Vec<usize> = (0..c).filter(|&j| out[j]).collect();
    if live.is_empty() {
        return out;
    }
    let mut ws = w.select_columns(&live);
    for (j, &k) in live.iter().enumerate() {
        ws.column_mut(j).scale_mut(1.0 / norms[k]);
    }
    let qr = ws.col_piv_qr();
    let r = qr.r();
    // The column order the pivoting chose: permute the labels like the columns.
    let mut order = DMatrix::from_fn(1, live.len(), |_, j| j as f64);
    qr.p().permute_columns(&mut order);
    let first = r[(0, 0)].abs();
    for (j, &label) in order.iter().enumerate() {
        if r[(j, j)].abs() <= RANK_TOLERANCE * first {
            out[live[label as usize]] = false;
        }
    }
    out
}
