//! dhgen-runtime: what generated robot code plugs into.
//!
//! - [`Robot`]: the trait every generated robot type implements;
//! - [`reference`], [`dynamics`], [`ReferenceRobot`]: a plain numerical DH
//!   model, the baseline for tests and benchmarks and the fallback for robots
//!   that were not compiled in;
//! - [`control`]: PD, computed torque, adaptive computed torque, Slotine-Li;
//! - [`sim`]: the plant (true parameters plus payload), RK4, the closed loop;
//! - [`trajectory`]: sinusoids and quintic moves.
//!
//! The crate is `no_std` without its default `std` feature and allocates nothing.
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod control;
pub mod dynamics;
pub mod ik;
pub mod reference;
pub mod reference_robot;
pub mod robot;
pub mod sim;
pub mod trajectory;

pub use dhgen_kernels;
pub use dhgen_kernels::SplitMix64;
pub use nalgebra;
pub use reference::{DhChain, DhRow};
pub use reference_robot::ReferenceRobot;
pub use robot::{ClosedFormIk, Dynamics, JointParams, Robot};
