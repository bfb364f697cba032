//! Emits every robots/*.yaml in no_std mode (libm trigonometry), standalone
//! (the kernels carried in each module), and two robots again with fused
//! multiply-adds, calling the `dhgen-kernels` crate.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn main() {
    let robots = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    println!("cargo:rerun-if-changed={}", robots.display());
    let files = dhgen_codegen::builder::yaml_files(&robots)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", robots.display()));
    let generated = files
        .iter()
        .fold(
            dhgen_codegen::Builder::new().no_std(true).standalone(true),
            |b, f| b.robot(f),
        )
        .generate()
        .unwrap_or_else(|e| {
            eprintln!("{e}");
            std::process::exit(1)
        });
    let mut mods = String::new();
    for g in &generated {
        let name = &g.loaded.robot.name;
        writeln!(
            mods,
            "/// `{name}`, emitted with `--no-std --standalone`.\npub mod {name} {{ include!(concat!(env!(\"OUT_DIR\"), \"/{name}.rs\")); }}"
        )
        .unwrap();
    }
    let out = PathBuf::from(std::env::var_os("OUT_DIR").unwrap());
    // Two robots again with fused multiply-adds (libm::fma here).
    let fma_dir = out.join("fma");
    std::fs::create_dir_all(&fma_dir).unwrap();
    for name in ["ur5", "excavator5"] {
        dhgen_codegen::Builder::new()
            .no_std(true)
            .fma(true)
            .robot(robots.join(format!("{name}.yaml")))
            .out_dir(&fma_dir)
            .generate()
            .unwrap_or_else(|e| {
                eprintln!("{e}");
                std::process::exit(1)
            });
        writeln!(
            mods,
            "/// `{name}`, emitted with `--no-std --fma`.\npub mod {name}_fma {{ include!(concat!(env!(\"OUT_DIR\"), \"/fma/{name}.rs\")); }}"
        )
        .unwrap();
    }
    std::fs::write(out.join("modules.rs"), mods).unwrap();
}
