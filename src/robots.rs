//! Which code runs a description: the generated code when the robot is
//! compiled in from this very file (same name, same FNV-1a hash), otherwise
//! the numerical reference model built from the description.

use dhgen_codegen::description::{Convention, JointKind};
use dhgen_codegen::params::{PARAMS_PER_JOINT, flat_index};
use dhgen_runtime::{Dynamics, ReferenceRobot, Robot};

/// Work to do on a robot with kinematics.
pub trait KinematicsTask {
    /// What the work produces.
    type Output;
    /// Does the work on `robot`.
    fn run<const N: usize, R: Robot<N> + Copy>(self, robot: R) -> Self::Output;
}

/// Work to do on a robot with dynamics.
pub trait DynamicsTask {
    /// What the work produces.
    type Output;
    /// Does the work on `robot`.
    fn run<const N: usize, R: Dynamics<N> + Copy>(self, robot: R) -> Self::Output;
}

/// Whether the generated code served.
pub enum Source {
    /// Compiled in.
    Generated,
    /// The reference model.
    Reference,
}

impl Source {
    /// A line for the user.
    pub fn describe(&self, name: &str) -> String {
        match self {
            Source::Generated => format!("{name}: generated code (compiled in)"),
            Source::Reference => format!(
                "{name}: not compiled in (or changed since the build): running on the reference model"
            ),
        }
    }
}

fn is_compiled(loaded: &dhgen_codegen::Loaded, name: &str, hash: u64) -> bool {
    loaded.robot.name == name && dhgen_codegen::emit::fnv1a64(&loaded.source_text) == hash
}

/// The reference model of a description (zero parameters where it has none).
pub fn reference_robot<const N: usize>(robot: &dhgen_codegen::Robot) -> ReferenceRobot<N> {
    let params = dhgen_codegen::params::standard_params(robot)
        .unwrap_or_else(|| vec![0.0; PARAMS_PER_JOINT * N]);
    let leak = |s: &str| -> &'static str { Box::leak(s.to_string().into_boxed_str()) };
    let j = |i: usize| &robot.joints[i];
    ReferenceRobot {
        name: leak(&robot.name),
        joint_names: std::array::from_fn(|i| leak(&j(i).name)),
        chain: dhgen_runtime::DhChain::new(
            robot.convention == Convention::Modified,
            std::array::from_fn(|i| j(i).dh.to_array()),
            std::array::from_fn(|i| j(i).kind == JointKind::Prismatic),
            robot.tool.unwrap_or_default().to_array(),
        ),
        params: std::array::from_fn(|i| std::array::from_fn(|k| params[flat_index(i, k)])),
        gravity: robot.gravity,
        home: std::array::from_fn(|i| j(i).home),
        limits: std::array::from_fn(|i| j(i).position_limits()),
        effort_limits: std::array::from_fn(|i| j(i).effort_limit()),
    }
}

/// Runs `task` on the robot's kinematics.
pub fn with_kinematics<T: KinematicsTask>(
    loaded: &dhgen_codegen::Loaded,
    task: T,
) -> (Source, T::Output) {
    macro_rules! compiled {
        ($m:ident, $t:ident) => {
            if is_compiled(loaded, stringify!($m), dhgen_generated::$m::SOURCE_HASH) {
                return (Source::Generated, task.run(dhgen_generated::$t));
            }
        };
    }
    dhgen_generated::for_each_robot!(compiled);
    macro_rules! by_n {
        ($($n:literal)*) => {
            match loaded.robot.dof() {
                $($n => (Source::Reference, task.run(reference_robot::<$n>(&loaded.robot))),)*
                n => unreachable!("validated descriptions have 1..=12 joints, not {n}"),
            }
        };
    }
    by_n!(1 2 3 4 5 6 7 8 9 10 11 12)
}

/// Runs `task` on the robot's dynamics (the description must have inertial data).
pub fn with_dynamics<T: DynamicsTask>(
    loaded: &dhgen_codegen::Loaded,
    task: T,
) -> (Source, T::Output) {
    macro_rules! compiled {
        ($m:ident, $t:ident) => {
            if is_compiled(loaded, stringify!($m), dhgen_generated::$m::SOURCE_HASH) {
                return (Source::Generated, task.run(dhgen_generated::$t));
            }
        };
    }
    dhgen_generated::for_each_robot_with_dynamics!(compiled);
    macro_rules! by_n {
        ($($n:literal)*) => {
            match loaded.robot.dof() {
                $($n => (Source::Reference, task.run(reference_robot::<$n>(&loaded.robot))),)*
                n => unreachable!("validated descriptions have 1..=12 joints, not {n}"),
            }
        };
    }
    by_n!(1 2 3 4 5 6 7 8 9 10 11 12)
}
