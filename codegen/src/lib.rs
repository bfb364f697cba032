//! dhgen-codegen: turns a robot's Denavit-Hartenberg description (YAML) into
//! specialised, fully expanded Rust.
//!
//! The flow is one way: [`description`] (parsed, validated, SI) ->
//! [`model::derive`] (kinematics, dynamics, base parameters and the IK plan
//! on one [`sym`] graph, each algorithm in its module) -> [`render::render`]
//! (Rust text, through [`emit`]) -> the [`Builder`] writes it from a build
//! script.
//!
//! ```no_run
//! // build.rs
//! dhgen_codegen::Builder::new()
//!     .robot("robots/excavator5.yaml")
//!     .generate()
//!     .expect("robot description");
//! ```

#![warn(missing_docs)]

pub mod analysis;
pub mod base_params;
pub mod builder;
pub mod christoffel;
pub mod chunk;
pub mod crba;
pub mod decomposition;
pub mod derivatives;
pub mod description;
pub mod diagnostic;
pub mod dynamics;
pub mod emit;
pub mod ik;
pub mod kinematics;
pub mod lagrange_euler;
pub mod ldlt;
pub mod link;
pub mod model;
pub mod params;
pub mod poe;
pub mod regressor;
pub mod render;
pub mod rnea;
pub mod rnea_derivatives;
pub mod rustc;
pub mod sym;
pub mod yaml;

pub use builder::{Builder, Error, Generated, emit_derived, emit_loaded};
pub use description::{Loaded, Robot, load, parse};
pub use diagnostic::{Diagnostic, LoadError, Severity};
pub use emit::EmitOptions;
pub use model::{Model, derive};
pub use render::{Module, render};
