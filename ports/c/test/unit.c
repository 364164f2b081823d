/* Unit tests of rayhit.h: one test per row of the contract's case table, in double and float. */
#include <float.h>
#include <stdio.h>
#include <math.h>
#include "../rayhit.h"

static int passed = 0, failed = 0;

static void check(int ok, const char *name)
{
    if (ok) {
        passed++;
    } else {
        failed++;
        printf("FAIL %s\n", name);
    }
}

static rh_vec3 v(double x, double y, double z) { rh_vec3 r; r.x = x; r.y = y; r.z = z; return r; }
static rh_ray ray(rh_vec3 o, rh_vec3 d) { rh_ray r; r.origin = o; r.direction = d; return r; }
static rh_plane plane(rh_vec3 p, rh_vec3 n) { rh_plane r; r.point = p; r.normal = n; return r; }
static rh_sphere sphere(rh_vec3 c, double radius) { rh_sphere s; s.center = c; s.radius = radius; return s; }
static int near(double a, double b, double tol) { return fabs(a - b) <= tol; }
static int near3(rh_vec3 a, rh_vec3 b, double tol) { return near(a.x, b.x, tol) && near(a.y, b.y, tol) && near(a.z, b.z, tol); }

static rh_vec3f vf(rh_vec3 a) { rh_vec3f r; r.x = (float)a.x; r.y = (float)a.y; r.z = (float)a.z; return r; }
static rh_ray_f rayf(rh_ray a) { rh_ray_f r; r.origin = vf(a.origin); r.direction = vf(a.direction); return r; }
static rh_plane_f planef(rh_plane a) { rh_plane_f r; r.point = vf(a.point); r.normal = vf(a.normal); return r; }
static rh_sphere_f spheref(rh_sphere a) { rh_sphere_f r; r.center = vf(a.center); r.radius = (float)a.radius; return r; }

/* A hit at t with the given point, normal and front face, in double (tol) and float (tolf scaled by |t|+1). */
static void expect_plane_hit(const char *name, rh_ray r, rh_plane p, double t_min, double t_max, double t,
                             rh_vec3 point, rh_vec3 normal, int front, double tol)
{
    rh_result d = rh_intersect_ray_plane(r, p, t_min, t_max);
    rh_result_f f = rh_intersect_ray_plane_f(rayf(r), planef(p), (float)t_min, (float)t_max);
    rh_vec3 fp = v(f.point.x, f.point.y, f.point.z), fn = v(f.normal.x, f.normal.y, f.normal.z);
    double tolf = 1e-5 * (fabs(t) + 1.0);
    check(d.hit && d.reason == RH_HIT && near(d.t, t, tol) && near3(d.point, point, tol) &&
              near3(d.normal, normal, tol) && d.front_face == front, name);
    check(f.hit && f.reason == RH_HIT && near(f.t, t, tolf) && near3(fp, point, tolf) && near3(fn, normal, 1e-6) &&
              f.front_face == front, name);
}

static void expect_sphere_hit(const char *name, rh_ray r, rh_sphere s, double t_min, double t_max, double t,
                              rh_vec3 point, rh_vec3 normal, int front, double tol)
{
    rh_result d = rh_intersect_ray_sphere(r, s, t_min, t_max);
    rh_result_f f = rh_intersect_ray_sphere_f(rayf(r), spheref(s), (float)t_min, (float)t_max);
    rh_vec3 fp = v(f.point.x, f.point.y, f.point.z), fn = v(f.normal.x, f.normal.y, f.normal.z);
    double tolf = 1e-5 * (fabs(t) + 1.0);
    check(d.hit && d.reason == RH_HIT && near(d.t, t, tol) && near3(d.point, point, tol) &&
              near3(d.normal, normal, tol) && d.front_face == front, name);
    check(f.hit && f.reason == RH_HIT && near(f.t, t, tolf) && near3(fp, point, tolf) && near3(fn, normal, 1e-5) &&
              f.front_face == front, name);
}

/* A miss for the given reason; float too unless only_double (inputs a float cannot hold). */
static void expect_plane_miss(const char *name, rh_ray r, rh_plane p, double t_min, double t_max, rh_reason why)
{
    rh_result d = rh_intersect_ray_plane(r, p, t_min, t_max);
    rh_result_f f = rh_intersect_ray_plane_f(rayf(r), planef(p), (float)t_min, (float)t_max);
    check(!d.hit && d.reason == why && d.t == 0.0, name);
    check(!f.hit && f.reason == why && f.t == 0.0f, name);
}

