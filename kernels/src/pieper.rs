//! Closed-form inverse kinematics of any six-joint chain with three
//! consecutive axes meeting in a point (Pieper 1968), at the wrist (axes 4,
//! 5, 6) or, with the chain reversed, at the shoulder (axes 1, 2, 3). The
//! chain is in product-of-exponentials form (`tables::IkPieperTable`), so
//! nothing is assumed of the DH rows: twists, offsets, base and tool are
//! whatever the table says. The decomposition follows Elias & Wen 2022
//! (IK-Geo), written on the subproblems of `subproblems`:
//!
//! - the wrist centre `p_16 = p_0T - p_01 - R_06 p_6T` depends on joints 1-3
//!   only; they come from one of the splits of `tables::IkPosition` (up to 4
//!   solutions);
//! - the wrist rotation `R_36 = (R_1 R_2 R_3)^T R_06 = R_4 R_5 R_6`: q4 and q5
//!   by SP2 on `R_36 h_6 = R_4 R_5 h_6`, q6 by SP1 (up to 2 per arm).
//!
//! Up to 8 solutions. Angles travel as (cos, sin) pairs; one batched atan2
//! per output angle at the end.

use super::math::Math;
use super::numeric_ik::ik_is_rigid;
use super::polish::{ik_polish_padded, ik_refine};
use super::rotations::{IkAngles, ik_apply, ik_chain_target};
use super::solutions::{IK_ROUGH_SAME, IK_SAME, IkBranch, IkSolutionSet, ik_wrap};
use super::subproblems::{
    IkNotes, IkTrig, IkV3, ik_axpy, ik_cross, ik_dot, ik_ellipses_noted, ik_neg, ik_norm, ik_rot,
    ik_rot_t, ik_sp1, ik_sp1_scaled, ik_sp2_noted, ik_sp3_noted, ik_sp4_noted, ik_sub,
};
use super::tables::{IkPieperTable, IkPosition};

/// One solution of the first three joints: their (cos, sin) pairs (q3 a
/// length where it is prismatic) and the branch flags.
#[derive(Clone, Copy)]
struct IkArm {
    t: [IkTrig; 3],
    d3: f64,
    shoulder: bool,
    elbow: bool,
}

