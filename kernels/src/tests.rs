//! The kernels held to libm and to brute force: the batched sine and cosine
//! and atan2 against the library, the angle wrapping against a search over
//! whole turns, the generator's range.

extern crate std;

use std::vec::Vec;
use std::{eprintln, vec};

use crate::Math;
use crate::rng::SplitMix64;
use crate::rotations::{IK_MAX_ANGLES, IkAngles};
use crate::sin_cos::sin_cos_joints;
use crate::solutions::ik_wrap;

/// libm as the kernels' maths library.
struct Libm;

impl Math for Libm {
    fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    fn sin(x: f64) -> f64 {
        libm::sin(x)
    }
    fn cos(x: f64) -> f64 {
        libm::cos(x)
    }
    fn atan2(y: f64, x: f64) -> f64 {
        libm::atan2(y, x)
    }
    fn sin_cos(x: f64) -> (f64, f64) {
        libm::sincos(x)
    }
}

/// The closed-form solvers' batched atan2 against libm's, on random
/// directions over 61 decades of magnitude, the octant and reduction
/// boundaries, and the special values (zeros, infinities, NaN, huge).
#[test]
fn batched_atan2_matches_the_library() {
    let mut rng = SplitMix64::new(7);
    let mut worst = 0.0f64;
    let mut pairs = Vec::new();
    for i in 0..1_000_000 {
        let scale = 10f64.powi((i % 61) - 30);
        pairs.push((
            rng.uniform(-1.0, 1.0) * scale,
            rng.uniform(-1.0, 1.0) * scale,
        ));
    }
    for k in 0..=8 {
        let t = 0.125 * f64::from(k);
        pairs.extend([(t, 1.0), (1.0, t), (-t, -1.0), (-1.0, t)]);
    }
    let special = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        1e305,
        -1e-310,
    ];
    for &y in &special {
        for &x in &special {
            pairs.push((y, x));
        }
    }
    for chunk in pairs.chunks(IK_MAX_ANGLES) {
        let mut batch = IkAngles::new();
        let idx: Vec<usize> = chunk.iter().map(|&(y, x)| batch.add(y, x)).collect();
        let out = batch.solve::<Libm>();
        for (&(y, x), &i) in chunk.iter().zip(&idx) {
            let want = libm::atan2(y, x);
            let got = out[i];
            assert!(
                want.is_nan() == got.is_nan(),
                "atan2({y}, {x}): {got} vs {want}"
            );
            if !want.is_nan() {
                assert!(
                    got.is_sign_negative() == want.is_sign_negative() || got == 0.0,
                    "sign of atan2({y}, {x})"
                );
                worst = worst.max((got - want).abs());
            }
        }
    }
    eprintln!("batched atan2: largest difference from libm {worst:e}");
    assert!(worst < 1e-15, "largest difference {worst:e}");
}

/// `ik_wrap` against a search over whole turns: the representative in
/// the limits nearest their middle where one exists, else the one
/// nearest the middle (nearest 0 without finite limits), for narrow,
/// exactly 2 pi wide, wide and half-open limits and angles up to 40 rad.
#[test]
fn wrap_matches_a_search_over_turns() {
    let two_pi = 2.0 * core::f64::consts::PI;
    let pi = core::f64::consts::PI;
    let mut rng = SplitMix64::new(11);
    let mut limit_sets = vec![
        [-pi, pi],
        [0.0, two_pi],
        [f64::NEG_INFINITY, f64::INFINITY],
        [-1.0, f64::INFINITY],
    ];
    for _ in 0..200 {
        let lo = rng.uniform(-8.0, 8.0);
        limit_sets.push([lo, lo + rng.uniform(0.0, 14.0)]);
    }
    for [lo, hi] in limit_sets {
        let finite = lo.is_finite() && hi.is_finite();
        let mid = if finite { 0.5 * (lo + hi) } else { 0.0 };
        for i in 0..500 {
            // Random angles, and the limits themselves moved by whole turns.
            let t = match i % 4 {
                0 if lo.is_finite() => lo + two_pi * f64::from(i % 7) - 3.0 * two_pi,
                1 if hi.is_finite() => hi - two_pi * f64::from(i % 5),
                _ => rng.uniform(-40.0, 40.0),
            };
            let candidates: Vec<f64> = (-12..=12).map(|k| t - two_pi * f64::from(k)).collect();
            let dist = |x: &f64| (x - mid).abs();
            let inside: Vec<f64> = candidates
                .iter()
                .copied()
                .filter(|x| *x >= lo - 1e-12 && *x <= hi + 1e-12)
                .collect();
            let got = ik_wrap(t, lo, hi);
            if finite && !inside.is_empty() {
                // Inside the limits (to rounding), and no other turn nearer the middle.
                assert!(
                    got >= lo - 1e-12 && got <= hi + 1e-12,
                    "wrap({t}) = {got} outside [{lo}, {hi}]"
                );
                let best = inside.iter().map(dist).fold(f64::INFINITY, f64::min);
                assert!(
                    dist(&got) <= best + 1e-9,
                    "wrap({t}) = {got}, nearer the middle of [{lo}, {hi}] exists"
                );
            } else {
                let best = candidates.iter().map(dist).fold(f64::INFINITY, f64::min);
                assert!(
                    dist(&got) <= best + 1e-9,
                    "wrap({t}) = {got} not the turn nearest {mid}"
                );
                if !finite && hi.is_finite() == lo.is_finite() {
                    assert!(
                        got.abs() <= pi + 1e-12,
                        "wrap({t}) = {got} outside [-pi, pi]"
                    );
                }
            }
            // Always a whole number of turns away.
            let turns = (t - got) / two_pi;
            assert!(
                (turns - turns.round()).abs() < 1e-9,
                "wrap({t}) = {got} is not t - 2 pi k"
            );
        }
    }
    assert!(ik_wrap(f64::NAN, -1.0, 1.0).is_nan());
    assert_eq!(ik_wrap(1e300, -1.0, 1.0), 1e300);
}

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
        let (s, c) = sin_cos_joints::<Libm, 7>(x);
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
    let (s, c) = sin_cos_joints::<Libm, 2>([-0.0, 1e-300]);
    assert!(s[0] == 0.0 && s[0].is_sign_negative() && c[0] == 1.0);
    assert!(s[1] == 1e-300 && c[1] == 1.0);
}

