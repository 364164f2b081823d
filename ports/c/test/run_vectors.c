/* Runs every case of vectors/rayhit-vectors.txt (the line form, see vectors/README.md) through
 * rayhit.h: the double kernels against E64, the float kernels against E32 (inputs rounded to float).
 * Every case id of vectors/rayhit-vectors.json must be run: a missing id is a failure.
 * Usage: run_vectors <rayhit-vectors.txt> <rayhit-vectors.json> */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "../rayhit.h"

#define MAX_TOKENS 96

typedef struct expect {
    int present;
    rh_reason reason;
    double t, point[3], normal[3];
    int front_face;
} expect;

typedef struct vcase {
    const char *id;
    int sphere;
    double in[16]; /* origin, direction, then point+normal (plane) or center+radius (sphere), then tMin, tMax */
    expect e64, e32, a64, a32;
    double tol64[3], tol32[3];
    int either64, either32, ff_either64, ff_either32, any64, any32;
} vcase;

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) { fclose(f); return NULL; }
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) { free(buf); buf = NULL; }
    if (buf) buf[n] = '\0';
    fclose(f);
    return buf;
}

/* A number as the vectors write it: decimal, or NaN / Infinity / -Infinity (strtod reads all of them). */
static int parse_num(const char *s, double *out)
{
    char *end;
    *out = strtod(s, &end);
    return end != s && *end == '\0';
}

static int parse_reason(const char *s, rh_reason *out)
{
    int i;
    for (i = 0; i < RH_REASON_COUNT; i++)
        if (strcmp(s, rh_reason_name((rh_reason)i)) == 0) { *out = (rh_reason)i; return 1; }
    return 0;
}

/* "<reason> t px py pz nx ny nz frontFace" for a hit, "<reason> -" for a miss, "none -" for no result. */
static int parse_result(char **tok, int ntok, int *k, expect *e)
{
    int i;
    memset(e, 0, sizeof *e);
    if (*k + 2 > ntok) return 0;
    if (strcmp(tok[*k], "none") == 0) { *k += 2; return strcmp(tok[*k - 1], "-") == 0; }
    if (!parse_reason(tok[*k], &e->reason)) return 0;
    e->present = 1;
    (*k)++;
    if (e->reason != RH_HIT) return strcmp(tok[(*k)++], "-") == 0;
    if (*k + 8 > ntok) return 0;
    if (!parse_num(tok[(*k)++], &e->t)) return 0;
    for (i = 0; i < 3; i++) if (!parse_num(tok[(*k)++], &e->point[i])) return 0;
    for (i = 0; i < 3; i++) if (!parse_num(tok[(*k)++], &e->normal[i])) return 0;
    e->front_face = strcmp(tok[*k], "1") == 0;
    return strcmp(tok[(*k)++], e->front_face ? "1" : "0") == 0;
}

/* expected-block: E64|E32 <result> tolT tolP tolN either */
static int parse_expect(char **tok, int ntok, int *k, const char *label, expect *e, double tol[3], int *either)
{
    int i;
    double x;
    if (*k >= ntok || strcmp(tok[(*k)++], label) != 0) return 0;
    if (!parse_result(tok, ntok, k, e) || !e->present || *k + 4 > ntok) return 0;
    for (i = 0; i < 3; i++) if (!parse_num(tok[(*k)++], &tol[i]) || !(tol[i] >= 0)) return 0;
    if (!parse_num(tok[(*k)++], &x) || (x != 0 && x != 1)) return 0;
    *either = x == 1;
    return 1;
}

