//! Real roots of polynomials, for the solvers whose last step is an
//! eliminant: quartics (the general position problem of `pieper`, the
//! ellipses of `subproblems`) and the degree-16 polynomial of the general
//! six-joint arm (`raghavan_roth`).
//!
//! A quartic's roots (`ik_real_roots`) are isolated between the real roots
//! of its derivative (found the same way, down to degree two), then refined
//! by Newton's method kept inside its bracket (bisection where a step would
//! leave it). A double root shows as a critical point where the polynomial
//! vanishes to rounding; it is returned once, and a pair split by rounding
//! is merged.
//!
//! The degree-16 eliminant's (`ik_real_roots_unit`, `ik_real_roots_line`)
//! are isolated by Descartes' rule of signs on its Bernstein coefficients,
//! halving the interval (a unimodal piece settled at its critical point),
//! then refined the same way: at that degree the derivative cascade spends
//! most of its time on the derivatives' roots.

use super::math::Math;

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

/// The real roots of `c[0] + ... + c[n] x^n`, ascending, for `n < D`; the
/// degree drops while the leading coefficient is below `1e-14` of the
/// largest one (a root gone to infinity: the caller checks it). A zero
/// polynomial gives none.
#[inline]
pub fn ik_real_roots<M: Math, const D: usize>(c: &[f64; D], n: usize) -> ([f64; D], usize) {
    let n = ik_degree(c, n);
    if n == 0 {
        return ([0.0; D], 0);
    }
    // Cauchy's bound: every root lies within it.
    let bound = 1.0 + (0..n).fold(0.0f64, |m, i| m.max((c[i] / c[n]).abs()));
    ik_real_roots_between::<M, D>(c, n, -bound, bound)
}

/// The degree of `c[0] + ... + c[n] x^n` once leading coefficients below
/// `1e-14` of the largest are dropped; 0 for a zero or non-finite one.
#[inline]
fn ik_degree<const D: usize>(c: &[f64; D], n: usize) -> usize {
    if D == 0 {
        return 0;
    }
    let mut n = n.min(D - 1);
    let scale = c[..=n].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(scale > 0.0 && scale.is_finite()) {
        return 0;
    }
    while n > 0 && c[n].abs() <= 1e-14 * scale {
        n -= 1;
    }
    n
}

/// The real roots of `c[0] + ... + c[n] x^n` in `[lo, hi]`, ascending (the
/// degree dropped as by `ik_real_roots`). Bounding the search keeps a
/// polynomial whose leading coefficients are small but not negligible
/// (a window's interpolant) from isolating its roots from critical points
/// far outside the interval, where its values lose all precision.
#[inline]
pub fn ik_real_roots_between<M: Math, const D: usize>(
    c: &[f64; D],
    n: usize,
    lo: f64,
    hi: f64,
) -> ([f64; D], usize) {
    let (out, len, _, _) = ik_isolate::<M, D>(c, n, lo, hi);
    (out, len)
}

