//! Derivatives of the dynamics on the symbolic graph, for model-predictive
//! control, DDP and estimators:
//!
//! - `d tau / d q` and `d tau / d qd` of the inverse dynamics (friction
//!   included: `d(FV qd + FC sign qd) / d qd = diag(FV)`, the sign's
//!   derivative taken as 0), by forward or reverse mode over the
//!   Newton-Euler graph, whichever has fewer operations;
//! - `D^-1` from the LDL^T factors the forward dynamics already have;
//! - the forward dynamics' derivatives at `qdd = D^-1 (tau - C qd - G - F)`:
//!   differentiating `tau = ID(q, qd, qdd)` at fixed `tau` gives
//!   `d qdd / d q = -D^-1 dID/dq`, `d qdd / d qd = -D^-1 dID/dqd` and
//!   `d qdd / d tau = D^-1` (Carpentier & Mansard 2018, section III.C), with
//!   `dID` evaluated at that `qdd`.

use crate::dynamics::Dynamics;
use crate::ldlt;
use crate::sym::{Graph, Id};

/// How the inverse dynamics' derivatives were formed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// One tangent sweep per joint variable (`Graph::jacobian_forward`).
    Forward,
    /// One adjoint sweep per torque (`Graph::jacobian_reverse`).
    Reverse,
}

/// The operation counts of the candidate methods, for `dhgen check`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Costs {
    /// `(dtau/dq, dtau/dqd)` by forward mode.
    pub forward: usize,
    /// The same by reverse mode.
    pub reverse: usize,
    /// The mode kept (the smaller count).
    pub chosen: Mode,
}

/// The derivative terms of a robot's dynamics, as graph nodes (row `i` is
/// output `i`, column `j` the variable `j`).
#[derive(Clone, Debug)]
pub struct Derivatives {
    /// `d tau_i / d q_j` of the inverse dynamics.
    pub id_dq: Vec<Vec<Id>>,
    /// `d tau_i / d qd_j`.
    pub id_dqd: Vec<Vec<Id>>,
    /// `D(q)^-1`.
    pub mass_matrix_inverse: Vec<Vec<Id>>,
    /// `d qdd_i / d q_j` of the forward dynamics.
    pub fd_dq: Vec<Vec<Id>>,
    /// `d qdd_i / d qd_j`.
    pub fd_dqd: Vec<Vec<Id>>,
    /// The LDL^T pivots of D (the outputs are valid when all are positive).
    pub pivots: Vec<Id>,
    /// The candidates' operation counts.
    pub costs: Costs,
}

/// Derives the derivative terms of `dy` into `g`.
pub fn derive(g: &mut Graph, dy: &Dynamics) -> Derivatives {
    let n = dy.q.len();
    let vars: Vec<Id> = dy.q.iter().chain(&dy.qd).copied().collect();
    let forward = g.jacobian_forward(&dy.inverse_dynamics, &vars);
    let reverse = g.jacobian_reverse(&dy.inverse_dynamics, &vars);
    let count = |g: &Graph, m: &[Vec<Id>]| g.count_ops(&m.concat()).total();
    let (nf, nr) = (count(g, &forward), count(g, &reverse));
    let (chosen, jac) = if nr < nf {
        (Mode::Reverse, reverse)
    } else {
        (Mode::Forward, forward)
    };
    let id_dq: Vec<Vec<Id>> = jac.iter().map(|r| r[..n].to_vec()).collect();
    let id_dqd: Vec<Vec<Id>> = jac.iter().map(|r| r[n..].to_vec()).collect();
    let factors = ldlt::factor(g, &dy.mass_matrix);
    let inverse = factors.inverse(g);
    // dID at qdd = the forward dynamics' solution.
    let at_fd: Vec<(Id, Id)> = dy
        .qdd
        .iter()
        .copied()
        .zip(dy.forward_dynamics.iter().copied())
        .collect();
    let minus_product = |g: &mut Graph, m: &[Vec<Id>]| -> Vec<Vec<Id>> {
        let flat = g.compose(&m.concat(), &at_fd);
        let m: Vec<&[Id]> = flat.chunks(n).collect();
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let terms: Vec<Id> =
                            (0..n).map(|k| g.mul(inverse[i][k], m[k][j])).collect();
                        let s = g.sum(terms);
                        g.neg(s)
                    })
                    .collect()
            })
            .collect()
    };
    let fd_dq = minus_product(g, &id_dq);
    let fd_dqd = minus_product(g, &id_dqd);
    Derivatives {
        id_dq,
        id_dqd,
        mass_matrix_inverse: inverse,
        fd_dq,
        fd_dqd,
        pivots: factors.pivots,
        costs: Costs {
            forward: nf,
            reverse: nr,
            chosen,
        },
    }
}

impl Derivatives {
    /// Every term with the variables in `values` replaced by constants (the
    /// nominal parameters folded in).
    pub fn substitute(&self, g: &mut Graph, values: &[(Id, f64)]) -> Derivatives {
        let mut matrix = |m: &[Vec<Id>]| -> Vec<Vec<Id>> {
            let n = m.len();
            let flat = g.substitute(&m.concat(), values);
            flat.chunks(n.max(1)).map(<[Id]>::to_vec).collect()
        };
        Derivatives {
            id_dq: matrix(&self.id_dq),
            id_dqd: matrix(&self.id_dqd),
            mass_matrix_inverse: matrix(&self.mass_matrix_inverse),
            fd_dq: matrix(&self.fd_dq),
            fd_dqd: matrix(&self.fd_dqd),
            pivots: g.substitute(&self.pivots, values),
            costs: self.costs,
        }
    }
}

/// The operation count of the forward dynamics' derivatives by forward mode
/// straight through the LDL^T solve (the method not taken), on a copy of
/// the graph: for `dhgen check`'s comparison.
pub fn forward_mode_through_ldlt(g: &Graph, dy: &Dynamics) -> usize {
    let mut g = g.clone();
    let vars: Vec<Id> = dy.q.iter().chain(&dy.qd).copied().collect();
    let jac = g.jacobian_forward(&dy.forward_dynamics, &vars);
    g.count_ops(&jac.concat()).total()
}
