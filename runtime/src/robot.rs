//! The [`Robot`] trait: a robot's kinematics over nalgebra static types.

use nalgebra::{Matrix4, SMatrix, SVector, Vector3};

pub use dhgen_kernels::params::JointParams;

/// A serial robot with `N` joints. SI units; poses are homogeneous matrices
/// from the base frame; the Jacobian's rows are `vx vy vz wx wy wz` of the
/// tool origin in the base frame.
pub trait Robot<const N: usize> {
    /// The robot's name (its module name).
    fn name(&self) -> &'static str;
    /// Joint names, base to tip.
    fn joint_names(&self) -> [&'static str; N];
    /// The reference configuration.
    fn home(&self) -> SVector<f64, N>;
    /// `[min, max]` per joint; infinite where unbounded.
    fn limits(&self) -> [[f64; 2]; N];
    /// Largest |tau| per joint; infinite where unbounded.
    fn effort_limits(&self) -> [f64; N];
    /// Base-to-tool pose.
    fn fk(&self, q: &SVector<f64, N>) -> Matrix4<f64>;
    /// Base-to-frame-i pose for every joint.
    fn link_frames(&self, q: &SVector<f64, N>) -> [Matrix4<f64>; N];
    /// Geometric Jacobian of the tool origin.
    fn jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N>;
    /// Numeric inverse kinematics from `seed` on this robot's fk and
    /// Jacobian: Levenberg-Marquardt within the limits, with restarts (see
    /// [`dhgen_kernels::ik_solve`]).
    fn ik_numeric(
        &self,
        target: &Matrix4<f64>,
        seed: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, crate::ik::IkError> {
        let t: [[f64; 4]; 4] = core::array::from_fn(|r| core::array::from_fn(|c| target[(r, c)]));
        let fk = |q: &[f64; N]| {
            let m = self.fk(&SVector::from(*q));
            core::array::from_fn(|r| core::array::from_fn(|c| m[(r, c)]))
        };
        let jacobian = |q: &[f64; N]| {
            let j = self.jacobian(&SVector::from(*q));
            core::array::from_fn(|r| core::array::from_fn(|c| j[(r, c)]))
        };
        dhgen_kernels::ik_solve::<crate::ik::Libm, N>(
            fk,
            jacobian,
            &self.limits(),
            &t,
            &(*seed).into(),
        )
        .map(SVector::from)
    }
}

/// A robot whose description carries inertial data: the Lagrange-Euler terms
/// `tau = D(q) qdd + C(q, qd) qd + G(q) + F(qd)` and the regressors, linear in
/// the standard parameters `p` (one [`JointParams`] block per joint).
///
/// A separate trait from [`Robot`] because kinematics-only descriptions
/// (no `inertia` in the YAML) have no dynamics to offer.
pub trait Dynamics<const N: usize>: Robot<N> {
    /// The nominal parameters from the description.
    fn params(&self) -> [JointParams; N];
    /// Gravity in the base frame.
    fn gravity(&self) -> Vector3<f64>;
    /// Flat indices (13 j + k) of the standard parameters that carry the base
    /// parameters; empty where the base set is not known (the reference model).
    fn base_param_indices(&self) -> &'static [usize] {
        &[]
    }
    /// D(q), actuator inertia on the diagonal.
    fn mass_matrix(&self, q: &SVector<f64, N>, p: &[JointParams; N]) -> SMatrix<f64, N, N>;
    /// The Christoffel Coriolis matrix C(q, qd).
    fn coriolis_matrix(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        p: &[JointParams; N],
    ) -> SMatrix<f64, N, N>;
    /// G(q).
    fn gravity_torques(&self, q: &SVector<f64, N>, p: &[JointParams; N]) -> SVector<f64, N>;
    /// F(qd) = FV qd + FC sign(qd).
    fn friction_torques(&self, qd: &SVector<f64, N>, p: &[JointParams; N]) -> SVector<f64, N>;
    /// tau for (q, qd, qdd).
    fn inverse_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
        p: &[JointParams; N],
    ) -> SVector<f64, N>;
    /// Forward dynamics `qdd = D^-1 (tau - C qd - G - F)`; `None` when D is not
    /// positive definite (non-physical parameters) or the result is not finite.
    /// The default factors D by Cholesky; generated robots override it.
    fn forward_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
        p: &[JointParams; N],
    ) -> Option<SVector<f64, N>> {
        let bias = self.inverse_dynamics(q, qd, &SVector::zeros(), p);
        let qdd = self.mass_matrix(q, p).cholesky()?.solve(&(tau - bias));
        qdd.iter().all(|x| x.is_finite()).then_some(qdd)
    }
    /// Y(q, qd, qdd): `regressor[i][j][k]` multiplies parameter k of joint j in row i.
    fn regressor(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> [[JointParams; N]; N];
    /// The Slotine-Li regressor: `Y p = D a + C(q, qd) v + G + F(qd)`.
    fn regressor_slotine_li(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        v: &SVector<f64, N>,
        a: &SVector<f64, N>,
    ) -> [[JointParams; N]; N];
}

/// A robot whose DH table admits a closed-form inverse kinematics (see
/// `dhgen check`): every branch at once, at most `M` solutions (16 for a
/// general six-joint arm). Separate from [`Robot`], whose `ik_numeric`
/// every robot has.
pub trait ClosedFormIk<const N: usize, const M: usize = { crate::ik::MAX_IK_SOLUTIONS }>:
    Robot<N>
{
    /// Every closed-form solution for `target` (empty when out of reach or
    /// not a rigid transform).
    fn ik(&self, target: &Matrix4<f64>) -> crate::ik::IkSolutionSet<N, M>;
}
