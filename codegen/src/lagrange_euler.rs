//! The paper's Lagrange-Euler formulation (Kim et al. 2019, eqs. 2.17-2.36),
//! kept as the readable reference derivation. The emitted code uses the
//! cheaper Newton-Euler derivation of [`crate::dynamics`]; tests hold the two equal.
//!
//! - `U_ij = d(0A_i)/dq_j`, by symbolic differentiation of the link frames;
//! - the pseudo-inertia of link i about the origin of frame i,
//!   `J_i = integral r r^T dm`, from the standard parameters:
//!   `integral x^2 dm = (-XX + YY + ZZ)/2`, `integral x y dm = -XY`, ..., the
//!   fourth row and column `(MX, MY, MZ, M)` (PAPER_NOTES.md corrects 2.25);
//! - `D_ij = sum_{p >= max(i,j)} Tr(U_pj J_p U_pi^T)` (2.26), plus the rotor
//!   inertia `IA_i` on the diagonal (2.36);
//! - `G_i = -sum_{p >= i} [g^T 0] U_pi (MX_p, MY_p, MZ_p, M_p)^T`, the sum from
//!   `p = i` (the paper prints `p = 1`).

use crate::description::Robot;
use crate::kinematics;
use crate::params::{M, MX, MY, MZ, PARAMS_PER_JOINT, XX, XY, XZ, YY, YZ, ZZ};
use crate::sym::{Graph, Id};

/// D(q) and G(q) from the Lagrange-Euler formulation, as graph nodes.
#[derive(Clone, Debug)]
pub struct LagrangeEuler {
    /// D(q), row-major, rotor inertia included.
    pub mass_matrix: Vec<Vec<Id>>,
    /// G(q).
    pub gravity: Vec<Id>,
}

/// The pseudo-inertia matrix of one link from its 13 parameters.
fn pseudo_inertia(g: &mut Graph, pk: &[Id]) -> [[Id; 4]; 4] {
    let (xx, xy, xz, yy, yz, zz) = (pk[XX], pk[XY], pk[XZ], pk[YY], pk[YZ], pk[ZZ]);
    let half = g.constant(0.5);
    let mut second = |a: Id, b: Id, c: Id| {
        // (a + b - c) / 2 with the signs placed by the caller.
        let s = g.add(a, b);
        let s = g.sub(s, c);
        g.mul(half, s)
    };
    let jxx = second(yy, zz, xx);
    let jyy = second(xx, zz, yy);
    let jzz = second(xx, yy, zz);
    let (jxy, jxz, jyz) = (g.neg(xy), g.neg(xz), g.neg(yz));
    let (mx, my, mz, m) = (pk[MX], pk[MY], pk[MZ], pk[M]);
    [
        [jxx, jxy, jxz, mx],
        [jxy, jyy, jyz, my],
        [jxz, jyz, jzz, mz],
        [mx, my, mz, m],
    ]
}

/// Derives D and G the paper's way; `p` are the 13n parameter nodes.
pub fn derive(g: &mut Graph, robot: &Robot, p: &[Id]) -> LagrangeEuler {
    let n = robot.dof();
    let kin = kinematics::derive(g, robot);
    // u[i][j]: the 12 non-constant entries of U_ij (rows 0..3 of the 4x4).
    let u: Vec<Vec<Vec<Id>>> = kin
        .link_frames
        .iter()
        .map(|f| {
            let entries = f.entries();
            kin.q.iter().map(|&qj| g.diff_many(&entries, qj)).collect()
        })
        .collect();
    // Entry (row a, column b) of a 3x4 block stored as rotation rows, then translation.
    let at = |e: &[Id], a: usize, b: usize| if b < 3 { e[3 * a + b] } else { e[9 + a] };
    let pseudo: Vec<[[Id; 4]; 4]> = (0..n)
        .map(|k| pseudo_inertia(g, &p[PARAMS_PER_JOINT * k..PARAMS_PER_JOINT * (k + 1)]))
        .collect();
    let zero = g.zero();
    let mut mass_matrix = vec![vec![zero; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let mut acc = zero;
            for (k, jk) in pseudo.iter().enumerate().skip(i.max(j)) {
                // Tr(U_kj J_k U_ki^T) = sum_{a, b, c} U_kj[a][b] J_k[b][c] U_ki[a][c].
                for a in 0..3 {
                    for (b, jrow) in jk.iter().enumerate() {
                        let ub = at(&u[k][j], a, b);
                        for (c, &jbc) in jrow.iter().enumerate() {
                            let t = g.mul(ub, jbc);
                            let t = g.mul(t, at(&u[k][i], a, c));
                            acc = g.add(acc, t);
                        }
                    }
                }
            }
            mass_matrix[i][j] = acc;
            mass_matrix[j][i] = acc;
        }
        let ia = p[PARAMS_PER_JOINT * i + 10];
        mass_matrix[i][i] = g.add(mass_matrix[i][i], ia);
    }
    let grav = robot.gravity.map(|x| g.constant(x));
    let gravity = (0..n)
        .map(|i| {
            let mut acc = zero;
            for k in i..n {
                let pk = &p[PARAMS_PER_JOINT * k..];
                let moments = [pk[MX], pk[MY], pk[MZ], pk[M]];
                for (a, &ga) in grav.iter().enumerate() {
                    let row: Vec<Id> = (0..4).map(|b| at(&u[k][i], a, b)).collect();
                    let t = g.dot(&row, &moments);
                    let t = g.mul(ga, t);
                    acc = g.add(acc, t);
                }
            }
            g.neg(acc)
        })
        .collect();
    LagrangeEuler {
        mass_matrix,
        gravity,
    }
}
