//! Closed-form inverse kinematics of any six-joint revolute chain with three
//! consecutive parallel axes: axes 2, 3, 4 (as on Universal Robots' and
//! similar arms, with any wrist offsets and twists), or axes 3, 4, 5 on the
//! chain read backwards. The decomposition follows Elias & Wen 2022
//! (IK-Geo, "three parallel"), written on `subproblems`:
//!
//! - the parallel joints only turn about `h2`, so `h2 . R1^T p_16 - h2 .
//!   (p12 + p23 + p34 + p45) = h2 . R5 p56` and `h2 . R1^T R06 h6 = h2 . R5
//!   h6`: two equations in q1 and q5 alone, two ellipses (a quartic), or,
//!   where axes 5 and 6 meet (`p56 = 0`), one SP4 for q1 and one for q5;
//! - q6 by SP1 from `R6^T R5^T h2 = R06^T R1 h2`, the sum q2 + q3 + q4 by SP1;
//! - the planar elbow: q3 by SP3, q2 by SP1, q4 from the sum.
//!
//! Up to 8 solutions.

use super::math::Math;
use super::numeric_ik::ik_is_rigid;
use super::polish::ik_refine;
use super::rotations::{IkAngles, ik_apply, ik_apply_t, ik_chain_target};
use super::solutions::{IK_ROUGH_SAME, IK_SAME, IkBranch, IkSolutionSet};
use super::subproblems::{
    IkNotes, IkV3, ik_axpy, ik_cmul, ik_cross, ik_dot, ik_ellipses_noted, ik_neg, ik_rot, ik_rot_t,
    ik_sp1, ik_sp3_noted, ik_sp4_noted, ik_sub,
};
use super::tables::IkParallelTable;

/// The coefficients `(g . x_perp, g . (k x x))` and the constant
/// `(g . k)(k . x)` of `g . rot(k, t) x` in `(cos t, sin t)`.
#[inline(always)]
fn ik_linear(g: IkV3, k: IkV3, x: IkV3) -> ([f64; 2], f64) {
    let kx = ik_dot(k, x);
    let perp = ik_axpy(x, -kx, k);
    (
        [ik_dot(g, perp), ik_dot(g, ik_cross(k, x))],
        ik_dot(g, k) * kx,
    )
}

