// The ray-traced preview and the precision pair in Chromium (WebGL2 on SwiftShader), on the
// built page: the GPU image agrees with the CPU fallback's, a picked pixel's ray is the
// camera's and its shader depth is the library's t, the precision pair measures what the text
// claims, context loss and a browser without WebGL2 are survived. Thresholds, and why:
//  - GPU vs CPU: ≥ 99.5% of pixels with the same primitive id (0 sky, 1 plane, 2 sphere); the
//    two differ only where a float32 and a float64 ray straddle an edge.
//  - depth: |t_shader − t_library| ≤ 64 float32 ulps of the scene's scale, 64·2⁻²⁴·(‖E‖∞ +
//    t‖D‖∞)/‖D‖∞ — the shader forms D in float32 and runs float32 kernels.
//  - shadows, GPU vs CPU: ≥ 99.9% the same with the spawn tMin rule (float32 vs float64 rays
//    leave the same surfaces); with tMin = 0 the plane's shadowed share grows by > 5 points.
//  - precision pair at 4096 radii: textbook ≥ 50% of pixels wrong, RTG ≤ 0.1% (measured: 94%
//    and 0%).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { AxeBuilder } from '@axe-core/playwright';
import type { Browser, Page } from 'playwright-core';
import {
  intersectRayPlane,
  intersectRaySphere,
  intersectRayTransformedSphere,
  mat4Compose,
} from 'rayhit';
import {
  allProblems,
  launchBrowser,
  openPage,
  settle,
  startServer,
  type Opened,
  type Server,
} from './harness';
import { waitForPair, waitForPreview, NAME_SHIM } from './preview-harness';
import { decodeScene, encodeScene } from '../src/state/url';
import { applySet, DEFAULT_SCENE, type Scene } from '../src/state/scene';

let browser: Browser;
let site: Server;
const opened: Opened[] = [];

const PREVIEW = '#pixels [data-probe="preview"]';

async function open(opts: Parameters<typeof openPage>[2] = {}, server = site): Promise<Opened> {
  const o = await openPage(browser, server, { ...opts, ready: false });
  await o.page.evaluate(NAME_SHIM);
  opened.push(o);
  return o;
}

function sceneWith(changes: [string, unknown][]): Scene {
  let s: Scene = DEFAULT_SCENE;
  for (const [path, value] of changes) {
    const r = applySet(s, path, value);
    if (!r.ok) throw new Error(r.error);
    s = r.scene;
  }
  return s;
}

interface Agreement {
  n: number;
  samePrim: number;
  sameShadow: number;
  gpuPath: string;
  width: number;
  height: number;
}

/** Reads the GPU data image and renders the same frame on the CPU (2 workers), compares. */
async function gpuVsCpu(page: Page): Promise<Agreement> {
  return page.evaluate(async (sel) => {
    type P = {
      readData(): Promise<{
        prim: Uint8Array;
        shadowed: Uint8Array;
        path: string;
        width: number;
        height: number;
      }>;
      renderCpu(n: number): Promise<{ image: { prim: Uint8Array; shadowed: Uint8Array } }>;
    };
    const p = (document.querySelector(sel) as unknown as { rayhitProbe: P }).rayhitProbe;
    const g = await p.readData();
    const c = await p.renderCpu(2);
    let samePrim = 0;
    let sameShadow = 0;
    for (let i = 0; i < g.prim.length; i++) {
      if (g.prim[i] === c.image.prim[i]) samePrim++;
      if (g.shadowed[i] === c.image.shadowed[i]) sameShadow++;
    }
    return {
      n: g.prim.length,
      samePrim,
      sameShadow,
      gpuPath: g.path,
      width: g.width,
      height: g.height,
    };
  }, PREVIEW);
}

beforeAll(async () => {
  browser = await launchBrowser();
  site = await startServer();
});

afterAll(async () => {
  for (const o of opened) await o.close().catch(() => {});
  await site?.close();
  await browser?.close();
});

