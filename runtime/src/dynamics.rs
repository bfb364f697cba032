//! Reference rigid-body dynamics of a [`DhChain`]: plain numerical recursive
//! Newton-Euler, composite-rigid-body mass matrix, exact mass-matrix
//! derivatives and the Christoffel-symbol Coriolis matrix.
//!
//! Like [`crate::reference`] this is deliberately unspecialised: it is the
//! baseline that generated dynamics are checked against.
//!
//! # Conventions (see the robot description contract)
//!
//! - Body i is the rigid body moved by joint i and carries DH frame i (the
//!   frame at the end of row i, `chain.link_frames(q)[i]`), in both
//!   conventions. Joint i moves about (standard DH) or along z of frame i-1,
//!   or (modified DH) z of frame i; frame -1 is the base.
//! - The inertial parameters of joint i are
//!   `[XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M, IA, FV, FC]`: the inertia tensor
//!   about the origin of frame i in the axes of frame i (tensor elements, so
//!   `XY = -∫ x y dm`), the first moments `m * com` in frame i, the mass, the
//!   actuator inertia reflected to the joint, and the viscous and Coulomb
//!   friction coefficients.
//! - `tau = D(q) qdd + C(q, qd) qd + G(q) + F(qd)`, where `D` includes the
//!   actuator inertias on its diagonal, `C` is the Christoffel-symbol Coriolis
//!   matrix (so `dD/dt - 2C` is skew-symmetric), `G` the gravity torques for a
//!   gravity vector given in the base frame, and
//!   `F_i = FV_i qd_i + FC_i sign(qd_i)` with `sign(0) = 0`.
//!
//! Everything is `no_std`, allocation-free and panic-free for finite input.

use nalgebra::{Matrix3, Matrix4, SMatrix, SVector, Vector3};

use crate::reference::DhChain;

pub use dhgen_kernels::params::PARAMS_PER_JOINT;
use dhgen_kernels::params::{FC, FV, IA, M, MX, MY, MZ, XX, XY, XZ, YY, YZ, ZZ};

/// `(inertia tensor about the frame origin, first moment, mass)` of one block.
fn body_parts(p: &[f64; PARAMS_PER_JOINT]) -> (Matrix3<f64>, Vector3<f64>, f64) {
    let i = Matrix3::new(
        p[XX], p[XY], p[XZ], p[XY], p[YY], p[YZ], p[XZ], p[YZ], p[ZZ],
    );
    (i, Vector3::new(p[MX], p[MY], p[MZ]), p[M])
}

/// The sign with `sign(0) = 0` and `sign(NaN) = NaN` (as the generated code).
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x * 0.0
    }
}

fn rotation(t: &Matrix4<f64>) -> Matrix3<f64> {
    t.fixed_view::<3, 3>(0, 0).into_owned()
}

fn translation(t: &Matrix4<f64>) -> Vector3<f64> {
    t.fixed_view::<3, 1>(0, 3).into_owned()
}

