//! Every case of the library contract (issue 2's table), in f32 and f64.

use rayhit::{
    Float, Intersection, Plane, Range, Ray, Reason, Sphere, Vec3, intersect_ray_plane,
    intersect_ray_sphere,
};

/// Runs the body once with `F = f32` and once with `F = f64`.
macro_rules! both {
    ($name:ident, $body:block) => {
        #[test]
        fn $name() {
            fn run<F: Float>() $body
            run::<f32>();
            run::<f64>();
        }
    };
}

fn v<F: Float>(x: f64, y: f64, z: f64) -> Vec3<F> {
    Vec3::new(F::from_f64(x), F::from_f64(y), F::from_f64(z))
}

fn ray<F: Float>(o: [f64; 3], d: [f64; 3]) -> Ray<F> {
    Ray::new(v(o[0], o[1], o[2]), v(d[0], d[1], d[2]))
}

fn plane<F: Float>(p: [f64; 3], n: [f64; 3]) -> Plane<F> {
    Plane::new(v(p[0], p[1], p[2]), v(n[0], n[1], n[2]))
}

fn sphere<F: Float>(c: [f64; 3], r: f64) -> Sphere<F> {
    Sphere::new(v(c[0], c[1], c[2]), F::from_f64(r))
}

fn range<F: Float>(t_min: f64, t_max: f64) -> Range<F> {
    Range::new(F::from_f64(t_min), F::from_f64(t_max))
}

fn all<F: Float>() -> Range<F> {
    Range::default()
}

/// The hit's fields, or a panic naming the miss reason.
fn hit<F: Float>(result: Intersection<F>) -> (F, Vec3<F>, Vec3<F>, bool) {
    match result {
        Intersection::Hit {
            t,
            point,
            normal,
            front_face,
        } => (t, point, normal, front_face),
        Intersection::Miss(reason) => panic!("expected a hit, got {reason}"),
    }
}

fn miss<F: Float>(result: Intersection<F>) -> Reason {
    match result {
        Intersection::Miss(reason) => reason,
        Intersection::Hit { t, .. } => panic!("expected a miss, got a hit at t = {t:?}"),
    }
}

fn close(actual: f64, expected: f64, tol: f64) {
    assert!(
        (actual - expected).abs() <= tol,
        "{actual} is not within {tol} of {expected}"
    );
}

// ---- plane --------------------------------------------------------------------------------

both!(plane_hit_ahead_is_numer_over_denom, {
    let r = intersect_ray_plane(
        ray::<F>([1., 2., 3.], [0., 0., -2.]),
        plane([0., 0., -1.], [0., 0., 1.]),
        all(),
    );
    let (t, point, normal, front) = hit(r);
    assert_eq!(t, F::from_f64(2.0));
    assert_eq!(point, v(1., 2., -1.));
    assert_eq!(normal, v(0., 0., 1.));
    assert!(front);
});

both!(plane_normal_is_normalised_and_back_face_flagged, {
    let r = intersect_ray_plane(
        ray::<F>([0., 0., 0.], [0., 0., 1.]),
        plane([0., 0., 3.], [0., 0., 5.]),
        all(),
    );
    let (t, _, normal, front) = hit(r);
    assert_eq!(t, F::from_f64(3.0));
    assert_eq!(normal, v(0., 0., 1.));
    assert!(!front, "D·n > 0: the ray arrives from behind the normal");
});

both!(plane_behind_the_origin_is_behind, {
    let r = intersect_ray_plane(
        ray::<F>([0., 0., 0.], [0., 0., 1.]),
        plane([0., 0., -1.], [0., 0., 1.]),
        all(),
    );
    assert_eq!(miss(r), Reason::Behind);
});

both!(plane_past_t_max_is_beyond, {
    let r = intersect_ray_plane(
        ray::<F>([0., 0., 0.], [0., 0., 1.]),
        plane([0., 0., 10.], [0., 0., 1.]),
        range(0., 5.),
    );
    assert_eq!(miss(r), Reason::Beyond);
});

