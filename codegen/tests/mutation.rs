//! Hostile input: seeded mutants of every `robots/*.yaml` (lines deleted,
//! duplicated and swapped, numbers replaced by odd ones, bytes inserted,
//! aliases, deep nesting, truncation, other line endings). Each is loaded
//! as `dhgen check` loads it: no mutant may panic, and every rejection names
//! a line and a column. A sample of the accepted ones is emitted (no panic)
//! and compiled on its own (`rustc --emit=metadata`).
//!
//! `DHGEN_MUTANTS=N` changes the number of mutants per robot file (default:
//! enough for 3,000 in all); `DHGEN_MUTATION_EMIT=all` emits every accepted
//! mutant instead of the sample (slow: for hunting, in release).

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use dhgen_codegen::description::parse_bytes;
use dhgen_codegen::rustc::compile_standalone;
use dhgen_codegen::{EmitOptions, emit_loaded};
use dhgen_kernels::SplitMix64;

/// Numbers a hostile or careless user might write.
const ODD_NUMBERS: &[&str] = &[
    "1e309",
    "-1e309",
    "1e308",
    "-1e308",
    "1e200",
    "-1e200",
    "1e155",
    "1e-320",
    "-0",
    "0",
    "1e20",
    "-1e20",
    "123456789012345678901234567890",
    ".nan",
    ".inf",
    "-.inf",
    "0x1F",
    "0o17",
    "1_000",
    "+5",
    "-.5",
    ".5",
    "5.",
    "1e",
    "--1",
    "~",
    "null",
    "[]",
    "{}",
    "\"3\"",
    "true",
    "1e-7",
    "4.9e-324",
    "2.2250738585072014e-308",
    "1.7976931348623157e308",
    "nan",
    "inf",
    "1,5",
    "1 2",
    "0.1e+400",
    "-",
    "*a",
    "&a 1",
    "!!str 1",
    "!!float 1",
    "1e3000",
];

/// Bytes and fragments to insert.
const FRAGMENTS: &[&[u8]] = &[
    b"\xff",
    b"\xc3",
    b"\x00",
    b"\r",
    b"\t",
    b"\n",
    b":",
    b"- ",
    b"{",
    b"[",
    b"]",
    b"}",
    b"&x ",
    b"*x",
    b"<<: *x\n",
    b"#",
    b"\"",
    b"'",
    b"!!binary ",
    b"? ",
    b"|\n",
    b">\n",
    b"---\n",
    b"...\n",
    b"%YAML 1.2\n",
    b"\xef\xbb\xbf",
    b"\xe2\x80\xa8",
];

fn robots() -> Vec<(PathBuf, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("robots/ is readable")
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read(&p).expect("a robot file is readable");
            (p, text)
        })
        .collect()
}

fn lines(text: &[u8]) -> Vec<Vec<u8>> {
    text.split_inclusive(|&b| b == b'\n')
        .map(<[u8]>::to_vec)
        .collect()
}

/// Byte ranges of the numbers in `text` (a digit run with its sign, point
/// and exponent).
fn numbers(text: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let starts = text[i].is_ascii_digit()
            && (i == 0 || !(text[i - 1].is_ascii_alphanumeric() || text[i - 1] == b'_'));
        if starts {
            let mut s = i;
            if s > 0 && text[s - 1] == b'-' {
                s -= 1;
            }
            let mut e = i;
            while e < text.len() && (text[e].is_ascii_digit() || b".eE+-".contains(&text[e])) {
                e += 1;
            }
            out.push((s, e));
            i = e;
        } else {
            i += 1;
        }
    }
    out
}

fn pick<'a, T>(rng: &mut SplitMix64, items: &'a [T]) -> &'a T {
    &items[(rng.next_u64() % items.len() as u64) as usize]
}

fn index(rng: &mut SplitMix64, n: usize) -> usize {
    (rng.next_u64() % n.max(1) as u64) as usize
}

/// One mutant of `text`: one to three mutations in a row.
fn mutate(rng: &mut SplitMix64, text: &[u8]) -> Vec<u8> {
    let mut t = text.to_vec();
    for _ in 0..1 + index(rng, 3) {
        t = mutate_once(rng, &t);
    }
    t
}

