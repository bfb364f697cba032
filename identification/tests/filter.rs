//! The filter against its closed-form response, and the differences
//! against the derivatives of known signals.

use dhgen_identification::filter::{Butterworth, differentiate, differentiate2};

/// A sinusoid through the forward-backward filter comes out in phase, scaled
/// by `1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^8)` (the Butterworth
/// magnitude squared), in the middle of the record and at its ends.
#[test]
fn filtfilt_scales_sinusoids_by_the_butterworth_response_without_lag() {
    let (fs, fc) = (1000.0, 10.0);
    let filter = Butterworth::lowpass(fc, fs).unwrap();
    for f in [0.5, 2.0, 8.0, 10.0, 14.0, 30.0] {
        let want = 1.0
            / (1.0
                + ((std::f64::consts::PI * f / fs).tan() / (std::f64::consts::PI * fc / fs).tan())
                    .powi(8));
        let x: Vec<f64> = (0..20_000)
            .map(|k| (2.0 * std::f64::consts::PI * f * k as f64 / fs + 0.3).sin())
            .collect();
        let y = filter.filtfilt(&x);
        let off = |from: usize, to: usize| {
            (from..to)
                .map(|k| (y[k] - want * x[k]).abs())
                .fold(0.0f64, f64::max)
        };
        // Past the padding, the response is the closed form's; nearer the
        // ends (but past `edge`), the reflection's kink leaves a trace.
        let (pad, edge, m) = (filter.padding(), filter.edge(), x.len());
        let (middle, ends) = (off(pad, m - pad), off(edge, m - edge));
        assert!(middle < 1e-6, "{f} Hz: off by {middle:e} (gain {want})");
        assert!(ends < 1e-3, "{f} Hz: off by {ends:e} near the ends");
    }
}

/// A constant and a ramp pass unchanged (the steady-state start and the odd
/// reflection), to the decay of the start-up transient, end to end.
#[test]
fn filtfilt_keeps_constants_and_ramps() {
    let filter = Butterworth::lowpass(5.0, 200.0).unwrap();
    let x: Vec<f64> = (0..2000).map(|k| 1.5 + 0.01 * k as f64).collect();
    let y = filter.filtfilt(&x);
    let worst = x
        .iter()
        .zip(&y)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-6, "{worst:e}");
}

/// A cutoff at or above the Nyquist frequency, or not positive, has no filter.
#[test]
fn cutoffs_outside_the_band_are_refused() {
    assert!(Butterworth::lowpass(500.0, 1000.0).is_none());
    assert!(Butterworth::lowpass(0.0, 1000.0).is_none());
    assert!(Butterworth::lowpass(f64::NAN, 1000.0).is_none());
}

/// The differences of sin(t) are cos(t) and -sin(t) to second order in the
/// step, ends included.
#[test]
fn differences_are_second_order() {
    let err = |h: f64| {
        let x: Vec<f64> = (0..200).map(|k| (k as f64 * h).sin()).collect();
        let (d, dd) = (differentiate(&x, h), differentiate2(&x, h));
        (0..200).fold((0.0f64, 0.0f64), |(a, b), k| {
            let t = k as f64 * h;
            (
                a.max((d[k] - t.cos()).abs()),
                b.max((dd[k] + t.sin()).abs()),
            )
        })
    };
    let (coarse, fine) = (err(0.01), err(0.005));
    // Halving the step quarters the error.
    assert!(
        coarse.0 / fine.0 > 3.5 && coarse.1 / fine.1 > 3.5,
        "{coarse:?} {fine:?}"
    );
    assert!(fine.0 < 1e-4 && fine.1 < 1e-3, "{fine:?}");
}
