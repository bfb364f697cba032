//! Rigid-body dynamics on the symbolic graph, linear in the 13n inertial
//! parameters `p` (layout of `shared/ROBOT_YAML.md`:
//! `[XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M, IA, FV, FC]` per joint, the tensor
//! about the frame origin).
//!
//! - inverse dynamics: recursive Newton-Euler in link coordinates (Craig,
//!   *Introduction to Robotics*, eqs. 6.45-6.53; Luh-Walker-Paul for standard
//!   DH), with the Newton-Euler equations written about the frame origin so
//!   that the parameters enter linearly;
//! - the regressor: column k is the inverse dynamics at `p = e_k` (exact,
//!   since tau is linear in p with no constant term); constant folding makes
//!   each column cost only what depends on that parameter;
//! - D(q): the composite-rigid-body algorithm (`crate::crba`);
//! - C(q, qd): Christoffel symbols of D,
//!   `C_ij = sum_k 1/2 (dD_ij/dq_k + dD_ik/dq_j - dD_jk/dq_i) qd_k`,
//!   with dD/dq by symbolic differentiation (measured cheaper here than
//!   `C e_j` by polarisation of Newton-Euler, and than `1/2 (dD/dt + J - J^T)`);
//! - the Slotine-Li regressor by polarisation: the Christoffel symbols are
//!   symmetric in their last two indices, so
//!   `D a + C(q, qd) v = 1/2 [n(qd + v, 2a) - n(qd, 0) - n(v, 0)]` with
//!   `n(x, y)` the Newton-Euler torques without gravity and friction; column
//!   k is that at `p = e_k`, plus `G(e_k)` and the friction columns of qd;
//! - G(q): the inverse dynamics at rest; friction `FV qd + FC sign(qd)`.

use crate::description::{Convention, JointKind, Robot};
use crate::kinematics::dh_transform;
use crate::sym::{Graph, Id};

/// Parameters per joint.
pub const PARAMS_PER_JOINT: usize = 13;

/// Names of the parameters of one joint, in vector order.
pub const PARAM_NAMES: [&str; PARAMS_PER_JOINT] = [
    "XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M", "IA", "FV", "FC",
];

/// The standard parameter vector of a robot with inertial data for every
/// link: the centre-of-mass tensor is moved to the frame origin by the
/// parallel-axis theorem, `I_o = I_c + m (|c|^2 1 - c c^T)`.
pub fn standard_params(robot: &Robot) -> Option<Vec<f64>> {
    let mut p = Vec::with_capacity(PARAMS_PER_JOINT * robot.dof());
    for j in &robot.joints {
        let i = j.inertia?;
        let (m, c, t) = (i.mass, i.com, i.tensor);
        let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        let io = |r: usize, s: usize| {
            let delta = if r == s { 1.0 } else { 0.0 };
            t[r][s] + m * (cc * delta - c[r] * c[s])
        };
        p.extend([
            io(0, 0),
            io(0, 1),
            io(0, 2),
            io(1, 1),
            io(1, 2),
            io(2, 2),
            m * c[0],
            m * c[1],
            m * c[2],
            m,
            j.actuator.inertia,
            j.actuator.viscous,
            j.actuator.coulomb,
        ]);
    }
    Some(p)
}

pub(crate) type V3 = [Id; 3];

pub(crate) fn add3(g: &mut Graph, a: V3, b: V3) -> V3 {
    [g.add(a[0], b[0]), g.add(a[1], b[1]), g.add(a[2], b[2])]
}

pub(crate) fn scale3(g: &mut Graph, a: V3, s: Id) -> V3 {
    [g.mul(a[0], s), g.mul(a[1], s), g.mul(a[2], s)]
}

pub(crate) fn cross3(g: &mut Graph, a: V3, b: V3) -> V3 {
    crate::kinematics::cross(g, &a, &b)
}

pub(crate) fn dot3(g: &mut Graph, a: V3, b: V3) -> Id {
    g.dot(&a, &b)
}

/// `R^T v` for a rotation given row-major.
pub(crate) fn rot_t(g: &mut Graph, r: &[[Id; 3]; 3], v: V3) -> V3 {
    std::array::from_fn(|j| {
        let col = [r[0][j], r[1][j], r[2][j]];
        g.dot(&col, &v)
    })
}

/// `R v`.
pub(crate) fn rot(g: &mut Graph, r: &[[Id; 3]; 3], v: V3) -> V3 {
    std::array::from_fn(|i| g.dot(&r[i], &v))
}

/// The geometry of one link in its own frame, as the recursions use it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LinkGeometry {
    /// Rotation of frame i in frame i-1 (row-major).
    pub r: [[Id; 3]; 3],
    /// Standard DH: `o_i - o_{i-1}` in frame i; modified: `o_i` in frame i-1.
    pub offset: V3,
    /// The joint axis in frame i.
    pub axis: V3,
    /// The position of `o_i` in frame i-1.
    pub origin_in_parent: V3,
}

