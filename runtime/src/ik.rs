//! Inverse kinematics for any [`Robot`], on the kernels that generated
//! modules call ([`dhgen_kernels`]) with libm as their maths library: the
//! numeric solver on the trait's fk and Jacobian, and the closed forms for a
//! table that dhgen's code generator read off a description.

use nalgebra::{Matrix4, SVector};

pub use dhgen_kernels::numeric_ik::{
    IK_MAX_ITERATIONS, IK_MAX_WINDOWS, IK_RESTARTS, IK_TOLERANCE, ik_pose_error,
};
pub use dhgen_kernels::{
    IkBranch, IkError, IkFrame, IkPlanarTable, IkSolutionSet, IkUrTable, IkWristTable,
    MAX_IK_SOLUTIONS, Math, ik_is_rigid,
};

use crate::robot::Robot;

/// libm as the kernels' maths library (`no_std`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Libm;

impl Math for Libm {
    #[inline]
    fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    #[inline]
    fn sin(x: f64) -> f64 {
        libm::sin(x)
    }
    #[inline]
    fn cos(x: f64) -> f64 {
        libm::cos(x)
    }
    #[inline]
    fn atan2(y: f64, x: f64) -> f64 {
        libm::atan2(y, x)
    }
    #[inline]
    fn sin_cos(x: f64) -> (f64, f64) {
        libm::sincos(x)
    }
}

/// Every closed-form solution of a UR-family or five-joint arm with table
/// `t` (see [`dhgen_kernels::ur::ik_ur`]).
pub fn ik_ur<const N: usize>(
    t: &IkUrTable,
    limits: &[[f64; 2]; N],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<N> {
    dhgen_kernels::ur::ik_ur::<Libm, N>(t, limits, target)
}

/// Every closed-form solution of a spherical-wrist arm with table `t` (see
/// [`dhgen_kernels::wrist::ik_wrist`]).
pub fn ik_wrist(
    t: &IkWristTable,
    limits: &[[f64; 2]; 6],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6> {
    dhgen_kernels::wrist::ik_wrist::<Libm>(t, limits, target)
}

/// Every closed-form solution of a planar 2R or 3R chain with table `t` and
/// forward kinematics `fk` (see [`dhgen_kernels::planar::ik_planar`]).
pub fn ik_planar<const N: usize>(
    t: &IkPlanarTable,
    limits: &[[f64; 2]; N],
    fk: impl Fn(&[f64; N]) -> [[f64; 4]; 4],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<N> {
    dhgen_kernels::planar::ik_planar::<Libm, N>(t, limits, fk, target)
}

/// Numeric IK of `robot` from `seed` towards `target` (see
/// [`dhgen_kernels::ik_solve`]).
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
    dhgen_kernels::ik_solve::<Libm, N>(fk, jacobian, &robot.limits(), &t, &(*seed).into())
        .map(SVector::from)
}
