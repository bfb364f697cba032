//! One Denavit-Hartenberg row: the vocabulary the code generator's
//! description, the runtime's reference chain and the generated `DH` and
//! `TOOL` constants (`[alpha, a, d, theta]`) share.

/// One DH row in SI units (metres, radians). The joint variable, if any, is
/// added to `theta` (revolute) or `d` (prismatic); the convention (standard
/// or modified) belongs to the whole chain.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DhRow {
    /// Link twist.
    pub alpha: f64,
    /// Link length.
    pub a: f64,
    /// Link offset (the constant part for a prismatic joint).
    pub d: f64,
    /// Joint angle offset (the fixed angle for a prismatic joint).
    pub theta: f64,
}

impl DhRow {
    /// The row from `[alpha, a, d, theta]`, the order of a generated
    /// module's `DH` and `TOOL`.
    #[inline]
    pub const fn from_array([alpha, a, d, theta]: [f64; 4]) -> Self {
        Self { alpha, a, d, theta }
    }

    /// `[alpha, a, d, theta]`.
    #[inline]
    pub const fn to_array(self) -> [f64; 4] {
        [self.alpha, self.a, self.d, self.theta]
    }
}
