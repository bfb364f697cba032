//! Inverse dynamics by the recursive Newton-Euler algorithm in link
//! coordinates (Craig, *Introduction to Robotics*, eqs. 6.45-6.53;
//! Luh-Walker-Paul for standard DH), with the Newton-Euler equations written
//! about the frame origin so that the parameters enter linearly; friction
//! `FV qd + FC sign(qd)` and the rotor inertia `IA qdd` added per joint.
//! Every dw x v + w x (w x v) of a link (its origin's acceleration, its first
//! moment's force) is `U v` with Khalil and Dombre's U, formed once per link
//! (`link::u_matrix`), as in their customised Newton-Euler algorithm.

use crate::description::{Convention, JointKind, Robot};
use crate::link::{
    LinkGeometry, V3, add3, cross3, joint_torque, link_geometry, rot, rot_t, scale3, to_parent,
    u_matrix,
};
use crate::params::{FC, FV, IA, M, MX, MY, MZ, PARAMS_PER_JOINT, XX, XY, XZ, YY, YZ, ZZ};
use crate::sym::{Graph, Id};

/// The inputs of one Newton-Euler evaluation, as graph nodes (constants fold).
#[derive(Clone, Debug)]
pub struct NeInputs {
    /// Joint positions.
    pub q: Vec<Id>,
    /// Joint velocities.
    pub qd: Vec<Id>,
    /// Joint accelerations.
    pub qdd: Vec<Id>,
    /// Gravity in the base frame.
    pub gravity: V3,
    /// The 13n parameters.
    pub p: Vec<Id>,
    /// Add the friction terms `FV qd + FC sign(qd)`.
    pub friction: bool,
}

/// Recursive Newton-Euler: the joint torques for `inputs`.
pub fn newton_euler(g: &mut Graph, robot: &Robot, x: &NeInputs) -> Vec<Id> {
    let links = link_geometry(g, robot, &x.q);
    let wrenches = link_wrenches(g, robot, &links, x);
    let mut tau = joint_loads(g, robot, &links, &wrenches);
    for (i, t) in tau.iter_mut().enumerate() {
        let pk = &x.p[PARAMS_PER_JOINT * i..PARAMS_PER_JOINT * (i + 1)];
        let rotor = g.mul(pk[IA], x.qdd[i]);
        *t = g.add(*t, rotor);
        if x.friction {
            let fr = friction(g, x.qd[i], pk[FV], pk[FC]);
            *t = g.add(*t, fr);
        }
    }
    tau
}

