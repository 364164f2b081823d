// The benchmark's rays and primitives, the same for every language: a 512×512 pinhole camera
// at (0, 0, −4) looking down +z with a 36° field of view at a unit sphere at the origin (about
// half the rays hit) and at the floor y = −1 (the lower half of the image hits it).

export const SIDE = 512;
export const CAMERA_Z = -4;
export const HALF_FOV_DEG = 18;
export const SPHERE = { center: { x: 0, y: 0, z: 0 }, radius: 1 };
export const PLANE = { point: { x: 0, y: -1, z: 0 }, normal: { x: 0, y: 1, z: 0 } };

/**
 * The rays as a structure of arrays of float64. Directions are (u, v, 1), not unit: rayhit
 * takes them as they are; three.js gets unit copies (see unitRays).
 * @returns {{ ox: Float64Array, oy: Float64Array, oz: Float64Array, dx: Float64Array, dy: Float64Array, dz: Float64Array }}
 */
export function cameraRays() {
  const n = SIDE * SIDE;
  const half = Math.tan((HALF_FOV_DEG * Math.PI) / 180);
  const soa = {
    ox: new Float64Array(n),
    oy: new Float64Array(n),
    oz: new Float64Array(n).fill(CAMERA_Z),
    dx: new Float64Array(n),
    dy: new Float64Array(n),
    dz: new Float64Array(n).fill(1),
  };
  for (let j = 0; j < SIDE; j++) {
    for (let i = 0; i < SIDE; i++) {
      soa.dx[j * SIDE + i] = (((i + 0.5) / SIDE) * 2 - 1) * half;
      soa.dy[j * SIDE + i] = (((j + 0.5) / SIDE) * 2 - 1) * half;
    }
  }
  return soa;
}

/**
 * The same rays with unit directions (three.js's Ray assumes |direction| = 1), computed once,
 * outside every timed loop.
 * @param {ReturnType<typeof cameraRays>} rays
 */
export function unitRays(rays) {
  const n = rays.ox.length;
  const out = {
    ox: rays.ox.slice(),
    oy: rays.oy.slice(),
    oz: rays.oz.slice(),
    dx: new Float64Array(n),
    dy: new Float64Array(n),
    dz: new Float64Array(n),
  };
  for (let i = 0; i < n; i++) {
    const len = Math.hypot(rays.dx[i] ?? 0, rays.dy[i] ?? 0, rays.dz[i] ?? 0);
    out.dx[i] = (rays.dx[i] ?? 0) / len;
    out.dy[i] = (rays.dy[i] ?? 0) / len;
    out.dz[i] = (rays.dz[i] ?? 0) / len;
  }
  return out;
}

/**
 * The rays as the bytes the C, Rust and Python benchmarks read: little-endian float64,
 * n values of ox, then oy, oz, dx, dy, dz.
 * @param {ReturnType<typeof cameraRays>} rays
 */
export function raysFileBytes(rays) {
  const n = rays.ox.length;
  const all = new Float64Array(6 * n);
  [rays.ox, rays.oy, rays.oz, rays.dx, rays.dy, rays.dz].forEach((a, k) => all.set(a, k * n));
  return new Uint8Array(all.buffer);
}
