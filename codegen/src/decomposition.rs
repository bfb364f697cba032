//! Which subproblem decomposition a chain in product-of-exponentials form
//! admits (Elias & Wen 2022, "IK-Geo"; Ostermeier et al. 2025, "EAIK"), and
//! its constant table for the kernels: six joints with three consecutive
//! axes meeting in a point (`dhgen_kernels::pieper`), and seven joints with
//! one joint held (`dhgen_kernels::free_joint`). A seven-joint table is
//! accepted only after the kernel has solved random configurations of it
//! exactly, at several angles of the free joint.

use nalgebra::Vector3;

use crate::poe::Poe;
use dhgen_kernels::tables::{
    IkChain, IkFreeTable, IkParallelTable, IkPieperTable, IkPosition, IkTwoTable,
};

type V3 = Vector3<f64>;

/// The split of the position problem of a six-joint chain whose axes 4, 5,
/// 6 meet, and a point on each axis chosen as the split needs (the wrist
/// centre on axes 4-6, the meeting point of a meeting pair), or why there is
/// none.
fn pieper_points(poe: &Poe) -> Result<(IkPosition, Vec<V3>), String> {
    let (a1, a2, a3) = (0, 1, 2);
    let Some(c) = poe.spherical(3) else {
        return Err("axes 4, 5, 6 do not meet in one point".into());
    };
    if poe.prismatic[3..].iter().any(|p| *p) {
        return Err("a prismatic joint among the meeting axes".into());
    }
    let mut o = poe.o.clone();
    o[3] = c;
    o[4] = c;
    o[5] = c;
    let revolute = !poe.prismatic[a1] && !poe.prismatic[a2];
    let position = if revolute && poe.prismatic[a3] {
        if poe.parallel(a1, a2) && poe.parallel(a2, a3) {
            // A SCARA: the stroke along the parallel axes.
            IkPosition::Parallel12Prismatic3
        } else {
            let m = poe
                .meet(a1, a2)
                .ok_or("joint 3 prismatic with axes 1 and 2 neither meeting nor parallel to it")?;
            o[a1] = m;
            o[a2] = m;
            IkPosition::Meet12Prismatic3
        }
    } else if !revolute {
        return Err("a prismatic joint among joints 1 and 2".into());
    } else if poe.parallel(a2, a3) {
        if poe.parallel(a1, a2) {
            return Err("axes 1, 2, 3 all parallel (the wrist centre stays in a plane)".into());
        }
        IkPosition::Parallel23
    } else if let Some(m) = poe.meet(a1, a2) {
        o[a1] = m;
        o[a2] = m;
        IkPosition::Meet12
    } else if poe.parallel(a1, a2) {
        IkPosition::Parallel12
    } else if let Some(m) = poe.meet(a2, a3) {
        o[a2] = m;
        o[a3] = m;
        IkPosition::Meet23
    } else {
        // The general split inverts a 2x2 matrix of the table (see
        // `dhgen_kernels::pieper`, `IkPosition::General`).
        let (p23, p34) = (o[a3] - o[a2], c - o[a3]);
        let (h2, h3) = (poe.h[a2], poe.h[a3]);
        let perp = p34 - h3 * h3.dot(&p34);
        let cross = h3.cross(&p34);
        let m = nalgebra::Matrix2::new(
            h2.dot(&perp),
            h2.dot(&cross),
            2.0 * p23.dot(&perp),
            2.0 * p23.dot(&cross),
        );
        let rows = m.row(0).norm() * m.row(1).norm();
        let det = m.determinant().abs();
        if det.is_nan() || det <= 1e-9 * rows {
            return Err(
                "axes 1, 2, 3 have no pair parallel or meeting, and the quartic's constant matrix is singular"
                    .into(),
            );
        }
        IkPosition::General
    };
    Ok((position, o))
}

/// `|a - b|` up to whole turns.
fn angle_gap(a: f64, b: f64) -> f64 {
    dhgen_kernels::solutions::ik_wrap(a - b, f64::NEG_INFINITY, f64::INFINITY).abs()
}