describe('the preview on the GPU agrees with the CPU fallback', () => {
  it('for the default scene: ≥ 99.5% of pixels have the same primitive', async () => {
    const { page, problems } = await open();
    await waitForPreview(page, 'gpu');
    const a = await gpuVsCpu(page);
    console.log(
      `default scene ${a.width}×${a.height}: ${a.samePrim}/${a.n} same primitive, ${a.sameShadow}/${a.n} same shadow`,
    );
    expect(a.gpuPath).toBe('gpu');
    expect(a.samePrim / a.n).toBeGreaterThanOrEqual(0.995);
    // With the spawn rule the float32 shadows are the float64 ones: no acne on the GPU.
    expect(a.sameShadow / a.n).toBeGreaterThanOrEqual(0.999);
    expect(allProblems(problems)).toEqual([]);
  });

  it('for the ellipsoid under M and for a moved scene', async () => {
    const moved = sceneWith([
      ['sphere.center', { x: -1, y: 0.8, z: 1.5 }],
      ['sphere.radius', 1.3],
      ['plane.normal', { x: -0.2, y: 1, z: 0.3 }],
    ]);
    const { page, problems } = await open({ hash: encodeScene(moved) });
    await waitForPreview(page, 'gpu');
    const a = await gpuVsCpu(page);
    console.log(`moved scene: ${a.samePrim}/${a.n} same primitive`);
    expect(a.samePrim / a.n).toBeGreaterThanOrEqual(0.995);
    const before = await page.evaluate(
      (sel) =>
        (
          document.querySelector(sel) as unknown as { rayhitProbe: { renders(): number } }
        ).rayhitProbe.renders(),
      PREVIEW,
    );
    await page.locator('#pixels').getByLabel('the ellipsoid: unit sphere under M').check();
    await page.waitForFunction(
      ({ sel, before }) =>
        (
          document.querySelector(sel) as unknown as { rayhitProbe: { renders(): number } }
        ).rayhitProbe.renders() > before,
      { sel: PREVIEW, before },
    );
    const e = await gpuVsCpu(page);
    console.log(`ellipsoid: ${e.samePrim}/${e.n} same primitive`);
    expect(e.samePrim / e.n).toBeGreaterThanOrEqual(0.995);
    expect(allProblems(problems)).toEqual([]);
  });
});

