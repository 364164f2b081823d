//! Ray–sphere: the Ray Tracing Gems (ch. 7, Haines, Günther, Akenine-Möller) discriminant
//! with the numerically stable pair of roots.

use crate::float::rescale_exponent;
use crate::plane::difference;
use crate::{Float, Intersection, Range, Ray, Reason, Sphere, Vec3};

/// Intersects `ray` with `sphere`, returning the smallest root in the closed `range`.
///
/// With L = O − C, a = D·D, b' = D·L, c = L·L − r², the quarter discriminant is computed
/// as Δ' = a·(r² − |L − (b'/a)·D|²), which does not cancel for a small, distant sphere;
/// the roots are q = −(b' + sign(b')·√Δ'), t0 = q/a, t1 = c/q, ordered t0 ≤ t1.
///
/// Returns the hit (`t`, `point`, the outward unit normal, `front_face = D·normal < 0`,
/// so `false` from inside) or why not: `NoRealRoots` (Δ' < 0), `Behind` (both roots
/// < t_min, or the root the range picks has a t that rounds to −∞), `Beyond` (no root in
/// range, some ≥ t_min, or the picked root's t rounds to +∞), `InvalidInput` (non-finite numbers,
/// zero direction, radius ≤ 0, bad range, or a hit whose point O + t·D is not finite). A tangent ray hits at its double root. Inputs far
/// from 1 (1e-150 to 1e150 in `f64`, and beyond) are handled by exact power-of-two
/// rescaling, which changes no rounding.
///
/// ```
/// use rayhit::{intersect_ray_sphere, Intersection, Range, Ray, Reason, Sphere, Vec3};
///
/// let ray = Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::new(0.0, 0.0, 1.0));
/// let ball = Sphere::new(Vec3::new(0.0, 0.0, 0.0), 1.0);
/// let hit = intersect_ray_sphere(ray, ball, Range::default());
/// assert_eq!(hit.t(), Some(4.0));
///
/// // From inside, the hit is the exit point, seen from the back.
/// let inside = Ray::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 1.0));
/// let Intersection::Hit { t, front_face, .. } = intersect_ray_sphere(inside, ball, Range::default())
/// else { panic!("expected the exit point") };
/// assert_eq!((t, front_face), (1.0, false));
///
/// // The same sphere entirely before t_min = 10.
/// assert_eq!(
///     intersect_ray_sphere(ray, ball, Range::new(10.0, f64::INFINITY)),
///     Intersection::Miss(Reason::Behind)
/// );
/// ```
#[inline]
pub fn intersect_ray_sphere<F: Float>(
    ray: Ray<F>,
    sphere: Sphere<F>,
    range: Range<F>,
) -> Intersection<F> {
    match SphereScene::new(sphere, range).and_then(|scene| sphere_kernel(ray, scene)) {
        Ok(hit) => {
            // Hit − C = h + (±√Δ'/a)·D, both at the sphere's own scale: unlike L + t·D, this
            // does not cancel when the sphere is tiny next to its distance.
            let normal = (hit.h + hit.d * (hit.signed_root / hit.a)).normalized();
            Intersection::Hit {
                t: hit.t,
                point: hit.point,
                normal,
                front_face: hit.d.dot(normal) < F::ZERO,
            }
        }
        Err(reason) => Intersection::Miss(reason),
    }
}

/// The sphere kernel's hit: what every entry point needs, and what the normal is built from.
pub(crate) struct SphereHit<F> {
    /// The smallest root in range, in the caller's units.
    pub t: F,
    /// origin + t·direction.
    pub point: Vec3<F>,
    /// From the centre to the ray's closest point, at the sphere's own scale.
    pub h: Vec3<F>,
    /// The direction at its own scale.
    pub d: Vec3<F>,
    /// a = D·D at that scale.
    pub a: F,
    /// −√Δ' for the entering root t0, +√Δ' for the leaving root t1 (at h's scale).
    pub signed_root: F,
}

/// A sphere and a range that passed validation: a batch checks them once, not once per ray.
#[derive(Clone, Copy)]
pub(crate) struct SphereScene<F> {
    sphere: Sphere<F>,
    range: Range<F>,
}

impl<F: Float> SphereScene<F> {
    /// The scene, or `InvalidInput` if the sphere or the range is invalid.
    #[inline]
    pub(crate) fn new(sphere: Sphere<F>, range: Range<F>) -> Result<Self, Reason> {
        if sphere.validate().is_err() || range.validate().is_err() {
            return Err(Reason::InvalidInput);
        }
        Ok(Self { sphere, range })
    }
}

