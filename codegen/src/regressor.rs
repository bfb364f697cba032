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

use crate::description::Robot;
use crate::params::{FC, FV, flat_index};
use crate::rnea::{NeInputs, friction, newton_euler};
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
    for k in 0..p.len() {
        let mut unit = vec![zero; p.len()];
        unit[k] = one;
        let at_unit = NeInputs {
            p: unit,
            ..full.clone()
        };
        let col = newton_euler(g, robot, &at_unit);
        let inertial = |g: &mut Graph, qd: &[Id], qdd: &[Id]| {
            newton_euler(
                g,
                robot,
                &NeInputs {
                    qd: qd.to_vec(),
                    qdd: qdd.to_vec(),
                    gravity: [zero; 3],
                    friction: false,
                    ..at_unit.clone()
                },
            )
        };
        let both = inertial(g, &qd_plus_v, &two_a);
        let only_qd = inertial(g, qd, &zeros);
        let only_v = inertial(g, v, &zeros);
        let gravity_k = newton_euler(
            g,
            robot,
            &NeInputs {
                qd: zeros.clone(),
                qdd: zeros.clone(),
                friction: false,
                ..at_unit.clone()
            },
        );
        for i in 0..n {
            let s = g.sub(both[i], only_qd[i]);
            let s = g.sub(s, only_v[i]);
            let s = g.mul(half, s);
            let s = g.add(s, gravity_k[i]);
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
