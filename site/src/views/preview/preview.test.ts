// The preview's pure parts: the camera's pixel → ray, the CPU renderer against the library
// called ray by ray, the shadow rule, and the precision pair's counting.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  intersectRayPlane,
  intersectRaySphere,
  intersectRayTransformedSphere,
  mat4Compose,
  sphereVariant,
} from 'rayhit';
import { DEFAULT_SCENE } from '../../state/scene';
import {
  cameraForScene,
  pixelAt,
  pixelBasis,
  rayThroughPixel,
  sphereFramingCamera,
} from './camera';
import { renderBand } from './cpu';
import { DEFAULT_OPTIONS, frameFor, LIGHT, planeCanShadow } from './frame';
import { countWrong, emulatedImage, pairScene, referenceImage, shaderRays } from './precision';
import { complementOf, sphereRegion } from './region';
import { PRIM_NONE, PRIM_PLANE, PRIM_SPHERE, spawnTMin, ulp32 } from './shading';

const DEFAULT_CAMERA = cameraForScene(DEFAULT_SCENE);
const seed = Number(process.env.FC_SEED ?? Date.now() % 2 ** 31);

/** A sphere and a plane in a 4-unit box, for the culling properties below. */
const coord = fc.double({ min: -4, max: 4, noNaN: true });
const sphereAndPlane = {
  center: fc.record({ x: coord, y: coord, z: coord }),
  radius: fc.double({ min: 0.05, max: 3, noNaN: true }),
  normal: fc
    .record({ x: coord, y: coord, z: coord })
    .filter((n) => Math.hypot(n.x, n.y, n.z) > 1e-3),
  point: fc.record({ x: coord, y: coord, z: coord }),
};

describe('camera: pixel → ray', () => {
  it('frames the sphere as the 3D views do, whatever the ray', () => {
    const c = DEFAULT_SCENE.sphere.center;
    expect(DEFAULT_CAMERA.target).toEqual(c);
    expect(DEFAULT_CAMERA.fovYDeg).toBe(40);
    const e = DEFAULT_CAMERA.eye;
    const v = { x: e.x - c.x, y: e.y - c.y, z: e.z - c.z };
    const k = Math.hypot(v.x, v.y, v.z) / Math.hypot(0.85, 0.55, 1.45);
    expect(v.x / k).toBeCloseTo(0.85, 12);
    expect(v.y / k).toBeCloseTo(0.55, 12);
    expect(v.z / k).toBeCloseTo(1.45, 12);
    const otherRay = {
      ...DEFAULT_SCENE,
      ray: { origin: { x: 9, y: 9, z: 9 }, direction: { x: 1, y: 0, z: 0 } },
    };
    expect(cameraForScene(otherRay)).toEqual(DEFAULT_CAMERA);
  });

  it('the centre of the image looks at the target, corners span the field of view', () => {
    const b = pixelBasis(DEFAULT_CAMERA, 64, 40);
    const centre = rayThroughPixel(b, 31.5, 19.5); // col + ½ = 32, row + ½ = 20: the exact centre
    const f = {
      x: DEFAULT_CAMERA.target.x - DEFAULT_CAMERA.eye.x,
      y: DEFAULT_CAMERA.target.y - DEFAULT_CAMERA.eye.y,
      z: DEFAULT_CAMERA.target.z - DEFAULT_CAMERA.eye.z,
    };
    const fl = Math.hypot(f.x, f.y, f.z);
    const d = centre.direction;
    expect(Math.hypot(d.x, d.y, d.z)).toBeCloseTo(1, 12); // forward component 1, no sideways part
    expect(d.x).toBeCloseTo(f.x / fl, 12);
    expect(d.y).toBeCloseTo(f.y / fl, 12);
    expect(d.z).toBeCloseTo(f.z / fl, 12);
    // The top edge (y = height) is half the vertical field of view above the axis.
    const top = rayThroughPixel(b, 31.5, 39.5).direction;
    const cos = (top.x * d.x + top.y * d.y + top.z * d.z) / Math.hypot(top.x, top.y, top.z);
    expect(Math.acos(cos)).toBeCloseTo((DEFAULT_CAMERA.fovYDeg / 2) * (Math.PI / 180), 12);
  });

  it('maps CSS positions to pixels in GL row order, clamped', () => {
    const b = pixelBasis(DEFAULT_CAMERA, 200, 100);
    expect(pixelAt(b, 0, 0, 400, 200)).toEqual({ col: 0, row: 99 });
    expect(pixelAt(b, 399.9, 199.9, 400, 200)).toEqual({ col: 199, row: 0 });
    expect(pixelAt(b, 201, 101, 400, 200)).toEqual({ col: 100, row: 49 });
    expect(pixelAt(b, -5, 500, 400, 200)).toEqual({ col: 0, row: 0 });
  });

  it('refuses a bad size or field of view with a RangeError naming it', () => {
    expect(() => pixelBasis(DEFAULT_CAMERA, 0, 10)).toThrow(/width 0/);
    expect(() => pixelBasis(DEFAULT_CAMERA, 10, 1.5)).toThrow(/height 1.5/);
    expect(() => pixelBasis({ ...DEFAULT_CAMERA, fovYDeg: 180 }, 10, 10)).toThrow(/fovYDeg/);
    expect(() => sphereFramingCamera(0.5)).toThrow(/distance/);
  });
});

