//! Derive: everything dhgen knows about one robot, computed once from its
//! checked description. The kinematics and (with inertial data for every
//! link) the dynamics on one symbolic graph, the base parameters, and the
//! closed-form inverse-kinematics plan or the reason there is none.
//! Rendering only writes this [`Model`] as Rust.

use crate::base_params::{self, BaseParams};
use crate::derivatives::{self, Derivatives};
use crate::description::Robot;
use crate::dynamics::{self, Dynamics};
use crate::ik::{self, Family, Solver};
use crate::kinematics::{self, Kinematics};
use crate::params;
use crate::sym::{Graph, Id};

/// A robot's derived quantities, ready to render.
#[derive(Clone, Debug)]
pub struct Model {
    /// The description they come from.
    pub robot: Robot,
    /// The graph every quantity below lives in.
    pub graph: Graph,
    /// Forward kinematics, link frames, Jacobian.
    pub kinematics: Kinematics,
    /// The dynamics, or why there are none (a joint without `inertia`).
    pub dynamics: Result<DynamicsModel, String>,
    /// The closed-form IK family and its constants, or why there is none
    /// (the numeric solver serves every robot).
    pub ik: Result<(Family, Solver), String>,
}

/// The dynamics of a robot with inertial data for every link.
#[derive(Clone, Debug)]
pub struct DynamicsModel {
    /// D, C, G, F, inverse and forward dynamics, the regressors.
    pub terms: Dynamics,
    /// The nominal standard parameters from the description.
    pub params: Vec<f64>,
    /// The base (identifiable) parameters.
    pub base: BaseParams,
    /// Each base parameter as an expression of the standard ones.
    pub base_values: Vec<Id>,
    /// The base regressor, row-major (`DOF` rows of `base.independent.len()`).
    pub base_regressor: Vec<Id>,
    /// D(q) at the nominal parameters, row-major.
    pub mass_matrix_nominal: Vec<Id>,
    /// G(q) at the nominal parameters.
    pub gravity_nominal: Vec<Id>,
    /// The inverse dynamics at the nominal parameters.
    pub inverse_dynamics_nominal: Vec<Id>,
    /// The forward dynamics, then the LDL^T pivots, at the nominal parameters.
    pub forward_dynamics_nominal: Vec<Id>,
    /// The derivatives of the inverse and forward dynamics, and D^-1.
    pub derivatives: Derivatives,
    /// `derivatives` at the nominal parameters.
    pub derivatives_nominal: Derivatives,
    /// The functions taking the parameters as an argument that compute them
    /// regrouped on the base parameters (fewer operations that way; see
    /// [`regroup_generic`]), by their emitted names.
    pub regrouped: Vec<&'static str>,
}

impl Model {
    /// The closed-form family, if the table has one.
    pub fn family(&self) -> Option<Family> {
        self.ik.as_ref().ok().map(|(f, _)| f.clone())
    }
}

/// Derives every quantity of `robot`.
pub fn derive(robot: &Robot) -> Model {
    derive_with(robot, None)
}

/// As `derive`, with the free joint of a seven-joint arm's closed form chosen
/// (0-based; `None`: chosen automatically).
pub fn derive_with(robot: &Robot, free_joint: Option<usize>) -> Model {
    let mut graph = Graph::new();
    let kinematics = kinematics::derive(&mut graph, robot);
    let dynamics = match dynamics_missing(robot) {
        Some(why) => Err(why),
        None => Ok(derive_dynamics(&mut graph, robot)),
    };
    Model {
        robot: robot.clone(),
        graph,
        kinematics,
        dynamics,
        ik: ik::recognise_with(robot, free_joint),
    }
}

/// Why a robot gets no dynamics, if it does not.
pub fn dynamics_missing(robot: &Robot) -> Option<String> {
    let missing: Vec<&str> = robot
        .joints
        .iter()
        .filter(|j| j.inertia.is_none())
        .map(|j| j.name.as_str())
        .collect();
    (!missing.is_empty()).then(|| {
        format!(
            "no dynamics emitted: joint(s) {} have no `inertia` data",
            missing.join(", ")
        )
    })
}