static void expect_sphere_miss(const char *name, rh_ray r, rh_sphere s, double t_min, double t_max, rh_reason why)
{
    rh_result d = rh_intersect_ray_sphere(r, s, t_min, t_max);
    rh_result_f f = rh_intersect_ray_sphere_f(rayf(r), spheref(s), (float)t_min, (float)t_max);
    check(!d.hit && d.reason == why && d.t == 0.0, name);
    check(!f.hit && f.reason == why && f.t == 0.0f, name);
}

static void plane_cases(void)
{
    const double inf = INFINITY;
    rh_ray z = ray(v(0, 0, 0), v(0, 0, 1));
    rh_plane p5 = plane(v(0, 0, 5), v(0, 0, -2));
    rh_result a, b;

    expect_plane_hit("plane: hits ahead at t = n·(P0−O)/(n·D)", z, p5, 0, inf, 5, v(0, 0, 5), v(0, 0, -1), 1, 0);
    expect_plane_hit("plane: t counts units of |D| (|D| = 2 halves t)", ray(v(0, 0, 0), v(0, 0, 2)), p5, 0, inf, 2.5,
                     v(0, 0, 5), v(0, 0, -1), 1, 0);
    expect_plane_hit("plane: oblique hit, normal normalised", ray(v(1, 2, 3), v(1, 1, 0)),
                     plane(v(4, 0, 0), v(3, 4, 0)), 0, inf, (3.0 * 3 + 4.0 * -2) / 7.0,
                     v(1 + 1.0 / 7, 2 + 1.0 / 7, 3), v(0.6, 0.8, 0), 0, 1e-15);
    expect_plane_miss("plane: behind when t < tMin", z, plane(v(0, 0, -5), v(0, 0, 1)), 0, inf, RH_BEHIND);
    expect_plane_miss("plane: beyond when t > tMax", z, p5, 0, 4, RH_BEYOND);
    expect_plane_hit("plane: t = tMax is inside the closed range", z, p5, 0, 5, 5, v(0, 0, 5), v(0, 0, -1), 1, 0);
    expect_plane_hit("plane: t = tMin is inside the closed range", z, p5, 5, 5, 5, v(0, 0, 5), v(0, 0, -1), 1, 0);
    expect_plane_miss("plane: D·n = 0 off the plane is parallel, never t = ±Infinity", ray(v(0, 0, 0), v(1, 0, 0)),
                      p5, 0, inf, RH_PARALLEL);
    expect_plane_miss("plane: D·n = 0 on the plane is in-plane, never NaN", ray(v(7, 1, 5), v(1, 2, 0)), p5, 0, inf,
                      RH_IN_PLANE);
    a = rh_intersect_ray_plane(ray(v(0, 0, 0), v(1, 0, 1e-300)), plane(v(0, 0, 1e300), v(0, 0, 1)), 0, inf);
    check(!a.hit && a.reason == RH_PARALLEL, "plane: near parallel with a t that overflows is parallel");
    expect_plane_hit("plane: origin on the plane hits at t = 0 when tMin = 0", ray(v(0, 0, 5), v(0, 1, 1)), p5, 0,
                     inf, 0, v(0, 0, 5), v(0, 0, -1), 1, 0);
    expect_plane_miss("plane: origin on the plane with tMin > 0 is behind", ray(v(0, 0, 5), v(0, 1, 1)), p5, 1e-9,
                      inf, RH_BEHIND);
    a = rh_intersect_ray_plane(z, p5, 0, inf);
    b = rh_intersect_ray_plane(z, plane(v(0, 0, 5), v(0, 0, 2)), 0, inf);
    check(a.hit && b.hit && a.t == b.t && a.front_face && !b.front_face && b.normal.z == 1.0,
          "plane: flipping the normal keeps t and flips front_face");
    a = rh_intersect_ray_plane(z, plane(v(0, 0, 5), v(0, 0, 1e-300)), 0, inf);
    check(a.hit && a.t == 5 && a.normal.z == 1 && !a.front_face, "plane: a normal of 1e-300 is rescaled, not lost");
    a = rh_intersect_ray_plane(ray(v(0, 0, -5e150), v(0, 0, 1e150)), plane(v(0, 0, 5e150), v(0, 1e150, -1e150)), 0,
                               inf);
    check(a.hit && near(a.t, 10, 1e-14) && near(a.normal.y, sqrt(0.5), 1e-15) && a.front_face,
          "plane: coordinates of 1e150 give the right t");
    a = rh_intersect_ray_plane(ray(v(0, 0, -5e-150), v(0, 0, 1e-150)), plane(v(0, 0, 5e-150), v(0, 1e-150, -1e-150)),
                               0, inf);
    check(a.hit && near(a.t, 10, 1e-14) && a.front_face, "plane: coordinates of 1e-150 give the right t");
    a = rh_intersect_ray_plane(ray(v(0, 0, 0), v(0, 0, 1e-150)), plane(v(0, 0, 1e150), v(0, 0, 1)), 0, inf);
    check(a.hit && near(a.t, 1e300, 1e286), "plane: t = 1e300 from |D| = 1e-150 is a hit, not an overflow");
}

