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

fn ik_round(x: f64) -> f64 {
    libm::round(x)
}

include!("../../codegen/src/templates/ik_solver.rs");
include!("../../codegen/src/templates/ik_solutions.rs");
include!("../../codegen/src/templates/ik_rotations.rs");
include!("../../codegen/src/templates/ik_ur.rs");
include!("../../codegen/src/templates/ik_wrist.rs");
include!("../../codegen/src/templates/ik_planar.rs");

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