/// Every closed-form solution for a target pose (base to tool, row-major).
/// Out of reach, NaN/inf or non-rigid targets give no solution.
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
pub fn ik_three_parallel<M: Math>(
    t: &IkParallelTable,
    limits: &[[f64; 2]; 6],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6> {
    let mut out = IkSolutionSet::empty();
    let mut notes = IkNotes::default();
    if !ik_is_rigid(target) {
        return out;
    }
    let c = &t.chain;
    let (r06, p) = ik_chain_target(c, target);
    let apply = |v: IkV3| ik_apply(&r06, v);
    let [h1, h2, h3, h4, h5, h6] = c.h;
    let [p01, p12, p23, p34, p45, p56, p6t] = c.p;
    let k1 = ik_neg(h1);
    let p16 = ik_sub(ik_sub(p, p01), apply(p6t));
    let a6 = apply(h6);
    let sum = ik_axpy(ik_axpy(ik_axpy(p12, 1.0, p23), 1.0, p34), 1.0, p45);
    // Up to 4 (q1, q5) pairs, with their branch flags.
    let mut pairs = [((1.0, 0.0), (1.0, 0.0), false, false); 5];
    let mut np = 0;
    if t.decoupled {
        // h2 . R1^T p16 = h2 . sum (p56 = 0), then h2 . R5 h6 = h2 . R1^T a6.
        let (t1, n1) = ik_sp4_noted::<M>(h2, k1, p16, ik_dot(h2, sum), c.slack, &mut notes);
        for (i, &q1) in t1[..n1].iter().enumerate() {
            let d = ik_dot(h2, ik_rot(k1, q1, a6));
            let (t5, n5) = ik_sp4_noted::<M>(h2, h5, h6, d, c.slack, &mut notes);
            for (j, &q5) in t5[..n5].iter().enumerate() {
                pairs[np] = (q1, q5, i == 1, j == 1);
                np += 1;
            }
        }
    } else {
        // (h2 . R1^T p16 - h2 . sum, h2 . R1^T a6) = (h2 . R5 p56, h2 . R5 h6).
        let (lp, cp) = ik_linear(h2, k1, p16);
        let (la, ca) = ik_linear(h2, k1, a6);
        let (rp, dp) = ik_linear(h2, h5, p56);
        let (rh, dh) = ik_linear(h2, h5, h6);
        let m1 = [lp, la];
        let o1 = [cp - ik_dot(h2, sum), ca];
        let m5 = [rp, rh];
        let o5 = [dp, dh];
        let (roots, n) = ik_ellipses_noted::<M>(m1, o1, m5, o5, c.slack, &mut notes);
        for (i, &(q1, q5)) in roots[..n].iter().enumerate().take(4) {
            pairs[np] = (q1, q5, i & 1 == 1, i >> 1 == 1);
            np += 1;
        }
    }
    // Signs of the parallel axes against h2: R2 R3 R4 = rot(h2, q2 + s3 q3 + s4 q4).
    let (s3, s4) = (ik_dot(h3, h2).signum(), ik_dot(h4, h2).signum());
    // A vector normal to h2 for SP1 on the sum (h5 is not along h2 on an arm
    // whose wrist leaves the plane of the parallel joints).
    let x = ik_axpy(h5, -ik_dot(h5, h2), h2);
    let mut ang = IkAngles::new();
    let mut sols = [([0usize; 6], IkBranch::default()); 8];
    let mut ns = 0;
    for &(q1, q5, shoulder, wrist) in &pairs[..np] {
        // q6: R6^T (R5^T h2) = R06^T R1 h2.
        let q6 = ik_sp1::<M>(
            ik_neg(h6),
            ik_rot_t(h5, q5, h2),
            ik_apply_t(&r06, ik_rot(h1, q1, h2)),
        );
        // The sum: rot(h2, q234) x = R1^T R06 R6^T R5^T x.
        let y = ik_rot_t(h1, q1, apply(ik_rot_t(h6, q6, ik_rot_t(h5, q5, x))));
        let q234 = ik_sp1::<M>(h2, x, y);
        // The elbow: R2 (p23 + R3 p34) = R1^T p16 - p12 - R234 (p45 + R5 p56).
        let tail = ik_rot(h2, q234, ik_axpy(p45, 1.0, ik_rot(h5, q5, p56)));
        let w = ik_sub(ik_sub(ik_rot(k1, q1, p16), p12), tail);
        let d = M::sqrt(ik_dot(w, w));
        let (t3, n3) = ik_sp3_noted::<M>(h3, p34, ik_neg(p23), d, c.slack, &mut notes);
        let lanes15 = [
            ang.add(q1.1, q1.0),
            ang.add(q5.1, q5.0),
            ang.add(q6.1, q6.0),
        ];
        for (k, &q3) in t3[..n3].iter().enumerate() {
            let v = ik_axpy(p23, 1.0, ik_rot(h3, q3, p34));
            let q2 = ik_sp1::<M>(h2, v, w);
            // s4 q4 = q234 - q2 - s3 q3: e^{i q234} e^{-i q2} e^{-i s3 q3}.
            let r = ik_cmul(ik_cmul(q234, (q2.0, -q2.1)), (q3.0, -s3 * q3.1));
            let q4 = (r.0, s4 * r.1);
            if ns == sols.len() {
                break;
            }
            sols[ns] = (
                [
                    lanes15[0],
                    ang.add(q2.1, q2.0),
                    ang.add(q3.1, q3.0),
                    ang.add(q4.1, q4.0),
                    lanes15[1],
                    lanes15[2],
                ],
                IkBranch {
                    shoulder,
                    wrist,
                    elbow: k == 1,
                },
            );
            ns += 1;
        }
    }
    if notes.doubt {
        out.doubt();
    }
    let angle = ang.solve::<M>();
    // Near a singular configuration, each solution refined on the chain
    // (as in `pieper::ik_pieper`).
    for &(lanes, branch) in &sols[..ns] {
        let mut q = core::array::from_fn(|j| angle[lanes[j]]);
        if notes.rough {
            q = ik_refine::<M>(c, &[false; 6], q, &r06, p);
        }
        let same = if notes.rough { IK_ROUGH_SAME } else { IK_SAME };
        out.push_chain(q, c.reversed, None, limits, Some(branch), same);
    }
    out
}