describe('pixel → ray', () => {
  it('a clicked or keyboard-picked pixel becomes the scene ray, the camera ray, at the shader depth', async () => {
    // Tall enough that the whole image fits below the sticky header: a click's focus then
    // scrolls nothing, so the pixel under the pointer stays the pixel clicked.
    const { page, problems } = await open({ viewport: { width: 1280, height: 1100 } });
    await waitForPreview(page, 'gpu');
    const frame = page.locator(`${PREVIEW}`);
    await frame.evaluate((el) => el.scrollIntoView({ block: 'center' }));
    // Sphere, near plane, far plane, then a sky pixel found in the shader's own data image.
    const sky = await page.evaluate(async (sel) => {
      type P = { readData(): Promise<{ prim: Uint8Array; width: number; height: number }> };
      const d = await (
        document.querySelector(sel) as unknown as { rayhitProbe: P }
      ).rayhitProbe.readData();
      const at = (c: number, r: number): number => d.prim[r * d.width + c] as number;
      for (let r = d.height - 4; r >= 3; r--) {
        for (let c = d.width - 4; c >= 3; c--) {
          let clear = true;
          for (let k = -3; k <= 3 && clear; k++) clear = at(c + k, r) === 0 && at(c, r + k) === 0;
          if (clear) return { fx: (c + 0.5) / d.width, fy: (d.height - 1 - r + 0.5) / d.height };
        }
      }
      return null;
    }, PREVIEW);
    if (!sky) throw new Error('the default view shows no sky');
    const spots: [number, number][] = [
      [0.5, 0.45],
      [0.2, 0.85],
      [0.7, 0.6],
      [sky.fx, sky.fy],
    ];
    const kinds = new Set<number>();
    for (const [fx, fy] of spots) {
      // Read the box at each click: a new ray re-typesets the sections above, which may shift
      // the preview by a fraction of a pixel after the click.
      const box = await frame.boundingBox();
      if (!box) throw new Error('no preview box');
      // Whole CSS pixels: Chromium's mouse events carry integer client coordinates.
      const x = Math.round(box.x + fx * box.width);
      const y = Math.round(box.y + fy * box.height);
      await page.mouse.click(x, y);
      await checkPicked(page, { x: x - box.x, y: y - box.y, w: box.width, h: box.height }, kinds);
    }
    // Keyboard: from the last pick, arrows move 4 CSS px (Shift: 24) at DPR 1, clamped to the
    // image, and Enter picks.
    const last = await pickedNow(page);
    const size = await page.evaluate(
      (sel) =>
        (
          document.querySelector(sel) as unknown as {
            rayhitProbe: { size(): { width: number; height: number } };
          }
        ).rayhitProbe.size(),
      PREVIEW,
    );
    const keys: [string, number, number][] = [
      ['ArrowRight', 4, 0],
      ['ArrowRight', 4, 0],
      ['ArrowRight', 4, 0],
      ['ArrowUp', 0, 4],
      ['ArrowUp', 0, 4],
      ['ArrowLeft', -4, 0],
      ['ArrowLeft', -4, 0],
      ['ArrowDown', 0, -4],
      ...Array.from({ length: 20 }, (): [string, number, number] => ['Shift+ArrowLeft', -24, 0]),
      ...Array.from({ length: 10 }, (): [string, number, number] => ['Shift+ArrowDown', 0, -24]),
    ];
    let col = last.col;
    let row = last.row;
    await frame.focus();
    for (const [key, dc, dr] of keys) {
      await page.keyboard.press(key);
      col = Math.min(size.width - 1, Math.max(0, col + dc));
      row = Math.min(size.height - 1, Math.max(0, row + dr));
    }
    await page.keyboard.press('Enter');
    const k = await pickedNow(page);
    expect(k).toEqual({ ...k, col, row });
    await checkPicked(page, null, kinds);
    expect([...kinds].sort()).toEqual([0, 1, 2]);
    // The ellipsoid (the unit sphere under M): the shader's depth is the library's t for the
    // transformed sphere.
    await page.locator('#pixels').getByLabel('the ellipsoid: unit sphere under M').check();
    await settle(page);
    const ekinds = new Set<number>();
    for (const [fx, fy] of [
      [0.5, 0.5],
      [0.35, 0.55],
      [0.5, 0.9],
    ] as const) {
      const box = await frame.boundingBox();
      if (!box) throw new Error('no preview box');
      const x = Math.round(box.x + fx * box.width);
      const y = Math.round(box.y + fy * box.height);
      await page.mouse.click(x, y);
      await checkPicked(
        page,
        { x: x - box.x, y: y - box.y, w: box.width, h: box.height },
        ekinds,
        true,
      );
    }
    expect(ekinds.has(2)).toBe(true);
    expect(allProblems(problems)).toEqual([]);
  });
});

async function pickedNow(page: Page): Promise<{ col: number; row: number }> {
  const p = await page.evaluate(
    (sel) =>
      (
        document.querySelector(sel) as unknown as {
          rayhitProbe: { picked(): { col: number; row: number } | null };
        }
      ).rayhitProbe.picked(),
    PREVIEW,
  );
  if (!p) throw new Error('nothing picked');
  return p;
}

/** After a pick: the URL's scene ray is the probe's camera ray for that pixel, bit for bit,
 * the marker sits on it, and the shader's depth there is the library's t. */