static int parse_line(char *line, vcase *c)
{
    char *tok[MAX_TOKENS];
    int ntok = 0, k = 2, i, nin;
    char *p = strtok(line, " ");
    double x;
    while (p && ntok < MAX_TOKENS) { tok[ntok++] = p; p = strtok(NULL, " "); }
    if (p || ntok < 2) return 0;
    memset(c, 0, sizeof *c);
    c->id = tok[0];
    if (strcmp(tok[1], "sphere") == 0) c->sphere = 1;
    else if (strcmp(tok[1], "plane") != 0) return 0;
    nin = c->sphere ? 6 + 4 + 2 : 6 + 6 + 2;
    if (ntok < k + nin) return 0;
    for (i = 0; i < nin; i++) if (!parse_num(tok[k++], &c->in[i])) return 0;
    if (!parse_expect(tok, ntok, &k, "E64", &c->e64, c->tol64, &c->either64)) return 0;
    if (!parse_expect(tok, ntok, &k, "E32", &c->e32, c->tol32, &c->either32)) return 0;
    /* optional: A64 <result> A32 <result> FF <0|1> <0|1> ANY <0|1> <0|1> (alternatives, open front face, any valid result) */
    if (k < ntok && strcmp(tok[k], "A64") == 0) { k++; if (!parse_result(tok, ntok, &k, &c->a64)) return 0; }
    if (k < ntok && strcmp(tok[k], "A32") == 0) { k++; if (!parse_result(tok, ntok, &k, &c->a32)) return 0; }
    if (k < ntok && strcmp(tok[k], "FF") == 0) {
        if (k + 3 > ntok) return 0;
        if (!parse_num(tok[k + 1], &x)) return 0;
        c->ff_either64 = x == 1;
        if (!parse_num(tok[k + 2], &x)) return 0;
        c->ff_either32 = x == 1;
        k += 3;
    }
    if (k < ntok && strcmp(tok[k], "ANY") == 0) {
        if (k + 3 > ntok) return 0;
        if (!parse_num(tok[k + 1], &x)) return 0;
        c->any64 = x == 1;
        if (!parse_num(tok[k + 2], &x)) return 0;
        c->any32 = x == 1;
        k += 3;
    }
    return k == ntok;
}

/* got matches want within the case's absolute tolerances; a front face may differ only when allowed. */
static int matches(int hit, rh_reason reason, double t, const double point[3], const double normal[3], int front,
                   const expect *want, const double tol[3], int ff_either)
{
    int i;
    if (!want->present) return 0;
    if (want->reason != RH_HIT) return !hit && reason == want->reason;
    if (!hit || !(fabs(t - want->t) <= tol[0])) return 0;
    for (i = 0; i < 3; i++)
        if (!(fabs(point[i] - want->point[i]) <= tol[1]) || !(fabs(normal[i] - want->normal[i]) <= tol[2])) return 0;
    return front == want->front_face || ff_either;
}

/* One precision's verdict: 1 the expected result, 2 the alternative, or (a line without its
 * alternative but with the either flag) any result on the other side of hit/miss; with the
 * any flag (a plane inside the near-parallel band) 3 any valid result: parallel, behind, beyond
 * or a hit with a finite t; 0 a failure. */
static int verdict(int hit, rh_reason reason, double t, const double point[3], const double normal[3], int front,
                   const expect *e, const expect *alt, const double tol[3], int either, int ff_either, int any)
{
    if (matches(hit, reason, t, point, normal, front, e, tol, ff_either)) return 1;
    if (either && alt->present && matches(hit, reason, t, point, normal, front, alt, tol, ff_either)) return 2;
    if (either && !alt->present && hit != (e->reason == RH_HIT)) return 2;
    if (any && (reason == RH_PARALLEL || reason == RH_BEHIND || reason == RH_BEYOND || (hit && isfinite(t)))) return 3;
    return 0;
}

static rh_vec3 v3(const double *p) { rh_vec3 v; v.x = p[0]; v.y = p[1]; v.z = p[2]; return v; }
static rh_vec3f v3f(const double *p) { rh_vec3f v; v.x = (float)p[0]; v.y = (float)p[1]; v.z = (float)p[2]; return v; }