describe('CPU renderer', () => {
  const W = 48;
  const H = 30;

  it('finds, for every pixel, the nearer of the library’s sphere and plane hits', () => {
    const basis = pixelBasis(DEFAULT_CAMERA, W, H);
    const { frame } = frameFor(DEFAULT_SCENE, basis, DEFAULT_OPTIONS);
    const band = renderBand(frame, 0, H, 1);
    const seen = new Set<number>();
    for (let row = 0; row < H; row++) {
      for (let col = 0; col < W; col++) {
        const ray = rayThroughPixel(basis, col, row);
        const s = intersectRaySphere(ray, DEFAULT_SCENE.sphere);
        const p = intersectRayPlane(ray, DEFAULT_SCENE.plane);
        const want =
          s.hit && (!p.hit || s.t <= p.t)
            ? { prim: PRIM_SPHERE, t: s.t }
            : p.hit
              ? { prim: PRIM_PLANE, t: p.t }
              : { prim: PRIM_NONE, t: 0 };
        const i = row * W + col;
        expect(band.prim[i]).toBe(want.prim);
        expect(band.t[i]).toBe(Math.fround(want.t));
        seen.add(want.prim);
      }
    }
    expect([...seen].sort()).toEqual([PRIM_NONE, PRIM_PLANE, PRIM_SPHERE]);
  });

  it('traces the ellipsoid as the library’s transformed sphere', () => {
    const basis = pixelBasis(DEFAULT_CAMERA, W, H);
    const { frame, error } = frameFor(DEFAULT_SCENE, basis, {
      ...DEFAULT_OPTIONS,
      shape: 'ellipsoid',
      showPlane: false,
    });
    expect(error).toBeNull();
    const band = renderBand(frame, 0, H, 1);
    const tr = DEFAULT_SCENE.transform;
    const m = mat4Compose(tr.translate, tr.rotate, tr.scale);
    const unit = { center: { x: 0, y: 0, z: 0 }, radius: 1 };
    let hits = 0;
    for (let row = 0; row < H; row++) {
      for (let col = 0; col < W; col++) {
        const h = intersectRayTransformedSphere(rayThroughPixel(basis, col, row), unit, m);
        const i = row * W + col;
        expect(band.prim[i]).toBe(h.hit ? PRIM_SPHERE : PRIM_NONE);
        if (h.hit) {
          hits++;
          expect(Math.abs((band.t[i] as number) - h.t)).toBeLessThanOrEqual(1e-6 * h.t);
        }
      }
    }
    expect(hits).toBeGreaterThan(0);
  });

  it('a coarse pass fills each 8×8 block with its lower-left sample', () => {
    const basis = pixelBasis(DEFAULT_CAMERA, W, H);
    const { frame } = frameFor(DEFAULT_SCENE, basis, DEFAULT_OPTIONS);
    const full = renderBand(frame, 0, H, 1);
    const coarse = renderBand(frame, 0, H, 8);
    for (let row = 0; row < H; row++) {
      for (let col = 0; col < W; col++) {
        const src = (row - (row % 8)) * W + (col - (col % 8));
        expect(coarse.prim[row * W + col]).toBe(full.prim[src]);
      }
    }
  });

  it('a singular matrix falls back to the sphere and says why', () => {
    const basis = pixelBasis(DEFAULT_CAMERA, 4, 4);
    const scene = {
      ...DEFAULT_SCENE,
      transform: { ...DEFAULT_SCENE.transform, scale: { x: 0, y: 1, z: 1 } },
    };
    const { frame, error } = frameFor(scene, basis, { ...DEFAULT_OPTIONS, shape: 'ellipsoid' });
    expect(frame.shape).toBe(0);
    expect(error).toMatch(/singular/);
  });

  it('refuses rows outside the image or a bad step', () => {
    const { frame } = frameFor(DEFAULT_SCENE, pixelBasis(DEFAULT_CAMERA, 4, 4), DEFAULT_OPTIONS);
    expect(() => renderBand(frame, 0, 5, 1)).toThrow(/rows \[0, 5\)/);
    expect(() => renderBand(frame, 0, 4, 0)).toThrow(/step 0/);
  });
});