async function checkPicked(
  page: Page,
  at: { x: number; y: number; w: number; h: number } | null,
  kinds: Set<number>,
  ellipsoid = false,
): Promise<void> {
  const info = await page.evaluate(async (sel) => {
    type R = {
      origin: { x: number; y: number; z: number };
      direction: { x: number; y: number; z: number };
    };
    type P = {
      picked(): { col: number; row: number; ray: R } | null;
      pixelRay(c: number, r: number): R;
      size(): { width: number; height: number; cssWidth: number; cssHeight: number };
      readData(): Promise<{ t: Float32Array; prim: Uint8Array; width: number }>;
    };
    const el = document.querySelector(sel) as unknown as HTMLElement & { rayhitProbe: P };
    const p = el.rayhitProbe;
    const picked = p.picked();
    if (!picked) throw new Error('no pick');
    const data = await p.readData();
    const i = picked.row * data.width + picked.col;
    const marker = el.querySelector('.marker') as HTMLElement | null;
    const mbox = marker?.getBoundingClientRect();
    const fbox = el.getBoundingClientRect();
    // The URL is written 150 ms after the last change.
    await new Promise((r) => setTimeout(r, 400));
    return {
      picked,
      camera: p.pixelRay(picked.col, picked.row),
      size: p.size(),
      t: data.t[i] as number,
      prim: data.prim[i] as number,
      hash: location.hash,
      marker: mbox
        ? { x: mbox.x + mbox.width / 2 - fbox.x, y: mbox.y + mbox.height / 2 - fbox.y }
        : null,
    };
  }, PREVIEW);
  const scene = decodeScene(info.hash).scene;
  expect(scene.ray).toEqual(info.camera);
  expect(info.picked.ray).toEqual(info.camera);
  if (at) {
    // The click's pixel, by the camera's own rule (floor of the CSS position scaled to pixels).
    expect(info.picked.col).toBe(Math.floor((at.x / at.w) * info.size.width));
    expect(info.picked.row).toBe(
      info.size.height - 1 - Math.floor((at.y / at.h) * info.size.height),
    );
    expect(info.marker).not.toBeNull();
    expect(Math.abs(info.marker!.x - at.x)).toBeLessThanOrEqual(1.5);
    expect(Math.abs(info.marker!.y - at.y)).toBeLessThanOrEqual(1.5);
  }
  const tr = scene.transform;
  const s = ellipsoid
    ? intersectRayTransformedSphere(
        scene.ray,
        { center: { x: 0, y: 0, z: 0 }, radius: 1 },
        mat4Compose(tr.translate, tr.rotate, tr.scale),
      )
    : intersectRaySphere(scene.ray, scene.sphere);
  const pl = intersectRayPlane(scene.ray, scene.plane);
  const lib =
    s.hit && (!pl.hit || s.t <= pl.t)
      ? { prim: 2, t: s.t }
      : pl.hit
        ? { prim: 1, t: pl.t }
        : { prim: 0, t: 0 };
  const d = scene.ray.direction;
  const o = scene.ray.origin;
  const dMax = Math.max(Math.abs(d.x), Math.abs(d.y), Math.abs(d.z));
  const oMax = Math.max(Math.abs(o.x), Math.abs(o.y), Math.abs(o.z));
  const tol = (64 * 2 ** -24 * (oMax + lib.t * dMax)) / dMax;
  console.log(
    `pixel (${info.picked.col}, ${info.picked.row}): primitive ${info.prim} (library ${lib.prim}), t shader ${info.t} library ${lib.t}, |Δt| ${Math.abs(info.t - lib.t).toExponential(2)} ≤ ${tol.toExponential(2)}`,
  );
  expect(info.prim).toBe(lib.prim);
  expect(Math.abs(info.t - lib.t)).toBeLessThanOrEqual(tol);
  kinds.add(lib.prim);
}

