// The preview's shaders: a header, ports/glsl/rayhit.glsl itself (imported as text, so what the
// GLSL tests run is what renders), the shading constants, and the per-pixel tracer.
import rayhitGlsl from '../../../../ports/glsl/rayhit.glsl?raw';
import { shadingGlsl } from './shading';

// What every pixel's primary rays share (the eye) and every shadow ray shares (the light's
// direction) is the same for the whole image, so the vertex shader computes those halves of
// the queries once per vertex with the very functions rayhitIntersect* compose (rayhit.glsl),
// and hands them over as flat varyings (passed as they are, bit for bit). SwiftShader would
// otherwise recompute them for every pixel: about a sixth of the frame.
const SCENE_UNIFORMS = `
uniform vec3 uEye;
uniform vec3 uCenter;
uniform float uRadius;
uniform vec3 uPlanePoint;
uniform vec3 uPlaneNormal;
uniform vec3 uLight; // unit, towards the light
`;

const VERTEX_MAIN = `
// The rectangles this draw covers, in clip space (x0, y0, x1, y1): two triangles each, so one
// program can cover the sphere's region and another the rest (region.ts), each pixel once.
uniform vec4 uRects[4];
flat out vec4 vSphereL; // rayhitSphereFrom(uEye, …): l, r
flat out vec4 vSphereC; // rr, c, unscale
flat out vec4 vPlaneN; // rayhitPlaneFrom(uEye, …): n, numer
flat out vec4 vPlaneUnit; // normal, unscale
flat out vec4 vLight; // rayhitDir(uLight): d, s
flat out uint vValid; // bit 0 sphere, 1 plane, 2 light
void main() {
  vec4 r = uRects[gl_VertexID / 6];
  // Corners 0 1 2 and 2 1 3 of a rectangle (bit 0: x1, bit 1: y1); no vertex buffers.
  int c = gl_VertexID % 6;
  int k = c == 3 ? 2 : c == 4 ? 1 : c == 5 ? 3 : c;
  gl_Position = vec4((k & 1) != 0 ? r.z : r.x, (k & 2) != 0 ? r.w : r.y, 0.0, 1.0);
  RayhitSphereFrom s = rayhitSphereFrom(uEye, uCenter, uRadius);
  RayhitPlaneFrom q = rayhitPlaneFrom(uEye, uPlanePoint, uPlaneNormal);
  RayhitDir l = rayhitDir(uLight);
  vSphereL = vec4(s.l, s.r);
  vSphereC = vec4(s.rr, s.c, s.unscale, 0.0);
  vPlaneN = vec4(q.n, q.numer);
  vPlaneUnit = vec4(q.normal, q.unscale);
  vLight = vec4(l.d, l.s);
  vValid = (s.valid ? 1u : 0u) | (q.valid ? 2u : 0u) | (l.valid ? 4u : 0u);
}
`;

