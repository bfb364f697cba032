//! Sine and cosine of every joint angle of a generated function at once:
//! one branch-free loop over the angles that the compiler vectorises, in
//! place of one library call per joint. Every generated function calls it
//! (unless the module is emitted with library trigonometry); the tests hold
//! it to libm's within 2.3e-16.

use super::math::Math;

/// `(sin x_i, cos x_i)` for every `x_i`. Reduction `x = k pi/2 + r` with
/// `|r| <= pi/4` (Cody-Waite: `pi/2 = P1 + P2 + P3`, `P1` and `P2` with 33
/// significant bits, so `k P1` and `k P2` are exact while `|k| < 2^20`),
/// then fdlibm's minimax polynomials for `sin r` (degree 13) and `cos r`
/// (degree 14) on `[-pi/4, pi/4]` (`__kernel_sin`, `__kernel_cos`: their
/// error is below 2^-58) by Estrin's scheme, and the quadrant `k mod 4`
/// applied to the bits (a swap and two sign flips), all of it branch-free
/// so that the loop vectorises. Arguments of magnitude 1e5 or more,
/// infinities and NaN go to the library's `M::sin_cos`.
#[allow(clippy::needless_range_loop)]
// lanes of parallel arrays
// Always inlined in optimised builds: the generated crate's functions sit in
// many codegen units, and a call (arrays in and out through memory) cost
// more than the batch saved (fk and the Jacobian were slower than with
// library calls). Not in debug builds: there the inlined scope, under the
// thousands of nested `let` scopes of a large function, overflows LLVM's
// DWARF writer (rustc crashes) even with line tables only.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn sin_cos_joints<M: Math, const K: usize>(x: [f64; K]) -> ([f64; K], [f64; K]) {
    const P1: f64 = 1.5707963267341256;
    const P2: f64 = 6.077100506303966e-11;
    const P3: f64 = 2.0222662487959506e-21;
    // Adding and subtracting 1.5 * 2^52 rounds to an integer.
    const ROUND: f64 = 6_755_399_441_055_744.0;
    // sin r = r + r z (S1 + S2 z + ... + S6 z^5), z = r^2.
    const S1: f64 = -1.666_666_666_666_663_2e-1;
    const S2: f64 = 8.333_333_333_322_49e-3;
    const S3: f64 = -1.984_126_982_985_795e-4;
    const S4: f64 = 2.755_731_370_707_006_8e-6;
    const S5: f64 = -2.505_076_025_340_686_3e-8;
    const S6: f64 = 1.589_690_995_211_55e-10;
    // cos r = 1 - z/2 + z^2 (C1 + C2 z + ... + C6 z^5).
    const C1: f64 = 4.166_666_666_666_66e-2;
    const C2: f64 = -1.388_888_888_887_411e-3;
    const C3: f64 = 2.480_158_728_947_673e-5;
    const C4: f64 = -2.755_731_435_139_066_3e-7;
    const C5: f64 = 2.087_572_321_298_175e-9;
    const C6: f64 = -1.135_964_755_778_819_5e-11;
    let mut s = [0.0; K];
    let mut c = [0.0; K];
    for i in 0..K {
        // y = 1.5 * 2^52 + k exactly: its mantissa is 2^51 + k, so its low
        // two bits are k mod 4 for either sign of k.
        let y = x[i] * core::f64::consts::FRAC_2_PI + ROUND;
        let k = y - ROUND;
        let quadrant = y.to_bits();
        let r = ((x[i] - k * P1) - k * P2) - k * P3;
        let z = r * r;
        let z2 = z * z;
        let z4 = z2 * z2;
        let ps = (S1 + z * S2) + z2 * (S3 + z * S4) + z4 * (S5 + z * S6);
        // sin r has the sign of r (this keeps sin(-0) = -0).
        let sr = (r + (r * z) * ps).copysign(r);
        let pc = (C1 + z * C2) + z2 * (C3 + z * C4) + z4 * (C5 + z * C6);
        let cr = (1.0 - 0.5 * z) + z2 * pc;
        // By quadrant 0, 1, 2, 3: sin x = sr, cr, -sr, -cr and cos x = cr,
        // -sr, -cr, sr; `odd` is all ones where the two swap.
        let odd = 0u64.wrapping_sub(quadrant & 1);
        let (sb, cb) = (sr.to_bits(), cr.to_bits());
        let a = (cb & odd) | (sb & !odd);
        let b = (sb & odd) | (cb & !odd);
        s[i] = f64::from_bits(a ^ ((quadrant & 2) << 62));
        c[i] = f64::from_bits(b ^ ((quadrant.wrapping_add(1) & 2) << 62));
    }
    for i in 0..K {
        if x[i].abs() >= 1e5 || x[i].is_nan() {
            (s[i], c[i]) = M::sin_cos(x[i]);
        }
    }
    (s, c)
}