/// The forward recursion of Newton-Euler for `x` on the chain `links`
/// (`link_geometry` at `x.q`): each link's force and moment about its frame
/// origin, in its own frame, `(F_i, N_i)` (Craig 6.45-6.51, written about the
/// origin). Rotor inertia and friction are not in them.
#[allow(clippy::needless_range_loop)] // index loops mirror the recursion's equations
pub(crate) fn link_wrenches(
    g: &mut Graph,
    robot: &Robot,
    links: &[LinkGeometry],
    x: &NeInputs,
) -> Vec<(V3, V3)> {
    let n = robot.dof();
    let z0 = g.zero();
    let standard = robot.convention == Convention::Standard;
    // Forward recursion: angular velocity w, angular acceleration dw, linear
    // acceleration a of the frame origin, all in the link's own frame.
    let mut w = [z0; 3];
    let mut dw = [z0; 3];
    let mut a = [
        g.neg(x.gravity[0]),
        g.neg(x.gravity[1]),
        g.neg(x.gravity[2]),
    ];
    let mut u = [[z0; 3]; 3];
    let mut forces = Vec::with_capacity(n);
    for i in 0..n {
        let LinkGeometry {
            r,
            offset: off,
            axis: z,
            ..
        } = links[i];
        let revolute = robot.joints[i].kind == JointKind::Revolute;
        let (qd, qdd) = (x.qd[i], x.qdd[i]);
        if !standard {
            // Acceleration of o_i, a point of link i-1 (Craig 6.47; U of link
            // i-1), then into frame i.
            let t = rot(g, &u, off);
            let s = add3(g, a, t);
            a = rot_t(g, &r, s);
        } else {
            a = rot_t(g, &r, a);
        }
        let wr = rot_t(g, &r, w);
        let dwr = rot_t(g, &r, dw);
        if revolute {
            // w_i = R^T w + z qd; dw_i = R^T dw + (R^T w) x z qd + z qdd (Craig 6.45, 6.46)
            let zqd = scale3(g, z, qd);
            w = add3(g, wr, zqd);
            let c = cross3(g, wr, zqd);
            let zqdd = scale3(g, z, qdd);
            let s = add3(g, dwr, c);
            dw = add3(g, s, zqdd);
        } else {
            w = wr;
            dw = dwr;
        }
        // dw x v + w x (w x v) for the points v of link i.
        u = u_matrix(g, w, dw);
        if standard {
            // o_i is fixed to link i and o_{i-1} lies on its axis.
            let t = rot(g, &u, off);
            a = add3(g, a, t);
        }
        if !revolute {
            // Sliding: 2 w x z qd + z qdd (Craig 6.49).
            let zqd = scale3(g, z, qd);
            let c = cross3(g, w, zqd);
            let two = g.constant(2.0);
            let c = scale3(g, c, two);
            let zqdd = scale3(g, z, qdd);
            let s = add3(g, a, c);
            a = add3(g, s, zqdd);
        }
        // Newton-Euler about the origin: F = m a + dw x h + w x (w x h),
        // N = I dw + w x (I w) + h x a.
        let pk = &x.p[PARAMS_PER_JOINT * i..PARAMS_PER_JOINT * (i + 1)];
        let inertia = [
            [pk[XX], pk[XY], pk[XZ]],
            [pk[XY], pk[YY], pk[YZ]],
            [pk[XZ], pk[YZ], pk[ZZ]],
        ];
        let h = [pk[MX], pk[MY], pk[MZ]];
        let ma = scale3(g, a, pk[M]);
        let uh = rot(g, &u, h);
        let force = add3(g, ma, uh);
        let idw = rot(g, &inertia, dw);
        let iw = rot(g, &inertia, w);
        let wiw = cross3(g, w, iw);
        let ha = cross3(g, h, a);
        let s = add3(g, idw, wiw);
        let moment = add3(g, s, ha);
        forces.push((force, moment));
    }
    forces
}

/// The backward recursion of Newton-Euler: the joint loads (torque about a
/// revolute axis, force along a prismatic one) of the link wrenches
/// `forces` (`link_wrenches`), `f_i = F_i + R_{i+1} f_{i+1}`, `n_i = N_i +
/// R_{i+1} n_{i+1} + p_{i+1} x (R_{i+1} f_{i+1})` about `o_i` in frame `i`
/// (Craig 6.52, 6.53). Linear in the wrenches.
pub(crate) fn joint_loads(
    g: &mut Graph,
    robot: &Robot,
    links: &[LinkGeometry],
    forces: &[(V3, V3)],
) -> Vec<Id> {
    let n = robot.dof();
    let z0 = g.zero();
    let mut tau = vec![z0; n];
    let mut f_next = [z0; 3];
    let mut n_next = [z0; 3];
    for i in (0..n).rev() {
        let (force, moment) = forces[i];
        let (mut f, mut m) = (force, moment);
        if i + 1 < n {
            let (rf, rn) = to_parent(g, &links[i + 1], f_next, n_next);
            f = add3(g, f, rf);
            m = add3(g, m, rn);
        }
        tau[i] = joint_torque(g, robot, &links[i], i, f, m);
        f_next = f;
        n_next = m;
    }
    tau
}

/// `FV qd + FC sign(qd)`.
pub(crate) fn friction(g: &mut Graph, qd: Id, fv: Id, fc: Id) -> Id {
    let v = g.mul(fv, qd);
    let s = g.sign(qd);
    let c = g.mul(fc, s);
    g.add(v, c)
}
