//! Derivatives of the dynamics on the symbolic graph, for model-predictive
//! control, DDP and estimators:
//!
//! - `d tau / d q` and `d tau / d qd` of the inverse dynamics (friction
//!   included: `d(FV qd + FC sign qd) / d qd = diag(FV)`, the sign's
//!   derivative taken as 0), by forward or reverse mode over the
//!   Newton-Euler graph or by the analytical recursion of Carpentier &
//!   Mansard ([`crate::rnea_derivatives`]), or forward mode for `d tau / d q`
//!   with `d tau / d qd` by the Christoffel identity
//!   ([`velocity_derivatives_by_christoffel`]), whichever has the fewest
//!   operations, chosen apart for each emitted function and its nominal
//!   variant (the folded parameters favour the link-frame graph, and the
//!   forward dynamics' derivatives share more with one method than another);
//! - `D^-1` from the LDL^T factors the forward dynamics already have;
//! - the forward dynamics' derivatives at `qdd = D^-1 (tau - C qd - G - F)`:
//!   differentiating `tau = ID(q, qd, qdd)` at fixed `tau` gives
//!   `d qdd / d q = -D^-1 dID/dq`, `d qdd / d qd = -D^-1 dID/dqd` and
//!   `d qdd / d tau = D^-1` (Carpentier & Mansard 2018, section III.C), with
//!   `dID` evaluated at that `qdd`.

use crate::christoffel;
use crate::description::Robot;
use crate::dynamics::Dynamics;
use crate::ldlt;
use crate::rnea::NeInputs;
use crate::rnea_derivatives::rnea_derivatives;
use crate::sym::{Graph, Id};

/// How the inverse dynamics' derivatives were formed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// One tangent sweep per joint variable (`Graph::jacobian_forward`).
    Forward,
    /// One adjoint sweep per torque (`Graph::jacobian_reverse`).
    Reverse,
    /// The recursion of Carpentier & Mansard in the base frame
    /// ([`crate::rnea_derivatives`]).
    Analytical,
    /// Forward mode for `d tau / d q`; `d tau / d qd = 2 C + dF/d qd`
    /// ([`velocity_derivatives_by_christoffel`]).
    Christoffel,
}

impl Mode {
    /// Every mode, in the order the candidates are formed and counted.
    pub const ALL: [Mode; 4] = [
        Mode::Forward,
        Mode::Reverse,
        Mode::Analytical,
        Mode::Christoffel,
    ];
}

/// The four candidates' operation counts for one function, and the one kept.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Counts {
    /// `(dtau/dq, dtau/dqd)` by forward mode.
    pub forward: usize,
    /// The same by reverse mode.
    pub reverse: usize,
    /// The same by the analytical recursion.
    pub analytical: usize,
    /// The same by forward mode and the Christoffel identity.
    pub christoffel: usize,
    /// The mode kept (the smallest count; the earlier of a tie).
    pub chosen: Mode,
}

impl Counts {
    fn of(counts: [usize; 4]) -> Counts {
        // `min_by_key` keeps the first of equal counts.
        let best = (0..4).min_by_key(|&m| counts[m]).unwrap_or(0);
        let [forward, reverse, analytical, christoffel] = counts;
        Counts {
            forward,
            reverse,
            analytical,
            christoffel,
            chosen: Mode::ALL[best],
        }
    }
}

