//! dhgen-identification: a robot's inertial and friction parameters from its
//! measured motion, with the regressor dhgen generates.
//!
//! The pipeline of the field (Swevers et al. 1997; Gautier & Khalil's base
//! parameters; Khalil & Dombre, *Modeling, Identification and Control of
//! Robots*, ch. 12-14):
//!
//! - [`fourier`]: the excitation trajectory, a finite Fourier series per
//!   joint, and [`excite`]: its coefficients optimised for the conditioning
//!   of the base regressor within the joint limits;
//! - [`record`]: the simulator's recording mode (the plant with friction and
//!   payload tracks the excitation; q quantised like an encoder, tau with
//!   noise), writing the CSV format [`data`] reads;
//! - [`data`]: the measured CSV (`t, q1..qN, tau1..tauN`, optionally
//!   `qd1..qdN`, `qdd1..qddN`), checked row by row;
//! - [`filter`]: zero-phase Butterworth filtering, differentiation and
//!   decimation of the measurements;
//! - [`estimate`]: the stacked base regressor (the observation matrix),
//!   ordinary and weighted least squares, standard deviations from the
//!   covariance, and the parameters the data cannot identify;
//! - [`consistent`]: the full standard parameters with every link's
//!   pseudo-inertia positive semi-definite, closest to the data and, where
//!   the data say nothing, to the prior.
//!
//! The base parameters are the ones the code generator finds
//! (`dhgen_codegen::base_params`); the regressor is the robot's
//! (`dhgen_runtime::Dynamics`: generated code for a compiled-in robot, the
//! reference model otherwise).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod consistent;
pub mod data;
pub mod estimate;
pub mod excite;
pub mod filter;
pub mod fourier;
pub mod record;

pub use data::{DataError, Recording};
pub use estimate::{Estimate, Method};
pub use fourier::Fourier;