fn arr(x: V3) -> [f64; 3] {
    [x[0], x[1], x[2]]
}

/// The kernels' form of `poe` with the points `o` (one on each axis).
fn chain_table(poe: &Poe, o: &[V3], reversed: bool) -> IkChain {
    let tool_p = poe.tool.fixed_view::<3, 1>(0, 3).into_owned();
    let mut p = [[0.0; 3]; 7];
    p[0] = arr(o[0]);
    for i in 1..6 {
        p[i] = arr(o[i] - o[i - 1]);
    }
    p[6] = arr(tool_p - o[5]);
    // Rounding noise of the meeting points (1e-17 m where 0 is meant) off,
    // so that the kernel's products with zero entries fold away.
    let size = p.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
    for x in p.iter_mut().flatten() {
        if x.abs() < 1e-14 * size {
            *x = 0.0;
        }
    }
    IkChain {
        h: core::array::from_fn(|i| arr(poe.h[i])),
        p,
        r6t: core::array::from_fn(|i| core::array::from_fn(|j| poe.tool[(i, j)])),
        reversed,
        slack: 0.0,
    }
}

/// The chain a six-joint solver works on (`poe`, or `poe` reversed when its
/// axes 1-3 meet rather than 4-6), the split of its position problem, its
/// points, and whether it is reversed.
fn pieper_split(poe: &Poe) -> Result<(Poe, IkPosition, Vec<V3>, bool), String> {
    pieper_points(poe)
        .map(|(p, o)| (poe.clone(), p, o, false))
        .or_else(|at_wrist| {
            let rev = poe.reversed();
            pieper_points(&rev)
                .map(|(p, o)| (rev.clone(), p, o, true))
                .map_err(|at_shoulder| {
                    format!("at the wrist {at_wrist}; at the shoulder {at_shoulder}")
                })
        })
}

/// The Pieper table of a six-joint chain, or why it has none.
pub fn six_joint(poe: &Poe) -> Result<IkPieperTable, String> {
    let (chain, position, o, reversed) = pieper_split(poe)?;
    Ok(IkPieperTable {
        chain: chain_table(&chain, &o, reversed),
        position,
    })
}

/// The table of a three-joint positioning chain for
/// `dhgen_kernels::pieper::ik_pieper_position`: the chain padded to six
/// joints with three virtual axes (x, y, z of the base) meeting at the tool
/// origin, a spherical wrist whose centre is the point to place, so the
/// position split of the six-joint solver applies as it is. Or why there is
/// none (all three axes parallel: the tool stays in a plane; a general
/// triple whose quartic is singular).
pub fn positioning(poe: &Poe) -> Result<IkPieperTable, String> {
    if poe.h.len() != 3 {
        return Err(format!("{} joints (positioning takes 3)", poe.h.len()));
    }
    let tip = poe.tool.fixed_view::<3, 1>(0, 3).into_owned();
    padded_table(
        poe,
        &[V3::x(), V3::y(), V3::z()],
        tip,
        Some(("axes 4, 5, 6", "the virtual wrist")),
    )
}

/// The Pieper table of `poe` with the revolute `axes` appended, all through
/// `point` (which makes axes 4, 5, 6 a spherical wrist there); `say` renames
/// the wrist in the reason when there is none.
fn padded_table(
    poe: &Poe,
    axes: &[V3],
    point: V3,
    say: Option<(&str, &str)>,
) -> Result<IkPieperTable, String> {
    let mut padded = poe.clone();
    for &axis in axes {
        padded.h.push(axis);
        padded.o.push(point);
        padded.prismatic.push(false);
    }
    let (position, o) = pieper_points(&padded)
        .map_err(|e| say.map_or_else(|| e.clone(), |(from, to)| e.replace(from, to)))?;
    Ok(IkPieperTable {
        chain: chain_table(&padded, &o, false),
        position,
    })
}

