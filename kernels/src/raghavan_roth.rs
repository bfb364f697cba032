//! The general six-joint revolute arm: every real solution (up to 16) by
//! the elimination of Raghavan & Roth (1993), in the matrix form of Manocha
//! & Canny (1994), for a chain with no structure the subproblem solvers use.
//!
//! The loop closure is split at a triple of consecutive joints (`hidden`,
//! `hidden + 1`, `hidden + 2`) and the line of the axis after it: on one side
//! the triple moves the line, on the other the target and the two remaining
//! joints `a`, `b` do. Of that line (a point `p` on it, its direction `l`)
//! the 14 quantities
//!
//! `p, l, p.p, p.l, p x l, (p.p) l - 2 (p.l) p`
//!
//! are transformed by a joint rotation linearly, with coefficients in
//! `(1, cos t, sin t)` (Raghavan & Roth's lemma), so both sides are
//! multilinear in the angles' `(1, cos, sin)`:
//!
//! `P(t_h) X = Q Y`, `X` the 9 products of the middle and last joints'
//! `(1, cos, sin)`, `Y` the 8 non-constant ones of `a`'s and `b`'s.
//!
//! `P` (14 x 9, each entry in `(1, cos t_h, sin t_h)`) comes from the table,
//! derived once by the code generator; `Q` (14 x 8) from the target, by
//! evaluating the right side on a 3 x 3 grid of angles. The 6 rows of `P`
//! in the left null space of `Q` (a Householder QR of `Q`) do not hold `Y`.
//! With half-angle tangents for the middle and last joints they are 6
//! polynomials in 9 monomials; with the same 6 times the tangent of one of
//! the two they are 12 equations linear in 12 monomials, `S(t_h) m = 0`,
//! solvable only where `det S(t_h) = 0`: a trigonometric polynomial of
//! degree 8 (16 roots), found from 17 samples by a discrete Fourier
//! transform and a half-angle substitution whose infinity is put at the
//! largest sample; its real roots isolated by Descartes' rule on the
//! Bernstein form (`polynomial::ik_real_roots_line`), a root where the
//! polynomial is flat refined by secant steps on the determinant itself. Each real root gives the middle and last joints from the
//! null vector of `S`, `a` and `b` from the least-squares solution of `Q Y
//! = P X`, and the sixth joint by subproblem 1. The solutions are accurate
//! to about 1e-10; the generated module's `ik` ends with Newton steps on the
//! exact arm (`polish::ik_polish`).

use super::dense::{
    IkQr, ik_det_step, ik_det_steps, ik_det_times, ik_null_space, ik_null_vector, ik_pivot_row,
    ik_qr,
};
use super::math::Math;
use super::numeric_ik::ik_is_rigid;
use super::polish::ik_polish_to;
use super::polynomial::{ik_real_roots_line, ik_real_roots_unit};
use super::rotations::{IkAngles, ik_apply, ik_chain_target};
use super::solutions::{IK_SAME, IkSolutionSet, ik_near, ik_wrap};
use super::subproblems::{
    IkTrig, IkV3, ik_cmul, ik_cross, ik_dot, ik_rot, ik_rot_t, ik_sp1_scaled, ik_sub, ik_unit,
};
use super::tables::{IkChain, IkGeneralTable};

/// Most real solutions of a general six-joint arm.
pub const IK_GENERAL_SOLUTIONS: usize = 16;

/// Most candidates `ik_general` returns for the polish: near a double root
/// of the eliminant one solution can come from two roots and two null
/// vectors, each to about the pair's separation; the polish merges them.
pub const IK_GENERAL_CANDIDATES: usize = 32;

/// The sample count of `det S(t)`, one more than its 16 roots.
const SAMPLES: usize = 17;

/// `(cos, sin)` of `2 pi m / 17` for `m = 0 .. 8`; the others by symmetry.
const UNIT_17: [IkTrig; 9] = [
    (1.0, 0.0),
    (0.9324722294043558, 0.3612416661871529),
    (0.7390089172206591, 0.6736956436465572),
    (0.4457383557765383, 0.8951632913550623),
    (0.09226835946330202, 0.9957341762950345),
    (-0.2736629900720829, 0.961825643172819),
    (-0.6026346363792563, 0.7980172272802396),
    (-0.850217135729614, 0.5264321628773561),
    (-0.9829730996839018, 0.18374951781657037),
];

/// `(cos, sin)` of `2 pi m / 17`.
#[inline(always)]
fn unit17(m: usize) -> IkTrig {
    let m = m % SAMPLES;
    if m <= 8 {
        UNIT_17[m]
    } else {
        let (c, s) = UNIT_17[SAMPLES - m];
        (c, -s)
    }
}

/// The grid the sides are fitted on: 0, 2 pi / 3, 4 pi / 3.
const GRID: [IkTrig; 3] = [
    (1.0, 0.0),
    (-0.5, 0.8660254037844386),
    (-0.5, -0.8660254037844386),
];

/// The coefficients of `(1, cos t, sin t)` of a function in their span from
/// its values on `GRID` (the inverse of the 3-point Fourier matrix).
#[inline(always)]
fn fit3(f: [f64; 3]) -> [f64; 3] {
    const INV_SQRT3: f64 = 0.5773502691896258;
    [
        (f[0] + f[1] + f[2]) * (1.0 / 3.0),
        (2.0 * f[0] - f[1] - f[2]) * (1.0 / 3.0),
        (f[1] - f[2]) * INV_SQRT3,
    ]
}

/// Samples on a grid of `GRID` per angle (`W = 3^k` values, the last angle
/// fastest) replaced by the coefficients of the products of `(1, cos, sin)`:
/// `fit3` along each angle in turn (the transform is separable).
#[inline(always)]
fn fit_grid<const W: usize>(row: &mut [f64; W]) {
    let mut stride = W / 3;
    while stride > 0 {
        for base in 0..W {
            if !(base / stride).is_multiple_of(3) {
                continue;
            }
            let f = fit3([row[base], row[base + stride], row[base + 2 * stride]]);
            for (i, x) in f.into_iter().enumerate() {
                row[base + i * stride] = x;
            }
        }
        stride /= 3;
    }
}

/// The polynomials `(1 + i x)^(2k) (1 + x^2)^(8 - k)`, `k = 0 .. 8`, real and
/// imaginary parts, coefficients ascending: `e^(i k phi) (1 + x^2)^8` with
/// `x = tan(phi / 2)`. Integers, exact in f64.
const HALF_ANGLE: ([[f64; 17]; 9], [[f64; 17]; 9]) = half_angle_basis();

