//! The emitted module of `robots/planar2.yaml`, byte for byte, against the
//! committed expectation `tests/expectations/planar2.rs`: any change to what
//! dhgen writes shows up here as a diff to review. (The standalone emission
//! is that text with the kernels' `SOURCES` appended, which
//! `tests/emit_cli.rs` checks at the workspace root.) After an intended change, re-bless with
//! `DHGEN_BLESS=1 cargo test -p dhgen-codegen --test golden` and commit the
//! new expectations with the change.

use dhgen_codegen::{EmitOptions, emit_loaded, load};

fn check(name: &str, options: EmitOptions) {
    let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/planar2.yaml");
    let got = emit_loaded(&load(robot).expect("planar2 loads"), options).source;
    let path = format!(
        "{}/tests/expectations/{name}.rs",
        env!("CARGO_MANIFEST_DIR")
    );
    if std::env::var_os("DHGEN_BLESS").is_some() {
        std::fs::write(&path, &got).expect("write the expectation");
        return;
    }
    let want = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{path}: {e} (bless it: DHGEN_BLESS=1)"));
    if got != want {
        let line = got
            .lines()
            .zip(want.lines())
            .position(|(a, b)| a != b)
            .unwrap_or_else(|| got.lines().count().min(want.lines().count()));
        panic!(
            "{name}: the emitted module differs from {path} from line {}:\n  got:  {:?}\n  want: {:?}\n\
             (intended? re-bless with DHGEN_BLESS=1 cargo test -p dhgen-codegen --test golden)",
            line + 1,
            got.lines().nth(line),
            want.lines().nth(line)
        );
    }
}

#[test]
fn planar2_module_is_unchanged() {
    check("planar2", EmitOptions::default());
}