/// The base parameters of a robot with inertial data for every link (the
/// same set `derive` finds), without deriving the rest of the model; or why
/// there are none.
pub fn base_params(robot: &Robot) -> Result<BaseParams, String> {
    if let Some(why) = dynamics_missing(robot) {
        return Err(why);
    }
    let mut g = Graph::new();
    let terms = dynamics::derive(&mut g, robot);
    Ok(base_params::identify(
        &g,
        &terms.regressor,
        [&terms.q, &terms.qd, &terms.qdd],
        &joint_limits(robot),
        base_params::SEED,
    ))
}

/// Each joint's position limits, infinite where it has none.
fn joint_limits(robot: &Robot) -> Vec<[f64; 2]> {
    robot.joints.iter().map(|j| j.position_limits()).collect()
}

/// The dynamics, base parameters and nominal variants of a robot whose
/// every link has inertial data.
fn derive_dynamics(g: &mut Graph, robot: &Robot) -> DynamicsModel {
    let terms = dynamics::derive(g, robot);
    let params = params::standard_params(robot).expect("every link has inertia");
    let base = base_params::identify(
        g,
        &terms.regressor,
        [&terms.q, &terms.qd, &terms.qdd],
        &joint_limits(robot),
        base_params::SEED,
    );
    let base_values: Vec<Id> = base
        .combinations
        .iter()
        .map(|combination| {
            let parts: Vec<Id> = combination
                .iter()
                .map(|&(k, c)| {
                    let c = g.constant(c);
                    g.mul(c, terms.p[k])
                })
                .collect();
            g.sum(parts)
        })
        .collect();
    let base_regressor: Vec<Id> = terms
        .regressor
        .iter()
        .flat_map(|row| base.independent.iter().map(|&k| row[k]))
        .collect();
    // The robot's own parameters folded in, regrouped where that is exact:
    // zero parameters drop their terms.
    let folded = regrouped(g, &terms, &base, &params).unwrap_or_else(|| params.clone());
    let nominal: Vec<(Id, f64)> = terms
        .p
        .iter()
        .copied()
        .zip(folded.iter().copied())
        .collect();
    let mass: Vec<Id> = terms.mass_matrix.iter().flatten().copied().collect();
    let mass_matrix_nominal = g.substitute(&mass, &nominal);
    let gravity_nominal = g.substitute(&terms.gravity, &nominal);
    let inverse_dynamics_nominal = g.substitute(&terms.inverse_dynamics, &nominal);
    let fd: Vec<Id> = terms
        .forward_dynamics
        .iter()
        .chain(&terms.pivots)
        .copied()
        .collect();
    let forward_dynamics_nominal = g.substitute(&fd, &nominal);
    let (mut derivatives, derivatives_nominal) = derivatives::derive(g, robot, &terms, &nominal);
    let mut terms = terms;
    let regrouped = regroup_generic(g, &mut terms, &mut derivatives, &base, &base_values);
    DynamicsModel {
        terms,
        params,
        base,
        base_values,
        base_regressor,
        mass_matrix_nominal,
        gravity_nominal,
        inverse_dynamics_nominal,
        forward_dynamics_nominal,
        derivatives,
        derivatives_nominal,
        regrouped,
    }
}

/// Whether the two torque vectors `pair` gives at a vector of the graph's
/// variables (each drawn uniformly from [-2, 2], `pair` may set some) agree
/// to `1e-12` of the first's largest entry, at 8 such vectors.
fn agree_at_random_states(
    g: &Graph,
    mut pair: impl FnMut(&mut [f64]) -> (Vec<f64>, Vec<f64>),
) -> bool {
    let mut rng = dhgen_kernels::SplitMix64::new(base_params::SEED);
    (0..8).all(|_| {
        let mut vars: Vec<f64> = (0..g.num_vars()).map(|_| rng.unit() * 4.0 - 2.0).collect();
        let (want, got) = pair(&mut vars);
        let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        want.iter()
            .zip(&got)
            .all(|(a, b)| (a - b).abs() <= 1e-12 * scale)
    })
}

