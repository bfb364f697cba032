//! Which closed-form inverse kinematics a robot admits, read off its DH
//! table (the structure, not the robot's name), and the constants the
//! emitted solver needs.
//!
//! A modified-DH table is first rewritten as a standard one: `Rx(alpha_{i-1})
//! Tx(a_{i-1}) Rz(theta_i) Tz(d_i)` regrouped as a fixed base transform
//! `Rx(alpha_0) Tx(a_0)`, standard rows `(theta_i, d_i, a_i, alpha_i)` (the
//! last row taking the tool row's `a` and `alpha`) and a standard tool row
//! `Rz(theta_t) Tz(d_t)`. The families below are stated for standard rows.
//! For six joints, row 6's `a` and `alpha` are constant and move into the
//! tool frame.
//!
//! Families recognised:
//! - **UR type**, six revolute joints: `a1 = 0`, `|sin alpha1| = 1`,
//!   `alpha2 = alpha3 = 0` (three parallel middle axes), `a4 = a5 = 0`,
//!   `|sin alpha4| = |sin alpha5| = 1`, `a2, a3 != 0`, any tool: 8 branches;
//! - **the seed paper's five-joint arm**: the same first five rows and a
//!   tool along z5 (`alpha = a = 0`): a 5-D target (tool point and tool
//!   axis), 8 branches;
//! - **spherical wrist** (Pieper), six joints, rows 4-6 revolute with
//!   `a4 = a5 = 0`, `d5 = 0`, `|sin alpha4| = |sin alpha5| = 1`, and the
//!   first three joints either **PUMA type** (RRR: `|sin alpha1| = 1`,
//!   `alpha2 = 0`, `a2 != 0`, `|sin alpha3| = 1`, any shoulder offset `a1`,
//!   as on ABB's and KUKA's arms) or **Stanford type** (RRP: `a2 = a3 = 0`,
//!   `|sin alpha1| = |sin alpha2| = 1`, `alpha3 = 0`, joint 3 prismatic): 8
//!   branches;
//! - **planar** 2R and 3R chains: every twist 0, a tool row in the plane
//!   (`alpha = 0`), no base transform: 2 branches (3R), the pose-consistent
//!   branch (2R).
//!
//! These DH-aligned families run on specialised kernels. Any other chain is
//! put in product-of-exponentials form (`poe`) and tried on the subproblem
//! decomposition (`decomposition`): six joints with three consecutive axes
//! meeting in a point or parallel, seven joints with one joint held, and
//! three-joint chains off a plane (positioning arms: the tool origin placed,
//! up to 4 solutions, by the position split of the six-joint solver), and
//! four-joint chains whose tool origin lies on axis 4 (a SCARA: that split,
//! then joint 4 by SP1), and five-joint chains whose axes 4 and 5 meet (the
//! six-joint solver with a virtual sixth axis held at 0), and two-joint
//! chains that are not planar 2R (a pan-tilt head, a polar or Cartesian
//! pair: the tool origin placed on the surface it reaches, up to 2
//! solutions). A
//! six-joint table within calibration distance of one of these structures
//! gets the nominal structure's solver, polished by Newton's method.
//! Everything else gets the numeric solver only, and `dhgen check` says why.
//! Equalities hold to `TOLERANCE` (1e-9 rad or m).

use crate::description::{Convention, DhRow, JointKind, Robot};

/// Tolerance of the structural tests.
pub const TOLERANCE: f64 = 1e-9;

/// How far (m) a length may be from 0 for a six-joint table to count as a
/// calibrated instance of the structure with that length 0.
pub const CALIBRATION_LENGTH: f64 = 1e-3;

/// The least reach slack of a calibrated arm's nominal table (UR family and
/// the subproblem solvers; see `IkUrTable::slack`, `subproblems::ik_sp4`):
/// 1 %, far more than calibration offsets move the reach of an arm of
/// ordinary size (see `calibration_slack`).
pub const CALIBRATION_SLACK: f64 = 1e-2;

/// The reach slack of a calibrated arm's nominal table: `CALIBRATION_SLACK`,
/// or five times the relative size of the calibration (the largest length
/// moved over the shortest non-zero length of the nominal table, plus the
/// largest twist moved) where that is more: a small arm's reach moves by
/// more than 1 % under offsets of a fraction of a millimetre.
fn calibration_slack(nominal: &Robot, length: f64, angle: f64) -> f64 {
    let shortest = nominal
        .joints
        .iter()
        .flat_map(|j| [j.dh.a, j.dh.d])
        .chain(nominal.tool.iter().flat_map(|t| [t.a, t.d]))
        .map(f64::abs)
        .filter(|x| *x > CALIBRATION_LENGTH)
        .fold(f64::INFINITY, f64::min);
    let relative = if shortest.is_finite() {
        length / shortest
    } else {
        0.0
    };
    CALIBRATION_SLACK.max(5.0 * (relative + angle))
}

