//! What a build script sees when a description is bad: `Builder::generate`'s
//! error, printed with `{:?}` as `main() -> Result<(), Box<dyn Error>>` does,
//! is the located message, not the error's structure.

#[test]
fn a_bad_description_debug_prints_as_its_located_message() {
    let dir = std::env::temp_dir().join(format!("dhgen-builder-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.yaml");
    std::fs::write(
        &file,
        "name: bad\nconvention: standard\njoints:\n  - {name: a, alpha: 90, a: oops, d: 0, theta: 0}\n",
    )
    .unwrap();
    let err = dhgen_codegen::Builder::new()
        .robot(&file)
        .out_dir(&dir)
        .quiet(true)
        .generate()
        .expect_err("a string where a length belongs");
    let shown = format!("{err:?}");
    std::fs::remove_dir_all(&dir).ok();
    assert!(shown.contains("bad.yaml:4:"), "{shown}");
    assert!(shown.starts_with("error: "), "{shown}");
    assert!(
        !shown.contains("LoadError") && !shown.contains("source_text"),
        "{shown}"
    );
}