describe('shadow rays start at the library’s secondary-ray tMin', () => {
  it('64 float32 ulps of the rounded sizes, over n·l', () => {
    expect(ulp32(1)).toBe(2 ** -23);
    expect(ulp32(1.999)).toBe(2 ** -23);
    expect(ulp32(2)).toBe(2 ** -22);
    expect(ulp32(1000)).toBe(2 ** (9 - 23));
    expect(spawnTMin(10, 0.5)).toBe((64 * 2 ** (3 - 23)) / 0.5);
  });
});

describe('shadow rays leave the plane out only where it cannot be hit', () => {
  const v = (x: number, y: number, z: number) => ({ x, y, z });
  const plane = { point: v(0, -0.5, 0), normal: v(0.25, 1, 0) };

  it('says which side of the plane the sphere is on, with the light', () => {
    expect(planeCanShadow(plane, DEFAULT_SCENE.sphere, LIGHT, false)).toBe(false);
    // Below the plane (the light is above it), cutting it, or with tMin = 0 or the textbook
    // formula: the plane stays in.
    expect(planeCanShadow(plane, { center: v(0, -3, 0), radius: 1 }, LIGHT, false)).toBe(true);
    expect(planeCanShadow(plane, { center: v(0, 0, 0), radius: 1 }, LIGHT, false)).toBe(true);
    expect(planeCanShadow(plane, DEFAULT_SCENE.sphere, LIGHT, true)).toBe(true);
    expect(planeCanShadow(plane, DEFAULT_SCENE.sphere, LIGHT, false, true)).toBe(true);
    // A light from below the plane: now the sphere below it is on the light's side.
    const under = { x: -LIGHT.x, y: -LIGHT.y, z: -LIGHT.z };
    expect(planeCanShadow(plane, { center: v(0, -3, 0), radius: 1 }, under, false)).toBe(false);
    expect(planeCanShadow(plane, DEFAULT_SCENE.sphere, under, false)).toBe(true);
    expect(
      frameFor(DEFAULT_SCENE, pixelBasis(DEFAULT_CAMERA, 4, 4), DEFAULT_OPTIONS).frame,
    ).toMatchObject({ shadowPlane: false, shadows: true });
  });

  it('where it is left out, no shadow ray of a seen point finds the plane (property)', () => {
    console.log(`plane shadow culling property: seed ${seed} (rerun with FC_SEED=${seed})`);
    let culled = 0;
    fc.assert(
      fc.property(
        fc.record({
          ...sphereAndPlane,
        }),
        ({ center, radius, normal, point }) => {
          const sphere = { center, radius };
          const pl = { point, normal };
          if (planeCanShadow(pl, sphere, LIGHT, false)) return;
          culled++;
          const scene = { ...DEFAULT_SCENE, sphere, plane: pl };
          const basis = pixelBasis(cameraForScene(scene), 40, 25);
          const eyeLen = Math.hypot(basis.eye.x, basis.eye.y, basis.eye.z);
          const planeScale = Math.hypot(point.x, point.y, point.z);
          for (let row = 0; row < 25; row++) {
            for (let col = 0; col < 40; col++) {
              const ray = rayThroughPixel(basis, col, row);
              const s = intersectRaySphere(ray, sphere);
              const p = intersectRayPlane(ray, pl);
              const h = s.hit && (!p.hit || s.t <= p.t) ? s : p;
              if (!h.hit) continue;
              const d = ray.direction;
              const at = {
                x: ray.origin.x + h.t * d.x,
                y: ray.origin.y + h.t * d.y,
                z: ray.origin.z + h.t * d.z,
              };
              const sign = h.frontFace ? 1 : -1;
              const nDotL =
                sign * (h.normal.x * LIGHT.x + h.normal.y * LIGHT.y + h.normal.z * LIGHT.z);
              if (!(nDotL > 0)) continue;
              // The sphere's points miss the plane even from tMin = 0; the plane's own points
              // from the spawn tMin the shader uses.
              const tMin =
                h === s ? 0 : spawnTMin(eyeLen + Math.hypot(at.x, at.y, at.z) + planeScale, nDotL);
              const shadow = intersectRayPlane({ origin: at, direction: LIGHT }, pl, { tMin });
              expect(shadow.hit, `pixel ${col},${row} of ${JSON.stringify(scene)}`).toBe(false);
            }
          }
        },
      ),
      { seed, numRuns: 400 },
    );
    // Some of the random scenes are culled (a few percent), so the loop above checked something.
    console.log(`plane shadow culling property: ${culled} of 400 scenes had the plane left out`);
    expect(culled).toBeGreaterThanOrEqual(5);
  });
});

