//! Many rays against one primitive, structure of arrays in and out, no allocation: the shape
//! of the library's typed-array batch kernels, built on the same single kernel per primitive.

use core::fmt;

use crate::plane::{PlaneHit, PlaneScene, plane_kernel};
use crate::sphere::{SphereHit, SphereScene, sphere_kernel};
use crate::{Float, Plane, Range, Ray, Reason, Sphere, Vec3};

/// Rays as a structure of arrays: ray `i` is origin `(ox[i], oy[i], oz[i])`, direction
/// `(dx[i], dy[i], dz[i])`. All six slices must have the same length.
#[derive(Clone, Copy, Debug)]
pub struct RayBatch<'a, F> {
    /// Origin x components.
    pub ox: &'a [F],
    /// Origin y components.
    pub oy: &'a [F],
    /// Origin z components.
    pub oz: &'a [F],
    /// Direction x components.
    pub dx: &'a [F],
    /// Direction y components.
    pub dy: &'a [F],
    /// Direction z components.
    pub dz: &'a [F],
}

/// Where a batch writes: `t[i]` (`NaN` on a miss) and `code[i]`, the shared result code
/// (0 = hit, else the [`Reason`](crate::Reason) code). Both at least as long as the rays.
#[derive(Debug)]
pub struct BatchOut<'a, F> {
    /// The hit's t per ray, `NaN` for a miss.
    pub t: &'a mut [F],
    /// The result code per ray.
    pub code: &'a mut [u8],
}

/// A batch whose slices do not fit together; nothing was written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BatchLengthError {
    /// The slice that does not fit, e.g. `"rays.dz"` or `"out.t"`.
    pub field: &'static str,
    /// Its length.
    pub len: usize,
    /// The length it needs (the number of rays, `ox.len()`).
    pub needed: usize,
}

impl fmt::Display for BatchLengthError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} has length {}, needs {}",
            self.field, self.len, self.needed
        )
    }
}

impl core::error::Error for BatchLengthError {}

impl<F: Float> RayBatch<'_, F> {
    /// The number of rays, or the first slice whose length differs from `ox`'s.
    fn checked_len(&self, out: &BatchOut<'_, F>) -> Result<usize, BatchLengthError> {
        let n = self.ox.len();
        let fields = [
            ("rays.oy", self.oy.len(), false),
            ("rays.oz", self.oz.len(), false),
            ("rays.dx", self.dx.len(), false),
            ("rays.dy", self.dy.len(), false),
            ("rays.dz", self.dz.len(), false),
            ("out.t", out.t.len(), true),
            ("out.code", out.code.len(), true),
        ];
        for (field, len, at_least) in fields {
            if len < n || (len > n && !at_least) {
                return Err(BatchLengthError {
                    field,
                    len,
                    needed: n,
                });
            }
        }
        Ok(n)
    }
}

/// A kernel's hit as a batch keeps it: its t.
trait BatchHit<F> {
    fn t(&self) -> F;
}

impl<F: Copy> BatchHit<F> for SphereHit<F> {
    #[inline]
    fn t(&self) -> F {
        self.t
    }
}

impl<F: Copy> BatchHit<F> for PlaneHit<F> {
    #[inline]
    fn t(&self) -> F {
        self.t
    }
}

/// Runs `kernel` (a hit, or the miss reason) on every ray, writing t and the code; returns
/// the number of hits. The kernel's whole answer reaches the loop: narrowed to a
/// `Result<f32, Reason>` first, it was packed into one integer and unpacked again per ray.
#[inline]
fn run<F: Float, H: BatchHit<F>>(
    rays: &RayBatch<'_, F>,
    out: &mut BatchOut<'_, F>,
    kernel: impl Fn(Ray<F>) -> Result<H, Reason>,
) -> Result<usize, BatchLengthError> {
    let n = rays.checked_len(out)?;
    // Every slice cut to exactly n: the compiler then proves each index in bounds once, and the
    // loop body has no bounds checks (and no panic paths) to keep it from inlining the kernel.
    let (ox, oy, oz) = (&rays.ox[..n], &rays.oy[..n], &rays.oz[..n]);
    let (dx, dy, dz) = (&rays.dx[..n], &rays.dy[..n], &rays.dz[..n]);
    let (out_t, out_code) = (&mut out.t[..n], &mut out.code[..n]);
    let mut hits = 0;
    for i in 0..n {
        let ray = Ray::new(
            Vec3::new(ox[i], oy[i], oz[i]),
            Vec3::new(dx[i], dy[i], dz[i]),
        );
        (out_t[i], out_code[i]) = match kernel(ray) {
            Ok(hit) => {
                hits += 1;
                (hit.t(), 0)
            }
            Err(reason) => (F::NAN, reason.code()), // no hit has this t
        };
    }
    Ok(hits)
}

/// [`intersect_ray_sphere`](crate::intersect_ray_sphere) for every ray of the batch: writes
/// `out.t` and `out.code`, returns the number of hits, or an error (and writes nothing) if the
/// slice lengths do not fit.
///
/// ```
/// use rayhit::{intersect_sphere_batch, BatchOut, Range, RayBatch, Sphere, Vec3};
///
/// let (ox, oy, oz) = ([0.0f64, 0.0], [0.0, 5.0], [-5.0, -5.0]);
/// let (dx, dy, dz) = ([0.0, 0.0], [0.0, 0.0], [1.0, 1.0]);
/// let rays = RayBatch { ox: &ox, oy: &oy, oz: &oz, dx: &dx, dy: &dy, dz: &dz };
/// let (mut t, mut code) = ([0.0; 2], [0u8; 2]);
/// let sphere = Sphere::new(Vec3::new(0.0, 0.0, 0.0), 1.0);
/// let hits = intersect_sphere_batch(&rays, sphere, Range::default(), BatchOut { t: &mut t, code: &mut code });
/// assert_eq!(hits, Ok(1));
/// assert_eq!((t[0], code), (4.0, [0, 3])); // the second ray passes 5 away: no-real-roots
/// assert!(t[1].is_nan());
/// ```
pub fn intersect_sphere_batch<F: Float>(
    rays: &RayBatch<'_, F>,
    sphere: Sphere<F>,
    range: Range<F>,
    mut out: BatchOut<'_, F>,
) -> Result<usize, BatchLengthError> {
    // The sphere and the range are checked once; a bad one makes every ray invalid input.
    match SphereScene::new(sphere, range) {
        Ok(scene) => run(rays, &mut out, |ray| sphere_kernel(ray, scene)),
        Err(reason) => run(rays, &mut out, |_| Err::<SphereHit<F>, _>(reason)),
    }
}

/// [`intersect_ray_plane`](crate::intersect_ray_plane) for every ray of the batch, as
/// [`intersect_sphere_batch`].
pub fn intersect_plane_batch<F: Float>(
    rays: &RayBatch<'_, F>,
    plane: Plane<F>,
    range: Range<F>,
    mut out: BatchOut<'_, F>,
) -> Result<usize, BatchLengthError> {
    match PlaneScene::new(plane, range) {
        Ok(scene) => run(rays, &mut out, |ray| plane_kernel(ray, scene)),
        Err(reason) => run(rays, &mut out, |_| Err::<PlaneHit<F>, _>(reason)),
    }
}
