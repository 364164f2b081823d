// rayhit.glsl — ray–plane and ray–sphere intersection in GLSL ES 3.00 (WebGL2).
//
// A library of functions: no #version line and no main(). The page prepends its own header
// ("#version 300 es", "precision highp float;") and imports this very file with Vite `?raw`,
// so the code the tests run (ports/glsl/test) is the code the preview renders.
//
// Contract (the same as packages/rayhit): R(t) = O + tD with t in units of |D|; the hit is the
// smallest root with tMin <= t <= tMax (a closed range; tMax may be +Infinity); `normal` is the
// unit geometric normal (the plane's normal normalised, the sphere's outward normal);
// frontFace = dot(D, normal) < 0. A miss carries a reason code, never a sentinel t. A hit
// whose point O + tD is not a finite float is RAYHIT_INVALID_INPUT (vectors/README.md, "The
// hit's point"): every function that sees O checks it.
//
// Non-finite input: GLSL ES 3.00 does not guarantee NaN/Inf semantics (isnan/isinf "may"
// return false, and comparisons with NaN may be folded away), so finiteness is decided on the
// IEEE bit pattern with floatBitsToUint, which the compiler cannot reorder or fold.
//
// Scale: each kernel multiplies its vectors by exact powers of two that bring their largest
// components near 1 (built from exponent bits, since GLSL ES 3.00 has no ldexp and exp2 is not
// required to be exact), so squares and dot products neither overflow nor underflow for any
// finite float32 input. The library's float32 kernels scale only outside [2^-30, 2^30]; this
// port scales always, because deciding costs more than multiplying on a SIMD CPU rasteriser
// (SwiftShader: about a sixth of the preview's frame). A power of two changes no bit of a sum,
// product, quotient or square root that stays a normal float, so the two rules can differ only
// where an intermediate is subnormal under one of them (the vectors pass either way).
//
// Shape: each kernel computes every quantity and decides the reason once, at the end, with
// selects instead of early returns. GPUs (and SwiftShader, the CPU rasteriser the tests use)
// run both sides of a branch that differs between neighbouring pixels, and merging a struct at
// every early return costs more than the arithmetic; a straight line is several times faster.
// SwiftShader runs both sides of every branch, uniform or not, so a test in an `if` saves
// nothing there: only arithmetic that is not written is free.

// Reason codes, in the order of vectors/README.md (0 is a hit).
const int RAYHIT_HIT = 0;
const int RAYHIT_PARALLEL = 1;
const int RAYHIT_IN_PLANE = 2;
const int RAYHIT_NO_REAL_ROOTS = 3;
const int RAYHIT_BEHIND = 4;
const int RAYHIT_BEYOND = 5;
const int RAYHIT_INVALID_INPUT = 6;

// A hit (hit = true, reason = RAYHIT_HIT, t/normal/frontFace set) or a miss (hit = false,
// reason > 0; t = 0, normal = 0, frontFace = false carry no meaning).
struct RayHit {
  bool hit;
  float t;
  vec3 normal;
  bool frontFace;
  int reason;
};

RayHit rayhitMiss(int reason) {
  return RayHit(false, 0.0, vec3(0.0), false, reason);
}

// The result for a reason: a hit with t and the unit normal, or a miss (fields zeroed).
RayHit rayhitResult(int reason, float t, vec3 normal, vec3 d) {
  bool hit = reason == RAYHIT_HIT;
  vec3 n = hit ? normal : vec3(0.0);
  return RayHit(hit, hit ? t : 0.0, n, hit && dot(d, n) < 0.0, reason);
}

const uint RAYHIT_EXP_BITS = 0x7f800000u;

// True unless x is NaN or ±Infinity (exponent bits all ones).
bool rayhitIsFinite(float x) {
  return (floatBitsToUint(x) & RAYHIT_EXP_BITS) != RAYHIT_EXP_BITS;
}

bool rayhitIsNaN(float x) {
  return (floatBitsToUint(x) & 0x7fffffffu) > RAYHIT_EXP_BITS;
}