/// The table of a four-joint arm whose tool origin lies on axis 4 for
/// `dhgen_kernels::pieper::ik_pieper_position_roll`: the chain padded with
/// two virtual axes through the tool origin, square to axis 4 and to each
/// other, so that axes 4, 5, 6 form a spherical wrist there and joints 1-3
/// place its centre. Or why there is none.
pub fn position_roll(poe: &Poe) -> Result<IkPieperTable, String> {
    if poe.h.len() != 4 {
        return Err(format!(
            "{} joints (a roll at the tool takes 4)",
            poe.h.len()
        ));
    }
    if poe.prismatic[3] {
        return Err("joint 4 prismatic".into());
    }
    let tip = poe.tool.fixed_view::<3, 1>(0, 3).into_owned();
    let (h4, o4) = (poe.h[3], poe.o[3]);
    let off = (tip - o4) - h4 * h4.dot(&(tip - o4));
    if off.norm() > crate::poe::TOLERANCE {
        return Err(format!(
            "the tool origin is {:.3e} m off axis 4 (the position would depend on joint 4)",
            off.norm()
        ));
    }
    // Two unit vectors square to h4 and to each other.
    let seed = if h4.x.abs() < 0.9 { V3::x() } else { V3::y() };
    let h5 = (seed - h4 * h4.dot(&seed)).normalize();
    let h6 = h4.cross(&h5);
    padded_table(
        poe,
        &[h5, h6],
        tip,
        Some((
            "axes 4, 5, 6 do not meet in one point",
            "axis 4 misses the tool origin",
        )),
    )
}

/// The table of a five-joint arm whose axes 4 and 5 meet, for
/// `dhgen_kernels::pieper::ik_pieper_five`: the chain padded with a virtual
/// sixth axis through the meeting point, so that axes 4, 5, 6 form a
/// spherical wrist. Or why there is none.
pub fn five_joint(poe: &Poe) -> Result<IkPieperTable, String> {
    if poe.h.len() != 5 {
        return Err(format!("{} joints (this split takes 5)", poe.h.len()));
    }
    if poe.prismatic[3] || poe.prismatic[4] {
        return Err("a prismatic joint among joints 4 and 5".into());
    }
    let centre = poe.meet(3, 4).ok_or("axes 4 and 5 do not meet")?;
    let (h4, h5) = (poe.h[3], poe.h[4]);
    let normal = h4.cross(&h5);
    if normal.norm() < crate::poe::TOLERANCE {
        return Err("axes 4 and 5 coincide".into());
    }
    // The six-joint wrist is singular where R5 h6 lies along h4, which
    // needs |h6 . h5| = |h4 . h5| (R5 keeps the component along h5): the
    // virtual axis keeps 0.3 away from that, so no solution of the arm
    // (virtual joint at 0) sits at the six-joint singularity.
    let along = if h4.dot(&h5).abs() < 0.5 { 0.8 } else { 0.0 };
    let h6 = h5 * along + normal.normalize() * (1.0 - along * along).sqrt();
    padded_table(poe, &[h6], centre, None)
}

/// The order in which joints are tried as the free joint of a seven-joint
/// arm (0-based): joint 3, the elbow rotation of KUKA's arms, then joint 7,
/// the convention for Franka's, then the others.
const FREE_JOINT_ORDER: [usize; 7] = [2, 6, 0, 1, 3, 4, 5];

/// The free-joint table of a seven-joint revolute chain, with the free joint
/// given or the first of `FREE_JOINT_ORDER` that works, or why there is none.
pub fn free_joint(poe: &Poe, choice: Option<usize>) -> Result<IkFreeTable, String> {
    if poe.dof() != 7 || poe.prismatic.iter().any(|p| *p) {
        return Err("the free-joint solver takes seven revolute joints".into());
    }
    let candidates: Vec<usize> = match choice {
        Some(f) if f < 7 => vec![f],
        Some(f) => return Err(format!("free joint {f} (0-based) out of range")),
        None => FREE_JOINT_ORDER.to_vec(),
    };
    let mut why = Vec::new();
    for f in candidates {
        match free_joint_table(poe, f) {
            Ok(t) => return Ok(t),
            Err(e) => why.push(format!("holding joint {}: {e}", f + 1)),
        }
    }
    Err(why.join("; "))
}

