//! Long function bodies emitted in parts.
//!
//! LLVM's optimisation time grows faster than linearly with the size of one
//! function (instruction scheduling, register allocation and the SLP
//! vectoriser work on whole basic blocks), and rustc gives each module one
//! codegen unit, so one long body is also compiled on one core. A body of
//! more than [`PART_LETS`] temporaries is therefore emitted as a sequence of
//! `#[inline(never)]` parts, each in its own private module: part k runs its
//! share of the `let` statements, in the same topological order, and returns
//! in an array the temporaries that later parts read; those read them from
//! the array by constant index. The last part returns the function's result
//! itself: read back by the caller, values its predecessor had only just
//! stored would stall the loads (a store-forwarding failure where a vector
//! load spans two scalar stores), which costs more than the body saves. The
//! arithmetic is the same statements in the same order, so the results are
//! bit for bit those of the undivided body.

use std::collections::{HashMap, HashSet};

use proc_macro2::{Ident, Span, TokenStream, TokenTree};
use quote::{format_ident, quote};

/// A body of more `let` temporaries than this is split. Shorter bodies stay
/// whole: splitting adds the parts' loads and stores, and the split
/// functions run about 8 % slower, while a body this long still compiles in
/// a few seconds whole (the largest function of a real 6- or 7-joint arm,
/// `forward_dynamics_derivatives`, has 5,000-8,500).
pub const SPLIT_LETS: usize = 9000;

/// The size the parts of a split body aim at, in `let` temporaries.
pub const PART_LETS: usize = 3000;

/// A body of at least this many `let` temporaries that is not split is put
/// in a private module of its own (see [`own_unit`]).
pub const UNIT_LETS: usize = 1000;

/// `item` (the function `name`) in a private module of its own, re-exported,
/// when its body has at least [`UNIT_LETS`] temporaries; else `item` as it
/// is. rustc puts each module in a codegen unit of its own (merging the
/// smallest when there are more than `codegen-units`), and LLVM optimises the
/// units in parallel: with the long functions each in its own unit, a
/// module's build no longer waits for one core to optimise all of them in
/// turn. The function's code is the same.
pub fn own_unit(name: &str, lets: usize, item: TokenStream) -> TokenStream {
    if lets < UNIT_LETS {
        return item;
    }
    let (unit, name) = (format_ident!("{name}_unit"), format_ident!("{name}"));
    quote! {
        mod #unit {
            use super::*;
            #item
        }
        pub use #unit::#name;
    }
}

/// Where the parts of a body begin (ascending, the first 0, the last the
/// statement count). The parts are about [`PART_LETS`] long; each cut sits,
/// within a quarter part of the even spacing, where the fewest temporaries
/// cross it (defined before it, read after it), which keeps the parts'
/// arrays short.
fn cuts(
    scanned: &[(Vec<String>, Vec<String>)],
    value_uses: &[String],
    part_lets: usize,
) -> Vec<usize> {
    let n = scanned.len();
    let count = n.div_ceil(part_lets).max(1);
    // The statement defining each temporary, and the last statement reading
    // it (n: the result).
    let mut defined: HashMap<&str, usize> = HashMap::new();
    let mut last_read: HashMap<&str, usize> = HashMap::new();
    for (i, (defines, uses)) in scanned.iter().enumerate() {
        for d in defines {
            defined.insert(d, i);
        }
        for u in uses {
            last_read.insert(u, i);
        }
    }
    for u in value_uses {
        last_read.insert(u, n);
    }
    // crossing[c]: temporaries defined before statement c and read at or
    // after it (a difference array over the live ranges).
    let mut delta = vec![0i64; n + 2];
    for (name, &d) in &defined {
        if let Some(&r) = last_read.get(name)
            && r > d
        {
            delta[d + 1] += 1;
            delta[r + 1] -= 1;
        }
    }
    let crossing: Vec<i64> = delta
        .iter()
        .scan(0i64, |live, d| {
            *live += d;
            Some(*live)
        })
        .collect();
    let mut bounds = vec![0];
    let slack = n / count / 4;
    for k in 1..count {
        let ideal = k * n / count;
        let best = (ideal - slack..=ideal + slack)
            .min_by_key(|&c| (crossing[c], c.abs_diff(ideal)))
            .unwrap_or(ideal);
        bounds.push(best);
    }
    bounds.push(n);
    bounds
}

