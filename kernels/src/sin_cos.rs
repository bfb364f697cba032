//! Sine and cosine of every joint angle of a generated function at once:
//! one branch-free loop over the angles that the compiler vectorises, in
//! place of one library call per joint. Every generated function calls it
//! (unless the module is emitted with library trigonometry); the tests hold
//! it to libm's within 2.3e-16.

use super::math::Math;

/// `(sin x_i, cos x_i)` for every `x_i`. Reduction `x = k pi/2 + r` with
/// `|r| <= pi/4` (Cody-Waite: `pi/2 = P1 + P2 + P3`, `P1` and `P2` with 33
/// significant bits, so `k P1` and `k P2` are exact while `|k| < 2^20`),
/// then the Taylor series of `sin r` to `r^17` and of `cos r` to `r^18`
/// (the first terms left out are below 1e-19) by Estrin's scheme, and the
/// quadrant `k mod 4`, all in floating point so that the loop vectorises.
/// Arguments of magnitude 1e5 or more, infinities and NaN go to the
/// library's `M::sin_cos`.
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
    let mut s = [0.0; K];
    let mut c = [0.0; K];
    for i in 0..K {
        let k = (x[i] * core::f64::consts::FRAC_2_PI + ROUND) - ROUND;
        let r = ((x[i] - k * P1) - k * P2) - k * P3;
        let z = r * r;
        let z2 = z * z;
        let z4 = z2 * z2;
        // sin r = r (1 - z/3! + z^2/5! - ... + z^8/17!), cos r = 1 - z/2! + ... + z^9/18!,
        // by Estrin's scheme (short dependency chains).
        let s01 = 1.0 - z * (1.0 / 6.0);
        let s23 = 1.0 / 120.0 - z * (1.0 / 5040.0);
        let s45 = 1.0 / 362_880.0 - z * (1.0 / 39_916_800.0);
        let s67 = 1.0 / 6_227_020_800.0 - z * (1.0 / 1_307_674_368_000.0);
        let s8 = 1.0 / 355_687_428_096_000.0;
        let ps = (s01 + z2 * s23) + z4 * ((s45 + z2 * s67) + z4 * s8);
        // sin r has the sign of r (this keeps sin(-0) = -0).
        let sr = (r * ps).copysign(r);
        let c01 = 1.0 - z * 0.5;
        let c23 = 1.0 / 24.0 - z * (1.0 / 720.0);
        let c45 = 1.0 / 40_320.0 - z * (1.0 / 3_628_800.0);
        let c67 = 1.0 / 479_001_600.0 - z * (1.0 / 87_178_291_200.0);
        let c89 = 1.0 / 20_922_789_888_000.0 - z * (1.0 / 6_402_373_705_728_000.0);
        let cr = (c01 + z2 * c23) + z4 * ((c45 + z2 * c67) + z4 * c89);
        // The quadrant m = k mod 4, exactly, in floating point (no ties in
        // the rounding: (k - 1.5) / 4 is never half an integer).
        let m = k - 4.0 * (((k - 1.5) * 0.25 + ROUND) - ROUND);
        let odd = m == 1.0 || m == 3.0;
        let (a, b) = if odd { (cr, sr) } else { (sr, cr) };
        s[i] = if m >= 2.0 { -a } else { a };
        c[i] = if m == 1.0 || m == 2.0 { -b } else { b };
    }
    for i in 0..K {
        if x[i].abs() >= 1e5 || x[i].is_nan() {
            (s[i], c[i]) = M::sin_cos(x[i]);
        }
    }
    (s, c)
}