static void sphere_cases(void)
{
    const double inf = INFINITY;
    rh_ray z5 = ray(v(0, 0, -5), v(0, 0, 1));
    rh_sphere unit = sphere(v(0, 0, 0), 1);
    rh_result a;

    expect_sphere_miss("sphere: discriminant < 0 is no-real-roots", ray(v(0, 2, -5), v(0, 0, 1)), unit, 0, inf,
                       RH_NO_REAL_ROOTS);
    expect_sphere_hit("sphere: tangent hits at the double root", ray(v(0, 1, -5), v(0, 0, 1)), unit, 0, inf, 5,
                      v(0, 1, 0), v(0, 1, 0), 0, 0);
    expect_sphere_hit("sphere: both roots ahead hits the nearer, front face", z5, unit, 0, inf, 4, v(0, 0, -1),
                      v(0, 0, -1), 1, 0);
    expect_sphere_hit("sphere: t counts units of |D|", ray(v(0, 0, -5), v(0, 0, 4)), unit, 0, inf, 1, v(0, 0, -1),
                      v(0, 0, -1), 1, 0);
    expect_sphere_hit("sphere: origin inside returns the exit t1, back face", ray(v(0, 0, 0), v(0, 0, 1)),
                      sphere(v(0, 0, 0), 2), 0, inf, 2, v(0, 0, 2), v(0, 0, 1), 0, 0);
    expect_sphere_miss("sphere: both roots before tMin is behind", ray(v(0, 0, 5), v(0, 0, 1)), unit, 0, inf,
                       RH_BEHIND);
    expect_sphere_miss("sphere: roots past tMax is beyond", z5, unit, 0, 3, RH_BEYOND);
    expect_sphere_miss("sphere: tMin and tMax between the roots is beyond", z5, unit, 4.5, 5.5, RH_BEYOND);
    expect_sphere_hit("sphere: t = tMax is inside the closed range", z5, unit, 0, 4, 4, v(0, 0, -1), v(0, 0, -1), 1, 0);
    expect_sphere_hit("sphere: tMin past t0 gives t1", z5, unit, 4.5, inf, 6, v(0, 0, 1), v(0, 0, 1), 0, 0);
    expect_sphere_hit("sphere: origin on the surface hits at t = 0 when tMin = 0", ray(v(0, 0, -1), v(0, 0, 1)), unit,
                      0, inf, 0, v(0, 0, -1), v(0, 0, -1), 1, 0);
    expect_sphere_hit("sphere: origin on the surface with tMin > 0 gives the far root", ray(v(0, 0, -1), v(0, 0, 1)),
                      unit, 1e-9, inf, 2, v(0, 0, 1), v(0, 0, 1), 0, 0);
    expect_sphere_hit("sphere: leaving from the surface, tMin = 0 gives t = 0", ray(v(0, 0, 1), v(0, 0, 1)), unit, 0,
                      inf, 0, v(0, 0, 1), v(0, 0, 1), 0, 0);
    expect_sphere_miss("sphere: leaving from the surface, tMin > 0 is behind", ray(v(0, 0, 1), v(0, 0, 1)), unit,
                       1e-9, inf, RH_BEHIND);
    expect_sphere_hit("sphere: a negative range finds the roots behind", ray(v(0, 0, 5), v(0, 0, 1)), unit, -inf, 0,
                      -6, v(0, 0, -1), v(0, 0, -1), 1, 0);

    /* a root whose t overflows: before every finite t is behind, past them beyond; the other root is
     * never used in its place (|D| = 2^-1020, so t = distance · 2^1020; float cannot hold the ray) */
    {
        rh_ray in = ray(v(16 - 0x1p-7, 0, 0), v(0x1p-1020, 0, 0));
        rh_result_f af;
        a = rh_intersect_ray_sphere(in, sphere(v(0, 0, 0), 16), -inf, inf);
        check(!a.hit && a.reason == RH_BEHIND, "sphere: tMin = -inf, the entry t0 ~ -2^1025 overflows: behind, not the exit");
        a = rh_intersect_ray_sphere(in, sphere(v(0, 0, 0), 16), -DBL_MAX, inf);
        check(a.hit && a.t == 0x1p1013 && a.point.x == 16 && a.normal.x == 1,
              "sphere: the same with tMin = -MAX: the entry is before tMin, the exit t1 = 2^1013 hits");
        a = rh_intersect_ray_sphere(ray(v(40, 0, 0), v(0x1p-1020, 0, 0)), sphere(v(0, 0, 0), 8), -inf, inf);
        check(!a.hit && a.reason == RH_BEHIND, "sphere: tMin = -inf, both roots overflow to -inf: behind");
        a = rh_intersect_ray_sphere(ray(v(-32, 0, 0), v(0x1p-1020, 0, 0)), sphere(v(0, 0, 0), 8), 0, inf);
        check(!a.hit && a.reason == RH_BEYOND, "sphere: both roots overflow to +inf: beyond");
        af = rh_intersect_ray_sphere_f(rayf(ray(v(16 - 0x1p-7, 0, 0), v(0x1p-124, 0, 0))),
                                       spheref(sphere(v(0, 0, 0), 16)), -INFINITY, INFINITY);
        check(!af.hit && af.reason == RH_BEHIND, "sphere float: the entry -(32 - 2^-7)·2^124 overflows: behind");
        a = rh_intersect_ray_sphere(ray(v(16 - 0x1p-7, 0, 0), v(0x1p-124, 0, 0)), sphere(v(0, 0, 0), 16), -inf, inf);
        check(a.hit && a.t == -(32 - 0x1p-7) * 0x1p124, "sphere: double holds the same entry, a hit at t0");
    }

    /* precision: a sphere of radius 1 at 1e8, where b² − 4ac has cancelled to noise */
    a = rh_intersect_ray_sphere(ray(v(0, 0, 0), v(0.9e-8, 0, 1)), sphere(v(0, 0, 1e8), 1), 0, inf);
    check(a.hit && near(a.t, 1e8 - sqrt(1 - 0.81) / sqrt(1 + 0.81e-16), 1e-6) && a.front_face,
          "sphere: radius 1 at 1e8, offset 0.9, is a hit at the right t");
    a = rh_intersect_ray_sphere(ray(v(0, 0, 0), v(1.1e-8, 0, 1)), sphere(v(0, 0, 1e8), 1), 0, inf);
    check(!a.hit && a.reason == RH_NO_REAL_ROOTS, "sphere: radius 1 at 1e8, offset 1.1, is a miss");
    a = rh_intersect_ray_sphere(ray(v(0, 0, -5e150), v(0, 0, 1)), sphere(v(0, 0, 0), 1e150), 0, inf);
    check(a.hit && near(a.t, 4e150, 1e136) && near(a.normal.z, -1, 1e-15), "sphere: coordinates of 1e150");
    a = rh_intersect_ray_sphere(ray(v(0, 0, -5e150), v(0, 0, 1e150)), sphere(v(0, 3e150, 0), 5e150), 0, inf);
    check(a.hit && near(a.t, 1, 1e-15) && near(a.normal.y, -0.6, 1e-15), "sphere: radius and direction of 1e150");
    a = rh_intersect_ray_sphere(ray(v(0, 0, -5e-150), v(0, 0, 1e-150)), sphere(v(0, 3e-150, 0), 5e-150), 0, inf);
    check(a.hit && near(a.t, 1, 1e-15) && near(a.normal.y, -0.6, 1e-15), "sphere: everything of 1e-150");
    a = rh_intersect_ray_sphere(ray(v(0, 0, 0), v(0, 0, 1)), sphere(v(0, 0, 1e150), 1e-150), 0, inf);
    check(a.hit && near(a.t, 1e150, 1e136) && near(a.normal.z, -1, 1e-15),
          "sphere: radius 1e-150 at 1e150, aimed exactly, is a hit");
    a = rh_intersect_ray_sphere(ray(v(0, 0, 0), v(1e-150, 0, 1)), sphere(v(0, 0, 1e150), 1e-150), 0, inf);
    check(!a.hit && a.reason == RH_NO_REAL_ROOTS, "sphere: radius 1e-150 at 1e150, off by 1, is a miss");
    a = rh_intersect_ray_sphere(ray(v(0, 0, 0), v(0, 0, 1e-150)), sphere(v(0, 0, 1e150), 1), 0, inf);
    check(a.hit && near(a.t, 1e300, 1e286), "sphere: t = 1e300 from |D| = 1e-150 is a hit");
}

