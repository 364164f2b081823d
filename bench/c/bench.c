/*
 * C side of `npm run bench`: the library's algorithm transcribed to C (kernel.h) and, when
 * built with -DRAYHIT_PORT, the C port (ports/c/rayhit.h), each looping over the same
 * structure-of-arrays rays as the TypeScript batch kernels.
 *
 *   bench RAYS_FILE REPS cx cy cz r px py pz nx ny nz
 *
 * RAYS_FILE: little-endian float64, n values of ox, then oy, oz, dx, dy, dz. Every kernel runs
 * REPS passes round-robin after one warm-up pass; a pass is timed in process CPU time (the
 * machine is shared, wall-clock time would count other processes). One JSON line per kernel.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kernel.h"
#ifdef RAYHIT_PORT
#include "rayhit.h"
#endif

typedef struct {
    size_t n;
    const void *o[3], *d[3]; /* double * or float * */
} soa;

static double cx, cy, cz, cr, ppx, ppy, ppz, pnx, pny, pnz;
static double *out_t;
static float *out_tf;
static unsigned char *out_reason;

/* The loops: one per kernel and storage type; each returns the number of hits. */
#define MIRROR_SPHERE(NAME, T)                                                                     \
    static size_t NAME(const soa *r)                                                               \
    {                                                                                              \
        const T *ox = r->o[0], *oy = r->o[1], *oz = r->o[2];                                       \
        const T *dx = r->d[0], *dy = r->d[1], *dz = r->d[2];                                       \
        sphere_solution s = {K_INVALID, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, 1, 1};\
        size_t hits = 0;                                                                           \
        for (size_t i = 0; i < r->n; i++) {                                                        \
            k_solve_sphere(ox[i], oy[i], oz[i], dx[i], dy[i], dz[i], cx, cy, cz, cr, 0.0, INFINITY, \
                           &s);                                                                    \
            out_t[i] = s.t;                                                                        \
            out_reason[i] = (unsigned char)s.code;                                                 \
            hits += s.code == K_HIT;                                                               \
        }                                                                                          \
        return hits;                                                                               \
    }
MIRROR_SPHERE(mirror_sphere_f64, double)
MIRROR_SPHERE(mirror_sphere_f32, float)

#define MIRROR_PLANE(NAME, T)                                                                      \
    static size_t NAME(const soa *r)                                                               \
    {                                                                                              \
        const T *ox = r->o[0], *oy = r->o[1], *oz = r->o[2];                                       \
        const T *dx = r->d[0], *dy = r->d[1], *dz = r->d[2];                                       \
        plane_solution s = {K_INVALID, NAN, NAN, NAN, 1};                                          \
        size_t hits = 0;                                                                           \
        for (size_t i = 0; i < r->n; i++) {                                                        \
            k_solve_plane(ox[i], oy[i], oz[i], dx[i], dy[i], dz[i], ppx, ppy, ppz, pnx, pny, pnz,   \
                          0.0, INFINITY, &s);                                                      \
            out_t[i] = s.t;                                                                        \
            out_reason[i] = (unsigned char)s.code;                                                 \
            hits += s.code == K_HIT;                                                               \
        }                                                                                          \
        return hits;                                                                               \
    }
MIRROR_PLANE(mirror_plane_f64, double)
MIRROR_PLANE(mirror_plane_f32, float)

#ifdef RAYHIT_PORT
static size_t port_sphere_f64(const soa *r)
{
    const double *ox = r->o[0], *oy = r->o[1], *oz = r->o[2], *dx = r->d[0], *dy = r->d[1], *dz = r->d[2];
    rh_sphere sphere = {{cx, cy, cz}, cr};
    size_t hits = 0;
    for (size_t i = 0; i < r->n; i++) {
        rh_ray ray = {{ox[i], oy[i], oz[i]}, {dx[i], dy[i], dz[i]}};
        rh_result res = rh_intersect_ray_sphere(ray, sphere, 0.0, INFINITY);
        out_t[i] = res.hit ? res.t : NAN;
        out_reason[i] = (unsigned char)res.reason;
        hits += (size_t)res.hit;
    }
    return hits;
}

static size_t port_sphere_f32(const soa *r)
{
    const float *ox = r->o[0], *oy = r->o[1], *oz = r->o[2], *dx = r->d[0], *dy = r->d[1], *dz = r->d[2];
    rh_sphere_f sphere = {{(float)cx, (float)cy, (float)cz}, (float)cr};
    size_t hits = 0;
    for (size_t i = 0; i < r->n; i++) {
        rh_ray_f ray = {{ox[i], oy[i], oz[i]}, {dx[i], dy[i], dz[i]}};
        rh_result_f res = rh_intersect_ray_sphere_f(ray, sphere, 0.0f, INFINITY);
        out_tf[i] = res.hit ? res.t : NAN;
        out_reason[i] = (unsigned char)res.reason;
        hits += (size_t)res.hit;
    }
    return hits;
}