/// Recursive Newton-Euler for the rigid bodies only (no actuator inertia, no
/// friction), Craig, *Introduction to Robotics*, 3rd ed., eqs. 6.45-6.53
/// (outward: 6.45-6.50, inward: 6.51-6.53) for modified DH; for standard DH
/// the Luh-Walker-Paul form (Luh, Walker & Paul 1980) with the joint axis z of
/// frame i-1 and the joint moment taken about the origin of frame i-1. All
/// quantities are expressed in the frame of their body; the body's Newton and
/// Euler equations are written about the frame origin (not the centre of
/// mass), which keeps them linear in the parameters:
/// `F = m a + wd x h + w x (w x h)`, `N = I wd + w x (I w) + h x a`.
fn rnea<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
    params: &[[f64; PARAMS_PER_JOINT]; N],
    g: &Vector3<f64>,
) -> SVector<f64, N> {
    let tf: [Matrix4<f64>; N] = core::array::from_fn(|i| chain.joint_transform(i, q[i]));
    let ez = Vector3::z();
    // Joint axis of joint i, in frame i.
    let mut axis = [Vector3::zeros(); N];
    // Net force and moment (about the frame origin) on each body, frame i.
    let mut f_body = [Vector3::zeros(); N];
    let mut n_body = [Vector3::zeros(); N];

    // Outward recursion. Gravity enters as an upward acceleration of the base.
    let mut w = Vector3::zeros();
    let mut wd = Vector3::zeros();
    let mut a = -g;
    for i in 0..N {
        let rt = rotation(&tf[i]).transpose();
        let p = translation(&tf[i]);
        let z = if chain.modified { ez } else { rt * ez };
        axis[i] = z;
        let w_prev = rt * w;
        // Acceleration of the point of body i-1 at the origin of frame i (Craig 6.47).
        let transported = || rt * (a + wd.cross(&p) + w.cross(&w.cross(&p)));
        let (wi, wdi, ai) = if chain.prismatic[i] {
            // The prismatic forms of Craig 6.45-6.47 (Craig sec. 6.5).
            let wi = w_prev;
            let ai = transported() + 2.0 * qd[i] * wi.cross(&z) + qdd[i] * z;
            (wi, rt * wd, ai)
        } else {
            // Craig 6.45-6.46.
            let wi = w_prev + qd[i] * z;
            let wdi = rt * wd + qd[i] * w_prev.cross(&z) + qdd[i] * z;
            let ai = if chain.modified {
                // The origin of frame i is on the axis of joint i.
                transported()
            } else {
                // The origin of frame i-1 is on the axis of joint i and moves
                // with both bodies; transport along body i (Luh-Walker-Paul).
                let r = rt * p;
                rt * a + wdi.cross(&r) + wi.cross(&wi.cross(&r))
            };
            (wi, wdi, ai)
        };
        let (inertia, h, m) = body_parts(&params[i]);
        // Newton and Euler about the frame origin (Craig 6.48-6.50 moved from
        // the centre of mass to the origin).
        f_body[i] = m * ai + wdi.cross(&h) + wi.cross(&wi.cross(&h));
        n_body[i] = inertia * wdi + wi.cross(&(inertia * wi)) + h.cross(&ai);
        w = wi;
        wd = wdi;
        a = ai;
    }

    // Inward recursion (Craig 6.51-6.53): f, n = force and moment about the
    // origin of frame i that body i-1 exerts on body i, in frame i.
    let mut tau = SVector::<f64, N>::zeros();
    let mut f = Vector3::zeros();
    let mut n = Vector3::zeros();
    for i in (0..N).rev() {
        let (fc, nc) = if i + 1 < N {
            let r = rotation(&tf[i + 1]);
            let p = translation(&tf[i + 1]);
            let rf = r * f;
            (rf, r * n + p.cross(&rf))
        } else {
            (Vector3::zeros(), Vector3::zeros())
        };
        f = f_body[i] + fc;
        n = n_body[i] + nc;
        let z = axis[i];
        tau[i] = if chain.prismatic[i] {
            f.dot(&z)
        } else if chain.modified {
            n.dot(&z)
        } else {
            // Moment about the origin of frame i-1, which is on the axis.
            let r = rotation(&tf[i]).transpose() * translation(&tf[i]);
            (n + r.cross(&f)).dot(&z)
        };
    }
    tau
}

/// Inverse dynamics by the recursive Newton-Euler algorithm:
/// `tau = D(q) qdd + C(q, qd) qd + G(q) + F(qd)`.
///
/// The rigid-body part follows Craig, *Introduction to Robotics*, eqs.
/// 6.45-6.53, for modified DH and the Luh-Walker-Paul (1980) form for standard
/// DH, revolute and prismatic joints, with gravity `g` (base frame, m/s^2,
/// e.g. `[0, 0, -9.81]`) entered as an acceleration `-g` of the base. The
/// actuator inertias add `IA_i * qdd_i` and the friction
/// `FV_i qd_i + FC_i sign(qd_i)` (see [`friction_torques`]).
pub fn inverse_dynamics<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
    params: &[[f64; PARAMS_PER_JOINT]; N],
    g: &Vector3<f64>,
) -> SVector<f64, N> {
    let mut tau = rnea(chain, q, qd, qdd, params, g);
    for i in 0..N {
        tau[i] += params[i][IA] * qdd[i];
    }
    tau + friction_torques(qd, params)
}

/// The gravity torques `G(q)`: inverse dynamics at rest, without friction,
/// for gravity `g` in the base frame. `G = dV/dq` for the potential energy
/// `V = -sum_i m_i g . c_i`.
pub fn gravity_torques<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    params: &[[f64; PARAMS_PER_JOINT]; N],
    g: &Vector3<f64>,
) -> SVector<f64, N> {
    let zero = SVector::<f64, N>::zeros();
    rnea(chain, q, &zero, &zero, params, g)
}

