//! Small dense linear algebra on fixed-size arrays, for the solvers that end
//! in a linear system: the LU factorisation with partial pivoting (Newton
//! steps of `polish`, determinants of `raghavan_roth`), the null vector of a
//! singular matrix by complete pivoting, and the Householder QR
//! factorisation (least squares and a left null space). Golub & Van Loan,
//! "Matrix Computations", 4th ed., sections 3.2, 3.4 and 5.2. And the
//! product that ends the generated forward dynamics' derivatives.

use super::math::Math;

/// `-(a b)` for square `N x N` matrices: the generated
/// `forward_dynamics_derivatives` forms `d qdd = -D^-1 (d tau)` with it, one
/// loop shared by every call in place of `2 N^3` expanded operations. Each
/// row of the result is built from the rows of `b` (contiguous, so the
/// innermost loop vectorises); entry `[i][j]` is `a[i][k] b[k][j]`
/// subtracted from 0 for k = 0, 1, ..., N-1, which rounds exactly as the
/// negated sum taken in that order (a zero result is +0).
#[inline(never)]
#[must_use]
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
pub fn neg_product<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut out = [[0.0; N]; N];
    for i in 0..N {
        for k in 0..N {
            let x = a[i][k];
            for j in 0..N {
                out[i][j] -= x * b[k][j];
            }
        }
    }
    out
}

/// The LU factors of a square matrix with partial pivoting: `L` (unit
/// diagonal, below it) and `U` in one array, the row permutation, and the
/// reciprocals of `U`'s diagonal (the back substitution multiplies by
/// them: a division per unknown would be the longest link of its chain).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkLu<const N: usize> {
    lu: [[f64; N]; N],
    perm: [usize; N],
    inv: [f64; N],
}

/// The LU factorisation of `a`, or `None` when a pivot falls below `1e-14`
/// of the sum of the entries' magnitudes (singular to working precision) or
/// `a` is not finite.
#[inline(always)]
pub fn ik_lu<const N: usize>(a: [[f64; N]; N]) -> Option<IkLu<N>> {
    // A sum, not a maximum: `f64::max` handles NaN at several instructions
    // an entry, and the sum is NaN or infinite whenever an entry is.
    let mut scale = 0.0;
    for row in &a {
        for x in row {
            scale += x.abs();
        }
    }
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    let f = ik_factor(a);
    (0..N)
        .all(|k| f.lu[k][k].abs() > 1e-14 * scale)
        .then_some(f)
}

/// The row at or below `k` with the largest entry in column `k` (the first
/// of equal ones): partial pivoting's choice, by selects, where a branch per
/// comparison would be mispredicted half the time.
#[allow(clippy::needless_range_loop)] // the loop the factorisations had
#[inline(always)]
pub(crate) fn ik_pivot_row<const R: usize, const C: usize>(a: &[[f64; C]; R], k: usize) -> usize {
    let (mut p, mut best) = (k, a[k][k].abs());
    for i in k + 1..R {
        let v = a[i][k].abs();
        let take = v > best;
        p = if take { i } else { p };
        best = if take { v } else { best };
    }
    p
}

/// The LU factors of `a` with partial pivoting, whatever its rank: an exactly
/// zero pivot is taken as `1e-300` (as inverse iteration wants).
#[allow(clippy::needless_range_loop)] // the rows, permutation and pivots move together
#[inline(always)]
fn ik_factor<const N: usize>(mut a: [[f64; N]; N]) -> IkLu<N> {
    let mut perm: [usize; N] = core::array::from_fn(|i| i);
    let mut inv = [0.0; N];
    if N <= 8 {
        // One elimination step per column with the column a constant, so
        // that every loop in it has constant bounds and unrolls: the
        // matrix stays in registers.
        ik_eliminate_at::<N, 0>(&mut a, &mut perm, &mut inv);
        ik_eliminate_at::<N, 1>(&mut a, &mut perm, &mut inv);
        ik_eliminate_at::<N, 2>(&mut a, &mut perm, &mut inv);
        ik_eliminate_at::<N, 3>(&mut a, &mut perm, &mut inv);
        ik_eliminate_at::<N, 4>(&mut a, &mut perm, &mut inv);
        ik_eliminate_at::<N, 5>(&mut a, &mut perm, &mut inv);
        ik_eliminate_at::<N, 6>(&mut a, &mut perm, &mut inv);
        ik_eliminate_at::<N, 7>(&mut a, &mut perm, &mut inv);
    } else {
        for k in 0..N {
            // A larger matrix lives in memory anyway: exchange two rows.
            let p = ik_pivot_row(&a, k);
            a.swap(k, p);
            perm.swap(k, p);
            inv[k] = ik_eliminate(&mut a, k);
        }
    }
    IkLu { lu: a, perm, inv }
}

