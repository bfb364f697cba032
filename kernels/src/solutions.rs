//! The result of a closed-form inverse-kinematics query, shared by every
//! closed-form family: a fixed-capacity set of solutions with their branch
//! flags, limit status and (five-joint arms) roll error, and the wrapping of
//! angles into the joint limits.

/// Solutions closer than this (rad, or m) in every joint are one: branches
/// that meet at a boundary are merged.
pub const IK_SAME: f64 = 1e-9;

/// As `IK_SAME`, for solutions refined near a singular configuration of the
/// structure (`subproblems::IK_ROUGH`): there the arm moves along a singular
/// direction without moving the tool to first order, and branches that meet
/// come out of the refinement up to about the square root of rounding apart
/// (4.6e-9 seen on a spherical shoulder with joint 2 at 0). Within it they
/// are one solution.
pub const IK_ROUGH_SAME: f64 = 1e-6;

/// Most solutions the structured closed-form solvers return (2 x 2 x 2
/// branches); the general six-joint solver returns up to
/// `raghavan_roth::IK_GENERAL_SOLUTIONS`.
pub const MAX_IK_SOLUTIONS: usize = 8;

/// Which branch a closed-form solution is on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IkBranch {
    /// The second solution of theta1 (the paper's "shoulder right").
    pub shoulder: bool,
    /// The negative root for theta5 (the paper's "bucket down" / wrist flip).
    pub wrist: bool,
    /// The negative root for theta3 ("elbow down").
    pub elbow: bool,
}

/// The solutions of one closed-form query for `N` joints, at most `M` of
/// them (8 for the structured solvers, 16 for the general six-joint arm):
/// fixed capacity, no allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolutionSet<const N: usize, const M: usize = MAX_IK_SOLUTIONS> {
    q: [[f64; N]; M],
    branch: [Option<IkBranch>; M],
    roll: [f64; M],
    within: [bool; M],
    len: usize,
    doubtful: bool,
}

impl<const N: usize, const M: usize> IkSolutionSet<N, M> {
    /// No solution.
    pub const fn empty() -> Self {
        Self {
            q: [[0.0; N]; M],
            branch: [None; M],
            roll: [0.0; M],
            within: [false; M],
            len: 0,
            doubtful: false,
        }
    }

    /// Most solutions this set holds.
    pub const fn capacity(&self) -> usize {
        M
    }

    /// Number of solutions.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when there is none (out of reach, or an invalid target).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// True when the solver may have missed solutions: a calibrated arm's
    /// nominal closed form near a singular configuration of its structure,
    /// where the nominal branches are poor starting points for the real arm
    /// (`calibrated::ik_calibrated` then asks the general solver).
    pub fn is_doubtful(&self) -> bool {
        self.doubtful
    }

    /// Marks the set as possibly incomplete (`is_doubtful`).
    #[inline]
    pub(crate) fn doubt(&mut self) {
        self.doubtful = true;
    }

    /// Every solution found, within the limits or not.
    pub fn as_slice(&self) -> &[[f64; N]] {
        &self.q[..self.len]
    }

    /// The solutions within the joint limits.
    pub fn within_limits(&self) -> impl Iterator<Item = &[f64; N]> {
        self.q[..self.len]
            .iter()
            .zip(&self.within[..self.len])
            .filter(|(_, w)| **w)
            .map(|(q, _)| q)
    }

    /// Whether solution `i` lies within the joint limits.
    pub fn is_within_limits(&self, i: usize) -> bool {
        i < self.len && self.within[i]
    }

    /// The branch of solution `i`: `None` past the end, and for a solution
    /// of the general six-joint solver (`raghavan_roth`; a calibrated arm's
    /// set holds them where that solver completed it), whose roots have no
    /// geometric names.
    pub fn branch(&self, i: usize) -> Option<IkBranch> {
        self.branch[..self.len].get(i).copied().flatten()
    }

    /// Five joints: how far solution `i`'s roll about the tool axis is from
    /// the target's (rad, in (-pi, pi]); 0 for six joints.
    pub fn roll_error(&self, i: usize) -> Option<f64> {
        (i < self.len).then(|| self.roll[i])
    }

    /// The solution within the limits closest to `q` (largest joint difference).
    pub fn closest(&self, q: &[f64; N]) -> Option<&[f64; N]> {
        let dist = |s: &[f64; N]| {
            s.iter()
                .zip(q)
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        };
        self.within_limits()
            .min_by(|a, b| dist(a).total_cmp(&dist(b)))
    }

    /// Whether a solution equal to `q` (to `IK_SAME`, angles also up to one
    /// turn) is there.
    #[inline]
    pub(crate) fn contains(&self, q: &[f64; N]) -> bool {
        self.contains_near(q, IK_SAME)
    }