/// How far (rad) a twist may be from a multiple of 90 degrees for a
/// six-joint table to count as a calibrated instance of the structure with
/// that twist.
pub const CALIBRATION_ANGLE: f64 = 1e-2;

pub use dhgen_kernels::tables::{
    IkChain, IkFrame, IkFreeTable, IkGeneralTable, IkParallelTable, IkPieperTable, IkPlanarTable,
    IkPosition, IkTwoTable, IkUrTable, IkWristTable,
};

use crate::decomposition;
use crate::poe::Poe;

/// A recognised closed-form family.
#[derive(Clone, Debug, PartialEq)]
pub enum Family {
    /// Six joints of Universal Robots' geometry.
    UrType,
    /// The paper's five-joint excavator geometry.
    PaperFiveJoint,
    /// Six joints, the last three axes meeting in a point, PUMA-type arm (RRR).
    SphericalWrist,
    /// Six joints, a spherical wrist on a Stanford-type arm (RRP).
    StanfordWrist,
    /// A planar chain of two or three revolute joints.
    Planar,
    /// Six joints, three consecutive axes meeting in a point (at the wrist,
    /// or at the shoulder when `reversed`), any other geometry the split of
    /// `position` allows: the product-of-exponentials solver.
    Pieper {
        /// How the position problem splits.
        position: IkPosition,
        /// The meeting axes are the first three (a spherical shoulder).
        reversed: bool,
    },
    /// Six joints within calibration distance of a solvable structure
    /// (`CALIBRATION_LENGTH`, `CALIBRATION_ANGLE`) but not on it: the
    /// nominal structure's closed form, every branch polished by Newton's
    /// method on the real table.
    Calibrated {
        /// The family of the nominal table.
        nominal: Box<Family>,
        /// The largest length moved to reach it (m).
        length: f64,
        /// The largest twist moved to reach it (rad).
        angle: f64,
        /// The general solver on the real table backs the closed form up
        /// near the nominal structure's singularities (six revolute joints).
        general: bool,
    },
    /// Six revolute joints, three consecutive axes parallel (2-4, or 3-5
    /// when `reversed`), any other geometry: the product-of-exponentials
    /// solver of `three_parallel`.
    ThreeParallel {
        /// Axes 5 and 6 meet (2 and 1 when reversed): no quartic.
        decoupled: bool,
        /// The parallel axes are 3, 4, 5.
        reversed: bool,
    },
    /// Six revolute joints with none of the structures above: Raghavan and
    /// Roth's elimination (`raghavan_roth`), every real solution.
    General {
        /// The first joint of the triple the elimination keeps (0-based,
        /// in the solved chain's order).
        hidden: usize,
        /// The elimination runs on the reversed chain.
        reversed: bool,
        /// The eliminant is even in the hidden angle (solutions in pairs
        /// mirrored in that joint): half its windows are fitted.
        even: bool,
        /// The arm's mirror symmetry was found: the roots of one half of
        /// the hidden angle's circle are solved, each solution brings its
        /// image.
        mirror: bool,
    },
    /// Two joints, not a planar 2R chain (`Planar`): the tool origin placed
    /// at the target's position on the surface it reaches (the rotation is
    /// not used), by `two_joint::ik_two_joint`.
    TwoJoint {
        /// Which joints are prismatic.
        prismatic: [bool; 2],
    },
    /// Three joints, not planar: the tool origin placed at the target's
    /// position (the rotation is not used), by the position split of the
    /// `Pieper` solver (`ik_pieper_position`).
    Positioning {
        /// How the position problem splits.
        position: IkPosition,
    },
    /// Four joints whose tool origin lies on axis 4: the tool origin placed
    /// by joints 1-3 as for `Positioning`, joint 4 turning the tool about
    /// its axis (`ik_pieper_position_roll`).
    PositionRoll {
        /// How the position problem splits.
        position: IkPosition,
    },
    /// Five joints whose axes 4 and 5 meet: joints 1-3 by the position
    /// split, the wrist of the six-joint solver with a virtual sixth axis
    /// held at 0 (`ik_pieper_five`).
    FiveJoint {
        /// How the position problem splits.
        position: IkPosition,
    },
    /// Seven revolute joints, one held at a given angle (`ik_free`), the
    /// other six of the `Pieper` kind.
    FreeJoint {
        /// The free joint (0-based).
        free: usize,
        /// How the six-joint position problem splits.
        position: IkPosition,
        /// The six-joint chain is solved reversed.
        reversed: bool,
    },
}

