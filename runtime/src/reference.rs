//! The reference model: a plain numerical DH chain, matrix product by matrix
//! product, Jacobian by cross products. Deliberately unspecialised: it is what
//! generated code is checked and measured against.

use nalgebra::{Matrix4, SMatrix, SVector, Vector3};

pub use dhgen_kernels::dh::DhRow;

/// A serial chain of `N` DH rows and a constant tool row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhChain<const N: usize> {
    /// Craig's modified convention (`Rx Tx Rz Tz`) instead of standard (`Rz Tz Tx Rx`).
    pub modified: bool,
    /// The joint rows, base to tip.
    pub rows: [DhRow; N],
    /// True where the joint variable is added to `d` instead of `theta`.
    pub prismatic: [bool; N],
    /// The constant tool row (all zero: identity).
    pub tool: DhRow,
}

fn rot_z(t: f64) -> Matrix4<f64> {
    let (s, c) = (libm::sin(t), libm::cos(t));
    Matrix4::new(
        c, -s, 0.0, 0.0, s, c, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    )
}

fn rot_x(t: f64) -> Matrix4<f64> {
    let (s, c) = (libm::sin(t), libm::cos(t));
    Matrix4::new(
        1.0, 0.0, 0.0, 0.0, 0.0, c, -s, 0.0, 0.0, s, c, 0.0, 0.0, 0.0, 0.0, 1.0,
    )
}

fn trans(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    Matrix4::new_translation(&Vector3::new(x, y, z))
}

/// The transform of one row with joint value `theta`, `d` already including q.
fn row_transform(modified: bool, alpha: f64, a: f64, d: f64, theta: f64) -> Matrix4<f64> {
    if modified {
        rot_x(alpha) * trans(a, 0.0, 0.0) * rot_z(theta) * trans(0.0, 0.0, d)
    } else {
        rot_z(theta) * trans(0.0, 0.0, d) * trans(a, 0.0, 0.0) * rot_x(alpha)
    }
}

impl<const N: usize> DhChain<N> {
    /// A chain from the constants a generated module exports
    /// (`MODIFIED_DH`, `DH`, `PRISMATIC`, `TOOL`).
    pub fn new(modified: bool, dh: [[f64; 4]; N], prismatic: [bool; N], tool: [f64; 4]) -> Self {
        Self {
            modified,
            rows: dh.map(DhRow::from_array),
            prismatic,
            tool: DhRow::from_array(tool),
        }
    }

    /// The transform from frame i-1 to frame i at joint value `q`.
    pub fn joint_transform(&self, i: usize, q: f64) -> Matrix4<f64> {
        let r = &self.rows[i];
        let (d, theta) = if self.prismatic[i] {
            (r.d + q, r.theta)
        } else {
            (r.d, r.theta + q)
        };
        row_transform(self.modified, r.alpha, r.a, d, theta)
    }

    /// The constant tool transform.
    pub fn tool_transform(&self) -> Matrix4<f64> {
        let t = self.tool;
        row_transform(self.modified, t.alpha, t.a, t.d, t.theta)
    }

    /// Base-to-frame-i poses.
    pub fn link_frames(&self, q: &SVector<f64, N>) -> [Matrix4<f64>; N] {
        let mut out = [Matrix4::identity(); N];
        let mut t = Matrix4::identity();
        for (i, frame) in out.iter_mut().enumerate() {
            t *= self.joint_transform(i, q[i]);
            *frame = t;
        }
        out
    }

    /// Base-to-tool pose.
    pub fn fk(&self, q: &SVector<f64, N>) -> Matrix4<f64> {
        let frames = self.link_frames(q);
        let last = if N == 0 {
            Matrix4::identity()
        } else {
            frames[N - 1]
        };
        last * self.tool_transform()
    }

    /// Geometric Jacobian at the tool origin, base frame.
    pub fn jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        let frames = self.link_frames(q);
        let tool = frames.last().copied().unwrap_or_else(Matrix4::identity) * self.tool_transform();
        let p = tool.fixed_view::<3, 1>(0, 3).into_owned();
        let mut j = SMatrix::<f64, 6, N>::zeros();
        for i in 0..N {
            // Joint i moves about z of frame i-1 (standard) or frame i (modified).
            let f = if self.modified {
                frames[i]
            } else if i == 0 {
                Matrix4::identity()
            } else {
                frames[i - 1]
            };
            let z = f.fixed_view::<3, 1>(0, 2).into_owned();
            let o = f.fixed_view::<3, 1>(0, 3).into_owned();
            if self.prismatic[i] {
                j.fixed_view_mut::<3, 1>(0, i).copy_from(&z);
            } else {
                j.fixed_view_mut::<3, 1>(0, i).copy_from(&z.cross(&(p - o)));
                j.fixed_view_mut::<3, 1>(3, i).copy_from(&z);
            }
        }
        j
    }
}