/// The six-joint chain left when joint `f` of `poe` is held at `v`: the
/// joints after it, and the tool, moved by its rotation `E_f(v)`.
fn held(poe: &Poe, f: usize, v: f64) -> Poe {
    let e = poe.joint_motion(f, v);
    let moved = |j: usize| {
        if j > f {
            (
                e.fixed_view::<3, 3>(0, 0) * poe.h[j],
                (e * poe.o[j].push(1.0)).xyz(),
            )
        } else {
            (poe.h[j], poe.o[j])
        }
    };
    let (h, o) = (0..7).filter(|&j| j != f).map(moved).unzip();
    Poe {
        h,
        o,
        prismatic: vec![false; 6],
        tool: e * poe.tool,
    }
}

/// Generic angles of the free joint: relations that hold at both are taken
/// to be structural (the self-check then confirms them).
const GENERIC_ANGLES: [f64; 2] = [0.7, -1.9];

fn free_joint_table(poe: &Poe, f: usize) -> Result<IkFreeTable, String> {
    let [v0, v1] = GENERIC_ANGLES;
    let six = held(poe, f, v0);
    let (_, position, points, reversed) = pieper_split(&six)?;
    match pieper_split(&held(poe, f, v1)) {
        Ok((_, p, _, r)) if p == position && r == reversed => {}
        _ => return Err("the structure of the other six depends on its angle".into()),
    }
    // Points of a reversed split are in the tool's frame (joint k is joint
    // 5 - k): x = M x'.
    let o6: Vec<V3> = if reversed {
        (0..6)
            .map(|k| (six.tool * points[5 - k].push(1.0)).xyz())
            .collect()
    } else {
        points
    };
    // The points were chosen with the joints after f moved by E_f(v0): move
    // them back to q = 0.
    let back = poe.joint_motion(f, -v0);
    let keep: Vec<usize> = (0..7).filter(|&j| j != f).collect();
    let mut o = poe.o.clone();
    for (k, &j) in keep.iter().enumerate() {
        o[j] = if j > f {
            (back * o6[k].push(1.0)).xyz()
        } else {
            o6[k]
        };
    }
    let table = IkFreeTable {
        h: core::array::from_fn(|i| arr(poe.h[i])),
        o: core::array::from_fn(|i| arr(o[i])),
        tool_r: core::array::from_fn(|i| core::array::from_fn(|j| poe.tool[(i, j)])),
        tool_p: arr(poe.tool.fixed_view::<3, 1>(0, 3).into_owned()),
        free: f,
        position,
        reversed,
    };
    self_check(poe, &table)?;
    Ok(table)
}