/// The solver a family uses, with its constants.
#[derive(Clone, Debug, PartialEq)]
pub enum Solver {
    /// The UR / paper solver.
    Ur(IkUrTable),
    /// The spherical-wrist solver.
    Wrist(IkWristTable),
    /// The planar solver.
    Planar(IkPlanarTable),
    /// The product-of-exponentials solver for three axes meeting in a point.
    Pieper(IkPieperTable),
    /// The three-parallel-axes solver.
    Parallel(IkParallelTable),
    /// The seven-joint solver with one joint held.
    Free(IkFreeTable),
    /// The nominal structure's solver, polished on the real table; and the
    /// real table's general-solver table (six revolute joints), asked where
    /// the polished set is in doubt.
    Calibrated(Box<Solver>, Option<Box<IkGeneralTable>>),
    /// The general six-joint solver (its table is large: boxed).
    General(Box<IkGeneralTable>),
    /// The two-joint position solver.
    TwoJoint(IkTwoTable),
    /// The three-joint position solver (a padded six-joint table).
    Positioning(IkPieperTable),
    /// The four-joint position-and-roll solver (a padded six-joint table).
    PositionRoll(IkPieperTable),
    /// The five-joint solver (a padded six-joint table).
    FiveJoint(IkPieperTable),
}

impl Solver {
    /// As a calibrated arm's nominal solver: whether its set, where in
    /// doubt, is also completed by the nominal at nudged targets
    /// (`dhgen_kernels::calibrated::ik_calibrated`'s `nudge`): for three axes
    /// meeting in a point, on whose near-real table the general solver's
    /// elimination nearly degenerates.
    pub fn calibrated_nudge(&self) -> bool {
        matches!(self, Solver::Pieper(_))
    }
}

impl Family {
    /// A short description.
    pub fn describe(&self) -> String {
        let text = match self {
            Family::UrType => {
                "UR type (6R, three parallel middle axes, wrist offsets): closed form, 8 branches"
            }
            Family::PaperFiveJoint => {
                "the paper's five-joint arm (UR geometry without the wrist roll, tool along z5): closed form for a 5-D target (point + tool axis), 8 branches"
            }
            Family::SphericalWrist => {
                "spherical wrist, PUMA type (6R, last three axes intersect; Pieper): closed form, 8 branches"
            }
            Family::StanfordWrist => {
                "spherical wrist, Stanford type (RRP arm, last three axes intersect; Pieper): closed form, 8 branches"
            }
            Family::Planar => "planar chain (all twists 0): closed form, elbow up and down",
            Family::Calibrated {
                nominal,
                length,
                angle,
                general,
            } => {
                let backup = if *general {
                    "; near its singularities also the general 6R solver on the real table"
                } else {
                    ""
                };
                return format!(
                    "calibrated: within {length:.1e} m and {angle:.1e} rad of a solvable table; its closed form ({}), every branch polished by Newton's method on the real table (non-converging branches dropped){backup}",
                    nominal.describe()
                );
            }
            Family::ThreeParallel {
                decoupled,
                reversed,
            } => {
                let (axes, pair) = if *reversed {
                    ("3, 4, 5", "1 and 2")
                } else {
                    ("2, 3, 4", "5 and 6")
                };
                let how = if *decoupled {
                    format!("axes {pair} meet: q1 and the wrist by SP4")
                } else {
                    "q1 and the wrist from a quartic".to_string()
                };
                return format!(
                    "axes {axes} parallel, {how}: closed form by subproblems (product of exponentials), up to 8 branches"
                );
            }
            Family::General {
                hidden,
                reversed,
                even,
                mirror,
            } => {
                // The hidden joint in the robot's numbering.
                let joint = if *reversed { 6 - hidden } else { hidden + 1 };
                let mirror = match (even, mirror) {
                    (true, true) => format!(
                        "; even in it, the solutions in mirrored pairs (joint {joint} negated): half of them solved, each bringing its image"
                    ),
                    (true, false) => format!("; even in joint {joint}"),
                    _ => String::new(),
                };
                return format!(
                    "no three consecutive axes meeting or parallel: general 6R by Raghavan-Roth elimination (a degree-16 polynomial in the half-angle tangent of joint {joint}{mirror}), every real solution (up to 16), polished by Newton's method"
                );
            }
            Family::FreeJoint {
                free,
                position,
                reversed,
            } => {
                let six = Family::Pieper {
                    position: *position,
                    reversed: *reversed,
                }
                .describe();
                return format!(
                    "seven joints, joint {} held at a given angle (ik_free); the other six, numbered without it: {six}",
                    free + 1
                );
            }
            Family::Pieper { position, reversed } => {
                let place = if *reversed {
                    "axes 1, 2, 3 meet (spherical shoulder; solved on the reversed chain)"
                } else {
                    "axes 4, 5, 6 meet (spherical wrist)"
                };
                // The table's axes 1, 2, 3 are the robot's 6, 5, 4 when reversed.
                let arm = position_words(*position, |i| if *reversed { 7 - i } else { i });
                return format!(
                    "{place}, {arm}: closed form by subproblems (product of exponentials), up to 8 branches"
                );
            }
            Family::FiveJoint { position } => {
                return format!(
                    "five joints, axes 4 and 5 meet, {}: closed form by subproblems with a virtual sixth axis held at 0, up to 8 solutions (targets the arm cannot reach have none)",
                    position_words(*position, |i| i)
                );
            }
            Family::PositionRoll { position } => {
                return format!(
                    "four joints, the tool origin on axis 4, {}: the tool origin by subproblems, joint 4 by SP1, up to 4 solutions (targets whose rotation the arm cannot reach have none)",
                    position_words(*position, |i| i)
                );
            }
            Family::TwoJoint { prismatic } => {
                let kind = |p: bool| if p { 'P' } else { 'R' };
                return format!(
                    "two-joint chain ({}{}, not planar 2R): the tool origin on the surface it reaches by subproblems, up to 2 solutions (the target's rotation is not used; a target off the surface has none)",
                    kind(prismatic[0]),
                    kind(prismatic[1])
                );
            }
            Family::Positioning { position } => {
                return format!(
                    "positioning arm (3 joints, not planar), {}: the tool origin at the target's position by subproblems, up to 4 solutions (the target's rotation is not used)",
                    position_words(*position, |i| i)
                );
            }
        };
        text.to_string()
    }
}

