//! The parameter estimate shared by both adaptive laws, and its update:
//! `nu^ += dt * (Gamma * g - sigma * Gamma * (nu^ - nu_0))`, where `g` is the
//! law's gradient (`R^T D^-1 B^T P E` for Craig-Hsu-Sastry, `-Y^T s` for
//! Slotine-Li), integrated by explicit Euler over the control period.
//!
//! Against drift: a dead zone (no update while the tracking error is below a
//! threshold) and sigma-modification (a leak towards the nominal values).
//! Projection keeps the estimate physical: masses are clamped at 0, and an
//! update after which D^(q) is not positive definite is rejected (counted in
//! `rejected`).

use nalgebra::SVector;

use crate::robot::JointParams;

/// Parameter index of the mass in a joint's block.
pub const MASS: usize = 9;

/// Which standard parameters adapt.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParameterSet {
    /// All 13 N parameters.
    All,
    /// The 10 rigid-body parameters of the last link (where a payload sits).
    LastLink,
    /// The mass and first moments of the last link (4 parameters): what a
    /// point payload changes first; its tensor terms are left nominal.
    LastLinkMass,
}

/// A parameter estimate and how it adapts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Adaptation<const N: usize> {
    /// The current estimate nu^.
    pub estimate: [JointParams; N],
    /// The starting (nominal) values nu_0.
    pub nominal: [JointParams; N],
    /// Diagonal adaptation gain per parameter; 0 freezes a parameter.
    pub gamma: [JointParams; N],
    /// Sigma-modification leak rate (1/s); 0 disables it.
    pub sigma: f64,
    /// No update while the tracking-error norm is below this; 0 disables it.
    pub dead_zone: f64,
    /// Updates rejected by the projection so far.
    pub rejected: usize,
    /// Payload form: the estimate is `nominal + theta * direction` on the last
    /// link, with one adapted scalar `theta` (kg) and `gamma[N-1][MASS]` its gain.
    pub payload_direction: Option<JointParams>,
    /// The payload mass estimate theta (payload form only).
    pub theta: f64,
}

impl<const N: usize> Adaptation<N> {
    /// Starts at `nominal`, adapting `set` with gain `gamma` scaled per
    /// parameter kind so that one gain fits all units: `(m L^2)^2` for
    /// inertias, rotor inertia and friction, `(m L)^2` for first moments,
    /// `m^2` for masses, with `m` and `L` a characteristic mass and length
    /// (e.g. the rated payload and the tool's distance from the last joint).
    pub fn new(
        nominal: [JointParams; N],
        set: ParameterSet,
        gamma: f64,
        mass: f64,
        length: f64,
    ) -> Self {
        let scale = |k: usize| match k {
            0..=5 | 10..=12 => (mass * length * length) * (mass * length * length),
            6..=8 => (mass * length) * (mass * length),
            _ => mass * mass,
        };
        let gamma = core::array::from_fn(|j| {
            core::array::from_fn(|k| {
                let on = match set {
                    ParameterSet::All => true,
                    ParameterSet::LastLink => j + 1 == N && k < 10,
                    ParameterSet::LastLinkMass => j + 1 == N && (6..10).contains(&k),
                };
                if on { gamma * scale(k) } else { 0.0 }
            })
        });
        Self {
            estimate: nominal,
            nominal,
            gamma,
            sigma: 0.0,
            dead_zone: 0.0,
            rejected: 0,
            payload_direction: None,
            theta: 0.0,
        }
    }

    /// The base-parameter form: only the standard parameters that carry the
    /// base parameters adapt (flat indices `13 j + k`, e.g. the generated
    /// `BASE_PARAM_INDICES`). With `nu^ = nu_0 + E_b dbeta`, `Y nu^ = Y nu_0 +
    /// Y_b dbeta`: the law adapts exactly the identifiable combinations and
    /// nothing drifts along the unidentifiable ones. Gains scale as in [`Self::new`].
    pub fn base(
        nominal: [JointParams; N],
        indices: &[usize],
        gamma: f64,
        mass: f64,
        length: f64,
    ) -> Self {
        let mut a = Self::new(nominal, ParameterSet::All, gamma, mass, length);
        for j in 0..N {
            for k in 0..13 {
                if !indices.contains(&dhgen_kernels::params::flat_index(j, k)) {
                    a.gamma[j][k] = 0.0;
                }
            }
        }
        a
    }