/// Per link: the rotation from frame i-1, the origin offset and the joint
/// axis, for either convention (standard DH: the axis of joint i is z_{i-1}
/// and o_{i-1} lies on it; modified: the axis is z_i through o_i).
pub(crate) fn link_geometry(g: &mut Graph, robot: &Robot, q: &[Id]) -> Vec<LinkGeometry> {
    let (z0, one) = (g.zero(), g.one());
    let standard = robot.convention == Convention::Standard;
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(i, joint)| {
            let f = dh_transform(g, robot.convention, &joint.dh, joint.kind, Some(q[i]));
            if standard {
                // In frame i: joint axis z_{i-1} = third row of R, o_i - o_{i-1} = R^T p.
                LinkGeometry {
                    r: f.r,
                    offset: rot_t(g, &f.r, f.p),
                    axis: f.r[2],
                    origin_in_parent: f.p,
                }
            } else {
                LinkGeometry {
                    r: f.r,
                    offset: f.p,
                    axis: [z0, z0, one],
                    origin_in_parent: f.p,
                }
            }
        })
        .collect()
}

/// A force `f` and moment `n` about `o_{i+1}` in frame i+1, as force and
/// moment about `o_i` in frame i: `R f` and `R n + p x (R f)`, with `(R, p)`
/// the pose of frame i+1 in frame i (the backward pass of Newton-Euler).
pub(crate) fn to_parent(g: &mut Graph, next: &LinkGeometry, f: V3, n: V3) -> (V3, V3) {
    let rf = rot(g, &next.r, f);
    let rn = rot(g, &next.r, n);
    let pxf = cross3(g, next.origin_in_parent, rf);
    (rf, add3(g, rn, pxf))
}

/// What a force `f` and moment `n` about o_i (frame i) load joint i with: the
/// moment about its axis (revolute) or the force along it (prismatic).
pub(crate) fn joint_torque(
    g: &mut Graph,
    robot: &Robot,
    link: &LinkGeometry,
    i: usize,
    f: V3,
    n: V3,
) -> Id {
    match (robot.joints[i].kind, robot.convention) {
        // Standard DH: the moment about o_{i-1} = n + (o_i - o_{i-1}) x f.
        (JointKind::Revolute, Convention::Standard) => {
            let rxf = cross3(g, link.offset, f);
            let m = add3(g, n, rxf);
            dot3(g, link.axis, m)
        }
        (JointKind::Revolute, Convention::Modified) => dot3(g, link.axis, n),
        (JointKind::Prismatic, _) => dot3(g, link.axis, f),
    }
}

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
#[allow(clippy::needless_range_loop)] // index loops mirror the recursion's equations
pub fn newton_euler(g: &mut Graph, robot: &Robot, x: &NeInputs) -> Vec<Id> {
    let n = robot.dof();
    let z0 = g.zero();
    let standard = robot.convention == Convention::Standard;
    let links = link_geometry(g, robot, &x.q);
    // Forward recursion: angular velocity w, angular acceleration dw, linear
    // acceleration a of the frame origin, all in the link's own frame.
    let mut w = [z0; 3];
    let mut dw = [z0; 3];
    let mut a = [
        g.neg(x.gravity[0]),
        g.neg(x.gravity[1]),
        g.neg(x.gravity[2]),
    ];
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
            // Acceleration of o_i, a point of link i-1 (Craig 6.47), then into frame i.
            let t1 = cross3(g, dw, off);
            let t2 = cross3(g, w, off);
            let t2 = cross3(g, w, t2);
            let s = add3(g, a, t1);
            let s = add3(g, s, t2);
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
        if standard {
            // o_i is fixed to link i and o_{i-1} lies on its axis.
            let t1 = cross3(g, dw, off);
            let t2 = cross3(g, w, off);
            let t2 = cross3(g, w, t2);
            let s = add3(g, a, t1);
            a = add3(g, s, t2);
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
            [pk[0], pk[1], pk[2]],
            [pk[1], pk[3], pk[4]],
            [pk[2], pk[4], pk[5]],
        ];
        let h = [pk[6], pk[7], pk[8]];
        let ma = scale3(g, a, pk[9]);
        let t1 = cross3(g, dw, h);
        let t2 = cross3(g, w, h);
        let t2 = cross3(g, w, t2);
        let s = add3(g, ma, t1);
        let force = add3(g, s, t2);
        let idw = rot(g, &inertia, dw);
        let iw = rot(g, &inertia, w);
        let wiw = cross3(g, w, iw);
        let ha = cross3(g, h, a);
        let s = add3(g, idw, wiw);
        let moment = add3(g, s, ha);
        forces.push((force, moment));
    }
    // Backward recursion: f_i = F_i + R_{i+1} f_{i+1},
    // n_i = N_i + R_{i+1} n_{i+1} + p_{i+1} x (R_{i+1} f_{i+1}), about o_i in frame i.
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
    for i in 0..n {
        let pk = &x.p[PARAMS_PER_JOINT * i..PARAMS_PER_JOINT * (i + 1)];
        let rotor = g.mul(pk[10], x.qdd[i]);
        tau[i] = g.add(tau[i], rotor);
        if x.friction {
            let fr = friction(g, x.qd[i], pk[11], pk[12]);
            tau[i] = g.add(tau[i], fr);
        }
    }
    tau
}