/// How the first three axes of a position problem relate, in the robot's
/// numbering (`axis` maps the table's 1, 2, 3 to it).
fn position_words(position: IkPosition, axis: impl Fn(usize) -> usize) -> String {
    let (i, j, relation) = match position {
        IkPosition::Parallel23 => (2, 3, "parallel"),
        IkPosition::Parallel12 => (1, 2, "parallel"),
        IkPosition::Meet12 => (1, 2, "meet"),
        IkPosition::Meet23 => (2, 3, "meet"),
        IkPosition::Meet12Prismatic3 => (1, 2, "meet"),
        IkPosition::Parallel12Prismatic3 => (1, 2, "parallel"),
        IkPosition::General => (1, 3, "in general position"),
    };
    let (i, j) = (axis(i).min(axis(j)), axis(i).max(axis(j)));
    let mut arm = if position == IkPosition::General {
        format!("axes {i} to {j} {relation} (a quartic)")
    } else {
        format!("axes {i} and {j} {relation}")
    };
    if position.prismatic3() {
        arm += &format!(", joint {} prismatic", axis(3));
    }
    arm
}

type M4 = nalgebra::Matrix4<f64>;

/// `Rx(alpha) Tx(a)` (the two commute).
pub(crate) fn x_screw(alpha: f64, a: f64) -> M4 {
    let mut m =
        nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::x_axis(), alpha).to_homogeneous();
    m[(0, 3)] = a;
    m
}

/// `Rz(theta) Tz(d)` (the two commute).
pub(crate) fn z_screw(theta: f64, d: f64) -> M4 {
    let mut m =
        nalgebra::Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), theta).to_homogeneous();
    m[(2, 3)] = d;
    m
}

/// The inverse of a rigid transform, top three rows.
fn inverse_frame(t: &M4) -> IkFrame {
    let r_t = t.fixed_view::<3, 3>(0, 0).transpose();
    let p = -(r_t * t.fixed_view::<3, 1>(0, 3));
    core::array::from_fn(|i| [r_t[(i, 0)], r_t[(i, 1)], r_t[(i, 2)], p[i]])
}

fn is_identity(t: &M4) -> bool {
    (t - M4::identity()).amax() < TOLERANCE
}

/// A robot's chain in standard DH form: rows and joint kinds, the fixed base
/// transform and the standard tool row (`Rz Tz Tx Rx`).
struct StandardChain {
    rows: Vec<DhRow>,
    kinds: Vec<JointKind>,
    base: M4,
    tool: DhRow,
}

const NO_TOOL: DhRow = DhRow {
    alpha: 0.0,
    a: 0.0,
    d: 0.0,
    theta: 0.0,
};

/// The regrouping of the module documentation: modified rows become a base
/// transform, standard rows and a standard tool row.
fn standard_chain(robot: &Robot) -> StandardChain {
    let kinds = robot.joints.iter().map(|j| j.kind).collect();
    let tool = robot.tool.unwrap_or(NO_TOOL);
    match robot.convention {
        Convention::Standard => StandardChain {
            rows: robot.joints.iter().map(|j| j.dh).collect(),
            kinds,
            base: M4::identity(),
            tool,
        },
        Convention::Modified => {
            let n = robot.dof();
            let rows = (0..n)
                .map(|i| {
                    let next = robot.joints.get(i + 1).map_or(tool, |j| j.dh);
                    DhRow {
                        alpha: next.alpha,
                        a: next.a,
                        d: robot.joints[i].dh.d,
                        theta: robot.joints[i].dh.theta,
                    }
                })
                .collect();
            let first = robot.joints[0].dh;
            StandardChain {
                rows,
                kinds,
                base: x_screw(first.alpha, first.a),
                tool: DhRow {
                    alpha: 0.0,
                    a: 0.0,
                    d: tool.d,
                    theta: tool.theta,
                },
            }
        }
    }
}