static void describe(const char *what, int hit, rh_reason reason, double t, const double *p, const double *n, int ff,
                     const expect *e)
{
    printf("  %s got %s", what, rh_reason_name(reason));
    if (hit) printf(" t=%.17g point=(%.17g %.17g %.17g) normal=(%.17g %.17g %.17g) front=%d", t, p[0], p[1], p[2], n[0], n[1], n[2], ff);
    printf("; expected %s", rh_reason_name(e->reason));
    if (e->reason == RH_HIT)
        printf(" t=%.17g point=(%.17g %.17g %.17g) normal=(%.17g %.17g %.17g) front=%d", e->t, e->point[0], e->point[1],
               e->point[2], e->normal[0], e->normal[1], e->normal[2], e->front_face);
    printf("\n");
}

/* Runs one case in double and float; returns 1 if double failed, 2 if float failed, 3 if both. */
static long alt64 = 0, alt32 = 0, any64n = 0, any32n = 0;

static int run_case(const vcase *c)
{
    const double *in = c->in;
    int nrange = c->sphere ? 10 : 12, fails = 0, v;
    double tmin = in[nrange], tmax = in[nrange + 1], p[3], n[3], pf[3], nf[3];
    rh_result d;
    rh_result_f f;
    rh_ray ray;
    rh_ray_f rayf;
    ray.origin = v3(in); ray.direction = v3(in + 3);
    rayf.origin = v3f(in); rayf.direction = v3f(in + 3);
    if (c->sphere) {
        rh_sphere s; rh_sphere_f sf;
        s.center = v3(in + 6); s.radius = in[9];
        sf.center = v3f(in + 6); sf.radius = (float)in[9];
        d = rh_intersect_ray_sphere(ray, s, tmin, tmax);
        f = rh_intersect_ray_sphere_f(rayf, sf, (float)tmin, (float)tmax);
    } else {
        rh_plane pl; rh_plane_f plf;
        pl.point = v3(in + 6); pl.normal = v3(in + 9);
        plf.point = v3f(in + 6); plf.normal = v3f(in + 9);
        d = rh_intersect_ray_plane(ray, pl, tmin, tmax);
        f = rh_intersect_ray_plane_f(rayf, plf, (float)tmin, (float)tmax);
    }
    p[0] = d.point.x; p[1] = d.point.y; p[2] = d.point.z;
    n[0] = d.normal.x; n[1] = d.normal.y; n[2] = d.normal.z;
    pf[0] = f.point.x; pf[1] = f.point.y; pf[2] = f.point.z;
    nf[0] = f.normal.x; nf[1] = f.normal.y; nf[2] = f.normal.z;
    if (d.hit && !isfinite(d.t)) { printf("FAIL %s: double hit with a non-finite t\n", c->id); fails |= 1; }
    else if ((v = verdict(d.hit, d.reason, d.t, p, n, d.front_face, &c->e64, &c->a64, c->tol64, c->either64,
                          c->ff_either64, c->any64)) != 0) {
        alt64 += v == 2;
        any64n += v == 3;
        if (v > 1) printf("note %s (double) passed as %s\n", c->id, v == 2 ? "the alternative" : "any-acceptable");
    } else {
        printf("FAIL %s (double)\n", c->id);
        describe("double", d.hit, d.reason, d.t, p, n, d.front_face, &c->e64);
        fails |= 1;
    }
    if (f.hit && !isfinite(f.t)) { printf("FAIL %s: float hit with a non-finite t\n", c->id); fails |= 2; }
    else if ((v = verdict(f.hit, f.reason, f.t, pf, nf, f.front_face, &c->e32, &c->a32, c->tol32, c->either32,
                          c->ff_either32, c->any32)) != 0) {
        alt32 += v == 2;
        any32n += v == 3;
        if (v > 1) printf("note %s (float) passed as %s\n", c->id, v == 2 ? "the alternative" : "any-acceptable");
    } else {
        printf("FAIL %s (float)\n", c->id);
        describe("float", f.hit, f.reason, f.t, pf, nf, f.front_face, &c->e32);
        fails |= 2;
    }
    return fails;
}

static int cmp_str(const void *a, const void *b) { return strcmp(*(const char *const *)a, *(const char *const *)b); }