// The largest |component| of v as IEEE bits: one pass gives the magnitude the scaling needs
// and finiteness (for non-negative floats the bit order is the numeric order, and NaN and ±∞
// are the patterns from RAYHIT_EXP_BITS up).
uint rayhitMaxAbsBits(vec3 v) {
  uvec3 b = floatBitsToUint(v) & 0x7fffffffu;
  return max(b.x, max(b.y, b.z));
}

// True when every rayhitMaxAbsBits value folded into m (with max) was finite.
bool rayhitFiniteBits(uint m) {
  return m < RAYHIT_EXP_BITS;
}

// A closed range is valid unless an end is NaN or tMin > tMax (infinite ends are allowed).
bool rayhitRangeValid(float tMin, float tMax) {
  return !rayhitIsNaN(tMin) && !rayhitIsNaN(tMax) && tMin <= tMax;
}

// A hit must have a finite point: O + t·D past the float range (an origin or centre near
// 3.4e38, or t·D overflowing at a far near-parallel crossing) is invalid input, never a hit
// at infinity. A select, not a branch (see the note on shape above).
RayHit rayhitFinitePoint(RayHit h, vec3 o, vec3 d) {
  bool outside = h.hit && !rayhitFiniteBits(rayhitMaxAbsBits(o + h.t * d));
  // Field by field: WebGL does not allow ?: on structures.
  return RayHit(h.hit && !outside, outside ? 0.0 : h.t, outside ? vec3(0.0) : h.normal,
                h.frontFace && !outside, outside ? RAYHIT_INVALID_INPUT : h.reason);
}

// The exponent field of the magnitude with bits m, clamped to [1, 253] so that 2^e and 2^-e
// are both normal floats (a zero or subnormal m scales like the smallest normal).
uint rayhitExponentBits(uint m) {
  return clamp(m & RAYHIT_EXP_BITS, 0x00800000u, 0x7e800000u);
}

// The exact power of two s with m·s in [2^-2, 2) (up to the clamp), and its inverse, so that
// s · inverse = 1 exactly.
float rayhitScaleFor(uint m) {
  return uintBitsToFloat(0x7f000000u - rayhitExponentBits(m));
}

float rayhitUnscaleFor(uint m) {
  return uintBitsToFloat(rayhitExponentBits(m));
}

// ---------------------------------------------------------------------------------------------
// Each query splits into halves: what depends on D only (RayhitDir), what depends on the
// primitive and O only (rayhitPlaneFrom, rayhitSphereFrom), and the rest (…Solve), which gives
// the same bits as computing it all at once — it is the same arithmetic, in the same order. A
// caller whose rays share an origin or a direction computes that half once (the preview, in
// its vertex shader); rayhitIntersect* compose the three, and the vectors test that.

// The direction's half: D finite and not zero, and D scaled near 1 by an exact power of two.
struct RayhitDir {
  bool valid;
  vec3 d; // D, scaled
  float s; // the scale, 2^-eD
};

RayhitDir rayhitDir(vec3 d) {
  uint m = rayhitMaxAbsBits(d);
  float s = rayhitScaleFor(m);
  return RayhitDir(rayhitFiniteBits(m) && m != 0u, d * s, s);
}

// ---------------------------------------------------------------------------------------------
// Plane: (X − P0)·n = 0. t = n·(P0 − O) / (n·D). No epsilon on the denominator (an epsilon is
// scale dependent): D·n == 0 exactly is parallel or in-plane, and a non-finite t is parallel.

// The plane's half of a query, seen from O (what does not depend on D): the checks of O, P0
// and n, n scaled near 1, its unit vector, and the numerator n·(P0 − O) scaled.
struct RayhitPlaneFrom {
  bool valid;
  vec3 n; // n, scaled
  vec3 normal; // n / |n|
  float numer; // n·(P0 − O), in the scaled units of n and of P0 − O
  float unscale; // 2^eW: undoes the scale of P0 − O
};

