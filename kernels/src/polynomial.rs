//! Real roots of polynomials, for the solvers whose last step is an
//! eliminant: quartics (the general position problem of `pieper`, the
//! ellipses of `subproblems`) and the degree-16 polynomial of the general
//! six-joint arm (`raghavan_roth`).
//!
//! A quartic is first factored into two quadratics and every root checked
//! (`quartic`); where that check is not clear-cut, and always for the
//! degree-16 polynomial, the real roots are isolated by Descartes' rule of signs on their Bernstein
//! coefficients on `[-1, 1]`, and on those of the reversed polynomial for
//! the roots beyond (`ik_real_roots_unit`, `ik_real_roots_line`), halving
//! the interval (a unimodal piece settled at its critical point), then
//! refined by Newton's method kept inside the bracket (bisection where a
//! step would leave it). A double root shows as a critical point where the
//! polynomial vanishes to rounding; the quartic's wrapper
//! (`ik_real_roots_quartic`) also merges a pair that rounding split.

use super::math::Math;
use super::quartic::ik_quartic_by_factors;

/// Most real roots of a quartic.
pub const IK_MAX_ROOTS: usize = 4;

/// `c[0] + c[1] x + ... + c[D-1] x^(D-1)` at `x` by Estrin's scheme: the
/// terms paired, `c[2i] + c[2i+1] x`, then the pairs paired with `x^2`, and
/// so on. Its rounding error is bounded, like Horner's rule's, by a few
/// ulps of the terms' size (`ik_horner_abs`), but the chain of dependent operations is `log2 D`
/// long instead of `D`, which is what a degree-16 evaluation waits on.
/// Coefficients above the degree must be zero.
#[inline(always)]
fn ik_estrin<const D: usize>(c: &[f64; D], x: f64) -> f64 {
    let mut b = *c;
    let mut len = D;
    let mut p = x;
    while len > 1 {
        let half = len.div_ceil(2);
        for i in 0..half {
            let hi = if 2 * i + 1 < len { b[2 * i + 1] } else { 0.0 };
            b[i] = b[2 * i] + hi * p;
        }
        len = half;
        p *= p;
    }
    if D == 0 { 0.0 } else { b[0] }
}

/// `|c[0]| + |c[1] x| + ... + |c[n] x^n|`: the size of the terms, which
/// bounds the rounding error of `ik_estrin` (a few ulps of it). Where the
/// polynomial is below 1e-13 of it, it vanishes to rounding.
#[inline(always)]
fn ik_horner_abs<const D: usize>(c: &[f64; D], n: usize, x: f64) -> f64 {
    let (x, mut v) = (x.abs(), c[n].abs());
    for i in (0..n).rev() {
        v = v * x + c[i].abs();
    }
    v
}

/// A quartic's roots beyond this magnitude are left out of
/// `ik_real_roots_quartic`: its leading coefficient is then below `1e-12`
/// of the next, a root at infinity to rounding, which the caller (a
/// half-angle tangent's `t = tan(theta / 2)`: `theta = pi`) checks itself.
pub const IK_QUARTIC_HUGE: f64 = 1e12;

/// The real roots of the quartic `c[0] + c[1] x + ... + c[4] x^4`,
/// ascending. First by its factorisation into two quadratics, every root
/// polished and checked (`quartic::ik_quartic_by_factors`); where that
/// check is not clear-cut (near-double roots, a complex pair near the real
/// axis, a small leading coefficient), every real root by `ik_real_roots_line` (Descartes' rule on
/// the Bernstein coefficients of `p` on `[-1, 1]` and of the reversed
/// polynomial for `|x| > 1`), those beyond `IK_QUARTIC_HUGE` left out. A
/// double root is resolved only to about `sqrt(eps)`, and rounding may split
/// it in two: two roots closer than 1e-6 (relative), or closer than 1e-4
/// with the polynomial vanishing to rounding between them, are one, at
/// their midpoint. A zero or non-finite polynomial gives none.
#[inline]
pub fn ik_real_roots_quartic<M: Math>(c: &[f64; IK_MAX_ROOTS + 1]) -> ([f64; IK_MAX_ROOTS], usize) {
    if let Some(roots) = ik_quartic_by_factors::<M>(c) {
        return roots;
    }
    let found = ik_real_roots_line::<M, { IK_MAX_ROOTS + 1 }>(c);
    let mut all = [0.0; IK_MAX_ROOTS];
    let mut n = 0;
    for &x in found.as_slice() {
        if x.abs() <= IK_QUARTIC_HUGE && n < IK_MAX_ROOTS {
            all[n] = x;
            n += 1;
        }
    }
    all[..n].sort_unstable_by(f64::total_cmp);
    let mut out = [0.0; IK_MAX_ROOTS];
    let mut len = 0;
    for &r in &all[..n] {
        let merged = len > 0 && {
            let last = out[len - 1];
            let (gap, mid) = (r - last, 0.5 * (r + last));
            gap <= 1e-6 * (1.0 + r.abs())
                || (gap <= 1e-4 * (1.0 + r.abs())
                    && ik_estrin(c, mid).abs() <= 1e-13 * ik_horner_abs(c, IK_MAX_ROOTS, mid))
        };
        if merged {
            out[len - 1] = 0.5 * (out[len - 1] + r);
        } else {
            out[len] = r;
            len += 1;
        }
    }
    (out, len)
}

