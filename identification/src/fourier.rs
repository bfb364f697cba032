//! The excitation trajectory: a finite Fourier series per joint (Swevers,
//! Ganseman, Tukel, De Schutter & Van Brussel 1997, eq. 9-11),
//!
//! `q_i(t) = q_i0 + sum_l (a_il / (w_f l)) sin(w_f l t) - (b_il / (w_f l)) cos(w_f l t)`,
//!
//! `l = 1..L`, `w_f = 2 pi / T` for base period `T`. Its velocity is
//! `sum_l a_il cos(w_f l t) + b_il sin(w_f l t)`, its acceleration
//! `sum_l w_f l (-a_il sin(w_f l t) + b_il cos(w_f l t))`. The motion is
//! periodic, so measurements can be averaged over periods, and its spectrum
//! holds the `L` harmonics only, far below the filter's cutoff.

use dhgen_runtime::nalgebra::SVector;
use dhgen_runtime::trajectory::{Reference, Trajectory};

/// A finite Fourier series per joint (written and read as JSON by `dhgen
/// excite` and `dhgen record`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Fourier {
    /// Base period `T`, s.
    pub period: f64,
    /// `q_i0` per joint.
    pub offset: Vec<f64>,
    /// `a_il`, per joint then harmonic.
    pub a: Vec<Vec<f64>>,
    /// `b_il`, per joint then harmonic.
    pub b: Vec<Vec<f64>>,
}

/// Position, velocity and acceleration of every joint at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// q.
    pub q: Vec<f64>,
    /// q'.
    pub qd: Vec<f64>,
    /// q''.
    pub qdd: Vec<f64>,
}

impl Fourier {
    /// The series that stays at `offset` (every coefficient 0), with
    /// `harmonics` terms per joint.
    pub fn at_rest(offset: Vec<f64>, harmonics: usize, period: f64) -> Self {
        let n = offset.len();
        Self {
            period,
            offset,
            a: vec![vec![0.0; harmonics]; n],
            b: vec![vec![0.0; harmonics]; n],
        }
    }

    /// A random series (coefficients uniform in [-1, 1] from `seed`), each
    /// joint's scaled so that its position stays within `amplitude[i]` of
    /// `offset[i]` (the bound of [`Fourier::bounds`] equals it).
    pub fn random(
        offset: Vec<f64>,
        amplitude: &[f64],
        harmonics: usize,
        period: f64,
        seed: u64,
    ) -> Self {
        let mut rng = dhgen_runtime::SplitMix64::new(seed);
        let mut f = Self::at_rest(offset, harmonics, period);
        for i in 0..f.joints() {
            for l in 0..harmonics {
                f.a[i][l] = 2.0 * rng.unit() - 1.0;
                f.b[i][l] = 2.0 * rng.unit() - 1.0;
            }
        }
        let bounds = f.bounds();
        for (i, b) in bounds.iter().enumerate() {
            let s = if b[0] > 0.0 { amplitude[i] / b[0] } else { 0.0 };
            f.a[i]
                .iter_mut()
                .chain(f.b[i].iter_mut())
                .for_each(|x| *x *= s);
        }
        f
    }

    /// Reads a series from JSON, checked: positive finite period, finite
    /// coefficients, one offset and the same number of harmonics per joint,
    /// `joints` joints.
    pub fn from_json(text: &str, joints: usize) -> Result<Self, String> {
        let f: Self = serde_json::from_str(text).map_err(|e| e.to_string())?;
        if !(f.period > 0.0 && f.period.is_finite()) {
            return Err(format!("period {}: must be positive and finite", f.period));
        }
        if f.offset.len() != joints || f.a.len() != joints || f.b.len() != joints {
            return Err(format!(
                "{} offsets, {} and {} coefficient rows for a {joints}-joint robot",
                f.offset.len(),
                f.a.len(),
                f.b.len()
            ));
        }
        let l = f.harmonics();
        if f.a.iter().chain(&f.b).any(|r| r.len() != l) {
            return Err("every joint needs the same number of harmonics in `a` and `b`".into());
        }
        if f.offset
            .iter()
            .chain(f.a.iter().flatten())
            .chain(f.b.iter().flatten())
            .any(|x| !x.is_finite())
        {
            return Err("coefficients and offsets must be finite".into());
        }
        Ok(f)
    }

    /// The series as JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain numbers serialise")
    }

    /// The number of joints.
    pub fn joints(&self) -> usize {
        self.offset.len()
    }

    /// The number of harmonics.
    pub fn harmonics(&self) -> usize {
        self.a.first().map_or(0, Vec::len)
    }

    /// The fundamental angular frequency `w_f = 2 pi / T`.
    pub fn omega(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.period
    }

    /// q, q', q'' at time `t` (s).
    pub fn state(&self, t: f64) -> State {
        let n = self.joints();
        let wf = self.omega();
        let mut s = State {
            q: self.offset.clone(),
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
        };
        for l in 1..=self.harmonics() {
            let w = wf * l as f64;
            let (sn, cs) = (w * t).sin_cos();
            for i in 0..n {
                let (a, b) = (self.a[i][l - 1], self.b[i][l - 1]);
                s.q[i] += (a * sn - b * cs) / w;
                s.qd[i] += a * cs + b * sn;
                s.qdd[i] += w * (b * cs - a * sn);
            }
        }
        s
    }

    /// The largest `|q'|` and `|q''|` each joint can reach over a period
    /// (bounds: the sums of the harmonics' amplitudes), and the range of
    /// `q` (`offset` +- the sum of the position amplitudes).
    pub fn bounds(&self) -> Vec<[f64; 3]> {
        let wf = self.omega();
        (0..self.joints())
            .map(|i| {
                let mut b = [0.0; 3];
                for l in 1..=self.harmonics() {
                    let w = wf * l as f64;
                    let amp = self.a[i][l - 1].hypot(self.b[i][l - 1]);
                    b[0] += amp / w;
                    b[1] += amp;
                    b[2] += amp * w;
                }
                b
            })
            .collect()
    }
}

/// A [`Fourier`] series as a reference trajectory for `N` joints (for the
/// simulator's controllers).
#[derive(Clone, Debug, PartialEq)]
pub struct FourierTrajectory<const N: usize>(pub Fourier);

impl<const N: usize> Trajectory<N> for FourierTrajectory<N> {
    fn at(&self, t: f64) -> Reference<N> {
        let s = self.0.state(t);
        let v = |x: &[f64]| SVector::<f64, N>::from_fn(|i, _| x.get(i).copied().unwrap_or(0.0));
        Reference {
            q: v(&s.q),
            qd: v(&s.qd),
            qdd: v(&s.qdd),
        }
    }
}