/// Uniform values fill [0, 1) with the right mean; seeds differ.
#[test]
fn unit_values_fill_the_interval() {
    let mut r = SplitMix64::new(1);
    let v: [f64; 1000] = r.array(0.0, 1.0);
    assert!(v.iter().all(|x| (0.0..1.0).contains(x)));
    let mean = v.iter().sum::<f64>() / 1000.0;
    assert!((mean - 0.5).abs() < 0.05, "{mean}");
    assert_ne!(SplitMix64::new(1).next_u64(), SplitMix64::new(2).next_u64());
}

/// A random unit vector.
fn unit(rng: &mut SplitMix64) -> [f64; 3] {
    loop {
        let v = [
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        ];
        let n = libm::sqrt(crate::subproblems::ik_dot(v, v));
        if n > 0.1 && n <= 1.0 {
            return v.map(|x| x / n);
        }
    }
}

fn trig(t: f64) -> (f64, f64) {
    (libm::cos(t), libm::sin(t))
}

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() < tol)
}

/// The Paden-Kahan subproblems on random data built from known angles: each
/// returns the angle (pair) the data came from among its roots, every root
/// satisfies its equation, and an impossible instance gives no root.
#[test]
fn subproblems_recover_the_angles_they_were_built_from() {
    use crate::subproblems::{ik_dot, ik_rot, ik_sp1, ik_sp2, ik_sp3, ik_sp4, ik_sub};
    let mut rng = SplitMix64::new(0x5b);
    let same = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9;
    for _ in 0..20_000 {
        let (k, k2, h) = (unit(&mut rng), unit(&mut rng), unit(&mut rng));
        // Magnitudes from 1e-3 to 1e3: the tolerances are relative.
        let s = libm::pow(10.0, rng.uniform(-3.0, 3.0));
        let p1 = unit(&mut rng).map(|x| x * s * rng.uniform(0.1, 2.0));
        let p2 = unit(&mut rng).map(|x| x * s * rng.uniform(0.1, 2.0));
        let (t1, t2) = (trig(rng.uniform(-3.0, 3.0)), trig(rng.uniform(-3.0, 3.0)));
        // SP1: rot(k, t) p1 = p2 exactly.
        let target = ik_rot(k, t1, p1);
        assert!(same(ik_sp1::<Libm>(k, p1, target), t1));
        // SP4: h . rot(k, t) p1 = d.
        let d = ik_dot(h, target);
        let (roots, n) = ik_sp4::<Libm>(h, k, p1, d, 0.0);
        assert!(roots[..n].iter().any(|r| same(*r, t1)));
        for r in &roots[..n] {
            assert!((ik_dot(h, ik_rot(k, *r, p1)) - d).abs() < 1e-9 * s);
        }
        // SP3: |rot(k, t) p1 - p2| = d.
        let dist = libm::sqrt(ik_dot(ik_sub(target, p2), ik_sub(target, p2)));
        let (roots, n) = ik_sp3::<Libm>(k, p1, p2, dist, 0.0);
        assert!(roots[..n].iter().any(|r| same(*r, t1)));
        for r in &roots[..n] {
            let e = ik_sub(ik_rot(k, *r, p1), p2);
            assert!((libm::sqrt(ik_dot(e, e)) - dist).abs() < 1e-9 * s);
        }
        // SP3 beyond the range of distances has no root.
        let far = 3.0 * (libm::sqrt(ik_dot(p1, p1)) + libm::sqrt(ik_dot(p2, p2)));
        assert_eq!(ik_sp3::<Libm>(k, p1, p2, far, 0.0).1, 0);
        // SP2: rot(k, t1) p1 = rot(k2, t2) q with q = rot(k2, -t2) rot(k, t1) p1.
        let q = ik_rot(k2, (t2.0, -t2.1), target);
        let (pairs, n) = ik_sp2::<Libm>(k, p1, k2, q, 0.0);
        assert!(pairs[..n].iter().any(|(a, b)| same(*a, t1) && same(*b, t2)));
        for (a, b) in &pairs[..n] {
            assert!(close(ik_rot(k, *a, p1), ik_rot(k2, *b, q), 1e-9 * s));
        }
    }
}