RayhitPlaneFrom rayhitPlaneFrom(vec3 o, vec3 p0, vec3 n) {
  vec3 w = p0 - o;
  uint nMax = rayhitMaxAbsBits(n);
  uint wMax = rayhitMaxAbsBits(w);
  uint allMax = max(max(rayhitMaxAbsBits(o), rayhitMaxAbsBits(p0)), max(nMax, wMax));
  // Exact power-of-two scales bring n and w near 1 (w = 0, the origin at P0, stays 0, so
  // numer = 0 and t = 0).
  vec3 ns = n * rayhitScaleFor(nMax);
  return RayhitPlaneFrom(rayhitFiniteBits(allMax) && nMax != 0u, ns, normalize(ns),
                         dot(ns, w * rayhitScaleFor(wMax)), rayhitUnscaleFor(wMax));
}

// The rest of the plane query, for the direction's half `dir` of the ray with direction d.
// Without the origin it cannot check the hit's point: the overload below, which takes o, does
// (a caller whose points are finite by construction, e.g. a bounded scene, may use this one).
RayHit rayhitPlaneSolve(RayhitPlaneFrom f, RayhitDir dir, vec3 d, float tMin, float tMax) {
  bool valid = f.valid && dir.valid && rayhitRangeValid(tMin, tMax);
  float denom = dot(f.n, dir.d);
  // t = (numer / denom) · 2^eW · 2^-eD, as (numer / denom) · unscale(w) · scale(d). The two
  // powers of two are applied smaller first when |numer / denom| ≥ 1 and larger first below, so
  // no intermediate overflows (or underflows) where t itself is a normal float (t = 2^115 from
  // 2^30 · 2^100 · 2^-15 was ∞, read as parallel).
  float q = f.numer / denom;
  float lo = min(f.unscale, dir.s);
  float hi = max(f.unscale, dir.s);
  bool big = abs(q) >= 1.0;
  float t = (q * (big ? lo : hi)) * (big ? hi : lo);
  int reason = !valid ? RAYHIT_INVALID_INPUT
             : denom == 0.0 ? (f.numer == 0.0 ? RAYHIT_IN_PLANE : RAYHIT_PARALLEL)
             : !rayhitIsFinite(t) ? RAYHIT_PARALLEL
             : t < tMin ? RAYHIT_BEHIND
             : t > tMax ? RAYHIT_BEYOND
             : RAYHIT_HIT;
  return rayhitResult(reason, t, f.normal, d);
}

// The same for the ray O + tD, a hit only when its point is finite too (the library's rule).
RayHit rayhitPlaneSolve(RayhitPlaneFrom f, RayhitDir dir, vec3 o, vec3 d, float tMin,
                        float tMax) {
  return rayhitFinitePoint(rayhitPlaneSolve(f, dir, d, tMin, tMax), o, d);
}

RayHit rayhitIntersectPlane(vec3 o, vec3 d, vec3 p0, vec3 n, float tMin, float tMax) {
  return rayhitPlaneSolve(rayhitPlaneFrom(o, p0, n), rayhitDir(d), o, d, tMin, tMax);
}

// ---------------------------------------------------------------------------------------------
// Sphere |X − C| = r, the Ray Tracing Gems ch. 7 way (Haines, Günther, Akenine-Möller):
// L = O − C, a = D·D, b' = D·L, c = L·L − r², and the quarter discriminant from the closest
// point of the ray to C, Δ' = a·(r² − |L − (b'/a)D|²), which does not cancel for a small,
// distant sphere (WebGL2 has no fma, so this closest-point form is the one available).
// Stable roots: q = −(b' + sign(b')·√Δ'), t0 = q/a, t1 = c/q, then ordered.

// The sphere's half of a query, seen from O: the checks of O, C and r, and L = O − C and r
// scaled by one power of two (they share units), with c = L·L − r² and r² in those units.
struct RayhitSphereFrom {
  bool valid;
  vec3 l; // L = O − C, scaled
  float r; // r, scaled like L
  float rr; // r², scaled
  float c; // L·L − r², scaled
  float unscale; // 2^eL: undoes the scale of L
};

RayhitSphereFrom rayhitSphereFrom(vec3 o, vec3 c, float r) {
  vec3 l = o - c;
  uint rBits = floatBitsToUint(r);
  uint lMax = max(rayhitMaxAbsBits(l), rBits); // the magnitude L and r share
  uint allMax = max(max(rayhitMaxAbsBits(o), rayhitMaxAbsBits(c)), lMax);
  float sL = rayhitScaleFor(lMax);
  vec3 ls = l * sL;
  float rs = r * sL;
  float rr = rs * rs;
  // rBits − 1 < 0x7f7fffff: r is a positive finite float (not ±0, negative, ∞ or NaN).
  return RayhitSphereFrom(rayhitFiniteBits(allMax) && rBits - 1u < 0x7f7fffffu, ls, rs, rr,
                          dot(ls, ls) - rr, rayhitUnscaleFor(lMax));
}

