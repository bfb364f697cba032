//! Zero-phase filtering, differentiation and decimation of measured joint
//! signals (the "parallel" data filtering of Gautier 1997: positions and
//! torques go through the same low-pass filter, so that both sides of
//! `tau = W beta` carry the same attenuation).
//!
//! - The filter is a Butterworth low-pass of order 4 designed by the
//!   bilinear transform with the cutoff pre-warped, as two second-order
//!   sections. Run forwards and then backwards (`filtfilt`), its phase
//!   cancels and its magnitude is squared: `|H(f)|^2 = 1 / (1 + (tan(pi f /
//!   fs) / tan(pi fc / fs))^8)`, so the cutoff `fc` is attenuated by half
//!   (-6 dB). Both ends are padded by odd reflection over fourteen time
//!   constants of the slowest pole, and each section starts in the steady
//!   state of its first input, so the ends carry no start-up transient.
//! - Velocities and accelerations are central differences of the filtered
//!   positions (second order; one-sided second-order formulas at the ends).
//! - Decimation keeps every `k`-th sample after filtering (the filter is the
//!   anti-aliasing filter) and drops the ends, where reflection padding
//!   distorts the derivatives.

use crate::data::Recording;

/// One second-order section `(b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Biquad {
    /// Numerator `b0, b1, b2`.
    pub b: [f64; 3],
    /// Denominator `a1, a2` (`a0 = 1`).
    pub a: [f64; 2],
}

/// A Butterworth low-pass of order 4: two sections.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Butterworth {
    /// The sections, applied in turn.
    pub sections: [Biquad; 2],
    /// Cutoff over sampling frequency.
    pub relative_cutoff: f64,
}

impl Butterworth {
    /// The order-4 low-pass with cutoff `fc` (Hz) at sampling rate `fs`
    /// (Hz); `None` unless `0 < fc < fs / 2`.
    pub fn lowpass(fc: f64, fs: f64) -> Option<Self> {
        let w = fc / fs;
        if !(w > 0.0 && w < 0.5) {
            return None;
        }
        // Pre-warped analog cutoff; the analog poles of order 4 lie at
        // angles pi (2k + 5) / 8, k = 0..3: two conjugate pairs, each a
        // section 1 / (s^2 + 2 sin(phi) s + 1) with phi = pi/8, 3pi/8.
        let k = (std::f64::consts::PI * w).tan();
        let section = |phi: f64| {
            let c = 2.0 * phi.sin();
            let d = 1.0 + c * k + k * k;
            let g = k * k / d;
            Biquad {
                b: [g, 2.0 * g, g],
                a: [2.0 * (k * k - 1.0) / d, (1.0 - c * k + k * k) / d],
            }
        };
        Some(Self {
            sections: [
                section(std::f64::consts::PI / 8.0),
                section(3.0 * std::f64::consts::PI / 8.0),
            ],
            relative_cutoff: w,
        })
    }

    /// The samples of padding at each end: fourteen time constants of the
    /// slowest pole (`6 / relative_cutoff` samples; a start-up transient
    /// decays by `e^-14`, about 1e-6, before the data begin).
    pub fn padding(&self) -> usize {
        (6.0 / self.relative_cutoff).ceil() as usize
    }

    /// The samples at each end where the filtered second derivative is
    /// distorted (the odd reflection flips the sign of q'' at the ends):
    /// seven time constants of the slowest pole.
    pub fn edge(&self) -> usize {
        (3.0 / self.relative_cutoff).ceil() as usize
    }

    /// `x` filtered forwards and backwards (zero phase, squared magnitude).
    pub fn filtfilt(&self, x: &[f64]) -> Vec<f64> {
        let m = x.len();
        if m < 2 {
            return x.to_vec();
        }
        let pad = self.padding().min(m - 1);
        // Odd reflection about each end: 2 x0 - x[pad..1], x, 2 x_end - ...
        let mut ext = Vec::with_capacity(m + 2 * pad);
        ext.extend((1..=pad).rev().map(|i| 2.0 * x[0] - x[i]));
        ext.extend_from_slice(x);
        ext.extend((1..=pad).map(|i| 2.0 * x[m - 1] - x[m - 1 - i]));
        self.run(&mut ext);
        ext.reverse();
        self.run(&mut ext);
        ext.reverse();
        ext[pad..pad + m].to_vec()
    }

