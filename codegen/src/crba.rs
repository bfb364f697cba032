//! The joint-space inertia matrix D(q) by the composite-rigid-body algorithm
//! (Walker and Orin 1982; Featherstone, *Rigid Body Dynamics Algorithms*,
//! ch. 6) in link coordinates, linear in the inertial parameters `p`.
//!
//! Backwards from the tip, the composite body `C_i` of links i..n, in frame
//! i about o_i, is link i plus `C_{i+1}` moved by `(R, p)` (frame i+1 in
//! frame i): mass `M`, first moment `H = R H' + M p`, tensor
//! `J = R J' R^T - S(p) S(R H') - S(R H') S(p) - M S(p) S(p)`, where
//! `S(x)` is the cross-product matrix (the parallel-axis theorem with the
//! first moment). A unit acceleration of joint j moves `C_j` only; the force
//! and moment it takes, carried to each joint i <= j like Newton-Euler's
//! backward pass, give `D_ij`. Rotor inertias add to the diagonal.

use crate::description::{Convention, JointKind, Robot};
use crate::link::{V3, add3, cross3, dot3, joint_torque, link_geometry, rot, scale3, to_parent};
use crate::params::{IA, M, MX, MY, MZ, PARAMS_PER_JOINT, XX, XY, XZ, YY, YZ, ZZ};
use crate::sym::{Graph, Id};

/// A symmetric 3x3 matrix (the same node above and below the diagonal).
type Sym3 = [[Id; 3]; 3];

/// Mass, first moment and tensor about the frame origin.
#[derive(Clone, Copy)]
pub(crate) struct Composite {
    /// Mass.
    pub m: Id,
    /// First moment (mass times the centre of mass).
    pub h: V3,
    /// Inertia tensor about the origin.
    pub j: Sym3,
}

impl Composite {
    /// One link's body from its 13 parameters (in its frame, about its origin).
    pub(crate) fn of_link(pk: &[Id]) -> Self {
        Composite {
            m: pk[M],
            h: [pk[MX], pk[MY], pk[MZ]],
            j: [
                [pk[XX], pk[XY], pk[XZ]],
                [pk[XY], pk[YY], pk[YZ]],
                [pk[XZ], pk[YZ], pk[ZZ]],
            ],
        }
    }

    /// The two bodies as one (both about the same origin, in the same frame).
    pub(crate) fn plus(&self, g: &mut Graph, other: &Composite) -> Composite {
        Composite {
            m: g.add(self.m, other.m),
            h: add3(g, self.h, other.h),
            j: add_sym(g, &self.j, &other.j),
        }
    }
}

/// `R J R^T` for a symmetric `J`, six products of a row of `R J` with a row of `R`.
fn rotate_tensor(g: &mut Graph, r: &[[Id; 3]; 3], j: &Sym3) -> Sym3 {
    let rj: [[Id; 3]; 3] = std::array::from_fn(|a| {
        std::array::from_fn(|b| {
            let col = [j[0][b], j[1][b], j[2][b]];
            g.dot(&r[a], &col)
        })
    });
    let mut out = [[g.zero(); 3]; 3];
    for a in 0..3 {
        for b in a..3 {
            out[a][b] = g.dot(&rj[a], &r[b]);
            out[b][a] = out[a][b];
        }
    }
    out
}

/// `-S(x) S(y) - S(y) S(x)`, symmetric: `2 (x.y) 1 - x y^T - y x^T`.
fn shift_term(g: &mut Graph, x: V3, y: V3) -> Sym3 {
    let xy = dot3(g, x, y);
    let two_xy = g.add(xy, xy);
    let mut out = [[g.zero(); 3]; 3];
    for a in 0..3 {
        for b in a..3 {
            let p = g.mul(x[a], y[b]);
            let q = g.mul(y[a], x[b]);
            let s = g.add(p, q);
            out[a][b] = if a == b { g.sub(two_xy, s) } else { g.neg(s) };
            out[b][a] = out[a][b];
        }
    }
    out
}