/// A body split into parts: the parts' modules, and the body of the function
/// itself (the calls in order, the last one giving the result).
pub struct Parts {
    /// One private module per part, each holding `fn part`.
    pub items: TokenStream,
    /// The function's new body.
    pub body: TokenStream,
}

/// A temporary's name as the emitter writes it (`t` and a number).
fn is_temporary(name: &str) -> bool {
    name.len() > 1 && name.starts_with('t') && name[1..].bytes().all(|b| b.is_ascii_digit())
}

/// The temporaries named in `tokens`, in order, with repeats.
fn temporaries(tokens: TokenStream, out: &mut Vec<String>) {
    for tt in tokens {
        match tt {
            TokenTree::Ident(i) => {
                let name = i.to_string();
                if is_temporary(&name) {
                    out.push(name);
                }
            }
            TokenTree::Group(g) => temporaries(g.stream(), out),
            TokenTree::Punct(_) | TokenTree::Literal(_) => {}
        }
    }
}

/// The temporaries a `let PATTERN = VALUE;` statement defines and uses, or
/// `None` for any other statement.
fn defines_and_uses(stmt: &TokenStream) -> Option<(Vec<String>, Vec<String>)> {
    let mut tokens = stmt.clone().into_iter();
    match tokens.next() {
        Some(TokenTree::Ident(i)) if i == "let" => {}
        _ => return None,
    }
    // A pattern holds no `=`: the first one ends it.
    let mut pattern = TokenStream::new();
    for tt in tokens.by_ref() {
        if matches!(&tt, TokenTree::Punct(p) if p.as_char() == '=') {
            break;
        }
        pattern.extend([tt]);
    }
    let (mut defines, mut uses) = (Vec::new(), Vec::new());
    temporaries(pattern, &mut defines);
    temporaries(tokens.collect(), &mut uses);
    Some((defines, uses))
}

/// The argument names of a parameter list such as `q: &[f64; DOF], p: &[f64; NUM_PARAMS]`.
pub(crate) fn argument_names(args: &TokenStream) -> Option<Vec<Ident>> {
    use syn::parse::Parser;
    let list = syn::punctuated::Punctuated::<syn::FnArg, syn::Token![,]>::parse_terminated
        .parse2(args.clone())
        .ok()?;
    list.iter()
        .map(|a| match a {
            syn::FnArg::Typed(t) => match &*t.pat {
                syn::Pat::Ident(p) => Some(p.ident.clone()),
                _ => None,
            },
            syn::FnArg::Receiver(_) => None,
        })
        .collect()
}

/// When a body is split, and into parts of what size.
#[derive(Clone, Copy, Debug)]
pub struct Sizes {
    /// A body of more `let` temporaries than this is split.
    pub split: usize,
    /// The length the parts aim at.
    pub part: usize,
}

impl Sizes {
    /// [`SPLIT_LETS`] and [`PART_LETS`].
    pub const DEFAULT: Sizes = Sizes {
        split: SPLIT_LETS,
        part: PART_LETS,
    };
}

