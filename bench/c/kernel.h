/*
 * The rayhit TypeScript kernels (packages/rayhit/src/kernel/sphere.ts, plane.ts) transcribed to
 * C line for line, as the benchmark's "same algorithm in C" reference: the same fast-path range
 * test, the same RTG discriminant and stable roots, the same normal vector P − C and its length
 * (the batch, like the TypeScript one without normal arrays, never divides by it), the same
 * power-of-two rescaling path, and the same answer struct (the plane's unit normal is not part
 * of it: planeNormal, once per plane). Doubles throughout, whatever the storage.
 */
#ifndef RAYHIT_BENCH_KERNEL_H
#define RAYHIT_BENCH_KERNEL_H

#include <math.h>

/* limits.f64.ts */
#define K_HI2 0x1p400
#define K_LO2 0x1p-400
#define K_PLANE_HI2 0x1p1000
#define K_PLANE_LO2 0x1p-1000
#define K_MIN_NORMAL 0x1p-1022
#define K_POW2_LIMIT 1000.0
#define K_LEN2_MIN 0x1p-968

enum { K_HIT = 0, K_PARALLEL = 1, K_IN_PLANE = 2, K_NO_REAL_ROOTS = 3, K_BEHIND = 4, K_BEYOND = 5, K_INVALID = 6 };

typedef struct {
    int code;
    double t, vx, vy, vz, len, a, halfB, c, disc, t0, t1, sD, sL;
} sphere_solution;

typedef struct {
    int code;
    double t, denom, numer, sN;
} plane_solution;

/* A power of two s with m·s near 1, clamped to a finite normal number (pow2Inverse). */
static double k_pow2_inverse(double m)
{
    double e = -floor(log2(m));
    if (e > K_POW2_LIMIT) e = K_POW2_LIMIT;
    if (e < -K_POW2_LIMIT) e = -K_POW2_LIMIT;
    return ldexp(1.0, (int)e);
}

static double k_max3(double a, double b, double c) { return fmax(fmax(a, b), c); }

/* |v| for a v whose squares would underflow (scaledLength) */
static double k_scaled_length(double vx, double vy, double vz)
{
    double s = k_pow2_inverse(k_max3(fabs(vx), fabs(vy), fabs(vz)));
    double ux = vx * s, uy = vy * s, uz = vz * s;
    return sqrt(ux * ux + uy * uy + uz * uz) / s;
}

static void k_sphere_invalid(sphere_solution *out)
{
    out->code = K_INVALID;
    out->t = out->t0 = out->t1 = out->a = out->halfB = out->c = out->disc = NAN;
    out->vx = out->vy = out->vz = out->len = NAN;
    out->sD = out->sL = 1.0;
}

static void k_solve_sphere_careful(double ox, double oy, double oz, double dx, double dy, double dz,
                                   double cx, double cy, double cz, double r, double tMin, double tMax,
                                   sphere_solution *out);