/// The doubt of a calibrated arm's nominal table: SP4 `h . rot(k, t) p = d`
/// is `|h_perp| |p_perp| cos(t - t0) = d - (h.k)(k.p)`, so with the right
/// side `|h_perp| |p_perp| cos(delta)` its two roots lie `2 delta` apart.
/// Doubt where `|h_perp| |p_perp| sin delta` is small against `|h| |p|` (a
/// tangency, or a short lever and roots not far apart), the range missed by less
/// than three slacks of `|h| |p|`, or `p` nearly on `k` (also through SP2); none
/// elsewhere, and never with no slack. Rough roots (`IK_ROUGH`, exact tables)
/// within 1e-5 of a tangency or of the axis, and not at 1e-3.
#[test]
fn subproblems_note_doubt_near_singular_configurations() {
    use crate::subproblems::{IkNotes, ik_axpy, ik_dot, ik_sp2_noted, ik_sp4_noted};
    let mut rng = SplitMix64::new(0xd0);
    let slack = 1e-3;
    let notes = |h, k, p, d, slack| {
        let mut notes = IkNotes::default();
        ik_sp4_noted::<Libm>(h, k, p, d, slack, &mut notes);
        notes
    };
    let noted = |h, k, p, d, slack| notes(h, k, p, d, slack).doubt;
    let rough = |h, k, p, d| notes(h, k, p, d, 0.0).rough;
    let mut checked = 0;
    for _ in 0..2_000 {
        let (h, k) = (unit(&mut rng), unit(&mut rng));
        let p = unit(&mut rng).map(|x| x * rng.uniform(0.1, 2.0));
        let perp = |v: [f64; 3]| ik_axpy(v, -ik_dot(k, v), k);
        let amp = libm::sqrt(ik_dot(perp(h), perp(h)) * ik_dot(perp(p), perp(p)));
        // Axes far from aligned only: the alignment is checked below.
        if amp * amp < 0.01 * ik_dot(p, p) {
            continue;
        }
        checked += 1;
        let base = ik_dot(h, k) * ik_dot(k, p);
        let at = |c: f64| base + amp * c;
        // The roots move by db / (amp sin delta) under an error db of the
        // right side: doubt where amp sin delta is within 0.02 of |h| |p|.
        let beyond = libm::sqrt(ik_dot(p, p)) / amp;
        let sensitive = |lever: f64| libm::cos(libm::asin(lever * libm::sqrt(ik_dot(p, p)) / amp));
        for (cos_delta, doubtful) in [
            (libm::cos(0.01), true),
            (sensitive(0.015), true),
            (sensitive(0.03), false),
            (libm::cos(0.5), false),
            (1.0 + 1.5 * slack, true),
            // Beyond the range amp: a miss of m slack |h| |p| (the terms'
            // size, whose calibration error the right side carries).
            (1.0 + 2.5 * slack * beyond, true),
            (1.0 + 5.0 * slack * beyond, false),
            (-(1.0 + 1.5 * slack), true),
            (-(1.0 + 2.5 * slack * beyond), true),
        ] {
            assert_eq!(
                noted(h, k, p, at(cos_delta), slack),
                doubtful,
                "cos delta {cos_delta}"
            );
            assert!(!noted(h, k, p, at(cos_delta), 0.0));
        }
        assert!(rough(h, k, p, at(libm::cos(3e-6))));
        assert!(rough(h, k, p, at(-libm::cos(3e-6))));
        assert!(!rough(h, k, p, at(libm::cos(1e-3))));
        // p within 1e-3 of the axis: the angle barely moves the left side.
        let on_axis = ik_axpy(k, 1e-3, perp(p));
        assert!(noted(h, k, on_axis, ik_dot(h, k), slack));
        assert!(!rough(h, k, on_axis, ik_dot(h, k)));
        assert!(rough(h, k, ik_axpy(k, 3e-6, perp(p)), ik_dot(h, k)));
        // SP2 is two SP4: a wrist with its vector nearly on the first axis.
        let mut wrist = IkNotes::default();
        ik_sp2_noted::<Libm>(k, on_axis, h, ik_axpy(h, 1e-3, perp(h)), slack, &mut wrist);
        assert!(wrist.doubt);
    }
    assert!(checked > 1_000, "{checked} cases");
}

/// The quartic's real roots: polynomials built from known real roots (and a
/// complex pair, which must give none), double roots included, found to
/// 1e-9 relative.
#[test]
fn real_roots_of_quartics_built_from_their_roots() {
    use crate::polynomial::ik_real_roots_quartic;
    let mut rng = SplitMix64::new(0x4);
    // (x - r) times a polynomial of degree k, coefficients ascending.
    let times = |p: [f64; 5], r: f64| {
        let mut q = [0.0; 5];
        for i in (0..5).rev() {
            q[i] = if i > 0 { p[i - 1] } else { 0.0 } - r * p[i];
        }
        q
    };
    for case in 0..20_000 {
        let real = case % 3; // 0: four real roots, 1: two real and a complex pair, 2: a double root
        let mut r: Vec<f64> = (0..4).map(|_| rng.uniform(-5.0, 5.0)).collect();
        if real == 2 {
            r[1] = r[0];
        }
        let mut p = [1.0, 0.0, 0.0, 0.0, 0.0];
        let wanted: Vec<f64> = if real == 1 {
            // (x - r0)(x - r1)((x - u)^2 + v^2), v > 0.
            p = times(times(p, r[0]), r[1]);
            let (u, v) = (r[2], rng.uniform(0.5, 3.0));
            let quad = [u * u + v * v, -2.0 * u, 1.0];
            let mut q = [0.0; 5];
            for i in 0..3 {
                for j in 0..3 {
                    if i + j < 5 {
                        q[i + j] += p[i] * quad[j];
                    }
                }
            }
            p = q;
            r[..2].to_vec()
        } else {
            for &x in &r {
                p = times(p, x);
            }
            r.clone()
        };
        let scale = rng.uniform(0.1, 10.0);
        let p = p.map(|c| c * scale);
        let (roots, n) = ik_real_roots_quartic::<Libm>(&p);
        let mut want = wanted.clone();
        want.sort_by(f64::total_cmp);
        want.dedup_by(|a, b| (*a - *b).abs() < 1e-6 * (1.0 + a.abs()));
        // Roots closer than 1e-2 (relative) are an ill-conditioned cluster:
        // their count may differ, each root found must still be near a true
        // one; a double root is found to about sqrt(eps).
        let clustered = want
            .windows(2)
            .any(|w| w[1] - w[0] < 1e-2 * (1.0 + w[1].abs()));
        let tol = if clustered {
            1e-2
        } else if real == 2 {
            1e-5
        } else {
            1e-9
        };
        for &x in &roots[..n] {
            let near = want.iter().any(|w| (x - w).abs() < tol * (1.0 + w.abs()));
            assert!(
                near,
                "case {case}: root {x} not among {want:?} ({:?})",
                &roots[..n]
            );
        }
        if !clustered {
            assert_eq!(
                n,
                want.len(),
                "case {case}: {:?} against {want:?}",
                &roots[..n]
            );
        }
    }
}