/// Column `K`'s step of `ik_factor` in a small matrix (none for `K >= N`):
/// branch-free, the pivot chosen by selects (`ik_pivot_row`) and the rows
/// exchanged by selects over every row below (constant indices, where a swap
/// by a computed index would go through memory).
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
fn ik_eliminate_at<const N: usize, const K: usize>(
    a: &mut [[f64; N]; N],
    perm: &mut [usize; N],
    inv: &mut [f64; N],
) {
    if K >= N {
        return;
    }
    let p = ik_pivot_row(a, K);
    for i in K + 1..N {
        let here = i == p;
        for j in 0..N {
            let (x, y) = (a[K][j], a[i][j]);
            a[K][j] = if here { y } else { x };
            a[i][j] = if here { x } else { y };
        }
        let (x, y) = (perm[K], perm[i]);
        perm[K] = if here { y } else { x };
        perm[i] = if here { x } else { y };
    }
    inv[K] = ik_eliminate(a, K);
}

/// The elimination below pivot `k` (rows exchanged already), the
/// multipliers stored in its place; the pivot's reciprocal.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
fn ik_eliminate<const N: usize>(a: &mut [[f64; N]; N], k: usize) -> f64 {
    if a[k][k] == 0.0 {
        a[k][k] = 1e-300;
    }
    let inv = 1.0 / a[k][k];
    for i in k + 1..N {
        let f = a[i][k] * inv;
        a[i][k] = f;
        for j in k + 1..N {
            a[i][j] -= f * a[k][j];
        }
    }
    inv
}

impl<const N: usize> IkLu<N> {
    /// The solution of `A x = b`.
    #[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
    #[inline(always)]
    pub fn solve(&self, b: &[f64; N]) -> [f64; N] {
        let a = &self.lu;
        let mut x = [0.0; N];
        for i in 0..N {
            let mut s = b[self.perm[i]];
            for j in 0..N {
                if j < i {
                    s -= a[i][j] * x[j];
                }
            }
            x[i] = s;
        }
        // The unknown found last is subtracted last: each unknown waits
        // on the one before it by a product, a subtraction and a product.
        for i in (0..N).rev() {
            let mut s = x[i];
            for j in (0..N).rev() {
                if j > i {
                    s -= a[i][j] * x[j];
                }
            }
            x[i] = s * self.inv[i];
        }
        x
    }
}

/// The determinant of `a` by elimination with partial pivoting (0 for an
/// exactly singular matrix).
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
pub fn ik_det<const N: usize>(a: [[f64; N]; N]) -> f64 {
    ik_det_times(a, 1.0)
}

/// `det` times the determinant of `a`, the pivots multiplied into `det` one
/// by one in `ik_det`'s order: the remaining block of a matrix whose first
/// pivots `det` holds gives the same value, to the last bit, as the whole
/// matrix would.
#[inline(always)]
pub fn ik_det_times<const N: usize>(mut a: [[f64; N]; N], det: f64) -> f64 {
    ik_det_steps(&mut a, N, det).unwrap_or(0.0)
}

/// The first `steps` steps of `ik_det` (`ik_det_step`) on `a`: `det` times
/// their pivots, `None` at a zero pivot.
#[inline(always)]
pub fn ik_det_steps<const R: usize, const C: usize>(
    a: &mut [[f64; C]; R],
    steps: usize,
    mut det: f64,
) -> Option<f64> {
    for k in 0..steps {
        det = ik_det_step(a, k, det)?;
    }
    Some(det)
}

/// Step `k` of `ik_det` on the rows `k..` of `a` (`R x C`, `C >= R` or the
/// first `R` columns of a taller matrix whose other rows are zero in
/// column `k`): the row with the largest entry in column `k` is the pivot
/// row, `det` is multiplied by the pivot (its sign flipped where that row
/// is not `k`), and column `k` is eliminated from the rows below `k`, which
/// hold the others (row `k`'s old content moved to the pivot row's place);
/// `None` for a zero pivot. Row `k` itself is left as it was: the
/// determinant never reads it again.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
pub fn ik_det_step<const R: usize, const C: usize>(
    a: &mut [[f64; C]; R],
    k: usize,
    det: f64,
) -> Option<f64> {
    let p = ik_pivot_row(a, k);
    let pivot = a[p][k];
    if pivot == 0.0 {
        return None;
    }
    // The exchange by halves, without a branch even when p = k: the pivot
    // row into a local, row k into its place (row k is not read again).
    let row = a[p];
    a[p] = a[k];
    let det = (if p != k { -det } else { det }) * pivot;
    let inv = 1.0 / pivot;
    // Whole rows: the columns before k are never read again, and a fixed
    // length vectorises (a fifth faster at 12 x 12).
    for i in k + 1..R {
        let f = a[i][k] * inv;
        for j in 0..C {
            a[i][j] -= f * row[j];
        }
    }
    Some(det)
}

