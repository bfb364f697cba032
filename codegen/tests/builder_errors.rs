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

/// Two robots with one name would write one `OUT_DIR` file: the second is a
/// located error at its `name`. `LoadError`'s own `Debug` is short.
#[test]
fn robots_that_would_overwrite_each_other_are_located_errors() {
    let dir = std::env::temp_dir().join(format!("dhgen-builder-clash-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let arm = |name: &str| {
        format!(
            "# an arm\nname: {name}\nconvention: standard\njoints:\n  - {{name: a, alpha: 90, a: 0.1, d: 0, theta: 0}}\n"
        )
    };
    let (first, second) = (dir.join("first.yaml"), dir.join("second.yaml"));
    std::fs::write(&first, arm("twin")).unwrap();
    std::fs::write(&second, arm("twin")).unwrap();
    let err = dhgen_codegen::Builder::new()
        .robot(&first)
        .robot(&second)
        .out_dir(&dir)
        .quiet(true)
        .generate()
        .expect_err("two robots named twin");
    let shown = format!("{err:?}");
    assert!(shown.contains("second.yaml:2:7"), "{shown}");
    assert!(
        shown.contains("already used by") && shown.contains("first.yaml"),
        "{shown}"
    );
    let load = dhgen_codegen::description::parse("x.yaml", &arm("fn")).expect_err("a keyword");
    let debug = format!("{load:?}");
    std::fs::remove_dir_all(&dir).ok();
    assert!(
        debug.starts_with("LoadError") && debug.contains("2:7"),
        "{debug}"
    );
    assert!(
        !debug.contains("an arm"),
        "the text is not in the Debug form: {debug}"
    );
}
