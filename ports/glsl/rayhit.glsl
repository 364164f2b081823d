// rayhit.glsl — ray–plane and ray–sphere intersection in GLSL ES 3.00 (WebGL2).
//
// A library of functions: no #version line and no main(). The page prepends its own header
// ("#version 300 es", "precision highp float;") and imports this very file with Vite `?raw`,
// so the code the tests run (ports/glsl/test) is the code the preview renders.
//
// Contract (the same as packages/rayhit): R(t) = O + tD with t in units of |D|; the hit is the
// smallest root with tMin <= t <= tMax (a closed range; tMax may be +Infinity); `normal` is the
// unit geometric normal (the plane's normal normalised, the sphere's outward normal);
// frontFace = dot(D, normal) < 0. A miss carries a reason code, never a sentinel t.
//
// Non-finite input: GLSL ES 3.00 does not guarantee NaN/Inf semantics (isnan/isinf "may"
// return false, and comparisons with NaN may be folded away), so finiteness is decided on the
// IEEE bit pattern with floatBitsToUint, which the compiler cannot reorder or fold.
//
// Scale: where a magnitude is outside [2^-30, 2^30], a kernel first scales its vectors by
// exact powers of two (built from exponent bits, since GLSL ES 3.00 has no ldexp and exp2 is
// not required to be exact), so squares and dot products neither overflow nor underflow for
// any finite float32 input. The scaling is exact, so it changes no bit where it is skipped.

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

RayHit rayhitHit(float t, vec3 normal, vec3 d) {
  return RayHit(true, t, normal, dot(d, normal) < 0.0, RAYHIT_HIT);
}

// True unless x is NaN or ±Infinity (exponent bits all ones).
bool rayhitIsFinite(float x) {
  return (floatBitsToUint(x) & 0x7f800000u) != 0x7f800000u;
}

bool rayhitIsNaN(float x) {
  return (floatBitsToUint(x) & 0x7fffffffu) > 0x7f800000u;
}

bool rayhitIsFinite3(vec3 v) {
  return rayhitIsFinite(v.x) && rayhitIsFinite(v.y) && rayhitIsFinite(v.z);
}

// A closed range is valid unless an end is NaN or tMin > tMax (infinite ends are allowed).
bool rayhitRangeValid(float tMin, float tMax) {
  return !rayhitIsNaN(tMin) && !rayhitIsNaN(tMax) && tMin <= tMax;
}

// Unbiased binary exponent of a finite x > 0 (subnormals report -127).
int rayhitExponent(float x) {
  return int((floatBitsToUint(x) >> 23) & 0xffu) - 127;
}

// 2^k exactly for -252 <= k <= 254 (every exponent difference the kernels form): two factors,
// each a normal float built from its bits.
float rayhitPow2(int k) {
  int k1 = clamp(k / 2, -126, 127);
  int k2 = clamp(k - k1, -126, 127);
  return uintBitsToFloat(uint(k1 + 127) << 23) * uintBitsToFloat(uint(k2 + 127) << 23);
}

// Whether a magnitude m > 0 is outside [2^-30, 2^30], where products of up to four such
// numbers could leave the float range; inside it the kernels skip the (exact) scaling, which
// would not change a bit of the result.
bool rayhitNeedsScale(float m) {
  return m > 1073741824.0 || m < 9.313225746154785e-10;
}

float rayhitMaxAbs(vec3 v) {
  vec3 a = abs(v);
  return max(a.x, max(a.y, a.z));
}

// The smallest root of t0 <= t1 in [tMin, tMax], or why there is none.
// Returns the chosen t in .x and the reason in .y (as a float, exact for 0..6).
vec2 rayhitChooseRoot(float t0, float t1, float tMin, float tMax) {
  if (t0 >= tMin && t0 <= tMax) return vec2(t0, float(RAYHIT_HIT));
  if (t1 >= tMin && t1 <= tMax) return vec2(t1, float(RAYHIT_HIT));
  if (t1 < tMin) return vec2(0.0, float(RAYHIT_BEHIND));
  return vec2(0.0, float(RAYHIT_BEYOND));
}

// ---------------------------------------------------------------------------------------------
// Plane: (X − P0)·n = 0. t = n·(P0 − O) / (n·D). No epsilon on the denominator (an epsilon is
// scale dependent): D·n == 0 exactly is parallel or in-plane, and a non-finite t is parallel.