static inline void k_solve_sphere(double ox, double oy, double oz, double dx, double dy, double dz,
                                  double cx, double cy, double cz, double r, double tMin, double tMax,
                                  sphere_solution *out)
{
    double lx = ox - cx, ly = oy - cy, lz = oz - cz;
    double a = dx * dx + dy * dy + dz * dz;
    double ll = lx * lx + ly * ly + lz * lz;
    double r2 = r * r;
    double m = ll + r2;
    if (!(a <= K_HI2 && a >= K_LO2 && m <= K_HI2 && m >= K_LO2 && r > 0 && tMin <= tMax)) {
        k_solve_sphere_careful(ox, oy, oz, dx, dy, dz, cx, cy, cz, r, tMin, tMax, out);
        return;
    }
    double halfB = dx * lx + dy * ly + dz * lz;
    double c = ll - r2;
    double k = halfB / a;
    double fx = lx - k * dx, fy = ly - k * dy, fz = lz - k * dz;
    double disc = a * (r2 - (fx * fx + fy * fy + fz * fz));
    out->a = a;
    out->halfB = halfB;
    out->c = c;
    out->disc = disc;
    out->sD = 1.0;
    out->sL = 1.0;
    out->code = K_NO_REAL_ROOTS;
    out->t = out->t0 = out->t1 = out->vx = out->vy = out->vz = out->len = NAN;
    if (disc >= 0) {
        double sqrtDisc = sqrt(disc);
        double q = halfB >= 0 ? -(halfB + sqrtDisc) : sqrtDisc - halfB;
        double qa = q / a;
        double cq = q == 0 ? qa : c / q;
        double t0 = (qa < cq ? qa : cq) + 0.0;
        double t1 = (qa < cq ? cq : qa) + 0.0;
        int near = t0 >= tMin && t0 <= tMax;
        out->t0 = t0;
        out->t1 = t1;
        out->code = t1 < tMin ? K_BEHIND : K_BEYOND;
        if (near || (t1 >= tMin && t1 <= tMax)) {
            /* P − C = f ∓ (√Δ'/a)·D; the unit normal is v / len */
            double h = (near ? -sqrtDisc : sqrtDisc) / a;
            double vx = fx + h * dx, vy = fy + h * dy, vz = fz + h * dz;
            double n2 = vx * vx + vy * vy + vz * vz;
            /* v's squares lost digits to underflow: measure v at a power-of-two scale */
            double norm = n2 >= K_LEN2_MIN ? sqrt(n2) : k_scaled_length(vx, vy, vz);
            out->vx = vx;
            out->vy = vy;
            out->vz = vz;
            out->code = K_INVALID;
            if (norm > 0 && norm - norm == 0) {
                out->t = near ? t0 : t1;
                out->len = norm;
                out->code = K_HIT;
            }
        }
    }
}

static void k_solve_sphere_careful(double ox, double oy, double oz, double dx, double dy, double dz,
                                   double cx, double cy, double cz, double r, double tMin, double tMax,
                                   sphere_solution *out)
{
    int finite = isfinite(ox) && isfinite(oy) && isfinite(oz) && isfinite(dx) && isfinite(dy) &&
                 isfinite(dz) && isfinite(cx) && isfinite(cy) && isfinite(cz) && isfinite(r);
    if (!finite || (dx == 0 && dy == 0 && dz == 0) || !(r > 0) || !(tMin <= tMax)) {
        k_sphere_invalid(out);
        return;
    }
    double lx = ox - cx, ly = oy - cy, lz = oz - cz;
    double mL = isfinite(lx) && isfinite(ly) && isfinite(lz)
                    ? fmax(k_max3(fabs(lx), fabs(ly), fabs(lz)), r)
                    : fmax(k_max3(fabs(ox), fabs(oy), fabs(oz)), k_max3(fabs(cx), fabs(cy), fabs(cz)));
    double sD = k_pow2_inverse(k_max3(fabs(dx), fabs(dy), fabs(dz)));
    double sL = k_pow2_inverse(mL);
    double st = sD / sL;
    double ex = dx * sD, ey = dy * sD, ez = dz * sD;
    double kx = ox * sL - cx * sL, ky = oy * sL - cy * sL, kz = oz * sL - cz * sL;
    double rs = r * sL;
    double a = ex * ex + ey * ey + ez * ez;
    double m = kx * kx + ky * ky + kz * kz + rs * rs;
    if (!(a <= K_HI2 && a >= K_LO2 && m <= K_HI2 && m >= K_LO2 && rs > 0)) {
        k_sphere_invalid(out);
        return;
    }
    k_solve_sphere(ox * sL, oy * sL, oz * sL, ex, ey, ez, cx * sL, cy * sL, cz * sL, rs, tMin / st,
                   tMax / st, out);
    out->sD = sD;
    out->sL = sL;
    out->t0 = out->t0 * st;
    out->t1 = out->t1 * st;
    out->t = out->t * st;
    if (out->code == K_HIT && out->t - out->t != 0) {
        out->code = out->t > 0 ? K_BEYOND : K_BEHIND;
        out->t = out->vx = out->vy = out->vz = out->len = NAN;
    }
}

/* a·b falls below the normal range although neither is zero */
static int k_lossy(double a, double b) { return a != 0 && b != 0 && fabs(a * b) < K_MIN_NORMAL; }

/* a subnormal number */
static int k_tiny(double x) { return x != 0 && fabs(x) < K_MIN_NORMAL; }

