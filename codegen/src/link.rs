//! The geometry of each link as the recursive algorithms use it (rotation
//! from the parent frame, origin offset, joint axis, for either DH
//! convention), the small 3-vector operations on graph nodes, and the two
//! steps every backward pass shares: carrying a wrench to the parent frame
//! and projecting it on the joint axis.

use crate::description::{Convention, JointKind, Robot};
use crate::kinematics::dh_transform;
use crate::sym::{Graph, Id};

/// A 3-vector of graph nodes.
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

/// Khalil and Dombre's U = [dw]x + [w]x [w]x (*Modeling, Identification and
/// Control of Robots*, 2002, eq. 9.89), so that `U v` = dw x v + w x (w x v):
/// the acceleration of a point at v relative to a frame turning at w, dw.
/// Formed once per link (six products of w's components), it serves every
/// such point of the link at 9 multiplications each instead of 18.
pub(crate) fn u_matrix(g: &mut Graph, w: V3, dw: V3) -> [[Id; 3]; 3] {
    // [w]x [w]x = w w^T - |w|^2 I.
    let sq = [g.mul(w[0], w[0]), g.mul(w[1], w[1]), g.mul(w[2], w[2])];
    let xy = g.mul(w[0], w[1]);
    let xz = g.mul(w[0], w[2]);
    let yz = g.mul(w[1], w[2]);
    let diag = |g: &mut Graph, a: usize, b: usize| {
        let s = g.add(sq[a], sq[b]);
        g.neg(s)
    };
    [
        [diag(g, 1, 2), g.sub(xy, dw[2]), g.add(xz, dw[1])],
        [g.add(xy, dw[2]), diag(g, 0, 2), g.sub(yz, dw[0])],
        [g.sub(xz, dw[1]), g.add(yz, dw[0]), diag(g, 0, 1)],
    ]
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
    /// Whether `offset` is written in frame i (standard DH), not in frame i-1.
    pub offset_in_child: bool,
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
                // In frame i: joint axis z_{i-1} = third row of R, o_i - o_{i-1} =
                // R^T p = Rx(alpha)^T (a, 0, d) = (a, d sin alpha, d cos alpha)
                // (p = Rz(theta) (a, 0, d)): written so, it holds no
                // a (cos^2 + sin^2) for the graph to carry.
                let (d, [_, sa, ca]) = (f.p[2], f.r[2]);
                let a = g.constant(joint.dh.a);
                LinkGeometry {
                    r: f.r,
                    offset: [a, g.mul(d, sa), g.mul(d, ca)],
                    axis: f.r[2],
                    origin_in_parent: f.p,
                    offset_in_child: true,
                }
            } else {
                LinkGeometry {
                    r: f.r,
                    offset: f.p,
                    axis: [z0, z0, one],
                    origin_in_parent: f.p,
                    offset_in_child: false,
                }
            }
        })
        .collect()
}

/// A force `f` and moment `n` about `o_{i+1}` in frame i+1, as force and
/// moment about `o_i` in frame i: `R f` and `R n + p x (R f)`, with `(R, p)`
/// the pose of frame i+1 in frame i (the backward pass of Newton-Euler).
/// Where the offset is written in frame i+1 (standard DH, `offset = R^T p`)
/// the moment is `R (n + offset x f)`: the cross product on the short offset
/// `(a, d sin alpha, d cos alpha)`, not on `p`, which holds the joint angle.
pub(crate) fn to_parent(g: &mut Graph, next: &LinkGeometry, f: V3, n: V3) -> (V3, V3) {
    let rf = rot(g, &next.r, f);
    if next.offset_in_child {
        let oxf = cross3(g, next.offset, f);
        let m = add3(g, n, oxf);
        return (rf, rot(g, &next.r, m));
    }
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
