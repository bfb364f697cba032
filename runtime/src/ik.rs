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
    use super::{IK_MAX_ANGLES, IkAngles};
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
}
