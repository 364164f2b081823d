//! The scene types, the result type and input validation.

use core::fmt;
use core::ops::RangeInclusive;

use crate::{Float, Vec3};

/// The ray R(t) = origin + t·direction. `direction` must be non-zero and need not be unit:
/// every `t` rayhit returns is in units of |direction|.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ray<F> {
    /// Where the ray starts, R(0).
    pub origin: Vec3<F>,
    /// Where it goes, R(1) − R(0); non-zero, any length.
    pub direction: Vec3<F>,
}

/// The plane (X − point)·normal = 0; `normal` must be non-zero and need not be unit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane<F> {
    /// Any point on the plane.
    pub point: Vec3<F>,
    /// The normal; its direction decides which side is the front face.
    pub normal: Vec3<F>,
}

/// The sphere |X − center| = radius, with `radius > 0` and finite.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sphere<F> {
    /// The centre.
    pub center: Vec3<F>,
    /// The radius, > 0.
    pub radius: F,
}

/// The closed interval `t_min ≤ t ≤ t_max` a hit must lie in; [`Range::default`] is [0, +∞].
/// Infinite bounds are allowed; `NaN` or `t_min > t_max` is invalid input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range<F> {
    /// Lower bound (inclusive).
    pub t_min: F,
    /// Upper bound (inclusive).
    pub t_max: F,
}

/// Why there is no hit. The discriminants are the reason codes shared by every rayhit port
/// (`vectors/README.md`; code 0 is a hit).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum Reason {
    /// Plane: D·n = 0 (or t is not finite) and the origin is off the plane.
    Parallel = 1,
    /// Plane: D·n = 0 and the origin is on the plane, so every t solves it: no single hit.
    InPlane = 2,
    /// Sphere: the discriminant is negative, the line misses the sphere.
    NoRealRoots = 3,
    /// Every root is < t_min.
    Behind = 4,
    /// Roots exist but none is in range, and some is ≥ t_min (so > t_max).
    Beyond = 5,
    /// A non-finite number, zero direction or normal, radius ≤ 0, or t_min > t_max or `NaN`.
    InvalidInput = 6,
}

impl Reason {
    /// Every reason, in code order.
    pub const ALL: [Reason; 6] = [
        Reason::Parallel,
        Reason::InPlane,
        Reason::NoRealRoots,
        Reason::Behind,
        Reason::Beyond,
        Reason::InvalidInput,
    ];

    /// The shared reason code, 1 to 6.
    #[inline]
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The shared name, e.g. `"no-real-roots"`.
    pub const fn name(self) -> &'static str {
        match self {
            Reason::Parallel => "parallel",
            Reason::InPlane => "in-plane",
            Reason::NoRealRoots => "no-real-roots",
            Reason::Behind => "behind",
            Reason::Beyond => "beyond",
            Reason::InvalidInput => "invalid-input",
        }
    }
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The result of an intersection query: a hit, or a miss that keeps its reason.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Intersection<F> {
    /// The smallest root with `t_min ≤ t ≤ t_max`.
    Hit {
        /// Ray parameter of the hit, in units of |direction|; always finite.
        t: F,
        /// origin + t·direction.
        point: Vec3<F>,
        /// Unit geometric normal: the plane's normal, or the sphere's outward normal.
        normal: Vec3<F>,
        /// `direction · normal < 0`: the ray arrives from the side the normal points to.
        front_face: bool,
    },
    /// No hit, and why.
    Miss(Reason),
}

impl<F: Float> Intersection<F> {
    /// `true` for a hit.
    #[inline]
    pub fn is_hit(&self) -> bool {
        matches!(self, Intersection::Hit { .. })
    }

    /// The hit's `t`, or `None` for a miss.
    #[inline]
    pub fn t(&self) -> Option<F> {
        match *self {
            Intersection::Hit { t, .. } => Some(t),
            Intersection::Miss(_) => None,
        }
    }

    /// The miss reason, or `None` for a hit.
    #[inline]
    pub fn reason(&self) -> Option<Reason> {
        match *self {
            Intersection::Hit { .. } => None,
            Intersection::Miss(reason) => Some(reason),
        }
    }

    /// The shared result code: 0 for a hit, else the reason's code.
    #[inline]
    pub fn code(&self) -> u8 {
        self.reason().map_or(0, Reason::code)
    }
}

/// A field that failed validation, and what is wrong with it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InputError {
    /// The field, e.g. `"sphere.radius"`.
    pub field: &'static str,
    /// What it must be, e.g. `"must be finite and > 0"`.
    pub problem: &'static str,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid {}: {}", self.field, self.problem)
    }
}

impl core::error::Error for InputError {}

const fn err(field: &'static str, problem: &'static str) -> InputError {
    InputError { field, problem }
}

