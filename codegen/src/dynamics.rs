//! Every dynamic quantity of a robot on the symbolic graph, linear in the
//! 13n standard parameters `p` (`crate::params`), each by its algorithm:
//!
//! - inverse dynamics, G(q) (at rest) and the forward dynamics' bias:
//!   recursive Newton-Euler ([`crate::rnea`]);
//! - D(q): the composite-rigid-body algorithm ([`crate::crba`]);
//! - C(q, qd): Christoffel symbols of D ([`crate::christoffel`]);
//! - the regressor and the Slotine-Li regressor ([`crate::regressor`]);
//! - forward dynamics `qdd = D^-1 (tau - C qd - G - F)` by a symbolic LDL^T
//!   ([`crate::ldlt`]);
//! - friction `FV qd + FC sign(qd)`.

use crate::description::Robot;
use crate::params::{FC, FV, PARAMS_PER_JOINT, flat_index};
use crate::rnea::{NeInputs, friction, newton_euler};
use crate::sym::{Graph, Id};
use crate::{christoffel, ldlt};

/// Every dynamic quantity of a robot, as graph nodes.
#[derive(Clone, Debug)]
pub struct Dynamics {
    /// `q[i]`.
    pub q: Vec<Id>,
    /// `qd[i]`.
    pub qd: Vec<Id>,
    /// `qdd[i]`.
    pub qdd: Vec<Id>,
    /// `p[k]`.
    pub p: Vec<Id>,
    /// Slotine-Li reference velocity `v[i]`.
    pub v: Vec<Id>,
    /// Slotine-Li reference acceleration `a[i]`.
    pub a: Vec<Id>,
    /// tau = D qdd + C qd + G + F.
    pub inverse_dynamics: Vec<Id>,
    /// D(q), row-major.
    pub mass_matrix: Vec<Vec<Id>>,
    /// The Christoffel C(q, qd), row-major.
    pub coriolis_matrix: Vec<Vec<Id>>,
    /// G(q).
    pub gravity: Vec<Id>,
    /// F(qd).
    pub friction: Vec<Id>,
    /// Y(q, qd, qdd), n x 13n.
    pub regressor: Vec<Vec<Id>>,
    /// Y_SL(q, qd, v, a), n x 13n: `Y_SL p = D a + C(q, qd) v + G + F(qd)`.
    pub regressor_slotine_li: Vec<Vec<Id>>,
    /// The applied torques `tau[i]` (input of the forward dynamics).
    pub tau: Vec<Id>,
    /// qdd = D^-1 (tau - C qd - G - F), by LDL^T of D.
    pub forward_dynamics: Vec<Id>,
    /// The pivots of that LDL^T (all positive when D is positive definite).
    pub pivots: Vec<Id>,
}

/// Derives every dynamic quantity of `robot` into `g`.
pub fn derive(g: &mut Graph, robot: &Robot) -> Dynamics {
    let n = robot.dof();
    let vars = |g: &mut Graph, name: &str, len: usize| -> Vec<Id> {
        (0..len).map(|i| g.var(&format!("{name}[{i}]"))).collect()
    };
    let q = vars(g, "q", n);
    let qd = vars(g, "qd", n);
    let qdd = vars(g, "qdd", n);
    let p = vars(g, "p", PARAMS_PER_JOINT * n);
    let v = vars(g, "v", n);
    let a = vars(g, "a", n);
    let zero = g.zero();
    let zeros = vec![zero; n];
    let gravity = robot.gravity.map(|x| g.constant(x));
    let full = NeInputs {
        q: q.clone(),
        qd: qd.clone(),
        qdd: qdd.clone(),
        gravity,
        p: p.clone(),
        friction: true,
    };
    let inverse_dynamics = newton_euler(g, robot, &full);
    let gravity_torques = newton_euler(
        g,
        robot,
        &NeInputs {
            qd: zeros.clone(),
            qdd: zeros.clone(),
            friction: false,
            ..full.clone()
        },
    );
    let friction_torques: Vec<Id> = (0..n)
        .map(|i| friction(g, qd[i], p[flat_index(i, FV)], p[flat_index(i, FC)]))
        .collect();
    let mass_matrix = crate::crba::mass_matrix(g, robot, &q, &p);
    let coriolis_matrix = christoffel::coriolis_matrix(g, &mass_matrix, &q, &qd);
    let (regressor, regressor_slotine_li) = crate::regressor::regressors(g, robot, &full, &v, &a);
    // Forward dynamics: the bias C qd + G + F is the inverse dynamics at qdd = 0.
    let tau: Vec<Id> = (0..n).map(|i| g.var(&format!("tau[{i}]"))).collect();
    let bias = newton_euler(
        g,
        robot,
        &NeInputs {
            qdd: zeros.clone(),
            ..full.clone()
        },
    );
    let rhs: Vec<Id> = tau.iter().zip(&bias).map(|(&t, &b)| g.sub(t, b)).collect();
    let (forward_dynamics, pivots) = ldlt::solve(g, &mass_matrix, &rhs);
    Dynamics {
        tau,
        forward_dynamics,
        pivots,
        q,
        qd,
        qdd,
        p,
        v,
        a,
        inverse_dynamics,
        mass_matrix,
        coriolis_matrix,
        gravity: gravity_torques,
        friction: friction_torques,
        regressor,
        regressor_slotine_li,
    }
}
