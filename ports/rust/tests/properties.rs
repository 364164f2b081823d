//! Property tests (proptest) of the contract's metamorphic relations and accuracy bounds.
//! A plain `main` (harness = false): it prints the seed (replay with `RAYHIT_SEED=<seed>`),
//! one line per property, and `N passed, M failed`. `RAYHIT_CASES` sets the cases per property.

use std::cell::Cell;
use std::process::ExitCode;
use std::time::{SystemTime, UNIX_EPOCH};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestError, TestRng, TestRunner};
use rayhit::{
    Float, Intersection, Plane, Range, Ray, Sphere, Vec3, intersect_ray_plane, intersect_ray_sphere,
};

// ---- scenes -------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug)]
struct SphereScene {
    ray: Ray<f64>,
    sphere: Sphere<f64>,
    range: Range<f64>,
}

#[derive(Clone, Copy, Debug)]
struct PlaneScene {
    ray: Ray<f64>,
    plane: Plane<f64>,
    range: Range<f64>,
}

fn cast<F: Float>(v: Vec3<f64>) -> Vec3<F> {
    Vec3::new(F::from_f64(v.x), F::from_f64(v.y), F::from_f64(v.z))
}

fn widen<F: Float>(v: Vec3<F>) -> Vec3<f64> {
    Vec3::new(v.x.to_f64(), v.y.to_f64(), v.z.to_f64())
}

fn cast_range<F: Float>(r: Range<f64>) -> Range<F> {
    Range::new(F::from_f64(r.t_min), F::from_f64(r.t_max))
}

impl SphereScene {
    fn solve<F: Float>(&self) -> Intersection<F> {
        let ray = Ray::new(cast(self.ray.origin), cast(self.ray.direction));
        let sphere = Sphere::new(cast(self.sphere.center), F::from_f64(self.sphere.radius));
        intersect_ray_sphere(ray, sphere, cast_range(self.range))
    }

    /// The scene rounded to f32 and widened back: exactly what an f32 kernel sees, in f64.
    fn rounded32(&self) -> Self {
        let c = |v| widen(cast::<f32>(v));
        let f = |x: f64| x as f32 as f64;
        Self {
            ray: Ray::new(c(self.ray.origin), c(self.ray.direction)),
            sphere: Sphere::new(c(self.sphere.center), f(self.sphere.radius)),
            range: Range::new(f(self.range.t_min), f(self.range.t_max)),
        }
    }
}

impl PlaneScene {
    fn solve<F: Float>(&self) -> Intersection<F> {
        let ray = Ray::new(cast(self.ray.origin), cast(self.ray.direction));
        let plane = Plane::new(cast(self.plane.point), cast(self.plane.normal));
        intersect_ray_plane(ray, plane, cast_range(self.range))
    }

    fn rounded32(&self) -> Self {
        let c = |v| widen(cast::<f32>(v));
        let f = |x: f64| x as f32 as f64;
        Self {
            ray: Ray::new(c(self.ray.origin), c(self.ray.direction)),
            plane: Plane::new(c(self.plane.point), c(self.plane.normal)),
            range: Range::new(f(self.range.t_min), f(self.range.t_max)),
        }
    }
}