static inline void k_plane_t(double wx, double wy, double wz, double dx, double dy, double dz, double nx,
                             double ny, double nz, double tMin, double tMax, double sN, plane_solution *out)
{
    double denom = nx * dx + ny * dy + nz * dz;
    double numer = nx * wx + ny * wy + nz * wz;
    out->denom = denom;
    out->numer = numer;
    out->sN = sN;
    out->t = NAN;
    out->code = K_HIT;
    if (denom == 0) {
        out->code = numer == 0 ? K_IN_PLANE : K_PARALLEL;
        return;
    }
    double t = numer / denom;
    if (t - t != 0) out->code = K_PARALLEL;
    else if (t < tMin) out->code = K_BEHIND;
    else if (t > tMax) out->code = K_BEYOND;
    else out->t = t + 0.0;
}

static void k_solve_plane_careful(double ox, double oy, double oz, double dx, double dy, double dz,
                                  double px, double py, double pz, double nx, double ny, double nz,
                                  double tMin, double tMax, plane_solution *out)
{
    double wx = px - ox, wy = py - oy, wz = pz - oz;
    int finite = isfinite(ox) && isfinite(oy) && isfinite(oz) && isfinite(dx) && isfinite(dy) &&
                 isfinite(dz) && isfinite(nx) && isfinite(ny) && isfinite(nz) && isfinite(wx) &&
                 isfinite(wy) && isfinite(wz);
    if (!finite || (dx == 0 && dy == 0 && dz == 0) || (nx == 0 && ny == 0 && nz == 0) || !(tMin <= tMax)) {
        out->code = K_INVALID;
        out->t = out->denom = out->numer = NAN;
        out->sN = 1.0;
        return;
    }
    double sN = k_pow2_inverse(k_max3(fabs(nx), fabs(ny), fabs(nz)));
    double sW = k_pow2_inverse(fmax(k_max3(fabs(dx), fabs(dy), fabs(dz)), k_max3(fabs(wx), fabs(wy), fabs(wz))));
    double mx = nx * sN, my = ny * sN, mz = nz * sN;
    double ex = dx * sW, ey = dy * sW, ez = dz * sW;
    double vx = wx * sW, vy = wy * sW, vz = wz * sW;
    if (k_tiny(mx) || k_tiny(my) || k_tiny(mz) || k_tiny(ex) || k_tiny(ey) || k_tiny(ez) || k_tiny(vx) ||
        k_tiny(vy) || k_tiny(vz) || k_lossy(mx, ex) || k_lossy(my, ey) || k_lossy(mz, ez) || k_lossy(mx, vx) ||
        k_lossy(my, vy) || k_lossy(mz, vz) || (dx != 0 && ex == 0) || (dy != 0 && ey == 0) ||
        (dz != 0 && ez == 0) || (wx != 0 && vx == 0) || (wy != 0 && vy == 0) || (wz != 0 && vz == 0)) {
        out->code = K_INVALID;
        out->t = out->denom = out->numer = NAN;
        out->sN = 1.0;
        return;
    }
    k_plane_t(vx, vy, vz, ex, ey, ez, mx, my, mz, tMin, tMax, sN * sW, out);
}

static inline void k_solve_plane(double ox, double oy, double oz, double dx, double dy, double dz, double px,
                                 double py, double pz, double nx, double ny, double nz, double tMin,
                                 double tMax, plane_solution *out)
{
    double nn = nx * nx + ny * ny + nz * nz;
    double dd = dx * dx + dy * dy + dz * dz;
    double wx = px - ox, wy = py - oy, wz = pz - oz;
    double ww = wx * wx + wy * wy + wz * wz;
    if (nn <= K_PLANE_HI2 && nn >= K_PLANE_LO2 && dd <= K_PLANE_HI2 && dd >= K_PLANE_LO2 && ww <= K_PLANE_HI2 &&
        tMin <= tMax)
        k_plane_t(wx, wy, wz, dx, dy, dz, nx, ny, nz, tMin, tMax, 1.0, out);
    else
        k_solve_plane_careful(ox, oy, oz, dx, dy, dz, px, py, pz, nx, ny, nz, tMin, tMax, out);
}

#endif
