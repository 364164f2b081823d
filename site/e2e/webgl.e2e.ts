// Without WebGL the page still derives and computes everything, and says clearly where the 3D
// view would be; and when the GL context is lost, the view says so and comes back by itself.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { PRESETS } from '../src/state/presets';
import { allProblems, launchBrowser, openPage, settle, texErrors, useSession } from './harness';
import { pageMismatches } from './expected';
import { field, handlePoint, sceneFromFields, showView, summary, type SectionId } from './page';

const VIEWS: readonly SectionId[] = ['ray', 'plane', 'transform', 'sphere', 'geometric'];

const session = useSession();
let noWebglBrowser: Browser;

beforeAll(async () => {
  noWebglBrowser = await launchBrowser(['--disable-webgl', '--disable-webgl2']);
});

afterAll(async () => {
  await noWebglBrowser?.close();
});

/** Distinct colours in a screenshot of an element (decoded by the browser itself). */
async function distinctColours(page: Page, selector: string): Promise<number> {
  const png = await page.locator(selector).screenshot();
  return page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d')!;
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < d.length; i += 4) seen.add((d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!);
    return seen.size;
  }, png.toString('base64'));
}

describe.each([
  ['the --disable-webgl browser flag', 'flag'],
  ['getContext returning null', 'script'],
] as const)('without WebGL (%s)', (_how, how) => {
  test('derivations, numbers and plots work, and each 3D view is a clear notice', async () => {
    const o = await openPage(how === 'flag' ? noWebglBrowser : session.browser, session.server, {
      webgl: how === 'flag' ? true : false,
      ready: false,
    });
    const { page, problems } = o;
    try {
      const gl = await page.evaluate(() => {
        const c = document.createElement('canvas');
        return { webgl2: c.getContext('webgl2') !== null, webgl: c.getContext('webgl') !== null };
      });
      expect(gl).toEqual({ webgl2: false, webgl: false });
      for (const id of VIEWS) {
        await showView(page, id, { webgl: false });
        const notice = (await page.locator(`#${id} .scene3d .notice`).first().textContent()) ?? '';
        expect(notice).toMatch(/WebGL/);
        expect(notice).toMatch(/derivation/i);
        await expect(page.locator(`#${id} .scene3d canvas`).count()).resolves.toBe(0);
        expect(await page.locator(`#${id} .steps .katex`).count()).toBeGreaterThan(0);
      }
      expect(await texErrors(page)).toEqual([]);
      await expect(page.locator('#sphere svg').count()).resolves.toBeGreaterThan(0);
      expect(await pageMismatches(page, await sceneFromFields(page), false)).toEqual([]);
      for (const id of ['sphere-inside', 'plane-parallel', 'transform-ellipsoid']) {
        const p = PRESETS.find((x) => x.id === id)!;
        await page.locator(`#${p.section} button[data-preset="${p.id}"]`).click();
        await settle(page);
        expect(await pageMismatches(page, p.scene, false)).toEqual([]);
      }
      // The fields still drive everything.
      const before = await summary(page, 'sphere');
      await field(page, 'sphere.radius').fill('2.5');
      await settle(page);
      expect(await summary(page, 'sphere')).not.toBe(before);
      expect(await pageMismatches(page, await sceneFromFields(page), false)).toEqual([]);
      expect(allProblems(problems)).toEqual([]);
    } finally {
      await o.close();
    }
  });
});

describe('WebGL context loss', () => {
  test('the sphere view shows a notice while lost, then draws the current scene again', async () => {
    const o = await session.open();
    const { page, problems } = o;
    try {
      await showView(page, 'sphere');
      const canvas = '#sphere .scene3d canvas';
      expect(await distinctColours(page, canvas)).toBeGreaterThan(20);
      const rBefore = await handlePoint(page, 'sphere', 'r');
      const lost = await page.evaluate((sel) => {
        const c = document.querySelector(sel) as HTMLCanvasElement;
        const gl = (c.getContext('webgl2') ??
          c.getContext('webgl')) as WebGLRenderingContext | null;
        const ext = gl?.getExtension('WEBGL_lose_context') ?? null;
        if (!ext) return false;
        (window as unknown as { __lose: WEBGL_lose_context }).__lose = ext;
        ext.loseContext();
        return true;
      }, canvas);
      expect(lost).toBe(true);
      const notice = page.locator('#sphere .scene3d .view .notice');
      await notice.waitFor({ state: 'visible' });
      expect((await notice.textContent()) ?? '').toMatch(/lost/i);
      // While lost the numbers keep working.
      const s0 = await summary(page, 'sphere');
      await field(page, 'sphere.radius').fill('1.5');
      await settle(page);
      expect(await summary(page, 'sphere')).not.toBe(s0);
      await page.evaluate(() =>
        (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext(),
      );
      await notice.waitFor({ state: 'detached' });
      // Drawn again, with the radius changed while the context was gone.
      await page.waitForFunction(
        ({ x, y }) => {
          const span = [
            ...document.querySelectorAll<HTMLElement>('#sphere .overlay .label-handle'),
          ].find((s) => s.textContent === 'r');
          const m = span && /translate\(([-\d.]+)px, ([-\d.]+)px\)/.exec(span.style.transform);
          const r = document.querySelector('#sphere .overlay')!.getBoundingClientRect();
          return !!m && Math.hypot(r.left + Number(m[1]) - x, r.top + Number(m[2]) - y) > 3;
        },
        rBefore,
        { timeout: 20_000 },
      );
      expect(await distinctColours(page, canvas)).toBeGreaterThan(20);
      // And it keeps following the scene.
      const rRestored = await handlePoint(page, 'sphere', 'r');
      await field(page, 'sphere.radius').fill('2');
      await settle(page);
      await settle(page);
      const rAfter = await handlePoint(page, 'sphere', 'r');
      expect(Math.hypot(rAfter.x - rRestored.x, rAfter.y - rRestored.y)).toBeGreaterThan(3);
      expect(allProblems(problems)).toEqual([]);
    } finally {
      await o.close();
    }
  });
});