both!(plane_range_is_closed_at_both_ends, {
    let (o, d, p, n) = ([0., 0., 0.], [0., 0., 1.], [0., 0., 4.], [0., 0., 1.]);
    assert_eq!(
        intersect_ray_plane(ray::<F>(o, d), plane(p, n), range(4., 9.)).t(),
        Some(F::from_f64(4.))
    );
    assert_eq!(
        intersect_ray_plane(ray::<F>(o, d), plane(p, n), range(1., 4.)).t(),
        Some(F::from_f64(4.))
    );
    assert_eq!(
        intersect_ray_plane(ray::<F>(o, d), plane(p, n), range(4., 4.)).t(),
        Some(F::from_f64(4.))
    );
});

both!(plane_parallel_off_the_plane_is_parallel_never_infinite_t, {
    let r = intersect_ray_plane(
        ray::<F>([0., 0., 1.], [1., 2., 0.]),
        plane([0., 0., 0.], [0., 0., 1.]),
        all(),
    );
    assert_eq!(miss(r), Reason::Parallel);
});

both!(plane_parallel_in_the_plane_is_in_plane_never_nan, {
    let r = intersect_ray_plane(
        ray::<F>([3., 4., 0.], [1., 2., 0.]),
        plane([0., 0., 0.], [0., 0., 1.]),
        all(),
    );
    assert_eq!(miss(r), Reason::InPlane);
});

both!(plane_near_parallel_with_overflowing_t_is_parallel, {
    // D·n ≠ 0 but t = 1e10 / 1e-300 (or 1e-30 in f32) is not representable.
    let tiny = if F::MAX_EXP > 200 { 1e-300 } else { 1e-30 };
    let r = intersect_ray_plane(
        ray::<F>([0., 0., 0.], [1., 0., tiny]),
        plane([0., 0., 1e10], [0., 0., 1.]),
        all(),
    );
    assert_eq!(miss(r), Reason::Parallel);
});

both!(plane_finite_t_with_an_overflowing_point_is_invalid_input, {
    // t = 1 exactly, the point F::MAX + ulp/2 rounds to infinity: not parallel, never a hit.
    let (max, half_ulp) = if F::MAX_EXP > 200 {
        (f64::MAX, 2f64.powi(970))
    } else {
        (f64::from(f32::MAX), 2f64.powi(103))
    };
    let floor = plane([max, 0., 0.], [0., 0., 1.]);
    let r = intersect_ray_plane(ray::<F>([max, 0., -1.], [half_ulp, 0., 1.]), floor, all());
    assert_eq!(miss(r), Reason::InvalidInput);
    // a quarter ulp rounds back to F::MAX: a hit there
    let (t, point, _, _) = hit(intersect_ray_plane(
        ray::<F>([max, 0., -1.], [half_ulp / 2., 0., 1.]),
        floor,
        all(),
    ));
    assert_eq!((t, point.x), (F::ONE, F::from_f64(max)));
});

both!(sphere_exit_point_past_the_range_is_invalid_input, {
    let (max, half_ulp) = if F::MAX_EXP > 200 {
        (f64::MAX, 2f64.powi(970))
    } else {
        (f64::from(f32::MAX), 2f64.powi(103))
    };
    let from_centre = ray::<F>([max, 0., 0.], [1., 0., 0.]);
    let r = intersect_ray_sphere(from_centre, sphere([max, 0., 0.], half_ulp), all());
    assert_eq!(miss(r), Reason::InvalidInput);
    let (_, point, _, _) = hit(intersect_ray_sphere(
        from_centre,
        sphere([max, 0., 0.], half_ulp / 2.),
        all(),
    ));
    assert_eq!(point.x, F::from_f64(max));
});

both!(
    plane_origin_on_the_plane_hits_at_zero_only_when_t_min_is_zero,
    {
        let (o, d, p, n) = ([1., 1., 2.], [0., 1., 1.], [0., 0., 2.], [0., 0., 1.]);
        let (t, point, _, _) = hit(intersect_ray_plane(ray::<F>(o, d), plane(p, n), all()));
        assert_eq!(t, F::ZERO);
        assert!(t.to_f64().is_sign_positive(), "t = +0, not -0");
        assert_eq!(point, v(1., 1., 2.));
        let later = range(1e-6, f64::INFINITY);
        assert_eq!(
            miss(intersect_ray_plane(ray::<F>(o, d), plane(p, n), later)),
            Reason::Behind
        );
    }
);