fn add_sym(g: &mut Graph, a: &Sym3, b: &Sym3) -> Sym3 {
    let mut out = *a;
    for r in 0..3 {
        for c in r..3 {
            out[r][c] = g.add(a[r][c], b[r][c]);
            out[c][r] = out[r][c];
        }
    }
    out
}

/// `C'` (in frame i+1 about o_{i+1}) expressed in frame i about o_i, where
/// frame i+1 sits at `p` with rotation `r`.
pub(crate) fn transform(g: &mut Graph, c: &Composite, r: &[[Id; 3]; 3], p: V3) -> Composite {
    let rh = rot(g, r, c.h);
    let mp = scale3(g, p, c.m);
    let h = add3(g, rh, mp);
    // -S(p) S(Rh) - S(Rh) S(p) - M S(p) S(p) = shift(p, Rh) + shift(p, M p) / 2,
    // written as shift(p, Rh + M p / 2).
    let half = g.constant(0.5);
    let half_mp = scale3(g, mp, half);
    let y = add3(g, rh, half_mp);
    let shift = shift_term(g, p, y);
    let rj = rotate_tensor(g, r, &c.j);
    Composite {
        m: c.m,
        h,
        j: add_sym(g, &rj, &shift),
    }
}

/// D(q) for the parameters `p` (13 per joint), exactly symmetric.
pub fn mass_matrix(g: &mut Graph, robot: &Robot, q: &[Id], p: &[Id]) -> Vec<Vec<Id>> {
    let n = robot.dof();
    let links = link_geometry(g, robot, q);
    let zero = g.zero();
    // Composite bodies, from the tip (built reversed, then put in joint order).
    let mut comp: Vec<Composite> = Vec::with_capacity(n);
    for i in (0..n).rev() {
        let pk = &p[PARAMS_PER_JOINT * i..PARAMS_PER_JOINT * (i + 1)];
        let mut c = Composite::of_link(pk);
        if let Some(next) = comp.last() {
            let t = transform(g, next, &links[i + 1].r, links[i + 1].origin_in_parent);
            c = c.plus(g, &t);
        }
        comp.push(c);
    }
    comp.reverse();
    let mut d = vec![vec![zero; n]; n];
    for j in 0..n {
        let c = comp[j];
        let link = links[j];
        let z = link.axis;
        // Force and moment about o_j (frame j) that C_j needs for a unit
        // acceleration of joint j.
        let (mut f, mut m) = match (robot.joints[j].kind, robot.convention) {
            (JointKind::Revolute, Convention::Standard) => {
                // The axis passes through o_{j-1}: o_j accelerates by z x (o_j - o_{j-1}).
                let a = cross3(g, z, link.offset);
                let ma = scale3(g, a, c.m);
                let zh = cross3(g, z, c.h);
                let jz = rot(g, &c.j, z);
                let ha = cross3(g, c.h, a);
                (add3(g, ma, zh), add3(g, jz, ha))
            }
            (JointKind::Revolute, Convention::Modified) => {
                let zh = cross3(g, z, c.h);
                (zh, rot(g, &c.j, z))
            }
            (JointKind::Prismatic, _) => {
                let mz = scale3(g, z, c.m);
                (mz, cross3(g, c.h, z))
            }
        };
        let pk = &p[PARAMS_PER_JOINT * j..PARAMS_PER_JOINT * (j + 1)];
        let own = joint_torque(g, robot, &link, j, f, m);
        d[j][j] = g.add(own, pk[IA]);
        // Carried down the chain: f_i = R f, n_i = R n + p x (R f).
        for i in (0..j).rev() {
            (f, m) = to_parent(g, &links[i + 1], f, m);
            d[i][j] = joint_torque(g, robot, &links[i], i, f, m);
            d[j][i] = d[i][j];
        }
    }
    d
}