/// The quartic's fast path (the factorisation, every root checked) against
/// the isolation by Descartes' rule (`ik_real_roots_line`), an independent
/// method, on quartics of every kind: built from roots (four real, two real
/// and a complex pair, two complex pairs, a near-double root, a complex
/// pair near the axis) and with random coefficients. Where the fast path
/// answers, both give the same roots to 1e-11 (relative); it must answer on
/// the well-separated ones, and may decline on the clustered.
#[test]
fn quartic_factorisation_agrees_with_isolation() {
    use crate::polynomial::{IK_QUARTIC_HUGE, ik_real_roots_line};
    use crate::quartic::ik_quartic_by_factors;
    let mut rng = SplitMix64::new(0x51);
    let mul = |a: &[f64], b: &[f64]| {
        let mut q = [0.0; 5];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                q[i + j] += x * y;
            }
        }
        q
    };
    let (mut answered, mut separated) = (0, 0);
    for case in 0..30_000 {
        let kind = case % 6;
        let r: Vec<f64> = (0..4).map(|_| rng.uniform(-4.0, 4.0)).collect();
        let v = rng.uniform(0.3, 3.0);
        let pair = |u: f64, v: f64| [u * u + v * v, -2.0 * u, 1.0];
        let real = |a: f64, b: f64| [a * b, -(a + b), 1.0];
        let p = match kind {
            0 => mul(&real(r[0], r[1]), &real(r[2], r[3])),
            1 => mul(&real(r[0], r[1]), &pair(r[2], v)),
            2 => mul(&pair(r[0], v), &pair(r[1], rng.uniform(0.3, 3.0))),
            3 => mul(
                &real(r[0], r[0] + rng.uniform(-1e-5, 1e-5)),
                &real(r[2], r[3]),
            ),
            4 => mul(&real(r[0], r[1]), &pair(r[2], rng.uniform(1e-8, 1e-4))),
            _ => core::array::from_fn(|_| rng.uniform(-1.0, 1.0)),
        };
        let scale = rng.uniform(0.1, 10.0);
        let p = p.map(|c| c * scale);
        let mut want: Vec<f64> = ik_real_roots_line::<Libm, 5>(&p)
            .as_slice()
            .iter()
            .copied()
            .filter(|x| x.abs() <= IK_QUARTIC_HUGE)
            .collect();
        want.sort_by(f64::total_cmp);
        let apart = want
            .windows(2)
            .all(|w| w[1] - w[0] > 1e-2 * (1.0 + w[1].abs()));
        let clear = kind <= 2;
        if apart && clear {
            separated += 1;
        }
        let Some((roots, n)) = ik_quartic_by_factors::<Libm>(&p) else {
            continue;
        };
        answered += 1;
        assert_eq!(
            n,
            want.len(),
            "case {case}: {:?} against {want:?}",
            &roots[..n]
        );
        for (x, w) in roots[..n].iter().zip(&want) {
            assert!(
                (x - w).abs() <= 1e-11 * (1.0 + w.abs()),
                "case {case}: {:?} against {want:?}",
                &roots[..n]
            );
        }
    }
    // The fast path takes nearly every quartic whose roots are apart.
    assert!(
        answered * 100 >= separated * 95,
        "answered {answered} of {separated}"
    );
}