describe('the precision pair', () => {
  it('at 4096 radii the textbook image is mostly wrong and the RTG image is not', async () => {
    const { page, problems } = await open({});
    await waitForPair(page);
    const c = await pairAt(page, 4096);
    const tb = c.textbook.wrong / c.textbook.total;
    const rtg = c.rtg.wrong / c.rtg.total;
    console.log(
      `4096 radii: textbook ${(100 * tb).toFixed(2)}% wrong, RTG ${(100 * rtg).toFixed(3)}% wrong (${c.rtg.total} px)`,
    );
    expect(tb).toBeGreaterThanOrEqual(0.5);
    expect(rtg).toBeLessThanOrEqual(0.001);
    // Close up, both are right; the slider reaches both ends.
    const near = await pairAt(page, 10);
    expect(near.textbook.wrong).toBe(0);
    expect(near.rtg.wrong).toBe(0);
    const slider = page.locator('#pair-distance');
    await slider.focus();
    await page.keyboard.press('End');
    await expect
      .poll(() =>
        page.locator('[data-kind="precision-pair"] label[for="pair-distance"]').textContent(),
      )
      .toContain('1.00·10^8');
    // One distance: the pair's slider moves the section's field (and its table) and the URL.
    await expect
      .poll(() => page.locator('#precision input[aria-label="distance in radii"]').inputValue())
      .toBe('100000000');
    await expect.poll(() => new URL(page.url()).hash).toContain('pd=100000000');
    await page.keyboard.press('Home');
    await expect
      .poll(() =>
        page.locator('[data-kind="precision-pair"] label[for="pair-distance"]').textContent(),
      )
      .toContain('1.00 radii');
    expect(allProblems(problems)).toEqual([]);
  });

  it('the GPU images equal the library’s float32 emulation pixel for pixel', async () => {
    const gpu = await open({});
    const cpu = await open({ webgl: false });
    await waitForPair(gpu.page);
    await waitForPair(cpu.page);
    expect(await gpu.page.locator('[data-kind="precision-pair"]').getAttribute('data-path')).toBe(
      'gpu',
    );
    expect(await cpu.page.locator('[data-kind="precision-pair"]').getAttribute('data-path')).toBe(
      'cpu',
    );
    for (const d of [100, 4096, 1e6]) {
      const g = await pairAt(gpu.page, d);
      const c = await pairAt(cpu.page, d);
      console.log(
        `${d} radii: textbook ${g.textbook.wrong} vs ${c.textbook.wrong} wrong, RTG ${g.rtg.wrong} vs ${c.rtg.wrong}`,
      );
      expect(g.textbook).toEqual(c.textbook);
      expect(g.rtg).toEqual(c.rtg);
    }
    expect(allProblems(gpu.problems)).toEqual([]);
    expect(allProblems(cpu.problems)).toEqual([]);
  });
});

interface PairCount {
  wrong: number;
  total: number;
  sphere: number;
  hits: string;
}

async function pairAt(
  page: Page,
  distance: number,
): Promise<{ textbook: PairCount; rtg: PairCount }> {
  return page.evaluate(async (d) => {
    type P = {
      renders(): number;
      setDistance(d: number): void;
      counts(): { distance: number; textbook: PairCount; rtg: PairCount } | null;
    };
    type PairCount = { wrong: number; total: number; sphere: number; hits: string };
    const p = (
      document.querySelector('[data-probe="precision-pair"]') as unknown as { rayhitProbe: P }
    ).rayhitProbe;
    const r0 = p.renders();
    const already = p.counts()?.distance === d;
    p.setDistance(d);
    const start = performance.now();
    while (p.counts()?.distance !== d || (!already && p.renders() === r0)) {
      if (performance.now() - start > 20_000) throw new Error(`the pair did not redraw at ${d}`);
      await new Promise((r) => setTimeout(r, 20));
    }
    const c = p.counts()!;
    return { textbook: c.textbook, rtg: c.rtg };
  }, distance);
}