both!(plane_invalid_inputs_are_invalid_input, {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let good_ray = ray::<F>([0., 0., 0.], [0., 0., 1.]);
    let good_plane = plane::<F>([0., 0., 1.], [0., 0., 1.]);
    let cases: [(Ray<F>, Plane<F>, Range<F>); 9] = [
        (ray([nan, 0., 0.], [0., 0., 1.]), good_plane, all()),
        (ray([0., 0., 0.], [0., inf, 1.]), good_plane, all()),
        (ray([0., 0., 0.], [0., 0., 0.]), good_plane, all()),
        (good_ray, plane([0., -inf, 1.], [0., 0., 1.]), all()),
        (good_ray, plane([0., 0., 1.], [0., 0., 0.]), all()),
        (good_ray, plane([0., 0., 1.], [nan, 0., 1.]), all()),
        (good_ray, good_plane, range(2., 1.)),
        (good_ray, good_plane, range(nan, 1.)),
        (good_ray, good_plane, range(0., nan)),
    ];
    for (i, (r, p, rg)) in cases.into_iter().enumerate() {
        assert_eq!(
            intersect_ray_plane(r, p, rg),
            Intersection::Miss(Reason::InvalidInput),
            "case {i}"
        );
    }
});

#[test]
fn plane_extreme_magnitudes_keep_t_exact_in_f64() {
    // numer = 1e-150·1e150, denom = 1e-150·1e-150: plain products stay normal.
    let r = intersect_ray_plane(
        ray::<f64>([0., 0., 0.], [0., 0., 1e-150]),
        plane([0., 0., 1e150], [0., 0., 1e-150]),
        all(),
    );
    let (t, point, normal, _) = hit(r);
    close(t, 1e300, 1e285);
    close(point.z, 1e150, 1e135);
    assert_eq!(normal, v(0., 0., 1.));
    // Components 1e±150 mixed inside one vector: the only non-zero product is 1e-150·1e-150.
    let r = intersect_ray_plane(
        ray::<f64>([0., 0., 0.], [0., 1e-150, 1e150]),
        plane([0., 1., 0.], [1e150, 1e-150, 0.]),
        all(),
    );
    let (t, point, _, _) = hit(r);
    close(t, 1e150, 1e135);
    close(point.y, 1.0, 1e-15);
}

#[test]
fn plane_beyond_1e150_scales_instead_of_underflowing() {
    // 1e-200·1e-200 underflows in plain f64; the tamed computation still finds t = 1e-10/1e-200.
    let r = intersect_ray_plane(
        ray::<f64>([0., 0., 0.], [0., 0., 1e-200]),
        plane([0., 0., 1e-10], [0., 0., 1e-200]),
        all(),
    );
    close(r.t().expect("a hit"), 1e190, 1e175);
}

// ---- sphere -------------------------------------------------------------------------------

both!(sphere_both_roots_ahead_hits_the_nearer_from_the_front, {
    let r = intersect_ray_sphere(
        ray::<F>([0., 0., -5.], [0., 0., 1.]),
        sphere([0., 0., 0.], 1.),
        all(),
    );
    let (t, point, normal, front) = hit(r);
    assert_eq!(t, F::from_f64(4.));
    assert_eq!(point, v(0., 0., -1.));
    assert_eq!(normal, v(0., 0., -1.));
    assert!(front);
});

both!(sphere_t_is_in_units_of_the_direction_length, {
    let r = intersect_ray_sphere(
        ray::<F>([0., 0., -5.], [0., 0., 4.]),
        sphere([0., 0., 0.], 1.),
        all(),
    );
    assert_eq!(r.t(), Some(F::ONE));
    let r = intersect_ray_sphere(
        ray::<F>([0., 0., -5.], [0., 0., 0.125]),
        sphere([0., 0., 0.], 1.),
        all(),
    );
    assert_eq!(r.t(), Some(F::from_f64(32.)));
});