/* The case ids of the JSON file: every value of an "id" key (the vectors use "id" for nothing else). */
static long json_ids(char *json, char ***out)
{
    long n = 0, cap = 0;
    char *p = json, *q;
    *out = NULL;
    while ((p = strstr(p, "\"id\"")) != NULL) {
        p += 4;
        while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') p++;
        if (*p != ':') continue;
        p++;
        while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') p++;
        if (*p != '"') continue;
        q = strchr(++p, '"');
        if (!q) break;
        *q = '\0';
        if (n == cap) { cap = cap ? 2 * cap : 256; *out = realloc(*out, (size_t)cap * sizeof **out); if (!*out) exit(2); }
        (*out)[n++] = p;
        p = q + 1;
    }
    return n;
}

int main(int argc, char **argv)
{
    char *txt, *json, *line, *next, **ran = NULL, **want = NULL;
    long nran = 0, cap = 0, nwant, declared = -1, i, missing = 0, bad = 0, pass64 = 0, fail64 = 0, pass32 = 0, fail32 = 0;
    vcase c;

    if (argc != 3) { fprintf(stderr, "usage: %s rayhit-vectors.txt rayhit-vectors.json\n", argv[0]); return 2; }
    txt = read_file(argv[1]);
    json = read_file(argv[2]);
    if (!txt || !json) { fprintf(stderr, "run_vectors: cannot read %s\n", !txt ? argv[1] : argv[2]); return 2; }

    for (line = txt; *line; line = next) {
        int fails;
        size_t len;
        next = strchr(line, '\n');
        if (next) *next++ = '\0';
        else next = line + strlen(line);
        len = strlen(line);
        if (len > 0 && line[len - 1] == '\r') line[len - 1] = '\0';
        if (line[0] == '\0') continue;
        if (line[0] == '#') {
            long n;
            if (declared < 0 && sscanf(line, "# %ld cases", &n) == 1) declared = n;
            continue;
        }
        if (!parse_line(line, &c)) {
            printf("FAIL unreadable line: %.100s\n", line);
            bad++;
            continue;
        }
        if (nran == cap) { cap = cap ? 2 * cap : 256; ran = realloc(ran, (size_t)cap * sizeof *ran); if (!ran) return 2; }
        ran[nran++] = (char *)c.id;
        fails = run_case(&c);
        if (fails & 1) fail64++; else pass64++;
        if (fails & 2) fail32++; else pass32++;
    }

    /* every id of the JSON must have run exactly once, and the header's count must match */
    if (nran > 0) qsort(ran, (size_t)nran, sizeof *ran, cmp_str);
    for (i = 1; i < nran; i++)
        if (strcmp(ran[i - 1], ran[i]) == 0) { printf("FAIL duplicate id %s\n", ran[i]); bad++; }
    nwant = json_ids(json, &want);
    for (i = 0; i < nwant; i++)
        if (nran == 0 || !bsearch(&want[i], ran, (size_t)nran, sizeof *ran, cmp_str)) { printf("FAIL missing id %s\n", want[i]); missing++; }
    if (nwant == 0) { printf("FAIL no case ids in %s\n", argv[2]); missing++; }
    if (declared >= 0 && declared != nran) { printf("FAIL the header declares %ld cases, %ld ran\n", declared, nran); bad++; }
    if (nwant != nran) { printf("FAIL %ld ids in the JSON, %ld cases in the line form\n", nwant, nran); bad++; }

    printf("double (E64): %ld passed, %ld failed (%ld passed by the alternative, %ld as any-acceptable)\n", pass64,
           fail64, alt64, any64n);
    printf("float (E32): %ld passed, %ld failed (%ld passed by the alternative, %ld as any-acceptable)\n", pass32,
           fail32, alt32, any32n);
    printf("%ld cases, %ld missing ids, %ld bad lines\n", nran, missing, bad);
    printf("vectors: %ld passed, %ld failed\n", pass64 + pass32, fail64 + fail32 + missing + bad);
    free(ran);
    free(want);
    free(txt);
    free(json);
    return (fail64 + fail32 + missing + bad) != 0;
}
