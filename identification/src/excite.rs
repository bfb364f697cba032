//! Optimal excitation (Swevers et al. 1997; Gautier & Khalil 1992): the
//! Fourier coefficients that make the stacked base regressor best
//! conditioned, within the joint limits.
//!
//! - The criterion is evaluated on `samples` instants spread over one period
//!   (the motion is periodic): the condition number of the observation
//!   matrix `W` (the base regressor stacked over them) with its columns
//!   scaled to unit norm, as the estimate solves it, from the extreme
//!   eigenvalues of `W^T W`; or, for D-optimality, `-log det` of the scaled
//!   `W^T W`. The search works on `log cond`.
//! - Limits hold by construction: every candidate is scaled joint by joint
//!   until the bounds of [`Fourier::bounds`] (sums of the harmonics'
//!   amplitudes, so they hold at every instant, not just the sampled ones)
//!   meet the position range around the offset, the velocity and the
//!   acceleration limits. Torque limits are checked on the samples with the
//!   description's model, a candidate that breaks one is rejected.
//! - The search is a (1+1) evolution strategy with the one-fifth success
//!   rule (Rechenberg; Beyer & Schwefel 2002), from the starting series,
//!   over a fixed number of evaluations: the criterion is not smooth (the
//!   largest and smallest singular values swap places), and a few thousand
//!   evaluations of a few milliseconds each suffice.

use dhgen_runtime::dhgen_kernels::params::PARAMS_PER_JOINT;
use dhgen_runtime::nalgebra::{DMatrix, SVector};
use dhgen_runtime::{Dynamics, SplitMix64, sim};

use crate::fourier::Fourier;

/// What the excitation must stay within, per joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    /// `[min, max]` of q (infinite where unbounded).
    pub position: Vec<[f64; 2]>,
    /// Largest |q'| (infinite where not given).
    pub velocity: Vec<f64>,
    /// Largest |q''| (infinite where not given).
    pub acceleration: Vec<f64>,
    /// Largest |tau| with the description's model (infinite where not given).
    pub effort: Vec<f64>,
}

/// What the search minimises.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Criterion {
    /// The condition number of the observation matrix with its columns
    /// scaled to unit norm (independent of the parameters' units).
    Condition,
    /// The condition number of the observation matrix as it stands, in SI
    /// units (the figure Swevers et al. 1997 and FloBaRoID optimise).
    UnscaledCondition,
    /// `-log det(W^T W)` of the scaled matrix (D-optimality).
    DOptimal,
}

/// How the search runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Instants per period the criterion is evaluated on.
    pub samples: usize,
    /// Criterion evaluations in all.
    pub evaluations: usize,
    /// The criterion.
    pub criterion: Criterion,
    /// The search's seed.
    pub seed: u64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            samples: 100,
            evaluations: 1000,
            criterion: Criterion::Condition,
            seed: 0xe8c1,
        }
    }
}

/// The outcome of a search.
#[derive(Clone, Debug, PartialEq)]
pub struct Excitation {
    /// The optimised series.
    pub trajectory: Fourier,
    /// Its condition numbers.
    pub condition: Conditioning,
    /// The starting series' condition numbers (after fitting it to the limits).
    pub start_condition: Conditioning,
    /// The criterion's value, optimised and at the start.
    pub value: (f64, f64),
}

/// The condition numbers of one series' observation matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conditioning {
    /// With the columns scaled to unit norm.
    pub scaled: f64,
    /// As it stands, in SI units.
    pub unscaled: f64,
}

impl Conditioning {
    /// Both condition numbers of `f` over `samples` instants of a period.
    pub fn of<const N: usize, R: Dynamics<N>>(
        robot: &R,
        independent: &[usize],
        f: &Fourier,
        samples: usize,
    ) -> Self {
        let (info, _) = information(robot, independent, f, samples, &[]);
        Self {
            scaled: criteria(&info, true).0.exp(),
            unscaled: criteria(&info, false).0.exp(),
        }
    }

    /// The figure `criterion` works on (the scaled one for D-optimality).
    pub fn of_criterion(&self, criterion: Criterion) -> f64 {
        match criterion {
            Criterion::UnscaledCondition => self.unscaled,
            Criterion::Condition | Criterion::DOptimal => self.scaled,
        }
    }
}

/// Scales each joint's harmonics so that the series stays within `limits`
/// at every instant (the amplitude sums of [`Fourier::bounds`]). An
/// unbounded revolute joint is kept within pi of its offset.
pub fn fit(f: &mut Fourier, limits: &Limits) {
    let bounds = f.bounds();
    for (i, b) in bounds.iter().enumerate() {
        let [lo, hi] = limits.position[i];
        let range = (f.offset[i] - lo)
            .min(hi - f.offset[i])
            .min(std::f64::consts::PI);
        let s = [
            range / b[0],
            limits.velocity[i] / b[1],
            limits.acceleration[i] / b[2],
        ]
        .into_iter()
        .fold(1.0f64, |m, x| if x.is_nan() { m } else { m.min(x) })
        .max(0.0);
        f.a[i]
            .iter_mut()
            .chain(f.b[i].iter_mut())
            .for_each(|x| *x *= s);
    }
}

