//! The Coriolis matrix C(q, qd) from the Christoffel symbols of D(q), with
//! dD/dq by symbolic differentiation (measured cheaper here than `C e_j` by
//! polarisation of Newton-Euler, and than `1/2 (dD/dt + J - J^T)`). With
//! this C, dD/dt - 2C is skew-symmetric (the property adaptive laws need).

use crate::sym::{Graph, Id};

/// The Christoffel-symbol Coriolis matrix of `d`:
/// `C_ij = sum_k 1/2 (dD_ij/dq_k + dD_ik/dq_j - dD_jk/dq_i) qd_k`.
pub fn coriolis_matrix(g: &mut Graph, d: &[Vec<Id>], q: &[Id], qd: &[Id]) -> Vec<Vec<Id>> {
    let half = g.constant(0.5);
    twice_coriolis_matrix(g, d, q, qd)
        .into_iter()
        .map(|row| row.into_iter().map(|x| g.mul(half, x)).collect())
        .collect()
}

/// `2 C(q, qd)`, the sums of `coriolis_matrix` before their factor 1/2 (the
/// same graph nodes, so the two share them): the velocity terms' derivative
/// `d(C qd)/d qd` (see `derivatives::velocity_derivatives_by_christoffel`).
#[allow(clippy::needless_range_loop)] // written as in the formula
pub fn twice_coriolis_matrix(g: &mut Graph, d: &[Vec<Id>], q: &[Id], qd: &[Id]) -> Vec<Vec<Id>> {
    let n = q.len();
    let flat: Vec<Id> = d.iter().flatten().copied().collect();
    let dd: Vec<Vec<Id>> = q.iter().map(|&qk| g.diff_many(&flat, qk)).collect();
    let at = |k: usize, i: usize, j: usize| dd[k][i * n + j];
    let zero = g.zero();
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
            c[i][j] = acc;
        }
    }
    c
}
