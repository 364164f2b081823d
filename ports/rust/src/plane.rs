//! Ray–plane: t = n·(P₀ − O) / (n·D), with an exact zero test on the denominator.

use crate::float::rescale_exponent;
use crate::vec3::square_limit;
use crate::{Float, Intersection, Plane, Range, Ray, Reason, Vec3};

/// Intersects `ray` with `plane`, keeping only a `t` in the closed `range`.
///
/// Returns the hit (`t`, `point`, the plane's unit normal, `front_face = D·n < 0`) or why
/// not: `Parallel` when D·n = 0 with the origin off the plane (or when t is not finite),
/// `InPlane` when the ray lies in the plane, `Behind` / `Beyond` when t is outside the range,
/// `InvalidInput` for non-finite numbers, a zero direction or normal, or a bad range, and for
/// a finite t whose point O + t·D is not finite (the scene reaches past the float range).
/// There is no epsilon: D·n is tested against exactly zero, then t must be finite.
///
/// ```
/// use rayhit::{intersect_ray_plane, Intersection, Plane, Range, Ray, Reason, Vec3};
///
/// let ray = Ray::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 2.0));
/// let floor = Plane::new(Vec3::new(0.0, 0.0, 5.0), Vec3::new(0.0, 0.0, -3.0));
/// match intersect_ray_plane(ray, floor, Range::default()) {
///     Intersection::Hit { t, point, normal, front_face } => {
///         assert_eq!(t, 2.5); // in units of |direction| = 2
///         assert_eq!(point, Vec3::new(0.0, 0.0, 5.0));
///         assert_eq!(normal, Vec3::new(0.0, 0.0, -1.0));
///         assert!(front_face);
///     }
///     Intersection::Miss(reason) => panic!("unexpected miss: {reason}"),
/// }
///
/// // Sideways along the plane: parallel, never t = ±∞.
/// let sideways = Ray::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0));
/// assert_eq!(
///     intersect_ray_plane(sideways, floor, Range::default()),
///     Intersection::Miss(Reason::Parallel)
/// );
/// ```
#[inline]
pub fn intersect_ray_plane<F: Float>(
    ray: Ray<F>,
    plane: Plane<F>,
    range: Range<F>,
) -> Intersection<F> {
    match PlaneScene::new(plane, range).and_then(|scene| plane_kernel(ray, scene)) {
        Ok(hit) => Intersection::Hit {
            t: hit.t,
            point: hit.point,
            normal: plane.normal.normalized(),
            front_face: hit.denom < F::ZERO,
        },
        Err(reason) => Intersection::Miss(reason),
    }
}

/// The plane kernel's hit: t, the point, and the sign source for the front face.
pub(crate) struct PlaneHit<F> {
    /// The crossing, in the caller's units.
    pub t: F,
    /// origin + t·direction.
    pub point: Vec3<F>,
    /// n·D at the kernel's scale (its sign is that of D·normal).
    pub denom: F,
}

/// A plane and a range that passed validation, with the normal at its working scale: a batch
/// does this once, not once per ray.
#[derive(Clone, Copy)]
pub(crate) struct PlaneScene<F> {
    point: Vec3<F>,
    /// The normal rescaled near 1 if it is far from it; its scale cancels in the quotient.
    n: Vec3<F>,
    range: Range<F>,
}

impl<F: Float> PlaneScene<F> {
    /// The scene, or `InvalidInput` if the plane or the range is invalid.
    #[inline]
    pub(crate) fn new(plane: Plane<F>, range: Range<F>) -> Result<Self, Reason> {
        if plane.validate().is_err() || range.validate().is_err() {
            return Err(Reason::InvalidInput);
        }
        Ok(Self {
            point: plane.point,
            n: tame(plane.normal).0,
            range,
        })
    }
}

/// The one ray–plane kernel: [`intersect_ray_plane`] and the batch are built on it. The unit
/// normal (a square root and three divisions) is the caller's, so a batch keeping only t
/// never computes it per ray.
#[inline]
pub(crate) fn plane_kernel<F: Float>(
    ray: Ray<F>,
    scene: PlaneScene<F>,
) -> Result<PlaneHit<F>, Reason> {
    let PlaneScene { point, n, range } = scene;
    if ray.validate().is_err() {
        return Err(Reason::InvalidInput);
    }
    let (w, e_w) = difference(point, ray.origin);
    // n's scale cancels in the quotient; D's and (P₀ − O)'s come back through 2^(e_w − e_d).
    let (d, e_d) = tame(ray.direction);
    let (w, e_w2) = tame(w);
    let denom = n.dot(d);
    let numer = n.dot(w);
    if denom == F::ZERO {
        let reason = if numer == F::ZERO {
            Reason::InPlane
        } else {
            Reason::Parallel
        };
        return Err(reason);
    }
    // + 0 turns a −0 quotient into +0.
    let t = (numer / denom).scale2(e_w + e_w2 - e_d) + F::ZERO;
    if !t.is_finite() {
        // Near-parallel: the crossing is farther than any float can say.
        return Err(Reason::Parallel);
    }
    if t < range.t_min {
        return Err(Reason::Behind);
    }
    if t > range.t_max {
        return Err(Reason::Beyond);
    }
    let point = ray.at(t);
    if !point.is_finite() {
        // t is finite but O + t·D is past the float range: no usable hit, and not parallel
        // either (D·n ≠ 0 and t is known). The scene leaves the range: invalid input.
        return Err(Reason::InvalidInput);
    }
    Ok(PlaneHit { t, point, denom })
}

/// `a − b`, as `(v, e)` with a − b = v·2^e; halves first if the plain difference overflows.
#[inline]
pub(crate) fn difference<F: Float>(a: Vec3<F>, b: Vec3<F>) -> (Vec3<F>, i32) {
    let v = a - b;
    if v.is_finite() {
        (v, 0)
    } else {
        (a.scale2(-1) - b.scale2(-1), 1)
    }
}

/// `(v', e)` with v = v'·2^e: a vector whose largest component lies outside 2^±(MAX_EXP − 7)/2
/// is scaled to near 1, so no product of two components overflows or underflows; any other
/// vector is left alone, so ordinary inputs compute exactly the textbook expression.
#[inline]
fn tame<F: Float>(v: Vec3<F>) -> (Vec3<F>, i32) {
    let e = rescale_exponent(v.max_abs(), square_limit::<F>());
    (v.scale2(-e), e)
}