/// The operation counts of the candidate methods, for `dhgen check`: each
/// emitted function keeps its own least-count candidate (the forward
/// dynamics' derivatives contain the inverse dynamics' at `qdd = FD`, where
/// another candidate may share more with the forward dynamics).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Costs {
    /// `inverse_dynamics_derivatives`, the parameters symbolic.
    pub id: Counts,
    /// `inverse_dynamics_derivatives_nominal`.
    pub id_nominal: Counts,
    /// `forward_dynamics_derivatives` (with `D^-1` and the pivots).
    pub fd: Counts,
    /// `forward_dynamics_derivatives_nominal`.
    pub fd_nominal: Counts,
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
    /// `d tau_i / d q_j` at `qdd = forward_dynamics(q, qd, tau)`.
    pub id_dq_at_fd: Vec<Vec<Id>>,
    /// `d tau_i / d qd_j` at `qdd = forward_dynamics(q, qd, tau)`.
    pub id_dqd_at_fd: Vec<Vec<Id>>,
    /// `d qdd_i / d q_j` of the forward dynamics: `-(D^-1 id_dq_at_fd)_ij`.
    pub fd_dq: Vec<Vec<Id>>,
    /// `d qdd_i / d qd_j`.
    pub fd_dqd: Vec<Vec<Id>>,
    /// The LDL^T pivots of D (the outputs are valid when all are positive).
    pub pivots: Vec<Id>,
    /// `D^-1` as `forward_dynamics_derivatives` computes it: the same
    /// function as `mass_matrix_inverse`, apart from it where the
    /// parameters are regrouped for that function alone.
    pub fd_inverse: Vec<Vec<Id>>,
    /// The pivots as `forward_dynamics_derivatives` computes them.
    pub fd_pivots: Vec<Id>,
    /// The candidates' operation counts (once chosen among them).
    pub costs: Option<Costs>,
}

/// Derives the derivative terms of `robot`'s dynamics `dy` into `g`: with
/// the parameters symbolic, and with the values in `nominal` folded in.
pub fn derive(
    g: &mut Graph,
    robot: &Robot,
    dy: &Dynamics,
    nominal: &[(Id, f64)],
) -> (Derivatives, Derivatives) {
    let vars: Vec<Id> = dy.q.iter().chain(&dy.qd).copied().collect();
    let forward = g.jacobian_forward(&dy.inverse_dynamics, &vars);
    let reverse = g.jacobian_reverse(&dy.inverse_dynamics, &vars);
    let inputs = NeInputs {
        q: dy.q.clone(),
        qd: dy.qd.clone(),
        qdd: dy.qdd.clone(),
        gravity: robot.gravity.map(|x| g.constant(x)),
        p: dy.p.clone(),
        friction: true,
    };
    let (dq, dqd) = rnea_derivatives(g, robot, &inputs);
    let analytical: Vec<Vec<Id>> = dq
        .into_iter()
        .zip(dqd)
        .map(|(mut row, d)| {
            row.extend(d);
            row
        })
        .collect();
    let christoffel: Vec<Vec<Id>> = forward
        .iter()
        .zip(velocity_derivatives_by_christoffel(g, dy))
        .map(|(row, d)| [&row[..dy.q.len()], &d[..]].concat())
        .collect();
    let factors = ldlt::factor(g, &dy.mass_matrix);
    let inverse = factors.inverse(g);
    let symbolic: Vec<Derivatives> = [forward, reverse, analytical, christoffel]
        .iter()
        .map(|jac| assemble(g, dy, jac, &inverse, &factors.pivots))
        .collect();
    let folded: Vec<Derivatives> = symbolic.iter().map(|d| d.substitute(g, nominal)).collect();
    let counts = |g: &Graph, set: &[Derivatives], part: fn(&Derivatives) -> Vec<Id>| {
        Counts::of(std::array::from_fn(|c| g.count_ops(&part(&set[c])).total()))
    };
    let costs = Costs {
        id: counts(g, &symbolic, Derivatives::id_outputs),
        id_nominal: counts(g, &folded, Derivatives::id_outputs),
        fd: counts(g, &symbolic, Derivatives::fd_outputs),
        fd_nominal: counts(g, &folded, Derivatives::fd_outputs),
    };
    // The candidates sit in `Mode::ALL`'s order.
    let index = |m: Mode| m as usize;
    let mix = |set: &[Derivatives], id: Mode, fd: Mode| Derivatives {
        id_dq: set[index(id)].id_dq.clone(),
        id_dqd: set[index(id)].id_dqd.clone(),
        costs: Some(costs),
        ..set[index(fd)].clone()
    };
    (
        mix(&symbolic, costs.id.chosen, costs.fd.chosen),
        mix(&folded, costs.id_nominal.chosen, costs.fd_nominal.chosen),
    )
}