/// The friction torques `F_i = FV_i qd_i + FC_i sign(qd_i)`, `sign(0) = 0`.
pub fn friction_torques<const N: usize>(
    qd: &SVector<f64, N>,
    params: &[[f64; PARAMS_PER_JOINT]; N],
) -> SVector<f64, N> {
    SVector::<f64, N>::from_fn(|i, _| params[i][FV] * qd[i] + params[i][FC] * sign(qd[i]))
}

/// A spatial vector (Featherstone), world coordinates, about the world origin:
/// a motion `(angular velocity, velocity of the point at the origin)` or a
/// force `(moment about the origin, force)`.
#[derive(Clone, Copy)]
struct Spatial {
    ang: Vector3<f64>,
    lin: Vector3<f64>,
}

impl Spatial {
    fn dot(&self, o: &Spatial) -> f64 {
        self.ang.dot(&o.ang) + self.lin.dot(&o.lin)
    }

    /// Motion cross motion, `self x m` (Featherstone, RBDA ch. 2).
    fn crm(&self, m: &Spatial) -> Spatial {
        Spatial {
            ang: self.ang.cross(&m.ang),
            lin: self.ang.cross(&m.lin) + self.lin.cross(&m.ang),
        }
    }

    /// Motion cross force, `self x* f` (Featherstone, RBDA ch. 2).
    fn crf(&self, f: &Spatial) -> Spatial {
        Spatial {
            ang: self.ang.cross(&f.ang) + self.lin.cross(&f.lin),
            lin: self.ang.cross(&f.lin),
        }
    }
}

/// A spatial inertia about the world origin, world axes: mass, first moment
/// `m c` and rotational inertia about the origin.
#[derive(Clone, Copy)]
struct SpatialInertia {
    m: f64,
    h: Vector3<f64>,
    i: Matrix3<f64>,
}

impl SpatialInertia {
    /// The momentum `I v` of a motion `v` (Featherstone, RBDA ch. 2).
    fn apply(&self, v: &Spatial) -> Spatial {
        Spatial {
            ang: self.i * v.ang + self.h.cross(&v.lin),
            lin: self.m * v.lin + v.ang.cross(&self.h),
        }
    }

    /// `(dI/dq_k) v` for an inertia that moves with joint motion `s`:
    /// `dI = s x* I - I s x` (Featherstone, RBDA ch. 2).
    fn moved_apply(&self, s: &Spatial, v: &Spatial) -> Spatial {
        let a = s.crf(&self.apply(v));
        let b = self.apply(&s.crm(v));
        Spatial {
            ang: a.ang - b.ang,
            lin: a.lin - b.lin,
        }
    }

    fn add(&self, o: &SpatialInertia) -> SpatialInertia {
        SpatialInertia {
            m: self.m + o.m,
            h: self.h + o.h,
            i: self.i + o.i,
        }
    }
}

/// The joint motion axes `S_j` and the composite inertias `Ic_i` (bodies i..N)
/// in world coordinates about the world origin.
fn world_quantities<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    params: &[[f64; PARAMS_PER_JOINT]; N],
) -> ([Spatial; N], [SpatialInertia; N]) {
    let frames = chain.link_frames(q);
    let s: [Spatial; N] = core::array::from_fn(|j| {
        // Joint j moves about z of frame j-1 (standard) or frame j (modified).
        let f = if chain.modified {
            frames[j]
        } else if j == 0 {
            Matrix4::identity()
        } else {
            frames[j - 1]
        };
        let z = f.fixed_view::<3, 1>(0, 2).into_owned();
        if chain.prismatic[j] {
            Spatial {
                ang: Vector3::zeros(),
                lin: z,
            }
        } else {
            let o = translation(&f);
            Spatial {
                ang: z,
                lin: o.cross(&z),
            }
        }
    });
    let body = |l: usize| {
        let r = rotation(&frames[l]);
        let p = translation(&frames[l]);
        let (inertia, h, m) = body_parts(&params[l]);
        let hw = r * h;
        let px = p.cross_matrix();
        let hx = hw.cross_matrix();
        // Parallel axis from the frame origin p to the world origin:
        // I_O = I_p - m [p]x[p]x - [p]x[h]x - [h]x[p]x.
        SpatialInertia {
            m,
            h: m * p + hw,
            i: r * inertia * r.transpose() - m * px * px - px * hx - hx * px,
        }
    };
    let mut ic: [SpatialInertia; N] = core::array::from_fn(body);
    for i in (0..N.saturating_sub(1)).rev() {
        ic[i] = ic[i].add(&ic[i + 1]);
    }
    (s, ic)
}

