//! A chain in product-of-exponentials form at `q = 0` (Brockett 1984; Murray,
//! Li & Sastry 1994, ch. 3): each joint's unit axis and a point on it, in the
//! base frame, and the tool pose. Read off the standard-DH regrouping of
//! `ik::StandardChain`, so either convention, any base transform and any tool
//! row give the same form. The structural relations the closed-form solvers
//! are chosen by (parallel axes, axes meeting in a point) are decided here.

use nalgebra::{Matrix4, Vector3};

/// Absolute tolerance of the structural tests (m, or sine of an angle).
pub const TOLERANCE: f64 = 1e-9;

/// Joint axes, points on them and the tool pose at `q = 0`.
#[derive(Clone, Debug)]
pub struct Poe {
    /// Unit axis of each joint.
    pub h: Vec<Vector3<f64>>,
    /// A point on each joint's axis.
    pub o: Vec<Vector3<f64>>,
    /// Whether each joint is prismatic.
    pub prismatic: Vec<bool>,
    /// The tool pose at `q = 0`.
    pub tool: Matrix4<f64>,
}

impl Poe {
    /// The form from the frames of a standard chain: `base`, then per row
    /// `Rz(theta) Tz(d) Tx(a) Rx(alpha)`, then the tool. Joint `i`'s axis is
    /// the z axis of the frame before its row.
    pub fn from_frames(
        base: Matrix4<f64>,
        rows: &[crate::description::DhRow],
        prismatic: Vec<bool>,
        tool: &crate::description::DhRow,
    ) -> Poe {
        let screw = |r: &crate::description::DhRow| {
            crate::ik::z_screw(r.theta, r.d) * crate::ik::x_screw(r.alpha, r.a)
        };
        let mut t = base;
        let (mut h, mut o) = (Vec::new(), Vec::new());
        for r in rows {
            h.push(t.fixed_view::<3, 1>(0, 2).into_owned());
            o.push(t.fixed_view::<3, 1>(0, 3).into_owned());
            t *= screw(r);
        }
        Poe {
            h,
            o,
            prismatic,
            tool: t * screw(tool),
        }
        .cleaned()
    }

    /// The form with rounding noise removed: entries within 1e-14 (relative
    /// to the chain's size for points) of 0 set to 0 and the axes
    /// renormalised. A twist of 90 degrees leaves cos = 6e-17 in the frames;
    /// as exact zeros they let the solvers' products with them fold away.
    fn cleaned(mut self) -> Poe {
        let size = self
            .o
            .iter()
            .map(|o| o.amax())
            .fold(self.tool.fixed_view::<3, 1>(0, 3).amax(), f64::max)
            .max(1.0);
        let snap = |x: &mut f64, tol: f64| {
            if x.abs() < tol {
                *x = 0.0;
            }
        };
        for h in &mut self.h {
            h.iter_mut().for_each(|x| snap(x, 1e-14));
            *h = h.normalize();
        }
        for o in &mut self.o {
            o.iter_mut().for_each(|x| snap(x, 1e-14 * size));
        }
        for i in 0..3 {
            for j in 0..3 {
                snap(&mut self.tool[(i, j)], 1e-14);
            }
            snap(&mut self.tool[(i, 3)], 1e-14 * size);
        }
        self
    }

    /// `exp(xi_i q)`: joint `i`'s motion by `q` as a rigid transform.
    pub fn joint_motion(&self, i: usize, q: f64) -> Matrix4<f64> {
        let mut e = Matrix4::<f64>::identity();
        if self.prismatic[i] {
            e.fixed_view_mut::<3, 1>(0, 3).copy_from(&(self.h[i] * q));
        } else {
            let axis = nalgebra::Unit::new_normalize(self.h[i]);
            let r = nalgebra::Rotation3::from_axis_angle(&axis, q).into_inner();
            e.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
            let p = self.o[i] - r * self.o[i];
            e.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
        }
        e
    }

    /// The tool pose at `q`: `prod_i exp(xi_i q_i) M`, a revolute joint
    /// turning about its axis through its point, a prismatic one sliding
    /// along it.
    pub fn fk(&self, q: &[f64]) -> Matrix4<f64> {
        let mut t = Matrix4::<f64>::identity();
        for (i, &qi) in q.iter().enumerate().take(self.dof()) {
            t *= self.joint_motion(i, qi);
        }
        t * self.tool
    }

    /// `fk` as the kernels take a target: a row-major 4x4 array.
    pub fn pose(&self, q: &[f64]) -> [[f64; 4]; 4] {
        let m = self.fk(q);
        core::array::from_fn(|i| core::array::from_fn(|j| m[(i, j)]))
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.h.len()
    }

    /// The chain read from the tool back to the base: `T(q)^-1 = M^-1
    /// prod_i exp(-xi_i q_i)` regrouped as `prod_k exp(xi'_k q'_k) M^-1`, with
    /// joint `k` the original joint `n - 1 - k`, its axis `-R_M^T h`, through
    /// `M^-1 o`, and `q'_k = q_{n-1-k}`.
    pub fn reversed(&self) -> Poe {
        let inv = self.tool.try_inverse().unwrap_or_else(Matrix4::identity);
        let r = inv.fixed_view::<3, 3>(0, 0).into_owned();
        let p = inv.fixed_view::<3, 1>(0, 3).into_owned();
        Poe {
            h: self.h.iter().rev().map(|h| -(r * h)).collect(),
            o: self.o.iter().rev().map(|o| r * o + p).collect(),
            prismatic: self.prismatic.iter().rev().copied().collect(),
            tool: inv,
        }
    }

    /// Axes `i` and `j` are parallel (or anti-parallel).
    pub fn parallel(&self, i: usize, j: usize) -> bool {
        self.h[i].cross(&self.h[j]).norm() < TOLERANCE
    }

    /// Axes `i` and `j` meet in one point: that point.
    pub fn meet(&self, i: usize, j: usize) -> Option<Vector3<f64>> {
        let (hi, hj) = (self.h[i], self.h[j]);
        let n = hi.cross(&hj);
        let sin = n.norm();
        if sin < TOLERANCE {
            return None;
        }
        let w = self.o[j] - self.o[i];
        if (w.dot(&n) / sin).abs() > TOLERANCE {
            return None;
        }
        // o_i + s h_i = o_j + t h_j: s from the component along h_j x n.
        let s = w.dot(&hj.cross(&n)) / (sin * sin);
        Some(self.o[i] + s * hi)
    }

    /// Whether axis `i` passes through point `c`.
    pub fn through(&self, i: usize, c: &Vector3<f64>) -> bool {
        (c - self.o[i]).cross(&self.h[i]).norm() < TOLERANCE
    }

    /// Axes `i`, `i + 1`, `i + 2` meet in one point: that point.
    pub fn spherical(&self, i: usize) -> Option<Vector3<f64>> {
        let c = self.meet(i, i + 1)?;
        (self.meet(i + 1, i + 2).is_some() && self.through(i + 2, &c)).then_some(c)
    }
}