const TRACER = `
uniform vec3 uBase; // primary direction = uBase + x·uDx + y·uDy at gl_FragCoord (camera.ts)
uniform vec3 uDx;
uniform vec3 uDy;
uniform mat4 uWorldToObject; // SHAPE 1: the unit sphere placed by M, given M⁻¹
uniform float uSphereScale; // |C| + r (the ellipsoid: |M's translation| + its largest axis)
uniform float uPlaneScale; // |P₀|
uniform float uEyeLength; // |E|
uniform float uPixelSize; // ‖Δx‖
// The options are compile-time constants (SHAPE, VARIANT, PLANE_ON, SHADOWS, NAIVE_SHADOW,
// SHADOW_PLANE, SPHERE_ON), one program per combination: SwiftShader runs both sides of every
// branch, so a dead path would cost as much as a live one.

flat in vec4 vSphereL;
flat in vec4 vSphereC;
flat in vec4 vPlaneN;
flat in vec4 vPlaneUnit;
flat in vec4 vLight;
flat in uint vValid;

// The halves the vertex shader computed (see VERTEX_MAIN).
RayhitSphereFrom eyeSphere() {
  return RayhitSphereFrom((vValid & 1u) != 0u, vSphereL.xyz, vSphereL.w, vSphereC.x, vSphereC.y,
                          vSphereC.z);
}

RayhitPlaneFrom eyePlane() {
  return RayhitPlaneFrom((vValid & 2u) != 0u, vPlaneN.xyz, vPlaneUnit.xyz, vPlaneN.w,
                         vPlaneUnit.w);
}

RayhitDir lightDir() {
  return RayhitDir((vValid & 4u) != 0u, vLight.xyz, vLight.w);
}

float rayhitInfinity() {
  return uintBitsToFloat(0x7f800000u);
}

// A primary ray (from the eye): the eye's halves of the queries come from the vertex shader.
// Each query gets O too, so a hit whose point O + tD is not a finite float is invalid-input, as
// in the library and its CPU fallback.
RayHit primarySphere(vec3 o, vec3 d, RayhitDir dir, float tMin, float tMax) {
#if SPHERE_ON == 0
  return rayhitMiss(RAYHIT_NO_REAL_ROOTS); // outside the sphere's region (region.ts)
#elif SHAPE == 1
  return rayhitIntersectTransformedSphere(o, d, uWorldToObject, tMin, tMax);
#elif VARIANT == 1
  return rayhitIntersectSphereTextbook(o, d, uCenter, uRadius, tMin, tMax);
#else
  return rayhitSphereSolve(eyeSphere(), dir, o, d, tMin, tMax);
#endif
}

RayHit primaryPlane(vec3 o, vec3 d, RayhitDir dir, float tMin, float tMax) {
#if PLANE_ON == 1
  return rayhitPlaneSolve(eyePlane(), dir, o, d, tMin, tMax);
#else
  return rayhitMiss(RAYHIT_PARALLEL);
#endif
}

// The nearest primitive along the primary ray; on a tie the sphere wins (the CPU path does the
// same). Selects, not branches: see the note on shape in rayhit.glsl.
struct Nearest {
  int prim;
  float t;
  vec3 normal;
  bool frontFace;
};

Nearest traceScene(vec3 o, vec3 d, float tMin, float tMax) {
  RayhitDir dir = rayhitDir(d);
  RayHit s = primarySphere(o, d, dir, tMin, tMax);
  RayHit p = primaryPlane(o, d, dir, tMin, tMax);
  bool useSphere = s.hit && (!p.hit || s.t <= p.t);
  int prim = useSphere ? PRIM_SPHERE : p.hit ? PRIM_PLANE : PRIM_NONE;
  return Nearest(prim, useSphere ? s.t : p.t, useSphere ? s.normal : p.normal,
                 useSphere ? s.frontFace : p.frontFace);
}

// Whether anything lies on the shadow ray from o towards the light within [tMin, tMax]: all a
// shadow ray needs to know. The light's half comes from the vertex shader. The plane is left
// out where frame.ts planeCanShadow proved that no shadow ray can find it.
bool occluded(vec3 o, float tMin, float tMax) {
#if SPHERE_ON == 0
  bool bySphere = false;
#elif SHAPE == 1
  bool bySphere = rayhitIntersectTransformedSphere(o, uLight, uWorldToObject, tMin, tMax).hit;
#elif VARIANT == 1
  bool bySphere = rayhitIntersectSphereTextbook(o, uLight, uCenter, uRadius, tMin, tMax).hit;
#else
  bool bySphere =
      rayhitSphereSolve(rayhitSphereFrom(o, uCenter, uRadius), lightDir(), o, uLight, tMin, tMax).hit;
#endif
#if SHADOW_PLANE == 1
  return bySphere || rayhitPlaneSolve(rayhitPlaneFrom(o, uPlanePoint, uPlaneNormal), lightDir(), o,
                                      uLight, tMin, tMax).hit;
#else
  return bySphere;
#endif
}

// shading.ts checkerFade: a pixel's footprint on the plane, foreshortened by the view angle.
float checkerFade(float footprint, float cosView) {
  return clamp((footprint / max(cosView, 0.05) - 0.15) / 0.35, 0.0, 1.0);
}

// The float32 ulp of s > 0: its exponent bits, times 2^-23 (shading.ts ulp32).
float spawnUlp(float s) {
  return uintBitsToFloat(floatBitsToUint(s) & 0x7f800000u) * 1.1920928955078125e-7;
}

vec3 sky(vec3 d) {
  float s = 0.5 + 0.5 * d.y / length(d);
  return SKY_HORIZON + (SKY_ZENITH - SKY_HORIZON) * s;
}

struct Shaded {
  vec3 colour;
  int prim;
  float t;
  bool shadowed;
};

Shaded shadePixel(vec2 frag) {
  vec3 o = uEye;
  vec3 d = uBase + frag.x * uDx + frag.y * uDy;
  Nearest h = traceScene(o, d, 0.0, rayhitInfinity());
  bool found = h.prim != PRIM_NONE;
  vec3 p = o + h.t * d;
  // Shade the side the camera sees.
  vec3 n = h.frontFace ? h.normal : -h.normal;
  float nDotL = dot(n, uLight);
  bool lit = found && nDotL > 0.0;
  bool shadowed = false;
#if SHADOWS == 1
  // The shadow ray only where the surface faces the light (on SwiftShader the kernels run for
  // every pixel anyway; a GPU skips them for whole groups of pixels).
  if (lit) {
#if NAIVE_SHADOW == 1
    float tMin = 0.0;
#else
    float s = uEyeLength + length(p) + (h.prim == PRIM_SPHERE ? uSphereScale : uPlaneScale);
    float tMin = SPAWN_K * spawnUlp(s) / nDotL;
#endif
    shadowed = occluded(p, tMin, rayhitInfinity());
  }
#endif
  vec3 cell = floor(p);
  vec3 check = mod(cell.x + cell.y + cell.z, 2.0) == 0.0 ? PLANE_LIGHT : PLANE_DARK;
  float fade = checkerFade(h.t * uPixelSize, abs(dot(h.normal, d)) / length(d));
  vec3 albedo = h.prim == PRIM_PLANE ? mix(check, PLANE_MEAN, fade) : SPHERE_ALBEDO;
  float k = AMBIENT + (1.0 - AMBIENT) * ((lit && !shadowed) ? nDotL : 0.0);
  return Shaded(found ? albedo * k : sky(d), h.prim, found ? h.t : 0.0, shadowed);
}
`;

