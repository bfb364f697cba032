//! Joint-space controllers over any [`Dynamics`] robot: one `step` per
//! control period, no allocation, `no_std`.
//!
//! - [`PdGravity`]: PD with gravity compensation (baseline);
//! - [`ComputedTorque`]: computed torque with a fixed (nominal) model,
//!   evaluated on the measured state or on the reference;
//! - [`AdaptiveComputedTorque`]: Craig, Hsu & Sastry's adaptive computed
//!   torque, the seed paper's law (3-3, 3-17 with the sign corrected);
//! - [`SlotineLi`]: Slotine & Li's adaptive law (no q'' needed);
//! - [`RecursiveLeastSquares`]: online identification of the base
//!   parameters, with forgetting.
//!
//! Errors follow the paper: `e = q_d - q`.

mod adaptation;
mod adaptive;
mod computed_torque;
mod lyapunov;
mod pd;
mod rls;
mod slotine_li;

pub use adaptation::{Adaptation, ParameterSet};
pub use adaptive::{AccelerationSource, AdaptiveComputedTorque};
pub use computed_torque::{ComputedTorque, ModelState};
pub use lyapunov::{LyapunovBlock, lyapunov_2x2};
pub use pd::PdGravity;
pub use rls::RecursiveLeastSquares;
pub use slotine_li::SlotineLi;

use nalgebra::SVector;

use crate::robot::Dynamics;
use crate::trajectory::Reference;

/// What the controller is told about the plant at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement<const N: usize> {
    /// Joint positions.
    pub q: SVector<f64, N>,
    /// Joint velocities.
    pub qd: SVector<f64, N>,
    /// The joint accelerations at the previous control instant (under the
    /// torque applied then), where the plant provides them: the acceleration
    /// of the current instant depends on the torque not yet chosen.
    pub qdd_previous: Option<SVector<f64, N>>,
}

/// A joint-space controller.
pub trait Controller<const N: usize, R: Dynamics<N>> {
    /// A short name (`pd`, `ct`, `adaptive`, `slotine-li`).
    fn name(&self) -> &'static str;
    /// The torque for this control period (before saturation); `dt` is the
    /// control period, over which adaptive laws integrate their update.
    fn step(
        &mut self,
        robot: &R,
        t: f64,
        dt: f64,
        m: &Measurement<N>,
        r: &Reference<N>,
    ) -> SVector<f64, N>;
    /// The estimated payload mass (kg), for controllers that estimate one.
    fn payload_estimate(&self) -> Option<f64> {
        None
    }
}

/// Diagonal gains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains<const N: usize> {
    /// Position gain (Kp).
    pub kp: SVector<f64, N>,
    /// Velocity gain (Kv).
    pub kv: SVector<f64, N>,
}

impl<const N: usize> Gains<N> {
    /// Critically damped error dynamics `e'' + 2 w e' + w^2 e = 0` on every joint.
    pub fn critically_damped(omega: f64) -> Self {
        Self {
            kp: SVector::repeat(omega * omega),
            kv: SVector::repeat(2.0 * omega),
        }
    }
}

/// Clamps `tau` to `±limits`; the flag says whether any joint was clamped.
/// A non-finite torque becomes 0 and counts as saturated.
pub fn saturate<const N: usize>(
    tau: &SVector<f64, N>,
    limits: &[f64; N],
) -> (SVector<f64, N>, bool) {
    let mut out = *tau;
    let mut hit = false;
    for i in 0..N {
        if !out[i].is_finite() {
            out[i] = 0.0;
            hit = true;
        } else if out[i].abs() > limits[i] {
            out[i] = limits[i].copysign(out[i]);
            hit = true;
        }
    }
    (out, hit)
}