/// The table of a two-joint chain for `dhgen_kernels::two_joint::ik_two_joint`,
/// or why there is none: the tool origin must reach a surface (a chain that
/// moves it along a curve only, such as coincident axes or a tool origin on
/// the axis of a revolute joint 2, has no isolated solutions). Accepted
/// after the kernel has found random configurations of it again.
pub fn two_joint(poe: &Poe) -> Result<IkTwoTable, String> {
    if poe.h.len() != 2 {
        return Err(format!(
            "{} joints (the two-joint solver takes 2)",
            poe.h.len()
        ));
    }
    let tip = poe.tool.fixed_view::<3, 1>(0, 3).into_owned();
    let (h1, h2) = (poe.h[0], poe.h[1]);
    let p = [poe.o[0], poe.o[1] - poe.o[0], tip - poe.o[1]];
    // The position's Jacobian must have rank 2 somewhere.
    let mut rng = dhgen_kernels::SplitMix64::new(0x2a2a);
    let size = 1.0 + p.iter().map(|v| v.norm()).sum::<f64>();
    let samples: Vec<[f64; 2]> = (0..16)
        .map(|_| [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)])
        .collect();
    let rank2 = samples.iter().any(|q| {
        let at = |q: &[f64; 2]| poe.fk(q).fixed_view::<3, 1>(0, 3).into_owned();
        let e = 1e-6;
        let col = |j: usize| {
            let (mut a, mut b) = (*q, *q);
            a[j] += e;
            b[j] -= e;
            (at(&a) - at(&b)) / (2.0 * e)
        };
        col(0).cross(&col(1)).norm() > 1e-6 * size
    });
    if !rank2 {
        return Err(
            "the tool origin moves along a curve only (coincident axes, or the tool origin on a revolute axis 2)"
                .into(),
        );
    }
    // Two unit vectors normal to h1.
    let seed = if h1.x.abs() < 0.9 { V3::x() } else { V3::y() };
    let m1 = (seed - h1 * h1.dot(&seed)).normalize();
    let m2 = h1.cross(&m1);
    let table = IkTwoTable {
        h: [arr(h1), arr(h2)],
        p: p.map(arr),
        prismatic: [poe.prismatic[0], poe.prismatic[1]],
        normal: [arr(m1), arr(m2)],
        size,
    };
    // The kernel on the table finds random configurations again, and every
    // solution it returns places the tool origin.
    let mut hits = 0;
    for q in &samples {
        let m = poe.fk(q);
        let target: [[f64; 4]; 4] = core::array::from_fn(|i| core::array::from_fn(|j| m[(i, j)]));
        let sols = dhgen_kernels::two_joint::ik_two_joint::<StdMath>(
            &table,
            &[[f64::NEG_INFINITY, f64::INFINITY]; 2],
            &target,
        );
        for s in sols.as_slice() {
            let miss = (poe.fk(s) - m).fixed_view::<3, 1>(0, 3).norm();
            if miss > 1e-8 * size {
                return Err(format!("the closed form misses the target by {miss:.1e} m"));
            }
        }
        if sols
            .as_slice()
            .iter()
            .any(|s| (0..2).all(|j| angle_gap(s[j], q[j]) < 1e-6))
        {
            hits += 1;
        }
    }
    if hits + 2 < samples.len() {
        return Err(format!(
            "the closed form found {hits} of {} random configurations again",
            samples.len()
        ));
    }
    Ok(table)
}

/// f64's own functions as the kernels' maths library, for the self-check.
struct StdMath;

impl dhgen_kernels::Math for StdMath {
    fn sqrt(x: f64) -> f64 {
        x.sqrt()
    }
    fn sin(x: f64) -> f64 {
        x.sin()
    }
    fn cos(x: f64) -> f64 {
        x.cos()
    }
    fn atan2(y: f64, x: f64) -> f64 {
        y.atan2(x)
    }
}

/// The kernel on the table must return random configurations (the free
/// joint anywhere in its turn) among its solutions, every solution reaching
/// the target: the relations found at one angle of the free joint hold at
/// every angle only if the structure does not depend on it.
fn self_check(poe: &Poe, table: &IkFreeTable) -> Result<(), String> {
    let mut rng = dhgen_kernels::SplitMix64::new(0x7f7e);
    let mut hits = 0;
    const TRIES: usize = 8;
    for _ in 0..TRIES {
        let q: [f64; 7] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let m = poe.fk(&q);
        let target: [[f64; 4]; 4] = core::array::from_fn(|i| core::array::from_fn(|j| m[(i, j)]));
        let sols = dhgen_kernels::free_joint::ik_free::<StdMath>(
            table,
            &[[f64::NEG_INFINITY, f64::INFINITY]; 7],
            &target,
            q[table.free],
        );
        for s in sols.as_slice() {
            if (poe.fk(s) - m).amax() > 1e-8 {
                return Err("a solution misses the target at another angle of it".into());
            }
        }
        if sols
            .as_slice()
            .iter()
            .any(|s| s.iter().zip(&q).all(|(a, b)| angle_gap(*a, *b) < 1e-6))
        {
            hits += 1;
        }
    }
    // A random configuration near a singularity may be missed; most may not.
    if hits + 1 < TRIES {
        return Err(format!(
            "the remaining six joints are not solved at every angle of it ({hits} of {TRIES} checks)"
        ));
    }
    Ok(())
}