both!(sphere_negative_discriminant_is_no_real_roots, {
    let r = intersect_ray_sphere(
        ray::<F>([0., 2., -5.], [0., 0., 1.]),
        sphere([0., 0., 0.], 1.),
        all(),
    );
    assert_eq!(miss(r), Reason::NoRealRoots);
});

both!(sphere_tangent_hits_at_the_double_root, {
    let r = intersect_ray_sphere(
        ray::<F>([0., 1., -5.], [0., 0., 1.]),
        sphere([0., 0., 0.], 1.),
        all(),
    );
    let (t, point, normal, front) = hit(r);
    assert_eq!(t, F::from_f64(5.));
    assert_eq!(point, v(0., 1., 0.));
    assert_eq!(normal, v(0., 1., 0.));
    assert!(!front, "D·n = 0 is not < 0");
});

both!(sphere_origin_inside_returns_the_exit_point_from_the_back, {
    let r = intersect_ray_sphere(
        ray::<F>([0., 0., 0.5], [0., 0., 1.]),
        sphere([0., 0., 0.], 2.),
        all(),
    );
    let (t, point, normal, front) = hit(r);
    assert_eq!(t, F::from_f64(1.5));
    assert_eq!(point, v(0., 0., 2.));
    assert_eq!(normal, v(0., 0., 1.));
    assert!(!front);
});

both!(sphere_both_roots_before_t_min_is_behind, {
    let r = intersect_ray_sphere(
        ray::<F>([0., 0., 5.], [0., 0., 1.]),
        sphere([0., 0., 0.], 1.),
        all(),
    );
    assert_eq!(miss(r), Reason::Behind);
    let r = intersect_ray_sphere(
        ray::<F>([0., 0., -5.], [0., 0., 1.]),
        sphere([0., 0., 0.], 1.),
        range(7., 9.),
    );
    assert_eq!(miss(r), Reason::Behind);
});

both!(sphere_roots_past_t_max_are_beyond, {
    let r = intersect_ray_sphere(
        ray::<F>([0., 0., -5.], [0., 0., 1.]),
        sphere([0., 0., 0.], 1.),
        range(0., 3.),
    );
    assert_eq!(miss(r), Reason::Beyond);
    // Between the roots: t0 < t_min and t1 > t_max.
    let r = intersect_ray_sphere(
        ray::<F>([0., 0., -5.], [0., 0., 1.]),
        sphere([0., 0., 0.], 1.),
        range(4.5, 5.5),
    );
    assert_eq!(miss(r), Reason::Beyond);
});

both!(sphere_range_is_closed_and_picks_the_smallest_root_in_it, {
    let (o, d) = ([0., 0., -5.], [0., 0., 1.]);
    let s = sphere::<F>([0., 0., 0.], 1.);
    assert_eq!(
        intersect_ray_sphere(ray::<F>(o, d), s, range(0., 4.)).t(),
        Some(F::from_f64(4.))
    );
    assert_eq!(
        intersect_ray_sphere(ray::<F>(o, d), s, range(4., 4.)).t(),
        Some(F::from_f64(4.))
    );
    let (t, _, _, front) = hit(intersect_ray_sphere(ray::<F>(o, d), s, range(4.5, 10.)));
    assert_eq!((t, front), (F::from_f64(6.), false));
    assert_eq!(
        intersect_ray_sphere(ray::<F>(o, d), s, range(6., 6.)).t(),
        Some(F::from_f64(6.))
    );
    assert_eq!(
        intersect_ray_sphere(ray::<F>(o, d), s, range(-10., 10.)).t(),
        Some(F::from_f64(4.))
    );
});