/// The degree of the polynomials `ik_real_roots_unit` and
/// `ik_real_roots_line` take: the general six-joint arm's eliminant.
pub const IK_ELIMINANT_DEGREE: usize = 16;

/// Intervals narrower than this (in `x`) with two or more sign variations
/// are a cluster of roots (a double root, or a complex pair nearer the axis
/// than this), not divided further.
const CLUSTER_WIDTH: f64 = 1e-9;

/// `binomial(n, k)` as a float (exact for the degrees used here).
const fn binomial(n: usize, k: usize) -> f64 {
    let mut b = 1.0;
    let mut i = 0;
    while i < k {
        b = b * (n - i) as f64 / (i + 1) as f64;
        i += 1;
    }
    b
}

/// Row `k`: the Bernstein coefficients on `[-1, 1]` of `x^k` at degree
/// `n = D - 1`. With `x = (1 - u) (-1) + u`, `x^k = sum_j C(k, j)
/// (-1)^(k-j) u^j (1 - u)^(k-j)`, each term raised to degree `n` (Farouki &
/// Rajan 1988): `b_i = sum_j (-1)^(k-j) C(k, j) C(n - k, i - j) / C(n, i)`;
/// every entry lies in `[-1, 1]` (Vandermonde's identity), so the change
/// of basis is a well-conditioned product. Evaluated at compile time.
const fn monomial_to_bernstein<const D: usize>() -> [[f64; D]; D] {
    let n = D - 1;
    let mut m = [[0.0; D]; D];
    let mut k = 0;
    while k <= n {
        let mut i = 0;
        while i <= n {
            let mut s = 0.0;
            let mut j = 0;
            while j <= k && j <= i {
                if i - j <= n - k {
                    let sign = if (k - j) % 2 == 0 { 1.0 } else { -1.0 };
                    s += sign * binomial(k, j) * binomial(n - k, i - j);
                }
                j += 1;
            }
            m[k][i] = s / binomial(n, i);
            i += 1;
        }
        k += 1;
    }
    m
}

/// Real roots found by `ik_real_roots_unit` / `ik_real_roots_line` for a
/// polynomial of `D` coefficients: at most its degree, `D - 1`.
#[derive(Clone, Copy, Debug)]
pub struct IkRoots<const D: usize> {
    roots: [f64; D],
    len: usize,
}

impl<const D: usize> IkRoots<D> {
    /// The roots found, in the order found (ascending within one call of
    /// `ik_real_roots_unit`).
    pub fn as_slice(&self) -> &[f64] {
        &self.roots[..self.len]
    }

    /// Adds `x` unless the set is full (a polynomial of degree `D - 1` has
    /// at most `D - 1` real roots; a cluster reported beyond that is
    /// dropped).
    fn push(&mut self, x: f64) {
        if self.len + 1 < D {
            self.roots[self.len] = x;
            self.len += 1;
        }
    }
}

/// Sign changes along `b`, zeros skipped: by Descartes' rule in the
/// Bernstein basis, at least the number of roots in the open interval, and
/// of the same parity.
#[inline(always)]
fn sign_variations<const D: usize>(b: &[f64; D]) -> usize {
    let mut last = 0.0f64;
    let mut v = 0;
    for &x in b {
        if x != 0.0 {
            v += usize::from(last != 0.0 && (x < 0.0) != (last < 0.0));
            last = x;
        }
    }
    v
}

/// The Bernstein coefficients of the two halves of the interval (de
/// Casteljau's algorithm at `u = 1/2`).
#[inline(always)]
fn halves<const D: usize>(b: &[f64; D]) -> [[f64; D]; 2] {
    let n = D - 1;
    let mut w = *b;
    let (mut left, mut right) = ([0.0; D], [0.0; D]);
    left[0] = b[0];
    right[n] = b[n];
    for k in 1..=n {
        for i in 0..=n - k {
            w[i] = 0.5 * (w[i] + w[i + 1]);
        }
        left[k] = w[0];
        right[n - k] = w[n - k];
    }
    [left, right]
}

