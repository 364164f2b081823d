/* Property tests of rayhit.h: random scenes against exact integer arithmetic and the kernels' own
 * invariants. Usage: properties [seed] [cases]; the seed is printed so any failure can be replayed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <math.h>
#include <float.h>
#include "../rayhit.h"

static unsigned long long state;
static long passed = 0, failed = 0;
static int reported = 0;

/* splitmix64: small, fast, and the same sequence on every platform for a given seed */
static unsigned long long next_u64(void)
{
    unsigned long long z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static long long rand_int(long long lo, long long hi) { return lo + (long long)(next_u64() % (unsigned long long)(hi - lo + 1)); }

static void check(int ok, const char *property, long iteration)
{
    if (ok) {
        passed++;
        return;
    }
    failed++;
    if (reported++ < 20) printf("FAIL %s (case %ld)\n", property, iteration);
}

typedef struct ivec { long long x, y, z; } ivec;

static ivec rand_ivec(long long lim) { ivec v; v.x = rand_int(-lim, lim); v.y = rand_int(-lim, lim); v.z = rand_int(-lim, lim); return v; }
static ivec isub(ivec a, ivec b) { ivec v; v.x = a.x - b.x; v.y = a.y - b.y; v.z = a.z - b.z; return v; }
static long long idot(ivec a, ivec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static int izero(ivec a) { return a.x == 0 && a.y == 0 && a.z == 0; }
static rh_vec3 scaled(ivec a, int e) { rh_vec3 v; v.x = ldexp((double)a.x, e); v.y = ldexp((double)a.y, e); v.z = ldexp((double)a.z, e); return v; }
static rh_vec3f tof(rh_vec3 a) { rh_vec3f v; v.x = (float)a.x; v.y = (float)a.y; v.z = (float)a.z; return v; }
static int same3(rh_vec3 a, rh_vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
static double len3(ivec a) { return sqrt((double)idot(a, a)); }

#define LIM 1024 /* integer coordinates: every dot product and the discriminant are exact in 64 bits */

/* Sphere: classification equals the exact integer discriminant; power-of-two rescaling of the scene
 * and the direction changes t by exactly that power (bit for bit) and the normal not at all; reversing
 * the ray negates the roots; the hit lies on the sphere; the range is used consistently. */
static void sphere_properties(long n)
{
    const double inf = INFINITY, eps = DBL_EPSILON;
    long i;
    for (i = 0; i < n; i++) {
        ivec O = rand_ivec(LIM), C = rand_ivec(LIM), D = rand_ivec(LIM / 8), L;
        long long r = rand_int(1, LIM), a, halfB, c, disc;
        int eL = (int)rand_int(-480, 480), eD = (int)rand_int(-480, 480);
        rh_ray ray, rays, back;
        rh_sphere s, ss;
        rh_result h, hs, hb, hr;
        if (izero(D)) D.z = 1;
        L = isub(O, C);
        a = idot(D, D);
        halfB = idot(D, L);
        c = idot(L, L) - r * r;
        disc = halfB * halfB - a * c; /* exact: |halfB| < 2^24, |a·c| < 2^46 */

        ray.origin = scaled(O, 0); ray.direction = scaled(D, 0);
        s.center = scaled(C, 0); s.radius = (double)r;
        h = rh_intersect_ray_sphere(ray, s, -inf, inf);
        if (disc != 0) check(h.hit == (disc > 0) && (h.hit || h.reason == RH_NO_REAL_ROOTS),
                             "sphere: with the range [-inf, inf], hit exactly when the exact discriminant > 0", i);

        rays.origin = scaled(O, eL); rays.direction = scaled(D, eD);
        ss.center = scaled(C, eL); ss.radius = ldexp((double)r, eL);
        hs = rh_intersect_ray_sphere(rays, ss, -inf, inf);
        check(hs.hit == h.hit && hs.reason == h.reason &&
                  (!h.hit || (hs.t == ldexp(h.t, eL - eD) && same3(hs.normal, h.normal) && hs.front_face == h.front_face)),
              "sphere: scaling the scene by 2^kL and the direction by 2^kD scales t by exactly 2^(kL-kD)", i);

        if (!h.hit) continue;
        back = ray;
        back.direction.x = -ray.direction.x; back.direction.y = -ray.direction.y; back.direction.z = -ray.direction.z;
        hb = rh_intersect_ray_sphere(back, s, -inf, inf);
        hr = rh_intersect_ray_sphere(ray, s, -hb.t, -hb.t);
        /* with halfB = 0 both directions take the same branch, and t0 = q/a, t1 = c/q are then two
         * formulas for ±sqrt(-c/a), equal in magnitude only to rounding */
        if (halfB != 0)
            check(hb.hit && hr.hit && hr.t == -hb.t && hb.t <= -h.t,
                  "sphere: reversing the ray negates the roots (its first root is minus our last)", i);

        if (disc > 0) {
            /* t against the long-double roots; error bound 64 ulps of |L|/|D| (+r), growing as 1/√ρ */
            long double sq = sqrtl((long double)disc), q = -((long double)halfB + (halfB >= 0 ? sq : -sq));
            long double r0 = q / (long double)a, r1 = (long double)c / q, lo = r0 < r1 ? r0 : r1;
            double rho = (double)disc / ((double)a * (double)(r * r));
            double bound = 64 * eps * (len3(L) + (double)r) / len3(D) / sqrt(rho);
            long double px = (long double)O.x + (long double)h.t * D.x - C.x, py = (long double)O.y + (long double)h.t * D.y - C.y,
                        pz = (long double)O.z + (long double)h.t * D.z - C.z;
            check(fabsl((long double)h.t - lo) <= bound, "sphere: t is the smallest root within 64 ulps of the scale / sqrt(rho)", i);
            check(fabsl(sqrtl(px * px + py * py + pz * pz) - r) <= bound * len3(D),
                  "sphere: the hit point lies on the sphere within the bound", i);
            check(fabs(h.normal.x * h.normal.x + h.normal.y * h.normal.y + h.normal.z * h.normal.z - 1) <= 1e-12 / rho,
                  "sphere: the normal has unit length", i);

            /* the same scene in float agrees on the class and on t when it is not near grazing */
            if (rho > 1e-2) {
                rh_ray_f rf; rh_sphere_f sf; rh_result_f g;
                rf.origin = tof(ray.origin); rf.direction = tof(ray.direction);
                sf.center = tof(s.center); sf.radius = (float)s.radius;
                g = rh_intersect_ray_sphere_f(rf, sf, -INFINITY, INFINITY);
                check(g.hit && fabsl((long double)g.t - lo) <= bound * (FLT_EPSILON / DBL_EPSILON),
                      "sphere: float finds the same hit within 64 float ulps away from grazing", i);
            }
        }

        {
            /* range consistency: behind/beyond name the side the roots are on, and [t, t] finds t */
            double t_min = (double)rand_int(-3 * LIM, 3 * LIM) / 8.0, t_max = t_min + (double)rand_int(0, 2 * LIM) / 8.0;
            rh_result g = rh_intersect_ray_sphere(ray, s, t_min, t_max), e;
            if (g.hit) {
                e = rh_intersect_ray_sphere(ray, s, g.t, g.t);
                check(g.t >= t_min && g.t <= t_max && isfinite(g.t) && e.hit && e.t == g.t, "sphere: a hit is inside its closed range", i);
            } else if (g.reason == RH_BEHIND) {
                e = rh_intersect_ray_sphere(ray, s, -inf, t_min);
                check(e.hit && e.t < t_min, "sphere: behind means a root lies before tMin", i);
            } else {
                e = rh_intersect_ray_sphere(ray, s, t_min, inf);
                check(g.reason == RH_BEYOND && e.hit && e.t > t_max, "sphere: beyond means a root lies past tMax", i);
            }
        }
    }
}

/* Plane: classification and t equal the exact integer answer; rescaling n, D and the scene by powers
 * of two scales t exactly; flipping the normal keeps t and flips front_face. */
static void plane_properties(long n)
{
    const double inf = INFINITY;
    long i;
    for (i = 0; i < n; i++) {
        ivec O = rand_ivec(LIM), P = rand_ivec(LIM), N = rand_ivec(4), D = rand_ivec(4), W;
        long long denom, numer;
        int eW = (int)rand_int(-480, 480), eD = (int)rand_int(-480, 480), eN = (int)rand_int(-480, 480);
        rh_ray ray, rays;
        rh_plane p, ps, flip;
        rh_result h, hs, hf;
        if (izero(D)) D.x = 1;
        if (izero(N)) N.y = 1;
        if (rand_int(0, 3) == 0) O = P; /* origin on the plane */
        W = isub(P, O);
        denom = idot(N, D);
        numer = idot(N, W);

        ray.origin = scaled(O, 0); ray.direction = scaled(D, 0);
        p.point = scaled(P, 0); p.normal = scaled(N, 0);
        h = rh_intersect_ray_plane(ray, p, -inf, inf);
        if (denom == 0)
            check(!h.hit && h.reason == (numer == 0 ? RH_IN_PLANE : RH_PARALLEL),
                  "plane: D·n = 0 exactly is in-plane or parallel, never a hit", i);
        else
            check(h.hit && h.t == (double)numer / (double)denom && h.front_face == (denom < 0),
                  "plane: t is the correctly rounded n·(P0-O)/(n·D)", i);

        rays.origin = scaled(O, eW); rays.direction = scaled(D, eD);
        ps.point = scaled(P, eW); ps.normal = scaled(N, eN);
        hs = rh_intersect_ray_plane(rays, ps, -inf, inf);
        check(hs.hit == h.hit && hs.reason == h.reason &&
                  (!h.hit || (hs.t == ldexp(h.t, eW - eD) && same3(hs.normal, h.normal))),
              "plane: scaling the scene, the direction and the normal by powers of two scales t exactly", i);

        flip = p;
        flip.normal.x = -p.normal.x; flip.normal.y = -p.normal.y; flip.normal.z = -p.normal.z;
        hf = rh_intersect_ray_plane(ray, flip, -inf, inf);
        check(hf.reason == h.reason && (!h.hit || (hf.t == h.t && hf.front_face == !h.front_face &&
                                                   hf.normal.x == -h.normal.x && hf.normal.z == -h.normal.z)),
              "plane: flipping the normal keeps t and flips front_face", i);
        if (h.hit) {
            double t_min = (double)rand_int(-LIM, LIM) / 4.0, t_max = t_min + (double)rand_int(0, LIM) / 4.0;
            rh_result g = rh_intersect_ray_plane(ray, p, t_min, t_max);
            rh_reason want = h.t < t_min ? RH_BEHIND : h.t > t_max ? RH_BEYOND : RH_HIT;
            check(g.reason == want && (!g.hit || g.t == h.t), "plane: the closed range classifies t as behind, hit or beyond", i);
        }
    }
}

/* Any bit pattern as a double: NaN, ±inf, subnormals, ±1.8e308 and everything between. */
static double any_double(void)
{
    unsigned long long bits = next_u64();
    double x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

static rh_vec3 any_vec(void) { rh_vec3 v; v.x = any_double(); v.y = any_double(); v.z = any_double(); return v; }

static int finite_hit(const rh_result *h)
{
    return isfinite(h->t) && isfinite(h->point.x) && isfinite(h->point.y) && isfinite(h->point.z) &&
           isfinite(h->normal.x) && isfinite(h->normal.y) && isfinite(h->normal.z);
}

/* Hostile input: never a crash or a sanitizer report, never a hit with a non-finite number or
 * outside its range, and a NaN anywhere is invalid-input. */
static void hostile_properties(long n)
{
    long i;
    for (i = 0; i < n; i++) {
        rh_ray ray;
        rh_sphere s;
        rh_plane p;
        rh_result a, b;
        double t_min = any_double(), t_max = any_double();
        if (i % 4 == 0) { t_min = 0; t_max = INFINITY; }
        ray.origin = any_vec(); ray.direction = any_vec();
        s.center = any_vec(); s.radius = any_double();
        p.point = s.center; p.normal = any_vec();
        a = rh_intersect_ray_sphere(ray, s, t_min, t_max);
        b = rh_intersect_ray_plane(ray, p, t_min, t_max);
        check(!a.hit || (finite_hit(&a) && a.t >= t_min && a.t <= t_max), "hostile: a sphere hit is finite and in range", i);
        check(!b.hit || (finite_hit(&b) && b.t >= t_min && b.t <= t_max), "hostile: a plane hit is finite and in range", i);
        if (isnan(ray.origin.x) || isnan(s.radius) || isnan(t_min))
            check(a.reason == RH_INVALID_INPUT, "hostile: NaN is invalid-input", i);
        {
            /* the same bits through the float kernels (the conversion rounds, overflowing to ±inf) */
            rh_ray_f rf; rh_sphere_f sf; rh_plane_f pf; rh_result_f g, h;
            float lo = (float)t_min, hi = (float)t_max;
            rf.origin = tof(ray.origin); rf.direction = tof(ray.direction);
            sf.center = tof(s.center); sf.radius = (float)s.radius;
            pf.point = sf.center; pf.normal = tof(p.normal);
            g = rh_intersect_ray_sphere_f(rf, sf, lo, hi);
            h = rh_intersect_ray_plane_f(rf, pf, lo, hi);
            check(!g.hit || (isfinite(g.t) && g.t >= lo && g.t <= hi && isfinite(g.point.x) && isfinite(g.normal.z)),
                  "hostile: a float sphere hit is finite and in range", i);
            check(!h.hit || (isfinite(h.t) && h.t >= lo && h.t <= hi && isfinite(h.point.y) && isfinite(h.normal.x)),
                  "hostile: a float plane hit is finite and in range", i);
        }
    }
}

/* Float: rescaling an integer scene and its direction by powers of two changes t by exactly that
 * power and the normal not at all, across the float kernels' rescaling window. */
static void float_properties(long n)
{
    long i;
    for (i = 0; i < n; i++) {
        ivec O = rand_ivec(64), C = rand_ivec(64), D = rand_ivec(8), P = rand_ivec(64), N = rand_ivec(4);
        long long r = rand_int(1, 64);
        int eL = (int)rand_int(-50, 50), eD = (int)rand_int(-50, 50); /* t·2^(eL-eD) stays a normal float */
        rh_ray_f ray, rays;
        rh_sphere_f s, ss;
        rh_plane_f p, ps;
        rh_result_f a, b;
        if (izero(D)) D.z = 1;
        if (izero(N)) N.x = 1;
        ray.origin = tof(scaled(O, 0)); ray.direction = tof(scaled(D, 0));
        rays.origin = tof(scaled(O, eL)); rays.direction = tof(scaled(D, eD));
        s.center = tof(scaled(C, 0)); s.radius = (float)r;
        ss.center = tof(scaled(C, eL)); ss.radius = ldexpf((float)r, eL);
        a = rh_intersect_ray_sphere_f(ray, s, -INFINITY, INFINITY);
        b = rh_intersect_ray_sphere_f(rays, ss, -INFINITY, INFINITY);
        check(a.reason == b.reason && (!a.hit || (b.t == ldexpf(a.t, eL - eD) && b.normal.x == a.normal.x &&
                                                  b.normal.y == a.normal.y && b.normal.z == a.normal.z)),
              "float sphere: scaling by 2^kL and 2^kD scales t by exactly 2^(kL-kD)", i);
        p.point = tof(scaled(P, 0)); p.normal = tof(scaled(N, 0));
        ps.point = tof(scaled(P, eL)); ps.normal = tof(scaled(N, eD));
        a = rh_intersect_ray_plane_f(ray, p, -INFINITY, INFINITY);
        b = rh_intersect_ray_plane_f(rays, ps, -INFINITY, INFINITY);
        check(a.reason == b.reason && (!a.hit || b.t == ldexpf(a.t, eL - eD)),
              "float plane: scaling the scene and the direction by powers of two scales t exactly", i);
    }
}

int main(int argc, char **argv)
{
    unsigned long long seed = argc > 1 ? strtoull(argv[1], NULL, 10) : (unsigned long long)time(NULL);
    long n = argc > 2 ? strtol(argv[2], NULL, 10) : 100000;
    printf("properties: seed %llu (replay: properties %llu %ld), %ld scenes per primitive\n", seed, seed, n, n);
    state = seed;
    sphere_properties(n);
    plane_properties(n);
    hostile_properties(n);
    float_properties(n);
    printf("properties: %ld passed, %ld failed\n", passed, failed);
    return failed != 0;
}