/// Every real root of degree-16 polynomials built from their roots: real
/// ones anywhere on the line (inside and outside `[-1, 1]`, up to 60 away),
/// complex pairs (which must give none, some close to the axis), double
/// roots, nearly even polynomials (roots in pairs r, -r); found to 1e-9 relative (or as well as their condition allows), a
/// double root to 1e-5, once or as a pair within 1e-6.
#[test]
fn real_roots_of_eliminants_built_from_their_roots() {
    use crate::polynomial::{IK_ELIMINANT_DEGREE, ik_real_roots_line};
    const N: usize = IK_ELIMINANT_DEGREE;
    let mut rng = SplitMix64::new(0x16);
    // p times (x^2 + b x + c) (or times (x - r) with `quad = [-r, 1, 0]`).
    let times = |p: &[f64; N + 1], quad: [f64; 3]| {
        let mut q = [0.0; N + 1];
        for i in 0..=N {
            for (j, &f) in quad.iter().enumerate() {
                if i + j <= N {
                    q[i + j] += p[i] * f;
                }
            }
        }
        q
    };
    let (mut found, mut complex_pairs, mut counted) = (0, 0, 0);
    for case in 0..20_000 {
        let pairs = case % 9; // complex pairs; the rest real roots
        let mut p = [0.0; N + 1];
        p[0] = 1.0;
        let mut want = Vec::new();
        // Every seventh polynomial nearly even (its roots in pairs r, -r, as
        // a symmetric arm's eliminant has them), p'(0) zero to rounding.
        let even = case % 7 == 3;
        let mut k = 0;
        for _ in 0..if even { pairs / 2 } else { pairs } {
            let u = rng.uniform(-3.0, 3.0);
            // Some pairs close to the real axis.
            let v = if rng.uniform(0.0, 1.0) < 0.2 {
                rng.uniform(1e-3, 1e-2)
            } else {
                rng.uniform(0.05, 2.0)
            };
            p = times(&p, [u * u + v * v, -2.0 * u, 1.0]);
            complex_pairs += 1;
            k += 2;
            if even {
                p = times(&p, [u * u + v * v, 2.0 * u, 1.0]);
                complex_pairs += 1;
                k += 2;
            }
        }
        while k < N {
            let r = match rng.uniform(0.0, 1.0) {
                w if w < 0.6 => rng.uniform(-1.0, 1.0),
                w if w < 0.9 => rng.uniform(-5.0, 5.0),
                _ => rng.uniform(-60.0, 60.0),
            };
            if even {
                p = times(&p, [-r * r, 0.0, 1.0]);
                want.extend([r, -r]);
                k += 2;
                continue;
            }
            p = times(&p, [-r, 1.0, 0.0]);
            want.push(r);
            k += 1;
            if case % 5 == 0 && k < N {
                // A double root.
                p = times(&p, [-r, 1.0, 0.0]);
                k += 1;
            }
        }
        if even {
            let big = p.iter().fold(0.0f64, |m, c| m.max(c.abs()));
            for c in p.iter_mut().skip(1).step_by(2) {
                *c = 1e-16 * big * rng.uniform(-1.0, 1.0);
            }
        }
        let scale = rng.uniform(0.1, 10.0);
        let p = p.map(|c| c * scale);
        let roots = ik_real_roots_line::<Libm, { N + 1 }>(&p);
        let mut got = roots.as_slice().to_vec();
        got.sort_by(f64::total_cmp);
        want.sort_by(f64::total_cmp);
        want.dedup_by(|a, b| (*a - *b).abs() < 1e-6 * (1.0 + a.abs()));
        // A root's condition: the size of the terms over |r p'(r)| (a
        // complex pair near the axis or a close real root makes it large);
        // the coefficients are rounded, so a root is found to about 1e-16
        // of it.
        // p, p', p''/2 and the size of its rounding error at r: that of the
        // coefficients' sum on [-1, 1] (the search's basis there), times
        // r^16 beyond (the reversed polynomial's).
        let sum = p.iter().fold(0.0, |s, c| s + c.abs());
        let horner = |r: f64| {
            let (mut v, mut d, mut h) = (0.0, 0.0, 0.0);
            for &c in p.iter().rev() {
                h = h * r + d;
                d = d * r + v;
                v = v * r + c;
            }
            (v, d, h, sum * r.abs().max(1.0).powi(N as i32))
        };
        let double = case % 5 == 0 && !even;
        // The error rounding alone causes, relative: eps times the size of
        // the terms over |r p'(r)| at a simple root, sqrt(eps size / |p''/2|)
        // at a double one.
        let expected = |r: f64| {
            let (_, d, h, size) = horner(r);
            let scale = 1.0 + r.abs();
            if double {
                (1e-16 * size / h.abs()).sqrt() / scale
            } else {
                1e-16 * size / (scale * d.abs())
            }
        };
        // Where p vanishes to rounding (a complex pair so near the axis that
        // it cannot be told from a double root, or a stretch of such pairs)
        // a root found counts.
        let vanishes = |x: f64| {
            let (v, _, _, size) = horner(x);
            v.abs() <= 1e-13 * size
        };
        let tol = |r: f64| if double { 1e-5 } else { 1e-9 } + 100.0 * expected(r);
        // Ill-conditioned roots (rounding alone moves them by more than
        // 1e-7, or two closer than 1e-3: a pair that close, with p vanishing
        // to rounding between them, is one double root): their count may
        // differ, each root found must still be near a true one.
        let ill = want.iter().any(|&r| expected(r) > 1e-7)
            || want
                .windows(2)
                .any(|w| w[1] - w[0] < 1e-3 * (1.0 + w[1].abs()));
        let mut pseudo = false;
        for &x in &got {
            let near = want.iter().any(|&w| {
                (x - w).abs() < tol(w).max(if ill { 1e-2 } else { 0.0 }) * (1.0 + w.abs())
            });
            pseudo |= !near;
            assert!(
                near || vanishes(x),
                "case {case}: root {x} not among {want:?} ({got:?})"
            );
        }
        // A double root comes out once, or twice within about sqrt(eps).
        got.dedup_by(|a, b| (*a - *b).abs() < 1e-6 * (1.0 + a.abs()));
        if !ill && !pseudo {
            assert_eq!(
                got.len(),
                want.len(),
                "case {case}: {got:?} against {want:?}"
            );
            counted += 1;
        }
        found += got.len();
    }
    eprintln!(
        "degree 16: {found} real roots found, {complex_pairs} complex pairs, the count checked in {counted} of 20000 cases"
    );
    assert!(counted > 15_000, "{counted}");
}

/// The pose of a product-of-exponentials chain at `q` (an independent
/// forward kinematics: rotation matrices by Rodrigues' formula).
fn chain_fk(c: &crate::tables::IkChain, q: &[f64; 6]) -> [[f64; 4]; 4] {
    let mul = |a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]| -> [[f64; 3]; 3] {
        core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
    };
    let rodrigues = |h: [f64; 3], t: f64| -> [[f64; 3]; 3] {
        let (c, s) = trig(t);
        let k = [[0.0, -h[2], h[1]], [h[2], 0.0, -h[0]], [-h[1], h[0], 0.0]];
        let k2 = mul(&k, &k);
        core::array::from_fn(|i| {
            core::array::from_fn(|j| {
                f64::from(u8::from(i == j)) + s * k[i][j] + (1.0 - c) * k2[i][j]
            })
        })
    };
    let mut r = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut p = c.p[0];
    for (i, &qi) in q.iter().enumerate() {
        r = mul(&r, &rodrigues(c.h[i], qi));
        for a in 0..3 {
            p[a] += (0..3).map(|b| r[a][b] * c.p[i + 1][b]).sum::<f64>();
        }
    }
    let r = mul(&r, &c.r6t);
    core::array::from_fn(|i| {
        if i == 3 {
            [0.0, 0.0, 0.0, 1.0]
        } else {
            [r[i][0], r[i][1], r[i][2], p[i]]
        }
    })
}

/// The geometric Jacobian of a product-of-exponentials chain at `q` (rows:
/// the tool origin's velocity, then the angular velocity, world frame), from
/// the kernel's own (checked against `chain_fk` by
/// `chain_pose_matches_the_forward_kinematics_and_its_differences`).
fn chain_jacobian(c: &crate::tables::IkChain, q: &[f64; 6]) -> [[f64; 6]; 6] {
    crate::polish::ik_chain_pose::<Libm>(c, &[false; 6], q).2
}

/// A chain of random unit axes and offsets up to 0.5 m, the tool frame
/// unrotated.
fn random_chain(rng: &mut SplitMix64) -> crate::tables::IkChain {
    crate::tables::IkChain {
        h: core::array::from_fn(|_| unit(rng)),
        p: core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-0.5, 0.5))),
        r6t: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        reversed: false,
        slack: 0.0,
    }
}

