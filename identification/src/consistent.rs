//! A physically consistent estimate of the full standard parameters: every
//! link's pseudo-inertia `J = [[Sigma, h], [h^T, m]]` (`Sigma = tr(I)/2 1 -
//! I`, I about the frame origin, h the first moment, m the mass) positive
//! semi-definite, which is exactly the set of parameters some mass
//! distribution has (Wensing, Kim & Slotine 2017).
//!
//! The problem is the convex one of Wensing et al.: minimise the weighted
//! residual `|Sigma^-1/2 (y - W K p)|^2` plus a weak prior `sum_k ((p_k -
//! p0_k) / s_k)^2` (it fixes the combinations the data do not see at the
//! description's values), subject to `J_i >= 0`. Instead of an interior-point
//! SDP (Clarabel's needs BLAS and LAPACK from a Fortran toolchain, which a
//! cargo build cannot provide), it is solved over the log-Cholesky
//! parametrisation of Rucker & Wensing 2022: `J = L L^T`, L lower triangular
//! with `L_ii = exp(theta_ii)`. The map is a diffeomorphism onto the positive
//! definite matrices, so every stationary point of the reparametrised
//! problem is the convex problem's minimum (reached in the limit where it
//! lies on the boundary). Levenberg-Marquardt on the 13-per-joint `theta`
//! takes tens to hundreds of iterations; the data enter only through `K^T W^T
//! Sigma^-1 W K` and `K^T W^T Sigma^-1 y`, computed once.
//!
//! Rotor inertia and friction stay linear, bounded below by 0 (each step is
//! projected onto the bound), as the description format requires.

use dhgen_runtime::dhgen_kernels::params::PARAMS_PER_JOINT;
use dhgen_runtime::nalgebra::{DMatrix, DVector, Matrix4};

use crate::estimate::{Observation, weighted};

/// Levenberg-Marquardt iterations at most.
pub const MAX_ITERATIONS: usize = 500;

/// The physically consistent estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct Consistent {
    /// The standard parameters, 13 per joint.
    pub params: Vec<f64>,
    /// Their base parameters `K p`.
    pub beta: Vec<f64>,
    /// Each link's smallest pseudo-inertia eigenvalue (>= 0).
    pub min_eigenvalue: Vec<f64>,
    /// Iterations taken.
    pub iterations: usize,
    /// The iteration stopped because the cost no longer fell (1e-9 of it),
    /// not at `MAX_ITERATIONS`. An optimum on the boundary of the PSD cone
    /// (a link whose data pin a pseudo-inertia eigenvalue to 0) is approached
    /// slowly along the log-Cholesky coordinates, so the cap can be reached
    /// with the estimate already as good as the data allow.
    pub converged: bool,
}

/// The pseudo-inertia of one joint's block of standard parameters.
pub fn pseudo_inertia(p: &[f64]) -> Matrix4<f64> {
    let (xx, xy, xz, yy, yz, zz) = (p[0], p[1], p[2], p[3], p[4], p[5]);
    let tr = 0.5 * (xx + yy + zz);
    Matrix4::new(
        tr - xx,
        -xy,
        -xz,
        p[6], //
        -xy,
        tr - yy,
        -yz,
        p[7], //
        -xz,
        -yz,
        tr - zz,
        p[8], //
        p[6],
        p[7],
        p[8],
        p[9],
    )
}

/// The ten rigid-body parameters of a pseudo-inertia (`I = tr(Sigma) 1 - Sigma`).
fn rigid_body(j: &Matrix4<f64>) -> [f64; 10] {
    let tr = j[(0, 0)] + j[(1, 1)] + j[(2, 2)];
    [
        tr - j[(0, 0)],
        -j[(0, 1)],
        -j[(0, 2)],
        tr - j[(1, 1)],
        -j[(1, 2)],
        tr - j[(2, 2)],
        j[(0, 3)],
        j[(1, 3)],
        j[(2, 3)],
        j[(3, 3)],
    ]
}

/// The lower-triangular entries in `theta` order: the diagonal (as logs)
/// first, then the strict lower part row by row.
const ENTRIES: [(usize, usize); 10] = [
    (0, 0),
    (1, 1),
    (2, 2),
    (3, 3),
    (1, 0),
    (2, 0),
    (2, 1),
    (3, 0),
    (3, 1),
    (3, 2),
];

fn cholesky_factor(theta: &[f64]) -> Matrix4<f64> {
    let mut l = Matrix4::zeros();
    for (k, &(r, c)) in ENTRIES.iter().enumerate() {
        l[(r, c)] = if k < 4 { theta[k].exp() } else { theta[k] };
    }
    l
}

