//! Three-component vectors: plain `Copy` values, every operation returns a new one.

use core::ops::{Add, Mul, Neg, Sub};

use crate::Float;
use crate::float::rescale_exponent;

/// Magnitudes up to 2^±this can be squared and summed in threes without overflow or underflow.
#[inline]
pub(crate) fn square_limit<F: Float>() -> i32 {
    (F::MAX_EXP - 7) / 2
}

/// A point or a direction in 3D.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3<F> {
    /// x component.
    pub x: F,
    /// y component.
    pub y: F,
    /// z component.
    pub z: F,
}

impl<F: Float> Vec3<F> {
    /// The vector `(x, y, z)`.
    #[inline]
    pub const fn new(x: F, y: F, z: F) -> Self {
        Self { x, y, z }
    }

    /// The dot product `self · other`.
    #[inline]
    pub fn dot(self, other: Self) -> F {
        self.x * other.x + self.y * other.y + self.z * other.z
    }

    /// Every component is finite (no `NaN`, no infinity).
    #[inline]
    #[expect(clippy::eq_op, reason = "x − x is the test")]
    pub fn is_finite(self) -> bool {
        // Each x − x is 0 when x is finite and NaN otherwise, and a NaN survives the sum: one
        // compare and branch for the vector instead of three.
        (self.x - self.x) + (self.y - self.y) + (self.z - self.z) == F::ZERO
    }

    /// Every component is zero.
    #[inline]
    pub fn is_zero(self) -> bool {
        self.x == F::ZERO && self.y == F::ZERO && self.z == F::ZERO
    }

    /// The largest |component| (the ∞-norm).
    #[inline]
    pub fn max_abs(self) -> F {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// The Euclidean length, without overflow or underflow for any finite vector.
    pub fn length(self) -> F {
        // Far from 1, a power-of-two rescaling puts the squares near 1 (exactly: no rounding).
        let e = rescale_exponent(self.max_abs(), square_limit::<F>());
        let v = self.scale2(-e);
        v.dot(v).sqrt().scale2(e)
    }

    /// The unit vector along `self` (`self` returned unchanged if it is zero); any finite
    /// magnitude, from subnormal to the largest float, normalises correctly.
    pub fn normalized(self) -> Self {
        if self.is_zero() {
            return self;
        }
        let v = self.scale2(-rescale_exponent(self.max_abs(), square_limit::<F>()));
        let len = v.dot(v).sqrt();
        Self::new(v.x / len, v.y / len, v.z / len)
    }

    /// Each component times 2^n, exactly (barring overflow or underflow).
    #[inline]
    pub fn scale2(self, n: i32) -> Self {
        if n == 0 {
            return self;
        }
        Self::new(self.x.scale2(n), self.y.scale2(n), self.z.scale2(n))
    }
}

impl<F: Float> Add for Vec3<F> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<F: Float> Sub for Vec3<F> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<F: Float> Neg for Vec3<F> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

impl<F: Float> Mul<F> for Vec3<F> {
    type Output = Self;
    #[inline]
    fn mul(self, s: F) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}

impl<F: Float> From<[F; 3]> for Vec3<F> {
    #[inline]
    fn from([x, y, z]: [F; 3]) -> Self {
        Self::new(x, y, z)
    }
}

impl<F: Float> From<Vec3<F>> for [F; 3] {
    #[inline]
    fn from(v: Vec3<F>) -> Self {
        [v.x, v.y, v.z]
    }
}

#[cfg(test)]
mod tests {
    use super::Vec3;
    use crate::Float;

    #[test]
    fn is_finite_is_false_for_any_infinite_or_nan_component() {
        let specials = [f64::INFINITY, f64::NEG_INFINITY, f64::NAN];
        for k in 0..3 {
            for &bad in &specials {
                let mut c = [1.0, -f64::MAX, 5e-324];
                c[k] = bad;
                assert!(!Vec3::from(c).is_finite(), "{c:?}");
                assert!(!Vec3::from(c.map(|x| x as f32)).is_finite(), "{c:?} as f32");
            }
        }
        assert!(Vec3::new(f64::MAX, -f64::MAX, -0.0).is_finite());
        assert!(Vec3::new(f32::MAX, 1e-45, 0.0).is_finite());
        assert!(!Vec3::new(f64::INFINITY, f64::NEG_INFINITY, 0.0).is_finite());
    }

    #[test]
    fn length_and_normalized_survive_extreme_magnitudes() {
        let big = Vec3::new(3.0f64, 4.0, 0.0).scale2(1000);
        assert_eq!(big.length(), 5.0f64.scale2(1000));
        assert_eq!(big.normalized(), Vec3::new(0.6, 0.8, 0.0));
        let tiny = Vec3::new(0.0, 3.0f64, 4.0).scale2(-1070);
        assert_eq!(tiny.length(), 5.0f64.scale2(-1070));
        assert_eq!(tiny.normalized(), Vec3::new(0.0, 0.6, 0.8));
        let v = Vec3::new(1.0f32, 2.0, 2.0);
        assert_eq!(v.length(), 3.0);
        assert_eq!(
            Vec3::new(0.0f64, 0.0, 0.0).normalized(),
            Vec3::new(0.0, 0.0, 0.0)
        );
    }
}