/// The parameters of the generic functions (those taking `p`) regrouped on
/// the base parameters: `p_b` replaced by `beta_b = p_b + sum_d K_db p_d`
/// in each kept slot and the grouped slots by zero, the Newton-Euler
/// algorithm on the base parameters of Khalil & Kleinfinger (1987). The
/// same functions of `p` (`Y p = Y_b beta` in every state), each `beta_b`
/// computed once per call, the grouped parameters' terms gone. Each
/// function (and the derivatives' three) is kept regrouped only where that
/// has fewer operations; none is where the grouping coefficients (found
/// numerically) do not reproduce the inverse dynamics to `1e-12` at random
/// parameters and states. Returns the regrouped functions' names.
fn regroup_generic(
    g: &mut Graph,
    terms: &mut Dynamics,
    derivatives: &mut Derivatives,
    base: &BaseParams,
    base_values: &[Id],
) -> Vec<&'static str> {
    let zero = g.zero();
    let mut map: Vec<(Id, Id)> = terms.p.iter().map(|&p| (p, zero)).collect();
    for (&k, &beta) in base.independent.iter().zip(base_values) {
        map[k].1 = beta;
    }
    let id = g.compose(&terms.inverse_dynamics, &map);
    // The parameters random too: the same function of any p.
    let agree = agree_at_random_states(g, |vars| {
        (g.eval(&terms.inverse_dynamics, vars), g.eval(&id, vars))
    });
    if !agree {
        return Vec::new();
    }
    let mut names = Vec::new();
    // `outputs` regrouped where that is cheaper.
    let mut cheaper = |g: &mut Graph, name: &'static str, outputs: &[Id]| -> Option<Vec<Id>> {
        let composed = g.compose(outputs, &map);
        let fewer = g.count_ops(&composed).total() < g.count_ops(outputs).total();
        fewer.then(|| {
            names.push(name);
            composed
        })
    };
    let n = terms.q.len();
    let rows = |flat: Vec<Id>| -> Vec<Vec<Id>> { flat.chunks(n).map(<[Id]>::to_vec).collect() };
    if let Some(x) = cheaper(g, "inverse_dynamics", &terms.inverse_dynamics) {
        terms.inverse_dynamics = x;
    }
    if let Some(x) = cheaper(g, "gravity_torques", &terms.gravity) {
        terms.gravity = x;
    }
    if let Some(x) = cheaper(g, "mass_matrix", &terms.mass_matrix.concat()) {
        terms.mass_matrix = rows(x);
    }
    if let Some(x) = cheaper(g, "coriolis_matrix", &terms.coriolis_matrix.concat()) {
        terms.coriolis_matrix = rows(x);
    }
    let fd = [terms.forward_dynamics.clone(), terms.pivots.clone()].concat();
    if let Some(x) = cheaper(g, "forward_dynamics", &fd) {
        (terms.forward_dynamics, terms.pivots) = (x[..n].to_vec(), x[n..].to_vec());
    }
    let d = derivatives;
    if let Some(x) = cheaper(g, "inverse_dynamics_derivatives", &d.id_outputs()) {
        let (dq, dqd) = x.split_at(n * n);
        (d.id_dq, d.id_dqd) = (rows(dq.to_vec()), rows(dqd.to_vec()));
    }
    let inverse = [d.mass_matrix_inverse.concat(), d.pivots.clone()].concat();
    if let Some(x) = cheaper(g, "mass_matrix_inverse", &inverse) {
        let (inverse, pivots) = x.split_at(n * n);
        (d.mass_matrix_inverse, d.pivots) = (rows(inverse.to_vec()), pivots.to_vec());
    }
    if let Some(x) = cheaper(g, "forward_dynamics_derivatives", &d.fd_outputs()) {
        let (inverse, rest) = x.split_at(n * n);
        let (dq, rest) = rest.split_at(n * n);
        let (dqd, pivots) = rest.split_at(n * n);
        d.fd_inverse = rows(inverse.to_vec());
        d.id_dq_at_fd = rows(dq.to_vec());
        d.id_dqd_at_fd = rows(dqd.to_vec());
        d.fd_pivots = pivots.to_vec();
        let fd_dq = [d.fd_dq.concat(), d.fd_dqd.concat()].concat();
        let x = g.compose(&fd_dq, &map);
        (d.fd_dq, d.fd_dqd) = (rows(x[..n * n].to_vec()), rows(x[n * n..].to_vec()));
    }
    names
}

