//! Recursive least squares with exponential forgetting (Ljung & Söderström,
//! *Theory and Practice of Recursive Identification*, 1983, ch. 2), on a
//! regressor linear in `P` parameters: `tau = Y(q, q', q'') theta`, `N` rows
//! per sample (the base regressor: online identification of the base
//! parameters on the controller). No allocation, `no_std`.
//!
//! It runs in square-root information form (QR-RLS; Haykin, *Adaptive
//! Filter Theory*, ch. 15): an upper-triangular `R` with `R^T R` the
//! information matrix and `z` with `R theta = z`. A sample scales both by
//! `sqrt(lambda)` (forgetting) and each of its rows `[phi^T, y]` is rotated
//! into `[R, z]` by Givens rotations; `theta` is then `R^-1 z` by back
//! substitution. Unlike the covariance form (`C -= k phi^T C`), whose
//! cancellations lose positive definiteness over tens of thousands of
//! well-excited rows, the rotations are orthogonal and stay accurate.
//!
//! Forgetting lets the estimate follow a change (a payload picked up);
//! without excitation the information decays by `lambda` per sample while
//! the estimate stays where it is.

/// The estimator's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RecursiveLeastSquares<const P: usize> {
    /// The estimate.
    pub theta: [f64; P],
    /// The square root of the information matrix (upper triangular).
    pub r: [[f64; P]; P],
    /// `R theta`.
    pub z: [f64; P],
    /// The forgetting factor per sample, in (0, 1]; 1: none.
    pub forgetting: f64,
    /// Samples taken.
    pub samples: usize,
    /// Samples refused (a non-finite row or torque).
    pub rejected: usize,
}

impl<const P: usize> RecursiveLeastSquares<P> {
    /// Starts at `theta` with prior covariance `c0` times the identity
    /// (large for an uncertain start), forgetting `lambda` per sample.
    pub fn new(theta: [f64; P], c0: f64, lambda: f64) -> Self {
        let s = 1.0 / libm::sqrt(c0);
        let mut r = [[0.0; P]; P];
        let mut z = [0.0; P];
        for k in 0..P {
            r[k][k] = s;
            z[k] = s * theta[k];
        }
        Self {
            theta,
            r,
            z,
            forgetting: lambda,
            samples: 0,
            rejected: 0,
        }
    }

    /// Takes one sample: `y` (N rows of the regressor) and `tau`. A sample
    /// with a non-finite entry is refused and counted, leaving the estimate
    /// unchanged.
    #[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
    pub fn update<const N: usize>(&mut self, y: &[[f64; P]; N], tau: &[f64; N]) {
        if !(y.iter().flatten().chain(tau.iter()).all(|x| x.is_finite())) {
            self.rejected += 1;
            return;
        }
        let s = libm::sqrt(self.forgetting.clamp(1e-6, 1.0));
        for k in 0..P {
            for j in k..P {
                self.r[k][j] *= s;
            }
            self.z[k] *= s;
        }
        for (row, &t) in y.iter().zip(tau) {
            let (mut phi, mut v) = (*row, t);
            for k in 0..P {
                if phi[k] == 0.0 {
                    continue;
                }
                // The rotation that zeroes phi[k] against R[k][k].
                let h = libm::hypot(self.r[k][k], phi[k]);
                let (c, sn) = (self.r[k][k] / h, phi[k] / h);
                for j in k..P {
                    let (a, b) = (self.r[k][j], phi[j]);
                    self.r[k][j] = c * a + sn * b;
                    phi[j] = c * b - sn * a;
                }
                let (a, b) = (self.z[k], v);
                self.z[k] = c * a + sn * b;
                v = c * b - sn * a;
            }
        }
        // theta = R^-1 z (R's diagonal stays positive: it starts positive and
        // each rotation makes it a hypotenuse).
        for k in (0..P).rev() {
            let mut x = self.z[k];
            for j in k + 1..P {
                x -= self.r[k][j] * self.theta[j];
            }
            self.theta[k] = x / self.r[k][k];
        }
        self.samples += 1;
    }
}
