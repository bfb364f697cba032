// Sine and cosine of every joint angle of a generated function at once:
// one branch-free loop over the angles that the compiler vectorises, in
// place of one library call per joint. Pasted by dhgen into every module
// (unless `EmitOptions::library_trig`); included by the runtime, whose tests
// hold it to libm's within 2.3e-16. Needs `sin_cos_library`, the library's
// pair, for the arguments it leaves to it.

/// `(sin x_i, cos x_i)` for every `x_i`. Reduction `x = k pi/2 + r` with
/// `|r| <= pi/4` (Cody-Waite: `pi/2 = P1 + P2 + P3`, `P1` and `P2` with 33
/// significant bits, so `k P1` and `k P2` are exact while `|k| < 2^20`),
/// then the Taylor series of `sin r` to `r^17` and of `cos r` to `r^18`
/// (the first terms left out are below 1e-19), and the quadrant `k mod 4`.
/// Arguments of magnitude 1e5 or more, infinities and NaN go to the library.
#[allow(clippy::needless_range_loop, dead_code)] // lanes of parallel arrays; unused without revolute joints
fn sin_cos_joints<const K: usize>(x: [f64; K]) -> ([f64; K], [f64; K]) {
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
        let sr = r + r * z
            * (-1.0 / 6.0
                + z * (1.0 / 120.0
                    + z * (-1.0 / 5040.0
                        + z * (1.0 / 362_880.0
                            + z * (-1.0 / 39_916_800.0
                                + z * (1.0 / 6_227_020_800.0
                                    + z * (-1.0 / 1_307_674_368_000.0 + z * (1.0 / 355_687_428_096_000.0))))))));
        // sin r has the sign of r (this keeps sin(-0) = -0).
        let sr = sr.copysign(r);
        let cr = 1.0
            + z * (-0.5
                + z * (1.0 / 24.0
                    + z * (-1.0 / 720.0
                        + z * (1.0 / 40_320.0
                            + z * (-1.0 / 3_628_800.0
                                + z * (1.0 / 479_001_600.0
                                    + z * (-1.0 / 87_178_291_200.0
                                        + z * (1.0 / 20_922_789_888_000.0 + z * (-1.0 / 6_402_373_705_728_000.0)))))))));
        // The quadrant (saturating and wrapping are harmless: such lanes go to the library).
        let q = k as i32;
        let (a, b) = if q & 1 == 0 { (sr, cr) } else { (cr, sr) };
        s[i] = if q & 2 == 0 { a } else { -a };
        c[i] = if q.wrapping_add(1) & 2 == 0 { b } else { -b };
    }
    for i in 0..K {
        if x[i].abs() >= 1e5 || x[i].is_nan() {
            (s[i], c[i]) = sin_cos_library(x[i]);
        }
    }
    (s, c)
}