const fn half_angle_basis() -> ([[f64; 17]; 9], [[f64; 17]; 9]) {
    let mut re = [[0.0; 17]; 9];
    let mut im = [[0.0; 17]; 9];
    let mut k = 0;
    while k < 9 {
        // Multiply 1 by (1 + i x) 2k times, then by (1 + x^2) 8 - k times.
        let mut r = [0.0; 17];
        let mut m = [0.0; 17];
        r[0] = 1.0;
        let mut step = 0;
        while step < 2 * k {
            let mut d = 16;
            while d > 0 {
                // (r + i m)(1 + i x): new[d] = old[d] + i old[d - 1].
                let (or, om) = (r[d], m[d]);
                r[d] = or - m[d - 1];
                m[d] = om + r[d - 1];
                d -= 1;
            }
            step += 1;
        }
        let mut step = 0;
        while step < 8 - k {
            let mut d = 16;
            while d > 1 {
                r[d] += r[d - 2];
                m[d] += m[d - 2];
                d -= 1;
            }
            step += 1;
        }
        re[k] = r;
        im[k] = m;
        k += 1;
    }
    (re, im)
}

/// `tan(pi / 17)`: the half-angle tangent of half a sample step, the
/// half-width of a valley's window (see `ik_general`).
const WINDOW_TAN: f64 = 0.18693239710797716;

/// A sample below this fraction of the largest marks a valley.
const VALLEY: f64 = 1e-5;

/// Most windows re-fitted per target.
const MAX_VALLEYS: usize = 6;

/// How far below `sin t = 0` (the hidden angle's sine) the roots are kept
/// on an arm with a mirror symmetry (`IkGeneralTable::mirror`): about 9
/// degrees, where a root and its mirror image lie within 17 degrees of each
/// other at `t = 0` or `pi` and either may be the one found (a pair at
/// +-0.063 rad was found on the negative side only).
const MIRROR_MARGIN: f64 = 0.15;

/// `cos(2 pi / 17)`: an angle within a sample step of a window's centre
/// lies in its window.
const COS_STEP: f64 = 0.9324722294043558;

/// The samples whose windows `ik_general` re-fits, the deepest first, at
/// most `MAX_VALLEYS`: those below `VALLEY` of the largest (a broad valley
/// spans several, each with its window). With an even eliminant only those
/// of the half `t_0 ..= t_8`: the other half's windows are their mirrors,
/// whose roots are the mirrored roots.
fn valley_windows(f: &[f64; SAMPLES], big: f64, even: bool) -> ([usize; MAX_VALLEYS], usize) {
    let half = if even { 9 } else { SAMPLES };
    let mut order: [usize; SAMPLES] = core::array::from_fn(|m| m);
    order.sort_unstable_by(|&a, &b| f[a].abs().total_cmp(&f[b].abs()));
    let mut out = [usize::MAX; MAX_VALLEYS];
    let mut n = 0;
    for &m in &order {
        if m < half && f[m].abs() <= VALLEY * big && n < MAX_VALLEYS {
            out[n] = m;
            n += 1;
        }
    }
    (out, n)
}

/// The Chebyshev nodes `cos((2j + 1) pi / 34)`, `j = 0 .. 16`.
const NODES: [f64; 17] = [
    0.9957341762950345,
    0.961825643172819,
    0.8951632913550623,
    0.7980172272802396,
    0.6736956436465572,
    0.5264321628773561,
    0.36124166618715287,
    0.18374951781657053,
    0.0,
    -0.18374951781657053,
    -0.36124166618715287,
    -0.5264321628773561,
    -0.6736956436465572,
    -0.7980172272802396,
    -0.8951632913550623,
    -0.961825643172819,
    -0.9957341762950345,
];

/// `T_k(NODES[j])`, `k, j = 0 .. 16`, by the recurrence `T_k = 2 u T_(k-1) -
/// T_(k-2)` (the window's interpolation weights; a constant, the same values
/// the recurrence gives at run time).
const CHEBYSHEV_AT_NODES: [[f64; 17]; 17] = chebyshev_at_nodes();

const fn chebyshev_at_nodes() -> [[f64; 17]; 17] {
    let mut t = [[0.0; 17]; 17];
    let mut j = 0;
    while j < 17 {
        t[0][j] = 1.0;
        t[1][j] = NODES[j];
        let mut k = 2;
        while k < 17 {
            t[k][j] = 2.0 * NODES[j] * t[k - 1][j] - t[k - 2][j];
            k += 1;
        }
        j += 1;
    }
    t
}

/// The monomial coefficients of the Chebyshev polynomials `T_0 .. T_16`.
const CHEBYSHEV: [[f64; 17]; 17] = chebyshev_basis();

const fn chebyshev_basis() -> [[f64; 17]; 17] {
    let mut t = [[0.0; 17]; 17];
    t[0][0] = 1.0;
    t[1][1] = 1.0;
    let mut k = 2;
    while k < 17 {
        // T_k = 2 u T_(k-1) - T_(k-2).
        let mut d = 0;
        while d < 17 {
            let up = if d > 0 { 2.0 * t[k - 1][d - 1] } else { 0.0 };
            t[k][d] = up - t[k - 2][d];
            d += 1;
        }
        k += 1;
    }
    t
}

/// Raghavan and Roth's 14 quantities of the line through `p` along `l`.
#[inline(always)]
pub fn ik_rr_quantities(p: IkV3, l: IkV3) -> [f64; 14] {
    let (pp, pl) = (ik_dot(p, p), ik_dot(p, l));
    let x = ik_cross(p, l);
    let w: IkV3 = core::array::from_fn(|i| pp * l[i] - 2.0 * pl * p[i]);
    [
        p[0], p[1], p[2], l[0], l[1], l[2], pp, pl, x[0], x[1], x[2], w[0], w[1], w[2],
    ]
}

/// The left side: the line of axis `hidden + 3` moved by the triple's
/// angles `t`, seen from the point on axis `hidden - 1` in the frame of the
/// joints before the triple.
#[inline(always)]
pub fn ik_rr_left(chain: &IkChain, hidden: usize, t: [IkTrig; 3]) -> [f64; 14] {
    let (h, p, k) = (&chain.h, &chain.p, hidden);
    let mut v = ik_rot(h[k + 2], t[2], p[k + 3]);
    let mut l = ik_rot(h[k + 2], t[2], h[k + 3]);
    for j in (0..2).rev() {
        let add: IkV3 = core::array::from_fn(|i| v[i] + p[k + j + 1][i]);
        v = ik_rot(h[k + j], t[j], add);
        l = ik_rot(h[k + j], t[j], l);
    }
    let v: IkV3 = core::array::from_fn(|i| v[i] + p[k][i]);
    ik_rr_quantities(v, l)
}