fn vec3(s: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = Vec3<f64>> {
    (s.clone(), s.clone(), s).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn point() -> impl Strategy<Value = Vec3<f64>> {
    prop_oneof![vec3(-10.0..10.0f64), vec3(-1000.0..1000.0f64)]
}

/// A non-zero direction of length 2^-8 to 2^8 times about 1.
fn direction() -> impl Strategy<Value = Vec3<f64>> {
    (vec3(-1.0..1.0f64), -8i32..=8)
        .prop_filter("direction too short", |(d, _)| d.max_abs() > 1e-3)
        .prop_map(|(d, e)| d.scale2(e))
}

fn range() -> impl Strategy<Value = Range<f64>> {
    prop_oneof![
        3 => Just(Range::default()),
        1 => (-5.0..5.0f64, 0.0..50.0f64).prop_map(|(a, w)| Range::new(a, a + w)),
        1 => (-5.0..5.0f64).prop_map(|a| Range::new(a, f64::INFINITY)),
    ]
}

/// Rays aimed at the sphere (within 1.3 radii of the centre, so hits, misses and grazes all
/// occur), from outside or inside, with any direction length.
fn sphere_scene() -> impl Strategy<Value = SphereScene> {
    let center = point();
    let radius = prop_oneof![0.01..1.0f64, 1.0..100.0f64];
    let inside = any::<bool>();
    (
        center,
        radius,
        point(),
        vec3(-1.0..1.0f64),
        inside,
        vec3(-1.3..1.3f64),
        -8i32..=8,
        range(),
    )
        .prop_filter_map(
            "zero direction",
            |(c, r, far, near, inside, aim, e, range)| {
                let origin = if inside { c + near * r } else { far };
                let d = (c + aim * r) - origin;
                if d.max_abs() <= r * 1e-6 {
                    return None;
                }
                let d = d.scale2(e - d.max_abs().exponent());
                let ray = Ray::new(origin, d);
                Some(SphereScene {
                    ray,
                    sphere: Sphere::new(c, r),
                    range,
                })
            },
        )
}

fn plane_scene() -> impl Strategy<Value = PlaneScene> {
    let normal = (vec3(-1.0..1.0f64), -8i32..=8)
        .prop_filter("normal too short", |(n, _)| n.max_abs() > 1e-3)
        .prop_map(|(n, e)| n.scale2(e));
    (point(), direction(), point(), normal, range()).prop_map(|(o, d, p, n, range)| PlaneScene {
        ray: Ray::new(o, d),
        plane: Plane::new(p, n),
        range,
    })
}

// ---- checks -------------------------------------------------------------------------------

fn ensure(ok: bool, what: impl FnOnce() -> String) -> Result<(), TestCaseError> {
    if ok {
        Ok(())
    } else {
        Err(TestCaseError::fail(what()))
    }
}

/// `b` is `a` with t multiplied by `t_factor` and the point by `p_factor`, bit for bit.
fn scaled_copy<F: Float>(
    a: Intersection<F>,
    b: Intersection<F>,
    t_exp: i32,
    p_exp: i32,
) -> Result<(), TestCaseError> {
    match (a, b) {
        (
            Intersection::Hit {
                t,
                point,
                normal,
                front_face,
            },
            Intersection::Hit {
                t: t2,
                point: p2,
                normal: n2,
                front_face: f2,
            },
        ) => ensure(
            t2 == t.scale2(t_exp) && p2 == point.scale2(p_exp) && n2 == normal && f2 == front_face,
            || format!("{a:?} became {b:?}"),
        ),
        (Intersection::Miss(r), Intersection::Miss(r2)) => {
            ensure(r == r2, || format!("{r} became {r2}"))
        }
        _ => Err(TestCaseError::fail(format!("{a:?} became {b:?}"))),
    }
}

fn scale_range(r: Range<f64>, e: i32) -> Range<f64> {
    Range::new(r.t_min.scale2(e), r.t_max.scale2(e))
}

fn sphere_direction_scaling<F: Float>((s, k): (SphereScene, i32)) -> Result<(), TestCaseError> {
    // R(t) = O + t·D = O + (t/2^k)·(2^k·D): the same hit at t·2^-k, range scaled alike.
    let scaled = SphereScene {
        ray: Ray::new(s.ray.origin, s.ray.direction.scale2(k)),
        range: scale_range(s.range, -k),
        ..s
    };
    scaled_copy(s.solve::<F>(), scaled.solve::<F>(), -k, 0)
}

fn plane_direction_scaling<F: Float>((s, k): (PlaneScene, i32)) -> Result<(), TestCaseError> {
    let scaled = PlaneScene {
        ray: Ray::new(s.ray.origin, s.ray.direction.scale2(k)),
        range: scale_range(s.range, -k),
        ..s
    };
    scaled_copy(s.solve::<F>(), scaled.solve::<F>(), -k, 0)
}

fn plane_normal_flip<F: Float>((s, k): (PlaneScene, i32)) -> Result<(), TestCaseError> {
    // −2^k·n is the same plane seen from the other side.
    let flipped = PlaneScene {
        plane: Plane::new(s.plane.point, -s.plane.normal.scale2(k)),
        ..s
    };
    let (a, b) = (s.solve::<F>(), flipped.solve::<F>());
    match (a, b) {
        (
            Intersection::Hit {
                t,
                point,
                normal,
                front_face,
            },
            Intersection::Hit {
                t: t2,
                point: p2,
                normal: n2,
                front_face: f2,
            },
        ) => ensure(
            t2 == t && p2 == point && n2 == -normal && f2 != front_face,
            || format!("{a:?} became {b:?}"),
        ),
        (Intersection::Miss(r), Intersection::Miss(r2)) => {
            ensure(r == r2, || format!("{r} became {r2}"))
        }
        _ => Err(TestCaseError::fail(format!("{a:?} became {b:?}"))),
    }
}

fn sphere_scene_scaling((s, k, j): (SphereScene, i32, i32)) -> Result<(), TestCaseError> {
    // Positions ×2^k and D ×2^j: t ×2^(k−j), exactly, from 2^-450 to 2^450 (about 1e±135).
    let scaled = SphereScene {
        ray: Ray::new(s.ray.origin.scale2(k), s.ray.direction.scale2(j)),
        sphere: Sphere::new(s.sphere.center.scale2(k), s.sphere.radius.scale2(k)),
        range: scale_range(s.range, k - j),
    };
    scaled_copy(s.solve::<f64>(), scaled.solve::<f64>(), k - j, k)
}

fn plane_scene_scaling((s, k, j, m): (PlaneScene, i32, i32, i32)) -> Result<(), TestCaseError> {
    let scaled = PlaneScene {
        ray: Ray::new(s.ray.origin.scale2(k), s.ray.direction.scale2(j)),
        plane: Plane::new(s.plane.point.scale2(k), s.plane.normal.scale2(m)),
        range: scale_range(s.range, k - j),
    };
    scaled_copy(s.solve::<f64>(), scaled.solve::<f64>(), k - j, k)
}

/// Root pair of the exact-input quadratic, in f64, by the textbook-stable formula (an
/// independent reference for the margins), with ρ = (r² − |h|²)/r².
fn sphere_roots(s: &SphereScene) -> (f64, f64, f64) {
    let (d, l, r) = (
        s.ray.direction,
        s.ray.origin - s.sphere.center,
        s.sphere.radius,
    );
    let (a, b) = (d.dot(d), d.dot(l));
    let h = l - d * (b / a);
    let rho = (r * r - h.dot(h)) / (r * r);
    let disc = a * (r * r - h.dot(h));
    if disc < 0.0 {
        return (f64::NAN, f64::NAN, rho);
    }
    let q = -(b + b.signum() * disc.sqrt());
    let (x, y) = (q / a, (l.dot(l) - r * r) / q);
    (x.min(y), x.max(y), rho)
}

/// Counts how many cases were far enough from grazing to be compared.
struct Counted<'a>(&'a Cell<u32>);

impl Counted<'_> {
    fn bump(&self) {
        self.0.set(self.0.get() + 1);
    }
}

