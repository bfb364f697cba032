//! The fast path of the quartic's real roots (`polynomial::ik_real_roots_quartic`):
//! the quartic factored into two quadratics through the largest root of its
//! resolvent cubic (Descartes' method), every one of the four roots, real
//! or complex, then polished by Newton's method on the quartic itself and
//! checked. Some root lies within `4 |p(x) / p'(x)|` of any `x`: `p'/p =
//! sum_i 1 / (x - r_i)`, so `|p'/p| <= 4 / min_i |x - r_i|`. A point whose
//! last Newton step is below `IK_QUARTIC_STEP` therefore has a root next to
//! it; with the points (a complex one standing for its conjugate as well)
//! farther apart than `IK_QUARTIC_APART`, each holds one of the four roots,
//! and a real point's root is real (a complex pair near it would put two
//! roots there). Where that does not hold (a double or near-double root, a
//! complex pair near the real axis, a small leading coefficient, q = 0 in
//! the depressed quartic), `None`, and the caller isolates the roots by
//! Descartes' rule of signs instead.

use super::math::Math;

/// The last Newton step of an accepted root, relative to `1 + |x|`.
const IK_QUARTIC_STEP: f64 = 1e-12;

/// How far apart (relative to `1 + |x|`) the four roots must be, and how
/// far a complex pair's imaginary part from 0.
const IK_QUARTIC_APART: f64 = 1e-3;

/// `(p(z), p'(z))` for the quartic `c` at the complex `z = (re, im)`, by
/// Horner's rule.
#[inline(always)]
fn value_and_slope(c: &[f64; 5], z: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let (mut f, mut df) = ((c[4], 0.0), (0.0, 0.0));
    for i in (0..4).rev() {
        let d = mul(df, z);
        df = (d.0 + f.0, d.1 + f.1);
        let v = mul(f, z);
        f = (v.0 + c[i], v.1);
    }
    (f, df)
}

/// Two steps of Newton's method on `c` from the complex `z` (the estimate
/// within about 1e-8, the first step takes it to rounding, the second
/// confirms it): the root, or `None` unless the last step is below
/// `IK_QUARTIC_STEP`.
#[inline(always)]
fn polish_complex(c: &[f64; 5], mut z: (f64, f64)) -> Option<(f64, f64)> {
    let mut step = f64::INFINITY;
    for _ in 0..2 {
        let (f, df) = value_and_slope(c, z);
        let d2 = df.0 * df.0 + df.1 * df.1;
        if d2.is_nan() || d2 <= 0.0 {
            return None;
        }
        // f / df = f conj(df) / |df|^2.
        let s = (
            (f.0 * df.0 + f.1 * df.1) / d2,
            (f.1 * df.0 - f.0 * df.1) / d2,
        );
        z = (z.0 - s.0, z.1 - s.1);
        step = s.0.abs() + s.1.abs();
    }
    (step <= IK_QUARTIC_STEP * (1.0 + z.0.abs() + z.1.abs())).then_some(z)
}

/// `polish_complex` on the real line.
#[inline(always)]
fn polish_real(c: &[f64; 5], mut x: f64) -> Option<f64> {
    let mut step = f64::INFINITY;
    for _ in 0..2 {
        let (mut f, mut df) = (c[4], 0.0);
        for i in (0..4).rev() {
            df = df * x + f;
            f = f * x + c[i];
        }
        if df == 0.0 || df.is_nan() {
            return None;
        }
        step = f / df;
        x -= step;
    }
    (step.abs() <= IK_QUARTIC_STEP * (1.0 + x.abs())).then_some(x)
}

/// A real cube root: an estimate from the exponent's bits (a third of the
/// exponent, within 30 %), then two steps of Halley's iteration `y (y^3 +
/// 2x) / (2y^3 + x)` (cubic convergence: 3e-1, 3e-3, 3e-9; the caller's
/// Newton steps on its cubic take it to rounding).
#[inline(always)]
fn cbrt(x: f64) -> f64 {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() {
        return x;
    }
    // bits / 3 + (1023 - 1023 / 3) << 52: the biased exponent divided by 3.
    let mut y = f64::from_bits(a.to_bits() / 3 + (682u64 << 52));
    for _ in 0..2 {
        let y3 = y * y * y;
        y *= (y3 + 2.0 * a) / (2.0 * y3 + a);
    }
    y.copysign(x)
}