/// The joint-space mass matrix `D(q)` by the composite-rigid-body algorithm
/// (Featherstone, *Rigid Body Dynamics Algorithms*, 2008, sec. 6.2, in world
/// coordinates): `D_ij = S_i . (Ic_i S_j)` for `i >= j`, where `S_j` is joint
/// j's motion axis and `Ic_i` the composite inertia of bodies i..N, plus the
/// actuator inertia `IA_i` on the diagonal. Symmetric by construction.
pub fn mass_matrix<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    params: &[[f64; PARAMS_PER_JOINT]; N],
) -> SMatrix<f64, N, N> {
    let (s, ic) = world_quantities(chain, q, params);
    let mut d = SMatrix::<f64, N, N>::zeros();
    for i in 0..N {
        for j in 0..=i {
            let v = s[i].dot(&ic[i].apply(&s[j]));
            d[(i, j)] = v;
            d[(j, i)] = v;
        }
        d[(i, i)] += params[i][IA];
    }
    d
}

/// The exact partial derivatives `dD/dq_k` of the mass matrix, element `k` of
/// the result being `dD/dq_k` (symmetric by construction).
///
/// Differentiates the CRBA expression `D_ij = S_i . (Ic_i S_j)` (`i >= j`)
/// analytically: a joint axis is fixed in the body before it, so
/// `dS_j/dq_k = S_k x S_j` for `k <= j` (zero otherwise; for `k = j` the
/// product vanishes too), and a body inertia moves with every joint up to its
/// own, so `dIc_i/dq_k = S_k x* Ic_m - Ic_m S_k x` with `m = max(i, k)`
/// (Featherstone, RBDA ch. 2). The actuator inertias are
/// constant and drop out.
pub fn mass_matrix_derivatives<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    params: &[[f64; PARAMS_PER_JOINT]; N],
) -> [SMatrix<f64, N, N>; N] {
    let (s, ic) = world_quantities(chain, q, params);
    let mut out = [SMatrix::<f64, N, N>::zeros(); N];
    for (k, dk) in out.iter_mut().enumerate() {
        let sk = s[k];
        for i in 0..N {
            let m = i.max(k);
            let dsi = if k < i { Some(sk.crm(&s[i])) } else { None };
            for j in 0..=i {
                let mut v = s[i].dot(&ic[m].moved_apply(&sk, &s[j]));
                if let Some(dsi) = dsi {
                    v += dsi.dot(&ic[i].apply(&s[j]));
                }
                if k < j {
                    v += s[i].dot(&ic[i].apply(&sk.crm(&s[j])));
                }
                dk[(i, j)] = v;
                dk[(j, i)] = v;
            }
        }
    }
    out
}

/// The Christoffel-symbol Coriolis matrix
/// `C_ij = sum_k 1/2 (dD_ij/dq_k + dD_ik/dq_j - dD_jk/dq_i) qd_k`
/// (Spong, Hutchinson & Vidyasagar, *Robot Modeling and Control*, ch. 7),
/// from the exact derivatives of [`mass_matrix_derivatives`]. With it
/// `dD/dt - 2C` is skew-symmetric and `C qd` is the velocity-product term of
/// [`inverse_dynamics`].
pub fn coriolis_matrix<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    params: &[[f64; PARAMS_PER_JOINT]; N],
) -> SMatrix<f64, N, N> {
    let dd = mass_matrix_derivatives(chain, q, params);
    SMatrix::<f64, N, N>::from_fn(|i, j| {
        let mut c = 0.0;
        for k in 0..N {
            c += (dd[k][(i, j)] + dd[j][(i, k)] - dd[i][(j, k)]) * qd[k];
        }
        0.5 * c
    })
}

/// One regressor column per parameter: `column(p)` evaluated at the unit
/// vector of each parameter. Valid because every quantity here is linear in
/// the parameters with no constant term.
fn by_unit_parameters<const N: usize>(
    column: impl Fn(&[[f64; PARAMS_PER_JOINT]; N]) -> SVector<f64, N>,
) -> [[[f64; PARAMS_PER_JOINT]; N]; N] {
    let mut y = [[[0.0; PARAMS_PER_JOINT]; N]; N];
    for j in 0..N {
        for k in 0..PARAMS_PER_JOINT {
            let mut unit = [[0.0; PARAMS_PER_JOINT]; N];
            unit[j][k] = 1.0;
            let c = column(&unit);
            for (i, row) in y.iter_mut().enumerate() {
                row[j][k] = c[i];
            }
        }
    }
    y
}