const COLOUR_MAIN = `
out vec4 outColour;
void main() {
  Shaded s = shadePixel(gl_FragCoord.xy);
  outColour = vec4(s.colour, 1.0);
}
`;

// The data pass writes bits, not colours: t exactly, the primitive id and the shadow flag.
const DATA_MAIN = `
out uvec4 outData;
void main() {
  Shaded s = shadePixel(gl_FragCoord.xy);
  outData = uvec4(floatBitsToUint(s.t), uint(s.prim), s.shadowed ? 1u : 0u, 0u);
}
`;

const HEADER = `#version 300 es
precision highp float;
precision highp int;
`;

/** The compile-time options of one program (see TRACER). */
export interface ProgramKey {
  readonly kind: 'colour' | 'data';
  readonly shape: 0 | 1;
  readonly variant: 0 | 1;
  readonly plane: boolean;
  readonly shadows: boolean;
  readonly naiveShadow: boolean;
  readonly shadowPlane: boolean;
  /** False: the program for the pixels outside the sphere's region, with no sphere in it. */
  readonly sphere: boolean;
}

export function programKeyString(k: ProgramKey): string {
  return `${k.kind}:${k.shape}${k.variant}${+k.plane}${+k.shadows}${+k.naiveShadow}${+k.shadowPlane}${+k.sphere}`;
}

function defines(k: ProgramKey): string {
  return [
    `#define SHAPE ${k.shape}`,
    `#define VARIANT ${k.variant}`,
    `#define PLANE_ON ${+k.plane}`,
    `#define SHADOWS ${+k.shadows}`,
    `#define NAIVE_SHADOW ${+k.naiveShadow}`,
    `#define SHADOW_PLANE ${+k.shadowPlane}`,
    `#define SPHERE_ON ${+k.sphere}`,
  ].join('\n');
}

/** The vertex source of one program: the full-screen triangle and the image's shared halves. */
export function vertexSource(k: ProgramKey): string {
  return [HEADER, defines(k), rayhitGlsl, SCENE_UNIFORMS, VERTEX_MAIN].join('\n');
}

/** The fragment source of one program: the colour image or the data image. */
export function fragmentSource(k: ProgramKey): string {
  const main = k.kind === 'colour' ? COLOUR_MAIN : DATA_MAIN;
  return [HEADER, defines(k), rayhitGlsl, SCENE_UNIFORMS, shadingGlsl(), TRACER, main].join('\n');
}
