//! Compiling an emitted standalone module (`EmitOptions::standalone`) on its
//! own with `rustc`, as a library: how long a build script's user waits for
//! it (`dhgen stats --build`), and whether it compiles at all (the mutation
//! test).

use std::time::Instant;

/// Compiles `source` with rustc (`$RUSTC`, else `rustc` on the path) as a
/// library crate holding it in `pub mod m`, edition 2024, with `args` added
/// (say `["-C", "opt-level=3"]`, or `["--emit=metadata"]` for the checks
/// without code generation). Returns the seconds rustc took, or its error
/// output. `tag` keeps the scratch directories of concurrent calls apart.
pub fn compile_standalone(source: &str, args: &[&str], tag: &str) -> Result<f64, String> {
    let dir = std::env::temp_dir().join(format!("dhgen-rustc-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    std::fs::write(dir.join("m.rs"), source).map_err(|e| e.to_string())?;
    std::fs::write(
        dir.join("lib.rs"),
        "#![allow(dead_code)]\npub mod m {\n    include!(\"m.rs\");\n}\n",
    )
    .map_err(|e| e.to_string())?;
    let start = Instant::now();
    let out = std::process::Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .args(["--edition", "2024", "--crate-type", "lib", "--out-dir"])
        .arg(&dir)
        .args(args)
        .arg(dir.join("lib.rs"))
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let secs = start.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&dir);
    if out.status.success() {
        Ok(secs)
    } else {
        Err(format!(
            "rustc failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}