fn f32_agrees_sphere(s: SphereScene, checked: &Counted) -> Result<(), TestCaseError> {
    let s = s.rounded32();
    let (t0, t1, rho) = sphere_roots(&s);
    let scale = (s.ray.origin - s.sphere.center).length() + s.sphere.radius;
    let margin = 1e-3 * scale / s.ray.direction.length();
    let near = |t: f64, bound: f64| bound.is_finite() && (t - bound).abs() <= margin;
    let edges = [t0, t1]
        .iter()
        .any(|&t| near(t, s.range.t_min) || near(t, s.range.t_max));
    if rho.abs() < 1e-2 || (rho > 0.0 && edges) {
        return Ok(()); // grazing or at a range edge: either answer is within rounding
    }
    checked.bump();
    let (a, b) = (s.solve::<f64>(), s.solve::<f32>());
    ensure(a.code() == b.code(), || format!("f64 {a:?} but f32 {b:?}"))?;
    if let (Some(ta), Some(tb)) = (a.t(), b.t()) {
        ensure((ta - tb.to_f64()).abs() <= margin, || {
            format!("f64 t = {ta}, f32 t = {tb}")
        })?;
    }
    Ok(())
}

fn f32_agrees_plane(s: PlaneScene, checked: &Counted) -> Result<(), TestCaseError> {
    let s = s.rounded32();
    let (n, d) = (s.plane.normal, s.ray.direction);
    let kappa = n.dot(d).abs() / (n.length() * d.length());
    let t = n.dot(s.plane.point - s.ray.origin) / n.dot(d);
    let scale = s.ray.origin.length() + s.plane.point.length();
    let margin = 1e-3 * scale / (d.length() * kappa.max(1e-300));
    let near = |bound: f64| bound.is_finite() && (t - bound).abs() <= margin;
    if kappa < 1e-2 || near(s.range.t_min) || near(s.range.t_max) {
        return Ok(()); // near-parallel or at a range edge
    }
    checked.bump();
    let (a, b) = (s.solve::<f64>(), s.solve::<f32>());
    ensure(a.code() == b.code(), || format!("f64 {a:?} but f32 {b:?}"))?;
    if let (Some(ta), Some(tb)) = (a.t(), b.t()) {
        ensure((ta - tb.to_f64()).abs() <= margin, || {
            format!("f64 t = {ta}, f32 t = {tb}")
        })?;
    }
    Ok(())
}

