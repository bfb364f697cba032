//! `d tau / d q` and `d tau / d qd` of the inverse dynamics by the analytical
//! recursion of Carpentier & Mansard (2018, "Analytical derivatives of rigid
//! body dynamics algorithms", Algorithm 1), written on symbols: one candidate
//! beside the graph's forward and reverse modes (`crate::derivatives` keeps
//! whichever has the fewest operations).
//!
//! Every quantity is a spatial vector in the base frame about its origin
//! (Featherstone's notation): a motion `(w, v)` (angular velocity, velocity of
//! the body point at the origin), a force `(n, f)` (moment about the origin,
//! force). Joint `i` has the twist `S_i` (`(z, o x z)` for a revolute axis `z`
//! through `o`, `(0, z)` for a prismatic one), and, for `k <= i`,
//! `d S_i / d q_k = S_k x S_i`; body inertias move as
//! `d Y / d q_k = S_k x* Y - Y S_k x`. Differentiating Newton-Euler
//! (`v_i = v_{i-1} + S_i qd_i`, `a_i = a_{i-1} + S_i qdd_i + (v_i x S_i) qd_i`,
//! `f_i = Y_i a_i + v_i x* Y_i v_i`, `F_i` the sum of `f_l` for `l >= i`,
//! `tau_i = S_i . F_i`) gives, with `V_k = v_{k-1} x S_k`,
//! `A_k = a_{k-1} x S_k + v_{k-1} x V_k` and `dY_l W = v_l x* (Y_l W) -
//! Y_l (v_l x W) + W x* (Y_l v_l)` (linear in `W`):
//!
//! - `d f_l / d q_k = S_k x* f_l + Y_l A_k + dY_l V_k` for `l >= k`;
//! - `d f_l / d qd_k = Y_l (2 V_k) + dY_l S_k` for `l >= k`;
//! - for `k <= i`, the rotation terms cancel in `tau_i` (`(S_k x S_i) . F =
//!   -S_i . (S_k x* F)`): `d tau_i / d q_k = (Y^C_i S_i) . A_k +
//!   (dY^C_i^T S_i) . V_k` and `d tau_i / d qd_k = (Y^C_i S_i) . 2 V_k +
//!   (dY^C_i^T S_i) . S_k`, with `Y^C`, `dY^C` summed over the subtree;
//! - for `k > i`, `d tau_i / d q_k = S_i . (Y^C_k A_k + dY^C_k V_k + S_k x*
//!   F_k)` and `d tau_i / d qd_k = S_i . (Y^C_k 2 V_k + dY^C_k S_k)`.
//!
//! Friction adds `diag(FV)` to `d tau / d qd`; the rotor inertia `IA qdd` and
//! the sign of the Coulomb term have no derivative here.

use crate::crba::{Composite, transform};
use crate::description::{Convention, JointKind, Robot};
use crate::kinematics::Frame;
use crate::link::{V3, add3, cross3, dot3, link_geometry, scale3};
use crate::params::{FV, PARAMS_PER_JOINT, flat_index};
use crate::rnea::NeInputs;
use crate::sym::{Graph, Id};

/// A spatial vector: angular part, then linear part.
type S6 = [V3; 2];

fn add6(g: &mut Graph, a: S6, b: S6) -> S6 {
    [add3(g, a[0], b[0]), add3(g, a[1], b[1])]
}

fn scale6(g: &mut Graph, a: S6, s: Id) -> S6 {
    [scale3(g, a[0], s), scale3(g, a[1], s)]
}

/// Motion cross motion: `(w, v) x (w', v') = (w x w', w x v' + v x w')`.
fn cross_motion(g: &mut Graph, m: S6, x: S6) -> S6 {
    let ang = cross3(g, m[0], x[0]);
    let a = cross3(g, m[0], x[1]);
    let b = cross3(g, m[1], x[0]);
    [ang, add3(g, a, b)]
}

/// Motion cross force: `(w, v) x* (n, f) = (w x n + v x f, w x f)`.
fn cross_force(g: &mut Graph, m: S6, f: S6) -> S6 {
    let a = cross3(g, m[0], f[0]);
    let b = cross3(g, m[1], f[1]);
    [add3(g, a, b), cross3(g, m[0], f[1])]
}

/// The pairing of a motion and a force (power).
fn pair(g: &mut Graph, m: S6, f: S6) -> Id {
    let a = dot3(g, m[0], f[0]);
    let b = dot3(g, m[1], f[1]);
    g.add(a, b)
}