RayHit rayhitIntersectPlane(vec3 o, vec3 d, vec3 p0, vec3 n, float tMin, float tMax) {
  if (!rayhitIsFinite3(o) || !rayhitIsFinite3(d) || !rayhitIsFinite3(p0) ||
      !rayhitIsFinite3(n) || !rayhitRangeValid(tMin, tMax)) {
    return rayhitMiss(RAYHIT_INVALID_INPUT);
  }
  float dMax = rayhitMaxAbs(d);
  float nMax = rayhitMaxAbs(n);
  if (dMax == 0.0 || nMax == 0.0) return rayhitMiss(RAYHIT_INVALID_INPUT);
  vec3 w = p0 - o;
  if (!rayhitIsFinite3(w)) return rayhitMiss(RAYHIT_INVALID_INPUT);
  // Exact power-of-two scales bring d, n and w to magnitude ~1 before the dot products when
  // any of them is outside [2^-30, 2^30] (w = 0, the origin at P0, needs none: numer = 0).
  float wMax = rayhitMaxAbs(w);
  int ed = 0;
  int ew = 0;
  vec3 ds = d;
  vec3 ns = n;
  vec3 ws = w;
  if (rayhitNeedsScale(dMax) || rayhitNeedsScale(nMax) || (wMax != 0.0 && rayhitNeedsScale(wMax))) {
    ed = rayhitExponent(dMax);
    ew = wMax == 0.0 ? 0 : rayhitExponent(wMax);
    ds = d * rayhitPow2(-ed);
    ns = n * rayhitPow2(-rayhitExponent(nMax));
    ws = w * rayhitPow2(-ew);
  }
  float denom = dot(ns, ds);
  float numer = dot(ns, ws);
  if (denom == 0.0) return rayhitMiss(numer == 0.0 ? RAYHIT_IN_PLANE : RAYHIT_PARALLEL);
  // t = (numer · 2^ew) / (denom · 2^ed); the quotient of the scaled values is ~1-sized.
  float t = ew == ed ? numer / denom : (numer / denom) * rayhitPow2(ew - ed);
  if (!rayhitIsFinite(t)) return rayhitMiss(RAYHIT_PARALLEL);
  if (t < tMin) return rayhitMiss(RAYHIT_BEHIND);
  if (t > tMax) return rayhitMiss(RAYHIT_BEYOND);
  return rayhitHit(t, normalize(ns), d);
}

// ---------------------------------------------------------------------------------------------
// Sphere |X − C| = r, the Ray Tracing Gems ch. 7 way (Haines, Günther, Akenine-Möller):
// L = O − C, a = D·D, b' = D·L, c = L·L − r², and the quarter discriminant from the closest
// point of the ray to C, Δ' = a·(r² − |L − (b'/a)D|²), which does not cancel for a small,
// distant sphere (WebGL2 has no fma, so this closest-point form is the one available).
// Stable roots: q = −(b' + sign(b')·√Δ'), t0 = q/a, t1 = c/q, then ordered.

// Scaled inputs shared by both sphere variants: L, D and r with magnitude ~1 and the factor
// that takes a scaled t back to t (t = ts · back). ok = false for invalid input.
struct RayhitSphereScaled {
  bool ok;
  vec3 l;
  vec3 d;
  float r;
  float back;
};

RayhitSphereScaled rayhitScaleSphere(vec3 o, vec3 d, vec3 c, float r, float tMin, float tMax) {
  RayhitSphereScaled s = RayhitSphereScaled(false, vec3(0.0), vec3(0.0), 0.0, 1.0);
  if (!rayhitIsFinite3(o) || !rayhitIsFinite3(d) || !rayhitIsFinite3(c) ||
      !rayhitIsFinite(r) || !(r > 0.0) || !rayhitRangeValid(tMin, tMax)) {
    return s;
  }
  float dMax = rayhitMaxAbs(d);
  if (dMax == 0.0) return s;
  vec3 l = o - c;
  if (!rayhitIsFinite3(l)) return s;
  s.ok = true;
  s.l = l;
  s.r = r;
  s.d = d;
  float mL = max(rayhitMaxAbs(l), r);
  if (rayhitNeedsScale(mL) || rayhitNeedsScale(dMax)) {
    // One scale for L and r (they share units), another for D; t = ts · 2^(eL − eD).
    int eL = rayhitExponent(mL);
    int eD = rayhitExponent(dMax);
    s.l = l * rayhitPow2(-eL);
    s.r = r * rayhitPow2(-eL);
    s.d = d * rayhitPow2(-eD);
    s.back = rayhitPow2(eL - eD);
  }
  return s;
}

