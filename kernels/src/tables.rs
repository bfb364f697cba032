//! The constant tables of the closed-form solvers, read off a DH table by
//! dhgen's code generator and written into the module of a robot of that
//! family as a `const`.

/// A rigid transform as the top three rows of its 4x4 matrix.
pub type IkFrame = [[f64; 4]; 3];

/// The constants of the UR-family solver (`ur::ik_ur`), read off the DH table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkUrTable {
    /// Joint angle offsets theta_i (q_i + theta_i is the DH angle).
    pub theta: [f64; 6],
    /// d_i.
    pub d: [f64; 6],
    /// a_2 and a_3 (the two parallel links).
    pub a2: f64,
    /// See `a2`.
    pub a3: f64,
    /// sin alpha_1, sin alpha_4, sin alpha_5 (each +1 or -1).
    pub s1: f64,
    /// See `s1`.
    pub s4: f64,
    /// See `s1`.
    pub s5: f64,
    /// The inverse of the fixed transform from the robot's base to the base
    /// of the standard chain (identity for a standard DH table).
    pub base_inv: IkFrame,
    /// The inverse of the fixed transform from the last standard DH frame to
    /// the tool frame.
    pub tool_inv: IkFrame,
}

/// The constants of the spherical-wrist solver (`wrist::ik_wrist`), read off the DH table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkWristTable {
    /// Joint angle offsets theta_i.
    pub theta: [f64; 6],
    /// d_i (for the prismatic joint 3, the constant part of d3).
    pub d: [f64; 6],
    /// a_1, the shoulder offset.
    pub a1: f64,
    /// a_2, a_3 (PUMA type; 0 for the Stanford type).
    pub a2: f64,
    /// See `a2`.
    pub a3: f64,
    /// Joint 3 is prismatic (the Stanford type) rather than revolute (PUMA type).
    pub prismatic3: bool,
    /// sin alpha_1; sin alpha_3 (PUMA type) or sin alpha_2 (Stanford type);
    /// sin alpha_4; sin alpha_5 (each +1 or -1).
    pub s: [f64; 4],
    /// The inverse of the fixed transform from the robot's base to the base
    /// of the standard chain (identity for a standard DH table).
    pub base_inv: IkFrame,
    /// The inverse of the fixed transform from the last standard DH frame to
    /// the tool frame.
    pub tool_inv: IkFrame,
}

/// The constants of the planar solver (`planar::ik_planar`), read off the DH table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkPlanarTable {
    /// Joint angle offsets theta_i (unused entries 0).
    pub theta: [f64; 3],
    /// Link lengths a_i (unused entries 0).
    pub a: [f64; 3],
    /// The tool row `[alpha (0), a, d, theta]`.
    pub tool: [f64; 4],
}
