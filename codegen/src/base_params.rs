//! The base (identifiable) parameters, found numerically.
//!
//! The regressor is evaluated at `SAMPLES` pseudo-random states and stacked.
//! Its columns are scanned in vector order (joint 1 first, `XX` ... `FC`
//! within a joint), and a column is kept when its residual after projection
//! on the columns kept so far (Gram-Schmidt, applied twice) is larger than
//! `TOLERANCE` times its own norm. A column that is a fixed combination of
//! others leaves a residual at rounding level (about 1e-14 of its norm, for
//! the stack sizes used here); an independent one leaves a residual many
//! orders of magnitude above 1e-8, so the tolerance sits in the middle of the
//! gap. Scanning in vector order keeps the earlier-link, earlier-named
//! parameter of each group, as the classical grouping rules do (Khalil &
//! Dombre, *Modeling, Identification and Control of Robots*, ch. 12): e.g.
//! `XX2` is kept and `YY2` grouped into it.
//!
//! Each kept column b then carries the base parameter
//! `beta_b = p_b + sum_d K_db p_d`, where column d = sum_b K_db column b.

use crate::params::param_name;
use crate::sym::{Graph, Id};

/// The seed of the sampled states (fixed: the base set of a description
/// never changes between runs).
pub const SEED: u64 = 0x0ba5e;

/// Number of random states stacked.
pub const SAMPLES: usize = 60;

/// Relative residual below which a column counts as dependent.
pub const TOLERANCE: f64 = 1e-8;

/// Norm, relative to the largest column's, below which a column is zero.
pub const ZERO_COLUMN: f64 = 1e-10;

/// The base parameters of a robot.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParams {
    /// Indices (into the 13n standard vector) of the kept columns.
    pub independent: Vec<usize>,
    /// For each base parameter, `(standard index, coefficient)` terms; the
    /// first term is the kept parameter itself with coefficient 1.
    pub combinations: Vec<Vec<(usize, f64)>>,
}

impl BaseParams {
    /// The base parameters of the standard vector `p`: `beta_b = sum of
    /// coefficient * p_k` over base parameter b's terms.
    pub fn values(&self, p: &[f64]) -> Vec<f64> {
        self.combinations
            .iter()
            .map(|terms| terms.iter().map(|&(k, c)| c * p[k]).sum())
            .collect()
    }

    /// The name of each base parameter: its kept standard parameter's, with
    /// `R` appended where others are grouped into it (`ZZ2R`).
    pub fn names(&self) -> Vec<String> {
        self.combinations
            .iter()
            .map(|terms| {
                let name = param_name(terms[0].0);
                if terms.len() > 1 {
                    format!("{name}R")
                } else {
                    name
                }
            })
            .collect()
    }

    /// One readable line per base parameter, e.g. `ZZ2R = ZZ2 + ZZ3 + 0.25·M3`.
    pub fn describe(&self) -> Vec<String> {
        self.combinations
            .iter()
            .map(|terms| {
                let (first, _) = terms[0];
                let mut s = param_name(first);
                if terms.len() > 1 {
                    s.push_str("R = ");
                    s.push_str(&param_name(first));
                    for &(k, c) in &terms[1..] {
                        let (sign, mag) = if c < 0.0 { ("-", -c) } else { ("+", c) };
                        if (mag - 1.0).abs() < 1e-12 {
                            s.push_str(&format!(" {sign} {}", param_name(k)));
                        } else {
                            s.push_str(&format!(" {sign} {mag:.6}·{}", param_name(k)));
                        }
                    }
                }
                s
            })
            .collect()
    }
}

/// Finds the base parameters from the regressor outputs `regressor[i][k]`
/// whose state variables are `q`, `qd`, `qdd`; `limits` bound the sampled q
/// (each bound clipped to +-pi; infinite for a joint without limits).
pub fn identify(
    g: &Graph,
    regressor: &[Vec<Id>],
    state: [&[Id]; 3],
    limits: &[[f64; 2]],
    seed: u64,
) -> BaseParams {
    let n = regressor.len();
    let cols = regressor.first().map_or(0, Vec::len);
    let outputs: Vec<Id> = regressor.iter().flatten().copied().collect();
    let mut rng = dhgen_kernels::SplitMix64::new(seed);
    let mut next = || rng.unit();
    // columns[k] = the stacked column k.
    let mut columns = vec![Vec::with_capacity(SAMPLES * n); cols];
    for _ in 0..SAMPLES {
        let mut vars = vec![0.0; g.num_vars()];
        for (i, lim) in limits.iter().enumerate().take(n) {
            let (lo, hi) = (
                lim[0].max(-std::f64::consts::PI),
                lim[1].min(std::f64::consts::PI),
            );
            vars[g.var_index(state[0][i])] = lo + (hi - lo) * next();
            vars[g.var_index(state[1][i])] = 2.0 * next() - 1.0;
            vars[g.var_index(state[2][i])] = 2.0 * next() - 1.0;
        }
        let v = g.eval(&outputs, &vars);
        for i in 0..n {
            for (k, col) in columns.iter_mut().enumerate() {
                col.push(v[i * cols + k]);
            }
        }
    }
    // Gram-Schmidt in vector order; r[j] holds the coefficients of kept column j.
    let mut basis: Vec<Vec<f64>> = Vec::new();
    let mut r: Vec<Vec<f64>> = Vec::new();
    let mut independent = Vec::new();
    let mut dependent = Vec::new();
    // A column at rounding level of the largest is structurally zero (e.g. the
    // first moments of a link turning about a vertical axis).
    let largest = columns.iter().fold(0.0f64, |m, c| m.max(dot(c, c).sqrt()));
    for (k, c) in columns.iter().enumerate() {
        let norm = dot(c, c).sqrt();
        if norm <= ZERO_COLUMN * largest {
            dependent.push((k, vec![0.0; basis.len()]));
            continue;
        }
        let mut resid = c.clone();
        let mut coeff = vec![0.0; basis.len()];
        for _ in 0..2 {
            for (b, q) in basis.iter().enumerate() {
                let t = dot(q, &resid);
                coeff[b] += t;
                for (x, y) in resid.iter_mut().zip(q) {
                    *x -= t * y;
                }
            }
        }
        let rn = dot(&resid, &resid).sqrt();
        if rn > TOLERANCE * norm {
            coeff.push(rn);
            basis.push(resid.iter().map(|x| x / rn).collect());
            r.push(coeff);
            independent.push(k);
        } else {
            dependent.push((k, coeff));
        }
    }
    let nb = independent.len();
    let mut combinations: Vec<Vec<(usize, f64)>> =
        independent.iter().map(|&k| vec![(k, 1.0)]).collect();
    for (d, mut y) in dependent {
        y.resize(nb, 0.0);
        // Solve R k = y (R upper triangular: r[j][l] for l <= j).
        let mut kcoef = vec![0.0; nb];
        for j in (0..nb).rev() {
            let mut s = y[j];
            for l in j + 1..nb {
                s -= r[l][j] * kcoef[l];
            }
            kcoef[j] = s / r[j][j];
        }
        let scale = kcoef.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (b, &c) in kcoef.iter().enumerate() {
            // Coefficients at the rank tolerance are rounding residue, not structure.
            if c.abs() > TOLERANCE * scale.max(1.0) {
                combinations[b].push((d, c));
            }
        }
    }
    BaseParams {
        independent,
        combinations,
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