/// `FV qd + FC sign(qd)`.
fn friction(g: &mut Graph, qd: Id, fv: Id, fc: Id) -> Id {
    let v = g.mul(fv, qd);
    let s = g.sign(qd);
    let c = g.mul(fc, s);
    g.add(v, c)
}

/// The Christoffel-symbol Coriolis matrix of `d`:
/// `C_ij = sum_k 1/2 (dD_ij/dq_k + dD_ik/dq_j - dD_jk/dq_i) qd_k`.
#[allow(clippy::needless_range_loop)] // written as in the formula
fn christoffel(g: &mut Graph, d: &[Vec<Id>], q: &[Id], qd: &[Id]) -> Vec<Vec<Id>> {
    let n = q.len();
    let flat: Vec<Id> = d.iter().flatten().copied().collect();
    let dd: Vec<Vec<Id>> = q.iter().map(|&qk| g.diff_many(&flat, qk)).collect();
    let at = |k: usize, i: usize, j: usize| dd[k][i * n + j];
    let zero = g.zero();
    let half = g.constant(0.5);
    let mut c = vec![vec![zero; n]; n];
    for i in 0..n {
        for j in 0..n {
            let mut acc = zero;
            for k in 0..n {
                let s = g.add(at(k, i, j), at(j, i, k));
                let t = g.sub(s, at(i, j, k));
                let t = g.mul(t, qd[k]);
                acc = g.add(acc, t);
            }
            c[i][j] = g.mul(half, acc);
        }
    }
    c
}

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

/// Solves `D x = b` symbolically by `D = L diag(d) L^T` (no square roots):
/// `d_j = D_jj - sum_k L_jk^2 d_k`, `L_ij = (D_ij - sum_k L_ik L_jk d_k) / d_j`,
/// then `L y = b`, `L^T x = y / d`. Returns `x` and the pivots `d`.
#[allow(clippy::needless_range_loop)] // the factorisation, written as in the formulas
fn ldlt_solve(g: &mut Graph, d: &[Vec<Id>], b: &[Id]) -> (Vec<Id>, Vec<Id>) {
    let n = b.len();
    let zero = g.zero();
    let one = g.one();
    let mut l = vec![vec![zero; n]; n];
    let mut piv = vec![zero; n];
    // 1 / d_j, formed once per pivot.
    let mut inv = vec![zero; n];
    for j in 0..n {
        let mut s = d[j][j];
        for k in 0..j {
            let t = g.mul(l[j][k], l[j][k]);
            let t = g.mul(t, piv[k]);
            s = g.sub(s, t);
        }
        piv[j] = s;
        inv[j] = g.div(one, s);
        for i in j + 1..n {
            let mut s = d[i][j];
            for k in 0..j {
                let t = g.mul(l[i][k], l[j][k]);
                let t = g.mul(t, piv[k]);
                s = g.sub(s, t);
            }
            l[i][j] = g.mul(s, inv[j]);
        }
    }
    let mut y = vec![zero; n];
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            let t = g.mul(l[i][k], y[k]);
            s = g.sub(s, t);
        }
        y[i] = s;
    }
    let mut x = vec![zero; n];
    for i in (0..n).rev() {
        let mut s = g.mul(y[i], inv[i]);
        for k in i + 1..n {
            let t = g.mul(l[k][i], x[k]);
            s = g.sub(s, t);
        }
        x[i] = s;
    }
    (x, piv)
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
    let one = g.one();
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
        .map(|i| {
            friction(
                g,
                qd[i],
                p[PARAMS_PER_JOINT * i + 11],
                p[PARAMS_PER_JOINT * i + 12],
            )
        })
        .collect();
    let mass_matrix = crate::crba::mass_matrix(g, robot, &q, &p);
    let coriolis_matrix = christoffel(g, &mass_matrix, &q, &qd);
    // Slotine-Li by polarisation. The Christoffel symbols are symmetric in
    // their last two indices, so with n(x, y) = D y + h(x) (Newton-Euler without
    // gravity and friction, h(x) = C(q, x) x):
    //   D a + C(q, qd) v = 1/2 [n(qd + v, 2a) - n(qd, 0) - n(v, 0)].
    // Column k is that at p = e_k, plus G(e_k) and the friction of qd.
    let two = g.constant(2.0);
    let half = g.constant(0.5);
    let qd_plus_v: Vec<Id> = qd.iter().zip(&v).map(|(&x, &y)| g.add(x, y)).collect();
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
        let only_qd = inertial(g, &qd, &zeros);
        let only_v = inertial(g, &v, &zeros);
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
            let j = PARAMS_PER_JOINT * i;
            let f = friction(g, qd[i], at_unit.p[j + 11], at_unit.p[j + 12]);
            regressor[i].push(col[i]);
            regressor_slotine_li[i].push(g.add(s, f));
        }
    }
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
    let (forward_dynamics, pivots) = ldlt_solve(g, &mass_matrix, &rhs);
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
