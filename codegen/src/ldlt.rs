//! A symbolic LDL^T solve of a symmetric positive definite system: the
//! forward dynamics `D qdd = tau - C qd - G - F` without square roots.

use crate::sym::{Graph, Id};

/// Solves `D x = b` symbolically by `D = L diag(d) L^T` (no square roots):
/// `d_j = D_jj - sum_k L_jk^2 d_k`, `L_ij = (D_ij - sum_k L_ik L_jk d_k) / d_j`,
/// then `L y = b`, `L^T x = y / d`. Returns `x` and the pivots `d`.
#[allow(clippy::needless_range_loop)] // the factorisation, written as in the formulas
pub fn solve(g: &mut Graph, d: &[Vec<Id>], b: &[Id]) -> (Vec<Id>, Vec<Id>) {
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