/// The polish's error of a pose from a target: a pose moved from the target
/// by a small translation `d` and a small rotation `w` (`R_c = rot(w) R_t`,
/// Rodrigues' matrix) has the error `(d, -w)` to second order (the error is
/// what moves the pose back), with its largest entry; at the target itself
/// 0; a half turn from it (where the skew part vanishes too) and a NaN pose
/// never count as converged.
#[test]
fn polish_error_is_the_small_motion_back_to_the_target() {
    use crate::polish::{IK_POLISH_TOLERANCE, ik_error};
    let mut rng = SplitMix64::new(0xe7);
    for _ in 0..200 {
        let chain = random_chain(&mut rng);
        let q: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let t = chain_fk(&chain, &q);
        assert!(ik_error(&t, &t).1 < IK_POLISH_TOLERANCE);
        let size = rng.uniform(1e-7, 1e-4);
        let axis = unit(&mut rng);
        let w: [f64; 3] = core::array::from_fn(|i| size * axis[i]);
        let d: [f64; 3] = core::array::from_fn(|_| rng.uniform(-size, size));
        let turn = |angle: f64, d: [f64; 3]| -> [[f64; 4]; 4] {
            let (c, s) = trig(angle);
            let k = [
                [0.0, -axis[2], axis[1]],
                [axis[2], 0.0, -axis[0]],
                [-axis[1], axis[0], 0.0],
            ];
            let rot: [[f64; 3]; 3] = core::array::from_fn(|i| {
                core::array::from_fn(|j| {
                    let k2: f64 = (0..3).map(|m| k[i][m] * k[m][j]).sum();
                    f64::from(u8::from(i == j)) + s * k[i][j] + (1.0 - c) * k2
                })
            });
            core::array::from_fn(|i| {
                core::array::from_fn(|j| match (i, j) {
                    (3, _) => t[3][j],
                    (_, 3) => t[i][3] + d[i],
                    _ => (0..3).map(|m| rot[i][m] * t[m][j]).sum(),
                })
            })
        };
        let (e, worst) = ik_error(&turn(size, d), &t);
        let want = [-d[0], -d[1], -d[2], -w[0], -w[1], -w[2]];
        for (got, want) in e.iter().zip(want) {
            assert!((got - want).abs() < 1e-3 * size, "{e:?} against {want:?}");
        }
        let big = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!((worst - big).abs() < 1e-3 * size, "{worst} against {big}");
        // The half turn exactly at the target's position.
        let flipped = turn(core::f64::consts::PI, [0.0; 3]);
        assert!(ik_error(&flipped, &t).1 > 1.0, "a half turn converged");
        let mut nan = t;
        nan[1][2] = f64::NAN;
        assert!(ik_error(&nan, &t).1 > 1.0, "a NaN pose converged");
    }
}

/// The polish's pose of a chain (`R_06`, `p_0T`) is `chain_fk`'s (Rodrigues'
/// matrices multiplied out) before the tool rotation, and its Jacobian is
/// the central difference of `chain_fk` (velocity of the tool origin, and
/// the angular velocity `dR R^T`), on random chains and configurations.
#[test]
fn chain_pose_matches_the_forward_kinematics_and_its_differences() {
    let mut rng = SplitMix64::new(0x5e);
    let h = 1e-6;
    for _ in 0..50 {
        let chain = random_chain(&mut rng);
        let q: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let (r, p, jac) = crate::polish::ik_chain_pose::<Libm>(&chain, &[false; 6], &q);
        let f = chain_fk(&chain, &q);
        for i in 0..3 {
            assert!(
                (p[i] - f[i][3]).abs() < 1e-12,
                "position {p:?} against {f:?}"
            );
            for j in 0..3 {
                assert!(
                    (r[i][j] - f[i][j]).abs() < 1e-12,
                    "rotation {r:?} against {f:?}"
                );
            }
        }
        for k in 0..6 {
            let moved = |d: f64| {
                let mut x = q;
                x[k] += d;
                chain_fk(&chain, &x)
            };
            let (fp, fm) = (moved(h), moved(-h));
            let dr = |i: usize, j: usize| (fp[i][j] - fm[i][j]) / (2.0 * h);
            // The angular velocity from dR R^T (skew): w_x = (dR R^T)[2][1] etc.
            let w = |a: usize, b: usize| (0..3).map(|m| dr(a, m) * f[b][m]).sum::<f64>();
            let want = [dr(0, 3), dr(1, 3), dr(2, 3), w(2, 1), w(0, 2), w(1, 0)];
            for row in 0..6 {
                assert!(
                    (jac[row][k] - want[row]).abs() < 1e-8,
                    "column {k}, row {row}: {} against {}",
                    jac[row][k],
                    want[row]
                );
            }
        }
    }
}