/// One joint's standard parameters from its `theta` block, and their
/// derivatives (`d[k][j]` = d p_j / d theta_k).
fn joint_params(
    theta: &[f64],
) -> (
    [f64; PARAMS_PER_JOINT],
    [[f64; PARAMS_PER_JOINT]; PARAMS_PER_JOINT],
) {
    let l = cholesky_factor(theta);
    let mut p = [0.0; PARAMS_PER_JOINT];
    p[..10].copy_from_slice(&rigid_body(&(l * l.transpose())));
    p[10..].copy_from_slice(&theta[10..13]);
    let mut d = [[0.0; PARAMS_PER_JOINT]; PARAMS_PER_JOINT];
    for (k, &(r, c)) in ENTRIES.iter().enumerate() {
        let mut e = Matrix4::zeros();
        e[(r, c)] = if k < 4 { l[(r, c)] } else { 1.0 };
        // d(L L^T) = E L^T + L E^T; the map to p is linear.
        let dj = e * l.transpose() + l * e.transpose();
        d[k][..10].copy_from_slice(&rigid_body(&dj));
    }
    for (k, row) in d.iter_mut().enumerate().skip(10) {
        row[k] = 1.0;
    }
    (p, d)
}

/// `theta` for a joint's prior block: the Cholesky factor of its
/// pseudo-inertia, raised to positive definite where it is not (by `floor`
/// times the identity).
fn joint_theta(p: &[f64], floor: f64) -> [f64; PARAMS_PER_JOINT] {
    let mut j = pseudo_inertia(p);
    let lowest = j.symmetric_eigen().eigenvalues.min();
    if lowest < floor {
        j += Matrix4::identity() * (floor - lowest);
    }
    let l = j
        .cholesky()
        .map(|c| c.l())
        .unwrap_or_else(|| Matrix4::identity() * floor.sqrt());
    let mut t = [0.0; PARAMS_PER_JOINT];
    for (k, &(r, c)) in ENTRIES.iter().enumerate() {
        t[k] = if k < 4 { l[(r, c)].ln() } else { l[(r, c)] };
    }
    for k in 10..13 {
        t[k] = p[k].max(0.0);
    }
    t
}

/// The prior's scale per parameter: its own magnitude, at least a tenth of
/// the largest magnitude of that parameter over the links (1e-3 where all
/// are zero).
fn prior_scale(prior: &[f64]) -> Vec<f64> {
    let n = prior.len() / PARAMS_PER_JOINT;
    let largest: Vec<f64> = (0..PARAMS_PER_JOINT)
        .map(|k| {
            (0..n)
                .map(|i| prior[PARAMS_PER_JOINT * i + k].abs())
                .fold(0.0, f64::max)
        })
        .collect();
    prior
        .iter()
        .enumerate()
        .map(|(j, &x)| {
            let floor = 0.1 * largest[j % PARAMS_PER_JOINT];
            x.abs().max(if floor > 0.0 { floor } else { 1e-3 })
        })
        .collect()
}

