//! Computed torque with a fixed model:
//! `tau = D^(q) (q''_d + Kv e' + Kp e) + C^ q' + G^ + F^` (the paper's 3-3
//! with the nominal parameters), one inverse-dynamics call.
//!
//! The model can instead be evaluated at the desired state (`q_d`, `q'_d`;
//! Khalil & Dombre, *Modeling, Identification and Control of Robots*, 14.3).
//! That is the loop of identification experiments: compensating strong
//! viscous friction with a velocity sampled once a period and held makes a
//! sampled loop ring near the Nyquist frequency, and Coulomb compensation on
//! a measured velocity near zero makes it chatter; neither belongs in data
//! meant to reveal the plant.

use nalgebra::SVector;

use super::{Controller, Gains, Measurement};
use crate::robot::{Dynamics, JointParams};
use crate::trajectory::Reference;

/// Where the model of [`ComputedTorque`] is evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ModelState {
    /// At the measured `q`, `q'` (the paper's law).
    #[default]
    Measured,
    /// At the reference `q_d`, `q'_d`.
    Reference,
}

/// Computed torque; exact tracking when `params` are the plant's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComputedTorque<const N: usize> {
    /// Outer-loop gains.
    pub gains: Gains<N>,
    /// The model parameters.
    pub params: [JointParams; N],
    /// Where the model is evaluated.
    pub state: ModelState,
}

/// `q''_d + Kv e' + Kp e`.
pub(super) fn outer_loop<const N: usize>(
    gains: &Gains<N>,
    m: &Measurement<N>,
    r: &Reference<N>,
) -> SVector<f64, N> {
    r.qdd + gains.kv.component_mul(&(r.qd - m.qd)) + gains.kp.component_mul(&(r.q - m.q))
}

impl<const N: usize, R: Dynamics<N>> Controller<N, R> for ComputedTorque<N> {
    fn name(&self) -> &'static str {
        "ct"
    }
    fn step(
        &mut self,
        robot: &R,
        _t: f64,
        _dt: f64,
        m: &Measurement<N>,
        r: &Reference<N>,
    ) -> SVector<f64, N> {
        let u = outer_loop(&self.gains, m, r);
        let (q, qd) = match self.state {
            ModelState::Measured => (&m.q, &m.qd),
            ModelState::Reference => (&r.q, &r.qd),
        };
        robot.inverse_dynamics(q, qd, &u, &self.params)
    }
}
