//! The emitter: graph outputs become Rust functions made of `let`
//! temporaries in topological order (never one deep expression), assembled
//! with `quote!`, parsed by `syn` and formatted by `prettyplease`.
//!
//! The emitted text is the items of one module, meant for `include!` inside a
//! `mod`: no inner attributes; it uses `core`, the kernels (`dhgen-kernels`,
//! as a dependency or carried in the module) and, in no_std mode, `libm`.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use crate::sym::{Graph, Id, Node, OpCounts};

/// How code is emitted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EmitOptions {
    /// Use `libm` for trigonometry (for `#![no_std]` crates).
    pub no_std: bool,
    /// One library `sin_cos` call per joint angle instead of the batched,
    /// vectorisable `sin_cos_joints` (within 2.3e-16 of the library).
    pub library_trig: bool,
    /// Leave out the largest dynamics functions, `coriolis_matrix`,
    /// `regressor_slotine_li` and the derivatives (`*_derivatives*`,
    /// `mass_matrix_inverse*`), whose compilation dominates the build time
    /// (inverse dynamics, D, G and the regressor do not need them).
    pub lean: bool,
    /// Fused multiply-adds: `a * b + c` written `f64::mul_add(a, b, c)`
    /// (`libm::fma` with `no_std`) wherever the product has no other use:
    /// one rounding instead of two, and one instruction on targets with
    /// hardware FMA (aarch64, Cortex-M7 with a double-precision FPU, x86-64
    /// built with `-C target-feature=+fma`). Elsewhere, baseline x86-64
    /// included, `mul_add` is a software routine many times slower than a
    /// multiply and an add: leave it off there.
    pub fma: bool,
    /// Carry the kernels' source (`dhgen_kernels::SOURCES`) in the module as
    /// a private `mod kernels`, instead of calling the `dhgen-kernels`
    /// crate: one file that needs nothing but `core` (and `libm` with
    /// `no_std`).
    pub standalone: bool,
    /// The free joint of a seven-joint arm's closed form (`ik_free`),
    /// 0-based; `None` chooses it (see `decomposition::free_joint`).
    pub free_joint: Option<usize>,
}

/// What one emitted function costs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FunctionStats {
    /// The function's name.
    pub name: String,
    /// Its operations.
    pub ops: OpCounts,
    /// Its `let` temporaries.
    pub lets: usize,
}

/// An emitted function body: statements, then one expression per output.
pub struct Body {
    /// `let` statements in topological order.
    pub stmts: Vec<TokenStream>,
    /// One expression (identifier or literal) per requested output.
    pub outputs: Vec<TokenStream>,
    /// What the body costs.
    pub ops: OpCounts,
}