/// The standard vector that folds in most cheaply, with the same dynamics as
/// `params`: each base parameter's value in its kept slot and zero in the
/// slots grouped into it (Khalil & Kleinfinger's customised Newton-Euler on
/// the base parameters). `Y p = Y_b beta` in every state, so every quantity
/// linear in `p` (tau, D, G, C, F) is the same function; the zeros drop the
/// grouped parameters' terms. The grouping coefficients are found
/// numerically, so the inverse dynamics are compared at sampled states and
/// the regrouping is used only when they agree to `1e-12` of the torques'
/// size (`None` otherwise).
fn regrouped(g: &Graph, terms: &Dynamics, base: &BaseParams, params: &[f64]) -> Option<Vec<f64>> {
    let mut folded = vec![0.0; params.len()];
    for (&k, beta) in base.independent.iter().zip(base.values(params)) {
        folded[k] = beta;
    }
    let agree = agree_at_random_states(g, |vars| {
        let mut at = |values: &[f64]| {
            for (&id, &v) in terms.p.iter().zip(values) {
                vars[g.var_index(id)] = v;
            }
            g.eval(&terms.inverse_dynamics, vars)
        };
        (at(params), at(&folded))
    });
    if !agree {
        return None;
    }
    Some(folded)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::load;

    /// The nominal functions take the regrouped parameters only where the
    /// inverse dynamics agree with the robot's own: the UR5's grouping is
    /// exact and used (it zeroes grouped slots), and the same grouping with
    /// one coefficient doubled is refused.
    #[test]
    fn regrouping_is_refused_where_the_inverse_dynamics_differ() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.yaml");
        let robot = load(path).expect("ur5 loads").robot;
        let mut g = Graph::new();
        let terms = dynamics::derive(&mut g, &robot);
        let params = params::standard_params(&robot).expect("inertial data");
        let base = base_params::identify(
            &g,
            &terms.regressor,
            [&terms.q, &terms.qd, &terms.qdd],
            &joint_limits(&robot),
            base_params::SEED,
        );
        let folded = regrouped(&g, &terms, &base, &params).expect("an exact grouping");
        let grouped = base.combinations.iter().flat_map(|c| &c[1..]);
        let moved: Vec<usize> = grouped
            .filter(|&&(k, _)| params[k] != 0.0)
            .map(|&(k, _)| k)
            .collect();
        assert!(!moved.is_empty(), "the UR5 has non-zero grouped parameters");
        assert!(moved.iter().all(|&k| folded[k] == 0.0));
        // A grouped parameter counted twice: tau changes wherever it acts.
        let mut wrong = base.clone();
        let (b, t) = wrong
            .combinations
            .iter()
            .enumerate()
            .find_map(|(b, c)| {
                (1..c.len())
                    .find(|&t| params[c[t].0] != 0.0)
                    .map(|t| (b, t))
            })
            .expect("a grouped parameter");
        wrong.combinations[b][t].1 *= 2.0;
        assert!(regrouped(&g, &terms, &wrong, &params).is_none());
    }
}
