//! dhgen-generated: the code dhgen emits for every robot in `robots/`, one
//! module per robot (`excavator5`, `ur5`, ...) and one type per robot
//! (`Excavator5`, ...) implementing [`dhgen_runtime::Robot`].
//!
//! [`for_each_robot!`] visits every compiled-in robot, so tests and benchmarks
//! cover a robot as soon as its YAML file is added.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub use dhgen_runtime;

/// Declares a robot's module and its type.
macro_rules! robot {
    ($module:ident, $ty:ident, $file:literal) => {
        #[doc = concat!("Generated code of `", stringify!($module), "` (see `robots/", stringify!($module), ".yaml`).")]
        pub mod $module {
            include!(concat!(env!("OUT_DIR"), $file));
        }

        #[doc = concat!("The `", stringify!($module), "` robot: generated code behind the `Robot` trait.")]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
        pub struct $ty;

        impl $ty {
            /// The reference (unspecialised, numerical) model of the same DH table.
            pub fn reference() -> dhgen_runtime::DhChain<{ $module::DOF }> {
                dhgen_runtime::DhChain::new($module::MODIFIED_DH, $module::DH, $module::PRISMATIC, $module::TOOL)
            }
        }

        impl dhgen_runtime::Robot<{ $module::DOF }> for $ty {
            fn name(&self) -> &'static str {
                $module::NAME
            }
            fn joint_names(&self) -> [&'static str; $module::DOF] {
                $module::JOINT_NAMES
            }
            fn home(&self) -> dhgen_runtime::nalgebra::SVector<f64, { $module::DOF }> {
                $module::HOME.into()
            }
            fn limits(&self) -> [[f64; 2]; $module::DOF] {
                $module::LIMITS
            }
            fn effort_limits(&self) -> [f64; $module::DOF] {
                $module::EFFORT_LIMITS
            }
            fn fk(&self, q: &dhgen_runtime::nalgebra::SVector<f64, { $module::DOF }>) -> dhgen_runtime::nalgebra::Matrix4<f64> {
                $crate::pose($module::fk(&(*q).into()))
            }
            fn link_frames(&self, q: &dhgen_runtime::nalgebra::SVector<f64, { $module::DOF }>) -> [dhgen_runtime::nalgebra::Matrix4<f64>; $module::DOF] {
                $module::link_frames(&(*q).into()).map($crate::pose)
            }
            fn jacobian(&self, q: &dhgen_runtime::nalgebra::SVector<f64, { $module::DOF }>) -> dhgen_runtime::nalgebra::SMatrix<f64, 6, { $module::DOF }> {
                let j = $module::jacobian(&(*q).into());
                dhgen_runtime::nalgebra::SMatrix::from_fn(|r, c| j[r][c])
            }
        }
    };
}