fn mutate_once(rng: &mut SplitMix64, text: &[u8]) -> Vec<u8> {
    let mut ls = lines(text);
    let n = ls.len();
    match index(rng, 12) {
        0 if n > 1 => {
            ls.remove(index(rng, n));
            ls.concat()
        }
        1 if n > 0 => {
            let i = index(rng, n);
            let l = ls[i].clone();
            ls.insert(i, l);
            ls.concat()
        }
        2 if n > 1 => {
            let i = index(rng, n - 1);
            ls.swap(i, i + 1);
            ls.concat()
        }
        3..=5 => {
            let nums = numbers(text);
            if nums.is_empty() {
                return text.to_vec();
            }
            let (s, e) = *pick(rng, &nums);
            let replacement: Vec<u8> = if index(rng, 20) == 0 {
                std::iter::repeat_n(b'9', 10_000).collect()
            } else {
                pick(rng, ODD_NUMBERS).as_bytes().to_vec()
            };
            [&text[..s], &replacement[..], &text[e..]].concat()
        }
        6 => {
            let at = index(rng, text.len() + 1);
            let fragment: &[u8] = pick::<&[u8]>(rng, FRAGMENTS);
            [&text[..at], fragment, &text[at..]].concat()
        }
        7 => {
            // Deep nesting in place of a number.
            let nums = numbers(text);
            if nums.is_empty() {
                return text.to_vec();
            }
            let (s, e) = *pick(rng, &nums);
            let depth = 1 + index(rng, 300);
            let (open, close): (&[u8], &[u8]) = if index(rng, 2) == 0 {
                (b"[", b"]")
            } else {
                (b"{a: ", b"}")
            };
            let mut nest = open.repeat(depth);
            nest.extend_from_slice(&text[s..e]);
            nest.extend(std::iter::repeat_n(close, depth).flatten());
            [&text[..s], &nest[..], &text[e..]].concat()
        }
        8 => text[..index(rng, text.len() + 1)].to_vec(),
        9 => {
            let ending: &[u8] = if index(rng, 2) == 0 { b"\r" } else { b"\r\n" };
            text.split(|&b| b == b'\n').collect::<Vec<_>>().join(ending)
        }
        10 if n > 0 => {
            // Indentation changed on one line.
            let i = index(rng, n);
            if index(rng, 2) == 0 {
                ls[i].insert(0, b' ');
            } else if ls[i].first() == Some(&b' ') {
                ls[i].remove(0);
            }
            ls.concat()
        }
        _ if n > 0 => {
            // An anchor on one line's value, an alias on another's.
            let (i, j) = (index(rng, n), index(rng, n));
            let put = |l: &mut Vec<u8>, what: &[u8]| {
                if let Some(c) = l.iter().position(|&b| b == b':') {
                    let at = (c + 2).min(l.len());
                    l.splice(at..at, what.iter().copied());
                }
            };
            put(&mut ls[i], b"&m ");
            put(&mut ls[j], b"*m ");
            ls.concat()
        }
        _ => text.to_vec(),
    }
}

/// The message of the last panic caught (the hook below records it).
static LAST_PANIC: std::sync::Mutex<String> = std::sync::Mutex::new(String::new());

fn quiet<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(f))
        .map_err(|_| LAST_PANIC.lock().map(|m| m.clone()).unwrap_or_default())
}

#[test]
fn mutants_never_panic_and_every_rejection_is_located() {
    let files = robots();
    let per_file: usize = std::env::var("DHGEN_MUTANTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000_usize.div_ceil(files.len()));
    let emit_all = std::env::var("DHGEN_MUTATION_EMIT").is_ok_and(|v| v == "all");
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|info| {
        if let Ok(mut m) = LAST_PANIC.lock() {
            *m = info.to_string();
        }
    }));
    let mut rng = SplitMix64::new(0x6d75_7461_6e74);
    let (mut total, mut rejected) = (0, 0);
    let mut failures = Vec::new();
    let mut accepted = Vec::new();
    for (path, text) in &files {
        for k in 0..per_file {
            let mutant = mutate(&mut rng, text);
            total += 1;
            let label = format!("{} mutant {k}", path.display());
            match quiet(|| parse_bytes(path, &mutant)) {
                Err(why) => failures.push(format!("{label}: panicked while loading: {why}")),
                Ok(Err(e)) => {
                    rejected += 1;
                    let file = path.display().to_string();
                    let rendered = e.to_string();
                    if let Some(d) = e.diagnostics.iter().find(|d| {
                        d.line == 0
                            || d.column == 0
                            || !rendered.contains(&format!("{file}:{}:{}", d.line, d.column))
                    }) {
                        failures.push(format!(
                            "{label}: rejected without a location: {}",
                            d.message
                        ));
                    }
                }
                Ok(Ok(loaded)) => accepted.push((label, mutant, loaded)),
            }
        }
    }
    // The sample: every accepted mutant of the two-joint arm (its module
    // is emitted in milliseconds even in a debug build), and a few of the
    // three-joint ones.
    let sample: Vec<usize> = if emit_all {
        (0..accepted.len()).collect()
    } else {
        let two = (0..accepted.len()).filter(|&i| accepted[i].2.robot.dof() <= 2);
        let three: Vec<usize> = (0..accepted.len())
            .filter(|&i| accepted[i].2.robot.dof() == 3)
            .collect();
        let step = (three.len() / 4).max(1);
        two.chain(three.into_iter().step_by(step).take(4)).collect()
    };
    let mut compiled = 0;
    for &i in &sample {
        let (label, _, loaded) = &accepted[i];
        let options = EmitOptions {
            standalone: true,
            ..EmitOptions::default()
        };
        match quiet(|| emit_loaded(loaded, options)) {
            Err(why) => failures.push(format!("{label}: panicked while emitting: {why}")),
            Ok(module) if compiled < 2 && !emit_all => {
                compiled += 1;
                if let Err(e) = compile_standalone(
                    &module.source,
                    &["--emit=metadata"],
                    &format!("mutation-{compiled}"),
                ) {
                    failures.push(format!("{label}: the emitted module does not compile: {e}"));
                }
            }
            Ok(_) => {}
        }
    }
    std::panic::set_hook(hook);
    eprintln!(
        "{total} mutants: {rejected} rejected, {} accepted, {} emitted, {compiled} compiled",
        accepted.len(),
        sample.len()
    );
    assert!(
        total >= 3000 || std::env::var("DHGEN_MUTANTS").is_ok(),
        "{total} mutants"
    );
    assert!(
        compiled == 2 || emit_all,
        "only {compiled} accepted mutants compiled"
    );
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