/// The three-parallel table of a six-joint revolute chain whose axes 2, 3, 4
/// (or, reversed, 3, 4, 5) are parallel, or why there is none.
pub fn three_parallel(poe: &Poe) -> Result<IkParallelTable, String> {
    parallel_table(poe, false).or_else(|forward| {
        parallel_table(&poe.reversed(), true)
            .map_err(|backward| format!("axes 2-4: {forward}; axes 3-5: {backward}"))
    })
}

fn parallel_table(poe: &Poe, reversed: bool) -> Result<IkParallelTable, String> {
    if poe.prismatic.iter().any(|p| *p) {
        return Err("a prismatic joint".into());
    }
    if !(poe.parallel(1, 2) && poe.parallel(1, 3)) {
        return Err("not parallel".into());
    }
    if poe.parallel(0, 1) || poe.parallel(1, 4) {
        return Err("axis 1 or 5 parallel to them too (a planar arm)".into());
    }
    let mut o = poe.o.clone();
    let decoupled = match poe.meet(4, 5) {
        Some(m) => {
            o[4] = m;
            o[5] = m;
            true
        }
        None => {
            // The quartic inverts the constant matrix of h2 . R5 (p56, h6).
            let (h2, h5) = (poe.h[1], poe.h[4]);
            let row = |x: V3| {
                let perp = x - h5 * h5.dot(&x);
                [h2.dot(&perp), h2.dot(&h5.cross(&x))]
            };
            let (a, b) = (row(o[5] - o[4]), row(poe.h[5]));
            let det = a[0] * b[1] - a[1] * b[0];
            let size = (a[0].hypot(a[1])) * (b[0].hypot(b[1]));
            if det.is_nan() || det.abs() <= 1e-9 * size {
                return Err("axes 5 and 6 neither meet nor leave the quartic solvable".into());
            }
            false
        }
    };
    Ok(IkParallelTable {
        chain: chain_table(poe, &o, reversed),
        decoupled,
    })
}

/// The general table of a six-joint revolute chain (Raghavan-Roth, see
/// `dhgen_kernels::raghavan_roth`): the split of the loop (forward or
/// reversed, the triple at joint 3 or 2, either joint multiplied) whose
/// elimination is best conditioned, as the kernel shows on random
/// configurations: fewest configurations missed, then fewest double roots
/// at the configurations' own hidden angle, then the determinant's samples
/// least spread (the median over the configurations of the smallest sample
/// over the largest). For some geometries (pairs of meeting
/// axes, as on Kinova's and FANUC's wrists) the 12x12 matrix is singular
/// for every angle at one split and regular at another; at others the
/// determinant spans many orders of magnitude over the hidden angle (a
/// parallel pair next to the hidden joint), and its roots lose precision.
pub fn general(poe: &Poe) -> Result<dhgen_kernels::tables::IkGeneralTable, String> {
    if poe.dof() != 6 || poe.prismatic.iter().any(|p| *p) {
        return Err("the general solver takes six revolute joints".into());
    }
    let mut best: Option<((usize, usize, f64), dhgen_kernels::tables::IkGeneralTable)> = None;
    for reversed in [false, true] {
        let chain = if reversed {
            poe.reversed()
        } else {
            poe.clone()
        };
        let mut c = chain_table(&chain, &chain.o, reversed);
        let length = c.p.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        if !(length > 0.0 && length.is_finite()) {
            return Err("the chain has no length".into());
        }
        for x in c.p.iter_mut().flatten() {
            *x /= length;
        }
        for hidden in [2, 1] {
            for multiply_last in [false, true] {
                let mut left = dhgen_kernels::raghavan_roth::ik_rr_left_table(&c, hidden);
                // The fit's rounding noise (1e-17 where 0 is meant) off, so
                // that the kernel's products with zero entries fold away.
                let size = left.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
                for x in left.iter_mut().flatten() {
                    if x.abs() < 1e-14 * size {
                        *x = 0.0;
                    }
                }
                let mut table = dhgen_kernels::tables::IkGeneralTable {
                    chain: c,
                    length,
                    hidden,
                    multiply_last,
                    even: false,
                    mirror: None,
                    left,
                };
                table.even = eliminant_is_even(poe, &table);
                if table.even {
                    table.mirror = mirror_symmetry(poe, &table);
                }
                let score = general_score(poe, &table);
                // Fewer misses, then fewer double roots, then less spread.
                let better = |(m, d, spread): (usize, usize, f64)| {
                    (score.0, score.1) < (m, d)
                        || ((score.0, score.1) == (m, d) && score.2 > spread)
                };
                if best.as_ref().is_none_or(|(s, _)| better(*s)) {
                    best = Some((score, table));
                }
            }
        }
    }
    match best {
        Some(((missed, _, _), table)) if missed <= 1 => Ok(table),
        _ => Err("the elimination degenerates at every split of the loop".into()),
    }
}