/// The left side's coefficients for `IkGeneralTable::left`, fitted on the
/// 3 x 3 x 3 grid (exact: the quantities lie in the span, see the module
/// documentation). The code generator calls it once per arm.
pub fn ik_rr_left_table(chain: &IkChain, hidden: usize) -> [[f64; 27]; 14] {
    let mut samples = [[0.0; 27]; 14];
    for a in 0..3 {
        for b in 0..3 {
            for c in 0..3 {
                let q = ik_rr_left(chain, hidden, [GRID[a], GRID[b], GRID[c]]);
                for r in 0..14 {
                    samples[r][9 * a + 3 * b + c] = q[r];
                }
            }
        }
    }
    for row in samples.iter_mut() {
        fit_grid(row);
    }
    samples
}

/// The right side's coefficients, `out[r][3 i + j]` multiplying `f_i(t_a)
/// f_j(t_b)` (`f = (1, cos, sin)`), from the chain target's rotation `r06`
/// and the point `o6` on the last axis (both in the table's units).
#[inline(always)]
fn right_side(t: &IkGeneralTable, r06: &[[f64; 3]; 3], o6: IkV3) -> [[f64; 9]; 14] {
    let (h, p) = (&t.chain.h, &t.chain.p);
    let mut samples = [[0.0; 9]; 14];
    for i in 0..3 {
        for j in 0..3 {
            let (pt, l) = if t.hidden == 2 {
                // Joints 1 and 2 before the triple, the line of axis 6:
                // R2^T (R1^T (o6 - p01) - p12), R2^T R1^T R06 h6.
                let u = ik_sub(ik_rot_t(h[0], GRID[i], ik_sub(o6, p[0])), p[1]);
                let v = ik_rot_t(h[0], GRID[i], ik_apply(r06, h[5]));
                (ik_rot_t(h[1], GRID[j], u), ik_rot_t(h[1], GRID[j], v))
            } else {
                // Joint 1 before the triple, joint 6 after it, the line of
                // axis 5: R1^T (o6 - R06 R6^T p56 - p01), R1^T R06 R6^T h5.
                let a = ik_apply(r06, ik_rot_t(h[5], GRID[j], p[5]));
                let b = ik_apply(r06, ik_rot_t(h[5], GRID[j], h[4]));
                let u = ik_sub(ik_sub(o6, a), p[0]);
                (ik_rot_t(h[0], GRID[i], u), ik_rot_t(h[0], GRID[i], b))
            };
            let q = ik_rr_quantities(pt, l);
            for r in 0..14 {
                samples[r][3 * i + j] = q[r];
            }
        }
    }
    for row in samples.iter_mut() {
        fit_grid(row);
    }
    samples
}

/// `(cos t, sin t)` from the half-angle pair `(cos t/2, sin t/2)` up to scale.
#[inline(always)]
fn from_half(den: f64, num: f64) -> IkTrig {
    let n = den * den + num * num;
    ((den * den - num * num) / n, 2.0 * den * num / n)
}

/// The elimination for one target: the target's `R_06`, the QR of `Q`,
/// `H^T P` (rows 8.. free of `Y`) and the six equations `E = E_0 + cos t E_1 +
/// sin t E_2` (6 x 9) that make the 12 x 12 pencil `S = [E 0; 0 E]`.
pub(crate) struct IkRrSystem {
    r06: [[f64; 3]; 3],
    /// The target's point on the last axis (table units).
    o6: IkV3,
    qr: IkQr<14, 8>,
    hp: [[f64; 27]; 14],
    e: [[[f64; 9]; 6]; 3],
}

impl IkRrSystem {
    /// `E(t)` from `(cos t, sin t)`.
    #[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
    #[inline(always)]
    fn equations(&self, (ct, st): IkTrig) -> [[f64; 9]; 6] {
        let e = &self.e;
        // Plain loops: nested `array::from_fn` does not vectorise here.
        let mut out = [[0.0; 9]; 6];
        for i in 0..6 {
            for j in 0..9 {
                out[i][j] = e[0][i][j] + ct * e[1][i][j] + st * e[2][i][j];
            }
        }
        out
    }

    /// `S(t) = [E 0; 0 E]` from `(cos t, sin t)`: the six equations, then
    /// the same multiplied by `x_u` (their monomials three columns on).
    #[inline(always)]
    pub(crate) fn sigma(&self, th: IkTrig) -> [[f64; 12]; 12] {
        let e = self.equations(th);
        let mut out = [[0.0; 12]; 12];
        for (i, row) in e.iter().enumerate() {
            out[i][..9].copy_from_slice(row);
            out[6 + i][3..].copy_from_slice(row);
        }
        out
    }

    /// `det S(t)` from `(cos t, sin t)`, by the elimination of `ik_det` on
    /// the structure of `S`: its top six rows are `[E 0]` and its bottom six
    /// `[0 E]`, `E(t)` the 6 x 9 matrix of the six equations (the bottom ones
    /// multiplied by `x_u`, their monomials shifted by three columns). The
    /// first three columns are zero below the top six rows, so the first
    /// three pivots come from the top rows alone and leave the bottom rows
    /// as they are; the remaining 9 x 9 block is eliminated as usual. The
    /// same pivots in the same order as `ik_det(self.sigma(t))` (the same
    /// value to the last bit), at about half the operations.
    #[inline(always)]
    pub(crate) fn det(&self, th: IkTrig) -> f64 {
        let e = self.equations(th);
        // The top rows [E 0]: three steps of partial pivoting on E.
        let mut top = e;
        let Some(det) = ik_det_steps(&mut top, 3, 1.0) else {
            return 0.0;
        };
        // Columns 3.. of rows 3..: the top rows' remainder (zero in the last
        // three columns), then the bottom rows [0 E] without their zeros.
        let mut rest = [[0.0; 9]; 9];
        for i in 0..3 {
            rest[i][..6].copy_from_slice(&top[3 + i][3..]);
        }
        rest[3..].copy_from_slice(&e);
        ik_det_times(rest, det)
    }
}

