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
    /// 0 for an exact table. For the nominal table of a calibrated arm, how
    /// far (relative) a target may lie beyond the reach of theta1's and the
    /// elbow's equations and still give starting points: their double roots
    /// are split as if reflected back into reach, so that Newton's method on
    /// the real arm finds both roots it has there.
    pub slack: f64,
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

/// How the position problem of a spherical-wrist arm (`pieper::ik_pieper`)
/// splits into subproblems, by the relation of its first three axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IkPosition {
    /// Axes 2 and 3 parallel: q1 by SP4, q3 by SP3, q2 by SP1.
    Parallel23,
    /// Axes 1 and 2 parallel: q3 by SP4, q2 by SP3, q1 by SP1.
    Parallel12,
    /// Axes 1 and 2 meet: q3 by SP3, then q1 and q2 by SP2.
    Meet12,
    /// Axes 2 and 3 meet: q1 by SP3, then q2 and q3 by SP2.
    Meet23,
    /// Axes 1 and 2 meet, joint 3 prismatic: q3 from a quadratic, then q1
    /// and q2 by SP2.
    Meet12Prismatic3,
    /// Axes 1 and 2 parallel, joint 3 prismatic along them (a SCARA): q3
    /// from the component along the axes, q1 by SP3, q2 by SP1.
    Parallel12Prismatic3,
    /// No pair of the three parallel or meeting: q1 from a quartic (the
    /// intersection of two ellipses, IK-Geo's SP5), then q3 and q2.
    General,
}

impl IkPosition {
    /// Joint 3 is prismatic in this split.
    pub const fn prismatic3(self) -> bool {
        matches!(
            self,
            IkPosition::Meet12Prismatic3 | IkPosition::Parallel12Prismatic3
        )
    }
}

/// A six-joint chain in product-of-exponentials form, the part the
/// subproblem solvers (`pieper`, `three_parallel`) share: `R_0T = R_1 ...
/// R_6 R_6T`, `p_0T = p_01 + R_1 p_12 + ... + R_1 ... R_6 p_6T`, each `R_i` a
/// rotation by `q_i` about the unit axis `h_i` (a prismatic joint: `R_i = I`
/// and `q_i h_i` added to `p_{i-1,i}`), every vector in the base frame at
/// `q = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkChain {
    /// The joint axes `h_1 .. h_6`.
    pub h: [[f64; 3]; 6],
    /// `p_01, p_12, .., p_56, p_6T`, from points on the axes chosen as the
    /// solver needs (a common point of axes that meet).
    pub p: [[f64; 3]; 7],
    /// `R_6T`, the tool's orientation at `q = 0` (row-major).
    pub r6t: [[f64; 3]; 3],
    /// The table describes the robot's chain reversed (tool to base). The
    /// solver inverts the target and reads the joints backwards.
    pub reversed: bool,
    /// 0 for an exact table; for a calibrated arm's nominal table, the
    /// relative reach slack of its subproblems (see `subproblems::ik_sp4`).
    pub slack: f64,
}

/// The constants of the spherical-wrist solver by subproblems
/// (`pieper::ik_pieper`): a six-joint chain whose axes 4, 5, 6 meet in a
/// point (`p_45 = p_56 = 0`; `p_12 = 0` where axes 1 and 2 meet, `p_23 = 0`
/// where axes 2 and 3 meet); reversed, the robot's axes 1, 2, 3 meet (a
/// spherical shoulder).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkPieperTable {
    /// The chain.
    pub chain: IkChain,
    /// How the first three joints are solved.
    pub position: IkPosition,
}

/// The constants of the free-joint solver (`free_joint::ik_free`): a
/// seven-joint revolute chain in product-of-exponentials form at `q = 0`
/// (axes `h`, a point `o` on each, the tool pose), one joint of which is
/// held at a given angle so that the other six form a chain with three axes
/// meeting in a point. The points are chosen so that the coincidences the
/// six-joint solver needs hold for every angle of the free joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkFreeTable {
    /// The joint axes.
    pub h: [[f64; 3]; 7],
    /// A point on each axis.
    pub o: [[f64; 3]; 7],
    /// The tool's orientation at `q = 0` (row-major).
    pub tool_r: [[f64; 3]; 3],
    /// The tool's position at `q = 0`.
    pub tool_p: [f64; 3],
    /// The free joint (0-based).
    pub free: usize,
    /// The split of the six-joint problem.
    pub position: IkPosition,
    /// The six-joint chain is solved reversed (its first three axes meet).
    pub reversed: bool,
}