    /// Whether a solution within `tol` of `q` in every joint (angles also up
    /// to one turn) is there.
    #[inline]
    pub(crate) fn contains_near(&self, q: &[f64; N], tol: f64) -> bool {
        ik_near(&self.q[..self.len], q, tol, &[true; N])
    }

    /// Adds a solution unless an equal one (within `IK_SAME`) is there:
    /// branches that meet at a boundary are merged. `roll` is the five-joint
    /// solvers' roll error (0 elsewhere), `within` whether `q` is within the
    /// joint limits. A full set, or a `q` not finite, is left as it is. (For
    /// a caller's own starting points of `polish::ik_polish_to`, say.)
    #[inline]
    pub fn push(&mut self, q: [f64; N], branch: Option<IkBranch>, roll: f64, within: bool) {
        self.push_unless_near(q, branch, roll, within, IK_SAME);
    }

    /// `push`, merging with a solution within `same` in every joint.
    #[inline]
    pub(crate) fn push_unless_near(
        &mut self,
        q: [f64; N],
        branch: Option<IkBranch>,
        roll: f64,
        within: bool,
        same: f64,
    ) {
        if self.len == M || !q.iter().all(|x| x.is_finite()) || self.contains_near(&q, same) {
            return;
        }
        self.q[self.len] = q;
        self.branch[self.len] = branch;
        self.roll[self.len] = roll;
        self.within[self.len] = within;
        self.len += 1;
    }
}

impl<const M: usize> IkSolutionSet<6, M> {
    /// Adds a solution of a six-joint table's chain, `q` in the table's
    /// order (the robot's backwards when `reversed`): revolute angles wrapped
    /// into the limits, the joint `prismatic` (if any, table order) kept as
    /// it is, the limit status worked out; merged with a solution within
    /// `same` (`IK_SAME`, or `IK_ROUGH_SAME` where refined near a singular
    /// configuration).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(crate) fn push_chain(
        &mut self,
        q: [f64; 6],
        reversed: bool,
        prismatic: Option<usize>,
        limits: &[[f64; 2]; 6],
        branch: Option<IkBranch>,
        same: f64,
    ) {
        let mut out = [0.0; 6];
        let mut within = true;
        for (j, &v) in q.iter().enumerate() {
            let robot_j = if reversed { 5 - j } else { j };
            let [lo, hi] = limits[robot_j];
            let v = if prismatic == Some(j) {
                v
            } else {
                ik_wrap(v, lo, hi)
            };
            within &= v >= lo && v <= hi;
            out[robot_j] = v;
        }
        self.push_unless_near(out, branch, 0.0, within, same);
    }
}

/// Whether one of `held` is within `tol` of `q` in every joint, the joints
/// flagged in `turns` (the revolute ones) also when a whole turn apart:
/// -pi and pi are one angle when both lie within the limits.
#[inline]
pub(crate) fn ik_near<const N: usize>(
    held: &[[f64; N]],
    q: &[f64; N],
    tol: f64,
    turns: &[bool; N],
) -> bool {
    held.iter().any(|s| {
        (0..N).all(|j| {
            let d = (s[j] - q[j]).abs();
            d < tol || (turns[j] && (d - 2.0 * core::f64::consts::PI).abs() < tol)
        })
    })
}

/// `t` moved by whole turns. Finite limits: into `[lo, hi]` where that is
/// possible, the representative nearest their middle (the nearest to the
/// middle anyway where none fits); an infinite limit: into [-pi, pi].
#[inline]
pub fn ik_wrap(t: f64, lo: f64, hi: f64) -> f64 {
    let two_pi = 2.0 * core::f64::consts::PI;
    let finite = lo.is_finite() && hi.is_finite();
    let mid = if finite { 0.5 * (lo + hi) } else { 0.0 };
    // The representative nearest the middle, t - 2 pi k with k the integer
    // nearest (t - mid) / 2 pi: adding and subtracting 1.5 * 2^52 rounds a
    // double of magnitude below 2^51 to an integer, without a branch or a
    // library call. Larger or non-finite values stay as they are.
    // Most angles of a solver are within half a turn of the middle already.
    let x = if (t - mid).abs() <= core::f64::consts::PI {
        t
    } else {
        let v = (t - mid) * (1.0 / two_pi);
        const ROUND: f64 = 6_755_399_441_055_744.0;
        let k = if v.abs() < 1e15 {
            (v + ROUND) - ROUND
        } else {
            0.0
        };
        t - two_pi * k
    };
    // x is now within pi of the middle (to rounding). A representative in
    // [lo, hi] is within half the width of the middle: it is x itself if the
    // width is below 2 pi, and x or (at an end, after rounding) its
    // neighbour otherwise. One step each way covers both.
    if !finite {
        x
    } else if x > hi && x - two_pi >= lo {
        x - two_pi
    } else if x < lo && x + two_pi <= hi {
        x + two_pi
    } else {
        x
    }
}
