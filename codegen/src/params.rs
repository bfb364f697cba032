//! The standard inertial parameters of a description: the layout
//! (`dhgen_kernels::params`, the one definition) and the conversion of the
//! YAML's centre-of-mass data into it and back.

pub use dhgen_kernels::params::{
    FC, FV, IA, JointParams, M, MX, MY, MZ, PARAM_NAMES, PARAMS_PER_JOINT, XX, XY, XZ, YY, YZ, ZZ,
    flat_index,
};

use crate::description::{Actuator, Inertia, Robot};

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

/// The description's terms of one joint's block of standard parameters:
/// the inverse of [`standard_params`], mass, centre of mass `h / m` and the
/// tensor about it `I_o - m (|c|^2 1 - c c^T)`. A block without positive
/// mass keeps its tensor about the frame origin (the centre at the origin).
pub fn joint_terms(p: &[f64]) -> (Inertia, Actuator) {
    let m = p[M];
    let c = if m > 0.0 {
        [p[MX] / m, p[MY] / m, p[MZ] / m]
    } else {
        [0.0; 3]
    };
    let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    let io = [
        [p[XX], p[XY], p[XZ]],
        [p[XY], p[YY], p[YZ]],
        [p[XZ], p[YZ], p[ZZ]],
    ];
    let tensor = std::array::from_fn(|r| {
        std::array::from_fn(|s| {
            let delta = if r == s { 1.0 } else { 0.0 };
            io[r][s] - m * (cc * delta - c[r] * c[s])
        })
    });
    (
        Inertia {
            mass: m,
            com: c,
            tensor,
        },
        Actuator {
            inertia: p[IA],
            viscous: p[FV],
            coulomb: p[FC],
        },
    )
}
