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
//! real solution, and the two sets are merged.

use super::math::Math;
use super::polish::ik_polish_deflating;
use super::raghavan_roth::{IK_GENERAL_CANDIDATES, ik_general};
use super::solutions::IkSolutionSet;
use super::tables::IkGeneralTable;

/// Solutions of the general solver closer than this (rad or m, every joint)
/// to one of the polished set are that solution again.
const IK_CALIBRATED_SAME: f64 = 1e-6;

/// Every solution of a calibrated arm for `target`: `nominal` (the nominal
/// structure's closed form) polished on the arm's `fk` and `fk_jacobian`
/// (lost branches retried with deflation), and, where that set is in doubt
/// or a branch was lost all the same, and `general` (the real table's
/// general-solver table) is given, the general solver's solutions added.
/// Every solution reaches the target to the polish's tolerance; none is
/// returned twice.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn ik_calibrated<M: Math, const MI: usize, const MO: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    nominal: &IkSolutionSet<6, MI>,
    general: Option<&IkGeneralTable>,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, MO> {
    let mut out: IkSolutionSet<6, MO> =
        ik_polish_deflating(&fk, &fk_jacobian, limits, prismatic, nominal, target, true);
    let Some(general) = general else {
        return out;
    };
    // Every nominal branch kept (none lost or merged in the polish), and none
    // near a singularity of the nominal structure: the set is complete.
    if !nominal.is_doubtful() && out.len() >= nominal.len() {
        return out;
    }
    let known = |out: &IkSolutionSet<6, MO>, q: &[f64; 6]| {
        out.as_slice().iter().any(|s| {
            (0..6).all(|j| {
                let d = (s[j] - q[j]).abs();
                d < IK_CALIBRATED_SAME
                    || (!prismatic[j]
                        && (d - 2.0 * core::f64::consts::PI).abs() < IK_CALIBRATED_SAME)
            })
        })
    };
    // The general solver's candidates, less those the polished set holds
    // already (each would cost a polish to be merged after it).
    let raw = ik_general::<M>(general, limits, target);
    let mut fresh: IkSolutionSet<6, IK_GENERAL_CANDIDATES> = IkSolutionSet::empty();
    for k in 0..raw.len() {
        let q = raw.as_slice()[k];
        if !known(&out, &q) {
            fresh.push(q, raw.branch(k), 0.0, raw.is_within_limits(k));
        }
    }
    let more: IkSolutionSet<6, MO> =
        ik_polish_deflating(&fk, &fk_jacobian, limits, prismatic, &fresh, target, false);
    for k in 0..more.len() {
        let q = more.as_slice()[k];
        if !known(&out, &q) {
            out.push(q, more.branch(k), 0.0, more.is_within_limits(k));
        }
    }
    out
}