static void invalid_cases(void)
{
    const double inf = INFINITY, nan = NAN;
    rh_ray z5 = ray(v(0, 0, -5), v(0, 0, 1));
    rh_sphere unit = sphere(v(0, 0, 0), 1);
    rh_plane p = plane(v(0, 0, 0), v(0, 0, 1));

    expect_sphere_miss("invalid: NaN origin", ray(v(nan, 0, -5), v(0, 0, 1)), unit, 0, inf, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: infinite direction", ray(v(0, 0, -5), v(0, inf, 1)), unit, 0, inf, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: zero direction (sphere)", ray(v(0, 0, -5), v(0, 0, 0)), unit, 0, inf,
                       RH_INVALID_INPUT);
    expect_sphere_miss("invalid: NaN center", z5, sphere(v(0, nan, 0), 1), 0, inf, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: radius 0", z5, sphere(v(0, 0, 0), 0), 0, inf, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: radius < 0", z5, sphere(v(0, 0, 0), -1), 0, inf, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: radius NaN", z5, sphere(v(0, 0, 0), nan), 0, inf, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: radius Infinity", z5, sphere(v(0, 0, 0), inf), 0, inf, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: tMin > tMax (sphere)", z5, unit, 2, 1, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: tMin NaN", z5, unit, nan, inf, RH_INVALID_INPUT);
    expect_sphere_miss("invalid: tMax NaN", z5, unit, 0, nan, RH_INVALID_INPUT);
    expect_plane_miss("invalid: zero normal", z5, plane(v(0, 0, 0), v(0, 0, 0)), 0, inf, RH_INVALID_INPUT);
    expect_plane_miss("invalid: zero direction (plane)", ray(v(0, 0, -5), v(0, 0, 0)), p, 0, inf, RH_INVALID_INPUT);
    expect_plane_miss("invalid: infinite plane point", z5, plane(v(0, 0, -inf), v(0, 0, 1)), 0, inf,
                      RH_INVALID_INPUT);
    expect_plane_miss("invalid: NaN normal", z5, plane(v(0, 0, 0), v(nan, 0, 1)), 0, inf, RH_INVALID_INPUT);
    expect_plane_miss("invalid: tMin > tMax (plane)", z5, p, 1, -1, RH_INVALID_INPUT);
    expect_plane_miss("invalid: tMin NaN (plane)", z5, p, nan, 1, RH_INVALID_INPUT);
    check(rh_intersect_ray_sphere_f(rayf(ray(v(0, 0, -5e150), v(0, 0, 1))), spheref(unit), 0, (float)inf).reason ==
              RH_INVALID_INPUT,
          "invalid: 1e150 overflows float to Infinity");
    check(rh_intersect_ray_plane(ray(v(0, 0, -1.5e308), v(0, 0, 1)), plane(v(0, 0, 1.5e308), v(0, 0, 1)), 0, inf)
                  .reason == RH_INVALID_INPUT,
          "invalid: P0 − O overflowing is invalid-input, never a hit");
    check(rh_intersect_ray_plane(ray(v(0, 0, 0), v(0, 1.7650645341524988e275, 1.4182880966192912e16)),
                                 plane(v(0, 0, -1.4445062632079126e49), v(0, 0, 53)), -1.0184857834251844e33, 0)
                  .reason == RH_INVALID_INPUT,
          "invalid: a hit whose point overflows (t·D = ∞) is invalid-input, never a hit at infinity");
    check(rh_reason_name(RH_HIT)[0] == 'h' && rh_reason_name(RH_INVALID_INPUT)[0] == 'i' &&
              rh_reason_name((rh_reason)7)[0] == 'u',
          "reason names follow the vectors' order");
}

int main(void)
{
    plane_cases();
    sphere_cases();
    invalid_cases();
    printf("unit: %d passed, %d failed\n", passed, failed);
    return failed != 0;
}