/// The hit is on the sphere: ||P − C| − r| ≤ 64ε·(|O| + |C| + r), and the normal is unit.
fn sphere_hit_on_surface<F: Float>(s: SphereScene) -> Result<(), TestCaseError> {
    let Intersection::Hit {
        t, point, normal, ..
    } = s.solve::<F>()
    else {
        return Ok(());
    };
    let s = if F::MANTISSA_DIGITS < 53 {
        s.rounded32()
    } else {
        s
    };
    let eps = F::EPSILON.to_f64();
    let scale = s.ray.origin.length() + s.sphere.center.length() + s.sphere.radius;
    let residual = ((widen(point) - s.sphere.center).length() - s.sphere.radius).abs();
    ensure(s.range.contains(t.to_f64()), || {
        format!("t = {t:?} outside {:?}", s.range)
    })?;
    ensure(residual <= 64.0 * eps * scale, || {
        format!("point {point:?} is {residual:e} off the sphere (scale {scale:e})")
    })?;
    let len = widen(normal).length();
    ensure((len - 1.0).abs() <= 4.0 * eps, || {
        format!("|normal| = {len}")
    })
}

/// The hit is on the plane: |n̂·(P − P₀)| ≤ 64ε·(|O| + |P₀| + |t·D|), and the normal is unit.
fn plane_hit_on_surface<F: Float>(s: PlaneScene) -> Result<(), TestCaseError> {
    let Intersection::Hit {
        t, point, normal, ..
    } = s.solve::<F>()
    else {
        return Ok(());
    };
    let s = if F::MANTISSA_DIGITS < 53 {
        s.rounded32()
    } else {
        s
    };
    let eps = F::EPSILON.to_f64();
    let t64 = t.to_f64();
    let scale =
        s.ray.origin.length() + s.plane.point.length() + t64.abs() * s.ray.direction.length();
    let residual = s
        .plane
        .normal
        .normalized()
        .dot(widen(point) - s.plane.point)
        .abs();
    ensure(s.range.contains(t64), || {
        format!("t = {t:?} outside {:?}", s.range)
    })?;
    ensure(residual <= 64.0 * eps * scale, || {
        format!("point {point:?} is {residual:e} off the plane (scale {scale:e})")
    })?;
    let len = widen(normal).length();
    ensure((len - 1.0).abs() <= 4.0 * eps, || {
        format!("|normal| = {len}")
    })
}

// ---- runner -------------------------------------------------------------------------------

struct Suite {
    seed: u64,
    cases: u32,
    index: u64,
    passed: u32,
    failed: u32,
}

impl Suite {
    /// A runner seeded from the suite's seed and the property's position, so one printed seed
    /// replays every property.
    fn runner(&mut self) -> TestRunner {
        self.index += 1;
        let mut x = self.seed ^ self.index.wrapping_mul(0x9E37_79B9_7F4A_7C15);
        let mut bytes = [0u8; 32];
        for chunk in bytes.chunks_mut(8) {
            // splitmix64: spreads one u64 over the 32 seed bytes ChaCha wants.
            x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            chunk.copy_from_slice(&(z ^ (z >> 31)).to_le_bytes());
        }
        let config = Config {
            cases: self.cases,
            failure_persistence: None,
            max_global_rejects: self.cases,
            ..Config::default()
        };
        TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &bytes))
    }

    fn check<S: Strategy>(
        &mut self,
        name: &str,
        strategy: S,
        test: impl Fn(S::Value) -> Result<(), TestCaseError>,
    ) where
        S::Value: std::fmt::Debug,
    {
        match self.runner().run(&strategy, test) {
            Ok(()) => {
                self.passed += 1;
                println!("  ok   {name} ({} cases)", self.cases);
            }
            Err(TestError::Fail(why, input)) => {
                self.failed += 1;
                println!("  FAIL {name}: {why}\n       minimal input: {input:?}");
            }
            Err(TestError::Abort(why)) => {
                self.failed += 1;
                println!("  FAIL {name}: aborted: {why}");
            }
        }
    }
}

