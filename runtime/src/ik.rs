//! Inverse kinematics on the kernels that generated modules call
//! ([`dhgen_kernels`]), with libm as their maths library: the closed forms
//! for a table that dhgen's code generator read off a description, and the
//! numeric solver's types (`Robot::ik_numeric` runs it on any robot).

pub use dhgen_kernels::numeric_ik::{
    IK_MAX_ITERATIONS, IK_MAX_WINDOWS, IK_RESTARTS, IK_TOLERANCE, ik_pose_error,
};
pub use dhgen_kernels::raghavan_roth::{
    IK_GENERAL_CANDIDATES, IK_GENERAL_SOLUTIONS, ik_general_polish,
};
pub use dhgen_kernels::{
    IkBranch, IkChain, IkError, IkFrame, IkFreeTable, IkGeneralTable, IkParallelTable,
    IkPieperTable, IkPlanarTable, IkPosition, IkSolutionSet, IkTwoTable, IkUrTable, IkWristTable,
    MAX_IK_SOLUTIONS, Math, ik_is_rigid,
};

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

/// Every closed-form solution of a six-joint chain with three consecutive
/// axes meeting in a point, with table `t` (see
/// [`dhgen_kernels::pieper::ik_pieper`]).
pub fn ik_pieper(
    t: &IkPieperTable,
    limits: &[[f64; 2]; 6],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6> {
    dhgen_kernels::pieper::ik_pieper::<Libm>(t, limits, target)
}

/// Every configuration of a two-joint chain that puts its tool origin at
/// the target's position (see [`dhgen_kernels::two_joint::ik_two_joint`]).
pub fn ik_two_joint(
    t: &IkTwoTable,
    limits: &[[f64; 2]; 2],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<2> {
    dhgen_kernels::two_joint::ik_two_joint::<Libm>(t, limits, target)
}

/// Every configuration of a three-joint positioning chain that puts its
/// tool origin at the target's position, with the padded table `t` (see
/// [`dhgen_kernels::pieper::ik_pieper_position`]).
pub fn ik_pieper_position(
    t: &IkPieperTable,
    limits: &[[f64; 2]; 3],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<3> {
    dhgen_kernels::pieper::ik_pieper_position::<Libm>(t, limits, target)
}

/// Every configuration of a four-joint arm with its tool origin on axis 4
/// that reaches the target, with the padded table `t` (see
/// [`dhgen_kernels::pieper::ik_pieper_position_roll`]).
pub fn ik_pieper_position_roll(
    t: &IkPieperTable,
    limits: &[[f64; 2]; 4],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<4> {
    dhgen_kernels::pieper::ik_pieper_position_roll::<Libm>(t, limits, target)
}

/// Every configuration of a five-joint arm whose axes 4 and 5 meet that
/// reaches the target, with the padded table `t` (see
/// [`dhgen_kernels::pieper::ik_pieper_five`]).
pub fn ik_pieper_five(
    t: &IkPieperTable,
    limits: &[[f64; 2]; 5],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<5> {
    dhgen_kernels::pieper::ik_pieper_five::<Libm>(t, limits, target)
}

/// Every closed-form solution of a six-joint chain with three consecutive
/// parallel axes, with table `t` (see
/// [`dhgen_kernels::three_parallel::ik_three_parallel`]).
pub fn ik_three_parallel(
    t: &IkParallelTable,
    limits: &[[f64; 2]; 6],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6> {
    dhgen_kernels::three_parallel::ik_three_parallel::<Libm>(t, limits, target)
}

/// Every closed-form solution of a seven-joint arm with joint `t.free` held
/// at `free` (rad), with table `t` (see [`dhgen_kernels::free_joint::ik_free`]).
pub fn ik_free(
    t: &IkFreeTable,
    limits: &[[f64; 2]; 7],
    target: &[[f64; 4]; 4],
    free: f64,
) -> IkSolutionSet<7> {
    dhgen_kernels::free_joint::ik_free::<Libm>(t, limits, target, free)
}

pub use dhgen_kernels::polish::{ik_polish, ik_polish_to};

/// Every solution of a calibrated arm: the branches of the nominal closed
/// form `nominal` polished on the arm's `fk` and `fk_jacobian`, and where
/// that set is in doubt the general solver's on the real table `general`
/// and (with `nudge`) the nominal's at nudged targets (see
/// [`dhgen_kernels::calibrated::ik_calibrated`]).
#[allow(clippy::too_many_arguments)]
pub fn ik_calibrated<const MI: usize, const MO: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: impl Fn(&[[f64; 4]; 4]) -> IkSolutionSet<6, MI>,
    general: Option<&IkGeneralTable>,
    nudge: bool,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, MO> {
    dhgen_kernels::calibrated::ik_calibrated::<Libm, MI, MO>(
        fk,
        fk_jacobian,
        limits,
        prismatic,
        nominal,
        general,
        nudge,
        target,
    )
}

/// Every real solution of a general six-joint arm with table `t`, before the
/// Newton polish (see [`dhgen_kernels::raghavan_roth::ik_general`]; end with
/// [`ik_polish`] on the robot's own fk and Jacobian, evaluated together).
pub fn ik_general(
    t: &IkGeneralTable,
    limits: &[[f64; 2]; 6],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, IK_GENERAL_CANDIDATES> {
    dhgen_kernels::raghavan_roth::ik_general::<Libm>(t, limits, target)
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
