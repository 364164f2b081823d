//! # rayhit
//!
//! Numerically careful ray–plane and ray–sphere intersection, the Rust port of the rayhit
//! library: the same contract, the same numerics and the same shared test vectors.
//!
//! - `t` is in units of |direction|: R(t) = origin + t·direction, and the direction need not
//!   be unit. The hit is the smallest root with `t_min ≤ t ≤ t_max` (a closed [`Range`],
//!   by default [0, +∞]).
//! - A miss keeps its [`Reason`]; the intersect functions never panic, and invalid input (non-finite
//!   numbers, a zero direction or normal, radius ≤ 0, a bad range) is
//!   [`Reason::InvalidInput`], never a hit with a non-finite `t`.
//! - Generic over [`Float`]: `f32` (as a GPU computes) and `f64`.
//! - Batch twins over structure-of-arrays slices ([`intersect_sphere_batch`],
//!   [`intersect_plane_batch`]) run the same kernels.
//! - `#![no_std]`, no allocation; the one dependency is `libm` for `sqrt`.
//!
//! ```
//! use rayhit::{intersect_ray_sphere, Intersection, Range, Ray, Sphere, Vec3};
//!
//! let ray = Ray::new(Vec3::new(0.0f32, 0.0, -3.0), Vec3::new(0.0, 0.0, 1.0));
//! let sphere = Sphere::new(Vec3::new(0.0, 0.0, 0.0), 1.0);
//! if let Intersection::Hit { t, point, normal, front_face } =
//!     intersect_ray_sphere(ray, sphere, Range::default())
//! {
//!     assert_eq!(t, 2.0);
//!     assert_eq!(point, Vec3::new(0.0, 0.0, -1.0));
//!     assert_eq!(normal, Vec3::new(0.0, 0.0, -1.0));
//!     assert!(front_face);
//! }
//! ```
#![no_std]
#![warn(missing_docs)]

mod batch;
mod float;
mod plane;
mod primitives;
mod sphere;
mod vec3;

pub use batch::{
    BatchLengthError, BatchOut, RayBatch, intersect_plane_batch, intersect_sphere_batch,
};
pub use float::Float;
pub use plane::intersect_ray_plane;
pub use primitives::{InputError, Intersection, Plane, Range, Ray, Reason, Sphere};
pub use sphere::intersect_ray_sphere;
pub use vec3::Vec3;

// The README's example runs as a doctest too.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