both!(sphere_origin_on_the_surface_hits_at_zero_or_the_far_root, {
    let s = sphere::<F>([0., 0., 0.], 1.);
    let inward = ray::<F>([0., 0., -1.], [0., 0., 1.]);
    let (t, point, normal, front) = hit(intersect_ray_sphere(inward, s, all()));
    assert_eq!(
        (t, point, normal, front),
        (F::ZERO, v(0., 0., -1.), v(0., 0., -1.), true)
    );
    let (t, _, normal, front) = hit(intersect_ray_sphere(inward, s, range(1e-4, f64::INFINITY)));
    assert_eq!((t, normal, front), (F::from_f64(2.), v(0., 0., 1.), false));
    let outward = ray::<F>([0., 0., -1.], [0., 0., -1.]);
    let (t, _, _, front) = hit(intersect_ray_sphere(outward, s, all()));
    assert_eq!((t, front), (F::ZERO, false));
    assert_eq!(
        miss(intersect_ray_sphere(outward, s, range(1e-4, f64::INFINITY))),
        Reason::Behind
    );
    // Tangent at the origin itself: b' = 0 and Δ' = 0, the double root is t = 0.
    let grazing = ray::<F>([0., 0., -1.], [1., 0., 0.]);
    assert_eq!(intersect_ray_sphere(grazing, s, all()).t(), Some(F::ZERO));
});

both!(sphere_invalid_inputs_are_invalid_input, {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let good_ray = ray::<F>([0., 0., -5.], [0., 0., 1.]);
    let good = sphere::<F>([0., 0., 0.], 1.);
    let cases: [(Ray<F>, Sphere<F>, Range<F>); 12] = [
        (ray([0., nan, -5.], [0., 0., 1.]), good, all()),
        (ray([0., 0., -5.], [0., 0., -inf]), good, all()),
        (ray([0., 0., -5.], [0., 0., 0.]), good, all()),
        (good_ray, sphere([inf, 0., 0.], 1.), all()),
        (good_ray, sphere([0., 0., 0.], 0.), all()),
        (good_ray, sphere([0., 0., 0.], -1.), all()),
        (good_ray, sphere([0., 0., 0.], nan), all()),
        (good_ray, sphere([0., 0., 0.], inf), all()),
        (good_ray, good, range(5., 4.)),
        (good_ray, good, range(nan, 4.)),
        (good_ray, good, range(0., nan)),
        (good_ray, good, range(inf, -inf)),
    ];
    for (i, (r, s, rg)) in cases.into_iter().enumerate() {
        assert_eq!(
            intersect_ray_sphere(r, s, rg),
            Intersection::Miss(Reason::InvalidInput),
            "case {i}"
        );
    }
});

#[test]
fn sphere_small_and_far_keeps_its_hits_in_f64_and_f32() {
    // 1e8 radii away: b'² − ac cancels in f64, the RTG discriminant does not.
    let r = intersect_ray_sphere(
        ray::<f64>([0., 0.5, 0.], [0., 0., 1.]),
        sphere([0., 0., 1e8], 1.),
        all(),
    );
    close(r.t().expect("a hit"), 1e8 - 0.75f64.sqrt(), 3e-8);
    // 4096 radii away in f32, where every textbook hit is wrong.
    let r = intersect_ray_sphere(
        ray::<f32>([0., 0.5, 0.], [0., 0., 1.]),
        sphere([0., 0., 4096.], 1.),
        all(),
    );
    close(r.t().expect("a hit").to_f64(), 4096. - 0.75f64.sqrt(), 2e-3);
    let r = intersect_ray_sphere(
        ray::<f32>([0., 1.01, 0.], [0., 0., 1.]),
        sphere([0., 0., 4096.], 1.),
        all(),
    );
    assert_eq!(miss(r), Reason::NoRealRoots);
}

#[test]
fn sphere_extreme_magnitudes_are_exact_in_f64() {
    for (s, sd) in [
        (1e150, 1e-150),
        (1e-150, 1e150),
        (1e150, 1e150),
        (1e-150, 1e-150),
    ] {
        let r = intersect_ray_sphere(
            ray::<f64>([0., 0., -5. * s], [0., 0., sd]),
            sphere([0., 0., 0.], s),
            all(),
        );
        let (t, point, normal, front) = hit(r);
        close(t, 4. * s / sd, 1e-14 * s / sd);
        close(point.z, -s, 1e-14 * s);
        assert_eq!(
            (normal, front),
            (v(0., 0., -1.), true),
            "scale {s}, |D| {sd}"
        );
    }
}

