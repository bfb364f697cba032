//! The regressors, linear in the standard parameters `p`.
//!
//! - Y(q, qd, qdd): column k is the inverse dynamics at `p = e_k` (exact,
//!   since tau is linear in p with no constant term); constant folding makes
//!   each column cost only what depends on that parameter.
//! - The Slotine-Li regressor, `Y_SL p = D a + C(q, qd) v + G + F(qd)`, by
//!   polarisation: the Christoffel symbols are symmetric in their last two
//!   indices, so with `n(x, y) = D y + C(q, x) x` (Newton-Euler without
//!   gravity and friction)
//!   `D a + C(q, qd) v = 1/2 [n(qd + v, 2a) - n(qd, 0) - n(v, 0)]`; column k
//!   is that at `p = e_k`, plus `G(e_k)` and the friction columns of qd.
//!   Newton-Euler's backward recursion is linear in the link wrenches, so
//!   the four evaluations' wrenches are combined link by link first and
//!   carried down the chain once.

use crate::description::Robot;
use crate::link::link_geometry;
use crate::params::{FC, FV, IA, flat_index};
use crate::rnea::{NeInputs, friction, joint_loads, link_wrenches, newton_euler};
use crate::sym::{Graph, Id};

/// `(Y, Y_SL)`, each n x 13n, for the inputs `full` (q, qd, qdd, gravity;
/// its parameters are replaced by unit vectors) and the Slotine-Li
/// reference velocity `v` and acceleration `a`.
pub fn regressors(
    g: &mut Graph,
    robot: &Robot,
    full: &NeInputs,
    v: &[Id],
    a: &[Id],
) -> (Vec<Vec<Id>>, Vec<Vec<Id>>) {
    let n = robot.dof();
    let (zero, one) = (g.zero(), g.one());
    let zeros = vec![zero; n];
    let (qd, p) = (&full.qd, &full.p);
    // Slotine-Li by polarisation (see the module documentation).
    let two = g.constant(2.0);
    let half = g.constant(0.5);
    let qd_plus_v: Vec<Id> = qd.iter().zip(v).map(|(&x, &y)| g.add(x, y)).collect();
    let two_a: Vec<Id> = a.iter().map(|&x| g.mul(two, x)).collect();
    let mut regressor = vec![Vec::with_capacity(p.len()); n];
    let mut regressor_slotine_li = vec![Vec::with_capacity(p.len()); n];
    let links = link_geometry(g, robot, &full.q);
    for k in 0..p.len() {
        let mut unit = vec![zero; p.len()];
        unit[k] = one;
        let at_unit = NeInputs {
            p: unit,
            ..full.clone()
        };
        let col = newton_euler(g, robot, &at_unit);
        let wrenches = |g: &mut Graph, qd: &[Id], qdd: &[Id], gravity: [Id; 3]| {
            let x = NeInputs {
                qd: qd.to_vec(),
                qdd: qdd.to_vec(),
                gravity,
                friction: false,
                ..at_unit.clone()
            };
            link_wrenches(g, robot, &links, &x)
        };
        let both = wrenches(g, &qd_plus_v, &two_a, [zero; 3]);
        let only_qd = wrenches(g, qd, &zeros, [zero; 3]);
        let only_v = wrenches(g, v, &zeros, [zero; 3]);
        let gravity_k = wrenches(g, &zeros, &zeros, full.gravity);
        // Per link: 1/2 (both - only_qd - only_v) + gravity, each of the
        // six components.
        let mut combine = |b: [Id; 3], q: [Id; 3], w: [Id; 3], gr: [Id; 3]| -> [Id; 3] {
            core::array::from_fn(|c| {
                let s = g.sub(b[c], q[c]);
                let s = g.sub(s, w[c]);
                let s = g.mul(half, s);
                g.add(s, gr[c])
            })
        };
        let combined: Vec<([Id; 3], [Id; 3])> = (0..n)
            .map(|j| {
                let f = combine(both[j].0, only_qd[j].0, only_v[j].0, gravity_k[j].0);
                let m = combine(both[j].1, only_qd[j].1, only_v[j].1, gravity_k[j].1);
                (f, m)
            })
            .collect();
        let loads = joint_loads(g, robot, &links, &combined);
        for i in 0..n {
            // The rotor's 1/2 (IA 2a - 0 - 0) = IA a, and the friction of qd.
            let rotor = g.mul(at_unit.p[flat_index(i, IA)], a[i]);
            let s = g.add(loads[i], rotor);
            let f = friction(
                g,
                qd[i],
                at_unit.p[flat_index(i, FV)],
                at_unit.p[flat_index(i, FC)],
            );
            regressor[i].push(col[i]);
            regressor_slotine_li[i].push(g.add(s, f));
        }
    }
    (regressor, regressor_slotine_li)
}
