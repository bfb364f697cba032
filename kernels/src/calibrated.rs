//! Inverse kinematics of a calibrated arm: a table within calibration
//! distance of a solvable structure. The nominal structure's closed form
//! gives every branch to about the calibration offsets, and Newton's method
//! on the real arm (`polish`) makes each exact. Near a singular
//! configuration of the nominal structure that is not enough: there the
//! offsets move the real branches by far more than their own size, and the
//! nominal ones are poor starting points. The nominal solver then marks its
//! set doubtful (`IkSolutionSet::is_doubtful`), and a branch may also be
//! lost in the polish; in either case a six-joint revolute arm is solved
//! again by the general solver (`raghavan_roth`) on its real table, every
//! real solution, and the two sets are merged. Where the general solver is
//! weak (a table nearly of three intersecting axes, on which the elimination
//! nearly degenerates), the nominal closed form is also solved at nudged
//! targets and those branches polished on the real arm: near an alignment of
//! the nominal structure (a joint its equations barely determine) the real
//! arm's solution can lie radians from every nominal branch, and a nudge of
//! the target turns that joint through every direction.

use super::math::Math;
use super::polish::ik_polish_deflating;
use super::raghavan_roth::ik_general;
use super::solutions::{IkSolutionSet, ik_near};
use super::tables::IkGeneralTable;

/// Solutions of the general solver closer than this (rad or m, every joint)
/// to one of the polished set are that solution again.
const IK_CALIBRATED_SAME: f64 = 1e-6;

/// How far (m) the nudged targets' positions are moved: ten times what
/// calibration offsets of 1e-4 move a pose, so that near an alignment the
/// nominal's barely determined joint follows the nudge's direction.
pub const IK_CALIBRATED_NUDGE: f64 = 1e-3;

/// A nudged target's branch closer than this (rad or m, every joint) to a
/// solution found already starts the polish there again, and is left out.
const IK_NUDGE_SAME: f64 = 0.05;

/// The nudges' directions: the three axes both ways and the eight diagonals
/// of the cube.
const NUDGES: [[f64; 3]; 14] = {
    const K: f64 = 0.5773502691896258;
    [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
        [K, K, K],
        [K, K, -K],
        [K, -K, K],
        [K, -K, -K],
        [-K, K, K],
        [-K, K, -K],
        [-K, -K, K],
        [-K, -K, -K],
    ]
};

/// Every solution of a calibrated arm for `target`: the branches of
/// `nominal` (the nominal structure's closed form) at `target` polished on
/// the arm's `fk` and `fk_jacobian` (lost branches retried with deflation),
/// and, where that set is in doubt or a branch was lost all the same: the
/// general solver's solutions where `general` (the real table's
/// general-solver table) is given, and with `nudge` the polished branches of
/// `nominal` at the target's position moved by `IK_CALIBRATED_NUDGE` along
/// each of `NUDGES`. Every solution reaches the target to the polish's
/// tolerance; none is returned twice.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn ik_calibrated<M: Math, const MI: usize, const MO: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: impl Fn(&[[f64; 4]; 4]) -> IkSolutionSet<6, MI>,
    general: Option<&IkGeneralTable>,
    nudge: bool,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, MO> {
    let first = nominal(target);
    let mut out: IkSolutionSet<6, MO> =
        ik_polish_deflating(&fk, &fk_jacobian, limits, prismatic, &first, target, true);
    // Every nominal branch kept (none lost or merged in the polish), and none
    // near a singularity of the nominal structure: the set is complete.
    if (general.is_none() && !nudge) || (!first.is_doubtful() && out.len() >= first.len()) {
        return out;
    }
    if nudge {
        for d in &NUDGES {
            let mut moved = *target;
            for i in 0..3 {
                moved[i][3] += IK_CALIBRATED_NUDGE * d[i];
            }
            let seeds = nominal(&moved);
            ik_add_polished(
                &fk,
                &fk_jacobian,
                limits,
                prismatic,
                &seeds,
                IK_NUDGE_SAME,
                target,
                &mut out,
            );
        }
    }
    if let Some(general) = general {
        // The general solver's candidates, less those the polished set holds
        // already (each would cost a polish to be merged after it).
        let raw = ik_general::<M>(general, limits, target);
        ik_add_polished(
            &fk,
            &fk_jacobian,
            limits,
            prismatic,
            &raw,
            IK_CALIBRATED_SAME,
            target,
            &mut out,
        );
    }
    out
}

/// `candidates` farther than `skip` (every joint) from each solution of `out`
/// polished on the arm, and the solutions reached that `out` lacks added to it.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn ik_add_polished<const MC: usize, const MO: usize>(
    fk: &impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: &impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    candidates: &IkSolutionSet<6, MC>,
    skip: f64,
    target: &[[f64; 4]; 4],
    out: &mut IkSolutionSet<6, MO>,
) {
    // Whole turns apart are the same angle on the revolute joints.
    let turns = prismatic.map(|p| !p);
    let mut fresh: IkSolutionSet<6, MC> = IkSolutionSet::empty();
    for k in 0..candidates.len() {
        let q = candidates.as_slice()[k];
        if !ik_near(out.as_slice(), &q, skip, &turns) {
            fresh.push(q, candidates.branch(k), 0.0, candidates.is_within_limits(k));
        }
    }
    let more: IkSolutionSet<6, MO> =
        ik_polish_deflating(fk, fk_jacobian, limits, prismatic, &fresh, target, false);
    for k in 0..more.len() {
        let q = more.as_slice()[k];
        if !ik_near(out.as_slice(), &q, IK_CALIBRATED_SAME, &turns) {
            out.push(q, more.branch(k), 0.0, more.is_within_limits(k));
        }
    }
}