// Both sphere variants share the checks, the scaling and the choice of root.
struct RayhitSphereInput {
  bool valid;
  vec3 l; // L = O − C, scaled
  vec3 d; // D, scaled
  float r; // radius, scaled like L
  float back; // t = ts · back for a root ts of the scaled problem: 2^eL · 2^-eD
  float unscale; // its factors 2^eL and 2^-eD, for where back itself overflows
  float s;
};

RayhitSphereInput rayhitSphereInput(RayhitSphereFrom f, RayhitDir dir, float tMin, float tMax) {
  return RayhitSphereInput(f.valid && dir.valid && rayhitRangeValid(tMin, tMax), f.l, dir.d, f.r,
                           f.unscale * dir.s, f.unscale, dir.s);
}

// A root of the scaled problem in the caller's units, ts · 2^eL · 2^-eD. Where 2^eL · 2^-eD
// overflows (|L| ~ 2^64 beside |D| ~ 2^-70) the factors are applied one at a time, smaller
// first for |ts| ≥ 1 and larger first below, so no intermediate overflows where t is finite
// (the exit just inside the wall at 2^110 was ∞, read as beyond); ts = 0 stays 0 (not 0 · ∞).
float rayhitSphereUnscale(RayhitSphereInput s, float ts) {
  float lo = min(s.unscale, s.s);
  float hi = max(s.unscale, s.s);
  bool big = abs(ts) >= 1.0;
  return ts == 0.0                ? 0.0
         : rayhitIsFinite(s.back) ? ts * s.back
                                  : (ts * (big ? lo : hi)) * (big ? hi : lo);
}

// The smallest root of the ordered scaled roots in [tMin, tMax], or why there is none; the
// hit's outward normal is the normalised P − C the caller gives for that root (n0 or n1, in
// scaled units, never from P − C computed from P, which cancels). A root that leaves the float
// range when unscaled is no representable hit.
RayHit rayhitSphereChoose(RayhitSphereInput s, bool realRoots, float ts0, float ts1, vec3 n0,
                          vec3 n1, vec3 d, float tMin, float tMax) {
  float t0 = rayhitSphereUnscale(s, ts0);
  float t1 = rayhitSphereUnscale(s, ts1);
  bool in0 = t0 >= tMin && t0 <= tMax;
  bool in1 = t1 >= tMin && t1 <= tMax;
  float t = in0 ? t0 : t1;
  int reason = !s.valid ? RAYHIT_INVALID_INPUT
             : !realRoots ? RAYHIT_NO_REAL_ROOTS
             : (in0 || in1) ? (rayhitIsFinite(t) ? RAYHIT_HIT : t > 0.0 ? RAYHIT_BEYOND : RAYHIT_BEHIND)
             : t1 < tMin ? RAYHIT_BEHIND
             : RAYHIT_BEYOND;
  return rayhitResult(reason, t, normalize(in0 ? n0 : n1), d);
}

// The rest of the sphere query, for the direction's half `dir` of the ray with direction d.
// Like rayhitPlaneSolve, it cannot check the hit's point without the origin: see the overload.
RayHit rayhitSphereSolve(RayhitSphereFrom f, RayhitDir dir, vec3 d, float tMin, float tMax) {
  RayhitSphereInput s = rayhitSphereInput(f, dir, tMin, tMax);
  float a = dot(s.d, s.d);
  float halfB = dot(s.d, s.l);
  float cc = f.c;
  vec3 closest = s.l - (halfB / a) * s.d; // from C to the ray's closest point
  float disc = a * (f.rr - dot(closest, closest));
  float sqrtDisc = sqrt(max(disc, 0.0));
  // sign(0) is 0 in GLSL; the formula wants +1 there.
  float q = -(halfB + (halfB >= 0.0 ? sqrtDisc : -sqrtDisc));
  float ra = q / a;
  float rc = cc / q;
  // q = 0 means b' = 0 and Δ' = 0: a double root at t = 0 (c/q would be 0/0).
  float ts0 = q == 0.0 ? 0.0 : min(ra, rc);
  float ts1 = q == 0.0 ? 0.0 : max(ra, rc);
  // P − C = f ∓ (√Δ'/a)·D for the near and far root: both terms are of the sphere's size, so
  // nothing cancels however far away it is (L + t·D would, in float32 from about 1e6 radii).
  vec3 h = (sqrtDisc / a) * s.d;
  return rayhitSphereChoose(s, disc >= 0.0, ts0, ts1, closest - h, closest + h, d, tMin, tMax);
}

