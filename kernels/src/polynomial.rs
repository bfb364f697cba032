//! Real roots of polynomials, for the solvers whose last step is an
//! eliminant: quartics (the general position problem of `pieper`, the
//! ellipses of `subproblems`) and the degree-16 polynomial of the general
//! six-joint arm (`raghavan_roth`).
//! Roots are isolated between the real roots of the derivative (found the
//! same way, down to degree two), then refined by Newton's method kept
//! inside its bracket (bisection where a step would leave it). A double
//! root shows as a critical point where the polynomial vanishes to rounding;
//! it is returned once, and a pair split by rounding is merged.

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
