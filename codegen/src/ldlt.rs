//! A symbolic LDL^T factorisation of a symmetric positive definite matrix
//! without square roots: the forward dynamics `D qdd = tau - C qd - G - F`
//! and the inverse `D^-1`.

use crate::sym::{Graph, Id};

/// `D = L diag(d) L^T`: `L` unit lower triangular, `d` the pivots.
#[derive(Clone, Debug)]
pub struct Ldlt {
    /// `L[i][j]` for `j < i` (the rest is 0, the diagonal 1).
    l: Vec<Vec<Id>>,
    /// The pivots `d_j` (all positive when D is positive definite).
    pub pivots: Vec<Id>,
    /// `1 / d_j`, formed once per pivot.
    inv: Vec<Id>,
}

/// Factors `d`: `d_j = D_jj - sum_k L_jk^2 d_k`,
/// `L_ij = (D_ij - sum_k L_ik L_jk d_k) / d_j` (Golub & Van Loan, 4th ed.,
/// algorithm 4.1.2).
#[allow(clippy::needless_range_loop)] // the factorisation, written as in the formulas
pub fn factor(g: &mut Graph, d: &[Vec<Id>]) -> Ldlt {
    let n = d.len();
    let zero = g.zero();
    let one = g.one();
    let mut l = vec![vec![zero; n]; n];
    let mut piv = vec![zero; n];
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
    Ldlt {
        l,
        pivots: piv,
        inv,
    }
}

impl Ldlt {
    /// The solution of `D x = b`: `L y = b`, then `L^T x = y / d`.
    #[allow(clippy::needless_range_loop)] // the substitutions, written as in the formulas
    pub fn solve(&self, g: &mut Graph, b: &[Id]) -> Vec<Id> {
        let (n, l) = (b.len(), &self.l);
        let zero = g.zero();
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
            let mut s = g.mul(y[i], self.inv[i]);
            for k in i + 1..n {
                let t = g.mul(l[k][i], x[k]);
                s = g.sub(s, t);
            }
            x[i] = s;
        }
        x
    }

    /// `D^-1 = W^T diag(1/d) W` with `W = L^-1` (unit lower triangular, by
    /// forward substitution): `(D^-1)_ij = sum_{k >= max(i,j)} W_ki W_kj / d_k`.
    /// Symmetric: each pair `(i, j)`, `(j, i)` is one node.
    #[allow(clippy::needless_range_loop)] // the products, written as in the formulas
    pub fn inverse(&self, g: &mut Graph) -> Vec<Vec<Id>> {
        let (n, l) = (self.l.len(), &self.l);
        let zero = g.zero();
        let one = g.one();
        // W_ij for j <= i: W_ii = 1, W_ij = -sum_{j <= k < i} L_ik W_kj.
        let mut w = vec![vec![zero; n]; n];
        for i in 0..n {
            w[i][i] = one;
            for j in 0..i {
                let mut s = zero;
                for k in j..i {
                    let t = g.mul(l[i][k], w[k][j]);
                    s = g.sub(s, t);
                }
                w[i][j] = s;
            }
        }
        let mut x = vec![vec![zero; n]; n];
        for i in 0..n {
            for j in i..n {
                let mut s = zero;
                for k in j..n {
                    let t = g.mul(w[k][i], w[k][j]);
                    let t = g.mul(t, self.inv[k]);
                    s = g.add(s, t);
                }
                x[i][j] = s;
                x[j][i] = s;
            }
        }
        x
    }
}

/// Solves `D x = b` by `factor` and `Ldlt::solve`. Returns `x` and the pivots.
pub fn solve(g: &mut Graph, d: &[Vec<Id>], b: &[Id]) -> (Vec<Id>, Vec<Id>) {
    let f = factor(g, d);
    (f.solve(g, b), f.pivots)
}