#[test]
fn sphere_extreme_magnitudes_for_f32_are_rescaled_not_overflowed() {
    // a·r² would be 1e60 or 1e-60 unscaled, far outside f32.
    for (s, sd) in [(1e15, 1e-15), (1e-15, 1e15), (1e15, 1e15), (1e-15, 1e-15)] {
        let r = intersect_ray_sphere(
            ray::<f32>([0., 0., -5. * s], [0., 0., sd]),
            sphere([0., 0., 0.], s),
            all(),
        );
        let (t, point, normal, front) = hit(r);
        close(t.to_f64(), 4. * s / sd, 1e-6 * s / sd);
        close(point.z.to_f64(), -s, 1e-6 * s);
        assert_eq!(
            (normal, front),
            (v(0., 0., -1.), true),
            "scale {s}, |D| {sd}"
        );
    }
}

#[test]
fn sphere_tiny_and_far_in_f64_neither_underflows_to_a_hit_nor_to_a_miss() {
    // r = 1e-150 at 1e150: r² and |h|² would underflow at the scale of |L|.
    let c = [0., 0., 1e150];
    let r = intersect_ray_sphere(
        ray::<f64>([0., 5e-151, 0.], [0., 0., 1.]),
        sphere(c, 1e-150),
        all(),
    );
    let (t, _, normal, _) = hit(r);
    close(t, 1e150, 1e135);
    close(normal.y, 0.5, 1e-15);
    let r = intersect_ray_sphere(
        ray::<f64>([0., 2e-150, 0.], [0., 0., 1.]),
        sphere(c, 1e-150),
        all(),
    );
    assert_eq!(miss(r), Reason::NoRealRoots);
}

#[test]
fn sphere_root_whose_t_overflows_is_behind_or_beyond_never_the_other_root() {
    // |D| = 2^-1020: t = distance · 2^1020. The entry t0 ≈ −2^1025 rounds to −∞: behind every
    // finite t; the exit t1 = 2^1013 is not the smallest root in [−∞, ∞], so it is no hit.
    let d = [2f64.powi(-1020), 0., 0.];
    let inside = [16. - 2f64.powi(-7), 0., 0.];
    let s = sphere([0., 0., 0.], 16.);
    let r = intersect_ray_sphere(
        ray::<f64>(inside, d),
        s,
        range(f64::NEG_INFINITY, f64::INFINITY),
    );
    assert_eq!(miss(r), Reason::Behind);
    // With tMin = −MAX the exact entry lies before tMin, and the exit is the hit.
    let r = intersect_ray_sphere(ray::<f64>(inside, d), s, range(-f64::MAX, f64::INFINITY));
    let (t, point, normal, _) = hit(r);
    assert_eq!((t, point.x, normal.x), (2f64.powi(1013), 16., 1.));
    // Both roots at −∞: behind; both at +∞: beyond.
    let far_behind = ray::<f64>([40., 0., 0.], d);
    let r8 = sphere([0., 0., 0.], 8.);
    let all_t = range(f64::NEG_INFINITY, f64::INFINITY);
    assert_eq!(
        miss(intersect_ray_sphere(far_behind, r8, all_t)),
        Reason::Behind
    );
    let far_ahead = ray::<f64>([-32., 0., 0.], d);
    assert_eq!(
        miss(intersect_ray_sphere(far_ahead, r8, all())),
        Reason::Beyond
    );
    // f32 at |D| = 2^-124: the entry −(32 − 2^-7)·2^124 overflows f32, behind (f64 holds it).
    let d32 = [2f64.powi(-124), 0., 0.];
    let r = intersect_ray_sphere(
        ray::<f32>(inside, d32),
        sphere([0., 0., 0.], 16.),
        range(f64::NEG_INFINITY, f64::INFINITY),
    );
    assert_eq!(miss(r), Reason::Behind);
    let r = intersect_ray_sphere(ray::<f64>(inside, d32), s, all_t);
    assert_eq!(hit(r).0, -(32. - 2f64.powi(-7)) * 2f64.powi(124));
}