/// The root of `p` in `[lo, hi]`, where it changes sign once (`flo`, `fhi`
/// its values at the ends, of opposite signs), by Newton's method kept in
/// the shrinking bracket (Press et al.'s `rtsafe`): started at `start` (the
/// chord's zero where it is NaN or outside), a step taken where it stays
/// inside and at least halves the one before, a bisection where not. Value
/// and slope by Estrin's scheme (two short chains of dependent operations
/// instead of Horner's 16).
fn refine_bracketed<const D: usize>(
    p: &[f64; D],
    slope: &[f64; D],
    (mut lo, mut hi): (f64, f64),
    (flo, fhi): (f64, f64),
    start: f64,
) -> f64 {
    let rising = flo < 0.0;
    let chord = lo - flo * (hi - lo) / (fhi - flo);
    let mut x = if start > lo && start < hi {
        start
    } else if chord > lo && chord < hi {
        chord
    } else {
        0.5 * (lo + hi)
    };
    let mut step = hi - lo;
    // The last step was Newton's (not a bisection, not the first).
    let mut converging = false;
    for _ in 0..100 {
        let f = ik_estrin(p, x);
        if f == 0.0 {
            return x;
        }
        if (f < 0.0) == rising {
            lo = x;
        } else {
            hi = x;
        }
        let newton = f / ik_estrin(slope, x);
        let next = x - newton;
        let rounding = 4.0 * f64::EPSILON * x.abs().max(1e-300);
        // At the root to rounding: the step is noise, not to be halved again.
        if newton.abs() <= rounding {
            return next;
        }
        let before = core::mem::replace(&mut step, newton.abs());
        let inside = next > lo && next < hi && newton.abs() <= 0.5 * before;
        // Converging quadratically, the error after this step is about
        // K newton^2 with K = newton / before^2 (the last step's error
        // squared into this one): below rounding, the value at `next`
        // need not be computed to know it.
        if inside && converging && newton * newton * newton.abs() <= rounding * before * before {
            return next;
        }
        converging = inside;
        let x_next = if inside {
            next
        } else {
            step = 0.5 * (hi - lo);
            lo + step
        };
        if step <= 4.0 * f64::EPSILON * x_next.abs().max(1e-300) {
            return x_next;
        }
        x = x_next;
    }
    x
}

/// A polynomial for `isolate_bernstein`: its monomial coefficients (for the
/// refinement), its first and second derivatives', and its largest
/// Bernstein coefficient on `[-1, 1]`.
struct Eliminant<const D: usize> {
    c: [f64; D],
    slope: [f64; D],
    curvature: [f64; D],
    size: f64,
}

impl<const D: usize> Eliminant<D> {
    /// Whether `p` vanishes to rounding at `x`: below 1e-13 of the size of
    /// its terms, `|c[0]| + |c[1] x| + ...`, or of its largest Bernstein
    /// coefficient (the rounding error of a value by Estrin's scheme is a
    /// few ulps of the first, that of the halved Bernstein coefficients a few
    /// ulps of the second).
    fn vanishes_at(&self, x: f64) -> bool {
        let p = ik_estrin(&self.c, x);
        p.abs() <= 1e-13 * ik_horner_abs(&self.c, D - 1, x).max(self.size)
    }
}