    /// The payload form: one unknown, the mass `theta` of a payload whose
    /// effect on the last link's parameters per kilogram is `direction` (the
    /// parallel-axis terms of a 1 kg point mass, see `sim::add_payload`).
    /// Linear in theta and physical for every theta >= 0; `gamma` in kg^2
    /// per unit of the law's gradient.
    pub fn payload(nominal: [JointParams; N], direction: JointParams, gamma: f64) -> Self {
        let mut a = Self::new(nominal, ParameterSet::LastLink, 0.0, 0.0, 0.0);
        if N > 0 {
            a.gamma[N - 1][MASS] = gamma;
        }
        a.payload_direction = Some(direction);
        a
    }

    /// Applies one update with gradient `gradient[j][k]` over `dt`;
    /// `admissible` says whether a candidate keeps D^ positive definite.
    pub fn update(
        &mut self,
        gradient: &[JointParams; N],
        dt: f64,
        error_norm: f64,
        admissible: impl Fn(&[JointParams; N]) -> bool,
    ) {
        if error_norm < self.dead_zone || dt.is_nan() || dt <= 0.0 {
            return;
        }
        if let Some(phi) = self.payload_direction.filter(|_| N > 0) {
            // theta' = gamma (phi . g_last) - sigma gamma theta, projected on theta >= 0
            // (exact in one dimension, so V stays non-increasing).
            let g = self.gamma[N - 1][MASS];
            let along: f64 = phi.iter().zip(&gradient[N - 1]).map(|(a, b)| a * b).sum();
            let theta = (self.theta + dt * g * (along - self.sigma * self.theta)).max(0.0);
            let mut next = self.estimate;
            for k in 0..13 {
                next[N - 1][k] = self.nominal[N - 1][k] + theta * phi[k];
            }
            if theta.is_finite() && admissible(&next) {
                self.theta = theta;
                self.estimate = next;
            } else {
                self.rejected += 1;
            }
            return;
        }
        let mut next = self.estimate;
        for j in 0..N {
            for k in 0..13 {
                let g = self.gamma[j][k];
                if g == 0.0 {
                    continue;
                }
                let leak = self.sigma * (self.estimate[j][k] - self.nominal[j][k]);
                next[j][k] += dt * g * (gradient[j][k] - leak);
            }
            next[j][MASS] = next[j][MASS].max(0.0);
        }
        let finite = next.iter().flatten().all(|x| x.is_finite());
        if finite && admissible(&next) {
            self.estimate = next;
        } else {
            self.rejected += 1;
        }
    }

    /// `Y^T w` for a regressor `y[i][j][k]` and a row weight `w`.
    pub fn project_regressor(y: &[[JointParams; N]; N], w: &SVector<f64, N>) -> [JointParams; N] {
        core::array::from_fn(|j| core::array::from_fn(|k| (0..N).map(|i| y[i][j][k] * w[i]).sum()))
    }

    /// Estimated payload: last link's estimated mass minus its nominal mass;
    /// `None` when that mass does not adapt (e.g. the base-parameter form,
    /// where it is grouped into other parameters and not identifiable alone).
    pub fn payload_estimate(&self) -> Option<f64> {
        if N == 0 || self.gamma[N - 1][MASS] == 0.0 {
            return None;
        }
        Some(self.estimate[N - 1][MASS] - self.nominal[N - 1][MASS])
    }