impl StandardChain {
    /// The base and tool frames the 5R/6R solvers take (inverted); for six
    /// joints row 6's `Tx(a6) Rx(alpha6)` joins the tool.
    fn frames(&self) -> (IkFrame, IkFrame) {
        let n = self.rows.len();
        let t = self.tool;
        let mut tool = z_screw(t.theta, t.d) * x_screw(t.alpha, t.a);
        if n == 6 {
            tool = x_screw(self.rows[5].alpha, self.rows[5].a) * tool;
        }
        (inverse_frame(&self.base), inverse_frame(&tool))
    }

    /// The product-of-exponentials form of the chain.
    fn poe(&self) -> Poe {
        let prismatic = self
            .kinds
            .iter()
            .map(|k| *k == JointKind::Prismatic)
            .collect();
        Poe::from_frames(self.base, &self.rows, prismatic, &self.tool)
    }

    fn offsets(&self) -> ([f64; 6], [f64; 6]) {
        let mut theta = [0.0; 6];
        let mut d = [0.0; 6];
        for (i, r) in self.rows.iter().enumerate().take(6) {
            theta[i] = r.theta;
            d[i] = r.d;
        }
        (theta, d)
    }
}

fn zero(x: f64) -> bool {
    x.abs() < TOLERANCE
}

fn right_angle(x: f64) -> Option<f64> {
    zero(x.cos()).then(|| x.sin().signum())
}

fn no_twist(x: f64) -> bool {
    zero(x.sin()) && x.cos() > 0.0
}

/// The family of `robot` and its solver, or why it has none.
pub fn recognise(robot: &Robot) -> Result<(Family, Solver), String> {
    recognise_with(robot, None)
}

/// As `recognise`, with the free joint of a seven-joint arm chosen (0-based;
/// `None`: the first that leaves a closed form, see
/// `decomposition::free_joint`).
pub fn recognise_with(
    robot: &Robot,
    free_joint: Option<usize>,
) -> Result<(Family, Solver), String> {
    let n = robot.dof();
    let chain = standard_chain(robot);
    if n == 7 {
        return decomposition::free_joint(&chain.poe(), free_joint).map(|t| {
            let family = Family::FreeJoint {
                free: t.free,
                position: t.position,
                reversed: t.reversed,
            };
            (family, Solver::Free(t))
        });
    }
    if n == 2 || n == 3 {
        let revolute = chain.kinds.iter().all(|k| *k == JointKind::Revolute);
        let planar = if !revolute {
            Err("a prismatic joint (the planar family is revolute)".to_string())
        } else if !is_identity(&chain.base) {
            Err("a base transform (alpha0 or a0 != 0)".to_string())
        } else {
            planar(&chain)
        };
        if planar.is_ok() {
            return planar;
        }
        if n == 2 {
            let poe = chain.poe();
            return decomposition::two_joint(&poe)
                .map(|t| {
                    (
                        Family::TwoJoint {
                            prismatic: t.prismatic,
                        },
                        Solver::TwoJoint(t),
                    )
                })
                .map_err(|why| {
                    format!(
                        "not planar ({}), and no two-joint closed form ({why})",
                        planar.unwrap_err()
                    )
                });
        }
        // Three joints off a plane: a positioning arm.
        return decomposition::positioning(&chain.poe())
            .map(|t| {
                (
                    Family::Positioning {
                        position: t.position,
                    },
                    Solver::Positioning(t),
                )
            })
            .map_err(|why| {
                format!(
                    "not planar ({}), and no position split ({why})",
                    planar.unwrap_err()
                )
            });
    }
    if n == 4 {
        return decomposition::position_roll(&chain.poe()).map(|t| {
            (
                Family::PositionRoll {
                    position: t.position,
                },
                Solver::PositionRoll(t),
            )
        });
    }
    if !(n == 5 || n == 6) {
        return Err(format!("{n} joints: the closed forms take 2 to 7 joints"));
    }
    let ur = ur(&chain);
    if n == 5 {
        return ur.or_else(|paper| {
            decomposition::five_joint(&chain.poe())
                .map(|t| {
                    (
                        Family::FiveJoint {
                            position: t.position,
                        },
                        Solver::FiveJoint(t),
                    )
                })
                .map_err(|why| format!("not the paper's geometry ({paper}), and {why}"))
        });
    }
    six_joint(&chain, ur)
        .or_else(|why| match snapped(robot) {
            Some((nominal, length, angle)) => {
                // The nominal's solvers that mark their set in doubt near
                // the structure's singularities (the UR kernel and the
                // subproblem solvers; the DH-aligned spherical-wrist kernel
                // has no reach slack nor doubt, so a calibrated PUMA-type arm
                // takes the subproblem solver of its structure instead).
                let nominal_chain = standard_chain(&nominal);
                self::ur(&nominal_chain)
                    .or_else(|why| six_joint_decomposed(&nominal_chain, why))
                    .map(|(family, mut solver)| {
                        let slack = calibration_slack(&nominal, length, angle);
                        match &mut solver {
                            Solver::Ur(t) => t.slack = slack,
                            Solver::Pieper(t) => t.chain.slack = slack,
                            Solver::Parallel(t) => t.chain.slack = slack,
                            _ => {}
                        }
                        // The fallback near the nominal structure's
                        // singularities: the general solver on the real table.
                        let general = decomposition::general(&chain.poe()).ok().map(Box::new);
                        let family = Family::Calibrated {
                            nominal: Box::new(family),
                            length,
                            angle,
                            general: general.is_some(),
                        };
                        (family, Solver::Calibrated(Box::new(solver), general))
                    })
                    .map_err(|_| why)
            }
            None => Err(why),
        })
        .or_else(|why| {
            decomposition::general(&chain.poe())
                .map(|t| {
                    let family = Family::General {
                        hidden: t.hidden,
                        reversed: t.chain.reversed,
                        even: t.even,
                        mirror: t.mirror.is_some(),
                    };
                    (family, Solver::General(Box::new(t)))
                })
                .map_err(|general| format!("{why}; general 6R: {general}"))
        })
}