/// The first three joints for the wrist centre `w = p_16` (up to 4).
#[inline(always)]
fn ik_position<M: Math>(t: &IkPieperTable, w: IkV3) -> ([IkArm; 4], usize, IkNotes) {
    let mut notes = IkNotes::default();
    let [h1, h2, h3, ..] = t.chain.h;
    let [_, p12, p23, p34, ..] = t.chain.p;
    let slack = t.chain.slack;
    let zero = (1.0, 0.0);
    let mut arms = [IkArm {
        t: [zero; 3],
        d3: 0.0,
        shoulder: false,
        elbow: false,
    }; 4];
    let mut n = 0;
    let mut push = |t: [IkTrig; 3], d3: f64, i: usize, j: usize| {
        if n == arms.len() {
            return;
        }
        arms[n] = IkArm {
            t,
            d3,
            shoulder: i == 1,
            elbow: j == 1,
        };
        n += 1;
    };
    match t.position {
        IkPosition::Parallel23 => {
            // h2 . R1^T w = h2 . (p12 + p23 + p34), since R2 and R3 turn about h2.
            let d = ik_dot(h2, ik_axpy(ik_axpy(p12, 1.0, p23), 1.0, p34));
            let (t1, n1) = ik_sp4_noted::<M>(h2, ik_neg(h1), w, d, slack, &mut notes);
            for (i, &q1) in t1[..n1].iter().enumerate() {
                // |R1^T w - p12| = |p23 + R3 p34|.
                let u = ik_sub(ik_rot_t(h1, q1, w), p12);
                let (t3, n3) =
                    ik_sp3_noted::<M>(h3, p34, ik_neg(p23), ik_norm::<M>(u), slack, &mut notes);
                for (j, &q3) in t3[..n3].iter().enumerate() {
                    let v = ik_axpy(p23, 1.0, ik_rot(h3, q3, p34));
                    push([q1, ik_sp1::<M>(h2, v, u), q3], 0.0, i, j);
                }
            }
        }
        IkPosition::Parallel12 => {
            // h1 . w = h1 . (p12 + p23 + R3 p34), since R1 and R2 turn about h1.
            let d = ik_dot(h1, ik_sub(ik_sub(w, p12), p23));
            let (t3, n3) = ik_sp4_noted::<M>(h1, h3, p34, d, slack, &mut notes);
            for (j, &q3) in t3[..n3].iter().enumerate() {
                let v = ik_axpy(p23, 1.0, ik_rot(h3, q3, p34));
                // |p12 + R2 v| = |w|.
                let (t2, n2) =
                    ik_sp3_noted::<M>(h2, v, ik_neg(p12), ik_norm::<M>(w), slack, &mut notes);
                for (i, &q2) in t2[..n2].iter().enumerate() {
                    let u = ik_axpy(p12, 1.0, ik_rot(h2, q2, v));
                    push([ik_sp1::<M>(h1, u, w), q2, q3], 0.0, i, j);
                }
            }
        }
        IkPosition::Meet12 => {
            // p12 = 0: |w| = |p23 + R3 p34|, then R1^T w = R2 (p23 + R3 p34).
            let (t3, n3) =
                ik_sp3_noted::<M>(h3, p34, ik_neg(p23), ik_norm::<M>(w), slack, &mut notes);
            for (j, &q3) in t3[..n3].iter().enumerate() {
                let v = ik_axpy(p23, 1.0, ik_rot(h3, q3, p34));
                let (t12, n12) = ik_sp2_noted::<M>(ik_neg(h1), w, h2, v, slack, &mut notes);
                for (i, &(q1, q2)) in t12[..n12].iter().enumerate() {
                    push([q1, q2, q3], 0.0, i, j);
                }
            }
        }
        IkPosition::Meet23 => {
            // p23 = 0: |R1^T w - p12| = |p34|, then R2^T (R1^T w - p12) = R3 p34.
            let (t1, n1) =
                ik_sp3_noted::<M>(ik_neg(h1), w, p12, ik_norm::<M>(p34), slack, &mut notes);
            for (i, &q1) in t1[..n1].iter().enumerate() {
                let u = ik_sub(ik_rot_t(h1, q1, w), p12);
                let (t23, n23) = ik_sp2_noted::<M>(ik_neg(h2), u, h3, p34, slack, &mut notes);
                for (j, &(q2, q3)) in t23[..n23].iter().enumerate() {
                    push([q1, q2, q3], 0.0, i, j);
                }
            }
        }
        IkPosition::General => {
            // R1^T w - p12 = R2 (p23 + R3 p34) (SP5 of IK-Geo, eliminated our
            // way): both sides have the same component H along h2 and the same
            // squared norm N. As q1 turns, (H, N) runs over an ellipse
            // o1 + M1 (c1, s1); as q3 turns, over o3 + M3 (c3, s3). Where they
            // meet, (c3, s3) = M3^-1 ((H, N) - o3) is a unit vector: with
            // t = tan(q1 / 2) a quartic in t.
            let k = ik_neg(h1);
            let kw = ik_dot(k, w);
            let w_perp = ik_axpy(w, -kw, k);
            let kxw = ik_cross(k, w);
            let m1 = [
                [ik_dot(h2, w_perp), ik_dot(h2, kxw)],
                [-2.0 * ik_dot(p12, w_perp), -2.0 * ik_dot(p12, kxw)],
            ];
            let o1 = [
                ik_dot(h2, k) * kw - ik_dot(h2, p12),
                ik_dot(w, w) + ik_dot(p12, p12) - 2.0 * ik_dot(p12, k) * kw,
            ];
            let k3p = ik_dot(h3, p34);
            let p34_perp = ik_axpy(p34, -k3p, h3);
            let h3xp = ik_cross(h3, p34);
            let m3 = [
                [ik_dot(h2, p34_perp), ik_dot(h2, h3xp)],
                [2.0 * ik_dot(p23, p34_perp), 2.0 * ik_dot(p23, h3xp)],
            ];
            let o3 = [
                ik_dot(h2, p23) + ik_dot(h2, h3) * k3p,
                ik_dot(p23, p23) + ik_dot(p34, p34) + 2.0 * ik_dot(p23, h3) * k3p,
            ];
            let (pairs, np) = ik_ellipses_noted::<M>(m1, o1, m3, o3, slack, &mut notes);
            for (i, &(q1, q3)) in pairs[..np].iter().enumerate() {
                let x1 = ik_sub(ik_rot(k, q1, w), p12);
                let x3 = ik_axpy(p23, 1.0, ik_rot(h3, q3, p34));
                push([q1, ik_sp1::<M>(h2, x3, x1), q3], 0.0, i & 1, i >> 1);
            }
        }
        IkPosition::Meet12Prismatic3 => {
            // p12 = 0, R3 = I: |w| = |c + q3 h3| with c = p23 + p34:
            // q3^2 + 2 (h3 . c) q3 + |c|^2 - |w|^2 = 0.
            let c = ik_axpy(p23, 1.0, p34);
            let b = ik_dot(h3, c);
            let disc = b * b - ik_dot(c, c) + ik_dot(w, w);
            let scale = ik_dot(w, w).max(ik_dot(c, c));
            if disc < -IK_DISC_TOLERANCE * scale {
                return (arms, 0, notes);
            }
            let r = M::sqrt(disc.max(0.0));
            let roots = [-b + r, -b - r];
            for (j, &d3) in roots[..(if r == 0.0 { 1 } else { 2 })].iter().enumerate() {
                let v = ik_axpy(c, d3, h3);
                let (t12, n12) = ik_sp2_noted::<M>(ik_neg(h1), w, h2, v, slack, &mut notes);
                for (i, &(q1, q2)) in t12[..n12].iter().enumerate() {
                    push([q1, q2, zero], d3, i, j);
                }
            }
        }
        IkPosition::Parallel12Prismatic3 => {
            // R1 and R2 keep components along h1 = +-h2, R3 = I, h3 along h1:
            // h1 . w = h1 . (p12 + p23 + p34) + q3 (h1 . h3).
            let c = ik_axpy(ik_axpy(p12, 1.0, p23), 1.0, p34);
            let d3 = (ik_dot(h1, w) - ik_dot(h1, c)) / ik_dot(h1, h3);
            // Then |R1^T w - p12| = |v| with v = p23 + q3 h3 + p34 (SP3 on
            // q1), and R2 v = R1^T w - p12 (SP1 on q2).
            let v = ik_axpy(ik_axpy(p23, 1.0, p34), d3, h3);
            let (t1, n1) =
                ik_sp3_noted::<M>(ik_neg(h1), w, p12, ik_norm::<M>(v), slack, &mut notes);
            for (i, &q1) in t1[..n1].iter().enumerate() {
                let u = ik_sub(ik_rot_t(h1, q1, w), p12);
                push([q1, ik_sp1::<M>(h2, v, u), zero], d3, i, 0);
            }
        }
    }
    (arms, n, notes)
}