/// The roots of `c` in `[lo, hi]` and the roots of its derivative there
/// (the critical points that split it into monotone pieces, which the
/// caller, one degree up, uses as inflection points).
#[allow(clippy::type_complexity)]
fn ik_isolate<M: Math, const D: usize>(
    c: &[f64; D],
    n: usize,
    lo: f64,
    hi: f64,
) -> ([f64; D], usize, [f64; D], usize) {
    let mut out = [0.0; D];
    let none = [0.0; D];
    let n = ik_degree(c, n);
    let keep = |out: &mut [f64; D], roots: &[f64]| {
        let mut len = 0;
        for &r in roots {
            if r >= lo && r <= hi {
                out[len] = r;
                len += 1;
            }
        }
        len
    };
    match n {
        0 => (out, 0, none, 0),
        1 => {
            let len = keep(&mut out, &[-c[0] / c[1]]);
            (out, len, none, 0)
        }
        2 => {
            let (a, b, k) = (c[2], c[1], c[0]);
            let mut crit = [0.0; D];
            let nc = keep(&mut crit, &[-b / (2.0 * a)]);
            let disc = b * b - 4.0 * a * k;
            // A slightly negative discriminant is a tangency lost to rounding.
            if disc < -1e-12 * (b * b).max((4.0 * a * k).abs()) {
                return (out, 0, crit, nc);
            }
            if disc <= 0.0 {
                let len = keep(&mut out, &[-b / (2.0 * a)]);
                return (out, len, crit, nc);
            }
            // The stable form: no cancellation between b and the root.
            let q = -0.5 * (b + M::sqrt(disc).copysign(b));
            let (r1, r2) = (q / a, k / q);
            let len = if r1 == r2 {
                keep(&mut out, &[r1])
            } else {
                keep(&mut out, &[r1.min(r2), r1.max(r2)])
            };
            (out, len, crit, nc)
        }
        _ => {
            // `c` without the terms above its degree, for `ik_estrin`.
            let mut cz = [0.0; D];
            cz[..=n].copy_from_slice(&c[..=n]);
            // The derivative's roots split the line into monotone pieces.
            let mut d = [0.0; D];
            for i in 1..=n {
                d[i - 1] = c[i] * i as f64;
            }
            let (crit, nc, infl, ni) = ik_isolate::<M, D>(&d, n - 1, lo, hi);
            let mut dd = [0.0; D];
            for i in 1..n {
                dd[i - 1] = d[i] * i as f64;
            }
            let mut ends = [0.0; D];
            let mut ne = 0;
            ends[ne] = lo;
            ne += 1;
            for &x in &crit[..nc] {
                if x > lo && x < hi {
                    ends[ne] = x;
                    ne += 1;
                }
            }
            ends[ne] = hi;
            ne += 1;
            // p at the ends of the pieces, each shared by two pieces, and
            // whether it vanishes to rounding at a critical point (a double
            // root there: no sign change on either side counts, the piece
            // after it reports the root).
            let mut fends = [0.0; D];
            let mut vanishes = [false; D];
            let big = cz.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for k in 0..ne {
                fends[k] = ik_estrin(&cz, ends[k]);
                // The terms' size is at most (n + 1) big max(1, |x|)^n: only
                // a value below that bound's share needs the exact sum. The
                // bounds of the search are no critical points.
                vanishes[k] = k > 0 && k + 1 < ne && {
                    let x = ends[k].abs().max(1.0);
                    let cap = (0..n).fold((n + 1) as f64 * big, |v, _| v * x);
                    fends[k].abs() <= 1e-13 * cap
                        && fends[k].abs() <= 1e-13 * ik_horner_abs(c, n, ends[k])
                };
            }
            let mut len = 0;
            for k in 0..ne - 1 {
                let (lo, hi) = (ends[k], ends[k + 1]);
                let (flo, fhi) = (fends[k], fends[k + 1]);
                let root = if vanishes[k] {
                    // A double root at the critical point.
                    Some(lo)
                } else if !vanishes[k + 1] && (flo < 0.0) != (fhi < 0.0) {
                    // Narrowed to the piece between inflection points (the
                    // derivative's critical points) holding the sign change,
                    // p is monotone and convex or concave: Newton's method
                    // from the end where p p'' > 0 (Fourier's condition)
                    // converges monotonically, never leaving the piece.
                    let (mut a, mut b, mut fa, mut fb) = (lo, hi, flo, fhi);
                    for &z in &infl[..ni] {
                        if z > a && z < b {
                            let fz = ik_estrin(&cz, z);
                            if (fz < 0.0) == (fa < 0.0) {
                                (a, fa) = (z, fz);
                            } else {
                                (b, fb) = (z, fz);
                            }
                        }
                    }
                    let curv = ik_estrin(&dd, 0.5 * (a + b));
                    let from_a = (fa > 0.0) == (curv > 0.0);
                    let mut x = if from_a { a } else { b };
                    // From a global bound the first steps are slow (p grows
                    // as x^n): the quadratic model at a critical point at the
                    // other end starts closer, when it lies on the same side.
                    let other = if from_a { b } else { a };
                    let bound = (from_a && k == 0) || (!from_a && k + 2 == ne);
                    if bound {
                        // The step from the other end: the quadratic model's
                        // where it applies, doubled until past the root.
                        let fo = if from_a { fb } else { fa };
                        let h2 = -2.0 * fo / ik_estrin(&dd, other);
                        let mut h = if h2 > 0.0 {
                            M::sqrt(h2)
                        } else {
                            1e-3 * (b - a)
                        };
                        for _ in 0..60 {
                            let guess = if from_a { other - h } else { other + h };
                            if guess.is_nan() || guess <= a || guess >= b {
                                break;
                            }
                            if (ik_estrin(&cz, guess) > 0.0) == (curv > 0.0) {
                                x = guess;
                                break;
                            }
                            h *= 2.0;
                        }
                    }
                    for _ in 0..100 {
                        let f = ik_estrin(&cz, x);
                        if f == 0.0 {
                            break;
                        }
                        let step = f / ik_estrin(&d, x);
                        let next = x - step;
                        // Rounding may push an iterate past the root.
                        if next.is_nan()
                            || next < a
                            || next > b
                            || (next - x).abs() <= 1e-14 * x.abs().max(1e-300)
                        {
                            x = next.clamp(a, b);
                            break;
                        }
                        x = next;
                    }
                    Some(x)
                } else {
                    None
                };
                // A double root is resolved only to about sqrt(eps): two
                // roots closer than 1e-6 (relative), or closer than 1e-4 with
                // the polynomial vanishing to rounding between them, are one.
                if let Some(r) = root {
                    let split = len > 0 && {
                        let last = out[len - 1];
                        let gap = r - last;
                        let mid = 0.5 * (r + last);
                        gap <= 1e-6 * (1.0 + r.abs())
                            || (gap <= 1e-4 * (1.0 + r.abs())
                                && ik_estrin(&cz, mid).abs() <= 1e-13 * ik_horner_abs(c, n, mid))
                    };
                    if !split {
                        out[len] = r;
                        len += 1;
                    }
                }
            }
            (out, len, crit, nc)
        }
    }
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

/// Row `k`: the Bernstein coefficients on `[-1, 1]` of `x^k` at degree 16.
/// With `x = (1 - u) (-1) + u`, `x^k = sum_j C(k, j) (-1)^(k-j) u^j (1 -
/// u)^(k-j)`, each term raised to degree `n` (Farouki & Rajan 1988):
/// `b_i = sum_j (-1)^(k-j) C(k, j) C(n - k, i - j) / C(n, i)`; every entry
/// lies in `[-1, 1]` (Vandermonde's identity), so the change of basis is a
/// well-conditioned product.
const MONOMIAL_TO_BERNSTEIN: [[f64; IK_ELIMINANT_DEGREE + 1]; IK_ELIMINANT_DEGREE + 1] = {
    const N: usize = IK_ELIMINANT_DEGREE;
    let mut m = [[0.0; N + 1]; N + 1];
    let mut k = 0;
    while k <= N {
        let mut i = 0;
        while i <= N {
            let mut s = 0.0;
            let mut j = 0;
            while j <= k && j <= i {
                if i - j <= N - k {
                    let sign = if (k - j) % 2 == 0 { 1.0 } else { -1.0 };
                    s += sign * binomial(k, j) * binomial(N - k, i - j);
                }
                j += 1;
            }
            m[k][i] = s / binomial(N, i);
            i += 1;
        }
        k += 1;
    }
    m
};

/// Real roots found by `ik_real_roots_unit` / `ik_real_roots_line`, at most
/// the degree.
#[derive(Clone, Copy, Debug)]
pub struct IkRoots {
    roots: [f64; IK_ELIMINANT_DEGREE],
    len: usize,
}

impl IkRoots {
    /// The roots found, in the order found (ascending within one call of
    /// `ik_real_roots_unit`).
    pub fn as_slice(&self) -> &[f64] {
        &self.roots[..self.len]
    }

    /// Adds `x` unless the set is full (a degree-16 polynomial has at most
    /// 16 real roots; a cluster reported beyond that is dropped).
    fn push(&mut self, x: f64) {
        if self.len < IK_ELIMINANT_DEGREE {
            self.roots[self.len] = x;
            self.len += 1;
        }
    }
}

/// Sign changes along `b`, zeros skipped: by Descartes' rule in the
/// Bernstein basis, at least the number of roots in the open interval, and
/// of the same parity.
#[inline(always)]
fn sign_variations(b: &[f64; IK_ELIMINANT_DEGREE + 1]) -> usize {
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
fn halves(b: &[f64; IK_ELIMINANT_DEGREE + 1]) -> [[f64; IK_ELIMINANT_DEGREE + 1]; 2] {
    const N: usize = IK_ELIMINANT_DEGREE;
    let mut w = *b;
    let (mut left, mut right) = ([0.0; N + 1], [0.0; N + 1]);
    left[0] = b[0];
    right[N] = b[N];
    for k in 1..=N {
        for i in 0..=N - k {
            w[i] = 0.5 * (w[i] + w[i + 1]);
        }
        left[k] = w[0];
        right[N - k] = w[N - k];
    }
    [left, right]
}

/// The root of `p` in `[lo, hi]`, where it changes sign once (`flo`, `fhi`
/// its values at the ends, of opposite signs), by Newton's method kept in
/// the shrinking bracket (Press et al.'s `rtsafe`): started at the chord's
/// zero, a step taken where it stays inside and at least halves the one
/// before, a bisection where not. Value and slope by Estrin's scheme (two
/// short chains of dependent operations instead of Horner's 16).
fn refine_bracketed(
    p: &[f64; IK_ELIMINANT_DEGREE + 1],
    slope: &[f64; IK_ELIMINANT_DEGREE + 1],
    (mut lo, mut hi): (f64, f64),
    (flo, fhi): (f64, f64),
) -> f64 {
    let rising = flo < 0.0;
    let chord = lo - flo * (hi - lo) / (fhi - flo);
    let mut x = if chord > lo && chord < hi {
        chord
    } else {
        0.5 * (lo + hi)
    };
    let mut step = hi - lo;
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
        // At the root to rounding: the step is noise, not to be halved again.
        if newton.abs() <= 4.0 * f64::EPSILON * x.abs().max(1e-300) {
            return next;
        }
        let before = core::mem::replace(&mut step, newton.abs());
        let x_next = if next > lo && next < hi && newton.abs() <= 0.5 * before {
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
struct Eliminant {
    c: [f64; IK_ELIMINANT_DEGREE + 1],
    slope: [f64; IK_ELIMINANT_DEGREE + 1],
    curvature: [f64; IK_ELIMINANT_DEGREE + 1],
    size: f64,
}

impl Eliminant {
    /// Whether `p` vanishes to rounding at `x`: below 1e-13 of the size of
    /// its terms, `|c[0]| + |c[1] x| + ...`, or of its largest Bernstein
    /// coefficient (the rounding error of a value by Estrin's scheme is a
    /// few ulps of the first, that of the halved Bernstein coefficients a few
    /// ulps of the second).
    fn vanishes_at(&self, x: f64) -> bool {
        let p = ik_estrin(&self.c, x);
        p.abs() <= 1e-13 * ik_horner_abs(&self.c, IK_ELIMINANT_DEGREE, x).max(self.size)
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
fn isolate_bernstein(
    p: &Eliminant,
    b: &[f64; IK_ELIMINANT_DEGREE + 1],
    (lo, hi): (f64, f64),
    out: &mut IkRoots,
) {
    const N: usize = IK_ELIMINANT_DEGREE;
    let ends = b[0] != 0.0 && b[N] != 0.0;
    let v = sign_variations(b);
    if v == 0 {
        return;
    }
    if v == 1 && ends {
        out.push(refine_bracketed(&p.c, &p.slope, (lo, hi), (b[0], b[N])));
        return;
    }
    if v == 2 && ends {
        let mut d = [0.0; N + 1];
        for i in 0..N {
            d[i] = b[i + 1] - b[i];
        }
        d[N] = d[N - 1];
        // The slope at either end near zero to rounding (a critical point
        // there, as at x = 0 of an even polynomial, which a symmetric arm's
        // eliminant nearly is) leaves its sign, and so the count, in doubt:
        // such a piece is halved instead.
        let steepest = d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let clear = |x: f64| x.abs() > 1e-9 * steepest;
        if sign_variations(&d) == 1 && clear(d[0]) && clear(d[N - 1]) {
            // p' at the ends: N (b[1] - b[0]) / (hi - lo), and likewise.
            let w = N as f64 / (hi - lo);
            let x = refine_bracketed(&p.slope, &p.curvature, (lo, hi), (w * d[0], w * d[N - 1]));
            let fx = ik_estrin(&p.c, x);
            if (fx < 0.0) != (b[0] < 0.0) && fx != 0.0 {
                out.push(refine_bracketed(&p.c, &p.slope, (lo, x), (b[0], fx)));
                out.push(refine_bracketed(&p.c, &p.slope, (x, hi), (fx, b[N])));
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
    isolate_bernstein(p, &left, (lo, mid), out);
    // A root exactly at the midpoint ends both halves; reported once, here
    // (the halves' sign rule skips zeros).
    if right[0] == 0.0 {
        out.push(mid);
    }
    isolate_bernstein(p, &right, (mid, hi), out);
}

/// The real roots in `[-1, 1]` of `c[0] + c[1] x + ... + c[16] x^16`,
/// ascending, by Descartes' rule of signs on its Bernstein coefficients and
/// halving (`isolate_bernstein`), each isolated root refined by Newton's
/// method in its bracket. A double root comes out once (where the
/// polynomial vanishes to rounding at a critical point) or, where rounding
/// split it into two real ones, as two within about sqrt(eps) of it. A zero or non-finite
/// polynomial gives none. `with_ends`: roots exactly at `-1` or `1` count.
pub fn ik_real_roots_unit(c: &[f64; IK_ELIMINANT_DEGREE + 1], with_ends: bool) -> IkRoots {
    const N: usize = IK_ELIMINANT_DEGREE;
    let mut out = IkRoots {
        roots: [0.0; N],
        len: 0,
    };
    let mut b = [0.0; N + 1];
    for (k, row) in MONOMIAL_TO_BERNSTEIN.iter().enumerate() {
        for i in 0..=N {
            b[i] += c[k] * row[i];
        }
    }
    let size = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(size > 0.0 && size.is_finite()) {
        return out;
    }
    let (mut slope, mut curvature) = ([0.0; N + 1], [0.0; N + 1]);
    for i in 1..=N {
        slope[i - 1] = c[i] * i as f64;
    }
    for i in 1..N {
        curvature[i - 1] = slope[i] * i as f64;
    }
    if with_ends && b[0] == 0.0 {
        out.push(-1.0);
    }
    isolate_bernstein(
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
    if with_ends && b[N] == 0.0 {
        out.push(1.0);
    }
    out
}

/// Every real root of `c[0] + c[1] x + ... + c[16] x^16`: those in `[-1,
/// 1]` by `ik_real_roots_unit`, the others as `1 / y` for the roots `y` in
/// `(-1, 1)` of the reversed polynomial `y^16 p(1 / y)`; both searches are
/// on the unit interval, where the Bernstein form is well conditioned. A
/// vanishing leading coefficient is a root at `y = 0` (`x` infinite),
/// which is not returned.
pub fn ik_real_roots_line(c: &[f64; IK_ELIMINANT_DEGREE + 1]) -> IkRoots {
    let mut out = ik_real_roots_unit(c, true);
    let mut reversed = *c;
    reversed.reverse();
    for &y in ik_real_roots_unit(&reversed, false).as_slice() {
        if y != 0.0 {
            out.push(1.0 / y);
        }
    }
    out
}