/// The table with every twist within `CALIBRATION_ANGLE` of a multiple of 90
/// degrees set to it and every length (`a`, and `d` of a revolute joint)
/// within `CALIBRATION_LENGTH` of 0 set to 0 (a `d` along an axis parallel
/// to the next carried to the next joint's offset, which moves nothing),
/// with the largest length and twist moved; `None` when nothing changes.
///
/// Entries that do not place a joint axis relative to another are left as
/// they are: the tool row, the offset along the first axis and along the
/// last, and the twist and length after the last axis (standard: row n's a
/// and alpha) or before the first (modified: row 1's). They are part of the
/// base or tool transform, which every solver takes as it is, and moving
/// them would move the nominal arm's tool by the lever arm behind them
/// (a 0.5 m tool behind a twist 0.007 rad off: 3.5 mm).
fn snapped(robot: &Robot) -> Option<(Robot, f64, f64)> {
    let quarter = std::f64::consts::FRAC_PI_2;
    let (mut length, mut angle) = (0.0f64, 0.0f64);
    // A row's twist and length snapped: the amounts moved.
    let snap_row = |r: &mut DhRow| -> (f64, f64) {
        let k = (r.alpha / quarter).round() * quarter;
        let da = (r.alpha - k).abs();
        let mut moved = (0.0, 0.0);
        if da > 0.0 && da < CALIBRATION_ANGLE {
            r.alpha = k;
            moved.1 = da;
        }
        if r.a.abs() > 0.0 && r.a.abs() < CALIBRATION_LENGTH {
            moved.0 = r.a.abs();
            r.a = 0.0;
        }
        moved
    };
    let mut nominal = robot.clone();
    let n = nominal.joints.len();
    let modified = nominal.convention == Convention::Modified;
    // The nominal twist between axes i and i + 1: row i's (standard, snapped
    // by then) or row i + 1's (modified, snapped as it will be).
    let twist_after = |nominal: &Robot, i: usize| -> Option<f64> {
        let alpha = nominal
            .joints
            .get(if modified { i + 1 } else { i })?
            .dh
            .alpha;
        let k = (alpha / quarter).round() * quarter;
        ((alpha - k).abs() < CALIBRATION_ANGLE).then_some(k)
    };
    // A small offset along an axis parallel to the next one (nominal twist
    // 0 or pi) slides along both: it is carried to the next joint's offset,
    // times the twist's cosine, which moves nothing (a translation along an
    // axis commutes with a rotation about a parallel one). Only offsets
    // that cannot be carried count as moved.
    let (mut carry, mut carried) = (0.0, false);
    for i in 0..n {
        let revolute = nominal.joints[i].kind == JointKind::Revolute;
        // Standard rows place axis i + 1 from axis i by (a_i, alpha_i);
        // modified rows place axis i from axis i - 1.
        let placing = if modified { i > 0 } else { i + 1 < n };
        if placing {
            let (dl, da) = snap_row(&mut nominal.joints[i].dh);
            (length, angle) = (length.max(dl), angle.max(da));
        }
        nominal.joints[i].dh.d += carry;
        carry = 0.0;
        let d = nominal.joints[i].dh.d;
        if revolute && i > 0 && i + 1 < n && d != 0.0 && d.abs() < CALIBRATION_LENGTH {
            nominal.joints[i].dh.d = 0.0;
            let parallel = twist_after(&nominal, i)
                .map(f64::cos)
                .filter(|c| c.abs() > 0.5 && nominal.joints[i + 1].kind == JointKind::Revolute);
            match parallel {
                Some(c) => (carry, carried) = (c.round() * d, true),
                None => length = length.max(d.abs()),
            }
        }
    }
    (length > 0.0 || angle > 0.0 || carried).then_some((nominal, length, angle))
}