describe('context loss and no WebGL2', () => {
  it('lose → restore gives the same image; lost for good gives the CPU image', async () => {
    const { page, problems } = await open();
    await waitForPreview(page, 'gpu');
    const before = await dataDigest(page);
    const during = await page.evaluate(async (sel) => {
      const el = document.querySelector(sel) as unknown as HTMLElement & {
        rayhitProbe: { path(): string; renders(): number };
      };
      const gl = (el.querySelector('canvas.gl') as HTMLCanvasElement).getContext('webgl2')!;
      const ext = gl.getExtension('WEBGL_lose_context')!;
      const r0 = el.rayhitProbe.renders();
      ext.loseContext();
      await new Promise((r) => setTimeout(r, 200));
      const lostPath = el.rayhitProbe.path();
      const lostNotice = document.querySelector(
        '#pixels [data-testid="preview-notice"]',
      )!.textContent;
      ext.restoreContext();
      const start = performance.now();
      while (el.rayhitProbe.path() !== 'gpu' || el.rayhitProbe.renders() === r0) {
        if (performance.now() - start > 10_000) throw new Error('not restored');
        await new Promise((r) => setTimeout(r, 20));
      }
      (window as unknown as { __ext: unknown }).__ext = ext;
      return { lostPath, lostNotice };
    }, PREVIEW);
    expect(during.lostPath).toBe('gpu-lost');
    expect(during.lostNotice).toMatch(/lost/);
    const after = await dataDigest(page);
    expect(after).toEqual(before);

    // Lost and never restored: the CPU path takes over after its wait, and draws the same scene.
    await page.evaluate(() =>
      (window as unknown as { __ext: { loseContext(): void } }).__ext.loseContext(),
    );
    await waitForPreview(page, 'cpu', 0, 20_000);
    await expect
      .poll(() => page.locator('#pixels [data-testid="preview-notice"]').textContent(), {
        timeout: 30_000,
      })
      .toMatch(/CPU fallback \(the WebGL context was lost and not restored\).*\d+×\d+ px/);
    const cpu = await dataDigest(page);
    expect(cpu.path).toBe('cpu');
    expect(cpu.width).toBe(before.width);
    const same = samePrims(before.prim, cpu.prim);
    console.log(`after loss, CPU vs GPU: ${same}/${before.prim.length} same primitive`);
    expect(same / before.prim.length).toBeGreaterThanOrEqual(0.995);
    // The page itself reports nothing but Chromium's own lost-context warning.
    expect(allProblems(problems).filter((p) => !/context lost|CONTEXT_LOST/i.test(p))).toEqual([]);
  });

  it('without WebGL2 the CPU path draws the image, coarse pass first, with a notice', async () => {
    const gpuPage = await open();
    await waitForPreview(gpuPage.page, 'gpu');
    const gpu = await dataDigest(gpuPage.page);
    const { page, problems } = await open({ webgl: false });
    await waitForPreview(page, 'cpu');
    const cpu = await dataDigest(page);
    const passes = await page.evaluate(
      (sel) =>
        (
          document.querySelector(sel) as unknown as { rayhitProbe: { cpuPasses(): string[] } }
        ).rayhitProbe.cpuPasses(),
      PREVIEW,
    );
    expect(passes[0]).toBe('coarse');
    expect(passes).toContain('full');
    await expect
      .poll(() => page.locator('#pixels [data-testid="preview-notice"]').textContent())
      .toMatch(/CPU fallback \(WebGL2 is not available in this browser\)/);
    expect(cpu.width).toBe(gpu.width);
    const same = samePrims(gpu.prim, cpu.prim);
    console.log(`no WebGL2, CPU vs GPU page: ${same}/${gpu.prim.length} same primitive`);
    expect(same / gpu.prim.length).toBeGreaterThanOrEqual(0.995);
    expect(allProblems(problems)).toEqual([]);
  });
});

function samePrims(a: number[], b: number[]): number {
  let n = 0;
  for (let i = 0; i < a.length; i++) if (a[i] === b[i]) n++;
  return n;
}

async function dataDigest(
  page: Page,
): Promise<{ path: string; width: number; height: number; prim: number[]; tHash: string }> {
  return page.evaluate(async (sel) => {
    type P = {
      readData(): Promise<{
        path: string;
        width: number;
        height: number;
        prim: Uint8Array;
        t: Float32Array;
      }>;
    };
    const d = await (
      document.querySelector(sel) as unknown as { rayhitProbe: P }
    ).rayhitProbe.readData();
    const bytes = new Uint8Array(d.t.buffer, d.t.byteOffset, d.t.byteLength);
    let h = 0x811c9dc5;
    for (let i = 0; i < bytes.length; i++) h = Math.imul(h ^ (bytes[i] as number), 0x01000193);
    return {
      path: d.path,
      width: d.width,
      height: d.height,
      prim: Array.from(d.prim),
      tHash: (h >>> 0).toString(16),
    };
  }, PREVIEW);
}

