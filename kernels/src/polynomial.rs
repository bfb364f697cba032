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

/// `c[0] + c[1] x + ... + c[n] x^n` at `x` (Horner).
#[inline(always)]
fn ik_horner<const D: usize>(c: &[f64; D], n: usize, x: f64) -> f64 {
    let mut v = c[n];
    for i in (0..n).rev() {
        v = v * x + c[i];
    }
    v
}

/// The real roots of `c[0] + ... + c[n] x^n`, ascending, for `n < D`; the
/// degree drops while the leading coefficient is below `1e-14` of the
/// largest one (a root gone to infinity: the caller checks it). A zero
/// polynomial gives none.
#[inline]
pub fn ik_real_roots<M: Math, const D: usize>(c: &[f64; D], n: usize) -> ([f64; D], usize) {
    let mut out = [0.0; D];
    if D == 0 {
        return (out, 0);
    }
    let mut n = n.min(D - 1);
    let scale = c[..=n].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(scale > 0.0 && scale.is_finite()) {
        return (out, 0);
    }
    while n > 0 && c[n].abs() <= 1e-14 * scale {
        n -= 1;
    }
    match n {
        0 => (out, 0),
        1 => {
            out[0] = -c[0] / c[1];
            (out, 1)
        }
        2 => {
            let (a, b, k) = (c[2], c[1], c[0]);
            let disc = b * b - 4.0 * a * k;
            // A slightly negative discriminant is a tangency lost to rounding.
            if disc < -1e-12 * (b * b).max((4.0 * a * k).abs()) {
                return (out, 0);
            }
            if disc <= 0.0 {
                out[0] = -b / (2.0 * a);
                return (out, 1);
            }
            // The stable form: no cancellation between b and the root.
            let q = -0.5 * (b + M::sqrt(disc).copysign(b));
            let (r1, r2) = (q / a, k / q);
            out[0] = r1.min(r2);
            out[1] = r1.max(r2);
            (out, if r1 == r2 { 1 } else { 2 })
        }
        _ => {
            // The derivative's roots split the line into monotone pieces.
            let mut d = [0.0; D];
            for i in 1..=n {
                d[i - 1] = c[i] * i as f64;
            }
            let (crit, nc) = ik_real_roots::<M, D>(&d, n - 1);
            // Cauchy's bound: every root lies within it.
            let bound = 1.0 + (0..n).fold(0.0f64, |m, i| m.max((c[i] / c[n]).abs()));
            let mut ends = [0.0; D];
            let mut ne = 0;
            ends[ne] = -bound;
            ne += 1;
            for &x in &crit[..nc] {
                if x > -bound && x < bound {
                    ends[ne] = x;
                    ne += 1;
                }
            }
            ends[ne] = bound;
            ne += 1;
            let mut len = 0;
            let tiny = 1e-13 * scale;
            for k in 0..ne - 1 {
                let (mut lo, mut hi) = (ends[k], ends[k + 1]);
                let (flo, fhi) = (ik_horner(c, n, lo), ik_horner(c, n, hi));
                // The size of the terms at lo, for the double-root test.
                let mut size = 1.0;
                for _ in 0..n {
                    size *= 1.0 + lo.abs();
                }
                let root = if k > 0 && flo.abs() <= tiny * size {
                    // A double root at the critical point.
                    Some(lo)
                } else if (flo < 0.0) != (fhi < 0.0) {
                    let rising = fhi > flo;
                    let mut x = 0.5 * (lo + hi);
                    for _ in 0..100 {
                        let f = ik_horner(c, n, x);
                        if f == 0.0 {
                            break;
                        }
                        if (f > 0.0) == rising {
                            hi = x;
                        } else {
                            lo = x;
                        }
                        let df = ik_horner(&d, n - 1, x);
                        let step = x - f / df;
                        let next = if step > lo && step < hi {
                            step
                        } else {
                            0.5 * (lo + hi)
                        };
                        if (next - x).abs() <= 4.0 * f64::EPSILON * x.abs().max(1e-300) {
                            x = next;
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
                        let mut size = 1.0;
                        for _ in 0..n {
                            size *= 1.0 + mid.abs();
                        }
                        gap <= 1e-6 * (1.0 + r.abs())
                            || (gap <= 1e-4 * (1.0 + r.abs())
                                && ik_horner(c, n, mid).abs() <= 1e-13 * scale * size)
                    };
                    if !split {
                        out[len] = r;
                        len += 1;
                    }
                }
            }
            (out, len)
        }
    }
}