static size_t port_plane_f64(const soa *r)
{
    const double *ox = r->o[0], *oy = r->o[1], *oz = r->o[2], *dx = r->d[0], *dy = r->d[1], *dz = r->d[2];
    rh_plane plane = {{ppx, ppy, ppz}, {pnx, pny, pnz}};
    size_t hits = 0;
    for (size_t i = 0; i < r->n; i++) {
        rh_ray ray = {{ox[i], oy[i], oz[i]}, {dx[i], dy[i], dz[i]}};
        rh_result res = rh_intersect_ray_plane(ray, plane, 0.0, INFINITY);
        out_t[i] = res.hit ? res.t : NAN;
        out_reason[i] = (unsigned char)res.reason;
        hits += (size_t)res.hit;
    }
    return hits;
}

static size_t port_plane_f32(const soa *r)
{
    const float *ox = r->o[0], *oy = r->o[1], *oz = r->o[2], *dx = r->d[0], *dy = r->d[1], *dz = r->d[2];
    rh_plane_f plane = {{(float)ppx, (float)ppy, (float)ppz}, {(float)pnx, (float)pny, (float)pnz}};
    size_t hits = 0;
    for (size_t i = 0; i < r->n; i++) {
        rh_ray_f ray = {{ox[i], oy[i], oz[i]}, {dx[i], dy[i], dz[i]}};
        rh_result_f res = rh_intersect_ray_plane_f(ray, plane, 0.0f, INFINITY);
        out_tf[i] = res.hit ? res.t : NAN;
        out_reason[i] = (unsigned char)res.reason;
        hits += (size_t)res.hit;
    }
    return hits;
}
#endif

typedef struct {
    const char *name;
    size_t (*run)(const soa *);
    int f32;
} kernel;

static const kernel kernels[] = {
    {"mirror-sphere-f64", mirror_sphere_f64, 0},
    {"mirror-sphere-f32", mirror_sphere_f32, 1},
    {"mirror-plane-f64", mirror_plane_f64, 0},
    {"mirror-plane-f32", mirror_plane_f32, 1},
#ifdef RAYHIT_PORT
    {"port-sphere-f64", port_sphere_f64, 0},
    {"port-sphere-f32", port_sphere_f32, 1},
    {"port-plane-f64", port_plane_f64, 0},
    {"port-plane-f32", port_plane_f32, 1},
#endif
};
#define NKERNELS (sizeof kernels / sizeof kernels[0])

static double cpu_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    if (argc != 13) {
        fprintf(stderr, "usage: %s RAYS_FILE REPS cx cy cz r px py pz nx ny nz\n", argv[0]);
        return 2;
    }
    int reps = atoi(argv[2]);
    double *p[] = {&cx, &cy, &cz, &cr, &ppx, &ppy, &ppz, &pnx, &pny, &pnz};
    for (int k = 0; k < 10; k++) *p[k] = strtod(argv[3 + k], NULL);
    if (reps < 1) {
        fprintf(stderr, "bench: REPS must be >= 1, got %s\n", argv[2]);
        return 2;
    }

    FILE *f = fopen(argv[1], "rb");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    fseek(f, 0, SEEK_END);
    long bytes = ftell(f);
    fseek(f, 0, SEEK_SET);
    if (bytes <= 0 || bytes % 48 != 0) {
        fprintf(stderr, "bench: %s: %ld bytes is not a positive multiple of 48\n", argv[1], bytes);
        return 2;
    }
    size_t n = (size_t)bytes / 48;
    double *all = malloc((size_t)bytes);
    float *allf = malloc((size_t)bytes / 2);
    out_t = malloc(n * sizeof *out_t);
    out_tf = malloc(n * sizeof *out_tf);
    out_reason = malloc(n);
    if (!all || !allf || !out_t || !out_tf || !out_reason || fread(all, 1, (size_t)bytes, f) != (size_t)bytes) {
        fprintf(stderr, "bench: cannot read %s\n", argv[1]);
        return 2;
    }
    fclose(f);
    for (size_t i = 0; i < 6 * n; i++) allf[i] = (float)all[i];
    soa r64 = {n, {all, all + n, all + 2 * n}, {all + 3 * n, all + 4 * n, all + 5 * n}};
    soa r32 = {n, {allf, allf + n, allf + 2 * n}, {allf + 3 * n, allf + 4 * n, allf + 5 * n}};

    size_t hits[NKERNELS];
    double *samples = malloc(NKERNELS * (size_t)reps * sizeof *samples);
    for (size_t k = 0; k < NKERNELS; k++) hits[k] = kernels[k].run(kernels[k].f32 ? &r32 : &r64);
    for (int rep = 0; rep < reps; rep++) {
        for (size_t k = 0; k < NKERNELS; k++) {
            double start = cpu_ns();
            size_t h = kernels[k].run(kernels[k].f32 ? &r32 : &r64);
            samples[k * (size_t)reps + (size_t)rep] = (cpu_ns() - start) / (double)n;
            if (h != hits[k]) {
                fprintf(stderr, "bench: %s: %zu hits, then %zu\n", kernels[k].name, hits[k], h);
                return 1;
            }
        }
    }
    for (size_t k = 0; k < NKERNELS; k++) {
        double *s = samples + k * (size_t)reps;
        qsort(s, (size_t)reps, sizeof *s, cmp_double);
        double med = reps % 2 ? s[reps / 2] : (s[reps / 2 - 1] + s[reps / 2]) / 2;
        printf("{\"kernel\":\"%s\",\"rays\":%zu,\"hits\":%zu,\"nsPerRay\":%.4f,\"min\":%.4f}\n", kernels[k].name,
               n, hits[k], med, s[0]);
    }
    return 0;
}
