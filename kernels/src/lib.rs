//! dhgen-kernels: the code that dhgen's generated robot modules and its
//! runtime share, written and tested once.
//!
//! - [`sin_cos`]: the batched sine and cosine every generated function takes
//!   its joints' trigonometry from;
//! - closed-form inverse kinematics: [`ur`] (the UR family and the
//!   five-joint excavator arm), [`wrist`] (spherical wrists on PUMA- and
//!   Stanford-type arms), [`planar`] (2R and 3R), built on [`rotations`];
//!   [`two_joint`] (any two-joint chain, placing the tool origin);
//!   [`pieper`] (any six-joint chain with three consecutive axes meeting in
//!   a point, in product-of-exponentials form), built on the Paden-Kahan
//!   [`subproblems`]; [`free_joint`] (seven-joint arms with one joint held);
//!   [`three_parallel`] (six joints with three consecutive parallel axes);
//!   [`polish`] (Newton refinement) and [`calibrated`] (calibrated arms:
//!   the nominal closed form polished, the general solver where in doubt);
//!   [`raghavan_roth`] (the general six-joint arm, every real solution),
//!   with the small dense linear algebra of [`dense`];
//!   each
//!   returning a [`solutions::IkSolutionSet`], configured by the constant
//!   tables of [`tables`];
//! - [`numeric_ik`]: Levenberg-Marquardt on any robot's fk and Jacobian;
//! - [`dh`] and [`params`]: the DH row and the layout of the standard
//!   inertial parameters, the vocabulary every part of dhgen shares;
//! - [`rng`]: the project's one pseudo-random generator.
//!
//! `no_std`, no dependencies, no allocation. The few library functions the
//! kernels need (square root, sine, cosine, atan2) come from the caller
//! through the [`Math`] trait. The entry points are `#[inline(always)]`, so a
//! generated module's constants fold into the code that calls them.
//!
//! A module emitted *standalone* carries this crate's source instead of
//! depending on it: [`SOURCES`] holds every module's text, read from the
//! files this crate is compiled from.
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod calibrated;
pub mod dense;
pub mod dh;
pub mod free_joint;
pub mod math;
pub mod numeric_ik;
pub mod params;
pub mod pieper;
pub mod planar;
pub mod polish;
pub mod polynomial;
pub mod quartic;
pub mod raghavan_roth;
pub mod rng;
pub mod rotations;
pub mod sin_cos;
pub mod solutions;
pub mod subproblems;
pub mod tables;
pub mod three_parallel;
pub mod two_joint;
pub mod ur;
pub mod wrist;

pub use dh::DhRow;
pub use math::Math;
pub use numeric_ik::{IkError, ik_is_rigid, ik_solve};
pub use params::{JointParams, PARAMS_PER_JOINT};
pub use rng::SplitMix64;
pub use solutions::{IkBranch, IkSolutionSet, MAX_IK_SOLUTIONS};
pub use tables::{
    IkChain, IkFrame, IkFreeTable, IkGeneralTable, IkParallelTable, IkPieperTable, IkPlanarTable,
    IkPosition, IkTwoTable, IkUrTable, IkWristTable,
};

/// The source text of every module of this crate, `(name, text)`, exactly as
/// compiled here. Each refers to its siblings through `super::`, so the set
/// pasted as `mod kernels { pub mod name { text } ... }` compiles as it does
/// here.
pub const SOURCES: [(&str, &str); 23] = [
    ("calibrated", include_str!("calibrated.rs")),
    ("dense", include_str!("dense.rs")),
    ("dh", include_str!("dh.rs")),
    ("free_joint", include_str!("free_joint.rs")),
    ("math", include_str!("math.rs")),
    ("numeric_ik", include_str!("numeric_ik.rs")),
    ("params", include_str!("params.rs")),
    ("pieper", include_str!("pieper.rs")),
    ("planar", include_str!("planar.rs")),
    ("polish", include_str!("polish.rs")),
    ("polynomial", include_str!("polynomial.rs")),
    ("quartic", include_str!("quartic.rs")),
    ("raghavan_roth", include_str!("raghavan_roth.rs")),
    ("rng", include_str!("rng.rs")),
    ("rotations", include_str!("rotations.rs")),
    ("sin_cos", include_str!("sin_cos.rs")),
    ("solutions", include_str!("solutions.rs")),
    ("subproblems", include_str!("subproblems.rs")),
    ("tables", include_str!("tables.rs")),
    ("three_parallel", include_str!("three_parallel.rs")),
    ("two_joint", include_str!("two_joint.rs")),
    ("ur", include_str!("ur.rs")),
    ("wrist", include_str!("wrist.rs")),
];

#[cfg(test)]
mod tests;