impl IkRrSystem {
    /// The null vector of `S(t)` and `ik_null_vector`'s estimate of the
    /// second-smallest singular value, on the structure `det` uses: three
    /// steps of partial pivoting on the top rows' first three columns (the
    /// only nonzero ones there), the null vector of the remaining 9 x 9
    /// block (`ik_null_vector`, its estimate that block's), then the first
    /// three monomials by back-substitution on the pivot rows. About half the
    /// operations of `ik_null_vector` on the whole 12 x 12 matrix; the whole
    /// matrix is used where a pivot of the first three columns vanishes.
    // Out of line, as `dets`: its few calls per target cost nothing
    // measurable, its body inlined at each of them cost rustc seconds.
    #[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
    #[inline(never)]
    pub(crate) fn null_vector(&self, th: IkTrig) -> Option<([f64; 12], f64)> {
        let e = self.equations(th);
        let mut top = e;
        for k in 0..3 {
            // The pivot as `det`'s steps choose it; the pivot rows are kept.
            let p = ik_pivot_row(&top, k);
            top.swap(k, p);
            if top[k][k] == 0.0 {
                return ik_null_vector(&self.sigma(th));
            }
            let inv = 1.0 / top[k][k];
            for i in k + 1..6 {
                let f = top[i][k] * inv;
                for j in 0..9 {
                    top[i][j] -= f * top[k][j];
                }
            }
        }
        // Columns 3.. of the rows below the pivots: the top rows' remainder
        // (zero in the last three columns), then the bottom rows [0 E].
        let mut rest = [[0.0; 9]; 9];
        for i in 0..3 {
            rest[i][..6].copy_from_slice(&top[3 + i][3..]);
        }
        rest[3..].copy_from_slice(&e);
        let (y, gap) = ik_null_vector(&rest)?;
        let mut m = [0.0; 12];
        m[3..].copy_from_slice(&y);
        for k in (0..3).rev() {
            let mut acc = 0.0;
            for j in k + 1..9 {
                acc += top[k][j] * m[j];
            }
            m[k] = -acc / top[k][k];
        }
        let size = m.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        if !(size > 0.0 && size.is_finite()) {
            return None;
        }
        Some((m.map(|x| x / size), gap))
    }
}

impl IkRrSystem {
    /// `det` at two angles, the two eliminations step by step side by side:
    /// the same operations on each as `det` (the same values to the last
    /// bit), but two independent chains of dependent steps for the
    /// processor to overlap, where one elimination alone waits on each
    /// pivot's search and division.
    #[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
    #[inline(always)]
    pub(crate) fn det_pair(&self, a: IkTrig, b: IkTrig) -> (f64, f64) {
        let (ea, eb) = (self.equations(a), self.equations(b));
        let (mut ta, mut tb) = (ea, eb);
        let (mut da, mut db) = (Some(1.0), Some(1.0));
        for k in 0..3 {
            if let Some(d) = da {
                da = ik_det_step(&mut ta, k, d);
            }
            if let Some(d) = db {
                db = ik_det_step(&mut tb, k, d);
            }
        }
        let (mut ra, mut rb) = ([[0.0; 9]; 9], [[0.0; 9]; 9]);
        for i in 0..3 {
            ra[i][..6].copy_from_slice(&ta[3 + i][3..]);
            rb[i][..6].copy_from_slice(&tb[3 + i][3..]);
        }
        ra[3..].copy_from_slice(&ea);
        rb[3..].copy_from_slice(&eb);
        for k in 0..9 {
            if let Some(d) = da {
                da = ik_det_step(&mut ra, k, d);
            }
            if let Some(d) = db {
                db = ik_det_step(&mut rb, k, d);
            }
        }
        (da.unwrap_or(0.0), db.unwrap_or(0.0))
    }

    /// `det` at every angle of `th`, in pairs (`det_pair`).
    // Out of line: inlined at its calls (the 17 samples, each valley's
    // window), the unrolled eliminations made the general solver the
    // largest share of `rustc -O`'s time on a six-joint module (4.5 s of a
    // general 6R's kinematics module, 2.4 s with this and `null_vector` out
    // of line), for no fewer instructions per target (callgrind).
    #[inline(never)]
    pub(crate) fn dets<const N: usize>(&self, th: &[IkTrig; N]) -> [f64; N] {
        let mut out = [0.0; N];
        let mut m = 0;
        while m + 1 < N {
            (out[m], out[m + 1]) = self.det_pair(th[m], th[m + 1]);
            m += 2;
        }
        if m < N {
            out[m] = self.det(th[m]);
        }
        out
    }
}

/// The system for `target`, or `None` for an invalid or absurdly far one.
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
pub(crate) fn ik_rr_system<M: Math>(
    t: &IkGeneralTable,
    target: &[[f64; 4]; 4],
) -> Option<IkRrSystem> {
    if !ik_is_rigid(target) {
        return None;
    }
    let c = &t.chain;
    let (r06, p) = ik_chain_target(c, target);
    let p = p.map(|x| x / t.length);
    // A target far beyond reach would overflow the squares below.
    if !p.iter().all(|x| x.abs() < 1e100) {
        return None;
    }
    let o6 = ik_sub(p, ik_apply(&r06, c.p[6]));
    let rc = right_side(t, &r06, o6);
    // P X = Q Y, the constant of the right side moved left.
    let mut q = [[0.0; 8]; 14];
    let mut pl = t.left;
    for r in 0..14 {
        q[r].copy_from_slice(&rc[r][1..]);
        pl[r][0] -= rc[r][0];
    }
    let qr = ik_qr::<M, 14, 8>(q);
    // H^T P: rows 8.. are the six equations free of Y.
    let mut hp = pl;
    qr.apply_t_columns(&mut hp);
    // The six equations in the monomials x_u^i x_v^j (i, j <= 2) of the
    // half-angle tangents, u the multiplied joint: (1 + x^2) (1, cos, sin) =
    // (1 + x^2, 1 - x^2, 2x), so coefficients (a, b, c) on (1, cos, sin) are
    // (a + b, 2 c, a - b) on (1, x, x^2); applied to both joints' indices.
    let to_monomials = |[a, b, c]: [f64; 3]| [a + b, 2.0 * c, a - b];
    let mut s = [[[0.0; 9]; 6]; 3];
    for e in 0..6 {
        for k in 0..3 {
            let row = &hp[8 + e][9 * k..9 * k + 9];
            // Middle joint's index first: [im][il] -> [mm][il] -> [mm][ml].
            let by_middle: [[f64; 3]; 3] =
                core::array::from_fn(|il| to_monomials([row[il], row[3 + il], row[6 + il]]));
            for mm in 0..3 {
                let ml = to_monomials([by_middle[0][mm], by_middle[1][mm], by_middle[2][mm]]);
                for (l, &v) in ml.iter().enumerate() {
                    let (mu, nu) = if t.multiply_last { (l, mm) } else { (mm, l) };
                    s[k][e][3 * mu + nu] = v;
                }
            }
        }
    }
    Some(IkRrSystem {
        r06,
        o6,
        qr,
        hp,
        e: s,
    })
}

