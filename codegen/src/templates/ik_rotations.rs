// Rotation helpers shared by the UR-family and spherical-wrist solvers:
// elementary rotations applied to vectors from their (cos, sin) pairs, the
// fixed base and tool frames, the trigonometric equation a cos t + b sin t = k
// and the wrist angles of Rz(a) Rx(+-90) Rz(b) Rx(+-90) Rz(c). Every angle is
// carried as its (cos, sin) pair; atan2 is called once per output angle.
// Pasted by dhgen before those solvers; included by the runtime.

type IkM3 = [[f64; 3]; 3];

/// A rigid transform as the top three rows of its 4x4 matrix.
pub type IkFrame = [[f64; 4]; 3];

/// The identity `IkFrame`.
pub const IK_IDENTITY: IkFrame = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]];

/// `Rz(-t) v` (the transpose) from `(cos t, sin t)`.
fn ik_rz_t(c: f64, s: f64, v: [f64; 3]) -> [f64; 3] {
    [c * v[0] + s * v[1], c * v[1] - s * v[0], v[2]]
}

/// `Rx(sigma 90 deg)^T v` for `sigma = +-1`, exactly.
fn ik_rx_quarter_t(sigma: f64, v: [f64; 3]) -> [f64; 3] {
    [v[0], sigma * v[2], -sigma * v[1]]
}

/// `B^-1 T F^-1` for a target `T`, given `B^-1` and `F^-1`: the pose of the
/// last DH frame of the standard chain in its base frame, as (R, p).
#[allow(clippy::needless_range_loop)] // index loops over small fixed matrices
fn ik_chain_pose(base_inv: &IkFrame, target: &[[f64; 4]; 4], tool_inv: &IkFrame) -> (IkM3, [f64; 3]) {
    // T F^-1 first, then B^-1 (T F^-1).
    let mut tf = [[0.0; 4]; 3];
    for i in 0..3 {
        for j in 0..4 {
            let mut x = target[i][0] * tool_inv[0][j] + target[i][1] * tool_inv[1][j] + target[i][2] * tool_inv[2][j];
            if j == 3 {
                x += target[i][3];
            }
            tf[i][j] = x;
        }
    }
    let mut r = [[0.0; 3]; 3];
    let mut p = [0.0; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = base_inv[i][0] * tf[0][j] + base_inv[i][1] * tf[1][j] + base_inv[i][2] * tf[2][j];
        }
        p[i] = base_inv[i][0] * tf[0][3] + base_inv[i][1] * tf[1][3] + base_inv[i][2] * tf[2][3] + base_inv[i][3];
    }
    (r, p)
}

/// Column `j` of a rotation matrix.
fn ik_column(r: &IkM3, j: usize) -> [f64; 3] {
    [r[0][j], r[1][j], r[2][j]]
}

/// `a cos t + b sin t = k`: up to two roots `(t, cos t, sin t)`, merged when
/// tangent. With `phi = atan2(b, a)` and `delta = acos(k / r)` the roots are
/// `phi +- delta`; their cosines and sines come from the angle-sum formulas.
fn ik_trig(a: f64, b: f64, k: f64) -> ([(f64, f64, f64); 2], usize) {
    let r = ik_sqrt(a * a + b * b);
    if r < 1e-12 || k.abs() > r * (1.0 + 1e-12) {
        return ([(0.0, 1.0, 0.0); 2], 0);
    }
    let (cp, sp) = (a / r, b / r);
    let cd = (k / r).clamp(-1.0, 1.0);
    let sd = ik_sqrt((1.0 - cd * cd).max(0.0));
    let (c1, s1) = (cp * cd - sp * sd, sp * cd + cp * sd);
    let (c2, s2) = (cp * cd + sp * sd, sp * cd - cp * sd);
    ([(ik_atan2(s1, c1), c1, s1), (ik_atan2(s2, c2), c2, s2)], if sd == 0.0 { 1 } else { 2 })
}

/// One solution of a wrist rotation: the angles and `(cos a, sin a)`.
#[derive(Clone, Copy, Debug, Default)]
#[allow(dead_code)] // the spherical-wrist solver needs the angles only
struct IkWristAngles {
    a: f64,
    ca: f64,
    sa: f64,
    b: f64,
    c: f64,
}

/// The rotation `R = Rz(a) Rx(s4 90) Rz(b) Rx(s5 90) Rz(c)` (`s4, s5 = +-1`)
/// from its z column `v = R e_z` and x column `w = R e_x`: up to two
/// solutions, `b >= 0` first. From `R e_z = Rz(a) (s5 sin b, 0, -s4 s5 cos b)`
/// come `cos b` and `a`; `Rz(c) e_x = (Rx Rz(b) Rx)^T Rz(-a) w` gives `c`.
/// Where `|sin b| < 1e-10` (the wrist singularity) `c` is `c_singular` and
/// `a` takes the whole rotation about the common axis.
fn ik_wrist_angles(v: [f64; 3], w: [f64; 3], s4: f64, s5: f64, c_singular: f64) -> ([IkWristAngles; 2], usize) {
    let mut out = [IkWristAngles::default(); 2];
    let cb = -s4 * s5 * v[2];
    if !(cb.abs() <= 1.0 + 1e-12) {
        return (out, 0);
    }
    let cb = cb.clamp(-1.0, 1.0);
    let sb0 = ik_sqrt((1.0 - cb * cb).max(0.0));
    let b0 = ik_atan2(sb0, cb);
    let singular = sb0 < 1e-10;
    let rho = ik_sqrt(v[0] * v[0] + v[1] * v[1]);
    let mut len = 0;
    for i in 0..(if sb0 == 0.0 { 1 } else { 2 }) {
        let sign = if i == 0 { 1.0 } else { -1.0 };
        let sb = sign * sb0;
        let (ca, sa, c) = if singular || rho == 0.0 {
            // Rz(a) e_x = R Rz(-c) K^T e_x, K^T e_x = (cos b, 0, s5 sin b).
            let (cc, sc) = (ik_cos(c_singular), ik_sin(c_singular));
            let m = [cc * cb, -sc * cb, s5 * sb];
            let y = [v[1] * w[2] - v[2] * w[1], v[2] * w[0] - v[0] * w[2], v[0] * w[1] - v[1] * w[0]];
            let x0 = m[0] * w[0] + m[1] * y[0] + m[2] * v[0];
            let x1 = m[0] * w[1] + m[1] * y[1] + m[2] * v[1];
            let n = ik_sqrt(x0 * x0 + x1 * x1);
            if n == 0.0 {
                continue;
            }
            (x0 / n, x1 / n, c_singular)
        } else {
            let k = s5 * sign / rho;
            let (ca, sa) = (k * v[0], k * v[1]);
            // Rz(c) e_x = Rx(s5)^T Rz(-b) Rx(s4)^T Rz(-a) w.
            let e = ik_rx_quarter_t(s5, ik_rz_t(cb, sb, ik_rx_quarter_t(s4, ik_rz_t(ca, sa, w))));
            (ca, sa, ik_atan2(e[1], e[0]))
        };
        out[len] = IkWristAngles { a: ik_atan2(sa, ca), ca, sa, b: sign * b0, c };
        len += 1;
    }
    (out, len)
}
