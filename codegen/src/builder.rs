//! The build.rs API, in the style of prost-build:
//! `dhgen_codegen::Builder::new().robot("robots/x.yaml").generate()?` writes
//! `OUT_DIR/x.rs` and tells cargo to rerun when the description changes.

use std::path::{Path, PathBuf};

use crate::description::{self, Loaded};
use crate::diagnostic::LoadError;
use crate::emit::EmitOptions;
use crate::model;
use crate::render::{self, Module, Origin};

/// Why generation failed. Its `Debug` form is its `Display` form (the
/// rendered, located messages), so a build script's
/// `main() -> Result<(), Box<dyn Error>>` shows them as they are.
#[derive(thiserror::Error)]
pub enum Error {
    /// A description was unreadable or invalid; displays like `dhgen check`.
    #[error("{0}")]
    Robot(#[from] LoadError),
    /// Neither `out_dir` was set nor `OUT_DIR` is in the environment.
    #[error("no output directory: call `out_dir(..)` or run from a build script (OUT_DIR unset)")]
    NoOutDir,
    /// Writing the output failed.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file that could not be written.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl std::fmt::Debug for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self, f)
    }
}

/// Generates Rust modules from robot descriptions.
#[derive(Clone, Debug, Default)]
pub struct Builder {
    robots: Vec<PathBuf>,
    out_dir: Option<PathBuf>,
    options: EmitOptions,
    quiet: bool,
}

/// What one generated robot produced.
#[derive(Clone, Debug)]
pub struct Generated {
    /// The description, checked.
    pub loaded: Loaded,
    /// The emitted module.
    pub module: Module,
    /// Where it was written.
    pub path: PathBuf,
}

impl Builder {
    /// A builder with no robots, std output, `OUT_DIR` as destination.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a robot description file.
    pub fn robot(mut self, path: impl AsRef<Path>) -> Self {
        self.robots.push(path.as_ref().to_path_buf());
        self
    }

    /// Writes into `dir` instead of `OUT_DIR`.
    pub fn out_dir(mut self, dir: impl AsRef<Path>) -> Self {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// Emits `libm` trigonometry for `#![no_std]` crates.
    pub fn no_std(mut self, yes: bool) -> Self {
        self.options.no_std = yes;
        self
    }

    /// One library `sin_cos` call per joint angle instead of the batched,
    /// vectorised `sin_cos_joints` (which agrees with the library to 2.3e-16).
    pub fn library_trig(mut self, yes: bool) -> Self {
        self.options.library_trig = yes;
        self
    }

    /// Holds this joint (0-based) in a seven-joint arm's closed form
    /// (`ik_free`) instead of the one chosen automatically.
    pub fn free_joint(mut self, joint: usize) -> Self {
        self.options.free_joint = Some(joint);
        self
    }

    /// Leaves out `coriolis_matrix`, `regressor_slotine_li` and the
    /// derivatives with `mass_matrix_inverse`, the largest functions (most
    /// of the release build time of a module; the adaptive controllers of
    /// the runtime need the first two, the rest of the runtime none).
    pub fn lean(mut self, yes: bool) -> Self {
        self.options.lean = yes;
        self
    }

    /// Fused multiply-adds (`f64::mul_add`, `libm::fma` with `no_std`) for
    /// targets with hardware FMA; see [`EmitOptions::fma`].
    pub fn fma(mut self, yes: bool) -> Self {
        self.options.fma = yes;
        self
    }

    /// In a build script: fused multiply-adds (`fma(true)`) exactly when the
    /// target being compiled for has them in hardware, as cargo tells a build
    /// script (`CARGO_CFG_TARGET_FEATURE` lists `fma`, as with `-C
    /// target-cpu=native` on a recent x86-64; `CARGO_CFG_TARGET_ARCH` is
    /// `aarch64`, where they are part of the base instruction set). Outside a
    /// build script (neither variable set) the option is left as it is.
    pub fn fma_for_target(self) -> Self {
        let arch = std::env::var("CARGO_CFG_TARGET_ARCH").ok();
        let features = std::env::var("CARGO_CFG_TARGET_FEATURE").ok();
        match hardware_fma(arch.as_deref(), features.as_deref()) {
            Some(yes) => self.fma(yes),
            None => self,
        }
    }

    /// Carries the kernels' source in each module instead of calling the
    /// `dhgen-kernels` crate: a module that needs nothing but `core` (and
    /// `libm` with `no_std`). Without it, the crate that includes the module
    /// depends on `dhgen-kernels` (same version as this crate).
    pub fn standalone(mut self, yes: bool) -> Self {
        self.options.standalone = yes;
        self
    }

    /// Does not print `cargo:` directives (for use outside build scripts).
    pub fn quiet(mut self, yes: bool) -> Self {
        self.quiet = yes;
        self
    }

    /// Generates every robot: `OUT_DIR/<name>.rs` each; warnings go to cargo.
    pub fn generate(&self) -> Result<Vec<Generated>, Error> {
        let out_dir = match &self.out_dir {
            Some(d) => d.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(Error::NoOutDir)?,
        };
        let mut done: Vec<Generated> = Vec::with_capacity(self.robots.len());
        for path in &self.robots {
            if !self.quiet {
                println!("cargo:rerun-if-changed={}", path.display());
            }
            let loaded = description::load(path)?;
            clash(&loaded, &done)?;
            if !self.quiet {
                // One line each, with the location cargo shows beside it.
                for w in &loaded.warnings {
                    println!(
                        "cargo:warning={}:{}:{}: {}",
                        path.display(),
                        w.line,
                        w.column,
                        w.message
                    );
                }
            }
            let module = emit_loaded(&loaded, self.options);
            let target = out_dir.join(format!("{}.rs", loaded.robot.name));
            std::fs::write(&target, &module.source).map_err(|source| Error::Write {
                path: target.clone(),
                source,
            })?;
            done.push(Generated {
                loaded,
                module,
                path: target,
            });
        }
        Ok(done)
    }
}

/// A located error when `loaded` would overwrite an earlier robot's module
/// (the same `name`: one `OUT_DIR/<name>.rs`) or share its type name
/// (`a_b` and `ab_` are both `AB`; the name rule keeps most such pairs out).
fn clash(loaded: &Loaded, earlier: &[Generated]) -> Result<(), LoadError> {
    let (name, ty) = (&loaded.robot.name, loaded.robot.type_name());
    let Some(other) = earlier
        .iter()
        .find(|g| g.loaded.robot.name == *name || g.loaded.robot.type_name() == ty)
    else {
        return Ok(());
    };
    let message = if other.loaded.robot.name == *name {
        format!(
            "robot name `{name}` is already used by {} (both would be written to {name}.rs)",
            other.loaded.path.display()
        )
    } else {
        format!(
            "robot `{name}` has the type name `{ty}` of robot `{}` in {}",
            other.loaded.robot.name,
            other.loaded.path.display()
        )
    };
    Err(LoadError {
        path: loaded.path.clone(),
        source_text: loaded.source_text.clone(),
        diagnostics: vec![crate::diagnostic::Diagnostic::error(
            loaded.name_at.0,
            loaded.name_at.1,
            message,
        )],
    })
}

/// Every `*.yaml` file directly in `dir`, sorted (what a build script that
/// generates a whole folder of robots feeds to [`Builder::robot`]).
pub fn yaml_files(dir: impl AsRef<Path>) -> std::io::Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    files.sort();
    Ok(files)
}