/// The six-joint closed forms in order: the UR family (`ur`, already
/// tried), the DH-aligned wrists, the subproblem decomposition.
fn six_joint(
    chain: &StandardChain,
    ur: Result<(Family, Solver), String>,
) -> Result<(Family, Solver), String> {
    ur.or_else(|why| {
        wrist(chain).map_err(|w| {
            format!("not the UR geometry ({why}) nor a DH-aligned spherical wrist ({w})")
        })
    })
    .or_else(|why| six_joint_decomposed(chain, why))
}

/// A six-joint chain's solver from the general decomposition: three axes
/// meeting in a point (Pieper), else three parallel; `why` says why the
/// DH-aligned kernels did not take it.
fn six_joint_decomposed(chain: &StandardChain, why: String) -> Result<(Family, Solver), String> {
    let poe = chain.poe();
    decomposition::six_joint(&poe)
            .map(|t| {
                let family = Family::Pieper {
                    position: t.position,
                    reversed: t.chain.reversed,
                };
                (family, Solver::Pieper(t))
            })
            .or_else(|meeting| {
                decomposition::three_parallel(&poe)
                    .map(|t| {
                        let family = Family::ThreeParallel {
                            decoupled: t.decoupled,
                            reversed: t.chain.reversed,
                        };
                        (family, Solver::Parallel(t))
                    })
                    .map_err(|parallel| {
                        format!(
                            "{why}; in general form: three axes meeting {meeting}; three parallel {parallel}"
                        )
                    })
            })
}

fn ur(chain: &StandardChain) -> Result<(Family, Solver), String> {
    let n = chain.rows.len();
    let row = |i: usize| chain.rows[i];
    let mut why = Vec::new();
    if chain.kinds.iter().any(|k| *k != JointKind::Revolute) {
        why.push("a prismatic joint");
    }
    if !zero(row(0).a) {
        why.push("a1 != 0");
    }
    let s1 = right_angle(row(0).alpha);
    if s1.is_none() {
        why.push("alpha1 is not +-90");
    }
    if !no_twist(row(1).alpha) || !no_twist(row(2).alpha) {
        why.push("axes 2, 3, 4 are not parallel with alpha2 = alpha3 = 0");
    }
    if zero(row(1).a) || zero(row(2).a) {
        why.push("a2 or a3 is 0");
    }
    if !zero(row(3).a) || !zero(row(4).a) {
        why.push("a4 or a5 != 0");
    }
    let s4 = right_angle(row(3).alpha);
    let s5 = right_angle(row(4).alpha);
    if s4.is_none() || s5.is_none() {
        why.push("alpha4 or alpha5 is not +-90");
    }
    if n == 5 && (!zero(chain.tool.a) || !no_twist(chain.tool.alpha)) {
        why.push("the tool row is not along z5 (alpha = a = 0)");
    }
    if !why.is_empty() {
        return Err(why.join("; "));
    }
    let (theta, d) = chain.offsets();
    let (base_inv, tool_inv) = chain.frames();
    let family = if n == 6 {
        Family::UrType
    } else {
        Family::PaperFiveJoint
    };
    Ok((
        family,
        Solver::Ur(IkUrTable {
            theta,
            d,
            a2: row(1).a,
            a3: row(2).a,
            s1: s1.unwrap_or(1.0),
            s4: s4.unwrap_or(1.0),
            s5: s5.unwrap_or(1.0),
            base_inv,
            tool_inv,
            slack: 0.0,
        }),
    ))
}

