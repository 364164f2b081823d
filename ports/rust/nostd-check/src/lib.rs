//! A C-callable ray–sphere query built with core only (see Cargo.toml for why it exists).
#![no_std]

use rayhit::{Range, Ray, Sphere, Vec3, intersect_ray_sphere};

/// The shared result code (0 = hit, else the miss reason) of the ray from `o` along `d`
/// against the sphere at `c` with radius `r`, over [0, +∞].
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn rayhit_nostd_sphere_code(
    ox: f32,
    oy: f32,
    oz: f32,
    dx: f32,
    dy: f32,
    dz: f32,
    cx: f32,
    cy: f32,
    cz: f32,
    r: f32,
) -> u8 {
    let ray = Ray::new(Vec3::new(ox, oy, oz), Vec3::new(dx, dy, dz));
    intersect_ray_sphere(ray, Sphere::new(Vec3::new(cx, cy, cz), r), Range::default()).code()
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}
