//! A `#![no_std]` crate that includes the `--no-std --standalone` emission of
//! every robot (the kernels carried in each module, nothing used but `core`
//! and `libm`): if generated code used `std`, this crate would not compile.
//! `ur5_fma` and `excavator5_fma` are emitted with fused multiply-adds as
//! well (`--no-std --fma`, `libm::fma`) and call the `dhgen-kernels` crate.
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

include!(concat!(env!("OUT_DIR"), "/modules.rs"));

#[cfg(test)]
mod tests {
    /// The libm build computes the same kinematics as the std build.
    #[test]
    fn no_std_output_equals_std_output() {
        let q = [0.3, -0.7, 1.1, -0.2, 0.9, 0.4];
        let a = super::ur5::fk(&q);
        let b = dhgen_generated::ur5::fk(&q);
        for r in 0..4 {
            for c in 0..4 {
                assert!((a[r][c] - b[r][c]).abs() < 1e-14, "{a:?} vs {b:?}");
            }
        }
        let qe = [0.3, -0.7, 1.1, -0.2, 0.9];
        let j = super::excavator5::jacobian(&qe);
        let k = dhgen_generated::excavator5::jacobian(&qe);
        for r in 0..6 {
            for c in 0..5 {
                assert!((j[r][c] - k[r][c]).abs() < 1e-13);
            }
        }
    }

    /// Largest difference between two arrays, relative to `1 + |b|`.
    fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs() / (1.0 + y.abs())))
    }

    /// Fused multiply-adds change only the rounding: the fma emission of
    /// every function equals the plain emission of dhgen-generated to 1e-12
    /// (relative), at random states of both robots.
    #[test]
    fn fma_output_equals_plain_output() {
        use dhgen_generated::dhgen_runtime::SplitMix64;
        let mut rng = SplitMix64::new(5);
        macro_rules! check {
            ($fma:ident, $plain:ident) => {{
                use super::$fma as f;
                use dhgen_generated::$plain as p;
                let par = p::PARAMS;
                for _ in 0..50 {
                    let q = rng.within(&p::LIMITS, 3.0);
                    let qd: [f64; p::DOF] = rng.array(-1.0, 1.0);
                    let qdd: [f64; p::DOF] = rng.array(-1.0, 1.0);
                    let pairs: [(&str, f64); 8] = [
                        (
                            "fk",
                            rel_diff(f::fk(&q).as_flattened(), p::fk(&q).as_flattened()),
                        ),
                        (
                            "jacobian",
                            rel_diff(
                                f::jacobian(&q).as_flattened(),
                                p::jacobian(&q).as_flattened(),
                            ),
                        ),
                        (
                            "mass_matrix",
                            rel_diff(
                                f::mass_matrix(&q, &par).as_flattened(),
                                p::mass_matrix(&q, &par).as_flattened(),
                            ),
                        ),
                        (
                            "coriolis_matrix",
                            rel_diff(
                                f::coriolis_matrix(&q, &qd, &par).as_flattened(),
                                p::coriolis_matrix(&q, &qd, &par).as_flattened(),
                            ),
                        ),
                        (
                            "gravity_torques",
                            rel_diff(&f::gravity_torques(&q, &par), &p::gravity_torques(&q, &par)),
                        ),
                        (
                            "inverse_dynamics",
                            rel_diff(
                                &f::inverse_dynamics(&q, &qd, &qdd, &par),
                                &p::inverse_dynamics(&q, &qd, &qdd, &par),
                            ),
                        ),
                        (
                            "regressor",
                            rel_diff(
                                f::regressor(&q, &qd, &qdd).as_flattened(),
                                p::regressor(&q, &qd, &qdd).as_flattened(),
                            ),
                        ),
                        (
                            "forward_dynamics",
                            rel_diff(
                                &f::forward_dynamics(&q, &qd, &qdd, &par),
                                &p::forward_dynamics(&q, &qd, &qdd, &par),
                            ),
                        ),
                    ];
                    for (name, d) in pairs {
                        assert!(d < 1e-12, "{}::{name}: {d:e}", stringify!($plain));
                    }
                }
                // The emission really fused something.
                assert!(
                    include_str!(concat!(env!("OUT_DIR"), "/fma/", stringify!($plain), ".rs"))
                        .contains("libm::fma(")
                );
            }};
        }
        check!(ur5_fma, ur5);
        check!(excavator5_fma, excavator5);
    }
}