const FINITE: &str = "every component must be finite";
const NONZERO: &str = "must be finite and non-zero";

impl<F: Float> Ray<F> {
    /// The ray from `origin` along `direction`, unchecked (the intersect functions check).
    #[inline]
    pub const fn new(origin: Vec3<F>, direction: Vec3<F>) -> Self {
        Self { origin, direction }
    }

    /// The ray, or the first field that is invalid (non-finite, or a zero direction).
    pub fn try_new(origin: Vec3<F>, direction: Vec3<F>) -> Result<Self, InputError> {
        let ray = Self::new(origin, direction);
        ray.validate().map(|()| ray)
    }

    /// `Ok` if the ray is valid input, else the first bad field.
    pub fn validate(&self) -> Result<(), InputError> {
        if !self.origin.is_finite() {
            Err(err("ray.origin", FINITE))
        } else if !self.direction.is_finite() || self.direction.is_zero() {
            Err(err("ray.direction", NONZERO))
        } else {
            Ok(())
        }
    }

    /// The point origin + t·direction.
    #[inline]
    pub fn at(&self, t: F) -> Vec3<F> {
        self.origin + self.direction * t
    }
}

impl<F: Float> Plane<F> {
    /// The plane through `point` with `normal`, unchecked (the intersect functions check).
    #[inline]
    pub const fn new(point: Vec3<F>, normal: Vec3<F>) -> Self {
        Self { point, normal }
    }

    /// The plane, or the first field that is invalid (non-finite, or a zero normal).
    pub fn try_new(point: Vec3<F>, normal: Vec3<F>) -> Result<Self, InputError> {
        let plane = Self::new(point, normal);
        plane.validate().map(|()| plane)
    }

    /// `Ok` if the plane is valid input, else the first bad field.
    pub fn validate(&self) -> Result<(), InputError> {
        if !self.point.is_finite() {
            Err(err("plane.point", FINITE))
        } else if !self.normal.is_finite() || self.normal.is_zero() {
            Err(err("plane.normal", NONZERO))
        } else {
            Ok(())
        }
    }
}

impl<F: Float> Sphere<F> {
    /// The sphere at `center` with `radius`, unchecked (the intersect functions check).
    #[inline]
    pub const fn new(center: Vec3<F>, radius: F) -> Self {
        Self { center, radius }
    }

    /// The sphere, or the first field that is invalid (non-finite, or radius ≤ 0).
    pub fn try_new(center: Vec3<F>, radius: F) -> Result<Self, InputError> {
        let sphere = Self::new(center, radius);
        sphere.validate().map(|()| sphere)
    }

    /// `Ok` if the sphere is valid input, else the first bad field.
    pub fn validate(&self) -> Result<(), InputError> {
        if !self.center.is_finite() {
            Err(err("sphere.center", FINITE))
        } else if !(self.radius.is_finite() && self.radius > F::ZERO) {
            Err(err("sphere.radius", "must be finite and > 0"))
        } else {
            Ok(())
        }
    }
}

impl<F: Float> Range<F> {
    /// The closed range [t_min, t_max], unchecked (the intersect functions check).
    #[inline]
    pub const fn new(t_min: F, t_max: F) -> Self {
        Self { t_min, t_max }
    }

    /// The range, or the first bound that is invalid (`NaN`, or t_min > t_max).
    pub fn try_new(t_min: F, t_max: F) -> Result<Self, InputError> {
        let range = Self::new(t_min, t_max);
        range.validate().map(|()| range)
    }

    /// `Ok` if the range is valid input, else the first bad bound.
    pub fn validate(&self) -> Result<(), InputError> {
        if self.t_min.is_nan() {
            Err(err("range.t_min", "must not be NaN"))
        } else if self.t_max.is_nan() {
            Err(err("range.t_max", "must not be NaN"))
        } else if self.t_min > self.t_max {
            Err(err("range.t_min", "must be <= t_max"))
        } else {
            Ok(())
        }
    }

    /// `t_min ≤ t ≤ t_max` and `t` is finite (a hit never has a non-finite t).
    #[inline]
    pub fn contains(&self, t: F) -> bool {
        t.is_finite() && self.t_min <= t && t <= self.t_max
    }
}

impl<F: Float> Default for Range<F> {
    /// [0, +∞]: everything ahead of the origin, the origin included.
    fn default() -> Self {
        Self::new(F::ZERO, F::INFINITY)
    }
}

impl<F: Float> From<RangeInclusive<F>> for Range<F> {
    /// `t_min..=t_max`, unchecked like [`Range::new`].
    fn from(r: RangeInclusive<F>) -> Self {
        let (t_min, t_max) = r.into_inner();
        Self::new(t_min, t_max)
    }
}
