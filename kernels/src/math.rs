//! The scalar functions the kernels need from a maths library.
//!
//! `core` has no `sqrt`, `sin` or `atan2` for `f64`, so every kernel that
//! needs one is generic over a [`Math`] implementation supplied by its
//! caller: a generated module implements it with `f64`'s methods, or with
//! `libm` when it is emitted for `#![no_std]`; the runtime with `libm`. The
//! kernels are inlined into the caller, so the calls are direct.

/// Square root, sine, cosine and two-argument arctangent of `f64`.
pub trait Math {
    /// `sqrt(x)`.
    fn sqrt(x: f64) -> f64;
    /// `sin(x)`.
    fn sin(x: f64) -> f64;
    /// `cos(x)`.
    fn cos(x: f64) -> f64;
    /// `atan2(y, x)`, in `[-pi, pi]`.
    fn atan2(y: f64, x: f64) -> f64;
    /// `(sin x, cos x)`.
    #[inline]
    fn sin_cos(x: f64) -> (f64, f64) {
        (Self::sin(x), Self::cos(x))
    }
}