describe('the sphere is left out only of pixels where it is neither seen nor casts a shadow', () => {
  it('the region and the rectangles around it cover every pixel exactly once', () => {
    const W = 37;
    const H = 23;
    for (const r of [
      { x0: 5, y0: 4, x1: 20, y1: 9 },
      { x0: 0, y0: 0, x1: W, y1: H },
      { x0: 0, y0: 3, x1: 10, y1: H },
      { x0: 3, y0: 3, x1: 3, y1: 9 },
    ]) {
      const count = new Uint8Array(W * H);
      const inside = r.x0 < r.x1 && r.y0 < r.y1 ? [r] : [];
      for (const q of [...inside, ...complementOf(r, W, H)]) {
        for (let y = q.y0; y < q.y1; y++)
          for (let x = q.x0; x < q.x1; x++) count[y * W + x] = (count[y * W + x] ?? 0) + 1;
      }
      expect([...new Set(count)], JSON.stringify(r)).toEqual([1]);
    }
  });

  it('outside the region no primary ray hits the sphere, no shadow ray on the plane does (property)', () => {
    console.log(`sphere region property: seed ${seed} (rerun with FC_SEED=${seed})`);
    let outside = 0;
    fc.assert(
      fc.property(
        fc.record({
          ...sphereAndPlane,
          // A camera of the scene's own, or one framed on the plane's point instead.
          framing: fc.boolean(),
          // Without the plane the region is the sphere's own bound alone.
          withPlane: fc.boolean(),
        }),
        ({ center, radius, normal, point, framing, withPlane }) => {
          const sphere = { center, radius };
          const pl = { point, normal };
          const scene = { ...DEFAULT_SCENE, sphere, plane: pl };
          const camera = cameraForScene(framing ? scene : { sphere: { center: point, radius: 2 } });
          const basis = pixelBasis(camera, 96, 60);
          const plane = withPlane ? pl : null;
          const r = sphereRegion({ basis, bound: sphere, plane, light: LIGHT, shadows: true });
          for (let row = 0; row < 60; row++) {
            for (let col = 0; col < 96; col++) {
              if (col >= r.x0 && col < r.x1 && row >= r.y0 && row < r.y1) continue;
              outside++;
              const ray = rayThroughPixel(basis, col, row);
              const where = `pixel ${col},${row} outside ${JSON.stringify(r)} of ${JSON.stringify(scene)}`;
              expect(intersectRaySphere(ray, sphere).hit, where).toBe(false);
              const p = plane ? intersectRayPlane(ray, plane) : null;
              if (!p?.hit) continue;
              const d = ray.direction;
              const at = {
                x: ray.origin.x + p.t * d.x,
                y: ray.origin.y + p.t * d.y,
                z: ray.origin.z + p.t * d.z,
              };
              expect(intersectRaySphere({ origin: at, direction: LIGHT }, sphere).hit, where).toBe(
                false,
              );
            }
          }
        },
      ),
      // No shrinking: a failing scene is printed as found (each run traces 5760 pixels).
      { seed, numRuns: 150, endOnFailure: true },
    );
    console.log(`sphere region property: ${outside} pixels outside the regions checked`);
    expect(outside).toBeGreaterThan(1000);
  });

  it('the CPU image is the same with the region as without it (whole image)', () => {
    const basis = pixelBasis(DEFAULT_CAMERA, 96, 60);
    const { frame } = frameFor(DEFAULT_SCENE, basis, DEFAULT_OPTIONS);
    const r = frame.sphereRegion;
    expect((r.x1 - r.x0) * (r.y1 - r.y0)).toBeLessThan(0.5 * 96 * 60);
    const whole = { ...frame, sphereRegion: { x0: 0, y0: 0, x1: 96, y1: 60 } };
    const a = renderBand(frame, 0, 60, 1);
    const b = renderBand(whole, 0, 60, 1);
    expect(a.shadowed.reduce((n, x) => n + x, 0)).toBeGreaterThan(0);
    expect(Array.from(a.shadowed)).toEqual(Array.from(b.shadowed));
    expect(Array.from(a.rgba)).toEqual(Array.from(b.rgba));
  });

  it('covers the ellipsoid by its bounding sphere, and is the whole image for the textbook formula', () => {
    const basis = pixelBasis(DEFAULT_CAMERA, 48, 30);
    const whole = { x0: 0, y0: 0, x1: 48, y1: 30 };
    const tb = frameFor(DEFAULT_SCENE, basis, { ...DEFAULT_OPTIONS, variant: 'textbook' });
    expect(tb.frame.sphereRegion).toEqual(whole);
    const opts = { ...DEFAULT_OPTIONS, shape: 'ellipsoid' as const };
    // From farther away, so that the region is less than half the image and is used.
    const far = cameraForScene({ sphere: { center: DEFAULT_SCENE.sphere.center, radius: 5 } });
    const { frame } = frameFor(DEFAULT_SCENE, pixelBasis(far, 48, 30), opts);
    const r = frame.sphereRegion;
    expect((r.x1 - r.x0) * (r.y1 - r.y0)).toBeLessThanOrEqual(0.5 * 48 * 30);
    const band = renderBand(frame, 0, 30, 1);
    let seen = 0;
    for (let row = 0; row < 30; row++) {
      for (let col = 0; col < 48; col++) {
        if (band.prim[row * 48 + col] !== PRIM_SPHERE) continue;
        seen++;
        expect(col >= r.x0 && col < r.x1 && row >= r.y0 && row < r.y1).toBe(true);
      }
    }
    expect(seen).toBeGreaterThan(0);
  });
});