    /// `nu~^T Gamma^-1 nu~` over the adapted parameters, for `truth`; in the
    /// payload form `(theta_true - theta)^2 / gamma`, theta_true read off the
    /// mass difference of the last link.
    pub fn parameter_energy(&self, truth: &[JointParams; N]) -> f64 {
        if let (Some(_), true) = (self.payload_direction, N > 0) {
            let d = truth[N - 1][MASS] - self.nominal[N - 1][MASS] - self.theta;
            return d * d / self.gamma[N - 1][MASS];
        }
        let mut v = 0.0;
        for ((t, e), g) in truth
            .iter()
            .flatten()
            .zip(self.estimate.iter().flatten())
            .zip(self.gamma.iter().flatten())
        {
            if *g > 0.0 {
                v += (t - e) * (t - e) / g;
            }
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_gradient() -> [JointParams; 2] {
        let mut g = [[0.0; 13]; 2];
        g[1][MASS] = 1.0;
        g
    }

    #[test]
    fn update_integrates_the_gradient_on_the_adapted_set_only() {
        let mut a = Adaptation::<2>::new([[1.0; 13]; 2], ParameterSet::LastLink, 2.0, 1.0, 1.0);
        let mut g = unit_gradient();
        g[0][MASS] = 1.0; // joint 1 is not adapted
        a.update(&g, 0.5, 1.0, |_| true);
        assert_eq!(a.estimate[1][MASS], 1.0 + 0.5 * 2.0);
        assert_eq!(a.estimate[0][MASS], 1.0);
        assert_eq!(a.payload_estimate(), Some(1.0));
    }

    #[test]
    fn base_form_adapts_only_the_given_columns() {
        let a = Adaptation::<2>::base([[1.0; 13]; 2], &[0, 14, 22], 1.0, 1.0, 1.0);
        let on: Vec<usize> = (0..26).filter(|&k| a.gamma[k / 13][k % 13] > 0.0).collect();
        assert_eq!(on, vec![0, 14, 22]);
        assert_eq!(a.payload_estimate(), Some(0.0)); // 22 = 13 + MASS: the last mass adapts
        let b = Adaptation::<2>::base([[1.0; 13]; 2], &[0, 14], 1.0, 1.0, 1.0);
        assert_eq!(b.payload_estimate(), None);
    }

    #[test]
    fn dead_zone_stops_adaptation_for_small_errors() {
        let mut a = Adaptation::<2>::new([[1.0; 13]; 2], ParameterSet::LastLink, 1.0, 1.0, 1.0);
        a.dead_zone = 0.1;
        a.update(&unit_gradient(), 1.0, 0.05, |_| true);
        assert_eq!(a.estimate, a.nominal);
        a.update(&unit_gradient(), 1.0, 0.2, |_| true);
        assert_ne!(a.estimate, a.nominal);
    }

    #[test]
    fn sigma_modification_leaks_towards_the_nominal_values() {
        let mut a = Adaptation::<2>::new([[1.0; 13]; 2], ParameterSet::LastLink, 1.0, 1.0, 1.0);
        a.sigma = 0.5;
        a.estimate[1][MASS] = 3.0;
        // No gradient: d/dt m = -sigma gamma (m - m0) = -1 per second.
        a.update(&[[0.0; 13]; 2], 0.1, 1.0, |_| true);
        assert!((a.estimate[1][MASS] - 2.9).abs() < 1e-12);
    }

    #[test]
    fn projection_keeps_masses_non_negative_and_rejects_inadmissible_steps() {
        let mut a = Adaptation::<2>::new([[1.0; 13]; 2], ParameterSet::LastLink, 1.0, 1.0, 1.0);
        let mut g = unit_gradient();
        g[1][MASS] = -10.0;
        a.update(&g, 1.0, 1.0, |_| true);
        assert_eq!(a.estimate[1][MASS], 0.0);
        let before = a.estimate;
        a.update(&unit_gradient(), 1.0, 1.0, |_| false);
        assert_eq!((a.estimate, a.rejected), (before, 1));
        let mut nan = unit_gradient();
        nan[1][0] = f64::NAN;
        a.update(&nan, 1.0, 1.0, |_| true);
        assert_eq!((a.estimate, a.rejected), (before, 2));
    }

    #[test]
    fn payload_form_moves_along_its_direction_and_stays_non_negative() {
        let mut phi = [0.0; 13];
        phi[MASS] = 1.0;
        phi[8] = 0.5; // MZ: the payload sits 0.5 m along z
        let mut a = Adaptation::<2>::payload([[1.0; 13]; 2], phi, 4.0);
        let mut g = [[0.0; 13]; 2];
        g[1][MASS] = 1.0;
        g[1][8] = 2.0; // phi . g = 1 + 1 = 2
        a.update(&g, 0.25, 1.0, |_| true);
        assert!((a.theta - 2.0).abs() < 1e-12);
        assert!((a.estimate[1][8] - (1.0 + 2.0 * 0.5)).abs() < 1e-12);
        assert!((a.payload_estimate().unwrap() - 2.0).abs() < 1e-12);
        g[1][MASS] = -100.0;
        a.update(&g, 1.0, 1.0, |_| true);
        assert_eq!(a.theta, 0.0);
        assert_eq!(a.estimate, a.nominal);
    }
}