    /// Runs the sections over `x` in place (transposed direct form II), each
    /// started in the steady state of a constant input `x[0]`.
    fn run(&self, x: &mut [f64]) {
        let mut level = x[0];
        for s in &self.sections {
            let [b0, b1, b2] = s.b;
            let [a1, a2] = s.a;
            let gain = (b0 + b1 + b2) / (1.0 + a1 + a2);
            let y0 = gain * level;
            let mut z2 = b2 * level - a2 * y0;
            let mut z1 = b1 * level - a1 * y0 + z2;
            for v in x.iter_mut() {
                let u = *v;
                let y = b0 * u + z1;
                z1 = b1 * u - a1 * y + z2;
                z2 = b2 * u - a2 * y;
                *v = y;
            }
            level = y0;
        }
    }

    /// The magnitude of the forward-backward filter at frequency `f` (Hz)
    /// for sampling rate `fs`: `1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^8)`.
    pub fn filtfilt_gain(&self, f: f64, fs: f64) -> f64 {
        let r = (std::f64::consts::PI * f / fs).tan()
            / (std::f64::consts::PI * self.relative_cutoff).tan();
        1.0 / (1.0 + r.powi(8))
    }
}

/// The first derivative of `x` sampled every `h` s: central differences,
/// second-order one-sided ones at the ends.
pub fn differentiate(x: &[f64], h: f64) -> Vec<f64> {
    let m = x.len();
    if m < 3 {
        return vec![0.0; m];
    }
    let mut d = vec![0.0; m];
    for k in 1..m - 1 {
        d[k] = (x[k + 1] - x[k - 1]) / (2.0 * h);
    }
    d[0] = (-3.0 * x[0] + 4.0 * x[1] - x[2]) / (2.0 * h);
    d[m - 1] = (3.0 * x[m - 1] - 4.0 * x[m - 2] + x[m - 3]) / (2.0 * h);
    d
}

/// The second derivative of `x` sampled every `h` s: central differences,
/// second-order one-sided ones at the ends.
pub fn differentiate2(x: &[f64], h: f64) -> Vec<f64> {
    let m = x.len();
    if m < 4 {
        return vec![0.0; m];
    }
    let mut d = vec![0.0; m];
    for k in 1..m - 1 {
        d[k] = (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (h * h);
    }
    d[0] = (2.0 * x[0] - 5.0 * x[1] + 4.0 * x[2] - x[3]) / (h * h);
    d[m - 1] = (2.0 * x[m - 1] - 5.0 * x[m - 2] + 4.0 * x[m - 3] - x[m - 4]) / (h * h);
    d
}

/// How measurements are prepared for the estimate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preprocess {
    /// The low-pass cutoff, Hz.
    pub cutoff: f64,
    /// Keep every this many samples (1: all).
    pub decimate: usize,
    /// The torque of row k is a command held from `t_k` to `t_k+1` (a
    /// controller's log, and the simulator's recording); the central second
    /// difference of q at `t_k` is the mean acceleration over `t_k-1 ..
    /// t_k+1`, so the torque is averaged with the previous row's to match
    /// (without it, the half-sample lag biases small parameters by several
    /// percent). `false` for torques sampled at `t_k` (joint torque sensors).
    pub zero_order_hold: bool,
    /// Samples within this many seconds of a velocity reversal of any joint
    /// are left out. Coulomb friction's jump puts a kink in the velocity
    /// there; the low-pass filter rounds it off on both sides of `tau = W
    /// beta` alike for the linear terms, but not inside `sign(q')`, and the
    /// mismatch biases the friction estimates.
    pub reversal_window: f64,
}

impl Default for Preprocess {
    /// A 20 Hz cutoff (forty times the highest harmonic of the default
    /// excitation, 5 harmonics of a 10 s period; with a 2^20 encoder at 1 kHz
    /// the differentiated noise stays near 1e-2 rad/s^2), no decimation, the
    /// torque a held command, and 0.1 s left out around each velocity
    /// reversal.
    fn default() -> Self {
        Self {
            cutoff: 20.0,
            decimate: 1,
            zero_order_hold: true,
            reversal_window: 0.1,
        }
    }
}

