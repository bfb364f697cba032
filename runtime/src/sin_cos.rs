//! The batched sine and cosine that dhgen pastes into every generated module
//! (`codegen/src/templates/sin_cos.rs`), included here so that its accuracy
//! is tested in one place.

fn sin_cos_library(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

include!("../../codegen/src/templates/sin_cos.rs");

#[cfg(test)]
mod tests {
    use super::sin_cos_joints;
    use crate::rng::SplitMix64;

    /// Against libm on random angles within +-100 rad and +-1e5, at multiples
    /// of pi/4 (the reduction's boundaries), tiny, huge and non-finite values.
    #[test]
    fn batched_sin_cos_matches_the_library() {
        let mut rng = SplitMix64::new(11);
        let mut xs: Vec<f64> = (0..1_000_000)
            .map(|i| {
                let span = if i % 10 == 0 { 1e5 } else { 100.0 };
                rng.uniform(-span, span)
            })
            .collect();
        for k in -400..=400 {
            let x = f64::from(k) * core::f64::consts::FRAC_PI_4;
            xs.extend([x, x.next_up(), x.next_down()]);
        }
        xs.extend([0.0, -0.0, 1e-300, -1e-310, 99_999.9, 1e5, 1e17, -1e300]);
        xs.extend([f64::INFINITY, f64::NEG_INFINITY, f64::NAN]);
        let mut worst = 0.0f64;
        for chunk in xs.chunks(7) {
            let mut x = [0.0; 7];
            x[..chunk.len()].copy_from_slice(chunk);
            let (s, c) = sin_cos_joints(x);
            for i in 0..chunk.len() {
                let (ws, wc) = libm::sincos(x[i]);
                if ws.is_nan() || wc.is_nan() {
                    assert!(s[i].is_nan() && c[i].is_nan(), "sin_cos({})", x[i]);
                    continue;
                }
                worst = worst.max((s[i] - ws).abs()).max((c[i] - wc).abs());
            }
        }
        eprintln!("sin_cos_joints: largest difference from libm {worst:e}");
        assert!(worst < 2.3e-16, "largest difference {worst:e}");
        // Signed zero and exact tiny arguments.
        let (s, c) = sin_cos_joints([-0.0, 1e-300]);
        assert!(s[0] == 0.0 && s[0].is_sign_negative() && c[0] == 1.0);
        assert!(s[1] == 1e-300 && c[1] == 1.0);
    }
}
