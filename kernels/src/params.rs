//! The standard inertial parameters: 13 per joint, joint after joint, the
//! one layout every part of dhgen uses (the generated `PARAMS`, the
//! regressor's columns, the runtime's `JointParams`, identification).
//!
//! Per joint i, in frame i: the inertia tensor of link i about the origin of
//! frame i (`XX XY XZ YY YZ ZZ`, kg m^2), its first moment (`MX MY MZ` =
//! mass times centre of mass, kg m), its mass `M` (kg), the rotor inertia
//! `IA` reflected to the joint (kg m^2 or kg), and the friction
//! coefficients `FV` (viscous) and `FC` (Coulomb) of `FV qd + FC sign(qd)`.

/// Parameters per joint.
pub const PARAMS_PER_JOINT: usize = 13;

/// The parameters of one joint, in [`PARAM_NAMES`] order.
pub type JointParams = [f64; PARAMS_PER_JOINT];

/// The names of one joint's parameters, in vector order.
pub const PARAM_NAMES: [&str; PARAMS_PER_JOINT] = [
    "XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M", "IA", "FV", "FC",
];

/// Index of `XX` in a joint's block.
pub const XX: usize = 0;
/// Index of `XY`.
pub const XY: usize = 1;
/// Index of `XZ`.
pub const XZ: usize = 2;
/// Index of `YY`.
pub const YY: usize = 3;
/// Index of `YZ`.
pub const YZ: usize = 4;
/// Index of `ZZ`.
pub const ZZ: usize = 5;
/// Index of `MX`.
pub const MX: usize = 6;
/// Index of `MY`.
pub const MY: usize = 7;
/// Index of `MZ`.
pub const MZ: usize = 8;
/// Index of the mass `M`.
pub const M: usize = 9;
/// Index of the rotor inertia `IA`.
pub const IA: usize = 10;
/// Index of the viscous friction coefficient `FV`.
pub const FV: usize = 11;
/// Index of the Coulomb friction coefficient `FC`.
pub const FC: usize = 12;

/// The flat index of parameter `k` (one of the constants above) of joint
/// `joint` (0-based) in the whole robot's vector.
#[inline]
pub const fn flat_index(joint: usize, k: usize) -> usize {
    PARAMS_PER_JOINT * joint + k
}