/// Why measurements could not be prepared.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PreprocessError {
    /// The cutoff is not below the Nyquist frequency.
    #[error("cutoff {cutoff} Hz: it must be positive and below half the sampling rate ({fs} Hz)")]
    Cutoff {
        /// The cutoff asked for.
        cutoff: f64,
        /// The sampling rate.
        fs: f64,
    },
    /// Too few samples are left once the ends are dropped.
    #[error(
        "{samples} samples: too short for a {cutoff} Hz filter (it drops {dropped} at each end)"
    )]
    TooShort {
        /// Samples in the recording.
        samples: usize,
        /// The cutoff.
        cutoff: f64,
        /// Samples dropped at each end.
        dropped: usize,
    },
}

/// The samples `tau = W beta` is stacked over: every signal present, one
/// entry per kept sample, `[joint][sample]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    /// Times, s.
    pub t: Vec<f64>,
    /// q.
    pub q: Vec<Vec<f64>>,
    /// q'.
    pub qd: Vec<Vec<f64>>,
    /// q''.
    pub qdd: Vec<Vec<f64>>,
    /// tau.
    pub tau: Vec<Vec<f64>>,
}

impl Samples {
    /// The number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when no sample is left.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

/// The samples of `rec` for the estimate.
///
/// Where the recording carries q' and q'', they are used as they are, and
/// nothing is filtered (only decimated). Otherwise q and tau are filtered
/// alike ([`Butterworth::filtfilt`]), q' and q'' are differences of the
/// filtered q, and [`Butterworth::edge`] samples are dropped at each end.
pub fn prepare(rec: &Recording, options: &Preprocess) -> Result<Samples, PreprocessError> {
    let step = options.decimate.max(1);
    let m = rec.len();
    // The kept sample indices, then every signal at them.
    let select = |kept: &[usize], s: &[Vec<f64>]| -> Vec<Vec<f64>> {
        s.iter()
            .map(|x| kept.iter().map(|&k| x[k]).collect())
            .collect()
    };
    let samples =
        |kept: Vec<usize>, q: &[Vec<f64>], qd: &[Vec<f64>], qdd: &[Vec<f64>], tau: &[Vec<f64>]| {
            Samples {
                t: kept.iter().map(|&k| rec.t[k]).collect(),
                q: select(&kept, q),
                qd: select(&kept, qd),
                qdd: select(&kept, qdd),
                tau: select(&kept, tau),
            }
        };
    if let (Some(qd), Some(qdd)) = (&rec.qd, &rec.qdd) {
        let kept = (0..m).step_by(step).collect();
        return Ok(samples(kept, &rec.q, qd, qdd, &rec.tau));
    }
    let h = rec.period();
    let fs = 1.0 / h;
    let filter = Butterworth::lowpass(options.cutoff, fs).ok_or(PreprocessError::Cutoff {
        cutoff: options.cutoff,
        fs,
    })?;
    let skip = filter.edge();
    if m <= 2 * skip + 4 {
        return Err(PreprocessError::TooShort {
            samples: m,
            cutoff: options.cutoff,
            dropped: skip,
        });
    }
    let q: Vec<Vec<f64>> = rec.q.iter().map(|x| filter.filtfilt(x)).collect();
    let qd: Vec<Vec<f64>> = q.iter().map(|x| differentiate(x, h)).collect();
    let qdd: Vec<Vec<f64>> = q.iter().map(|x| differentiate2(x, h)).collect();
    let tau: Vec<Vec<f64>> = rec
        .tau
        .iter()
        .map(|x| {
            if options.zero_order_hold {
                let held: Vec<f64> = (0..x.len())
                    .map(|k| 0.5 * (x[k.saturating_sub(1)] + x[k]))
                    .collect();
                filter.filtfilt(&held)
            } else {
                filter.filtfilt(x)
            }
        })
        .collect();
    let window = (options.reversal_window.max(0.0) / h).round() as usize;
    let mut keep = vec![true; m];
    for v in &qd {
        for k in 1..m {
            if (v[k] > 0.0) != (v[k - 1] > 0.0) {
                keep[k.saturating_sub(window)..(k + window).min(m)].fill(false);
            }
        }
    }
    let kept = (skip..m - skip)
        .filter(|&k| keep[k])
        .step_by(step)
        .collect();
    Ok(samples(kept, &q, &qd, &qdd, &tau))
}