/// A literal for a finite constant, negative values with a leading minus.
pub fn literal(value: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(value.abs());
    if value.is_sign_negative() && value != 0.0 {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// A constant that may be infinite (joint limits).
pub fn literal_or_infinity(value: f64) -> TokenStream {
    if value == f64::INFINITY {
        quote!(f64::INFINITY)
    } else if value == f64::NEG_INFINITY {
        quote!(f64::NEG_INFINITY)
    } else {
        literal(value)
    }
}

/// Emits the statements that compute `outputs`.
///
/// Variables are written as their names (`q[3]`); every non-leaf node that is
/// needed gets one `let`, except negations that are only ever added (they
/// become subtractions); `sin x` and `cos x` of the same `x` share one
/// `sin_cos` call.
pub fn body(g: &Graph, outputs: &[Id], opts: EmitOptions) -> Body {
    let reach = g.reachable(outputs);
    let uses = g.uses(&reach);
    let n = reach.len();
    let is_output = g.output_mask(outputs);
    let is_leaf = |id: Id| matches!(g.node(id), Node::Const(_) | Node::Var(_));
    let materialized: Vec<bool> = (0..n)
        .map(|i| {
            let id = node_id(g, i);
            // Negations that only feed sums are written as subtractions instead.
            let folded = g.folds_into_uses(id, &uses) && !is_output[i];
            reach[i] && !is_leaf(id) && !folded
        })
        .collect();
    // Pair sin/cos nodes of the same argument.
    let mut partner = vec![None; n];
    {
        let mut sin_of = std::collections::HashMap::new();
        for (i, &m) in materialized.iter().enumerate() {
            if m && let Node::Sin(x) = g.node(node_id(g, i)) {
                sin_of.insert(x, i);
            }
        }
        for i in 0..n {
            if materialized[i]
                && let Node::Cos(x) = g.node(node_id(g, i))
                && let Some(&s) = sin_of.get(&x)
            {
                partner[i] = Some(s);
                partner[s] = Some(i);
            }
        }
    }
    // Fused multiply-adds: an addition takes in one product that has no
    // other use (and is not an output), which then needs no temporary.
    let mut materialized = materialized;
    let mut fused: Vec<Option<Id>> = vec![None; n];
    if opts.fma {
        for i in 0..n {
            if !materialized[i] {
                continue;
            }
            let Node::Add(a, b) = g.node(node_id(g, i)) else {
                continue;
            };
            let single_product = |x: Id| {
                matches!(g.node(x), Node::Mul(..))
                    && materialized[x.index()]
                    && !is_output[x.index()]
                    && uses[x.index()].len() == 1
            };
            if let Some(m) = [a, b].into_iter().find(|&x| single_product(x)) {
                materialized[m.index()] = false;
                fused[i] = Some(m);
            }
        }
    }
    let mut names: Vec<Option<Ident>> = vec![None; n];
    let mut counter = 0usize;
    let fresh = |counter: &mut usize| {
        let id = format_ident!("t{}", *counter);
        *counter += 1;
        id
    };
    let mut stmts = Vec::new();
    if !opts.library_trig {
        batch_sin_cos(
            g,
            &materialized,
            &partner,
            &mut names,
            &mut counter,
            &mut stmts,
        );
    }
    for i in 0..n {
        if !materialized[i] || names[i].is_some() {
            continue;
        }
        let id = node_id(g, i);
        if let Some(j) = partner[i] {
            let (si, ci) = match g.node(id) {
                Node::Sin(_) => (i, j),
                _ => (j, i),
            };
            let Node::Sin(x) = g.node(node_id(g, si)) else {
                unreachable!("partner of a cosine is a sine")
            };
            let (s, c) = (fresh(&mut counter), fresh(&mut counter));
            let arg = operand(g, x, &names);
            let call = if opts.no_std {
                quote!(libm::sincos(#arg))
            } else {
                quote!(f64::sin_cos(#arg))
            };
            stmts.push(quote!(let (#s, #c) = #call;));
            names[si] = Some(s);
            names[ci] = Some(c);
            continue;
        }
        let expr = match fused[i] {
            Some(m) => fused_multiply_add(g, id, m, &names, &materialized, opts),
            None => expression(g, id, &names, &materialized, opts),
        };
        let t = fresh(&mut counter);
        stmts.push(quote!(let #t = #expr;));
        names[i] = Some(t);
    }
    let outputs_tokens = outputs.iter().map(|&o| operand(g, o, &names)).collect();
    Body {
        stmts,
        outputs: outputs_tokens,
        ops: g.count_ops(outputs),
    }
}

/// Every sine and cosine whose argument is a leaf or a sum of two leaves (a
/// joint angle and its offset) in one `sin_cos_joints` call at the top.
fn batch_sin_cos(
    g: &Graph,
    materialized: &[bool],
    partner: &[Option<usize>],
    names: &mut [Option<Ident>],
    counter: &mut usize,
    stmts: &mut Vec<TokenStream>,
) {
    let is_leaf = |id: Id| matches!(g.node(id), Node::Const(_) | Node::Var(_));
    let simple =
        |x: Id| is_leaf(x) || matches!(g.node(x), Node::Add(a, b) if is_leaf(a) && is_leaf(b));
    // (argument, sine node, cosine node)
    let mut lanes: Vec<(Id, Option<usize>, Option<usize>)> = Vec::new();
    for i in 0..materialized.len() {
        if !materialized[i] {
            continue;
        }
        let (x, is_sin) = match g.node(node_id(g, i)) {
            Node::Sin(x) => (x, true),
            Node::Cos(x) => (x, false),
            _ => continue,
        };
        if !simple(x) || (!is_sin && partner[i].is_some()) {
            continue;
        }
        let (s, c) = if is_sin {
            (Some(i), partner[i])
        } else {
            (None, Some(i))
        };
        lanes.push((x, s, c));
    }
    if lanes.is_empty() {
        return;
    }
    let mut fresh = |slot: Option<usize>, names: &mut [Option<Ident>]| match slot {
        Some(i) => {
            let id = format_ident!("t{}", *counter);
            *counter += 1;
            names[i] = Some(id.clone());
            quote!(#id)
        }
        None => quote!(_),
    };
    let mut args: Vec<TokenStream> = lanes
        .iter()
        .map(|&(x, _, _)| match g.node(x) {
            Node::Add(a, b) => {
                let (a, b) = (operand(g, a, names), operand(g, b, names));
                quote!(#a + #b)
            }
            _ => operand(g, x, names),
        })
        .collect();
    let mut sines: Vec<TokenStream> = lanes.iter().map(|&(_, s, _)| fresh(s, names)).collect();
    let mut cosines: Vec<TokenStream> = lanes.iter().map(|&(_, _, c)| fresh(c, names)).collect();
    // An even number of lanes: SSE2 evaluates them in pairs, and an odd one
    // out would run the whole loop body once more as scalar code.
    if args.len() % 2 == 1 {
        args.push(quote!(0.0));
        sines.push(quote!(_));
        cosines.push(quote!(_));
    }
    stmts.push(quote!(let ([#(#sines),*], [#(#cosines),*]) = sin_cos_joints([#(#args),*]);));
}

fn node_id(g: &Graph, i: usize) -> Id {
    debug_assert!(i < g.len());
    // Ids are arena positions.
    crate::sym::Id::from_index(i)
}

/// An atom: a temporary, a literal or a variable.
fn operand(g: &Graph, id: Id, names: &[Option<Ident>]) -> TokenStream {
    match g.node(id) {
        Node::Const(bits) => literal(f64::from_bits(bits)),
        Node::Var(k) => g
            .var_name(k)
            .parse()
            .expect("variable names are valid Rust expressions"),
        _ => match &names[id.index()] {
            Some(name) => quote!(#name),
            None => unreachable!("operand {id:?} used before it was emitted"),
        },
    }
}

/// The sum `id` = `m + c` with the product `m = a * b` as one fused
/// multiply-add, `fma(a, b, c)` (`c` negated in place if it is a folded
/// negation).
fn fused_multiply_add(
    g: &Graph,
    id: Id,
    m: Id,
    names: &[Option<Ident>],
    materialized: &[bool],
    opts: EmitOptions,
) -> TokenStream {
    let (Node::Add(x, y), Node::Mul(a, b)) = (g.node(id), g.node(m)) else {
        unreachable!("only a sum fuses a product")
    };
    let c = if x == m { y } else { x };
    let c = match g.node(c) {
        Node::Neg(inner) if !materialized[c.index()] => {
            let inner = operand(g, inner, names);
            quote!(-#inner)
        }
        _ => operand(g, c, names),
    };
    let (a, b) = (operand(g, a, names), operand(g, b, names));
    if opts.no_std {
        quote!(libm::fma(#a, #b, #c))
    } else {
        quote!(f64::mul_add(#a, #b, #c))
    }
}

fn expression(
    g: &Graph,
    id: Id,
    names: &[Option<Ident>],
    materialized: &[bool],
    opts: EmitOptions,
) -> TokenStream {
    let op = |x: Id| operand(g, x, names);
    let call = |f: &str, args: &[TokenStream]| {
        let f = Ident::new(f, Span::call_site());
        if opts.no_std {
            quote!(libm::#f(#(#args),*))
        } else {
            quote!(f64::#f(#(#args),*))
        }
    };
    // A negation that is not a temporary of its own, written inside a sum.
    let folded_neg = |x: Id| match g.node(x) {
        Node::Neg(inner) if !materialized[x.index()] => Some(inner),
        _ => None,
    };
    let negative_const = |x: Id| g.as_const(x).filter(|v| *v < 0.0);
    match g.node(id) {
        Node::Neg(x) => {
            let x = op(x);
            quote!(-#x)
        }
        Node::Add(a, b) => {
            if let Some(nb) = folded_neg(b) {
                let (a, nb) = (op(a), op(nb));
                quote!(#a - #nb)
            } else if let Some(na) = folded_neg(a) {
                let (b, na) = (op(b), op(na));
                quote!(#b - #na)
            } else if let Some(c) = negative_const(a) {
                let (b, c) = (op(b), literal(-c));
                quote!(#b - #c)
            } else if let Some(c) = negative_const(b) {
                let (a, c) = (op(a), literal(-c));
                quote!(#a - #c)
            } else {
                let (a, b) = (op(a), op(b));
                quote!(#a + #b)
            }
        }
        Node::Mul(a, b) => {
            let (a, b) = (op(a), op(b));
            quote!(#a * #b)
        }
        Node::Div(a, b) => {
            let (a, b) = (op(a), op(b));
            quote!(#a / #b)
        }
        Node::Sin(x) => call("sin", &[op(x)]),
        Node::Cos(x) => call("cos", &[op(x)]),
        Node::Sqrt(x) => call("sqrt", &[op(x)]),
        Node::Atan2(y, x) => call("atan2", &[op(y), op(x)]),
        Node::Sign(x) => {
            let x = op(x);
            // sign(0) = 0; a NaN stays NaN (0 times it), so a NaN velocity
            // gives a NaN Coulomb term, not none.
            quote!(if #x > 0.0 { 1.0 } else if #x < 0.0 { -1.0 } else { #x * 0.0 })
        }
        Node::Const(_) | Node::Var(_) => unreachable!("leaves are never temporaries"),
    }
}

/// Formats a list of items as source text.
pub fn format_items(items: TokenStream) -> String {
    let file: syn::File = syn::parse2(items).expect("the emitter builds valid Rust");
    prettyplease::unparse(&file)
}

/// The FNV-1a 64-bit hash of a text (identifies the source in the header).
pub fn fnv1a64(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The lints that generated numeric code trips without being wrong.
pub fn allow_attrs() -> TokenStream {
    quote!(#[allow(clippy::approx_constant, clippy::excessive_precision, unused_variables)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subtractions_and_sin_cos_pairs_are_emitted() {
        let mut g = Graph::new();
        let x = g.var("q[0]");
        let s = g.sin(x);
        let c = g.cos(x);
        let d = g.sub(s, c);
        let b = body(&g, &[d], EmitOptions::default());
        let text: String = b
            .stmts
            .iter()
            .map(|t| t.to_string())
            .collect::<Vec<_>>()
            .join("\n");
        assert!(text.contains("sin_cos"), "{text}");
        assert!(text.contains(" - "), "{text}");
        assert_eq!(b.stmts.len(), 2);
        let b = body(
            &g,
            &[d],
            EmitOptions {
                no_std: true,
                library_trig: true,
                ..EmitOptions::default()
            },
        );
        assert!(b.stmts[0].to_string().contains("libm :: sincos"));
    }

    #[test]
    fn fma_fuses_products_with_one_use_only() {
        let mut g = Graph::new();
        let (x, y, z) = (g.var("q[0]"), g.var("q[1]"), g.var("q[2]"));
        // p = x y feeds one sum (fused); r = y z feeds two (kept).
        let p = g.mul(x, y);
        let s = g.add(p, z);
        let r = g.mul(y, z);
        let nz = g.neg(z);
        let u = g.add(r, x);
        let v = g.add(r, nz);
        let w = g.mul(u, v);
        let outs = [s, w];
        let fma = EmitOptions {
            fma: true,
            ..EmitOptions::default()
        };
        let text = |b: &Body| {
            b.stmts
                .iter()
                .map(|t| t.to_string())
                .collect::<Vec<_>>()
                .join("\n")
        };
        let b = body(&g, &outs, fma);
        let t = text(&b);
        assert_eq!(t.matches("mul_add").count(), 1, "{t}");
        assert!(t.contains("f64 :: mul_add (q [0] , q [1] , q [2])"), "{t}");
        let b = body(
            &g,
            &outs,
            EmitOptions {
                no_std: true,
                ..fma
            },
        );
        assert!(text(&b).contains("libm :: fma"), "{}", text(&b));
        let b = body(&g, &outs, EmitOptions::default());
        assert!(!text(&b).contains("mul_add"));
        // The values are checked where the code compiles: nostd-check's
        // `fma_output_equals_plain_output`.
    }

    #[test]
    fn literals_keep_their_sign() {
        assert_eq!(literal(-2.5).to_string(), "- 2.5");
        assert_eq!(literal(0.0).to_string(), "0.0");
    }
}