describe('rendering on demand, DPR and layout', () => {
  it('draws only when the image changes (not for a new ray); the naive shadow toggle shows acne', async () => {
    const { page, problems } = await open();
    await waitForPreview(page, 'gpu');
    const count = (): Promise<number> =>
      page.evaluate(
        (sel) =>
          (
            document.querySelector(sel) as unknown as { rayhitProbe: { renders(): number } }
          ).rayhitProbe.renders(),
        PREVIEW,
      );
    const shadowed = (): Promise<number> =>
      page.evaluate(async (sel) => {
        const d = await (
          document.querySelector(sel) as unknown as {
            rayhitProbe: { readData(): Promise<{ prim: Uint8Array; shadowed: Uint8Array }> };
          }
        ).rayhitProbe.readData();
        let n = 0;
        for (let i = 0; i < d.prim.length; i++) if (d.prim[i] === 1 && d.shadowed[i] === 1) n++;
        return n / d.prim.length;
      }, PREVIEW);
    await settle(page);
    const idle0 = await count();
    await page.waitForTimeout(700);
    expect(await count()).toBe(idle0);
    // Picking a pixel changes the ray, which the image does not show: no new frame.
    const box = (await page.locator(PREVIEW).boundingBox())!;
    await page.mouse.click(Math.round(box.x + box.width / 2), Math.round(box.y + box.height / 2));
    await page.waitForTimeout(400);
    await settle(page);
    expect(await count()).toBe(idle0);
    const clean = await shadowed();
    await page.locator('#pixels').getByLabel('naive shadow rays (tMin = 0)').check();
    await expect.poll(count).toBeGreaterThan(idle0);
    const acne = await shadowed();
    console.log(
      `plane pixels in shadow: ${(100 * clean).toFixed(2)}% with the offset rule, ${(100 * acne).toFixed(2)}% with tMin = 0`,
    );
    // The offset rule leaves the true shadow; tMin = 0 adds self-shadowing speckle on top.
    expect(acne).toBeGreaterThan(clean + 0.05);
    expect(allProblems(problems)).toEqual([]);
  });

  it('renders at the device pixel ratio (capped at 2) and follows the layout', async () => {
    for (const dpr of [2, 3]) {
      // 700 px wide: the image stays under the preview's pixel budget, so only maxDpr caps it.
      const context = await browser.newContext({
        viewport: { width: 700, height: 800 },
        deviceScaleFactor: dpr,
      });
      const page = await context.newPage();
      await page.goto(site.url);
      await page.evaluate(NAME_SHIM);
      await waitForPreview(page, 'gpu');
      const s = await page.evaluate(
        (sel) =>
          (
            document.querySelector(sel) as unknown as {
              rayhitProbe: { size(): { width: number; cssWidth: number; dpr: number } };
            }
          ).rayhitProbe.size(),
        PREVIEW,
      );
      expect(s.dpr).toBe(Math.min(2, dpr));
      expect(s.width).toBe(Math.round(s.cssWidth * Math.min(2, dpr)));
      await page.setViewportSize({ width: 420, height: 800 });
      await expect
        .poll(() =>
          page.evaluate(
            (sel) =>
              (
                document.querySelector(sel) as unknown as {
                  rayhitProbe: { size(): { width: number } };
                }
              ).rayhitProbe.size().width,
            PREVIEW,
          ),
        )
        .toBeLessThan(s.width);
      await context.close();
    }
  });
});

describe('as a reader sees it', () => {
  it('at 390×844 and 1440×900: no console errors, CSP or axe violations (screenshots in test-results/)', async () => {
    for (const viewport of [
      { width: 390, height: 844 },
      { width: 1440, height: 900 },
    ]) {
      const { page, problems } = await open({ viewport });
      await waitForPreview(page, 'gpu');
      await page.locator('#pixels').scrollIntoViewIfNeeded();
      await settle(page);
      await page
        .locator('#pixels')
        .screenshot({ path: `test-results/preview-${viewport.width}.png` });
      await waitForPair(page);
      await page
        .locator('[data-kind="precision-pair"]')
        .screenshot({ path: `test-results/precision-pair-${viewport.width}.png` });
      const axe = await new AxeBuilder({ page }).include('#pixels').analyze();
      expect(
        axe.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
      ).toEqual([]);
      const axePair = await new AxeBuilder({ page })
        .include('[data-kind="precision-pair"]')
        .analyze();
      expect(axePair.violations.map((v) => v.id)).toEqual([]);
      expect(allProblems(problems)).toEqual([]);
    }
    for (const o of opened)
      expect(allProblems(o.problems).filter((p) => !/context lost|CONTEXT_LOST/i.test(p))).toEqual(
        [],
      );
  });
});