/// The general solver on random chains (random axes, random offsets, both
/// splits of the loop, either multiplied joint), polished as the generated
/// modules do: the configuration the target came from is among the
/// solutions (but for a few near singular ones), every solution reaches the
/// target to 1e-11.
#[test]
fn general_six_joint_chains_round_trip() {
    use crate::raghavan_roth::{ik_general, ik_rr_left_table};
    use crate::tables::IkGeneralTable;
    let mut rng = SplitMix64::new(0x66);
    let limits = [[f64::NEG_INFINITY, f64::INFINITY]; 6];
    let (mut hits, mut total, mut worst, mut dropped) = (0, 0, 0.0f64, 0);
    for arm in 0..40 {
        let chain = random_chain(&mut rng);
        let table = IkGeneralTable {
            chain,
            length: 1.0,
            hidden: [2, 1][arm % 2],
            multiply_last: arm % 4 >= 2,
            even: false,
            mirror: None,
            left: ik_rr_left_table(&chain, [2, 1][arm % 2]),
        };
        for _ in 0..25 {
            let q: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let target = chain_fk(&chain, &q);
            let raw = ik_general::<Libm>(&table, &limits, &target);
            let sols: crate::solutions::IkSolutionSet<6, 16> = crate::polish::ik_polish_to(
                |q| chain_fk(&chain, q),
                |q| (chain_fk(&chain, q), chain_jacobian(&chain, q)),
                &limits,
                &[false; 6],
                &raw,
                &target,
            );
            dropped += raw.len() - sols.len();
            total += 1;
            let mut hit = false;
            for s in sols.as_slice() {
                let f = chain_fk(&chain, s);
                let e = (0..3)
                    .flat_map(|i| (0..4).map(move |j| (i, j)))
                    .fold(0.0f64, |m, (i, j)| m.max((f[i][j] - target[i][j]).abs()));
                worst = worst.max(e);
                hit |= s.iter().zip(&q).all(|(a, b)| {
                    let d = (a - b).rem_euclid(2.0 * core::f64::consts::PI);
                    d.min(2.0 * core::f64::consts::PI - d) < 1e-6
                });
            }
            hits += usize::from(hit);
        }
    }
    eprintln!(
        "general 6R: {hits} of {total} found, worst pose error {worst:.1e}, {dropped} dropped by the polish"
    );
    assert!(worst < 1e-11, "a solution off by {worst:e}");
    assert!(hits * 1000 >= total * 995, "{hits} of {total}");
}

/// The general solver's determinant of `S(t)` by its block structure
/// (`IkRrSystem::det`) is the plain elimination of the whole 12 x 12 matrix
/// (`ik_det(sigma(t))`) to the last bit, on random chains and targets, at
/// the 17 sample angles and at the hidden joint's own angle (a root, where
/// the determinant is rounding-sized and its sign depends on every pivot),
/// alone and beside another angle's (`IkRrSystem::det_pair`);
/// at that root the null vector by the same structure
/// (`IkRrSystem::null_vector`) is the whole matrix's (`ik_null_vector`).
#[test]
fn structured_determinant_is_the_whole_elimination() {
    use crate::dense::{ik_det, ik_null_vector};
    use crate::raghavan_roth::{ik_rr_left_table, ik_rr_system};
    use crate::tables::IkGeneralTable;
    let mut rng = SplitMix64::new(0x67);
    let mut compared = 0;
    for arm in 0..20 {
        let chain = random_chain(&mut rng);
        let hidden = [2, 1][arm % 2];
        let table = IkGeneralTable {
            chain,
            length: 1.0,
            hidden,
            multiply_last: arm % 4 >= 2,
            even: false,
            mirror: None,
            left: ik_rr_left_table(&chain, hidden),
        };
        for _ in 0..5 {
            let q: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let sys = ik_rr_system::<Libm>(&table, &chain_fk(&chain, &q)).expect("a valid target");
            let angles = (0..17)
                .map(|m| 2.0 * core::f64::consts::PI * m as f64 / 17.0)
                .chain([q[hidden]]);
            let mut largest = 0.0f64;
            for (i, t) in angles.enumerate() {
                let th = (t.cos(), t.sin());
                let (fast, full) = (sys.det(th), ik_det(sys.sigma(th)));
                assert_eq!(
                    fast.to_bits(),
                    full.to_bits(),
                    "arm {arm}, t = {t}: {fast:e} against {full:e}"
                );
                // And in a pair, beside another angle's.
                let (paired, _) = sys.det_pair(th, (1.0, 0.0));
                assert_eq!(
                    paired.to_bits(),
                    full.to_bits(),
                    "arm {arm}, t = {t}: in a pair"
                );
                compared += 1;
                // The configuration's own angle (last) is a root; there the
                // structured null vector is the whole matrix's (up to sign)
                // and S annihilates it.
                if i == 17 {
                    assert!(
                        fast.abs() <= 1e-9 * largest,
                        "arm {arm}: det {fast:e} at the root, samples up to {largest:e}"
                    );
                    let s = sys.sigma(th);
                    let (m, _) = sys.null_vector(th).expect("a null vector");
                    let (w, _) = ik_null_vector(&s).expect("a null vector");
                    let dot: f64 = m.iter().zip(&w).map(|(a, b)| a * b).sum();
                    let norms = m.iter().map(|a| a * a).sum::<f64>().sqrt()
                        * w.iter().map(|b| b * b).sum::<f64>().sqrt();
                    assert!(
                        1.0 - dot.abs() / norms < 1e-10,
                        "arm {arm}: {m:?} against {w:?}"
                    );
                    let scale = s.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
                    for row in &s {
                        let r: f64 = row.iter().zip(&m).map(|(a, b)| a * b).sum();
                        assert!(r.abs() <= 1e-9 * scale, "arm {arm}: S m = {r:e}");
                    }
                }
                largest = largest.max(fast.abs());
            }
        }
    }
    assert_eq!(compared, 20 * 5 * 18);
}