/// The real roots of `c[0] + c[1] x + ... + c[4] x^4`, ascending, where
/// the factorisation's check (module note) holds; `None` elsewhere.
#[inline(always)]
pub fn ik_quartic_by_factors<M: Math>(c: &[f64; 5]) -> Option<([f64; 4], usize)> {
    let size = c.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    // A small leading coefficient: roots near infinity (and NaN).
    if c.iter().any(|x| !x.is_finite()) || c[4].abs() <= 1e-6 * size {
        return None;
    }
    let inv = 1.0 / c[4];
    let (a4, b, c1, d) = (0.25 * c[3] * inv, c[2] * inv, c[1] * inv, c[0] * inv);
    // x = y - a/4: y^4 + p y^2 + q y + r.
    let a2 = a4 * a4;
    let p = b - 6.0 * a2;
    let q = c1 - 2.0 * b * a4 + 8.0 * a2 * a4;
    let r = d - c1 * a4 + b * a2 - 3.0 * a2 * a2;
    // (y^2 + s y + t)(y^2 - s y + u): t + u = p + s^2, s (u - t) = q, t u = r,
    // so z = s^2 solves z^3 + 2p z^2 + (p^2 - 4r) z - q^2 = 0; its largest
    // root is >= 0 (the cubic is -q^2 <= 0 at 0).
    let (ca, cb, cc) = (2.0 * p, p * p - 4.0 * r, -q * q);
    // z = w - ca/3: w^3 + pp w + qq = 0 (Cardano).
    let third = ca / 3.0;
    let pp = cb - ca * third;
    let qq = (2.0 * third * third - cb) * third + cc;
    let disc = 0.25 * qq * qq + pp * pp * pp / 27.0;
    let w = if disc > 0.0 {
        // One real root; the cube root taken without cancellation.
        let u = cbrt(-0.5 * qq - M::sqrt(disc).copysign(qq));
        if u == 0.0 { 0.0 } else { u - pp / (3.0 * u) }
    } else {
        // Three real roots; the largest, 2 sqrt(-pp/3) cos(phi / 3).
        let m = M::sqrt((-pp / 3.0).max(0.0));
        let phi = M::atan2(M::sqrt(-disc), -0.5 * qq);
        2.0 * m * M::cos(phi / 3.0)
    };
    let mut z = w - third;
    // Two Newton steps on the cubic (from above at the largest root).
    for _ in 0..2 {
        let g = ((z + ca) * z + cb) * z + cc;
        let dg = (3.0 * z + 2.0 * ca) * z + cb;
        if dg > 0.0 {
            z -= g / dg;
        }
    }
    let s = M::sqrt(z.max(0.0));
    // q = 0 to rounding (a quartic even about its centre): s is 0 or
    // poorly determined.
    if s.is_nan() || s <= 1e-6 * (1.0 + M::sqrt(p.abs())) {
        return None;
    }
    let t = 0.5 * (p + z - q / s);
    let u = 0.5 * (p + z + q / s);
    // The roots, each (re, im): a complex pair by the member with im > 0.
    let mut roots = [(0.0, 0.0); 4];
    let mut n = 0;
    for (bq, cq) in [(s, t), (-s, u)] {
        let dq = bq * bq - 4.0 * cq;
        if dq >= 0.0 {
            let y1 = -0.5 * (bq + M::sqrt(dq).copysign(bq));
            let y2 = if y1 == 0.0 { 0.0 } else { cq / y1 };
            roots[n] = (polish_real(c, y1 - a4)?, 0.0);
            roots[n + 1] = (polish_real(c, y2 - a4)?, 0.0);
            n += 2;
        } else {
            let z = polish_complex(c, (-0.5 * bq - a4, 0.5 * M::sqrt(-dq)))?;
            // It must stay clear of the real axis.
            if z.1.abs() <= IK_QUARTIC_APART * (1.0 + z.0.abs() + z.1.abs()) {
                return None;
            }
            roots[n] = z;
            n += 1;
        }
    }
    // Every pair apart, the conjugates included.
    for i in 0..n {
        for j in 0..i {
            let (x, y) = (roots[i], roots[j]);
            let sz = 1.0 + x.0.abs() + y.0.abs();
            let near = |im: f64| (x.0 - y.0).abs() + (x.1 - im).abs() <= IK_QUARTIC_APART * sz;
            if near(y.1) || near(-y.1) {
                return None;
            }
        }
    }
    let mut out = [0.0; 4];
    let mut len = 0;
    for &(re, im) in &roots[..n] {
        if im == 0.0 {
            out[len] = re;
            len += 1;
        }
    }
    out[..len].sort_unstable_by(f64::total_cmp);
    Some((out, len))
}