// Hit at scaled root ts: t = ts·back, outward normal (L + tD)/r computed in scaled units.
RayHit rayhitSphereResult(RayhitSphereScaled s, vec2 pick, vec3 d) {
  if (pick.y != 0.0) return rayhitMiss(int(pick.y));
  float ts = pick.x / s.back;
  return rayhitHit(pick.x, normalize(s.l + ts * s.d), d);
}

// The roots in t units (t = ts · back, exact unless it leaves the float range, where a root
// becomes ±Infinity: it still orders and compares correctly, and is never returned as a hit).
vec2 rayhitBackRoots(float ts0, float ts1, float back) {
  return vec2(ts0 * back, ts1 * back);
}

// A root that overflowed while unscaling is no representable hit: past the range or before it.
int rayhitOverflowReason(float t) {
  return t > 0.0 ? RAYHIT_BEYOND : RAYHIT_BEHIND;
}

RayHit rayhitIntersectSphere(vec3 o, vec3 d, vec3 c, float r, float tMin, float tMax) {
  RayhitSphereScaled s = rayhitScaleSphere(o, d, c, r, tMin, tMax);
  if (!s.ok) return rayhitMiss(RAYHIT_INVALID_INPUT);
  float a = dot(s.d, s.d);
  float halfB = dot(s.d, s.l);
  float cc = dot(s.l, s.l) - s.r * s.r;
  vec3 closest = s.l - (halfB / a) * s.d; // from C to the ray's closest point
  float disc = a * (s.r * s.r - dot(closest, closest));
  if (disc < 0.0) return rayhitMiss(RAYHIT_NO_REAL_ROOTS);
  float sqrtDisc = sqrt(disc);
  // sign(0) is 0 in GLSL; the formula wants +1 there.
  float q = -(halfB + (halfB >= 0.0 ? sqrtDisc : -sqrtDisc));
  float ts0;
  float ts1;
  if (q == 0.0) {
    // b' = 0 and Δ' = 0: a double root at t = 0 (c/q would be 0/0).
    ts0 = 0.0;
    ts1 = 0.0;
  } else {
    float ra = q / a;
    float rc = cc / q;
    ts0 = min(ra, rc);
    ts1 = max(ra, rc);
  }
  vec2 roots = rayhitBackRoots(ts0, ts1, s.back);
  vec2 pick = rayhitChooseRoot(roots.x, roots.y, tMin, tMax);
  if (pick.y == 0.0 && !rayhitIsFinite(pick.x)) return rayhitMiss(rayhitOverflowReason(pick.x));
  return rayhitSphereResult(s, pick, d);
}

// The textbook variant, kept for the precision comparison only: b = 2 D·L, Δ = b² − 4ac and
// t = (−b ± √Δ) / 2a. For a small sphere far away b² and 4ac agree in every float32 digit and
// Δ is rounding noise, so hits become misses and misses hits. Same range rule and scaling as
// above, so the only difference is the formula.
RayHit rayhitIntersectSphereTextbook(vec3 o, vec3 d, vec3 c, float r, float tMin, float tMax) {
  RayhitSphereScaled s = rayhitScaleSphere(o, d, c, r, tMin, tMax);
  if (!s.ok) return rayhitMiss(RAYHIT_INVALID_INPUT);
  float a = dot(s.d, s.d);
  float b = 2.0 * dot(s.d, s.l);
  float cc = dot(s.l, s.l) - s.r * s.r;
  float disc = b * b - 4.0 * a * cc;
  if (disc < 0.0) return rayhitMiss(RAYHIT_NO_REAL_ROOTS);
  float sqrtDisc = sqrt(disc);
  vec2 roots = rayhitBackRoots((-b - sqrtDisc) / (2.0 * a), (-b + sqrtDisc) / (2.0 * a), s.back);
  vec2 pick = rayhitChooseRoot(roots.x, roots.y, tMin, tMax);
  if (pick.y == 0.0 && !rayhitIsFinite(pick.x)) return rayhitMiss(rayhitOverflowReason(pick.x));
  return rayhitSphereResult(s, pick, d);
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
  if (!h.hit) return h;
  vec3 nWorld = normalize(transpose(mat3(worldToObject)) * h.normal);
  return rayhitHit(h.t, nWorld, d);
}