/// The observation matrix's `W^T W` over `samples` instants of one period,
/// and whether the model's torques stay within `effort` there.
fn information<const N: usize, R: Dynamics<N>>(
    robot: &R,
    independent: &[usize],
    f: &Fourier,
    samples: usize,
    effort: &[f64],
) -> (DMatrix<f64>, bool) {
    let nb = independent.len();
    let mut w = DMatrix::zeros(samples * N, nb);
    let params = robot.params();
    let mut within = true;
    for k in 0..samples {
        let s = f.state(f.period * k as f64 / samples as f64);
        let v = |x: &[f64]| SVector::<f64, N>::from_fn(|i, _| x[i]);
        let (q, qd, qdd) = (v(&s.q), v(&s.qd), v(&s.qdd));
        let reg = robot.regressor(&q, &qd, &qdd);
        for (i, row) in reg.iter().enumerate() {
            for (c, &j) in independent.iter().enumerate() {
                w[(N * k + i, c)] = row[j / PARAMS_PER_JOINT][j % PARAMS_PER_JOINT];
            }
        }
        if effort.iter().any(|e| e.is_finite()) {
            let tau = robot.inverse_dynamics(&q, &qd, &qdd, &params);
            within &= (0..N).all(|i| tau[i].abs() <= effort[i]);
        }
    }
    (w.tr_mul(&w), within)
}

/// `(log cond, -log det)` of `W`, from `W^T W`, infinite for a singular
/// one. `scaled`: with `W`'s columns scaled to unit norm (the conditioning
/// that bounds the relative accuracy of every parameter, whatever its unit).
fn criteria(info: &DMatrix<f64>, scaled: bool) -> (f64, f64) {
    let d: Vec<f64> = (0..info.nrows())
        .map(|i| {
            if scaled {
                1.0 / info[(i, i)].sqrt()
            } else {
                1.0
            }
        })
        .collect();
    let scaled = DMatrix::from_fn(info.nrows(), info.ncols(), |i, j| {
        info[(i, j)] * d[i] * d[j]
    });
    let e = scaled.symmetric_eigen().eigenvalues;
    let (lo, hi) = (e.min(), e.max());
    if !(lo > 0.0 && hi.is_finite()) {
        return (f64::INFINITY, f64::INFINITY);
    }
    (0.5 * (hi / lo).ln(), -e.iter().map(|x| x.ln()).sum::<f64>())
}

/// Searches for the series best for `criterion`, starting from `start`
/// (fitted to `limits` first); the offsets move within the limits too.
pub fn optimise<const N: usize, R: Dynamics<N>>(
    robot: &R,
    independent: &[usize],
    limits: &Limits,
    start: &Fourier,
    options: &Options,
) -> Excitation {
    let score = |f: &Fourier| -> f64 {
        let (info, within) = information(robot, independent, f, options.samples, &limits.effort);
        if !within {
            return f64::INFINITY;
        }
        match options.criterion {
            Criterion::Condition => criteria(&info, true).0,
            Criterion::UnscaledCondition => criteria(&info, false).0,
            Criterion::DOptimal => criteria(&info, true).1,
        }
    };
    let mut best = start.clone();
    fit(&mut best, limits);
    let start_value = score(&best);
    let start_condition = Conditioning::of(robot, independent, &best, options.samples);
    let mut value = start_value;
    let mut rng = SplitMix64::new(options.seed);
    // The step, relative to each joint's coefficient scale (its largest
    // allowed velocity amplitude).
    let scale: Vec<f64> = best
        .bounds()
        .iter()
        .map(|b| (b[1] / best.harmonics() as f64).max(1e-3))
        .collect();
    // Offsets step relative to the joint's range (a turn where unbounded).
    let offset_scale: Vec<f64> = limits
        .position
        .iter()
        .map(|[lo, hi]| 0.1 * (hi - lo).min(2.0 * std::f64::consts::PI))
        .collect();
    let mut sigma = 0.3;
    for _ in 1..options.evaluations {
        let mut trial = best.clone();
        for i in 0..trial.joints() {
            for x in trial.a[i].iter_mut().chain(trial.b[i].iter_mut()) {
                *x += sigma * scale[i] * sim::gaussian(&mut rng);
            }
            // The offset moves too, kept inside the limits.
            let [lo, hi] = limits.position[i];
            let o = trial.offset[i] + sigma * offset_scale[i] * sim::gaussian(&mut rng);
            trial.offset[i] = o.clamp(lo, hi);
        }
        fit(&mut trial, limits);
        let v = score(&trial);
        // One-fifth rule: grow the step on success, shrink it on failure so
        // that about one trial in five succeeds.
        if v < value {
            best = trial;
            value = v;
            sigma *= 1.5;
        } else {
            sigma *= 1.5f64.powf(-0.25);
        }
        sigma = sigma.clamp(1e-4, 2.0);
    }
    Excitation {
        condition: Conditioning::of(robot, independent, &best, options.samples),
        trajectory: best,
        start_condition,
        value: (value, start_value),
    }
}
