//! dhgen-codegen: turns a robot's Denavit-Hartenberg description (YAML) into
//! specialised, fully expanded Rust.
//!
//! The flow is one way: [`description`] (parsed, validated, SI) ->
//! [`sym`] graph built by [`kinematics`] -> [`emit`] / [`module`] -> source
//! text, written by the [`Builder`] from a build script.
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
pub mod crba;
pub mod description;
pub mod diagnostic;
pub mod dynamics;
pub mod emit;
pub mod ik;
pub mod kinematics;
pub mod lagrange_euler;
pub mod module;
pub mod sym;

pub use builder::{Builder, Error, Generated, emit_loaded};
pub use description::{Loaded, Robot, load, parse};
pub use diagnostic::{Diagnostic, LoadError, Severity};
pub use emit::EmitOptions;