/// Declares a robot with inertial data: `robot!` plus the `Dynamics` impl.
macro_rules! robot_with_dynamics {
    ($module:ident, $ty:ident, $file:literal) => {
        robot!($module, $ty, $file);

        impl $ty {
            /// The nominal parameters as one block per joint.
            pub fn param_blocks() -> [dhgen_runtime::JointParams; $module::DOF] {
                Self::param_blocks_of(&$module::PARAMS)
            }

            /// A flat parameter vector as one block per joint.
            pub fn param_blocks_of(
                p: &[f64; $module::NUM_PARAMS],
            ) -> [dhgen_runtime::JointParams; $module::DOF] {
                core::array::from_fn(|j| {
                    core::array::from_fn(|k| p[dhgen_kernels::params::flat_index(j, k)])
                })
            }
        }

        impl dhgen_runtime::Dynamics<{ $module::DOF }> for $ty {
            fn params(&self) -> [dhgen_runtime::JointParams; $module::DOF] {
                Self::param_blocks()
            }
            fn gravity(&self) -> dhgen_runtime::nalgebra::Vector3<f64> {
                $module::GRAVITY.into()
            }
            fn base_param_indices(&self) -> &'static [usize] {
                &$module::BASE_PARAM_INDICES
            }
            fn mass_matrix(
                &self,
                q: &Vector<{ $module::DOF }>,
                p: &[dhgen_runtime::JointParams; $module::DOF],
            ) -> Square<{ $module::DOF }> {
                $crate::matrix($module::mass_matrix(&(*q).into(), $crate::flat(p)))
            }
            fn coriolis_matrix(
                &self,
                q: &Vector<{ $module::DOF }>,
                qd: &Vector<{ $module::DOF }>,
                p: &[dhgen_runtime::JointParams; $module::DOF],
            ) -> Square<{ $module::DOF }> {
                $crate::matrix($module::coriolis_matrix(
                    &(*q).into(),
                    &(*qd).into(),
                    $crate::flat(p),
                ))
            }
            fn gravity_torques(
                &self,
                q: &Vector<{ $module::DOF }>,
                p: &[dhgen_runtime::JointParams; $module::DOF],
            ) -> Vector<{ $module::DOF }> {
                $module::gravity_torques(&(*q).into(), $crate::flat(p)).into()
            }
            fn friction_torques(
                &self,
                qd: &Vector<{ $module::DOF }>,
                p: &[dhgen_runtime::JointParams; $module::DOF],
            ) -> Vector<{ $module::DOF }> {
                $module::friction_torques(&(*qd).into(), $crate::flat(p)).into()
            }
            fn inverse_dynamics(
                &self,
                q: &Vector<{ $module::DOF }>,
                qd: &Vector<{ $module::DOF }>,
                qdd: &Vector<{ $module::DOF }>,
                p: &[dhgen_runtime::JointParams; $module::DOF],
            ) -> Vector<{ $module::DOF }> {
                $module::inverse_dynamics(
                    &(*q).into(),
                    &(*qd).into(),
                    &(*qdd).into(),
                    $crate::flat(p),
                )
                .into()
            }
            fn regressor(
                &self,
                q: &Vector<{ $module::DOF }>,
                qd: &Vector<{ $module::DOF }>,
                qdd: &Vector<{ $module::DOF }>,
            ) -> [[dhgen_runtime::JointParams; $module::DOF]; $module::DOF] {
                $crate::blocks(&$module::regressor(
                    &(*q).into(),
                    &(*qd).into(),
                    &(*qdd).into(),
                ))
            }
            fn regressor_slotine_li(
                &self,
                q: &Vector<{ $module::DOF }>,
                qd: &Vector<{ $module::DOF }>,
                v: &Vector<{ $module::DOF }>,
                a: &Vector<{ $module::DOF }>,
            ) -> [[dhgen_runtime::JointParams; $module::DOF]; $module::DOF] {
                $crate::blocks(&$module::regressor_slotine_li(
                    &(*q).into(),
                    &(*qd).into(),
                    &(*v).into(),
                    &(*a).into(),
                ))
            }
        }
    };
}

/// Implements `ClosedFormIk` for a robot whose module has `ik`: the
/// module's own closed form.
macro_rules! closed_form_ik {
    ($module:ident, $ty:ident) => {
        impl dhgen_runtime::ClosedFormIk<{ $module::DOF }, { $module::MAX_IK_SOLUTIONS }> for $ty {
            fn ik(
                &self,
                target: &dhgen_runtime::nalgebra::Matrix4<f64>,
            ) -> dhgen_runtime::ik::IkSolutionSet<{ $module::DOF }, { $module::MAX_IK_SOLUTIONS }>
            {
                $module::ik(&$crate::rows(target))
            }
        }
    };
}

/// An nalgebra pose as row-major arrays.
pub fn rows(t: &dhgen_runtime::nalgebra::Matrix4<f64>) -> [[f64; 4]; 4] {
    core::array::from_fn(|r| core::array::from_fn(|c| t[(r, c)]))
}

type Vector<const N: usize> = dhgen_runtime::nalgebra::SVector<f64, N>;
type Square<const N: usize> = dhgen_runtime::nalgebra::SMatrix<f64, N, N>;

include!(concat!(env!("OUT_DIR"), "/robots.rs"));

/// A row-major square matrix as an nalgebra matrix.
pub fn matrix<const N: usize>(m: [[f64; N]; N]) -> Square<N> {
    Square::from_fn(|r, c| m[r][c])
}

/// Per-joint parameter blocks as the flat vector generated code takes.
pub fn flat<const N: usize, const P: usize>(p: &[dhgen_runtime::JointParams; N]) -> &[f64; P] {
    p.as_flattened()
        .try_into()
        .expect("PARAMS_PER_JOINT parameters per joint")
}

/// Regressor rows of 13N entries as per-joint blocks.
pub fn blocks<const N: usize, const P: usize>(
    y: &[[f64; P]; N],
) -> [[dhgen_runtime::JointParams; N]; N] {
    core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            core::array::from_fn(|k| y[i][dhgen_kernels::params::flat_index(j, k)])
        })
    })
}

/// A row-major pose as an nalgebra matrix.
pub fn pose(t: [[f64; 4]; 4]) -> dhgen_runtime::nalgebra::Matrix4<f64> {
    dhgen_runtime::nalgebra::Matrix4::from_fn(|r, c| t[r][c])
}