/// Two vectors spanning the (near) null space of a matrix of rank `N - 1`
/// or `N - 2`, by elimination with complete pivoting, and the size of the
/// second-smallest pivot relative to the largest. The first vector takes
/// the last pivot, the smallest, as zero (its unknown 1): the null vector
/// at rank `N - 1`. The second takes the last two as zero (unknowns 1 and
/// 0): with the first, a basis of the null space at rank `N - 2` (a small
/// relative pivot says so). Each has largest entry 1; `None` when `a` is
/// zero or not finite.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
pub fn ik_null_space<const N: usize>(mut a: [[f64; N]; N]) -> Option<([[f64; N]; 2], f64)> {
    let mut col: [usize; N] = core::array::from_fn(|i| i);
    let scale = a.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(scale > 0.0 && scale.is_finite()) || N < 2 {
        return None;
    }
    for k in 0..N - 1 {
        let (mut pi, mut pj) = (k, k);
        for i in k..N {
            for j in k..N {
                if a[i][j].abs() > a[pi][pj].abs() {
                    (pi, pj) = (i, j);
                }
            }
        }
        if a[pi][pj] == 0.0 {
            break;
        }
        a.swap(k, pi);
        for row in a.iter_mut() {
            row.swap(k, pj);
        }
        col.swap(k, pj);
        let inv = 1.0 / a[k][k];
        for i in k + 1..N {
            let f = a[i][k] * inv;
            for j in k + 1..N {
                a[i][j] -= f * a[k][j];
            }
        }
    }
    // U y = 0 with the last unknowns given; unknowns of zero pivots 0.
    let solve = |last: usize| -> Option<[f64; N]> {
        let mut y = [0.0; N];
        y[last] = 1.0;
        for i in (0..last).rev() {
            if a[i][i] == 0.0 {
                continue;
            }
            let mut s = 0.0;
            for j in i + 1..N {
                s -= a[i][j] * y[j];
            }
            y[i] = s / a[i][i];
        }
        let big = y.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if !(big.is_finite() && big > 0.0) {
            return None;
        }
        let mut x = [0.0; N];
        for k in 0..N {
            x[col[k]] = y[k] / big;
        }
        Some(x)
    };
    let gap = a[N - 2][N - 2].abs() / a[0][0].abs();
    Some(([solve(N - 1)?, solve(N - 2)?], gap))
}

/// The null vector of a matrix of rank `N - 1` by two steps of inverse
/// iteration on its LU factors with partial pivoting (a zero pivot taken as
/// `1e-300`), and an estimate of the second-smallest singular value
/// relative to the largest entry: `|A y|` for `y`, the part of a second
/// inverse-iteration vector normal to the first, normalised. Where that
/// estimate is small the matrix may be of rank `N - 2`: `ik_null_space`
/// decides. About a fifth of `ik_null_space`'s cost; `None` when `a` is zero
/// or not finite.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
pub fn ik_null_vector<const N: usize>(a: &[[f64; N]; N]) -> Option<([f64; N], f64)> {
    let scale = a.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(scale > 0.0 && scale.is_finite()) || N < 2 {
        return None;
    }
    let lu = ik_factor(*a);
    let solve = |b: &[f64; N]| lu.solve(b);
    // Two fixed right-hand sides with no special relation to the problem.
    let b1: [f64; N] = core::array::from_fn(|i| 1.0 + 0.37 * (i as f64) - 0.05 * ((i * i) as f64));
    let b2: [f64; N] =
        core::array::from_fn(|i| if i % 2 == 0 { 0.9 } else { -0.6 } + 0.11 * (i as f64));
    // Two steps for the null vector (the first leaves the other singular
    // directions at about sigma_min / sigma_(N-1) of it; the second squares
    // that), one for the estimate.
    let x1 = solve(&b1);
    let n1 = x1.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(n1.is_finite() && n1 > 0.0) {
        return None;
    }
    let x1 = solve(&x1.map(|x| x / n1));
    let mut x2 = solve(&b2);
    let n1 = x1.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(n1.is_finite() && n1 > 0.0) {
        return None;
    }
    let x1 = x1.map(|x| x / n1);
    let (mut d12, mut d11) = (0.0, 0.0);
    for i in 0..N {
        d12 += x1[i] * x2[i];
        d11 += x1[i] * x1[i];
    }
    for i in 0..N {
        x2[i] -= d12 / d11 * x1[i];
    }
    let n2 = x2.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let gap = if n2 > 0.0 && n2.is_finite() {
        let mut worst = 0.0f64;
        for i in 0..N {
            let mut s = 0.0;
            for j in 0..N {
                s += a[i][j] * x2[j];
            }
            worst = worst.max(s.abs());
        }
        worst / n2 / scale
    } else {
        0.0
    };
    Some((x1, gap))
}