/// How well the elimination is conditioned for `target` (`None` for an
/// invalid target): `det S(t_m)` at the 17 sample angles `t_m = 2 pi m /
/// 17`, and the second-smallest pivot of `S(t)` relative to the largest at
/// the hidden angle `t` of a configuration reaching `target` (near 0: two
/// solutions share that angle, a double root). The code generator's
/// measure of a split of the loop.
pub fn ik_rr_conditioning<M: Math>(
    t: &IkGeneralTable,
    target: &[[f64; 4]; 4],
    hidden: IkTrig,
) -> Option<([f64; 17], f64)> {
    let sys = ik_rr_system::<M>(t, target)?;
    let samples = sys.dets(&core::array::from_fn::<_, 17, _>(unit17));
    let (_, gap) = ik_null_space(sys.sigma(hidden))?;
    Some((samples, gap))
}

/// Every real solution for `target` of the general six-joint arm of table
/// `t`, before the Newton polish (see the module documentation). Out of
/// reach, NaN/inf or non-rigid targets give none. No solution has a branch
/// (`IkSolutionSet::branch` is `None`): the roots of the eliminant have no
/// geometric names.
#[allow(clippy::needless_range_loop)]
// index loops over small fixed arrays
#[inline(always)]
pub fn ik_general<M: Math>(
    t: &IkGeneralTable,
    limits: &[[f64; 2]; 6],
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, IK_GENERAL_CANDIDATES> {
    let mut out = IkSolutionSet::empty();
    let Some(sys) = ik_rr_system::<M>(t, target) else {
        return out;
    };
    let c = &t.chain;
    // det S(t) at t_m = 2 pi m / 17, its Fourier coefficients c_k, k <= 8.
    // All 17 samples even where the eliminant is even (f(t_{17-m}) =
    // f(t_m)): mirrored samples make the polynomial exactly even, and a root
    // cluster at the resolution's limit (near t = 0 or pi, where a solution
    // meets its mirror image) then comes out less often than from samples
    // whose rounding differs (20,000-target runs on a CRX-type arm).
    let f: [f64; SAMPLES] = sys.dets(&core::array::from_fn(unit17));
    let big = f.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(big > 0.0 && big.is_finite()) {
        return out;
    }
    let mut top = 0;
    for m in 0..SAMPLES {
        if f[m].abs() > f[top].abs() {
            top = m;
        }
    }
    // t = t_c + phi with t_c = t_top - pi: phi = pi (x infinite) falls on
    // the largest sample, so the polynomial's leading coefficient is
    // f[top], never small, and no root is near infinity.
    let (cc, sc) = unit17(top);
    let centre = (-cc, -sc);
    let mut poly = [0.0; 17];
    for k in 0..9 {
        // c_k = (1/17) sum f_m e^{-i k t_m}; z_k = c_k e^{i k t_c} (doubled
        // for k > 0: f = Re sum z_k e^{i k phi}).
        let (mut re, mut imag) = (0.0, 0.0);
        for m in 0..SAMPLES {
            let (cm, sm) = unit17(k * m);
            re += f[m] * cm;
            imag -= f[m] * sm;
        }
        let w = if k == 0 { 1.0 } else { 2.0 } / SAMPLES as f64;
        let (ek, sk) = unit17(k * top);
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let (zr, zi) = ik_cmul((re * w, imag * w), (sign * ek, sign * sk));
        for d in 0..17 {
            poly[d] += zr * HALF_ANGLE.0[k][d] - zi * HALF_ANGLE.1[k][d];
        }
    }
    // No root lies within 0.045 rad of the largest sample (Bernstein: |f'| is
    // at most 8 times f's largest value, itself at most 2.8 times the largest
    // sample, the Lebesgue constant of 17 points): |x| < cot(0.0225) < 64.
    let global = ik_real_roots_line::<M, _>(&poly);
    let at = |x: f64| {
        let d = 1.0 / (1.0 + x * x);
        ik_cmul(centre, ((1.0 - x * x) * d, 2.0 * x * d))
    };
    // A valley: a sample far below the largest, at the bottom of its
    // neighbours. Roots clustered there (symmetric poses of an arm with
    // symmetries, as a CRX-type wrist's) are below the transform's
    // resolution. Around the valley's sample, det S (1 + y^2)^8 is exactly a
    // polynomial of degree 16 in y = tan((t - t_m) / 2); from 17 samples at
    // Chebyshev nodes of |y| <= tan(pi / 17) it is found accurate relative to
    // the window's own size, and the window's roots come from it instead.
    let mut xs = [0.0; IK_GENERAL_CANDIDATES];
    let mut nx = 0;
    let (valleys, nv) = valley_windows(&f, big, t.even);
    // With an even eliminant the windows lie on one half of the circle and
    // their roots are mirrored (t -> -t); `centres` lists the windows' own
    // angles and their mirrors, each the centre of a window's worth of roots.
    let mut centres = [(1.0, 0.0); 2 * MAX_VALLEYS];
    let mut nc = 0;
    for &m in &valleys[..nv] {
        centres[nc] = unit17(m);
        nc += 1;
        if t.even && m != 0 {
            centres[nc] = unit17(SAMPLES - m);
            nc += 1;
        }
    }
    let in_window = |th: IkTrig, (cm, sm): IkTrig| th.0 * cm + th.1 * sm > COS_STEP;
    // With the arm's mirror symmetry the roots of the half sin t >= 0 are
    // enough (each solution's mirror image has the hidden angle -t), with a
    // margin of `MIRROR_MARGIN` below it, where a root and its mirror image
    // are close and either may be the one found.
    let kept_half = |th: IkTrig| t.mirror.is_none() || th.1 >= -MIRROR_MARGIN;
    // The angle t_m + 2 atan(y), and x (the global variable) of an angle.
    let window_angle = |m: usize, y: f64| {
        let d = 1.0 / (1.0 + y * y);
        ik_cmul(unit17(m), ((1.0 - y * y) * d, 2.0 * y * d))
    };
    let global_x = |th: IkTrig| {
        let (cp, sp) = ik_cmul(th, (centre.0, -centre.1));
        sp / (1.0 + cp)
    };
    // The global roots outside the valleys' windows (|t - t_m| < 2 pi / 17),
    // and with an even eliminant their mirrors too: a cluster of roots
    // below the transform's resolution (four within 1e-3 rad of t = pi,
    // det S there 1e-17 of its largest sample, none a valley's) may come out
    // on one side only, its mirror image lost.
    let mirror_roots = t.even && t.mirror.is_none();
    for &x in global.as_slice() {
        if x.abs() >= 64.0 {
            continue;
        }
        let th = at(x);
        if !kept_half(th) || centres[..nc].iter().any(|&c| in_window(th, c)) {
            continue;
        }
        if nx < xs.len() {
            xs[nx] = x;
            nx += 1;
        }
        if mirror_roots {
            // A root at 0 or pi is its own mirror image.
            let (mx, mth) = (global_x((th.0, -th.1)), (th.0, -th.1));
            let own = (mx - x).abs() <= 1e-12 * (1.0 + x.abs());
            let inside = centres[..nc].iter().any(|&c| in_window(mth, c));
            if mx.abs() < 64.0 && !own && !inside && nx < xs.len() {
                xs[nx] = mx;
                nx += 1;
            }
        }
    }
    for &m in &valleys[..nv] {
        let angles: [IkTrig; 17] = core::array::from_fn(|j| {
            let y = WINDOW_TAN * NODES[j];
            let d = 1.0 / (1.0 + y * y);
            ik_cmul(unit17(m), ((1.0 - y * y) * d, 2.0 * y * d))
        });
        let mut g = sys.dets(&angles);
        for j in 0..17 {
            // (1 + y^2)^8 det S.
            let y = WINDOW_TAN * NODES[j];
            let w2 = (1.0 + y * y) * (1.0 + y * y);
            g[j] *= (w2 * w2) * (w2 * w2);
        }
        // Chebyshev coefficients of the interpolant in v = y / tan(pi / 17),
        // then its monomials.
        let mut mono = [0.0; 17];
        for k in 0..17 {
            let mut a = 0.0;
            for j in 0..17 {
                a += g[j] * CHEBYSHEV_AT_NODES[k][j];
            }
            a *= if k == 0 { 1.0 } else { 2.0 } / 17.0;
            for d in 0..17 {
                mono[d] += a * CHEBYSHEV[k][d];
            }
        }
        for &v in ik_real_roots_unit::<M, _>(&mono, true).as_slice() {
            let th = window_angle(m, WINDOW_TAN * v);
            if !kept_half(th) {
                continue;
            }
            if nx < xs.len() {
                xs[nx] = global_x(th);
                nx += 1;
            }
            // The mirrored root, unless a window re-fitted itself holds it
            // (an overlapping window's mirror may give it again: the
            // candidates' check against those taken drops the repeat).
            let mirrored = (th.0, -th.1);
            let fitted = valleys[..nv]
                .iter()
                .any(|&w| in_window(mirrored, unit17(w)));
            if mirror_roots && m != 0 && nx < xs.len() && !fitted {
                xs[nx] = global_x(mirrored);
                nx += 1;
            }
        }
    }
    // Candidates off the target (a spurious vector of a near-double root)
    // or repeating one already taken are left out before the polish.
    let mut taken = [[0.0; 6]; IK_GENERAL_CANDIDATES];
    let mut nt = 0;
    for &x0 in &xs[..nx] {
        let th = at(ik_rr_refine(&sys, &at, &poly, big, x0));
        let (vectors, count) = ik_rr_monomials::<M>(&sys, th);
        for v in &vectors[..count] {
            let Some(ang) = ik_rr_back_substitute::<M>(t, &sys, th, v) else {
                continue;
            };
            if ik_rr_residual(c, &sys.r06, sys.o6, &ang) > 1e-2 {
                continue;
            }
            let mut angles = IkAngles::new();
            for &(cq, sq) in &ang {
                angles.add(sq, cq);
            }
            let atan = angles.solve::<M>();
            let q: [f64; 6] = core::array::from_fn(|j| atan[j]);
            if ik_near(&taken[..nt], &q, IK_REPEAT, &[true; 6]) || nt == IK_GENERAL_CANDIDATES {
                continue;
            }
            taken[nt] = q;
            nt += 1;
            out.push_chain(q, c.reversed, None, limits, None, IK_SAME);
        }
    }
    // The mirror images of the candidates, the same poses, after every root
    // has had its candidates (a cluster's images must not crowd out a root
    // of its own); repeats left out as above.
    if let Some(map) = &t.mirror {
        // The candidates of the roots (the images added after them are not
        // mirrored again).
        let roots = nt;
        for k in 0..roots {
            let image = mirror_image(map, &taken[k], false);
            if nt < IK_GENERAL_CANDIDATES && !ik_near(&taken[..nt], &image, IK_REPEAT, &[true; 6]) {
                taken[nt] = image;
                nt += 1;
                out.push_chain(image, c.reversed, None, limits, None, IK_SAME);
            }
        }
    }
    out
}

/// Candidates closer than this (rad, every joint) to one taken repeat it
/// and are left out before the polish.
const IK_REPEAT: f64 = 1e-6;

/// A mirror image closer than this (rad, every joint) to a solution is that
/// solution.
const IK_IMAGE_SAME: f64 = 1e-6;

/// `q`'s mirror image under `map` (`IkGeneralTable::mirror`, chain order),
/// angles in `[-pi, pi]`; `q` in the robot's order where `reversed` (the
/// chain's joint j is then the robot's joint 5 - j).
#[inline(always)]
fn mirror_image(map: &[[f64; 2]; 6], q: &[f64; 6], reversed: bool) -> [f64; 6] {
    core::array::from_fn(|i| {
        let [sign, offset] = map[if reversed { 5 - i } else { i }];
        ik_wrap(sign * q[i] + offset, f64::NEG_INFINITY, f64::INFINITY)
    })
}

/// Every solution of the general arm of table `t` from `ik_general`'s
/// candidates `raw`: each polished by Newton's method on `fk` and
/// `fk_jacobian` (`ik_polish_to`), and where the arm has a mirror symmetry
/// (`IkGeneralTable::mirror`) the image of every solution not held already
/// polished and added too (the map's offsets hold to the generator's solver
/// accuracy). That completes a set whose candidates ran out before every
/// image had its place, or whose root on one side of a cluster was lost.
pub fn ik_general_polish<const MI: usize, const MO: usize>(
    fk: impl Fn(&[f64; 6]) -> [[f64; 4]; 4],
    fk_jacobian: impl Fn(&[f64; 6]) -> ([[f64; 4]; 4], [[f64; 6]; 6]),
    limits: &[[f64; 2]; 6],
    prismatic: &[bool; 6],
    t: &IkGeneralTable,
    raw: &IkSolutionSet<6, MI>,
    target: &[[f64; 4]; 4],
) -> IkSolutionSet<6, MO> {
    let mut out: IkSolutionSet<6, MO> =
        ik_polish_to(&fk, &fk_jacobian, limits, prismatic, raw, target);
    let Some(map) = &t.mirror else {
        return out;
    };
    let mut images: IkSolutionSet<6, MO> = IkSolutionSet::empty();
    for q in out.as_slice() {
        let image = mirror_image(map, q, t.chain.reversed);
        // An image within `IK_IMAGE_SAME` of a solution held is that one
        // (near a singular configuration, where the polish stops anywhere
        // within its tolerance, the two polished would differ by 1e-8).
        if !out.contains_near(&image, IK_IMAGE_SAME) {
            images.push_unless_near(image, None, 0.0, true, IK_IMAGE_SAME);
        }
    }
    let polished: IkSolutionSet<6, MO> =
        ik_polish_to(fk, fk_jacobian, limits, prismatic, &images, target);
    for k in 0..polished.len() {
        out.push_unless_near(
            polished.as_slice()[k],
            None,
            0.0,
            polished.is_within_limits(k),
            IK_IMAGE_SAME,
        );
    }
    out
}

/// The root `x0` of the polynomial refined on `det S` itself. The
/// polynomial's roots are as good as its coefficients, whose absolute error
/// (the transform's, ~1e-16 of `big`, the largest sample) is large where det
/// S is small over a stretch; det S is accurate to its relative rounding near a
/// simple root. Where the polynomial is steep at the root (its slope in `t`
/// above 1e-6 `big`) the root is already within ~1e-9 rad and is kept: the
/// polish on the exact arm finishes it for less than an evaluation of det S
/// costs. Else a Newton step with the polynomial's slope (`det S = p(x) /
/// (1 + x^2)^8`, so `p'(x) / (1 + x^2)^8` at a root) is usually the last;
/// else secant steps follow. A step that would leave the root's
/// neighbourhood (a double root, a root of the noise) is not taken.
#[inline(always)]
fn ik_rr_refine(
    sys: &IkRrSystem,
    at: &impl Fn(f64) -> IkTrig,
    poly: &[f64; 17],
    big: f64,
    x0: f64,
) -> f64 {
    let det = |x: f64| sys.det(at(x));
    let far = |x: f64| (x - x0).abs().is_nan() || (x - x0).abs() > 1e-3 * (1.0 + x0.abs());
    let mut slope = 0.0;
    for d in (1..17).rev() {
        slope = slope * x0 + d as f64 * poly[d];
    }
    let w2 = (1.0 + x0 * x0) * (1.0 + x0 * x0);
    slope /= (w2 * w2) * (w2 * w2);
    // d det / dt = (d det / dx) (1 + x^2) / 2.
    if (slope * (1.0 + x0 * x0)).abs() > 2e-6 * big {
        return x0;
    }
    let f0 = det(x0);
    let x1 = x0 - f0 / slope;
    if far(x1) || f0 == 0.0 {
        return x0;
    }
    if (x1 - x0).abs() <= 1e-12 * (1.0 + x0.abs()) {
        return x1;
    }
    let (mut a, mut b) = (x0, x1);
    let (mut fa, mut fb) = (f0, det(x1));
    let mut x = x1;
    for _ in 0..6 {
        if fb == fa || fb == 0.0 {
            break;
        }
        let next = b - fb * (b - a) / (fb - fa);
        if far(next) {
            break;
        }
        (a, fa) = (b, fb);
        b = next;
        x = next;
        if (b - a).abs() <= 1e-14 * (1.0 + b.abs()) {
            break;
        }
        fb = det(b);
    }
    x
}

/// The monomial vectors `m[3 i + j] = x_u^i x_v^j` in the null space of
/// `S(t)` at a root: one at a simple root; two at a double one (two
/// solutions sharing the hidden angle, which an arm's symmetry can make the
/// rule: a CRX-type wrist's pairs share joints 2 and 3). A double root shows
/// as a second pivot of `S` near zero (then the rank-one null vector is
/// returned as well, for a close pair of simple roots); its two-dimensional
/// null space
/// `N = [n1 n2]` holds the two monomial vectors, found by their shift
/// structure (`m(i+1, j) = x_u m(i, j)`, and likewise in `j`): the 2x2
/// pencil `(Lo N)^T (Hi N) - x (Lo N)^T (Lo N)` has them as eigenvectors.
/// The shift in `u` is used unless the two share `x_u` too; then the one in
/// `v`.
#[inline(always)]
fn ik_rr_monomials<M: Math>(sys: &IkRrSystem, th: IkTrig) -> ([[f64; 12]; 3], usize) {
    // The quick null vector first; complete pivoting only where a second
    // singular value may be small.
    let Some((quick, estimate)) = sys.null_vector(th) else {
        return ([[0.0; 12]; 3], 0);
    };
    if estimate > 1e-4 {
        return ([quick; 3], 1);
    }
    let Some((basis, gap)) = ik_null_space(sys.sigma(th)) else {
        return ([quick; 3], 1);
    };
    if gap > 1e-5 {
        return ([basis[0]; 3], 1);
    }
    // Shift pairs (lo, hi) of monomial indices, in u then in v.
    let pairs_u = |k: usize| (3 * (k / 3) + k % 3, 3 * (k / 3 + 1) + k % 3);
    let pairs_v = |k: usize| (3 * (k / 2) + k % 2, 3 * (k / 2) + k % 2 + 1);
    let mut best: Option<([[f64; 12]; 2], f64)> = None;
    for (shift, count) in [(0usize, 9usize), (1, 8)] {
        // Normal equations of Hi N c = x Lo N c: A = (Lo N)^T (Lo N), B = (Lo N)^T (Hi N).
        let (mut a, mut b) = ([[0.0; 2]; 2], [[0.0; 2]; 2]);
        for k in 0..count {
            let (lo, hi) = if shift == 0 { pairs_u(k) } else { pairs_v(k) };
            for r in 0..2 {
                for c in 0..2 {
                    a[r][c] += basis[r][lo] * basis[c][lo];
                    b[r][c] += basis[r][lo] * basis[c][hi];
                }
            }
        }
        // det(B - x A) = 0: a quadratic in x.
        let qa = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        let qb = -(b[0][0] * a[1][1] + a[0][0] * b[1][1] - b[0][1] * a[1][0] - a[0][1] * b[1][0]);
        let qc = b[0][0] * b[1][1] - b[0][1] * b[1][0];
        let disc = qb * qb - 4.0 * qa * qc;
        if !(disc > 0.0 && qa != 0.0) {
            continue;
        }
        let root = M::sqrt((qb * qb).max((4.0 * qa * qc).abs()));
        let sq = M::sqrt(disc);
        // Well separated eigenvalues only (relative to their size).
        let separation = sq / root.max(f64::MIN_POSITIVE);
        let xs = [(-qb - sq) / (2.0 * qa), (-qb + sq) / (2.0 * qa)];
        let mut vectors = [[0.0; 12]; 2];
        for (v, &x) in vectors.iter_mut().zip(&xs) {
            // (B - x A) c = 0: c from the row of larger size.
            let m = [
                [b[0][0] - x * a[0][0], b[0][1] - x * a[0][1]],
                [b[1][0] - x * a[1][0], b[1][1] - x * a[1][1]],
            ];
            let row = if m[0][0].abs() + m[0][1].abs() >= m[1][0].abs() + m[1][1].abs() {
                m[0]
            } else {
                m[1]
            };
            let c = [row[1], -row[0]];
            for i in 0..12 {
                v[i] = c[0] * basis[0][i] + c[1] * basis[1][i];
            }
        }
        if best.as_ref().is_none_or(|(_, sep)| separation > *sep) {
            best = Some((vectors, separation));
        }
    }
    // The rank-one null vector too: a close pair of simple roots may pass
    // for a double one.
    match best {
        Some((vectors, separation)) if separation > 1e-6 => ([basis[0], vectors[0], vectors[1]], 3),
        _ => ([basis[0]; 3], 1),
    }
}

/// The six angles (chain order, as (cos, sin) pairs) from the hidden angle `th` and the
/// monomial vector `v`: the middle and last joints from the best-scaled
/// ratios of `v`, joints `a` and `b` from the least-squares `U Y = (H^T P
/// X)[..8]`, the remaining joint by subproblem 1.
#[allow(clippy::needless_range_loop)] // index loops over small fixed arrays
#[inline(always)]
fn ik_rr_back_substitute<M: Math>(
    t: &IkGeneralTable,
    sys: &IkRrSystem,
    th: IkTrig,
    v: &[f64; 12],
) -> Option<[IkTrig; 6]> {
    let c = &t.chain;
    // v[3 i + j] ~ x_u^i x_v^j: each angle from the best-scaled ratio.
    let (mut du, mut nu, mut dv, mut nv) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in 0..4 {
        for j in 0..3 {
            if i < 3 && v[3 * i + j].abs() + v[3 * i + j + 3].abs() > du.abs() + nu.abs() {
                (du, nu) = (v[3 * i + j], v[3 * i + j + 3]);
            }
            if j < 2 && v[3 * i + j].abs() + v[3 * i + j + 1].abs() > dv.abs() + nv.abs() {
                (dv, nv) = (v[3 * i + j], v[3 * i + j + 1]);
            }
        }
    }
    let (tu, tv) = (from_half(du, nu), from_half(dv, nv));
    let (tm, tl) = if t.multiply_last { (tv, tu) } else { (tu, tv) };
    // Y from U Y = (H^T P X)[..8].
    let fh = [1.0, th.0, th.1];
    let fm = [1.0, tm.0, tm.1];
    let fl = [1.0, tl.0, tl.1];
    let mut rhs = [0.0; 8];
    for r in 0..8 {
        let mut acc = 0.0;
        for k in 0..3 {
            for im in 0..3 {
                for il in 0..3 {
                    acc += sys.hp[r][9 * k + 3 * im + il] * fh[k] * fm[im] * fl[il];
                }
            }
        }
        rhs[r] = acc;
    }
    let y = sys.qr.solve_upper(&rhs)?;
    // Y[3 i + j - 1] ~ f_i(t_a) f_j(t_b).
    let (ja, jb, rem) = if t.hidden == 2 { (0, 1, 5) } else { (0, 5, 4) };
    let mut ang = [(1.0, 0.0); 6];
    ang[ja] = ik_unit::<M>(y[2], y[5]);
    ang[jb] = ik_unit::<M>(y[0], y[1]);
    ang[t.hidden] = th;
    ang[t.hidden + 1] = tm;
    ang[t.hidden + 2] = tl;
    // The remaining joint: R_rem n = (R_1 .. R_(rem-1))^T R06 (R_(rem+1) .. R_6)^T n,
    // n a unit vector normal to its axis.
    let hr = c.h[rem];
    let e = if hr[0].abs() <= hr[1].abs() && hr[0].abs() <= hr[2].abs() {
        [1.0, 0.0, 0.0]
    } else if hr[1].abs() <= hr[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let n = ik_cross(hr, e);
    let mut w = n;
    for j in rem + 1..6 {
        w = ik_rot_t(c.h[j], ang[j], w);
    }
    w = ik_apply(&sys.r06, w);
    for j in 0..rem {
        w = ik_rot_t(c.h[j], ang[j], w);
    }
    let (cr, sr) = ik_sp1_scaled(hr, n, w);
    ang[rem] = ik_unit::<M>(cr, sr);
    Some(ang)
}

/// How far the chain at angles `ang` is from the target: the largest of the
/// distance of the last axis' point from `o6` (in the table's units) and of
/// the motion of two unit vectors from their places under `R_06`.
#[inline(always)]
fn ik_rr_residual(c: &IkChain, r06: &[[f64; 3]; 3], o6: IkV3, ang: &[IkTrig; 6]) -> f64 {
    let mut p = c.p[5];
    let (mut x, mut y) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
    for j in (0..6).rev() {
        (x, y) = (ik_rot(c.h[j], ang[j], x), ik_rot(c.h[j], ang[j], y));
        if j < 5 {
            p = ik_rot(c.h[j], ang[j], p);
            p = core::array::from_fn(|i| p[i] + c.p[j][i]);
        }
    }
    let (ax, ay) = (
        ik_apply(r06, [1.0, 0.0, 0.0]),
        ik_apply(r06, [0.0, 1.0, 0.0]),
    );
    let mut worst = 0.0f64;
    for i in 0..3 {
        worst = worst
            .max((p[i] - o6[i]).abs())
            .max((x[i] - ax[i]).abs())
            .max((y[i] - ay[i]).abs());
    }
    if worst.is_nan() { f64::INFINITY } else { worst }
}
