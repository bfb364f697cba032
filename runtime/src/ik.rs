//! Inverse kinematics for any [`Robot`]: the same solvers dhgen emits into
//! generated modules, included here verbatim — the numeric one
//! (`codegen/src/templates/ik_solver.rs`, run on the trait's fk and Jacobian)
//! and the closed forms ([`ik_ur`] with an [`IkUrTable`], [`ik_planar`] with
//! an [`IkPlanarTable`], both returning an [`IkSolutionSet`]).

use nalgebra::{Matrix4, SVector};

use crate::robot::Robot;

fn ik_sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

fn ik_atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

fn ik_sin(x: f64) -> f64 {
    libm::sin(x)
}

fn ik_cos(x: f64) -> f64 {
    libm::cos(x)
}

include!("../../codegen/src/templates/ik_solver.rs");
include!("../../codegen/src/templates/ik_solutions.rs");
include!("../../codegen/src/templates/ik_tables.rs");
include!("../../codegen/src/templates/ik_rotations.rs");
include!("../../codegen/src/templates/ik_ur.rs");
include!("../../codegen/src/templates/ik_wrist.rs");
include!("../../codegen/src/templates/ik_planar.rs");

/// The runtime's copy of a closed-form table from any value with the same
/// fields: codegen's table (`dhgen_codegen::ik::Solver`) or a generated
/// module's `IK_TABLE` / `IK_WRIST_TABLE` / `IK_PLANAR_TABLE`. All come from
/// one template text but are distinct types, one per crate.
/// `ik_table!(IkUrTable, t)`, `ik_table!(IkWristTable, t)`,
/// `ik_table!(IkPlanarTable, t)`.
#[macro_export]
macro_rules! ik_table {
    (IkUrTable, $t:expr) => {{
        let t = $t;
        $crate::ik::IkUrTable {
            theta: t.theta,
            d: t.d,
            a2: t.a2,
            a3: t.a3,
            s1: t.s1,
            s4: t.s4,
            s5: t.s5,
            base_inv: t.base_inv,
            tool_inv: t.tool_inv,
        }
    }};
    (IkWristTable, $t:expr) => {{
        let t = $t;
        $crate::ik::IkWristTable {
            theta: t.theta,
            d: t.d,
            a1: t.a1,
            a2: t.a2,
            a3: t.a3,
            prismatic3: t.prismatic3,
            s: t.s,
            base_inv: t.base_inv,
            tool_inv: t.tool_inv,
        }
    }};
    (IkPlanarTable, $t:expr) => {{
        let t = $t;
        $crate::ik::IkPlanarTable {
            theta: t.theta,
            a: t.a,
            tool: t.tool,
        }
    }};
}

/// Numeric IK of `robot` from `seed` towards `target` (see [`ik_solve`]).
pub fn ik_numeric<const N: usize, R: Robot<N> + ?Sized>(
    robot: &R,
    target: &Matrix4<f64>,
    seed: &SVector<f64, N>,
) -> Result<SVector<f64, N>, IkError> {
    let t: [[f64; 4]; 4] = core::array::from_fn(|r| core::array::from_fn(|c| target[(r, c)]));
    let fk = |q: &[f64; N]| {
        let m = robot.fk(&SVector::from(*q));
        core::array::from_fn(|r| core::array::from_fn(|c| m[(r, c)]))
    };
    let jacobian = |q: &[f64; N]| {
        let j = robot.jacobian(&SVector::from(*q));
        core::array::from_fn(|r| core::array::from_fn(|c| j[(r, c)]))
    };
    ik_solve(fk, jacobian, &robot.limits(), &t, &(*seed).into()).map(SVector::from)
}

#[cfg(test)]
mod tests {
    use super::{IK_MAX_ANGLES, IkAngles, ik_wrap};
    use crate::rng::SplitMix64;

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
            let out = batch.solve();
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
}