// The same for the ray O + tD, a hit only when its point is finite too.
RayHit rayhitSphereSolve(RayhitSphereFrom f, RayhitDir dir, vec3 o, vec3 d, float tMin,
                         float tMax) {
  return rayhitFinitePoint(rayhitSphereSolve(f, dir, d, tMin, tMax), o, d);
}

RayHit rayhitIntersectSphere(vec3 o, vec3 d, vec3 c, float r, float tMin, float tMax) {
  return rayhitSphereSolve(rayhitSphereFrom(o, c, r), rayhitDir(d), o, d, tMin, tMax);
}

// The textbook variant, kept for the precision comparison only: b = 2 D·L, Δ = b² − 4ac and
// t = (−b ± √Δ) / 2a. For a small sphere far away b² and 4ac agree in every float32 digit and
// Δ is rounding noise, so hits become misses and misses hits. Same range rule and scaling as
// above, so the only difference is the formula: the hit is the smallest root in range, not
// the article's min(t0, t1) (the library's 'textbook' variant), which is wrong from inside
// the sphere. The page teaches that bug on its own; here it would mix a second error into the
// precision pair. Its scene (eye outside, every ray towards the sphere) has both roots ≥ 0,
// where the two rules agree pixel for pixel (site/src/views/preview/preview.test.ts), and the
// vectors check that this variant fails only far-sphere cases (ports/glsl/test/run.mjs).
RayHit rayhitIntersectSphereTextbook(vec3 o, vec3 d, vec3 c, float r, float tMin, float tMax) {
  RayhitSphereFrom f = rayhitSphereFrom(o, c, r);
  RayhitSphereInput s = rayhitSphereInput(f, rayhitDir(d), tMin, tMax);
  float a = dot(s.d, s.d);
  float b = 2.0 * dot(s.d, s.l);
  float cc = f.c;
  float disc = b * b - 4.0 * a * cc;
  float sqrtDisc = sqrt(max(disc, 0.0));
  float ts0 = (-b - sqrtDisc) / (2.0 * a);
  float ts1 = (-b + sqrtDisc) / (2.0 * a);
  return rayhitFinitePoint(rayhitSphereChoose(s, disc >= 0.0, ts0, ts1, s.l + ts0 * s.d,
                                              s.l + ts1 * s.d, d, tMin, tMax),
                           o, d);
}

// ---------------------------------------------------------------------------------------------
// Transformed sphere: the unit sphere at the origin placed by an object-to-world matrix M (an
// ellipsoid under non-uniform scale). The caller passes worldToObject = M⁻¹ (inverted once on
// the CPU by the library). The ray goes to object space as a point and a vector, without
// renormalising D, so t is the same in both spaces; the normal comes back with (M⁻¹)ᵀ.
RayHit rayhitIntersectTransformedSphere(vec3 o, vec3 d, mat4 worldToObject, float tMin,
                                        float tMax) {
  vec3 oObj = (worldToObject * vec4(o, 1.0)).xyz;
  vec3 dObj = (worldToObject * vec4(d, 0.0)).xyz;
  RayHit h = rayhitIntersectSphere(oObj, dObj, vec3(0.0), 1.0, tMin, tMax);
  vec3 nWorld = normalize(transpose(mat3(worldToObject)) * h.normal);
  // The object-space point is on the unit sphere; the world point is checked here.
  return rayhitFinitePoint(rayhitResult(h.reason, h.t, nWorld, d), o, d);
}
