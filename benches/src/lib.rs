//! Shared pieces of the benchmarks in `benches/`.

use dhgen_generated::ur5;
use k::nalgebra as kna;

/// Criterion's `iter`, keeping each result where the routine wrote it.
///
/// `Bencher::iter` moves every result into `black_box`: a copy of the whole
/// output (288 bytes for a 6x6 matrix, 3.7 kB for a 6-joint regressor) that
/// a caller, writing the result where it wants it, would not make, and that
/// Pinocchio's benchmark does not make either (its results stay in `Data`).
/// Measured on the ur5 regressor: 260 ns through `iter`, 244 ns kept.
pub trait IterKept {
    /// Times `routine`; its result is only borrowed by `black_box`.
    fn iter_kept<O, R: FnMut() -> O>(&mut self, routine: R);
}

impl<M: criterion::measurement::Measurement> IterKept for criterion::Bencher<'_, M> {
    #[inline]
    fn iter_kept<O, R: FnMut() -> O>(&mut self, mut routine: R) {
        self.iter(|| {
            let out = routine();
            std::hint::black_box(&out);
        });
    }
}

/// The UR5 as a k chain (see `k_chain`).
pub fn ur5_k_chain() -> k::SerialChain<f64> {
    k_chain(&ur5::DH)
}

/// A standard-DH table `[alpha, a, d, theta]` per row (revolute joints, no
/// tool row) as a k chain: joint i sits at the previous row's constant part
/// `Rz(theta) Tz(d) Tx(a) Rx(alpha)` and turns about its own z axis.
pub fn k_chain(dh: &[[f64; 4]]) -> k::SerialChain<f64> {
    let mut nodes: Vec<k::Node<f64>> = Vec::new();
    let mut placement = kna::Isometry3::identity();
    for (i, row) in dh.iter().enumerate() {
        let [alpha, a, d, theta] = *row;
        let node: k::Node<f64> = k::NodeBuilder::new()
            .name(&format!("j{i}"))
            .joint_type(k::JointType::Rotational {
                axis: kna::Vector3::z_axis(),
            })
            .translation(placement.translation)
            .rotation(placement.rotation)
            .finalize()
            .into();
        if let Some(prev) = nodes.last() {
            node.set_parent(prev);
        }
        nodes.push(node);
        let rz = kna::UnitQuaternion::from_axis_angle(&kna::Vector3::z_axis(), theta);
        let rx = kna::UnitQuaternion::from_axis_angle(&kna::Vector3::x_axis(), alpha);
        placement = kna::Isometry3::from_parts(
            kna::Translation3::from(rz * kna::Vector3::new(a, 0.0, d)),
            rz * rx,
        );
    }
    let tool: k::Node<f64> = k::NodeBuilder::new()
        .name("tool")
        .joint_type(k::JointType::Fixed)
        .translation(placement.translation)
        .rotation(placement.rotation)
        .finalize()
        .into();
    tool.set_parent(nodes.last().expect("six joints"));
    k::SerialChain::from_end(&tool)
}