/// Descartes' rule on one interval `[lo, hi]` with Bernstein coefficients
/// `b`, dividing it until each piece holds no root or exactly one (Collins
/// & Akritas 1976 in the Bernstein form, Lane & Riesenfeld 1981). A piece
/// with two sign variations on which the derivative's coefficients (the
/// differences of `b`) have one is unimodal: its critical point `x*` (the
/// derivative's root) decides between two roots (p(x*) of the other sign),
/// a double root (p of the same sign but vanishing to rounding there:
/// rounding alone can turn a double root into a complex pair, which the
/// halving would lose) and none. A piece below `CLUSTER_WIDTH` with more
/// variations is a cluster, reported once at its midpoint if p vanishes to
/// rounding there.
fn isolate_bernstein<M: Math, const D: usize>(
    p: &Eliminant<D>,
    b: &[f64; D],
    (lo, hi): (f64, f64),
    out: &mut IkRoots<D>,
) {
    let n = D - 1;
    let ends = b[0] != 0.0 && b[n] != 0.0;
    let v = sign_variations(b);
    if v == 0 {
        return;
    }
    if v == 1 && ends {
        out.push(refine_bracketed(
            &p.c,
            &p.slope,
            (lo, hi),
            (b[0], b[n]),
            f64::NAN,
        ));
        return;
    }
    if v == 2 && ends {
        let mut d = [0.0; D];
        for i in 0..n {
            d[i] = b[i + 1] - b[i];
        }
        d[n] = d[n - 1];
        // The slope at either end near zero to rounding (a critical point
        // there, as at x = 0 of an even polynomial, which a symmetric arm's
        // eliminant nearly is) leaves its sign, and so the count, in doubt:
        // such a piece is halved instead.
        let steepest = d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let clear = |x: f64| x.abs() > 1e-9 * steepest;
        if sign_variations(&d) == 1 && clear(d[0]) && clear(d[n - 1]) {
            // p' at the ends: n (b[1] - b[0]) / (hi - lo), and likewise.
            let w = n as f64 / (hi - lo);
            let x = refine_bracketed(
                &p.slope,
                &p.curvature,
                (lo, hi),
                (w * d[0], w * d[n - 1]),
                f64::NAN,
            );
            let fx = ik_estrin(&p.c, x);
            if (fx < 0.0) != (b[0] < 0.0) && fx != 0.0 {
                // The roots either side of the critical point from its
                // quadratic model, p(x) + p''(x) h^2 / 2 = 0 (the chord's
                // zero lies next to x, where the slope vanishes and
                // Newton's first step overshoots).
                let h = M::sqrt(-2.0 * fx / ik_estrin(&p.curvature, x));
                out.push(refine_bracketed(&p.c, &p.slope, (lo, x), (b[0], fx), x - h));
                out.push(refine_bracketed(&p.c, &p.slope, (x, hi), (fx, b[n]), x + h));
            } else if p.vanishes_at(x) {
                out.push(x);
            }
            return;
        }
    }
    if hi - lo < CLUSTER_WIDTH {
        let mid = 0.5 * (lo + hi);
        if p.vanishes_at(mid) {
            out.push(mid);
        }
        return;
    }
    let [left, right] = halves(b);
    let mid = 0.5 * (lo + hi);
    isolate_bernstein::<M, D>(p, &left, (lo, mid), out);
    // A root exactly at the midpoint ends both halves; reported once, here
    // (the halves' sign rule skips zeros).
    if right[0] == 0.0 {
        out.push(mid);
    }
    isolate_bernstein::<M, D>(p, &right, (mid, hi), out);
}

/// The real roots in `[-1, 1]` of `c[0] + c[1] x + ... + c[n] x^n`, where
/// `n = D - 1` (the degree-16 eliminant, or a quartic), ascending, by
/// Descartes' rule of signs on its Bernstein coefficients and halving
/// (`isolate_bernstein`), each isolated root refined by Newton's method in
/// its bracket. A double root comes out once (where the polynomial vanishes
/// to rounding at a critical point) or, where rounding split it into two
/// real ones, as two within about sqrt(eps) of it. A zero or non-finite
/// polynomial gives none. `with_ends`: roots exactly at `-1` or `1` count.
pub fn ik_real_roots_unit<M: Math, const D: usize>(c: &[f64; D], with_ends: bool) -> IkRoots<D> {
    let n = D - 1;
    let mut out = IkRoots {
        roots: [0.0; D],
        len: 0,
    };
    let mut b = [0.0; D];
    for (k, row) in const { monomial_to_bernstein::<D>() }.iter().enumerate() {
        for i in 0..D {
            b[i] += c[k] * row[i];
        }
    }
    let size = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(size > 0.0 && size.is_finite()) {
        return out;
    }
    let (mut slope, mut curvature) = ([0.0; D], [0.0; D]);
    for i in 1..=n {
        slope[i - 1] = c[i] * i as f64;
    }
    for i in 1..n {
        curvature[i - 1] = slope[i] * i as f64;
    }
    if with_ends && b[0] == 0.0 {
        out.push(-1.0);
    }
    isolate_bernstein::<M, D>(
        &Eliminant {
            c: *c,
            slope,
            curvature,
            size,
        },
        &b,
        (-1.0, 1.0),
        &mut out,
    );
    if with_ends && b[n] == 0.0 {
        out.push(1.0);
    }
    out
}

/// Every real root of `c[0] + c[1] x + ... + c[n] x^n` (`n = D - 1`): those
/// in `[-1, 1]` by `ik_real_roots_unit`, the others as `1 / y` for the roots
/// `y` in `(-1, 1)` of the reversed polynomial `y^n p(1 / y)`; both searches are
/// on the unit interval, where the Bernstein form is well conditioned. A
/// vanishing leading coefficient is a root at `y = 0` (`x` infinite),
/// which is not returned.
pub fn ik_real_roots_line<M: Math, const D: usize>(c: &[f64; D]) -> IkRoots<D> {
    let mut out = ik_real_roots_unit::<M, D>(c, true);
    let mut reversed = *c;
    reversed.reverse();
    for &y in ik_real_roots_unit::<M, D>(&reversed, false).as_slice() {
        if y != 0.0 {
            out.push(1.0 / y);
        }
    }
    out
}
