//! The command line's errors. `main` prints each once: a rejected robot file
//! as its located diagnostics, everything else after `error: `.

use std::path::PathBuf;

/// Why a command failed.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The robot description could not be read or was rejected; displays as
    /// every diagnostic in place (`file:line:column`, the line, a caret).
    #[error("{0}")]
    Robot(#[from] dhgen_codegen::LoadError),
    /// An argument is malformed, out of range or does not fit the robot.
    #[error("{0}")]
    Argument(String),
    /// The command ran and has no answer (an unreachable IK target).
    #[error("{0}")]
    NoSolution(String),
    /// A file or directory could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// What could not be written.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A figure could not be drawn, or a run could not be completed.
    #[error("{0}")]
    Failed(String),
}

impl CliError {
    /// A write error for `path`.
    pub fn write(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| Self::Write { path, source }
    }
}