fn wrist(chain: &StandardChain) -> Result<(Family, Solver), String> {
    let row = |i: usize| chain.rows[i];
    let revolute = |i: usize| chain.kinds[i] == JointKind::Revolute;
    let mut why = Vec::new();
    let s1 = right_angle(row(0).alpha);
    let s4 = right_angle(row(3).alpha);
    let s5 = right_angle(row(4).alpha);
    if !(0..6).all(|i| i == 2 || revolute(i)) {
        why.push("joints 1, 2, 4, 5, 6 must be revolute");
    }
    if s1.is_none() {
        why.push("alpha1 not +-90");
    }
    if s4.is_none() || s5.is_none() {
        why.push("alpha4 or alpha5 not +-90");
    }
    if !zero(row(3).a) || !zero(row(4).a) || !zero(row(4).d) {
        why.push("the last three axes do not meet (a4, a5, d5 must be 0)");
    }
    let prismatic3 = !revolute(2);
    let sm = if prismatic3 {
        // Stanford type: axes 1 and 2 meet at right angles, joint 3 slides along z2.
        if !zero(row(1).a) || !zero(row(2).a) || !no_twist(row(2).alpha) {
            why.push("Stanford type (joint 3 prismatic) needs a2 = a3 = 0 and alpha3 = 0");
        }
        right_angle(row(1).alpha).or_else(|| {
            why.push("Stanford type needs alpha2 = +-90");
            None
        })
    } else {
        if !no_twist(row(1).alpha) || zero(row(1).a) {
            why.push("alpha2 != 0 or a2 = 0");
        }
        right_angle(row(2).alpha).or_else(|| {
            why.push("alpha3 not +-90");
            None
        })
    };
    if !why.is_empty() {
        return Err(why.join("; "));
    }
    let (theta, d) = chain.offsets();
    let (base_inv, tool_inv) = chain.frames();
    let one = |s: Option<f64>| s.unwrap_or(1.0);
    Ok((
        if prismatic3 {
            Family::StanfordWrist
        } else {
            Family::SphericalWrist
        },
        Solver::Wrist(IkWristTable {
            theta,
            d,
            a1: row(0).a,
            a2: row(1).a,
            a3: row(2).a,
            prismatic3,
            s: [one(s1), one(sm), one(s4), one(s5)],
            base_inv,
            tool_inv,
        }),
    ))
}

fn planar(chain: &StandardChain) -> Result<(Family, Solver), String> {
    if chain.rows.iter().any(|r| !no_twist(r.alpha)) {
        return Err("a 2R/3R chain whose twists are not all 0 (not planar)".into());
    }
    let tool = chain.tool;
    if !no_twist(tool.alpha) {
        return Err("the tool row leaves the plane (alpha != 0)".into());
    }
    if chain.rows.iter().take(2).any(|r| zero(r.a)) {
        return Err("a planar chain with a1 or a2 = 0".into());
    }
    let mut theta = [0.0; 3];
    let mut a = [0.0; 3];
    for (i, r) in chain.rows.iter().enumerate() {
        theta[i] = r.theta;
        a[i] = r.a;
    }
    Ok((
        Family::Planar,
        Solver::Planar(IkPlanarTable {
            theta,
            a,
            tool: [tool.alpha, tool.a, tool.d, tool.theta],
        }),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same arm in the modified convention: row `i` takes the standard
    /// row `i - 1`'s twist and length (the last ones become the tool row).
    fn to_modified(r: &Robot) -> Robot {
        let mut m = r.clone();
        m.convention = Convention::Modified;
        for i in 0..r.dof() {
            let before = i.checked_sub(1).map(|k| r.joints[k].dh);
            m.joints[i].dh.alpha = before.map_or(0.0, |b| b.alpha);
            m.joints[i].dh.a = before.map_or(0.0, |b| b.a);
        }
        let last = r.joints[r.dof() - 1].dh;
        m.tool = Some(DhRow {
            alpha: last.alpha,
            a: last.a,
            d: 0.0,
            theta: 0.0,
        });
        m
    }

    /// A UR5 whose `d2`, `d3` are calibration-sized while its axes 2-4 stay
    /// exactly parallel is the same arm as the one with both carried to `d4`:
    /// the snapped table has them 0, reports nothing moved, and has the real
    /// table's forward kinematics (product of exponentials of each, at random
    /// configurations); with a twist also off by 1e-4 only that twist counts
    /// as moved. Both conventions; and the nominal table is the UR type's.
    #[test]
    fn offsets_along_parallel_axes_are_carried_not_dropped() {
        let mut r = crate::description::load("../robots/ur5.yaml")
            .expect("ur5 loads")
            .robot;
        r.joints[1].dh.d = 3e-4;
        r.joints[2].dh.d = -2e-4;
        for real in [r.clone(), to_modified(&r)] {
            let (nominal, length, angle) = snapped(&real).expect("the offsets change");
            assert_eq!((length, angle), (0.0, 0.0), "{:?}", real.convention);
            assert!(nominal.joints[1..3].iter().all(|j| j.dh.d == 0.0));
            assert!(ur(&standard_chain(&nominal)).is_ok());
            let (a, b) = (standard_chain(&real).poe(), standard_chain(&nominal).poe());
            for k in 0..20 {
                let q: Vec<f64> = (0..6)
                    .map(|j| ((7 * k + 3 * j) as f64 * 0.37).sin() * 3.0)
                    .collect();
                let d = (a.fk(&q) - b.fk(&q)).abs().max();
                assert!(d < 1e-12, "{:?}: {d:e} at {q:?}", real.convention);
            }
        }
        let mut tilted = r.clone();
        tilted.joints[1].dh.alpha += 1e-4;
        let (_, length, angle) = snapped(&tilted).expect("the twist moves");
        assert_eq!(length, 0.0);
        assert!((angle - 1e-4).abs() < 1e-12, "{angle}");
    }
}