/// Random targets the eliminant's evenness is checked on.
const EVEN_TRIES: usize = 8;

/// How far apart (relative to the largest sample) `det S(t_m)` and `det
/// S(-t_m)` may be on an even eliminant: rounding (4e-10 at most on a
/// CRX-type arm over 2,000 targets), far below the asymmetry of an arm
/// without the symmetry (5e-5 at least on a Jaco 2 over the same).
const EVEN_TOLERANCE: f64 = 1e-8;

/// Whether `det S(t)` is even in the hidden angle on `EVEN_TRIES` random
/// targets: its samples at `t_m` and `-t_m` equal to `EVEN_TOLERANCE`. An
/// arm whose solutions come in pairs mirrored in the hidden joint (the CRX's
/// geometry) has that for every target; the odd part of a degree-8
/// trigonometric polynomial vanishing at the 8 sample pairs is zero.
fn eliminant_is_even(poe: &Poe, table: &dhgen_kernels::tables::IkGeneralTable) -> bool {
    let mut rng = dhgen_kernels::SplitMix64::new(0xe7e2);
    (0..EVEN_TRIES).all(|_| {
        let q: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let target = poe.pose(&q);
        let Some((f, _)) =
            dhgen_kernels::raghavan_roth::ik_rr_conditioning::<StdMath>(table, &target, (1.0, 0.0))
        else {
            return false;
        };
        let big = f.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        big > 0.0
            && big.is_finite()
            && (1..9).all(|k| (f[k] - f[17 - k]).abs() <= EVEN_TOLERANCE * big)
    })
}

/// The arm's mirror symmetry in the hidden joint, in the solved chain's
/// order (`IkGeneralTable::mirror`): a map `q'_j = s_j q_j + c_j` (`s_j` =
/// +-1, `q' = -q` at the hidden joint) under which `fk` is unchanged on
/// `EVEN_TRIES` random configurations (to 1e-6), or `None`. The offsets
/// `c_j` are read off a solution of the general solver (on `table`, still
/// without a mirror) whose hidden angle is the negative of a random
/// configuration's (up to `EVEN_TRIES` of them); they hold to the solver's
/// accuracy, and the images are polished on the arm.
fn mirror_symmetry(
    poe: &Poe,
    table: &dhgen_kernels::tables::IkGeneralTable,
) -> Option<[[f64; 2]; 6]> {
    let reversed = table.chain.reversed;
    // The chain's joint j is the robot's joint `robot(j)`.
    let robot = |j: usize| if reversed { 5 - j } else { j };
    let hidden = robot(table.hidden);
    let mut rng = dhgen_kernels::SplitMix64::new(0x3a11);
    let mut random = || -> [f64; 6] { core::array::from_fn(|_| rng.uniform(-3.0, 3.0)) };
    // The check configurations with their poses (computed once: every
    // candidate map is held to them).
    let checks: Vec<([f64; 6], _)> = (0..EVEN_TRIES)
        .map(|_| {
            let q = random();
            (q, poe.fk(&q))
        })
        .collect();
    // A map read off a solution a little off (a cluster's, to 1e-7) still
    // passes; a wrong one misses by far more.
    let holds = |map: &[[f64; 2]; 6]| {
        checks.iter().all(|(q, pose)| {
            let image: [f64; 6] = core::array::from_fn(|j| map[j][0] * q[j] + map[j][1]);
            (poe.fk(&image) - pose).abs().max() < 1e-6
        })
    };
    for _ in 0..EVEN_TRIES {
        let q0 = random();
        let target = poe.pose(&q0);
        let sols = dhgen_kernels::raghavan_roth::ik_general::<StdMath>(
            table,
            &[[f64::NEG_INFINITY, f64::INFINITY]; 6],
            &target,
        );
        for s in sols.as_slice() {
            if angle_gap(s[hidden], -q0[hidden]) > 1e-6 {
                continue;
            }
            // Bit j of `signs`: joint j's sign is -1 (the hidden joint's always).
            for signs in 0..1u32 << 6 {
                if (signs >> hidden) & 1 == 0 {
                    continue;
                }
                let map: [[f64; 2]; 6] = core::array::from_fn(|j| {
                    let sign = if (signs >> j) & 1 == 1 { -1.0 } else { 1.0 };
                    let offset = dhgen_kernels::solutions::ik_wrap(
                        s[j] - sign * q0[j],
                        f64::NEG_INFINITY,
                        f64::INFINITY,
                    );
                    [sign, offset]
                });
                if holds(&map) {
                    return Some(core::array::from_fn(|j| map[robot(j)]));
                }
            }
        }
    }
    None
}

