/*
 * rayhit.h — ray–plane and ray–sphere intersection in C99: one header, no
 * dependency beyond <math.h> (link with -lm), a double and a float variant.
 *
 * The contract, the same as the rayhit TypeScript library and every port:
 *  - A ray is R(t) = O + tD. t is in units of |D| (D need not be unit length).
 *  - The hit is the smallest root t with t_min <= t <= t_max (a closed range;
 *    the usual one is t_min = 0, t_max = INFINITY).
 *  - normal is the unit geometric normal (the plane's normal normalised, the
 *    sphere's outward normal); front_face is dot(D, normal) < 0.
 *  - A miss carries its reason. A hit never has a non-finite t. On a miss, t,
 *    point, normal and front_face are zero and mean nothing.
 *  - Invalid input — a non-finite number, a zero direction or normal, a radius
 *    <= 0, t_min > t_max or a NaN bound — is RH_INVALID_INPUT, never a crash.
 *  - Coordinates from 1e-150 to 1e150 give correct doubles: the kernels rescale
 *    by powers of two (exact) where a square could overflow or underflow.
 *  - Build without FMA contraction (gcc/clang: -ffp-contract=off) to get the
 *    tested results bit for bit; contraction changes the rounding.
 *
 * Sphere: the discriminant of Ray Tracing Gems ch. 7 (Haines, Günther,
 * Akenine-Möller), which does not cancel for a small, distant sphere, and the
 * numerically stable pair of roots. Plane: an exact D·n = 0 test, no epsilon.
 */
#ifndef RAYHIT_H
#define RAYHIT_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Why a query missed, or RH_HIT. The codes are those of vectors/README.md. */
typedef enum rh_reason {
    RH_HIT = 0,           /* a root t with t_min <= t <= t_max */
    RH_PARALLEL = 1,      /* plane: D·n = 0 (or t not finite), origin off the plane */
    RH_IN_PLANE = 2,      /* plane: D·n = 0, origin on the plane: every t solves it */
    RH_NO_REAL_ROOTS = 3, /* sphere: discriminant < 0 */
    RH_BEHIND = 4,        /* every root < t_min, or the picked root's t rounds to -inf */
    RH_BEYOND = 5,        /* roots exist, none in range, some >= t_min (so > t_max), or the picked t rounds to +inf */
    RH_INVALID_INPUT = 6  /* non-finite number, zero direction or normal, radius <= 0, bad range */
} rh_reason;

#define RH_REASON_COUNT 7

typedef struct rh_vec3 { double x, y, z; } rh_vec3;
typedef struct rh_ray { rh_vec3 origin, direction; } rh_ray;
typedef struct rh_plane { rh_vec3 point, normal; } rh_plane; /* (X - point)·normal = 0 */
typedef struct rh_sphere { rh_vec3 center; double radius; } rh_sphere;

typedef struct rh_result {
    int hit;          /* 1 exactly when reason == RH_HIT */
    rh_reason reason;
    double t;         /* the ray parameter of the hit, in units of |direction| */
    rh_vec3 point;    /* origin + t·direction */
    rh_vec3 normal;   /* unit geometric normal at point */
    int front_face;   /* 1 when dot(direction, normal) < 0 */
} rh_result;

typedef struct rh_vec3f { float x, y, z; } rh_vec3f;
typedef struct rh_ray_f { rh_vec3f origin, direction; } rh_ray_f;
typedef struct rh_plane_f { rh_vec3f point, normal; } rh_plane_f;
typedef struct rh_sphere_f { rh_vec3f center; float radius; } rh_sphere_f;

typedef struct rh_result_f {
    int hit;
    rh_reason reason;
    float t;
    rh_vec3f point;
    rh_vec3f normal;
    int front_face;
} rh_result_f;

/* The reason's name as the vectors spell it ("hit", "parallel", ...); "unknown" otherwise. */
static inline const char *rh_reason_name(rh_reason reason)
{
    static const char *const names[RH_REASON_COUNT] = {
        "hit", "parallel", "in-plane", "no-real-roots", "behind", "beyond", "invalid-input"};
    return (unsigned)reason < RH_REASON_COUNT ? names[reason] : "unknown";
}

/* ---- double: helpers ---------------------------------------------------- */