/// The dense helpers on matrices built to a known answer: the determinant
/// of L U (L unit lower, U upper triangular) is the product of U's
/// diagonal; a product of 12 x r and r x 12 factors has rank r, and the null
/// vectors found are null to rounding (rank 11: one, with a second
/// singular value well away from 0; rank 10: two, and a small gap); a QR
/// least-squares solution of a consistent system is its solution, and so is
/// the LU solution of a square one (pivoting needed: a zero leading entry;
/// a rank-deficient matrix has none); `H^T` on a whole matrix is `H^T` on
/// each of its columns.
#[test]
fn dense_helpers_on_constructed_matrices() {
    use crate::dense::{ik_det, ik_lu, ik_null_space, ik_null_vector, ik_qr};
    let mut rng = SplitMix64::new(0xde);
    let mul = |a: &[[f64; 12]; 12], x: &[f64; 12]| -> [f64; 12] {
        core::array::from_fn(|i| (0..12).map(|j| a[i][j] * x[j]).sum())
    };
    for _ in 0..200 {
        let mut l = [[0.0; 12]; 12];
        let mut u = [[0.0; 12]; 12];
        for i in 0..12 {
            l[i][i] = 1.0;
            for j in 0..12 {
                if j < i {
                    l[i][j] = rng.uniform(-1.0, 1.0);
                } else {
                    u[i][j] =
                        rng.uniform(0.5, 1.5) * if j == i { 1.0 } else { rng.uniform(-1.0, 1.0) };
                }
            }
        }
        let a: [[f64; 12]; 12] = core::array::from_fn(|i| {
            core::array::from_fn(|j| (0..12).map(|k| l[i][k] * u[k][j]).sum())
        });
        let want: f64 = (0..12).map(|i| u[i][i]).product();
        assert!(
            (ik_det(a) - want).abs() < 1e-10 * want.abs(),
            "{} vs {want}",
            ik_det(a)
        );
        for rank in [11usize, 10] {
            let b: Vec<Vec<f64>> = (0..12)
                .map(|_| (0..rank).map(|_| rng.uniform(-1.0, 1.0)).collect())
                .collect();
            let c: Vec<Vec<f64>> = (0..rank)
                .map(|_| (0..12).map(|_| rng.uniform(-1.0, 1.0)).collect())
                .collect();
            let m: [[f64; 12]; 12] = core::array::from_fn(|i| {
                core::array::from_fn(|j| (0..rank).map(|k| b[i][k] * c[k][j]).sum())
            });
            let size = m.iter().flatten().fold(0.0f64, |s, x| s.max(x.abs()));
            let null = |x: &[f64; 12]| {
                mul(&m, x).iter().fold(0.0f64, |s, v| s.max(v.abs())) < 1e-10 * size
            };
            let (basis, gap) = ik_null_space(m).unwrap();
            assert!(null(&basis[0]), "rank {rank}: the first vector");
            let (quick, estimate) = ik_null_vector(&m).unwrap();
            if rank == 11 {
                let r = mul(&m, &quick).iter().fold(0.0f64, |s, v| s.max(v.abs())) / size;
                assert!(
                    null(&quick),
                    "the quick vector: residual {r:e}, estimate {estimate:e}"
                );
                assert!(
                    gap > 1e-8 && estimate > 1e-8,
                    "rank 11: gap {gap:e}, estimate {estimate:e}"
                );
            } else {
                assert!(null(&basis[1]), "rank 10: the second vector");
                assert!(
                    gap < 1e-12 && estimate < 1e-10,
                    "rank 10: gap {gap:e}, estimate {estimate:e}"
                );
            }
        }
        // A 6 x 6 system A x = A x0, the leading entry zero.
        let mut a6: [[f64; 6]; 6] =
            core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-1.0, 1.0)));
        a6[0][0] = 0.0;
        let x0: [f64; 6] = core::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let b6: [f64; 6] = core::array::from_fn(|i| (0..6).map(|j| a6[i][j] * x0[j]).sum());
        let x = ik_lu(a6).expect("a regular matrix").solve(&b6);
        for (a, b) in x.iter().zip(&x0) {
            assert!((a - b).abs() < 1e-9, "LU: {a} vs {b}");
        }
        // Row 5 a combination of rows 1 and 2: singular.
        a6[5] = core::array::from_fn(|j| 0.5 * a6[1][j] - 2.0 * a6[2][j]);
        assert!(ik_lu(a6).is_none(), "a singular matrix factored");
        // A consistent 14 x 8 system: Q y = Q y0.
        let q: [[f64; 8]; 14] =
            core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-1.0, 1.0)));
        let y0: [f64; 8] = core::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let mut rhs: [f64; 14] = core::array::from_fn(|i| (0..8).map(|j| q[i][j] * y0[j]).sum());
        let qr = ik_qr::<Libm, 14, 8>(q);
        qr.apply_t(&mut rhs);
        for &r in &rhs[8..] {
            assert!(
                r.abs() < 1e-12,
                "the residual part of a consistent system: {r:e}"
            );
        }
        let y = qr.solve_upper(&rhs[..8].try_into().unwrap()).unwrap();
        for (a, b) in y.iter().zip(&y0) {
            assert!((a - b).abs() < 1e-10, "{a} vs {b}");
        }
        // H^T on a whole 14 x 27 matrix: each column as apply_t gives it.
        let p: [[f64; 27]; 14] =
            core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-1.0, 1.0)));
        let mut all = p;
        qr.apply_t_columns(&mut all);
        for col in 0..27 {
            let mut x: [f64; 14] = core::array::from_fn(|r| p[r][col]);
            qr.apply_t(&mut x);
            for r in 0..14 {
                assert_eq!(all[r][col].to_bits(), x[r].to_bits(), "({r}, {col})");
            }
        }
    }
}

/// `neg_product` against the negated sum of products taken entry by entry
/// (the order its documentation names, so to the last bit), on random matrices
/// of sizes 1 to 7; a NaN entry of `b` reaches only its column.
#[test]
fn negated_product_is_the_negated_sum_entry_by_entry() {
    fn check<const N: usize>(rng: &mut SplitMix64) {
        for _ in 0..50 {
            let a: [[f64; N]; N] =
                core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-3.0, 3.0)));
            let b: [[f64; N]; N] =
                core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-3.0, 3.0)));
            let got = crate::dense::neg_product(&a, &b);
            for i in 0..N {
                for j in 0..N {
                    let mut s = 0.0;
                    for k in 0..N {
                        s += a[i][k] * b[k][j];
                    }
                    assert_eq!(got[i][j], -s, "N = {N}, [{i}][{j}]");
                }
            }
            let mut bad = b;
            bad[N - 1][0] = f64::NAN;
            let got = crate::dense::neg_product(&a, &bad);
            for row in &got {
                assert!(row[0].is_nan());
                assert!(row[1..].iter().all(|x| x.is_finite()));
            }
        }
    }
    let mut rng = SplitMix64::new(7);
    check::<1>(&mut rng);
    check::<2>(&mut rng);
    check::<5>(&mut rng);
    check::<6>(&mut rng);
    check::<7>(&mut rng);
}