/// The regressor `Y(q, qd, qdd)` with `Y p = inverse_dynamics(q, qd, qdd, p)`:
/// `y[i][j][k]` multiplies parameter k of joint j in row i. Computed by one
/// Newton-Euler pass per parameter (13 N passes): a plain baseline.
pub fn regressor<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
    g: &Vector3<f64>,
) -> [[[f64; PARAMS_PER_JOINT]; N]; N] {
    by_unit_parameters(|p| inverse_dynamics(chain, q, qd, qdd, p, g))
}

/// The Slotine-Li regressor: `Y p = D(q) a + C(q, qd) v + G(q) + F(qd)`, with
/// the Christoffel C and the friction of the measured velocity `qd`.
pub fn regressor_slotine_li<const N: usize>(
    chain: &DhChain<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    v: &SVector<f64, N>,
    a: &SVector<f64, N>,
    g: &Vector3<f64>,
) -> [[[f64; PARAMS_PER_JOINT]; N]; N] {
    by_unit_parameters(|p| {
        mass_matrix(chain, q, p) * a
            + coriolis_matrix(chain, q, qd, p) * v
            + gravity_torques(chain, q, p, g)
            + friction_torques(qd, p)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::DhRow;
    use core::f64::consts::PI;
    use dhgen_kernels::SplitMix64;
    use nalgebra::Rotation3;

    fn assert_close<const R: usize, const C: usize>(
        got: &SMatrix<f64, R, C>,
        want: &SMatrix<f64, R, C>,
        rel: f64,
        what: &str,
    ) {
        let scale = got.norm().max(want.norm()).max(1.0);
        let err = (got - want).norm();
        assert!(
            err <= rel * scale,
            "{what}: error {err:e} > {rel:e} * {scale:e}\ngot {got}\nwant {want}"
        );
    }

    // ---------- the planar two-link arm, closed form ----------

    const L1: f64 = 1.1;
    const L2: f64 = 0.8;
    const LC1: f64 = 0.45;
    const LC2: f64 = 0.35;
    const M1: f64 = 3.0;
    const M2: f64 = 2.0;
    const I1: f64 = 0.25; // about the centre of mass, z
    const I2: f64 = 0.12;
    const G0: f64 = 9.81;

    /// A block from mass, centre of mass and the tensor about the centre of
    /// mass (parallel-axis theorem), plus actuator inertia and friction.
    fn block(m: f64, c: Vector3<f64>, ic: Matrix3<f64>, extra: [f64; 3]) -> [f64; 13] {
        let io = ic + m * (c.norm_squared() * Matrix3::identity() - c * c.transpose());
        let h = m * c;
        [
            io[(0, 0)],
            io[(0, 1)],
            io[(0, 2)],
            io[(1, 1)],
            io[(1, 2)],
            io[(2, 2)],
            h.x,
            h.y,
            h.z,
            m,
            extra[0],
            extra[1],
            extra[2],
        ]
    }

    const EXTRA: [[f64; 3]; 2] = [[0.05, 0.3, 0.5], [0.02, 0.2, 0.4]];

    /// The arm in the x-y plane of the base, gravity along -y.
    fn planar_arm(modified: bool) -> (DhChain<2>, [[f64; 13]; 2]) {
        let rev = |a: f64| DhRow {
            a,
            ..DhRow::default()
        };
        let rod = |i: f64| Matrix3::from_diagonal(&Vector3::new(0.01, i, i));
        if modified {
            // Frame 1 at the shoulder, frame 2 at the elbow.
            let chain = DhChain {
                modified,
                rows: [rev(0.0), rev(L1)],
                prismatic: [false; 2],
                tool: rev(L2),
            };
            let p = [
                block(M1, Vector3::new(LC1, 0.0, 0.0), rod(I1), EXTRA[0]),
                block(M2, Vector3::new(LC2, 0.0, 0.0), rod(I2), EXTRA[1]),
            ];
            (chain, p)
        } else {
            // Frame 1 at the elbow, frame 2 at the tip.
            let chain = DhChain {
                modified,
                rows: [rev(L1), rev(L2)],
                prismatic: [false; 2],
                tool: DhRow::default(),
            };
            let p = [
                block(M1, Vector3::new(LC1 - L1, 0.0, 0.0), rod(I1), EXTRA[0]),
                block(M2, Vector3::new(LC2 - L2, 0.0, 0.0), rod(I2), EXTRA[1]),
            ];
            (chain, p)
        }
    }

    /// Spong, Hutchinson & Vidyasagar, sec. 7.4.1 (plus actuator inertia).
    fn planar_closed_form(
        q: &SVector<f64, 2>,
        qd: &SVector<f64, 2>,
    ) -> (SMatrix<f64, 2, 2>, SMatrix<f64, 2, 2>, SVector<f64, 2>) {
        let (c2, s2) = (q[1].cos(), q[1].sin());
        let d11 = M1 * LC1 * LC1 + M2 * (L1 * L1 + LC2 * LC2 + 2.0 * L1 * LC2 * c2) + I1 + I2;
        let d12 = M2 * (LC2 * LC2 + L1 * LC2 * c2) + I2;
        let d22 = M2 * LC2 * LC2 + I2;
        let d = SMatrix::<f64, 2, 2>::new(d11 + EXTRA[0][0], d12, d12, d22 + EXTRA[1][0]);
        let h = -M2 * L1 * LC2 * s2;
        let c = SMatrix::<f64, 2, 2>::new(h * qd[1], h * (qd[0] + qd[1]), -h * qd[0], 0.0);
        let c1 = q[0].cos();
        let c12 = (q[0] + q[1]).cos();
        let g = SVector::<f64, 2>::new(
            (M1 * LC1 + M2 * L1) * G0 * c1 + M2 * LC2 * G0 * c12,
            M2 * LC2 * G0 * c12,
        );
        (d, c, g)
    }

    #[test]
    fn planar_two_link_matches_closed_form_both_conventions() {
        let g = Vector3::new(0.0, -G0, 0.0);
        let mut rng = SplitMix64::new(0x2a);
        for modified in [false, true] {
            let (chain, p) = planar_arm(modified);
            for _ in 0..20 {
                let q = SVector::<f64, 2>::from(rng.array::<2>(-PI, PI));
                let qd = SVector::<f64, 2>::from(rng.array::<2>(-3.0, 3.0));
                let qdd = SVector::<f64, 2>::from(rng.array::<2>(-5.0, 5.0));
                let (d, c, gv) = planar_closed_form(&q, &qd);
                let tag = if modified { "modified" } else { "standard" };
                assert_close(&mass_matrix(&chain, &q, &p), &d, 1e-12, tag);
                assert_close(&coriolis_matrix(&chain, &q, &qd, &p), &c, 1e-12, tag);
                assert_close(&gravity_torques(&chain, &q, &p, &g), &gv, 1e-12, tag);
                let f = SVector::<f64, 2>::from_fn(|i, _| {
                    EXTRA[i][1] * qd[i] + EXTRA[i][2] * if qd[i] > 0.0 { 1.0 } else { -1.0 }
                });
                assert_close(&friction_torques(&qd, &p), &f, 1e-15, tag);
                let tau = d * qdd + c * qd + gv + f;
                assert_close(
                    &inverse_dynamics(&chain, &q, &qd, &qdd, &p, &g),
                    &tau,
                    1e-12,
                    tag,
                );
            }
        }
    }

    #[test]
    fn friction_sign_of_zero_is_zero() {
        let p = [[
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 3.0,
        ]; 3];
        let qd = SVector::<f64, 3>::new(0.0, 0.5, -0.5);
        let f = friction_torques(&qd, &p);
        assert_eq!(f, SVector::<f64, 3>::new(0.0, 4.0, -4.0));
    }

    #[test]
    fn empty_chain_is_fine() {
        let chain = DhChain::<0>::new(false, [], [], [0.0; 4]);
        let z = SVector::<f64, 0>::zeros();
        let g = Vector3::new(0.0, 0.0, -9.81);
        assert_eq!(inverse_dynamics(&chain, &z, &z, &z, &[], &g).len(), 0);
        assert_eq!(mass_matrix(&chain, &z, &[]).len(), 0);
        assert_eq!(coriolis_matrix(&chain, &z, &z, &[]).len(), 0);
    }

    // ---------- random chains with physical inertias ----------

    /// A rigid body in frame i: mass, centre of mass, tensor about the COM.
    #[derive(Clone, Copy)]
    struct Body {
        m: f64,
        c: Vector3<f64>,
        ic: Matrix3<f64>,
    }

    struct Case<const N: usize> {
        chain: DhChain<N>,
        bodies: [Body; N],
        params: [[f64; 13]; N],
        q: SVector<f64, N>,
        qd: SVector<f64, N>,
        qdd: SVector<f64, N>,
        g: Vector3<f64>,
    }

    fn random_body(rng: &mut SplitMix64) -> Body {
        let m = rng.uniform(0.5, 5.0);
        let c = Vector3::from(rng.array::<3>(-0.5, 0.5));
        // A solid box's principal moments (PSD, triangle inequality holds),
        // turned by a random rotation.
        let [bx, by, bz] = rng.array::<3>(0.05, 0.6);
        let principal =
            Vector3::new(by * by + bz * bz, bx * bx + bz * bz, bx * bx + by * by) * (m / 12.0);
        let [r, p, y] = rng.array::<3>(-PI, PI);
        let rot = Rotation3::from_euler_angles(r, p, y).into_inner();
        let ic = rot * Matrix3::from_diagonal(&principal) * rot.transpose();
        Body { m, c, ic }
    }

    fn random_case<const N: usize>(rng: &mut SplitMix64, modified: bool) -> Case<N> {
        let drawn: [(DhRow, bool); N] = core::array::from_fn(|_| {
            let row = DhRow {
                alpha: rng.uniform(-PI, PI),
                a: rng.uniform(-1.0, 1.0),
                d: rng.uniform(-1.0, 1.0),
                theta: rng.uniform(-PI, PI),
            };
            (row, rng.unit() < 0.35)
        });
        let tool = DhRow::from_array(rng.array::<4>(-1.0, 1.0));
        let chain = DhChain {
            modified,
            rows: drawn.map(|(row, _)| row),
            prismatic: drawn.map(|(_, p)| p),
            tool,
        };
        let bodies: [Body; N] = core::array::from_fn(|_| random_body(rng));
        let params = core::array::from_fn(|i| {
            let b = bodies[i];
            let extra = [
                rng.uniform(0.0, 0.3),
                rng.uniform(0.0, 2.0),
                rng.uniform(0.0, 1.0),
            ];
            block(b.m, b.c, b.ic, extra)
        });
        Case {
            chain,
            bodies,
            params,
            q: SVector::from(rng.array::<N>(-PI, PI)),
            qd: SVector::from(rng.array::<N>(-2.0, 2.0)),
            qdd: SVector::from(rng.array::<N>(-3.0, 3.0)),
            g: Vector3::from(rng.array::<3>(-10.0, 10.0)),
        }
    }

    /// Runs `check::<N>` for N = 3..=6, both conventions, several draws each.
    macro_rules! for_random_chains {
        ($check:ident, $seed:expr) => {{
            let mut rng = SplitMix64::new($seed);
            for _ in 0..8 {
                for modified in [false, true] {
                    $check(&random_case::<3>(&mut rng, modified));
                    $check(&random_case::<4>(&mut rng, modified));
                    $check(&random_case::<5>(&mut rng, modified));
                    $check(&random_case::<6>(&mut rng, modified));
                }
            }
        }};
    }

    fn check_rnea_vs_matrices<const N: usize>(c: &Case<N>) {
        let tau = inverse_dynamics(&c.chain, &c.q, &c.qd, &c.qdd, &c.params, &c.g);
        let d = mass_matrix(&c.chain, &c.q, &c.params);
        let cm = coriolis_matrix(&c.chain, &c.q, &c.qd, &c.params);
        let gv = gravity_torques(&c.chain, &c.q, &c.params, &c.g);
        let f = friction_torques(&c.qd, &c.params);
        assert_close(
            &tau,
            &(d * c.qdd + cm * c.qd + gv + f),
            1e-10,
            "rnea vs D qdd + C qd + G + F",
        );
    }

    #[test]
    fn random_inverse_dynamics_equals_d_c_g_f() {
        for_random_chains!(check_rnea_vs_matrices, 0xa11ce);
    }

    fn check_mass_matrix_spd<const N: usize>(c: &Case<N>) {
        let d = mass_matrix(&c.chain, &c.q, &c.params);
        assert_eq!(d, d.transpose(), "mass matrix not exactly symmetric");
        let l = nalgebra::Cholesky::new(d)
            .expect("mass matrix not positive definite")
            .unpack();
        // The pivots of the Cholesky factor are bounded away from zero.
        let min_pivot = (0..N)
            .map(|i| l[(i, i)] * l[(i, i)])
            .fold(f64::INFINITY, f64::min);
        let max_diag = (0..N).map(|i| d[(i, i)]).fold(0.0, f64::max);
        assert!(
            min_pivot > 1e-9 * max_diag,
            "nearly singular: {min_pivot:e}\n{d}"
        );
    }

    #[test]
    fn random_mass_matrix_is_symmetric_positive_definite() {
        for_random_chains!(check_mass_matrix_spd, 0xb0b);
    }

    fn check_derivatives_and_skew<const N: usize>(c: &Case<N>) {
        let dd = mass_matrix_derivatives(&c.chain, &c.q, &c.params);
        let d = mass_matrix(&c.chain, &c.q, &c.params);
        let h = 1e-6;
        let mut ddot = SMatrix::<f64, N, N>::zeros();
        for k in 0..N {
            let mut qp = c.q;
            let mut qm = c.q;
            qp[k] += h;
            qm[k] -= h;
            let fd = (mass_matrix(&c.chain, &qp, &c.params)
                - mass_matrix(&c.chain, &qm, &c.params))
                / (2.0 * h);
            let scale = d.norm().max(1.0);
            let err = (dd[k] - fd).norm();
            assert!(
                err <= 1e-6 * scale,
                "dD/dq_{k}: error {err:e}\n{}\n{fd}",
                dd[k]
            );
            ddot += dd[k] * c.qd[k];
        }
        let cm = coriolis_matrix(&c.chain, &c.q, &c.qd, &c.params);
        let n = ddot - 2.0 * cm;
        let scale = ddot.norm().max(cm.norm()).max(1.0);
        let asym = (n + n.transpose()).norm();
        assert!(asym <= 1e-10 * scale, "dD/dt - 2C not skew: {asym:e}\n{n}");
    }

    #[test]
    fn random_mass_matrix_derivatives_and_skew_symmetry() {
        for_random_chains!(check_derivatives_and_skew, 0xc0ffee);
    }

    /// `V = -sum m g . c`, from the link frames and the bodies' COMs.
    fn potential<const N: usize>(c: &Case<N>, q: &SVector<f64, N>) -> f64 {
        let frames = c.chain.link_frames(q);
        let mut v = 0.0;
        for (f, b) in frames.iter().zip(&c.bodies) {
            let com = (f * b.c.push(1.0)).xyz();
            v -= b.m * c.g.dot(&com);
        }
        v
    }

    fn check_gravity_is_potential_gradient<const N: usize>(c: &Case<N>) {
        let gv = gravity_torques(&c.chain, &c.q, &c.params, &c.g);
        let h = 1e-6;
        let fd = SVector::<f64, N>::from_fn(|k, _| {
            let mut qp = c.q;
            let mut qm = c.q;
            qp[k] += h;
            qm[k] -= h;
            (potential(c, &qp) - potential(c, &qm)) / (2.0 * h)
        });
        assert_close(&gv, &fd, 1e-6, "gravity vs dV/dq");
    }

    #[test]
    fn random_gravity_is_potential_gradient() {
        for_random_chains!(check_gravity_is_potential_gradient, 0xd00d);
    }

    /// `sum_l m Jv^T Jv + Jw^T R Ic R^T Jw + diag(IA)`, Jacobians of each COM
    /// built by cross products from the link frames.
    fn jacobian_mass_matrix<const N: usize>(c: &Case<N>) -> SMatrix<f64, N, N> {
        let frames = c.chain.link_frames(&c.q);
        let mut d = SMatrix::<f64, N, N>::zeros();
        for l in 0..N {
            let b = c.bodies[l];
            let r = frames[l].fixed_view::<3, 3>(0, 0).into_owned();
            let com = (frames[l] * b.c.push(1.0)).xyz();
            let mut jv = SMatrix::<f64, 3, N>::zeros();
            let mut jw = SMatrix::<f64, 3, N>::zeros();
            for j in 0..=l {
                let f = if c.chain.modified {
                    frames[j]
                } else if j == 0 {
                    Matrix4::identity()
                } else {
                    frames[j - 1]
                };
                let z = f.column(2).xyz();
                let o = f.column(3).xyz();
                if c.chain.prismatic[j] {
                    jv.set_column(j, &z);
                } else {
                    jv.set_column(j, &z.cross(&(com - o)));
                    jw.set_column(j, &z);
                }
            }
            d += b.m * jv.transpose() * jv + jw.transpose() * r * b.ic * r.transpose() * jw;
        }
        for i in 0..N {
            d[(i, i)] += c.params[i][IA];
        }
        d
    }

    fn check_mass_matrix_vs_jacobians<const N: usize>(c: &Case<N>) {
        let d = mass_matrix(&c.chain, &c.q, &c.params);
        assert_close(&d, &jacobian_mass_matrix(c), 1e-10, "CRBA vs Jacobian form");
    }

    #[test]
    fn random_mass_matrix_equals_jacobian_form() {
        for_random_chains!(check_mass_matrix_vs_jacobians, 0xe1e);
    }
}