/// The spatial inertia about the origin (mass `m`, first moment `h`, tensor
/// `J` about the origin) applied to a motion: `(J w + h x v, m v + w x h)`.
fn inertia_apply(g: &mut Graph, y: &Composite, x: S6) -> S6 {
    let jw: V3 = std::array::from_fn(|r| g.dot(&y.j[r], &x[0]));
    let hv = cross3(g, y.h, x[1]);
    let mv = scale3(g, x[1], y.m);
    let wh = cross3(g, x[0], y.h);
    [add3(g, jw, hv), add3(g, mv, wh)]
}

/// The inertia variation `dY W = v x* (Y W) - Y (v x W) + W x* (Y v)` of
/// a body with inertia `Y` moving at `v = (w, u)`, momentum `Y v = (h_a,
/// h_l)`. Worked out in blocks, it ignores the linear part of `W = (al, be)`:
/// `dY W = (T al, -2 h_l x al)` with the 3x3
/// `T = [w]x J - J [w]x - [u]x [c]x - [c]x [u]x - [h_a]x` (`c` the first
/// moment, `J` the tensor about the origin), so a body's variation is `T`
/// (row-major) and `h_l`, and sums over a subtree entry by entry.
#[derive(Clone, Copy)]
struct Variation {
    t: [[Id; 3]; 3],
    l: V3,
}

fn variation(g: &mut Graph, y: &Composite, v: S6, h: S6) -> Variation {
    let [w, u] = v;
    let c = y.h;
    // [w]x J - J [w]x = W J + (W J)^T (J symmetric): symmetric.
    let wj: [[Id; 3]; 3] = std::array::from_fn(|a| {
        let col = |b: usize| [y.j[0][b], y.j[1][b], y.j[2][b]];
        std::array::from_fn(|b| cross3(g, w, col(b))[a])
    });
    // [u]x [c]x + [c]x [u]x = c u^T + u c^T - 2 (u . c) 1.
    let uc = dot3(g, u, c);
    let uc2 = g.add(uc, uc);
    let z = g.zero();
    let mut t = [[z; 3]; 3];
    for a in 0..3 {
        for b in a..3 {
            let s = g.add(wj[a][b], wj[b][a]);
            let p = g.mul(c[a], u[b]);
            let q = g.mul(u[a], c[b]);
            let pq = g.add(p, q);
            let cu = if a == b { g.sub(pq, uc2) } else { pq };
            let e = g.sub(s, cu);
            t[a][b] = e;
            t[b][a] = e;
        }
    }
    // - [h_a]x.
    let ha = h[0];
    for (a, b, k) in [(0, 1, 2), (1, 2, 0), (2, 0, 1)] {
        t[a][b] = g.add(t[a][b], ha[k]);
        t[b][a] = g.sub(t[b][a], ha[k]);
    }
    Variation { t, l: h[1] }
}

impl Variation {
    fn add(&self, g: &mut Graph, o: &Variation) -> Variation {
        Variation {
            t: std::array::from_fn(|a| std::array::from_fn(|b| g.add(self.t[a][b], o.t[a][b]))),
            l: add3(g, self.l, o.l),
        }
    }

    /// `dY W`.
    fn apply(&self, g: &mut Graph, x: S6) -> S6 {
        let al = x[0];
        let ta: V3 = std::array::from_fn(|a| g.dot(&self.t[a], &al));
        let la = cross3(g, self.l, al);
        let two = g.constant(-2.0);
        [ta, scale3(g, la, two)]
    }

    /// The angular part of `dY^T W` (its linear part is zero):
    /// `T^T al + 2 h_l x be`.
    fn apply_t(&self, g: &mut Graph, x: S6) -> V3 {
        let tt: V3 = std::array::from_fn(|b| {
            let col = [self.t[0][b], self.t[1][b], self.t[2][b]];
            g.dot(&col, &x[0])
        });
        let lb = cross3(g, self.l, x[1]);
        let two = g.constant(2.0);
        let lb2 = scale3(g, lb, two);
        add3(g, tt, lb2)
    }
}