/// Relative tolerance of a double root of the prismatic quadratic.
const IK_DISC_TOLERANCE: f64 = 1e-12;

/// Every closed-form solution for a target pose (base to tool, row-major).
/// Out of reach, NaN/inf or non-rigid targets give no solution. Where a
/// subproblem leaves an angle free (the wrist singularity, `R_36 h_6` on
/// `h_4`, or the wrist centre on axis 1), that angle is held at 0.
#[allow(clippy::needless_range_loop)]
// index loops over small fixed arrays
// Inlined into the module's `ik`, so the constant table folds into the code.
#[inline(always)]
pub fn ik_pieper<M: Math>(
    t: &IkPieperTable,
    limits: &[[f64; 2]; 6],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6> {
    let mut out = IkSolutionSet::empty();
    if !ik_is_rigid(target) {
        return out;
    }
    let c = &t.chain;
    let (r06, p) = ik_chain_target(c, target);
    let [h1, h2, h3, h4, h5, h6] = c.h;
    let w = ik_sub(ik_sub(p, c.p[0]), ik_apply(&r06, c.p[6]));
    let (arms, na, mut notes) = ik_position::<M>(t, w);
    let prismatic3 = t.position.prismatic3();
    // A vector normal to h6 (h5's normal part: h5 is not along h6 on a wrist
    // with three distinct axes) for SP1 on q6.
    let u = ik_axpy(h5, -ik_dot(h5, h6), h6);
    let (a6, u6) = (ik_apply(&r06, h6), ik_apply(&r06, u));
    let mut ang = IkAngles::new();
    // The joint the position problem solves first (its roots are the arms'
    // shoulder or elbow flags), and its lanes.
    let shared = match t.position {
        IkPosition::Parallel23 | IkPosition::Meet23 => 0,
        IkPosition::Parallel12 | IkPosition::Meet12 => 2,
        IkPosition::Meet12Prismatic3 | IkPosition::Parallel12Prismatic3 | IkPosition::General => 3,
    };
    let mut shared_lanes = [usize::MAX; 2];
    // Per wrist solution: the arm it belongs to, its root, the six lanes.
    let mut sols = [(0usize, 0usize, [0usize; 6]); 8];
    let mut ns = 0;
    for k in 0..na {
        let arm = arms[k];
        // (R1 R2 R3)^T applied to both vectors, one rotation at a time.
        let (mut a, mut b) = (ik_rot_t(h1, arm.t[0], a6), ik_rot_t(h1, arm.t[0], u6));
        (a, b) = (ik_rot_t(h2, arm.t[1], a), ik_rot_t(h2, arm.t[1], b));
        if !prismatic3 {
            (a, b) = (ik_rot_t(h3, arm.t[2], a), ik_rot_t(h3, arm.t[2], b));
        }
        // The angle solved first is common to the arms of one of its roots:
        // one atan2 lane per root.
        let root = usize::from(if shared == 0 { arm.shoulder } else { arm.elbow });
        let mut arm_lanes = [0; 3];
        for j in 0..3 {
            if j == 2 && prismatic3 {
                continue;
            }
            arm_lanes[j] = if j == shared && shared_lanes[root] != usize::MAX {
                shared_lanes[root]
            } else {
                ang.add(arm.t[j].1, arm.t[j].0)
            };
            if j == shared {
                shared_lanes[root] = arm_lanes[j];
            }
        }
        // R4^T a = R5 h6 (SP2), then R6 u = R5^T R4^T b (SP1).
        let (t45, n45) = ik_sp2_noted::<M>(ik_neg(h4), a, h5, h6, c.slack, &mut notes);
        for (i, &(q4, q5)) in t45[..n45].iter().enumerate() {
            let q6 = ik_sp1_scaled(h6, u, ik_rot_t(h5, q5, ik_rot_t(h4, q4, b)));
            sols[ns] = (
                k,
                i,
                [
                    arm_lanes[0],
                    arm_lanes[1],
                    arm_lanes[2],
                    ang.add(q4.1, q4.0),
                    ang.add(q5.1, q5.0),
                    ang.add(q6.1, q6.0),
                ],
            );
            ns += 1;
        }
    }
    if notes.doubt {
        out.doubt();
    }
    // Near a singular configuration of the structure the roots carry more
    // rounding than the pose may (`IK_ROUGH`): each solution is refined on
    // the chain.
    let prismatic = core::array::from_fn(|j| j == 2 && prismatic3);
    let angle = ang.solve::<M>();
    for &(k, i, lanes) in &sols[..ns] {
        let arm = arms[k];
        let mut q = core::array::from_fn(|j| {
            if j == 2 && prismatic3 {
                arm.d3
            } else {
                angle[lanes[j]]
            }
        });
        if notes.rough {
            q = ik_refine::<M>(c, &prismatic, q, &r06, p);
        }
        let branch = IkBranch {
            shoulder: arm.shoulder,
            wrist: i == 1,
            elbow: arm.elbow,
        };
        let same = if notes.rough { IK_ROUGH_SAME } else { IK_SAME };
        out.push_chain(
            q,
            c.reversed,
            prismatic3.then_some(2),
            limits,
            Some(branch),
            same,
        );
    }
    out
}

/// The arms (joints 1-3) that put the tool origin of a padded positioning
/// table at the target's position, with the target's `R_06`; `None` for a
/// target the solvers do not take.
#[inline(always)]
fn position_arms<M: Math>(
    t: &IkPieperTable,
    target: &[[f64; 4]; 4],
) -> Option<([[f64; 3]; 3], [IkArm; 4], usize)> {
    if !ik_is_rigid(target) {
        return None;
    }
    let c = &t.chain;
    let (r06, p) = ik_chain_target(c, target);
    // p_6T is 0 (the virtual wrist centre is the tool origin); kept for a
    // table whose tool lies off it.
    let w = ik_sub(ik_sub(p, c.p[0]), ik_apply(&r06, c.p[6]));
    let (arms, na, _) = ik_position::<M>(t, w);
    Some((r06, arms, na))
}

/// An arm's joint values (with `q4` as joint 4 where given) wrapped into
/// `limits`, pushed with its branch flags.
#[inline(always)]
fn push_arm<M: Math, const N: usize>(
    out: &mut IkSolutionSet<N>,
    arm: &IkArm,
    q4: Option<IkTrig>,
    prismatic3: bool,
    limits: &[[f64; 2]; N],
) {
    let mut within = true;
    let q = core::array::from_fn(|j| {
        let [lo, hi] = limits[j];
        let v = if j == 2 && prismatic3 {
            arm.d3
        } else {
            let (cq, sq) = if j == 3 {
                q4.unwrap_or((1.0, 0.0))
            } else {
                arm.t[j]
            };
            ik_wrap(M::atan2(sq, cq), lo, hi)
        };
        within &= v >= lo && v <= hi;
        v
    });
    let branch = IkBranch {
        shoulder: arm.shoulder,
        wrist: false,
        elbow: arm.elbow,
    };
    out.push(q, Some(branch), 0.0, within);
}

/// Closed-form position inverse kinematics of a three-joint chain (a
/// positioning arm): every configuration that puts the tool origin at the
/// target's translation, up to 4. The target's rotation is not used; the
/// target must still be a finite rigid transform within
/// `IK_MAX_TRANSLATION`, else there is no solution.
///
/// `t` is the chain padded to six joints with three virtual axes meeting at
/// the tool origin (a spherical wrist that would absorb any orientation), so
/// the problem is the position problem `ik_pieper` solves first, with the
/// wrist centre at the tool origin: every split of `IkPosition` applies.
/// Where a subproblem leaves an angle free (the target on axis 1), it is
/// held at 0.
#[inline(always)]
pub fn ik_pieper_position<M: Math>(
    t: &IkPieperTable,
    limits: &[[f64; 2]; 3],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<3> {
    let mut out = IkSolutionSet::empty();
    if let Some((_, arms, na)) = position_arms::<M>(t, target) {
        for arm in &arms[..na] {
            push_arm::<M, 3>(&mut out, arm, None, t.position.prismatic3(), limits);
        }
    }
    out
}

/// Closed-form inverse kinematics of a four-joint arm whose tool origin lies
/// on axis 4 (a SCARA, or a positioning arm with a roll joint at the tool):
/// joints 1-3 put the tool origin at the target's position as in
/// `ik_pieper_position`, and joint 4 turns the tool about its axis by SP1.
/// Up to 4 solutions, each reaching the target pose; a target whose rotation
/// the arm cannot reach (its axis-4 direction off the arm's by more than
/// 1e-9) has no solution, nor has a non-rigid or too distant one.
///
/// `t` is the chain padded to six joints: axis 4 and two virtual axes
/// through the tool origin, square to it and to each other (a spherical
/// wrist there, of which only the real joint turns).
#[inline(always)]
pub fn ik_pieper_position_roll<M: Math>(
    t: &IkPieperTable,
    limits: &[[f64; 2]; 4],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<4> {
    let mut out = IkSolutionSet::empty();
    let Some((r06, arms, na)) = position_arms::<M>(t, target) else {
        return out;
    };
    let prismatic3 = t.position.prismatic3();
    let [h1, h2, h3, h4, h5, _] = t.chain.h;
    // `R_06` is `R1 R2 R3 R4` on the arm's reachable rotations (the virtual
    // joints at 0): `(R1 R2 R3)^T R_06` must turn about h4 only.
    let (a4, u4) = (ik_apply(&r06, h4), ik_apply(&r06, h5));
    for arm in &arms[..na] {
        let (mut a, mut b) = (ik_rot_t(h1, arm.t[0], a4), ik_rot_t(h1, arm.t[0], u4));
        (a, b) = (ik_rot_t(h2, arm.t[1], a), ik_rot_t(h2, arm.t[1], b));
        if !prismatic3 {
            (a, b) = (ik_rot_t(h3, arm.t[2], a), ik_rot_t(h3, arm.t[2], b));
        }
        // NaN fails the tests too.
        let off = ik_norm::<M>(ik_sub(a, h4));
        // Near a double root of the position split the arm's joints are
        // accurate to about sqrt(eps) only, and so is the orientation it
        // reaches: a candidate within IK_FIVE_CANDIDATE is refined by
        // Gauss-Newton on the four joints (as in `ik_pieper_five`) and kept
        // only if it then reaches the target.
        let exact = off < 1e-9;
        if !exact && (off.is_nan() || off >= IK_FIVE_CANDIDATE || t.chain.reversed) {
            continue;
        }
        let q4 = ik_sp1::<M>(h4, h5, b);
        if exact {
            push_arm::<M, 4>(&mut out, arm, Some(q4), prismatic3, limits);
            continue;
        }
        let (r06t, p) = ik_chain_target(&t.chain, target);
        let prismatic = core::array::from_fn(|j| j == 2 && prismatic3);
        let angle = |(c, s): IkTrig| M::atan2(s, c);
        let q6 = [
            angle(arm.t[0]),
            angle(arm.t[1]),
            if prismatic3 { arm.d3 } else { angle(arm.t[2]) },
            angle(q4),
            0.0,
            0.0,
        ];
        let Some(q) = ik_polish_padded::<M, 4>(&t.chain, &prismatic, q6, &r06t, p) else {
            continue;
        };
        let branch = IkBranch {
            shoulder: arm.shoulder,
            wrist: false,
            elbow: arm.elbow,
        };
        push_padded(&mut out, &q, Some(branch), &prismatic, limits);
    }
    out
}

/// Closed-form inverse kinematics of a five-joint arm whose axes 4 and 5
/// meet in a point: every configuration reaching the target pose (up to
/// 8); a target the arm cannot reach (a tool direction it cannot point, a
/// position beyond its reach, a non-rigid or too distant target) has none.
///
/// `t` is the chain padded with a virtual sixth joint through the meeting
/// point: a spherical wrist there. Of the six-joint solutions
/// (`ik_pieper`), those with the virtual joint at 0 are the arm's. The code
/// generator tilts the virtual axis so that the six-joint wrist is never
/// singular where the virtual joint is at 0. Near a double root of the
/// position split the six-joint solution is accurate to about `sqrt(eps)`
/// only, so a virtual joint within `IK_FIVE_CANDIDATE` of 0 (but not within
/// 1e-12) marks a candidate, refined by Gauss-Newton on the five joints
/// (`polish::ik_polish_padded`) and kept only if it then reaches the target.
#[inline(always)]
pub fn ik_pieper_five<M: Math>(
    t: &IkPieperTable,
    limits: &[[f64; 2]; 5],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<5> {
    let mut out = IkSolutionSet::empty();
    let mut limits6 = [[f64::NEG_INFINITY, f64::INFINITY]; 6];
    limits6[..5].copy_from_slice(limits);
    let six = ik_pieper::<M>(t, &limits6, target);
    let prismatic3 = t.position.prismatic3();
    for (k, q) in six.as_slice().iter().enumerate() {
        let branch = six.branch(k);
        // Wrapped into [-pi, pi] (no limits on the virtual joint).
        if q[5].abs() <= 1e-12 {
            out.push(
                core::array::from_fn(|j| q[j]),
                branch,
                0.0,
                six.is_within_limits(k),
            );
            continue;
        }
        if q[5].abs() >= IK_FIVE_CANDIDATE || t.chain.reversed {
            continue;
        }
        let (r06, p) = ik_chain_target(&t.chain, target);
        let prismatic = core::array::from_fn(|j| j == 2 && prismatic3);
        let Some(q) = ik_polish_padded::<M, 5>(&t.chain, &prismatic, *q, &r06, p) else {
            continue;
        };
        push_padded(&mut out, &q, branch, &prismatic, limits);
    }
    out
}

/// The first `N` joints of a padded chain's refined solution `q`, the
/// revolute ones wrapped into `limits`, added to `out` with `branch`.
fn push_padded<const N: usize>(
    out: &mut IkSolutionSet<N>,
    q: &[f64; 6],
    branch: Option<IkBranch>,
    prismatic: &[bool; 6],
    limits: &[[f64; 2]; N],
) {
    let mut within = true;
    let q = core::array::from_fn(|j| {
        let [lo, hi] = limits[j];
        let v = if prismatic[j] {
            q[j]
        } else {
            ik_wrap(q[j], lo, hi)
        };
        within &= v >= lo && v <= hi;
        v
    });
    out.push(q, branch, 0.0, within);
}

/// The largest virtual-joint angle (rad) of a six-joint solution that
/// `ik_pieper_five` refines as a candidate of the five-joint arm: its
/// solutions come out of the padded closed form with the virtual joint at
/// most about `1e-7` from 0 (a double root of the position split, where
/// accuracy is `sqrt(eps)`), and others lie farther off. The four-joint
/// `ik_pieper_position_roll` takes the same bound for the angle between the
/// axis its arm reaches and the one the target needs.
pub const IK_FIVE_CANDIDATE: f64 = 1e-5;