/// The consistent estimate from `obs` (rows weighted by `sigma`, each
/// joint's noise deviation), with base combinations `k` (`beta = K p`, one
/// row per base parameter) and the prior standard parameters `prior`.
pub fn consistent(obs: &Observation, sigma: &[f64], k: &DMatrix<f64>, prior: &[f64]) -> Consistent {
    let n = obs.joints;
    let np = prior.len();
    // K^T W^T S^-1 W K and K^T W^T S^-1 y.
    let (ww, yw) = weighted(&obs.w, &obs.y, sigma, n);
    let wk = &ww * k;
    let g = wk.tr_mul(&wk);
    let b = wk.tr_mul(&yw);
    let yy = yw.norm_squared();
    let scale = prior_scale(prior);
    let p0 = DVector::from_column_slice(prior);
    let inv_s2 = DVector::from_iterator(np, scale.iter().map(|s| 1.0 / (s * s)));
    let cost = |p: &DVector<f64>| -> f64 {
        let data = (p.transpose() * &g * p)[0] - 2.0 * b.dot(p) + yy;
        let prior: f64 = (p - &p0).component_mul(&(p - &p0)).dot(&inv_s2);
        data + prior
    };
    let params_of = |theta: &[f64]| -> (DVector<f64>, DMatrix<f64>) {
        let mut p = DVector::zeros(np);
        let mut jac = DMatrix::zeros(np, np);
        for i in 0..n {
            let o = PARAMS_PER_JOINT * i;
            let (pi, di) = joint_params(&theta[o..o + PARAMS_PER_JOINT]);
            for a in 0..PARAMS_PER_JOINT {
                p[o + a] = pi[a];
                for c in 0..PARAMS_PER_JOINT {
                    jac[(o + c, o + a)] = di[a][c];
                }
            }
        }
        (p, jac)
    };
    // The floor that makes a prior link positive definite: 1e-6 of the
    // largest link's pseudo-inertia trace.
    let big = (0..n)
        .map(|i| pseudo_inertia(&prior[PARAMS_PER_JOINT * i..]).trace())
        .fold(0.0f64, f64::max);
    let floor = 1e-6 * big.max(1e-6);
    let mut theta: Vec<f64> = (0..n)
        .flat_map(|i| {
            joint_theta(
                &prior[PARAMS_PER_JOINT * i..PARAMS_PER_JOINT * (i + 1)],
                floor,
            )
        })
        .collect();
    let (mut p, mut jac) = params_of(&theta);
    let mut f = cost(&p);
    let mut lambda = 1e-3;
    let mut iterations = 0;
    let mut converged = false;
    let h_p = &g + DMatrix::from_diagonal(&inv_s2);
    for it in 0..MAX_ITERATIONS {
        iterations = it + 1;
        // Gradient and Gauss-Newton Hessian in theta (the cost is quadratic in p).
        let grad_p = 2.0 * (&g * &p - &b) + 2.0 * inv_s2.component_mul(&(&p - &p0));
        let grad = jac.tr_mul(&grad_p);
        let h = 2.0 * jac.tr_mul(&(&h_p * &jac));
        let mut improved = false;
        while lambda < 1e12 {
            let mut damped = h.clone();
            for d in 0..np {
                damped[(d, d)] += lambda * h[(d, d)].max(1e-12);
            }
            let Some(step) = damped.cholesky().map(|c| c.solve(&(-&grad))) else {
                lambda *= 10.0;
                continue;
            };
            // Rotor inertia and friction are projected onto >= 0.
            let trial: Vec<f64> = theta
                .iter()
                .zip(step.iter())
                .enumerate()
                .map(|(j, (t, s))| {
                    let v = t + s;
                    if j % PARAMS_PER_JOINT >= 10 {
                        v.max(0.0)
                    } else {
                        v
                    }
                })
                .collect();
            let (tp, tj) = params_of(&trial);
            let tf = cost(&tp);
            if tf.is_finite() && tf <= f {
                let drop = f - tf;
                theta = trial;
                p = tp;
                jac = tj;
                // The cost is a chi-square (rows weighted by their noise):
                // decreases below 1e-9 of it change nothing a test could see.
                improved = drop > 1e-9 * f.abs().max(1.0);
                f = tf;
                lambda = (lambda / 3.0).max(1e-12);
                break;
            }
            lambda *= 10.0;
        }
        if !improved {
            converged = true;
            break;
        }
    }
    let params: Vec<f64> = p.iter().copied().collect();
    let beta = (k * &p).iter().copied().collect();
    let min_eigenvalue = (0..n)
        .map(|i| {
            pseudo_inertia(&params[PARAMS_PER_JOINT * i..])
                .symmetric_eigen()
                .eigenvalues
                .min()
        })
        .collect();
    Consistent {
        params,
        beta,
        min_eigenvalue,
        iterations,
        converged,
    }
}

/// The matrix `K` of `beta = K p` from the base combinations (one list of
/// `(standard index, coefficient)` per base parameter) for `np` standard
/// parameters.
pub fn combination_matrix(combinations: &[Vec<(usize, f64)>], np: usize) -> DMatrix<f64> {
    let mut k = DMatrix::zeros(combinations.len(), np);
    for (b, terms) in combinations.iter().enumerate() {
        for &(j, c) in terms {
            k[(b, j)] += c;
        }
    }
    k
}

/// `robot` with every joint's inertia and actuator terms replaced by those
/// of the standard parameters `p` (13 per joint): mass, centre of mass `h /
/// m`, the tensor about the centre `I_o - m (|c|^2 1 - c c^T)`; a link of
/// zero mass keeps its tensor about the frame origin. Rotor inertia and
/// friction below zero (rounding) become zero.
pub fn identified_robot(robot: &dhgen_codegen::Robot, p: &[f64]) -> dhgen_codegen::Robot {
    let mut out = robot.clone();
    for (i, j) in out.joints.iter_mut().enumerate() {
        let (mut inertia, mut actuator) = dhgen_codegen::params::joint_terms(
            &p[PARAMS_PER_JOINT * i..PARAMS_PER_JOINT * (i + 1)],
        );
        inertia.mass = inertia.mass.max(0.0);
        actuator.inertia = actuator.inertia.max(0.0);
        actuator.viscous = actuator.viscous.max(0.0);
        actuator.coulomb = actuator.coulomb.max(0.0);
        j.inertia = Some(inertia);
        j.actuator = actuator;
    }
    out
}
