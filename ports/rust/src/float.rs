//! The scalar type the kernels are generic over: `f32` or `f64`.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// An IEEE 754 binary floating-point type: implemented for `f32` and `f64` only (sealed).
///
/// It carries just what the kernels need: arithmetic, a correctly rounded square root, and
/// exact power-of-two scaling, which the kernels use to keep every intermediate value far from
/// overflow and underflow without changing a single rounding.
pub trait Float:
    sealed::Sealed
    + Copy
    + Debug
    + Default
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// `0`.
    const ZERO: Self;
    /// `1`.
    const ONE: Self;
    /// `+∞`.
    const INFINITY: Self;
    /// Not a number.
    const NAN: Self;
    /// Machine epsilon, 2^(1 − p).
    const EPSILON: Self;
    /// Largest exponent of a finite value (1023 or 127).
    const MAX_EXP: i32;
    /// Smallest exponent of a normal value (−1022 or −126).
    const MIN_EXP: i32;
    /// Significand bits, counting the implicit one (53 or 24).
    const MANTISSA_DIGITS: i32;

    /// The correctly rounded square root (IEEE 754), `NaN` for negative input.
    fn sqrt(self) -> Self;
    /// `|self|`.
    fn abs(self) -> Self;
    /// Neither infinite nor `NaN`.
    fn is_finite(self) -> bool;
    /// `NaN`.
    fn is_nan(self) -> bool;
    /// The larger of two non-`NaN` values.
    fn max(self, other: Self) -> Self;
    /// ⌊log₂|self|⌋ for a finite non-zero value (subnormals included); 0 for zero.
    fn exponent(self) -> i32;
    /// `self · 2^n`, correctly rounded (like C's `scalbn`), for any `n`.
    fn scale2(self, n: i32) -> Self;
    /// Widens to `f64` (exact for both types).
    fn to_f64(self) -> f64;
    /// Rounds an `f64` to this type (round to nearest, ties to even).
    fn from_f64(x: f64) -> Self;
}

macro_rules! impl_float {
    ($t:ty, $bits:ty, $sqrt:path) => {
        impl Float for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const INFINITY: Self = <$t>::INFINITY;
            const NAN: Self = <$t>::NAN;
            const EPSILON: Self = <$t>::EPSILON;
            const MAX_EXP: i32 = <$t>::MAX_EXP - 1;
            const MIN_EXP: i32 = <$t>::MIN_EXP - 1;
            const MANTISSA_DIGITS: i32 = <$t>::MANTISSA_DIGITS as i32;

            #[inline]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline]
            fn abs(self) -> Self {
                // Clears the sign bit (core gained `abs` only recently; this needs Rust 1.20).
                <$t>::from_bits(self.to_bits() & !(1 << (<$bits>::BITS - 1)))
            }
            #[inline]
            fn is_finite(self) -> bool {
                // x − x is 0 for every finite x and NaN for ±∞ or NaN: one subtraction and one
                // compare on the float unit, where `is_finite` becomes integer bit tests.
                self - self == 0.0
            }
            #[inline]
            fn is_nan(self) -> bool {
                <$t>::is_nan(self)
            }
            #[inline]
            fn max(self, other: Self) -> Self {
                // This operand order is exactly x86's maxsd/maxss (one instruction).
                if other > self { other } else { self }
            }
            #[inline]
            fn exponent(self) -> i32 {
                const FRACTION_BITS: u32 = <$t>::MANTISSA_DIGITS - 1;
                const EXP_MASK: $bits = (<$t as Float>::MAX_EXP as $bits) * 2 + 1;
                let biased = ((self.to_bits() >> FRACTION_BITS) & EXP_MASK) as i32;
                if self == 0.0 {
                    0
                } else if biased == 0 {
                    // Subnormal: renormalise by an exact power of two, then read the field.
                    let scaled = self * pow2::<$t>(FRACTION_BITS as i32);
                    let biased = ((scaled.to_bits() >> FRACTION_BITS) & EXP_MASK) as i32;
                    biased - <$t as Float>::MAX_EXP - FRACTION_BITS as i32
                } else {
                    biased - <$t as Float>::MAX_EXP
                }
            }
            #[inline]
            fn scale2(self, n: i32) -> Self {
                scale2_steps(self, n)
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
        }
    };
}

// libm, not std: core has no `sqrt` on stable Rust (1.95); libm's is IEEE correctly rounded
// (a hardware instruction where the target has one), so results equal std's bit for bit.
impl_float!(f64, u64, libm::sqrt);
impl_float!(f32, u32, libm::sqrtf);

/// The exponent to rescale by when `m`, a largest magnitude, lies outside [2^-limit, 2^limit]
/// (so that m·2^-e is near 1), else 0: inside the band the caller's products cannot overflow or
/// underflow, and skipping the (exact) rescaling keeps the common path to plain arithmetic.
#[inline]
pub(crate) fn rescale_exponent<F: Float>(m: F, limit: i32) -> i32 {
    if m > F::ONE.scale2(limit) || m < F::ONE.scale2(-limit) {
        m.exponent()
    } else {
        0
    }
}