describe('precision pair', () => {
  it('at 4096 radii: the library’s float32 textbook formula is mostly wrong, RTG not at all', () => {
    const scene = pairScene(4096);
    const rays = shaderRays(scene.basis);
    const ref = referenceImage(scene, rays);
    const tb = countWrong(emulatedImage(scene, rays, 'textbook'), ref);
    const rtg = countWrong(emulatedImage(scene, rays, 'rtg'), ref);
    console.log(
      `precision pair (library float32), 4096 radii: textbook ${tb.wrong}/${tb.total}, RTG ${rtg.wrong}/${rtg.total} wrong`,
    );
    expect(ref.hit.reduce((a, b) => a + b, 0)).toBe(tb.sphere);
    expect(tb.sphere).toBeGreaterThan(0.3 * tb.total);
    expect(tb.wrong / tb.total).toBeGreaterThanOrEqual(0.5);
    expect(rtg.wrong / rtg.total).toBeLessThanOrEqual(0.001);
  });

  it('its scene cannot tell min() of the roots from the smallest root in range (the GLSL rule)', () => {
    // The library's textbook variant takes min(t0, t1), the shader's the smallest root in
    // [tMin, tMax]; they differ only when t0 < tMin ≤ t1 (origin inside). From 1 radius out,
    // on every ray the shader casts, they give the same hit and t: the pair shows only Δ.
    let hits = 0;
    for (const distance of [1, 1.0000001, 10, 4096, 1e8]) {
      const scene = pairScene(distance);
      const rays = shaderRays(scene.basis);
      for (let i = 0; i < rays.ox.length; i++) {
        const r = sphereVariant(
          'textbook',
          'f32',
          {
            origin: { x: rays.ox[i] as number, y: rays.oy[i] as number, z: rays.oz[i] as number },
            direction: {
              x: rays.dx[i] as number,
              y: rays.dy[i] as number,
              z: rays.dz[i] as number,
            },
          },
          scene.sphere,
        );
        const inRange = (t: number): boolean => t >= 0 && t <= Infinity;
        const smallest = inRange(r.t0) ? r.t0 : inRange(r.t1) ? r.t1 : NaN;
        const hit = r.disc >= 0 && !Number.isNaN(smallest);
        if (hit !== r.hit || (hit && smallest !== r.t)) {
          throw new Error(
            `distance ${distance}, ray ${i}: min() ${r.hit}/${r.t}, smallest ${smallest}`,
          );
        }
        if (hit) hits++;
      }
    }
    expect(hits).toBeGreaterThan(0);
  });

  it('close up both formulas agree with float64', () => {
    const scene = pairScene(10);
    const rays = shaderRays(scene.basis);
    const ref = referenceImage(scene, rays);
    expect(countWrong(emulatedImage(scene, rays, 'textbook'), ref).wrong).toBe(0);
    expect(countWrong(emulatedImage(scene, rays, 'rtg'), ref).wrong).toBe(0);
  });

  it('the shader’s rays are the camera’s, rounded to float32 the way the shader forms them', () => {
    const scene = pairScene(4096);
    const rays = shaderRays(scene.basis);
    const i = 57 * scene.basis.width + 123;
    const exact = rayThroughPixel(scene.basis, 123, 57).direction;
    expect(Math.abs((rays.dx[i] as number) - exact.x)).toBeLessThanOrEqual(4 * 2 ** -24);
    expect(Math.abs((rays.dz[i] as number) - exact.z)).toBeLessThanOrEqual(4 * 2 ** -24);
    expect(Math.fround(rays.dy[i] as number)).toBe(rays.dy[i]);
  });
});