fn main() -> ExitCode {
    let seed = std::env::var("RAYHIT_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| {
            SystemTime::now()
                .duration_since(UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos() as u64)
        });
    let cases = std::env::var("RAYHIT_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    println!("properties: seed {seed} (replay with RAYHIT_SEED={seed}), {cases} cases each");
    let mut suite = Suite {
        seed,
        cases,
        index: 0,
        passed: 0,
        failed: 0,
    };
    let k = -40i32..=40;
    let big = -450i32..=450;

    suite.check(
        "sphere: D·2^k gives t·2^-k exactly (f64)",
        (sphere_scene(), k.clone()),
        sphere_direction_scaling::<f64>,
    );
    suite.check(
        "sphere: D·2^k gives t·2^-k exactly (f32)",
        (sphere_scene(), k.clone()),
        sphere_direction_scaling::<f32>,
    );
    suite.check(
        "plane: D·2^k gives t·2^-k exactly (f64)",
        (plane_scene(), k.clone()),
        plane_direction_scaling::<f64>,
    );
    suite.check(
        "plane: D·2^k gives t·2^-k exactly (f32)",
        (plane_scene(), k.clone()),
        plane_direction_scaling::<f32>,
    );
    suite.check(
        "plane: flipping the normal keeps t and flips front_face (f64)",
        (plane_scene(), k.clone()),
        plane_normal_flip::<f64>,
    );
    suite.check(
        "plane: flipping the normal keeps t and flips front_face (f32)",
        (plane_scene(), -20i32..=20),
        plane_normal_flip::<f32>,
    );
    suite.check(
        "sphere: scene ×2^k, D ×2^j, |k|,|j| ≤ 450, scales t exactly (f64)",
        (sphere_scene(), big.clone(), big.clone()),
        sphere_scene_scaling,
    );
    suite.check(
        "plane: scene ×2^k, D ×2^j, n ×2^m, |k|,|j|,|m| ≤ 450, scales t exactly (f64)",
        (plane_scene(), big.clone(), big.clone(), big),
        plane_scene_scaling,
    );

    let checked = Cell::new(0);
    suite.check(
        "sphere: f32 classifies as f64 away from grazing and range edges",
        sphere_scene(),
        |s| f32_agrees_sphere(s, &Counted(&checked)),
    );
    let sphere_checked = checked.replace(0);
    suite.check(
        "plane: f32 classifies as f64 away from near-parallel and range edges",
        plane_scene(),
        |s| f32_agrees_plane(s, &Counted(&checked)),
    );
    let plane_checked = checked.get();
    println!(
        "       (compared {sphere_checked} sphere and {plane_checked} plane cases; the rest were within rounding of an edge)"
    );
    if 2 * sphere_checked < cases || 2 * plane_checked < cases {
        println!("  FAIL fewer than half the cases were far enough from an edge to compare");
        suite.failed += 1;
    }

    suite.check(
        "sphere: hits lie on the sphere, unit normal (f64)",
        sphere_scene(),
        sphere_hit_on_surface::<f64>,
    );
    suite.check(
        "sphere: hits lie on the sphere, unit normal (f32)",
        sphere_scene(),
        sphere_hit_on_surface::<f32>,
    );
    suite.check(
        "plane: hits lie on the plane, unit normal (f64)",
        plane_scene(),
        plane_hit_on_surface::<f64>,
    );
    suite.check(
        "plane: hits lie on the plane, unit normal (f32)",
        plane_scene(),
        plane_hit_on_surface::<f32>,
    );

    println!(
        "properties: {} passed, {} failed",
        suite.passed, suite.failed
    );
    if suite.failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
