//! Closed-form inverse kinematics of the UR family (standard DH: a1 = 0,
//! |sin alpha1| = 1, alpha2 = alpha3 = 0, a4 = a5 = 0, |sin alpha4| =
//! |sin alpha5| = 1; row 6's a and alpha live in the tool frame) and of the
//! seed paper's five-joint arm (the same first five rows, a tool along z5):
//! Hawkins' method as in the paper (eqs. 2-3 to 2-16), with the sign
//! conventions read off the table instead of assumed. Angles travel as
//! (cos, sin) pairs; atan2 runs once per output angle. A generated module's
//! `ik` calls it with the robot's `IkUrTable`.

use super::math::Math;
use super::numeric_ik::ik_is_rigid;
use super::rotations::{
    IkAngles, IkWristRoot, ik_chain_pose, ik_column, ik_reflect, ik_rx_quarter_t, ik_rz_t, ik_trig,
    ik_wrist_angles,
};
use super::solutions::{IkBranch, IkSolutionSet, ik_wrap};
use super::subproblems::{IK_CALIBRATED_DOUBT, IK_CALIBRATED_REACH, ik_calibrated_doubtful};
use super::tables::IkUrTable;

/// The closed-form solutions for a target pose (row-major, base to tool).
/// Six joints: the full pose; five joints: the tool position and the tool z
/// axis (a 5-D target), each solution reporting its roll error. Out of reach,
/// NaN/inf or non-rigid targets give no solution.
///
/// At the wrist singularity (sin theta5 = 0) six joints take joint 6 at 0
/// and put the whole wrist rotation on theta4; five joints choose the wrist
/// angle theta2 + theta3 + theta4 that matches the target's roll (its x axis),
/// so the answer is a valid configuration.
#[allow(clippy::needless_range_loop)]
// index loops over small fixed arrays
// Inlined into the module's `ik`, so the constant table folds into the code.
#[inline(always)]
pub fn ik_ur<M: Math, const N: usize>(
    t: &IkUrTable,
    limits: &[[f64; 2]; N],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<N> {
    let mut out = IkSolutionSet::empty();
    if !(N == 5 || N == 6) || !ik_is_rigid(target) {
        return out;
    }
    let (rn, pn) = ik_chain_pose(&t.base_inv, target, &t.tool_inv);
    let (xn, z) = (ik_column(&rn, 0), ik_column(&rn, 2));
    // Wrist point o5 (eq. 2-3): six joints o5 = p6 - d6 z; five joints o5 = p5.
    let c: [f64; 3] = if N == 6 {
        core::array::from_fn(|i| pn[i] - t.d[5] * z[i])
    } else {
        pn
    };
    // theta1 (2-4..2-6): in frame 1 the wrist point sits at height d2 + d3 + d4
    // above the arm plane: s1 (sin th1 x - cos th1 y) = d2 + d3 + d4.
    let h = t.d[1] + t.d[2] + t.d[3];
    let (th1s, n1) = ik_trig::<M>(-c[1], c[0], h / t.s1, t.slack);
    // A calibrated arm's nominal set is in doubt (`IkSolutionSet::doubt`:
    // the general solver runs on the real table too) only where the real arm
    // may have solutions the nominal gives no starting point for: beyond a
    // root pair's reach by less than IK_CALIBRATED_REACH slacks (within
    // `slack` the pair is reflected into reach, `ik_trig`, and the polish
    // finds the real pair from there), or at a singularity where a solution
    // set of the nominal table is a continuum (an axis alignment). Near a
    // fold with its roots or reflected roots given, the polish finds what the
    // real arm has there; a branch it loses (no convergence, or two merged)
    // brings in the general solver all the same (`calibrated::ik_calibrated`).
    // Here: the wrist point near the cylinder of radius h about axis 1.
    // An error dh of h turns theta1 by `turn` = dh / sqrt(n - h^2), far more
    // than dh near the singularity; dh is taken as 0.4 slack sqrt(n): twice
    // the calibration's relative size (the slack is at least five times it),
    // since the offsets of several joints add up in h. `lever`: how far the
    // real arm's wrist point may then sit from the nominal one across the arm
    // plane (frame 1's x, +-sqrt(n - h^2) for the two roots), h turn.
    let (mut turn, mut lever) = (0.0, 0.0);
    if t.slack > 0.0 {
        let n = c[0] * c[0] + c[1] * c[1];
        let up = c[2] - t.d[0];
        // Seeded: `ik_trig` gave theta1's roots, or the reflected pair.
        let seeded = n1 > 0;
        if ik_calibrated_doubtful::<M>(n, h * h, n + up * up, t.slack, seeded) {
            out.doubt();
        }
        let gap = n - h * h;
        if gap > 0.0 {
            turn = 0.4 * t.slack * M::sqrt(n) / M::sqrt(gap);
            lever = turn * h.abs();
        }
    }
    // Five joints: no joint 6, and the roll stays free (c of the wrist is the roll error).
    let c_singular = if N == 6 { -t.theta[5] } else { 0.0 };
    // First every angle as an atan2 argument pair, then all the atan2 at once.
    let mut ang = IkAngles::new();
    // Per (theta1, theta5) candidate: branch flags, theta1's lane, the wrist
    // root, the lanes of th3, phi = atan2(y, x) and beta, and the number of
    // elbow roots.
    let mut cands = [(0usize, 0usize, IkWristRoot::default(), [0usize; 3], 0usize); 4];
    let mut nc = 0;
    for (i1, &(c1, sn1)) in th1s[..n1].iter().enumerate() {
        let k1 = ang.add(sn1, c1);
        // Into frame 1: R01 = Rz(th1) Rx(s1 90), o1 = (0, 0, d1).
        let to1 = |v: [f64; 3]| ik_rx_quarter_t(t.s1, ik_rz_t(c1, sn1, v));
        let w1 = to1([c[0], c[1], c[2] - t.d[0]]);
        // R16 = Rz(psi) Rx(s4) Rz(th5) Rx(s5) Rz(th6), psi = th2 + th3 + th4 (2-7..2-11).
        let z1 = to1(z);
        // Near the wrist singularity (|sin th5| = |z1_xy| small) the nominal
        // wrist splits th4 and th6 by the calibration offsets' noise. theta1's
        // error `turn` moves z1 by up to `turn` (dz1 below), so the real arm's
        // wrist may be singular where the nominal one is `turn` away.
        let s5_2 = z1[0] * z1[0] + z1[1] * z1[1];
        let near5 = IK_CALIBRATED_DOUBT + turn;
        if t.slack > 0.0 && s5_2 < near5 * near5 {
            out.doubt();
        }
        // The elbow's lever: theta1's error `turn` also turns the approach
        // axis in frame 1, about y1 (axis 1 is s1 y1 there): dz1 = turn (z1_z,
        // 0, -z1_x) up to sign, so psi (the angle of z1_xy) moves by turn
        // |z1_y z1_z| / |z1_xy|^2, and the wrist point o4 = o5 - d5 z4 with it
        // by d5 times that: near the shoulder singularity far more than
        // `lever`, at a wrist far from its own.
        let elbow_lever = if t.slack > 0.0 {
            lever + turn * (z1[1] * z1[2] * t.d[4]).abs() / s5_2
        } else {
            0.0
        };
        let (wrists, n5) = ik_wrist_angles::<M>(z1, to1(xn), t.s4, t.s5, c_singular, &mut ang);
        for (i5, wr) in wrists[..n5].iter().enumerate() {
            // o4 = o5 - d5 z4, z4 = Rz(psi) Rx(s4) e_z in frame 1; then the planar
            // 2R (2-12..2-16): (x, y) = a2 (c2, s2) + a3 (c23, s23).
            let x = w1[0] - t.d[4] * t.s4 * wr.sa;
            let y = w1[1] + t.d[4] * t.s4 * wr.ca;
            let c3 = (x * x + y * y - t.a2 * t.a2 - t.a3 * t.a3) / (2.0 * t.a2 * t.a3);
            if c3.abs() > 1.0 + 1e-12 + t.slack || c3.is_nan() {
                // Beyond the nominal elbow's reach (and its reflected pair's),
                // perhaps not the real one's: by less than IK_CALIBRATED_REACH
                // slacks, or than the wrist point's uncertainty `elbow_lever`
                // moves c3 (|(x, y)| elbow_lever / |a2 a3|).
                if t.slack > 0.0
                    && (c3.abs() < 1.0 + IK_CALIBRATED_REACH * t.slack
                        || c3.abs() - 1.0
                            < M::sqrt(x * x + y * y) * elbow_lever / (t.a2 * t.a3).abs())
                {
                    out.doubt();
                }
                continue;
            }
            let c3 = ik_reflect(c3, t.slack);
            let s3 = M::sqrt((1.0 - c3 * c3).max(0.0));
            let lanes = [
                ang.add(s3, c3),
                ang.add(y, x),
                ang.add(t.a3 * s3, t.a2 + t.a3 * c3),
            ];
            cands[nc] = (i1 + 2 * i5, k1, *wr, lanes, usize::from(s3 != 0.0) + 1);
            nc += 1;
        }
    }
    let a = ang.solve::<M>();
    for &(flags, k1, wr, [k3, kphi, kbeta], roots3) in &cands[..nc] {
        let [psi, th5, th6] = wr.angles(a);
        // Joints 1, 5 and 6 are wrapped once for both elbow roots.
        let mut q = [0.0; N];
        let mut shared_within = true;
        let shared = [(0, a[k1]), (4, th5), (5, th6)];
        for &(j, th) in &shared[..N - 3] {
            q[j] = ik_wrap(th - t.theta[j], limits[j][0], limits[j][1]);
            shared_within &= q[j] >= limits[j][0] && q[j] <= limits[j][1];
        }
        for i3 in 0..roots3 {
            let sign = if i3 == 0 { 1.0 } else { -1.0 };
            let th2 = a[kphi] - sign * a[kbeta];
            let th3 = sign * a[k3];
            let th4 = psi - th2 - th3;
            let mut within = shared_within;
            for (j, th) in [(1, th2), (2, th3), (3, th4)] {
                q[j] = ik_wrap(th - t.theta[j], limits[j][0], limits[j][1]);
                within &= q[j] >= limits[j][0] && q[j] <= limits[j][1];
            }
            let roll = if N == 5 { th6 } else { 0.0 };
            let branch = IkBranch {
                shoulder: flags & 1 == 1,
                wrist: flags & 2 == 2,
                elbow: i3 == 1,
            };
            out.push(q, Some(branch), roll, within);
        }
    }
    out
}
