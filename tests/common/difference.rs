//! A fourth-order central difference, shared by the derivative tests of the
//! workspace and of the generated modules.

/// d f / d x_j by (-f(x + 2h) + 8 f(x + h) - 8 f(x - h) + f(x - 2h)) / 12h,
/// h = 4e-4: truncation error O(h^4), rounding about 1e-13 relative.
pub fn difference<const N: usize>(
    f: &dyn Fn(&[f64; N]) -> [f64; N],
    x: &[f64; N],
    j: usize,
) -> [f64; N] {
    let h = 4e-4;
    let at = |t: f64| {
        let mut y = *x;
        y[j] += t;
        f(&y)
    };
    let (a, b, c, d) = (at(2.0 * h), at(h), at(-h), at(-2.0 * h));
    std::array::from_fn(|i| (-a[i] + 8.0 * b[i] - 8.0 * c[i] + d[i]) / (12.0 * h))
}