// ---- API ----------------------------------------------------------------------------------

#[test]
fn factories_name_the_bad_field() {
    let err = Sphere::try_new(Vec3::new(0.0, 0.0, 0.0), -1.0).unwrap_err();
    assert_eq!(err.field, "sphere.radius");
    assert_eq!(
        err.to_string(),
        "invalid sphere.radius: must be finite and > 0"
    );
    assert_eq!(
        Ray::try_new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 0.0))
            .unwrap_err()
            .field,
        "ray.direction"
    );
    assert_eq!(
        Ray::try_new(Vec3::new(f32::NAN, 0.0, 0.0), Vec3::new(0.0, 0.0, 1.0))
            .unwrap_err()
            .field,
        "ray.origin"
    );
    assert_eq!(
        Plane::try_new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 0.0))
            .unwrap_err()
            .field,
        "plane.normal"
    );
    assert_eq!(Range::try_new(1.0, 0.0).unwrap_err().field, "range.t_min");
    assert_eq!(
        Range::try_new(0.0, f64::NAN).unwrap_err().field,
        "range.t_max"
    );
    assert_eq!(Range::try_new(0.0, 1.0), Ok(Range::from(0.0..=1.0)));
    assert!(Sphere::try_new(Vec3::new(1.0, 2.0, 3.0), 0.5).is_ok());
}

#[test]
fn reasons_carry_the_shared_codes_and_names() {
    let names: Vec<_> = Reason::ALL.iter().map(|r| (r.code(), r.name())).collect();
    assert_eq!(
        names,
        [
            (1, "parallel"),
            (2, "in-plane"),
            (3, "no-real-roots"),
            (4, "behind"),
            (5, "beyond"),
            (6, "invalid-input")
        ]
    );
    let hit = intersect_ray_sphere(
        ray::<f64>([0., 0., -5.], [0., 0., 1.]),
        sphere([0., 0., 0.], 1.),
        all(),
    );
    assert_eq!((hit.code(), hit.is_hit(), hit.reason()), (0, true, None));
    let miss = Intersection::<f64>::Miss(Reason::Beyond);
    assert_eq!((miss.code(), miss.is_hit(), miss.t()), (5, false, None));
}

// ---- batch --------------------------------------------------------------------------------

both!(batch_kernels_match_the_single_ray_kernels, {
    // Hit, behind, parallel or no-real-roots, invalid: one ray of each kind.
    let ox = [0., 0., 0., f64::NAN].map(F::from_f64);
    let oy = [0., 0., 5., 0.].map(F::from_f64);
    let oz = [-5., 5., -5., 0.].map(F::from_f64);
    let dx = [0., 0., 1., 0.].map(F::from_f64);
    let dy = [0., 0., 0., 0.].map(F::from_f64);
    let dz = [1., 1., 0., 1.].map(F::from_f64);
    let rays = rayhit::RayBatch {
        ox: &ox,
        oy: &oy,
        oz: &oz,
        dx: &dx,
        dy: &dy,
        dz: &dz,
    };
    let s = sphere::<F>([0., 0., 0.], 1.);
    let p = plane::<F>([0., 0., 1.], [0., 0., 1.]);
    for primitive in ["sphere", "plane"] {
        let (mut t, mut code) = ([F::ZERO; 4], [9u8; 4]);
        let out = rayhit::BatchOut {
            t: &mut t,
            code: &mut code,
        };
        let hits = match primitive {
            "sphere" => rayhit::intersect_sphere_batch(&rays, s, all(), out),
            _ => rayhit::intersect_plane_batch(&rays, p, all(), out),
        };
        let mut want_hits = 0;
        for i in 0..4 {
            let ray = Ray::new(
                Vec3::new(ox[i], oy[i], oz[i]),
                Vec3::new(dx[i], dy[i], dz[i]),
            );
            let one = match primitive {
                "sphere" => intersect_ray_sphere(ray, s, all()),
                _ => intersect_ray_plane(ray, p, all()),
            };
            assert_eq!(code[i], one.code(), "{primitive} ray {i}");
            match one.t() {
                Some(t_one) => {
                    want_hits += 1;
                    assert_eq!(t[i], t_one, "{primitive} ray {i}");
                }
                None => assert!(t[i].is_nan(), "{primitive} ray {i}: a miss writes NaN"),
            }
        }
        assert_eq!(hits, Ok(want_hits));
    }
});