/// `d tau / d qd` (row `i`: `d tau_i / d qd`) by the Christoffel identity:
/// `tau = D qdd + C qd + G + F` with `(C qd)_i = sum_jk c_ijk qd_j qd_k`,
/// the Christoffel symbols `c_ijk` symmetric in `j, k`, so `d(C qd)_i /
/// d qd_m = 2 sum_k c_imk qd_k = 2 C_im`; with friction, `2 C + dF/d qd`
/// (`diag(FV)`). It shares `C` with the forward dynamics, which subtract
/// `C qd`.
pub fn velocity_derivatives_by_christoffel(g: &mut Graph, dy: &Dynamics) -> Vec<Vec<Id>> {
    let twice = christoffel::twice_coriolis_matrix(g, &dy.mass_matrix, &dy.q, &dy.qd);
    let friction = g.jacobian_forward(&dy.friction, &dy.qd);
    twice
        .into_iter()
        .zip(friction)
        .map(|(c, f)| c.into_iter().zip(f).map(|(c, f)| g.add(c, f)).collect())
        .collect()
}

/// The derivative terms from the inverse dynamics' Jacobian `jac` (row `i`:
/// `d tau_i / d q`, then `d tau_i / d qd`) and `D^-1`.
fn assemble(
    g: &mut Graph,
    dy: &Dynamics,
    jac: &[Vec<Id>],
    inverse: &[Vec<Id>],
    pivots: &[Id],
) -> Derivatives {
    let n = dy.q.len();
    let id_dq: Vec<Vec<Id>> = jac.iter().map(|r| r[..n].to_vec()).collect();
    let id_dqd: Vec<Vec<Id>> = jac.iter().map(|r| r[n..].to_vec()).collect();
    // dID at qdd = the forward dynamics' solution.
    let at_fd: Vec<(Id, Id)> = dy
        .qdd
        .iter()
        .copied()
        .zip(dy.forward_dynamics.iter().copied())
        .collect();
    let at_forward = |g: &mut Graph, m: &[Vec<Id>]| -> Vec<Vec<Id>> {
        let flat = g.compose(&m.concat(), &at_fd);
        flat.chunks(n).map(<[Id]>::to_vec).collect()
    };
    let minus_product = |g: &mut Graph, m: &[Vec<Id>]| -> Vec<Vec<Id>> {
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
    let id_dq_at_fd = at_forward(g, &id_dq);
    let id_dqd_at_fd = at_forward(g, &id_dqd);
    let fd_dq = minus_product(g, &id_dq_at_fd);
    let fd_dqd = minus_product(g, &id_dqd_at_fd);
    Derivatives {
        id_dq,
        id_dqd,
        mass_matrix_inverse: inverse.to_vec(),
        fd_inverse: inverse.to_vec(),
        fd_pivots: pivots.to_vec(),
        id_dq_at_fd,
        id_dqd_at_fd,
        fd_dq,
        fd_dqd,
        pivots: pivots.to_vec(),
        costs: None,
    }
}

impl Derivatives {
    /// What `inverse_dynamics_derivatives` returns.
    pub fn id_outputs(&self) -> Vec<Id> {
        [self.id_dq.concat(), self.id_dqd.concat()].concat()
    }

    /// What `forward_dynamics_derivatives` computes in expressions, with the
    /// pivots it checks: `D^-1`, then `d tau / d q` and `d tau / d qd` at
    /// `qdd = FD`. The product `-D^-1 (d tau)` that gives `d qdd` is not
    /// among them: the emitted function forms it in a loop
    /// (`dhgen_kernels::dense::neg_product`), 2 n^3 multiply-adds whose
    /// code, expanded, would be a quarter of the function's and push it out
    /// of the instruction cache.
    pub fn fd_outputs(&self) -> Vec<Id> {
        [
            self.fd_inverse.concat(),
            self.id_dq_at_fd.concat(),
            self.id_dqd_at_fd.concat(),
            self.fd_pivots.clone(),
        ]
        .concat()
    }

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
            fd_inverse: matrix(&self.fd_inverse),
            id_dq_at_fd: matrix(&self.id_dq_at_fd),
            id_dqd_at_fd: matrix(&self.id_dqd_at_fd),
            fd_dq: matrix(&self.fd_dq),
            fd_dqd: matrix(&self.fd_dqd),
            pivots: g.substitute(&self.pivots, values),
            fd_pivots: g.substitute(&self.fd_pivots, values),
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
