//! Generates every `robots/*.yaml` (feature `all-robots`, the default): a file
//! dropped there is picked up with no other edit. Without the feature only
//! `excavator5`, the main job's robot. Writes one module per robot and
//! `robots.rs`, which declares them. Where the target has hardware FMA the
//! modules use it (`Builder::fma_for_target`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn main() {
    let robots = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    // Rerun when a file is added to or removed from robots/.
    println!("cargo:rerun-if-changed={}", robots.display());
    let files = if std::env::var_os("CARGO_FEATURE_ALL_ROBOTS").is_some() {
        dhgen_codegen::builder::yaml_files(&robots)
            .unwrap_or_else(|e| panic!("cannot list {}: {e}", robots.display()))
    } else {
        vec![robots.join("excavator5.yaml")]
    };
    // Fused multiply-adds where the target has them (a build for the host
    // CPU), plain products and sums on baseline x86-64.
    let builder = files
        .iter()
        .fold(dhgen_codegen::Builder::new().fma_for_target(), |b, f| {
            b.robot(f)
        });
    let generated = match builder.generate() {
        Ok(g) => g,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    let mut decl = String::new();
    let mut each = String::new();
    let mut dynamic = String::new();
    for g in &generated {
        let (name, ty) = (&g.loaded.robot.name, g.loaded.robot.type_name());
        if g.module.has_dynamics() {
            writeln!(decl, "robot_with_dynamics!({name}, {ty}, \"/{name}.rs\");").unwrap();
            write!(dynamic, "$m!({name}, {ty}); ").unwrap();
        } else {
            writeln!(decl, "robot!({name}, {ty}, \"/{name}.rs\");").unwrap();
        }
        write!(each, "$m!({name}, {ty}); ").unwrap();
        if g.module.has_closed_form_ik() {
            writeln!(decl, "closed_form_ik!({name}, {ty});").unwrap();
        }
    }
    writeln!(
        decl,
        "/// Calls `$m!(module, Type)` once for every robot compiled in.\n\
         #[macro_export]\nmacro_rules! for_each_robot {{ ($m:ident) => {{ {each} }}; }}"
    )
    .unwrap();
    writeln!(
        decl,
        "/// Calls `$m!(module, Type)` once for every robot compiled in with dynamics.\n\
         #[macro_export]\nmacro_rules! for_each_robot_with_dynamics {{ ($m:ident) => {{ {dynamic} }}; }}"
    )
    .unwrap();
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR is set by cargo"));
    std::fs::write(out.join("robots.rs"), decl).expect("write robots.rs");
}