/// The Householder QR factorisation of an `R x C` matrix (`R >= C`):
/// `A = H_0 H_1 ... H_{C-1} [U; 0]`, each `H_k = I - beta_k v_k v_k^T`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkQr<const R: usize, const C: usize> {
    /// The reflectors' vectors (zero above row `k`).
    v: [[f64; R]; C],
    beta: [f64; C],
    /// `U`, upper triangular (`u[i][j]`, `j >= i`).
    u: [[f64; C]; C],
}

/// The Householder QR factorisation of `a`.
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
#[inline(always)]
pub fn ik_qr<M: Math, const R: usize, const C: usize>(mut a: [[f64; C]; R]) -> IkQr<R, C> {
    let mut v = [[0.0; R]; C];
    let mut beta = [0.0; C];
    let mut u = [[0.0; C]; C];
    for k in 0..C {
        let mut norm2 = 0.0;
        for i in k..R {
            norm2 += a[i][k] * a[i][k];
        }
        let norm = M::sqrt(norm2);
        let alpha = if a[k][k] > 0.0 { -norm } else { norm };
        for i in k..R {
            v[k][i] = a[i][k];
        }
        v[k][k] -= alpha;
        let vv = norm2 - 2.0 * alpha * a[k][k] + alpha * alpha;
        beta[k] = if vv > 0.0 { 2.0 / vv } else { 0.0 };
        for j in k..C {
            let mut s = 0.0;
            for i in k..R {
                s += v[k][i] * a[i][j];
            }
            s *= beta[k];
            for i in k..R {
                a[i][j] -= s * v[k][i];
            }
        }
        for j in k..C {
            u[k][j] = a[k][j];
        }
    }
    IkQr { v, beta, u }
}

impl<const R: usize, const C: usize> IkQr<R, C> {
    /// `H^T x = H_{C-1} ... H_0 x`: the first `C` entries are the least-
    /// squares right-hand side, the last `R - C` the part of `x` outside the
    /// range of `A` (its components on a basis of the left null space).
    #[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
    #[inline(always)]
    pub fn apply_t(&self, x: &mut [f64; R]) {
        for k in 0..C {
            let mut s = 0.0;
            for i in k..R {
                s += self.v[k][i] * x[i];
            }
            s *= self.beta[k];
            for i in k..R {
                x[i] -= s * self.v[k][i];
            }
        }
    }

    /// `H^T A` for an `R x W` matrix `A`, in place: each reflection applied to
    /// every column at once (`w = beta v^T A`, then `A -= v w`), the inner
    /// loops along the rows' `W` contiguous entries, where `apply_t` column by
    /// column would be a chain of dependent dot products. The same operations
    /// in the same order as `apply_t` on each column (the same bits).
    #[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
    #[inline(always)]
    pub fn apply_t_columns<const W: usize>(&self, a: &mut [[f64; W]; R]) {
        for k in 0..C {
            let mut w = [0.0; W];
            for i in k..R {
                let vi = self.v[k][i];
                for j in 0..W {
                    w[j] += vi * a[i][j];
                }
            }
            for j in 0..W {
                w[j] *= self.beta[k];
            }
            for i in k..R {
                let vi = self.v[k][i];
                for j in 0..W {
                    a[i][j] -= vi * w[j];
                }
            }
        }
    }

    /// The solution of `U x = b` (the least-squares solution of `A x = y`
    /// for `b` the first `C` entries of `H^T y`); `None` when a diagonal
    /// entry of `U` is below `1e-13` of the largest.
    #[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
    #[inline(always)]
    pub fn solve_upper(&self, b: &[f64; C]) -> Option<[f64; C]> {
        let big = (0..C).fold(0.0f64, |m, i| m.max(self.u[i][i].abs()));
        let mut x = [0.0; C];
        for i in (0..C).rev() {
            // NaN fails the test too.
            if self.u[i][i].abs().partial_cmp(&(1e-13 * big)) != Some(core::cmp::Ordering::Greater)
            {
                return None;
            }
            let mut s = b[i];
            for j in i + 1..C {
                s -= self.u[i][j] * x[j];
            }
            x[i] = s / self.u[i][i];
        }
        Some(x)
    }
}