/// The constants of the three-parallel-axes solver
/// (`three_parallel::ik_three_parallel`): a six-joint revolute chain whose
/// axes 2, 3, 4 are parallel (reversed: the robot's axes 3, 4, 5), with
/// `p_56 = 0` where axes 5 and 6 meet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkParallelTable {
    /// The chain.
    pub chain: IkChain,
    /// Axes 5 and 6 meet (`p_56 = 0`): q1 and q5 come from one SP4 each
    /// instead of a quartic.
    pub decoupled: bool,
}

/// The constants of the general six-joint solver
/// (`raghavan_roth::ik_general`): a revolute chain with no structure the
/// subproblem solvers use, its lengths in units of `length`, and the
/// coefficients of the left side of Raghavan and Roth's 14 equations,
/// derived from the chain by the code generator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkGeneralTable {
    /// The chain, lengths divided by `length` (so that the equations' rows,
    /// of length dimensions 0 to 2, are of one size).
    pub chain: IkChain,
    /// The unit of the chain's lengths (m).
    pub length: f64,
    /// The first joint of the triple the elimination keeps (0-based, chain
    /// order): 2 (joints 3, 4, 5 against joints 1 and 2, the line of axis
    /// 6) or 1 (joints 2, 3, 4 against joints 1 and 6, the line of axis 5).
    /// The hidden variable of the final polynomial is this joint's angle.
    pub hidden: usize,
    /// The six equations are multiplied by the half-angle tangent of the
    /// triple's last joint (else of its middle one) to make the 12x12
    /// matrix.
    pub multiply_last: bool,
    /// The eliminant `det S(t)` is even in the hidden angle for every target
    /// (`f(-t) = f(t)`, as on a CRX-type arm, whose solutions come in pairs
    /// `q_hidden`, `-q_hidden`): the valleys' windows are fitted on one half
    /// of the circle only, the other half's roots their mirrors. Found by
    /// the code generator on random targets.
    pub even: bool,
    /// The arm's mirror symmetry, where it has one of this form: the
    /// configuration `q'_j = m[j][0] q_j + m[j][1]` (each `m[j][0]` 1 or -1,
    /// `m[j][1]` an angle; chain order, the hidden joint's `-q`) has the
    /// pose of `q`, as a CRX-type arm's `(q1 + pi, -q2, pi - q3, q4 + pi, q5,
    /// q6)`. The roots on one half of the hidden angle's circle are then
    /// enough: each solution brings its mirror image. Found by the code
    /// generator on random configurations (the offsets to its solver's
    /// accuracy; `raghavan_roth::ik_general_polish` polishes the images).
    pub mirror: Option<[[f64; 2]; 6]>,
    /// The left side's 14 quantities of the line as functions of the
    /// triple's angles: `left[r][9 a + 3 b + c]` multiplies
    /// `f_a(t_hidden) f_b(t_middle) f_c(t_last)`, with `f = (1, cos, sin)`.
    pub left: [[f64; 27]; 14],
}

/// The constants of the two-joint position solver
/// (`two_joint::ik_two_joint`): the chain in product-of-exponentials form at
/// `q = 0`, `p_0T = p_01 + M_1 (p_12 + M_2 p_2T)` with `M_i` a rotation by
/// `q_i` about the unit axis `h_i`, or (prismatic) `q_i h_i` added.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkTwoTable {
    /// The joint axes `h_1, h_2`.
    pub h: [[f64; 3]; 2],
    /// `p_01` (a point on axis 1), `p_12` (from it to a point on axis 2),
    /// `p_2T` (from that point to the tool origin).
    pub p: [[f64; 3]; 3],
    /// Which joints are prismatic.
    pub prismatic: [bool; 2],
    /// Two unit vectors normal to `h_1` and to each other (used when joint 1
    /// is prismatic).
    pub normal: [[f64; 3]; 2],
    /// The chain's size, `1 + |p_01| + |p_12| + |p_2T|` (m): the scale of
    /// the reach tolerance.
    pub size: f64,
}