/// The exact value 2^e, for `MIN_EXP ≤ e ≤ MAX_EXP` (a normal number).
#[inline]
fn pow2<F: Float + FromBits>(e: i32) -> F {
    debug_assert!((F::MIN_EXP..=F::MAX_EXP).contains(&e));
    F::from_biased_exponent(e + F::MAX_EXP)
}

/// Builds a power of two from its biased exponent field.
trait FromBits {
    fn from_biased_exponent(biased: i32) -> Self;
}

impl FromBits for f64 {
    #[inline]
    fn from_biased_exponent(biased: i32) -> Self {
        f64::from_bits((biased as u64) << (f64::MANTISSA_DIGITS - 1))
    }
}

impl FromBits for f32 {
    #[inline]
    fn from_biased_exponent(biased: i32) -> Self {
        f32::from_bits((biased as u32) << (f32::MANTISSA_DIGITS - 1))
    }
}

/// `x · 2^n` in at most three exact-or-final multiplications (the scalbn algorithm of
/// musl/FreeBSD msun), so a large |n| neither overflows early nor rounds twice in the subnormals.
#[inline]
fn scale2_steps<F: Float + FromBits>(x: F, n: i32) -> F {
    let (max, min) = (F::MAX_EXP, F::MIN_EXP);
    if n == 0 {
        return x; // the common case: nothing was rescaled
    }
    let mut y = x;
    let mut n = n;
    if n > max {
        y = y * pow2::<F>(max);
        n -= max;
        if n > max {
            y = y * pow2::<F>(max);
            n -= max;
            n = n.min(max);
        }
    } else if n < min {
        // Step by 2^(min + p) so the last multiplication is the only one that can round.
        let step = min + F::MANTISSA_DIGITS;
        y = y * pow2::<F>(step);
        n -= step;
        if n < min {
            y = y * pow2::<F>(step);
            n -= step;
            n = n.max(min);
        }
    }
    y * pow2::<F>(n)
}

#[cfg(test)]
mod tests {
    use super::Float;

    #[test]
    fn exponent_reads_normals_and_subnormals() {
        assert_eq!(1.0f64.exponent(), 0);
        assert_eq!(1.999f64.exponent(), 0);
        assert_eq!(0.5f64.exponent(), -1);
        assert_eq!((-3.0f64).exponent(), 1);
        assert_eq!(1e300f64.exponent(), 996);
        assert_eq!(f64::MIN_POSITIVE.exponent(), -1022);
        assert_eq!(5e-324f64.exponent(), -1074);
        assert_eq!(f64::MAX.exponent(), 1023);
        assert_eq!(1.0f32.exponent(), 0);
        assert_eq!(f32::MAX.exponent(), 127);
        assert_eq!(1e-45f32.exponent(), -149);
        assert_eq!(3e-39f32.exponent(), -128);
    }

    #[test]
    fn scale2_is_exact_and_saturates_like_scalbn() {
        assert_eq!(3.0f64.scale2(4), 48.0);
        assert_eq!(
            1e300f64.scale2(-2000),
            1e300 * 2f64.powi(-1000) * 2f64.powi(-1000)
        );
        assert_eq!(f64::MIN_POSITIVE.scale2(2045), 2f64.powi(1023));
        assert_eq!(1.0f64.scale2(1024), f64::INFINITY);
        assert_eq!(1.0f64.scale2(-1074), 5e-324);
        assert_eq!(1.0f64.scale2(-1076), 0.0);
        assert_eq!(5e-324f64.scale2(1074), 1.0);
        // 1.5·2^-1074 rounds once, to even (2^-1073), not twice.
        assert_eq!(1.5f64.scale2(-1074), 1e-323);
        assert_eq!(0.75f32.scale2(-148), 2.8e-45);
        assert_eq!(1.0f32.scale2(128), f32::INFINITY);
        assert_eq!(f32::MAX.scale2(-277), 1e-45);
        assert_eq!(f32::MAX.scale2(-280), 0.0);
    }

    #[test]
    fn abs_and_max_follow_ieee_for_finite_values() {
        assert_eq!(Float::abs(-2.5f64), 2.5);
        assert!(Float::abs(-0.0f64).is_sign_positive());
        assert_eq!(Float::abs(f32::NEG_INFINITY), f32::INFINITY);
        assert_eq!(Float::max(-1.0f64, 3.0), 3.0);
        assert_eq!(Float::max(3.0f32, -1.0), 3.0);
    }

    #[test]
    fn is_finite_agrees_with_core_on_every_class() {
        let xs = [
            0.0,
            -0.0,
            1.5,
            -f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for x in xs {
            assert_eq!(Float::is_finite(x), x.is_finite(), "{x:e}");
            let y = x as f32;
            assert_eq!(Float::is_finite(y), y.is_finite(), "{y:e}");
        }
        assert!(Float::is_finite(f32::MAX) && Float::is_finite(1e-45f32));
        assert!(!Float::is_finite(-f64::NAN));
    }

    #[test]
    fn sqrt_is_correctly_rounded() {
        assert_eq!(Float::sqrt(2.0f64), core::f64::consts::SQRT_2);
        assert_eq!(Float::sqrt(2.0f32), core::f32::consts::SQRT_2);
        assert_eq!(Float::sqrt(5e-324f64), 2f64.powi(-537));
        assert!(Float::sqrt(-1.0f64).is_nan());
    }
}
