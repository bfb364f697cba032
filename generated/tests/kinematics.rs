//! Generated kinematics against the reference model and finite differences,
//! for every robot in robots/ (1,000 random states each).

use dhgen_generated::dhgen_runtime::nalgebra::{Matrix3, Matrix4, SVector};
use dhgen_generated::dhgen_runtime::{Robot, SplitMix64};

const STATES: usize = 1000;

/// Largest absolute difference over the largest entry of `want`.
fn rel_err(got: &[f64], want: &[f64]) -> f64 {
    let scale = want.iter().fold(1e-300f64, |m, x| m.max(x.abs()));
    got.iter()
        .zip(want)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        / scale
}

fn flat(m: &Matrix4<f64>) -> Vec<f64> {
    m.transpose().iter().copied().collect()
}

/// The Jacobian by central differences of the generated fk: the linear part
/// from the position, the angular part from dR/dq R^T (a skew matrix).
fn jacobian_fd<const N: usize>(
    fk: impl Fn(&[f64; N]) -> [[f64; 4]; 4],
    q: &[f64; N],
) -> Vec<[f64; 6]> {
    let h = 1e-6;
    (0..N)
        .map(|i| {
            let (mut qp, mut qm) = (*q, *q);
            qp[i] += h;
            qm[i] -= h;
            let (tp, tm, t0) = (fk(&qp), fk(&qm), fk(q));
            let dr = Matrix3::from_fn(|r, c| (tp[r][c] - tm[r][c]) / (2.0 * h));
            let r0 = Matrix3::from_fn(|r, c| t0[r][c]);
            let w = dr * r0.transpose();
            [
                (tp[0][3] - tm[0][3]) / (2.0 * h),
                (tp[1][3] - tm[1][3]) / (2.0 * h),
                (tp[2][3] - tm[2][3]) / (2.0 * h),
                w[(2, 1)],
                w[(0, 2)],
                w[(1, 0)],
            ]
        })
        .collect()
}

macro_rules! kinematics_tests {
    ($m:ident, $t:ident) => {
        mod $m {
            use super::*;
            use dhgen_generated::{$m, $t};

            #[test]
            fn fk_link_frames_and_jacobian_match_the_reference() {
                let reference = $t::reference();
                let mut rng = SplitMix64::new(0x5eed);
                let mut worst = [0.0f64; 4];
                for _ in 0..STATES {
                    let q = rng.within(&$m::LIMITS, 2.0 * std::f64::consts::PI);
                    let qv = SVector::from(q);
                    let fk = $t.fk(&qv);
                    worst[0] = worst[0].max(rel_err(&flat(&fk), &flat(&reference.fk(&qv))));
                    let frames = $t.link_frames(&qv);
                    for (g, r) in frames.iter().zip(reference.link_frames(&qv)) {
                        worst[1] = worst[1].max(rel_err(&flat(g), &flat(&r)));
                    }
                    let j = $t.jacobian(&qv);
                    let jr = reference.jacobian(&qv);
                    worst[2] = worst[2].max(rel_err(j.as_slice(), jr.as_slice()));
                    // The combined function, against the same reference.
                    let (pose, jac) = $m::fk_jacobian(&q);
                    let fkr = reference.fk(&qv);
                    let pose_err = rel_err(&flat(&dhgen_generated::pose(pose)), &flat(&fkr));
                    let jac_flat: Vec<f64> = (0..$m::DOF)
                        .flat_map(|c| (0..6).map(move |r| jac[r][c]))
                        .collect();
                    worst[3] = worst[3]
                        .max(pose_err)
                        .max(rel_err(&jac_flat, jr.as_slice()));
                }
                assert!(
                    worst.iter().all(|&e| e < 1e-12),
                    "fk, link_frames, jacobian, fk_jacobian errors {worst:?}"
                );
            }

            #[test]
            fn jacobian_matches_finite_differences_of_fk() {
                let mut rng = SplitMix64::new(0xfd);
                for _ in 0..200 {
                    let q = rng.within(&$m::LIMITS, std::f64::consts::PI);
                    let j = $m::jacobian(&q);
                    let fd = jacobian_fd($m::fk, &q);
                    for (c, col) in fd.iter().enumerate() {
                        for r in 0..6 {
                            assert!(
                                (j[r][c] - col[r]).abs() < 1e-6,
                                "J[{r}][{c}] = {} but finite differences give {} at {q:?}",
                                j[r][c],
                                col[r]
                            );
                        }
                    }
                }
            }

            #[test]
            fn fk_is_the_last_frame_times_the_tool_row() {
                // Independent of the generator: the tool row applied by the reference
                // to the generated last link frame.
                let mut rng = SplitMix64::new(7);
                let q = rng.within(&$m::LIMITS, std::f64::consts::PI);
                let frames = $m::link_frames(&q);
                let last = dhgen_generated::pose(frames[$m::DOF - 1]);
                let want = last * $t::reference().tool_transform();
                let got = dhgen_generated::pose($m::fk(&q));
                assert!(rel_err(&flat(&got), &flat(&want)) < 1e-12);
            }
        }
    };
}

dhgen_generated::for_each_robot!(kinematics_tests);