/// The one ray–sphere kernel: [`intersect_ray_sphere`] and the batch are built on it. It
/// leaves the normal's square root and divisions to the caller, so a batch that keeps only t
/// never computes them, whether or not the compiler inlines it.
#[inline]
pub(crate) fn sphere_kernel<F: Float>(
    ray: Ray<F>,
    scene: SphereScene<F>,
) -> Result<SphereHit<F>, Reason> {
    let SphereScene { sphere, range } = scene;
    if ray.validate().is_err() {
        return Err(Reason::InvalidInput);
    }
    // |D|∞ and max(|L|∞, r) outside 2^±(MAX_EXP/5) are rescaled to near 1 by exact powers of
    // two: every step below is then the unscaled one times a power of two (no rounding
    // changes), and no product of up to four of them overflows or underflows. t in the
    // caller's units is t·2^(e_s − e_d).
    let limit = F::MAX_EXP / 5;
    let e_d = rescale_exponent(ray.direction.max_abs(), limit);
    let d = ray.direction.scale2(-e_d);
    let (l, e_l) = difference(ray.origin, sphere.center);
    let r = sphere.radius.scale2(-e_l);
    let e_s = rescale_exponent(l.max_abs().max(r), limit);
    let (l, r) = (l.scale2(-e_s), r.scale2(-e_s));
    let e_s = e_s + e_l;

    let a = d.dot(d);
    let half_b = d.dot(l);
    let c = l.dot(l) - r * r;
    // h = L − (b'/a)·D: from the centre to the ray's closest point; Δ' = a·(r² − |h|²).
    let h = l - d * (half_b / a);
    // A tiny sphere far away has r and h ≪ |L|: rescale them once more so r² and |h|² do not
    // underflow (m is a power of two with Δ' = 4^e_m·disc, so √Δ' = 2^e_m·√disc exactly).
    let e_m = rescale_exponent(h.max_abs().max(r), limit);
    let (h, r) = (h.scale2(-e_m), r.scale2(-e_m));
    let disc = a * (r * r - h.dot(h));
    if disc < F::ZERO {
        return Err(Reason::NoRealRoots);
    }
    let root_m = disc.sqrt();
    let sqrt_disc = root_m.scale2(e_m);
    let q = if half_b >= F::ZERO {
        -(half_b + sqrt_disc)
    } else {
        sqrt_disc - half_b
    };
    let (t0, t1) = if q == F::ZERO {
        // b' = 0 and Δ' = 0: the origin is the tangent point, a double root at 0.
        (F::ZERO, F::ZERO)
    } else {
        let (x, y) = (q / a, c / q);
        // Ordered by a min and a max (minsd, maxsd: two independent compares, where one shared
        // compare became a mask-and-blend swap on the critical path). Neither is NaN; on a tie
        // both are x, which the range tests below cannot tell from (x, y), ±0 included.
        (if y < x { y } else { x }, if x < y { y } else { x })
    };

    let shift = e_s - e_d;
    let (t0_user, t1_user) = (t0.scale2(shift), t1.scale2(shift));
    // A root is compared as it is, ±∞ included (`Range::contains` would skip it and try the
    // other root, which is then not the smallest in range).
    let within = |t: F| range.t_min <= t && t <= range.t_max;
    let (signed_root, t) = if within(t0_user) {
        (-root_m, t0_user)
    } else if within(t1_user) {
        (root_m, t1_user)
    } else if t1_user < range.t_min {
        return Err(Reason::Behind);
    } else {
        return Err(Reason::Beyond);
    };
    if !t.is_finite() {
        // The chosen root's t overflows: it lies before (behind) or past (beyond) every finite t.
        return Err(if t < F::ZERO {
            Reason::Behind
        } else {
            Reason::Beyond
        });
    }
    let t = t + F::ZERO; // −0 → +0
    let point = ray.at(t);
    if !point.is_finite() {
        // Only for scenes near the float limit: the hit the range picks has no representable
        // point, so it is no hit (and the other root is not tried: it is not the contract's hit).
        return Err(Reason::InvalidInput);
    }
    Ok(SphereHit {
        t,
        point,
        h,
        d,
        a,
        signed_root,
    })
}