/// The module text of a loaded description (what `dhgen emit` prints).
pub fn emit_loaded(loaded: &Loaded, options: EmitOptions) -> Module {
    emit_derived(
        loaded,
        &model::derive_with(&loaded.robot, options.free_joint),
        options,
    )
}

/// As [`emit_loaded`], from a model already derived from `loaded` (with the
/// same free joint), for callers that also read the model.
pub fn emit_derived(loaded: &Loaded, model: &model::Model, options: EmitOptions) -> Module {
    // The file name only: the text must not depend on where the checkout lives.
    let label = loaded.path.file_name().map_or_else(
        || loaded.path.display().to_string(),
        |f| f.to_string_lossy().into_owned(),
    );
    render::render(
        model,
        Origin {
            label: &label,
            text: &loaded.source_text,
        },
        options,
    )
}

/// Whether a target has hardware fused multiply-adds, from cargo's
/// `CARGO_CFG_TARGET_ARCH` and `CARGO_CFG_TARGET_FEATURE` (comma-separated);
/// `None` when neither is known (not in a build script).
fn hardware_fma(arch: Option<&str>, features: Option<&str>) -> Option<bool> {
    if arch.is_none() && features.is_none() {
        return None;
    }
    let listed = features.is_some_and(|f| f.split(',').any(|x| x == "fma"));
    Some(listed || arch == Some("aarch64"))
}

#[cfg(test)]
mod tests {
    /// FMA where cargo lists it or the architecture has it by definition;
    /// baseline x86-64 (sse2 only) has none; outside a build script nothing
    /// is known.
    #[test]
    fn hardware_fma_follows_the_target() {
        use super::hardware_fma;
        assert_eq!(
            hardware_fma(Some("x86_64"), Some("fxsr,sse,sse2")),
            Some(false)
        );
        assert_eq!(
            hardware_fma(Some("x86_64"), Some("avx,avx2,fma,sse2")),
            Some(true)
        );
        assert_eq!(hardware_fma(Some("x86_64"), Some("fma4,sse2")), Some(false));
        assert_eq!(hardware_fma(Some("aarch64"), Some("neon")), Some(true));
        assert_eq!(hardware_fma(None, None), None);
    }
}