/// Splits the body of function `name` (parameters `args`, result type `ret`,
/// statements `stmts`, result expression `value`) into parts, or returns
/// `None` when it is short enough (or holds a statement that is not a
/// `let`). `allow` is put on every part's module.
pub fn split(
    name: &str,
    args: &TokenStream,
    ret: &TokenStream,
    stmts: &[TokenStream],
    value: &TokenStream,
    allow: &TokenStream,
    sizes: Sizes,
) -> Option<Parts> {
    let (split_lets, part_lets) = (sizes.split, sizes.part);
    if stmts.len() <= split_lets {
        return None;
    }
    let arg_names = argument_names(args)?;
    let scanned: Vec<(Vec<String>, Vec<String>)> =
        stmts.iter().map(defines_and_uses).collect::<Option<_>>()?;
    let mut value_uses = Vec::new();
    temporaries(value.clone(), &mut value_uses);
    let bounds = cuts(&scanned, &value_uses, part_lets);
    let count = bounds.len() - 1;
    let mut part_of = vec![0; stmts.len()];
    for k in 0..count {
        part_of[bounds[k]..bounds[k + 1]].fill(k);
    }
    let part_of = |stmt: usize| part_of[stmt];
    let mut owner: HashMap<&str, usize> = HashMap::new();
    for (i, (defines, _)) in scanned.iter().enumerate() {
        for d in defines {
            owner.insert(d, part_of(i));
        }
    }
    // exports[k]: what part k returns, in slot order; slot: a name's index.
    let mut exports: Vec<Vec<&str>> = vec![Vec::new(); count];
    let mut slot: HashMap<&str, usize> = HashMap::new();
    // imports[j]: (name, owning part, slot) read by part j.
    let mut imports: Vec<Vec<(&str, usize, usize)>> = vec![Vec::new(); count];
    let mut seen: HashSet<(&str, usize)> = HashSet::new();
    let readers = scanned
        .iter()
        .enumerate()
        .flat_map(|(i, (_, uses))| uses.iter().map(move |u| (u.as_str(), part_of(i))))
        .chain(value_uses.iter().map(|u| (u.as_str(), count - 1)));
    for (name, reader) in readers {
        let &home = owner.get(name)?;
        if home >= reader || !seen.insert((name, reader)) {
            continue;
        }
        let s = *slot.entry(name).or_insert_with(|| {
            exports[home].push(name);
            exports[home].len() - 1
        });
        imports[reader].push((name, home, s));
    }
    let module = |k: usize| format_ident!("{name}_part{k}");
    let state = |k: usize| format_ident!("s{k}");
    // The reads of part j, and the states it needs.
    let reads = |j: usize| -> (Vec<TokenStream>, Vec<usize>) {
        let mut from: Vec<usize> = imports[j].iter().map(|&(_, k, _)| k).collect();
        from.sort_unstable();
        from.dedup();
        let lets = imports[j]
            .iter()
            .map(|&(n, k, s)| {
                let (n, st) = (Ident::new(n, Span::call_site()), state(k));
                let s = proc_macro2::Literal::usize_unsuffixed(s);
                quote!(let #n = #st[#s];)
            })
            .collect();
        (lets, from)
    };
    let mut items = TokenStream::new();
    let mut calls = TokenStream::new();
    for k in 0..count {
        let (lets, from) = reads(k);
        let params = from.iter().map(|&f| {
            let (st, len) = (state(f), exports[f].len());
            quote!(#st: &[f64; #len])
        });
        let body = &stmts[bounds[k]..bounds[k + 1]];
        let last = k + 1 == count;
        let (out, result) = if last {
            (quote!(#ret), quote!(#value))
        } else {
            let out = exports[k].iter().map(|n| Ident::new(n, Span::call_site()));
            let len = exports[k].len();
            (quote!([f64; #len]), quote!([#(#out),*]))
        };
        let m = module(k);
        let comma = if args.is_empty() { quote!() } else { quote!(,) };
        items.extend(quote! {
            #allow
            #[allow(clippy::too_many_arguments)]
            mod #m {
                use super::*;
                #[inline(never)]
                pub(super) fn part(#args #comma #(#params),*) -> #out {
                    #(#lets)*
                    #(#body)*
                    #result
                }
            }
        });
        let passed = from.iter().map(|&f| {
            let s = state(f);
            quote!(&#s)
        });
        let call = quote!(#m::part(#(#arg_names,)* #(#passed),*));
        if last {
            calls.extend(call);
        } else {
            let st = state(k);
            calls.extend(quote!(let #st = #call;));
        }
    }
    Some(Parts { items, body: calls })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A random body: `t0..t3` read `q`, every later temporary combines two
    /// earlier ones (near ones mostly, some far back).
    fn random_body(n: usize, seed: u64) -> (Vec<TokenStream>, TokenStream) {
        let mut x = seed;
        let mut next = |m: usize| {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (x >> 33) as usize % m
        };
        let mut stmts = Vec::new();
        for i in 0..n {
            let t = format_ident!("t{i}");
            if i < 4 {
                let j = proc_macro2::Literal::usize_unsuffixed(i);
                stmts.push(quote!(let #t = q[#j];));
                continue;
            }
            let reach = if next(4) == 0 { i } else { i.min(12) };
            let (a, b) = (
                format_ident!("t{}", i - 1 - next(reach)),
                format_ident!("t{}", i - 1 - next(reach)),
            );
            stmts.push(match next(3) {
                0 => quote!(let #t = #a + #b;),
                1 => quote!(let #t = #a * #b * 0.5;),
                _ => quote!(let #t = #a - #b;),
            });
        }
        let outs = (0..5).map(|_| format_ident!("t{}", n - 1 - next(n / 2)));
        (stmts, quote!([#(#outs),*]))
    }

    /// A value in the interpreter below.
    #[derive(Clone, Debug)]
    enum V {
        Num(f64),
        Arr(Vec<f64>),
    }

    /// Evaluates the expressions the emitter and `split` write: sums,
    /// products, differences, float literals, temporaries, constant indexing
    /// of an array, array literals, references and calls of `module::part`.
    fn eval(e: &syn::Expr, env: &HashMap<String, V>, parts: &HashMap<String, syn::ItemFn>) -> V {
        let num = |e: &syn::Expr| match eval(e, env, parts) {
            V::Num(v) => v,
            V::Arr(_) => panic!("a number expected"),
        };
        match e {
            syn::Expr::Binary(b) => {
                let (l, r) = (num(&b.left), num(&b.right));
                V::Num(match b.op {
                    syn::BinOp::Add(_) => l + r,
                    syn::BinOp::Sub(_) => l - r,
                    syn::BinOp::Mul(_) => l * r,
                    _ => panic!("unexpected operator"),
                })
            }
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Float(f),
                ..
            }) => V::Num(f.base10_parse().expect("a float")),
            syn::Expr::Path(p) => env[&p.path.get_ident().expect("a name").to_string()].clone(),
            syn::Expr::Reference(r) => eval(&r.expr, env, parts),
            syn::Expr::Index(ix) => {
                let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Int(i),
                    ..
                }) = &*ix.index
                else {
                    panic!("a constant index expected")
                };
                let V::Arr(a) = eval(&ix.expr, env, parts) else {
                    panic!("an array expected")
                };
                V::Num(a[i.base10_parse::<usize>().expect("an index")])
            }
            syn::Expr::Array(a) => V::Arr(a.elems.iter().map(num).collect()),
            syn::Expr::Call(c) => {
                let syn::Expr::Path(p) = &*c.func else {
                    panic!("a path expected")
                };
                let f = &parts[&p.path.segments[0].ident.to_string()];
                let mut inner = HashMap::new();
                for (param, arg) in f.sig.inputs.iter().zip(&c.args) {
                    let syn::FnArg::Typed(t) = param else {
                        panic!("no self")
                    };
                    let syn::Pat::Ident(name) = &*t.pat else {
                        panic!("a name")
                    };
                    inner.insert(name.ident.to_string(), eval(arg, env, parts));
                }
                run(&f.block, inner, parts)
            }
            _ => panic!("unexpected expression"),
        }
    }

    /// Runs a block of `let` statements and a tail expression.
    fn run(
        block: &syn::Block,
        mut env: HashMap<String, V>,
        parts: &HashMap<String, syn::ItemFn>,
    ) -> V {
        for stmt in &block.stmts {
            match stmt {
                syn::Stmt::Local(l) => {
                    let syn::Pat::Ident(name) = &l.pat else {
                        panic!("a name")
                    };
                    let v = eval(&l.init.as_ref().expect("a value").expr, &env, parts);
                    env.insert(name.ident.to_string(), v);
                }
                syn::Stmt::Expr(e, None) => return eval(e, &env, parts),
                _ => panic!("unexpected statement"),
            }
        }
        panic!("no result")
    }

    #[test]
    fn split_bodies_compute_what_the_whole_body_computes() {
        let args = quote!(q: &[f64; 4]);
        let q = V::Arr(vec![0.3, -1.1, 0.7, 2.0]);
        for seed in 1..=20 {
            let n = 60 + 17 * seed as usize;
            let (stmts, value) = random_body(n, seed);
            let whole: syn::Block = syn::parse2(quote!({ #(#stmts)* #value })).expect("a block");
            let expected = run(
                &whole,
                HashMap::from([("q".into(), q.clone())]),
                &HashMap::new(),
            );
            let sizes = Sizes {
                split: 40,
                part: 25,
            };
            let p = split(
                "f",
                &args,
                &quote!([f64; 5]),
                &stmts,
                &value,
                &quote!(),
                sizes,
            )
            .expect("long enough to split");
            let file: syn::File = syn::parse2(p.items).expect("valid items");
            let mut parts = HashMap::new();
            for item in file.items {
                let syn::Item::Mod(m) = item else {
                    panic!("modules only")
                };
                let (_, items) = m.content.expect("inline");
                let f = items.into_iter().find_map(|i| match i {
                    syn::Item::Fn(f) => Some(f),
                    _ => None,
                });
                parts.insert(m.ident.to_string(), f.expect("fn part"));
            }
            assert!(parts.len() >= 2, "seed {seed}: {} parts", parts.len());
            let body = p.body;
            let split: syn::Block = syn::parse2(quote!({ #body })).expect("a block");
            let got = run(&split, HashMap::from([("q".into(), q.clone())]), &parts);
            let (V::Arr(e), V::Arr(g)) = (expected, got) else {
                panic!("arrays")
            };
            // Same statements in the same order: the same bits.
            assert_eq!(
                e.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                g.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                "seed {seed}"
            );
        }
    }

    #[test]
    fn cuts_sit_where_the_fewest_temporaries_cross() {
        for seed in 1..=10 {
            let (stmts, value) = random_body(500, seed);
            let scanned: Vec<_> = stmts
                .iter()
                .map(|s| defines_and_uses(s).expect("let"))
                .collect();
            let mut value_uses = Vec::new();
            temporaries(value, &mut value_uses);
            let bounds = cuts(&scanned, &value_uses, 100);
            assert_eq!(
                (bounds[0], bounds[bounds.len() - 1], bounds.len()),
                (0, 500, 6)
            );
            // Crossing counted directly: temporaries defined before c and
            // read at or after it.
            let crossing = |c: usize| {
                let read_from_c = |name: &String| {
                    scanned[c..].iter().any(|(_, u)| u.contains(name)) || value_uses.contains(name)
                };
                scanned[..c]
                    .iter()
                    .flat_map(|(d, _)| d)
                    .filter(|d| read_from_c(d))
                    .count()
            };
            for (k, &c) in bounds.iter().enumerate().take(5).skip(1) {
                let ideal = k * 100;
                assert!(c.abs_diff(ideal) <= 25, "seed {seed}: cut {c}");
                let best = (ideal - 25..=ideal + 25)
                    .map(crossing)
                    .min()
                    .expect("a window");
                assert_eq!(crossing(c), best, "seed {seed}: cut {c}");
            }
        }
    }

    #[test]
    fn statements_are_read_for_their_temporaries() {
        let stmt = quote!(let ([t0, _], [t1, t2]) = sin_cos_joints([q[0] + t9, t10]););
        let (d, u) = defines_and_uses(&stmt).expect("a let statement");
        assert_eq!(d, ["t0", "t1", "t2"]);
        assert_eq!(u, ["t9", "t10"]);
        assert!(defines_and_uses(&quote!(x = 1;)).is_none());
        assert!(!is_temporary("tau") && !is_temporary("t") && is_temporary("t12"));
    }

    #[test]
    fn argument_names_are_read() {
        let names = argument_names(&quote!(q: &[f64; DOF], tau: &[f64; DOF])).expect("parses");
        let names: Vec<String> = names.iter().map(ToString::to_string).collect();
        assert_eq!(names, ["q", "tau"]);
    }

    #[test]
    fn long_bodies_get_a_module_of_their_own() {
        let item = quote!(
            pub fn f(q: &[f64; 2]) -> f64 {
                q[0]
            }
        );
        let file = |tokens: TokenStream| syn::parse2::<syn::File>(tokens).expect("parses");
        // Short: the item as it is.
        let short = file(own_unit("f", UNIT_LETS - 1, item.clone()));
        assert!(matches!(&short.items[..], [syn::Item::Fn(_)]));
        // Long: `mod f_unit { use super::*; <the item> }` and `pub use f_unit::f;`.
        let long = file(own_unit("f", UNIT_LETS, item.clone()));
        let [syn::Item::Mod(m), syn::Item::Use(u)] = &long.items[..] else {
            panic!("not a module and a re-export: {}", quote!(#long));
        };
        assert_eq!(m.ident, "f_unit");
        let inner = &m.content.as_ref().expect("inline module").1;
        assert!(matches!(&inner[0], syn::Item::Use(_)));
        assert_eq!(
            quote!(#(#inner)*).to_string(),
            quote!(use super::*; #item).to_string()
        );
        assert!(matches!(u.vis, syn::Visibility::Public(_)));
        assert_eq!(
            quote!(#u).to_string(),
            quote!(
                pub use f_unit::f;
            )
            .to_string()
        );
    }
}