static inline rh_vec3 rh__v3(double x, double y, double z) { rh_vec3 v; v.x = x; v.y = y; v.z = z; return v; }
static inline rh_vec3 rh__sub(rh_vec3 a, rh_vec3 b) { return rh__v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline double rh__dot(rh_vec3 a, rh_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline int rh__finite3(rh_vec3 v) { return isfinite(v.x) && isfinite(v.y) && isfinite(v.z); }
static inline int rh__zero3(rh_vec3 v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

static inline double rh__maxabs3(rh_vec3 v)
{
    double m = fabs(v.x), y = fabs(v.y), z = fabs(v.z);
    if (y > m) m = y;
    if (z > m) m = z;
    return m;
}

/* e with 2^e <= m < 2^(e+1), for finite m > 0 (frexp handles subnormals too). */
static inline int rh__ilog2(double m) { int e; (void)frexp(m, &e); return e - 1; }

static inline rh_vec3 rh__ldexp3(rh_vec3 v, int e) { return rh__v3(ldexp(v.x, e), ldexp(v.y, e), ldexp(v.z, e)); }

/* Powers of two outside this window take the rescaling path; inside it no
 * product in the kernels can overflow or lose bits to underflow. */
#define RH__WIN 0x1p200
#define RH__WIN_INV 0x1p-200

static inline int rh__in_window(double m) { return m >= RH__WIN_INV && m <= RH__WIN; }

/* The plane's dot products multiply two inputs only: components inside 2^±500 (inputs from
 * 1e-150 to 1e150, mixed within one vector) are used unscaled, so a small component next to a
 * large one keeps its digits. */
#define RH__PLANE_WIN 0x1p500
#define RH__PLANE_WIN_INV 0x1p-500

static inline int rh__in_plane_window(double m) { return m >= RH__PLANE_WIN_INV && m <= RH__PLANE_WIN; }

static inline rh_result rh__miss(rh_reason reason)
{
    rh_result r;
    r.hit = 0;
    r.reason = reason;
    r.t = 0.0;
    r.point = rh__v3(0.0, 0.0, 0.0);
    r.normal = r.point;
    r.front_face = 0;
    return r;
}

/* The closed range is valid when neither bound is NaN and t_min <= t_max (infinities allowed). */
static inline int rh__range_ok(double t_min, double t_max) { return t_min <= t_max; }

/* ---- double: ray–plane -------------------------------------------------- */

/* The plane hit t = n·(P0 − O) / (n·D): the exact D·n = 0 test decides parallel
 * or in-plane, then t must be finite and inside [t_min, t_max]. */
static inline rh_result rh_intersect_ray_plane(rh_ray ray, rh_plane plane, double t_min, double t_max)
{
    rh_vec3 O = ray.origin, D = ray.direction, n = plane.normal, W;
    double denom, numer, t, len, mW;
    int eW = 0, eD = 0;
    rh_result res;

    if (!rh__finite3(O) || !rh__finite3(D) || !rh__finite3(plane.point) || !rh__finite3(n) ||
        rh__zero3(D) || rh__zero3(n) || !rh__range_ok(t_min, t_max))
        return rh__miss(RH_INVALID_INPUT);
    W = rh__sub(plane.point, O);
    if (!rh__finite3(W)) return rh__miss(RH_INVALID_INPUT); /* only for coordinates near 1e308 */

    mW = rh__maxabs3(W);
    if (!rh__in_plane_window(rh__maxabs3(n)) || !rh__in_plane_window(rh__maxabs3(D)) ||
        (mW != 0.0 && !rh__in_plane_window(mW))) {
        /* Each dot product multiplies two input magnitudes; bring n, D and W to [1, 2) by exact
         * powers of two (t does not depend on |n|; the scales of D and W come back in t). */
        n = rh__ldexp3(n, -rh__ilog2(rh__maxabs3(n)));
        eD = rh__ilog2(rh__maxabs3(D));
        D = rh__ldexp3(D, -eD);
        if (mW != 0.0) {
            eW = rh__ilog2(mW);
            W = rh__ldexp3(W, -eW);
        }
    }

    denom = rh__dot(n, D);
    numer = rh__dot(n, W);
    if (denom == 0.0) return rh__miss(numer == 0.0 ? RH_IN_PLANE : RH_PARALLEL);
    t = numer / denom;
    if (eW != eD) t = ldexp(t, eW - eD);
    if (!isfinite(t)) return rh__miss(RH_PARALLEL); /* so near parallel that t overflows */
    t += 0.0; /* −0 → +0 */
    if (t < t_min) return rh__miss(RH_BEHIND);
    if (t > t_max) return rh__miss(RH_BEYOND);

    res.hit = 1;
    res.reason = RH_HIT;
    res.t = t;
    res.point = rh__v3(ray.origin.x + t * ray.direction.x, ray.origin.y + t * ray.direction.y,
                       ray.origin.z + t * ray.direction.z);
    /* a hit whose point lies past 1.8e308 is beyond the supported range, never a hit at infinity */
    if (!rh__finite3(res.point)) return rh__miss(RH_INVALID_INPUT);
    len = sqrt(rh__dot(n, n));
    res.normal = rh__v3(n.x / len, n.y / len, n.z / len);
    res.front_face = denom < 0.0; /* dot(D, normal) has the sign of dot(D, n) */
    return res;
}

/* ---- double: ray–sphere ------------------------------------------------- */

/* The sphere hit: with L = O − C, a = D·D, halfB = D·L, c = L·L − r², the roots
 * of a t² + 2 halfB t + c = 0; the smallest one inside [t_min, t_max]. */
static inline rh_result rh_intersect_ray_sphere(rh_ray ray, rh_sphere sphere, double t_min, double t_max)
{
    rh_vec3 D = ray.direction, L, f;
    double r = sphere.radius, a, halfB, c, k, m, rs, disc, sqrtDiscS, sqrtDisc, q, u0, u1, u, t0, t1, t, h;
    int eL = 0, eD = 0, eS = 0, side;
    rh_result res;

    if (!rh__finite3(ray.origin) || !rh__finite3(D) || !rh__finite3(sphere.center) || !isfinite(r) ||
        !(r > 0.0) || rh__zero3(D) || !rh__range_ok(t_min, t_max))
        return rh__miss(RH_INVALID_INPUT);
    L = rh__sub(ray.origin, sphere.center);
    if (!rh__finite3(L)) return rh__miss(RH_INVALID_INPUT); /* only for coordinates near 1e308 */

    m = rh__maxabs3(L);
    if (r > m) m = r;
    if (!rh__in_window(m) || !rh__in_window(rh__maxabs3(D)) || r < m * RH__WIN_INV) {
        /* t is unchanged when L and r scale together and scales as 1/|D|: bring both to [1, 2)
         * by exact powers of two, so that a, halfB² and a·disc can neither overflow nor underflow. */
        eL = rh__ilog2(m);
        L = rh__ldexp3(L, -eL);
        r = ldexp(r, -eL);
        eD = rh__ilog2(rh__maxabs3(D));
        D = rh__ldexp3(D, -eD);
        if (r == 0.0) return rh__miss(RH_INVALID_INPUT); /* radius below 2^-1074 of the distance */
    }

    a = rh__dot(D, D);
    halfB = rh__dot(D, L);
    c = rh__dot(L, L) - r * r;
    /* RTG ch. 7: disc = r² − |f|² with f = L − (halfB/a)·D, the centre-to-ray offset,
     * so a far small sphere does not lose the discriminant to cancellation. */
    k = halfB / a;
    f = rh__v3(L.x - k * D.x, L.y - k * D.y, L.z - k * D.z);
    rs = r;
    m = rh__maxabs3(f);
    if (rs > m) m = rs;
    if (m < 0x1p-400) {
        /* a sphere tiny beside its distance: square r and f after scaling them by their largest magnitude */
        eS = rh__ilog2(m);
        f = rh__ldexp3(f, -eS);
        rs = ldexp(rs, -eS);
    }
    disc = rs * rs - rh__dot(f, f);
    if (disc < 0.0) return rh__miss(RH_NO_REAL_ROOTS);
    sqrtDiscS = sqrt(a * disc);
    sqrtDisc = (eS != 0) ? ldexp(sqrtDiscS, eS) : sqrtDiscS;

    /* Stable roots: q has no cancellation; t0 = q/a and t1 = c/q, then ordered. */
    q = -(halfB + (halfB >= 0.0 ? sqrtDisc : -sqrtDisc));
    u0 = q / a;
    u1 = q != 0.0 ? c / q : u0; /* q = 0 only for halfB = disc = 0: the double root 0 */
    if (u0 > u1) { u = u0; u0 = u1; u1 = u; }
    t0 = (eL != eD) ? ldexp(u0, eL - eD) : u0;
    t1 = (eL != eD) ? ldexp(u1, eL - eD) : u1;

    /* the smallest root in range; if its t overflows it lies before (behind) or past (beyond)
     * every finite t, and the other root is not tried: it is not the smallest in range */
    if (t0 >= t_min && t0 <= t_max) { t = t0; side = -1; }
    else if (t1 >= t_min && t1 <= t_max) { t = t1; side = 1; }
    else return rh__miss(t1 < t_min ? RH_BEHIND : RH_BEYOND);
    if (!isfinite(t)) return rh__miss(t < 0.0 ? RH_BEHIND : RH_BEYOND);

    t += 0.0; /* −0 → +0 */
    res.hit = 1;
    res.reason = RH_HIT;
    res.t = t;
    res.point = rh__v3(ray.origin.x + t * ray.direction.x, ray.origin.y + t * ray.direction.y,
                       ray.origin.z + t * ray.direction.z);
    /* a hit whose point lies past 1.8e308 is beyond the supported range, never a hit at infinity */
    if (!rh__finite3(res.point)) return rh__miss(RH_INVALID_INPUT);
    /* the outward normal (L + tD)/r = (f ± (√disc/a)·D)/r: from the accurate offset f, not from
     * L + tD, which cancels to nothing for a sphere far smaller than its distance */
    h = (double)side * sqrtDiscS / a;
    res.normal = rh__v3((f.x + h * D.x) / rs, (f.y + h * D.y) / rs, (f.z + h * D.z) / rs);
    res.front_face = rh__dot(D, res.normal) < 0.0;
    return res;
}

/* ---- float: the same kernels, line for line, in single precision --------- */

static inline rh_vec3f rh__v3f(float x, float y, float z) { rh_vec3f v; v.x = x; v.y = y; v.z = z; return v; }
static inline rh_vec3f rh__subf(rh_vec3f a, rh_vec3f b) { return rh__v3f(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline float rh__dotf(rh_vec3f a, rh_vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline int rh__finite3f(rh_vec3f v) { return isfinite(v.x) && isfinite(v.y) && isfinite(v.z); }
static inline int rh__zero3f(rh_vec3f v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

static inline float rh__maxabs3f(rh_vec3f v)
{
    float m = fabsf(v.x), y = fabsf(v.y), z = fabsf(v.z);
    if (y > m) m = y;
    if (z > m) m = z;
    return m;
}

static inline int rh__ilog2f(float m) { int e; (void)frexpf(m, &e); return e - 1; }

static inline rh_vec3f rh__ldexp3f(rh_vec3f v, int e)
{
    return rh__v3f(ldexpf(v.x, e), ldexpf(v.y, e), ldexpf(v.z, e));
}

/* float's window: products of four window-sized numbers stay inside [2^-126, 2^128) */
#define RH__WINF 0x1p24f
#define RH__WIN_INVF 0x1p-24f

static inline int rh__in_windowf(float m) { return m >= RH__WIN_INVF && m <= RH__WINF; }

static inline rh_result_f rh__missf(rh_reason reason)
{
    rh_result_f r;
    r.hit = 0;
    r.reason = reason;
    r.t = 0.0f;
    r.point = rh__v3f(0.0f, 0.0f, 0.0f);
    r.normal = r.point;
    r.front_face = 0;
    return r;
}

static inline int rh__range_okf(float t_min, float t_max) { return t_min <= t_max; }

/* rh_intersect_ray_plane in float. */
static inline rh_result_f rh_intersect_ray_plane_f(rh_ray_f ray, rh_plane_f plane, float t_min, float t_max)
{
    rh_vec3f O = ray.origin, D = ray.direction, n = plane.normal, W;
    float denom, numer, t, len, mW;
    int eW = 0, eD = 0;
    rh_result_f res;

    if (!rh__finite3f(O) || !rh__finite3f(D) || !rh__finite3f(plane.point) || !rh__finite3f(n) ||
        rh__zero3f(D) || rh__zero3f(n) || !rh__range_okf(t_min, t_max))
        return rh__missf(RH_INVALID_INPUT);
    W = rh__subf(plane.point, O);
    if (!rh__finite3f(W)) return rh__missf(RH_INVALID_INPUT);

    mW = rh__maxabs3f(W);
    if (!rh__in_windowf(rh__maxabs3f(n)) || !rh__in_windowf(rh__maxabs3f(D)) || (mW != 0.0f && !rh__in_windowf(mW))) {
        n = rh__ldexp3f(n, -rh__ilog2f(rh__maxabs3f(n)));
        eD = rh__ilog2f(rh__maxabs3f(D));
        D = rh__ldexp3f(D, -eD);
        if (mW != 0.0f) {
            eW = rh__ilog2f(mW);
            W = rh__ldexp3f(W, -eW);
        }
    }

    denom = rh__dotf(n, D);
    numer = rh__dotf(n, W);
    if (denom == 0.0f) return rh__missf(numer == 0.0f ? RH_IN_PLANE : RH_PARALLEL);
    t = numer / denom;
    if (eW != eD) t = ldexpf(t, eW - eD);
    if (!isfinite(t)) return rh__missf(RH_PARALLEL);
    t += 0.0f;
    if (t < t_min) return rh__missf(RH_BEHIND);
    if (t > t_max) return rh__missf(RH_BEYOND);

    res.hit = 1;
    res.reason = RH_HIT;
    res.t = t;
    res.point = rh__v3f(ray.origin.x + t * ray.direction.x, ray.origin.y + t * ray.direction.y,
                        ray.origin.z + t * ray.direction.z);
    if (!rh__finite3f(res.point)) return rh__missf(RH_INVALID_INPUT);
    len = sqrtf(rh__dotf(n, n));
    res.normal = rh__v3f(n.x / len, n.y / len, n.z / len);
    res.front_face = denom < 0.0f;
    return res;
}

/* rh_intersect_ray_sphere in float. */
static inline rh_result_f rh_intersect_ray_sphere_f(rh_ray_f ray, rh_sphere_f sphere, float t_min, float t_max)
{
    rh_vec3f D = ray.direction, L, f;
    float r = sphere.radius, a, halfB, c, k, m, rs, disc, sqrtDiscS, sqrtDisc, q, u0, u1, u, t0, t1, t, h;
    int eL = 0, eD = 0, eS = 0, side;
    rh_result_f res;

    if (!rh__finite3f(ray.origin) || !rh__finite3f(D) || !rh__finite3f(sphere.center) || !isfinite(r) ||
        !(r > 0.0f) || rh__zero3f(D) || !rh__range_okf(t_min, t_max))
        return rh__missf(RH_INVALID_INPUT);
    L = rh__subf(ray.origin, sphere.center);
    if (!rh__finite3f(L)) return rh__missf(RH_INVALID_INPUT);

    m = rh__maxabs3f(L);
    if (r > m) m = r;
    if (!rh__in_windowf(m) || !rh__in_windowf(rh__maxabs3f(D)) || r < m * RH__WIN_INVF) {
        eL = rh__ilog2f(m);
        L = rh__ldexp3f(L, -eL);
        r = ldexpf(r, -eL);
        eD = rh__ilog2f(rh__maxabs3f(D));
        D = rh__ldexp3f(D, -eD);
        if (r == 0.0f) return rh__missf(RH_INVALID_INPUT);
    }

    a = rh__dotf(D, D);
    halfB = rh__dotf(D, L);
    c = rh__dotf(L, L) - r * r;
    k = halfB / a;
    f = rh__v3f(L.x - k * D.x, L.y - k * D.y, L.z - k * D.z);
    rs = r;
    m = rh__maxabs3f(f);
    if (rs > m) m = rs;
    if (m < 0x1p-48f) {
        eS = rh__ilog2f(m);
        f = rh__ldexp3f(f, -eS);
        rs = ldexpf(rs, -eS);
    }
    disc = rs * rs - rh__dotf(f, f);
    if (disc < 0.0f) return rh__missf(RH_NO_REAL_ROOTS);
    sqrtDiscS = sqrtf(a * disc);
    sqrtDisc = (eS != 0) ? ldexpf(sqrtDiscS, eS) : sqrtDiscS;

    q = -(halfB + (halfB >= 0.0f ? sqrtDisc : -sqrtDisc));
    u0 = q / a;
    u1 = q != 0.0f ? c / q : u0;
    if (u0 > u1) { u = u0; u0 = u1; u1 = u; }
    t0 = (eL != eD) ? ldexpf(u0, eL - eD) : u0;
    t1 = (eL != eD) ? ldexpf(u1, eL - eD) : u1;

    if (t0 >= t_min && t0 <= t_max) { t = t0; side = -1; }
    else if (t1 >= t_min && t1 <= t_max) { t = t1; side = 1; }
    else return rh__missf(t1 < t_min ? RH_BEHIND : RH_BEYOND);
    if (!isfinite(t)) return rh__missf(t < 0.0f ? RH_BEHIND : RH_BEYOND);

    t += 0.0f;
    res.hit = 1;
    res.reason = RH_HIT;
    res.t = t;
    res.point = rh__v3f(ray.origin.x + t * ray.direction.x, ray.origin.y + t * ray.direction.y,
                        ray.origin.z + t * ray.direction.z);
    if (!rh__finite3f(res.point)) return rh__missf(RH_INVALID_INPUT);
    h = (float)side * sqrtDiscS / a;
    res.normal = rh__v3f((f.x + h * D.x) / rs, (f.y + h * D.y) / rs, (f.z + h * D.z) / rs);
    res.front_face = rh__dotf(D, res.normal) < 0.0f;
    return res;
}

#ifdef __cplusplus
}
#endif

#endif /* RAYHIT_H */