both!(
    batch_with_an_invalid_sphere_plane_or_range_marks_every_ray_invalid,
    {
        // The batch checks the primitive and the range once, before the loop: each ray must still
        // get what the single-ray kernel says, invalid-input, even a ray that is itself valid.
        let (ox, oy, oz) = (
            [0., 0.].map(F::from_f64),
            [0., 0.].map(F::from_f64),
            [-5., 5.].map(F::from_f64),
        );
        let (dx, dy, dz) = (
            [0., 0.].map(F::from_f64),
            [0., 1.].map(F::from_f64),
            [1., 0.].map(F::from_f64),
        );
        let rays = rayhit::RayBatch {
            ox: &ox,
            oy: &oy,
            oz: &oz,
            dx: &dx,
            dy: &dy,
            dz: &dz,
        };
        let good_range = all::<F>();
        let bad_range = Range::new(F::ONE, F::ZERO);
        let spheres = [
            sphere::<F>([0., 0., 0.], 0.),
            sphere::<F>([f64::INFINITY, 0., 0.], 1.),
            sphere::<F>([0., 0., 0.], 1.),
        ];
        let planes = [
            plane::<F>([0., 0., 1.], [0., 0., 0.]),
            plane::<F>([0., f64::NAN, 1.], [0., 0., 1.]),
            plane::<F>([0., 0., 1.], [0., 0., 1.]),
        ];
        for k in 0..3 {
            let range = if k == 2 { bad_range } else { good_range };
            for primitive in ["sphere", "plane"] {
                let (mut t, mut code) = ([F::ZERO; 2], [9u8; 2]);
                let out = rayhit::BatchOut {
                    t: &mut t,
                    code: &mut code,
                };
                let hits = match primitive {
                    "sphere" => rayhit::intersect_sphere_batch(&rays, spheres[k], range, out),
                    _ => rayhit::intersect_plane_batch(&rays, planes[k], range, out),
                };
                assert_eq!(hits, Ok(0), "{primitive} scene {k}");
                assert_eq!(code, [6, 6], "{primitive} scene {k}");
                assert!(
                    t.iter().all(|t| t.is_nan()),
                    "{primitive} scene {k}: a miss writes NaN"
                );
            }
        }
    }
);

#[test]
fn batch_rejects_mismatched_lengths_and_writes_nothing() {
    let (a3, a2) = ([0.0f64; 3], [0.0f64; 2]);
    let rays = rayhit::RayBatch {
        ox: &a3,
        oy: &a3,
        oz: &a3,
        dx: &a3,
        dy: &a3,
        dz: &a2,
    };
    let (mut t, mut code) = ([7.0; 3], [9u8; 3]);
    let s = sphere::<f64>([0., 0., 0.], 1.);
    let err = rayhit::intersect_sphere_batch(
        &rays,
        s,
        all(),
        rayhit::BatchOut {
            t: &mut t,
            code: &mut code,
        },
    );
    assert_eq!(
        err,
        Err(rayhit::BatchLengthError {
            field: "rays.dz",
            len: 2,
            needed: 3
        })
    );
    assert_eq!((t, code), ([7.0; 3], [9; 3]));
    let rays = rayhit::RayBatch { dz: &a3, ..rays };
    let mut short = [0u8; 2];
    let err = rayhit::intersect_sphere_batch(
        &rays,
        s,
        all(),
        rayhit::BatchOut {
            t: &mut t,
            code: &mut short,
        },
    );
    assert_eq!(
        err.unwrap_err().to_string(),
        "out.code has length 2, needs 3"
    );
}