/// Random configurations the general table is checked on: enough to tell
/// a split whose eliminant has double roots by the arm's symmetry (two
/// solutions sharing the hidden joint's angle, as on a CRX-type wrist) or
/// loses precision from a regular one.
const GENERAL_TRIES: usize = 24;

/// Of those, the configurations the determinant's spread is measured on.
const SPREAD_TRIES: usize = 8;

/// Of `GENERAL_TRIES` random configurations: how many the kernel misses
/// (none of its solutions within 1e-5, before the polish); at how many the
/// hidden angle is a double root of the eliminant (two solutions sharing
/// it, by a symmetry of the arm: the 2-D null space is resolved, but less
/// reliably); and the median over the first `SPREAD_TRIES` of
/// `log10(min |det S| / max |det S|)` over the 17 samples (-300 where a
/// sample is 0: a pencil singular at every angle).
fn general_score(poe: &Poe, table: &dhgen_kernels::tables::IkGeneralTable) -> (usize, usize, f64) {
    let mut rng = dhgen_kernels::SplitMix64::new(0x6e6e);
    let (mut missed, mut double, mut spread) = (0, 0, Vec::new());
    // The hidden joint in the robot's order.
    let joint = if table.chain.reversed {
        5 - table.hidden
    } else {
        table.hidden
    };
    for k in 0..GENERAL_TRIES {
        let q: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let target = poe.pose(&q);
        let sols = dhgen_kernels::raghavan_roth::ik_general::<StdMath>(
            table,
            &[[f64::NEG_INFINITY, f64::INFINITY]; 6],
            &target,
        );
        let best = sols
            .as_slice()
            .iter()
            .map(|s| {
                s.iter()
                    .zip(&q)
                    .fold(0.0f64, |m, (a, b)| m.max(angle_gap(*a, *b)))
            })
            .fold(f64::INFINITY, f64::min);
        if best.is_nan() || best >= 1e-5 {
            missed += 1;
        }
        let Some((f, gap)) = dhgen_kernels::raghavan_roth::ik_rr_conditioning::<StdMath>(
            table,
            &target,
            (q[joint].cos(), q[joint].sin()),
        ) else {
            missed += 1;
            continue;
        };
        if gap < 1e-6 {
            double += 1;
        }
        if k >= SPREAD_TRIES {
            continue;
        }
        let (lo, hi) = f.iter().fold((f64::INFINITY, 0.0f64), |(l, h), x| {
            (l.min(x.abs()), h.max(x.abs()))
        });
        spread.push(if lo > 0.0 && hi.is_finite() {
            (lo / hi).log10()
        } else {
            -300.0
        });
    }
    spread.sort_by(f64::total_cmp);
    (missed, double, spread[spread.len() / 2])
}
