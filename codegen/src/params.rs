//! The standard inertial parameters of a description: the layout
//! (`dhgen_kernels::params`, the one definition) and the conversion of the
//! YAML's centre-of-mass data into it.

pub use dhgen_kernels::params::{
    FC, FV, IA, JointParams, M, MX, MY, MZ, PARAM_NAMES, PARAMS_PER_JOINT, XX, XY, XZ, YY, YZ, ZZ,
    flat_index,
};

use crate::description::Robot;

/// The standard parameter vector of a robot with inertial data for every
/// link: the centre-of-mass tensor is moved to the frame origin by the
/// parallel-axis theorem, `I_o = I_c + m (|c|^2 1 - c c^T)`.
pub fn standard_params(robot: &Robot) -> Option<Vec<f64>> {
    let mut p = Vec::with_capacity(PARAMS_PER_JOINT * robot.dof());
    for j in &robot.joints {
        let i = j.inertia?;
        let (m, c, t) = (i.mass, i.com, i.tensor);
        let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        let io = |r: usize, s: usize| {
            let delta = if r == s { 1.0 } else { 0.0 };
            t[r][s] + m * (cc * delta - c[r] * c[s])
        };
        p.extend([
            io(0, 0),
            io(0, 1),
            io(0, 2),
            io(1, 1),
            io(1, 2),
            io(2, 2),
            m * c[0],
            m * c[1],
            m * c[2],
            m,
            j.actuator.inertia,
            j.actuator.viscous,
            j.actuator.coulomb,
        ]);
    }
    Some(p)
}

/// The name of standard parameter `k`, e.g. `ZZ2` (1-based joint).
pub fn param_name(k: usize) -> String {
    format!(
        "{}{}",
        PARAM_NAMES[k % PARAMS_PER_JOINT],
        k / PARAMS_PER_JOINT + 1
    )
}