/// `(d tau / d q, d tau / d qd)` of `newton_euler(g, robot, x)` (with
/// friction when `x.friction`), row `i` for `tau_i`.
#[allow(clippy::needless_range_loop)] // index loops mirror the recursion's equations
pub fn rnea_derivatives(
    g: &mut Graph,
    robot: &Robot,
    x: &NeInputs,
) -> (Vec<Vec<Id>>, Vec<Vec<Id>>) {
    let n = robot.dof();
    let z0 = g.zero();
    let links = link_geometry(g, robot, &x.q);
    let standard = robot.convention == Convention::Standard;
    // Frames of the links in the base frame.
    let mut frames: Vec<Frame> = Vec::with_capacity(n + 1);
    frames.push(Frame::identity(g));
    for (i, link) in links.iter().enumerate() {
        let local = Frame {
            r: link.r,
            p: link.origin_in_parent,
        };
        let f = frames[i].compose(g, &local);
        frames.push(f);
    }
    // Forward: twists, velocities, accelerations, inertias and their
    // variations, body forces.
    let mut s = Vec::with_capacity(n);
    let mut big_v = Vec::with_capacity(n);
    let mut big_a = Vec::with_capacity(n);
    let mut inertias = Vec::with_capacity(n);
    let mut variations = Vec::with_capacity(n);
    let mut forces = Vec::with_capacity(n);
    let mut v: S6 = [[z0; 3]; 2];
    let mut a: S6 = [
        [z0; 3],
        [
            g.neg(x.gravity[0]),
            g.neg(x.gravity[1]),
            g.neg(x.gravity[2]),
        ],
    ];
    for i in 0..n {
        // The axis of joint i: z_{i-1} through o_{i-1} (standard), z_i through o_i (modified).
        let on = if standard { &frames[i] } else { &frames[i + 1] };
        let z = on.z_axis();
        let si: S6 = match robot.joints[i].kind {
            JointKind::Revolute => [z, cross3(g, on.p, z)],
            JointKind::Prismatic => [[z0; 3], z],
        };
        let vk = cross_motion(g, v, si);
        let ak = {
            let t1 = cross_motion(g, a, si);
            let t2 = cross_motion(g, v, vk);
            add6(g, t1, t2)
        };
        // v_i x S_i = v_{i-1} x S_i (S_i x S_i = 0).
        let sqd = scale6(g, si, x.qd[i]);
        v = add6(g, v, sqd);
        let sqdd = scale6(g, si, x.qdd[i]);
        let vqd = scale6(g, vk, x.qd[i]);
        let t = add6(g, a, sqdd);
        a = add6(g, t, vqd);
        let pk = &x.p[PARAMS_PER_JOINT * i..PARAMS_PER_JOINT * (i + 1)];
        let local = Composite::of_link(pk);
        let f = &frames[i + 1];
        let y = transform(g, &local, &f.r, f.p);
        let h = inertia_apply(g, &y, v);
        let ya = inertia_apply(g, &y, a);
        let vh = cross_force(g, v, h);
        forces.push(add6(g, ya, vh));
        variations.push(variation(g, &y, v, h));
        inertias.push(y);
        s.push(si);
        big_v.push(vk);
        big_a.push(ak);
    }
    // Backward: composites over the subtree.
    let mut comp_y = inertias.clone();
    let mut comp_dy = variations.clone();
    let mut comp_f = forces.clone();
    for i in (0..n.saturating_sub(1)).rev() {
        comp_y[i] = inertias[i].plus(g, &comp_y[i + 1]);
        comp_dy[i] = variations[i].add(g, &comp_dy[i + 1]);
        comp_f[i] = add6(g, forces[i], comp_f[i + 1]);
    }
    let mut dq = vec![vec![z0; n]; n];
    let mut dqd = vec![vec![z0; n]; n];
    let two = g.constant(2.0);
    let dfda: Vec<S6> = (0..n).map(|i| inertia_apply(g, &comp_y[i], s[i])).collect();
    let dytj: Vec<V3> = (0..n).map(|i| comp_dy[i].apply_t(g, s[i])).collect();
    for k in 0..n {
        let (vk, ak, sk) = (big_v[k], big_a[k], s[k]);
        let vk2 = scale6(g, vk, two);
        for i in k..n {
            let t1 = pair(g, ak, dfda[i]);
            let t2 = dot3(g, vk[0], dytj[i]);
            dq[i][k] = g.add(t1, t2);
            let t1 = pair(g, vk2, dfda[i]);
            let t2 = dot3(g, sk[0], dytj[i]);
            dqd[i][k] = g.add(t1, t2);
        }
        if k > 0 {
            let ya = inertia_apply(g, &comp_y[k], ak);
            let dyv = comp_dy[k].apply(g, vk);
            let sf = cross_force(g, sk, comp_f[k]);
            let t = add6(g, ya, dyv);
            let dfdq = add6(g, t, sf);
            let yv = inertia_apply(g, &comp_y[k], vk2);
            let dys = comp_dy[k].apply(g, sk);
            let dfdv = add6(g, yv, dys);
            for i in 0..k {
                dq[i][k] = pair(g, s[i], dfdq);
                dqd[i][k] = pair(g, s[i], dfdv);
            }
        }
    }
    if x.friction {
        for i in 0..n {
            dqd[i][i] = g.add(dqd[i][i], x.p[flat_index(i, FV)]);
        }
    }
    (dq, dqd)
}
