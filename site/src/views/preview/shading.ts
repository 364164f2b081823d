// Shading shared by the shader (as uniforms and the constants below) and the CPU fallback, so
// both paths draw the same picture: Lambert with an ambient term, a hard shadow, a 3D checker
// on the plane, a vertical sky gradient.

export type RGB = readonly [number, number, number];

export const SPHERE_ALBEDO: RGB = [0.78, 0.25, 0.19];
export const PLANE_LIGHT: RGB = [0.86, 0.86, 0.84];
export const PLANE_DARK: RGB = [0.6, 0.62, 0.66];
export const PLANE_MEAN: RGB = [
  (PLANE_LIGHT[0] + PLANE_DARK[0]) / 2,
  (PLANE_LIGHT[1] + PLANE_DARK[1]) / 2,
  (PLANE_LIGHT[2] + PLANE_DARK[2]) / 2,
];
export const SKY_HORIZON: RGB = [0.95, 0.96, 0.98];
export const SKY_ZENITH: RGB = [0.6, 0.73, 0.88];
export const AMBIENT = 0.22;

/** Primitive ids in the data image (GPU readback and CPU output alike). */
export const PRIM_NONE = 0;
export const PRIM_PLANE = 1;
export const PRIM_SPHERE = 2;

/**
 * The shadow ray's tMin: the rule the library's tests settle for secondary rays (see
 * packages/rayhit/test/metamorphic.test.ts), K·ulp(s)/|N·L| with K = 64, N the unit normal at
 * the hit point P, L the new ray's direction and s = |E| + |P| + (|C| + r for the sphere,
 * |P₀| for the plane), E the primary ray's origin — P = E + tD carries rounding of that size.
 * Here ulp is float32's (the shader's precision), and the CPU path uses the same value so
 * both paths shadow the same pixels. Scale free: no fixed 0.001.
 */
export const SPAWN_K = 64;

const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);

/** The float32 ulp of s > 0 (its exponent's unit in the last place), as the shader computes it. */
export function ulp32(s: number): number {
  f32[0] = s;
  u32[0] = (u32[0] as number) & 0x7f800000;
  return (f32[0] as number) * 2 ** -23;
}

export function spawnTMin(s: number, nDotL: number): number {
  return (SPAWN_K * ulp32(s)) / Math.abs(nDotL);
}

/** The plane's checker: parity of the unit cell the point is in. */
export function checker(x: number, y: number, z: number): boolean {
  return ((Math.floor(x) + Math.floor(y) + Math.floor(z)) & 1) === 0;
}

/**
 * How much of the checker to fade to its mean where a pixel covers a large part of a cell (a
 * cheap stand-in for filtering, so the far plane is grey, not moiré): 0 below 0.15 cells, 1
 * above 0.5. The footprint is t·‖Δx‖ (a pixel's size at depth t), stretched by 1/cos of the
 * angle between the view ray and the plane's normal (floored at 0.05).
 */
export function checkerFade(footprint: number, cosView: number): number {
  return Math.min(1, Math.max(0, (footprint / Math.max(cosView, 0.05) - 0.15) / 0.35));
}

/**
 * The plane's albedo at a point seen with the given pixel footprint and view angle, written
 * into `out` (the CPU renderer's per-band scratch: no allocation per pixel).
 */
export function planeAlbedoInto(
  out: Float64Array,
  x: number,
  y: number,
  z: number,
  footprint: number,
  cosView: number,
): void {
  const c = checker(x, y, z) ? PLANE_LIGHT : PLANE_DARK;
  const f = checkerFade(footprint, cosView);
  out[0] = c[0] + (PLANE_MEAN[0] - c[0]) * f;
  out[1] = c[1] + (PLANE_MEAN[1] - c[1]) * f;
  out[2] = c[2] + (PLANE_MEAN[2] - c[2]) * f;
}

/** Sky colour for a ray direction (not normalised), written into `out`. */
export function skyInto(out: Float64Array, dx: number, dy: number, dz: number): void {
  const s = 0.5 + (0.5 * dy) / Math.sqrt(dx * dx + dy * dy + dz * dz);
  out[0] = SKY_HORIZON[0] + (SKY_ZENITH[0] - SKY_HORIZON[0]) * s;
  out[1] = SKY_HORIZON[1] + (SKY_ZENITH[1] - SKY_HORIZON[1]) * s;
  out[2] = SKY_HORIZON[2] + (SKY_ZENITH[2] - SKY_HORIZON[2]) * s;
}

/** Sky colour for a ray direction, as a new triple. */
export function sky(dx: number, dy: number, dz: number): RGB {
  const out = new Float64Array(3);
  skyInto(out, dx, dy, dz);
  return [out[0] as number, out[1] as number, out[2] as number];
}

/** GLSL declarations of the same constants, prepended to the preview shader. */
export function shadingGlsl(): string {
  const v = (c: RGB): string => `vec3(${c.map((x) => x.toFixed(6)).join(', ')})`;
  return [
    `const vec3 SPHERE_ALBEDO = ${v(SPHERE_ALBEDO)};`,
    `const vec3 PLANE_LIGHT = ${v(PLANE_LIGHT)};`,
    `const vec3 PLANE_DARK = ${v(PLANE_DARK)};`,
    `const vec3 PLANE_MEAN = ${v(PLANE_MEAN)};`,
    `const vec3 SKY_HORIZON = ${v(SKY_HORIZON)};`,
    `const vec3 SKY_ZENITH = ${v(SKY_ZENITH)};`,
    `const float AMBIENT = ${AMBIENT.toFixed(6)};`,
    `const float SPAWN_K = ${SPAWN_K.toFixed(1)};`,
    `const int PRIM_NONE = ${PRIM_NONE};`,
    `const int PRIM_PLANE = ${PRIM_PLANE};`,
    `const int PRIM_SPHERE = ${PRIM_SPHERE};`,
  ].join('\n');
}
