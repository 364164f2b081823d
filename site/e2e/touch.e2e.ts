// A reader on a phone drags the ray's origin O in section 1's 3D view with a finger: a real
// touch sequence (touchStart, touchMoves, touchEnd through the DevTools protocol, as a
// touchscreen sends them) in a 390×844 mobile context. The scene, the O fields, the derivation
// and the link follow; the page does not scroll under the finger; nothing is logged as an error.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { CDPSession, Page } from 'playwright-core';
import { rayDerivation } from '../src/derivation/ray';
import type { Scene } from '../src/state/scene';
import { allProblems, type Opened, settle, useSession } from './harness';
import {
  derivationTex,
  duplicateFieldsAgree,
  field,
  handlePoint,
  sameScene,
  sceneFromFields,
  sceneFromUrl,
  showView,
  summary,
  waitForHashChange,
} from './page';

const session = useSession();

/** The pick radius of a touch in the 3D view is larger than the mouse's (Scene3D.svelte). */
const MOUSE_PICK_RADIUS = 16;
const TOUCH_PICK_RADIUS = 28;

/** A phone: 390×844 CSS pixels, touch, mobile viewport rules. */
let phone: Opened;

beforeAll(async () => {
  phone = await session.open({
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    isMobile: true,
  });
});

afterAll(async () => {
  await phone?.close();
});

type Point = { x: number; y: number };

/** One finger down at `from`, moved in `steps` even steps to `to`, then lifted. */
async function touchDrag(cdp: CDPSession, from: Point, to: Point, steps: number): Promise<void> {
  const at = (p: Point) => [{ x: p.x, y: p.y, id: 1, radiusX: 4, radiusY: 4, force: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(from) });
  for (let i = 1; i <= steps; i++) {
    const p = {
      x: from.x + ((to.x - from.x) * i) / steps,
      y: from.y + ((to.y - from.y) * i) / steps,
    };
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(p) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/** Where every shown handle of section 1's 3D view is drawn (page coordinates), by label. */
async function handlePoints(page: Page): Promise<Map<string, Point>> {
  const labels = await page
    .locator('#ray .scene3d .overlay .label-handle:not([hidden])')
    .allTextContents();
  const out = new Map<string, Point>();
  for (const label of new Set(labels)) out.set(label, await handlePoint(page, 'ray', label));
  return out;
}

/** A point `r` px from `p` in the direction farthest from every other handle. */
function offAside(p: Point, others: readonly Point[], r: number): Point {
  let best = { x: p.x + r, y: p.y };
  let bestGap = -Infinity;
  for (let k = 0; k < 16; k++) {
    const a = (k * Math.PI) / 8;
    const q = { x: p.x + r * Math.cos(a), y: p.y + r * Math.sin(a) };
    const gap = Math.min(...others.map((o) => Math.hypot(o.x - q.x, o.y - q.y)), Infinity);
    if (gap > bestGap) {
      best = q;
      bestGap = gap;
    }
  }
  return best;
}

/** The "your numbers" TeX of section 1's derivation for a scene. */
const rayTex = (scene: Scene): string[] => rayDerivation(scene).steps.map((s) => s.num);

describe('dragging a handle by touch on a phone', () => {
  test('a finger on O in the ray view moves O: the fields, the derivation and the link follow, the page stays put', async () => {
    const { page, context, problems } = phone;
    expect(await page.evaluate(() => navigator.maxTouchPoints)).toBeGreaterThan(0);
    await showView(page, 'ray');
    await settle(page);
    const before = { scene: await sceneFromFields(page), hash: (await sceneFromUrl(page)).hash };
    const texBefore = await derivationTex(page, 'ray');
    expect(texBefore).toEqual(rayTex(before.scene));
    const summaryBefore = await summary(page, 'ray');
    const shownBefore = await Promise.all(
      (['x', 'y', 'z'] as const).map((a) => field(page, `ray.origin.${a}`).inputValue()),
    );

    // The finger lands beside O, farther than a mouse would pick it and within a touch's reach.
    const handles = await handlePoints(page);
    const o = handles.get('O');
    if (!o) throw new Error(`no O handle in the ray view (labels: ${[...handles.keys()]})`);
    const others = [...handles].filter(([l]) => l !== 'O').map(([, p]) => p);
    const reach = (MOUSE_PICK_RADIUS + TOUCH_PICK_RADIUS) / 2;
    const start = offAside(o, others, reach);
    for (const q of others)
      expect(Math.hypot(q.x - start.x, q.y - start.y)).toBeGreaterThan(reach + 2);
    const view = await page.locator('#ray .scene3d .view').boundingBox();
    if (!view) throw new Error('the ray view has no box');
    const move = { x: -50, y: 40 };
    const end = { x: start.x + move.x, y: start.y + move.y };
    for (const p of [start, end]) {
      expect(p.x).toBeGreaterThan(view.x + 4);
      expect(p.x).toBeLessThan(view.x + view.width - 4);
      expect(p.y).toBeGreaterThan(view.y + 4);
      expect(p.y).toBeLessThan(view.y + view.height - 4);
    }

    // Watch for any scroll and for the kind of pointer the page saw.
    await page.evaluate(() => {
      const w = window as unknown as { __scrolls: number; __pointerTypes: string[] };
      w.__scrolls = 0;
      w.__pointerTypes = [];
      window.addEventListener('scroll', () => w.__scrolls++, { passive: true });
      window.addEventListener('pointerdown', (e) => w.__pointerTypes.push(e.pointerType), {
        capture: true,
      });
    });
    const scrollBefore = await page.evaluate(() => ({ x: scrollX, y: scrollY }));
    const cdp = await context.newCDPSession(page);
    try {
      await touchDrag(cdp, start, end, 12);
    } finally {
      await cdp.detach();
    }
    await settle(page);
    await settle(page);

    const seen = await page.evaluate(() => {
      const w = window as unknown as { __scrolls: number; __pointerTypes: string[] };
      return { scrolls: w.__scrolls, pointerTypes: w.__pointerTypes, x: scrollX, y: scrollY };
    });
    expect(seen.pointerTypes).toEqual(['touch']);
    expect({ x: seen.x, y: seen.y, scrolls: seen.scrolls }).toEqual({
      ...scrollBefore,
      scrolls: 0,
    });

    // O, and only O, changed; the fields show it, everywhere it is shown.
    const after = await sceneFromFields(page);
    expect(sameScene(after.ray.origin, before.scene.ray.origin)).toBe(false);
    expect(
      sameScene({ ...after, ray: { ...after.ray, origin: before.scene.ray.origin } }, before.scene),
    ).toBe(true);
    const shownAfter = await Promise.all(
      (['x', 'y', 'z'] as const).map((a) => field(page, `ray.origin.${a}`).inputValue()),
    );
    expect(shownAfter).not.toEqual(shownBefore);
    expect(await duplicateFieldsAgree(page)).toEqual([]);
    // The derivation is that of the new scene, and so is the summary.
    const texAfter = await derivationTex(page, 'ray');
    expect(texAfter).toEqual(rayTex(after));
    expect(texAfter.filter((line, i) => line !== texBefore[i]).length).toBeGreaterThan(0);
    expect(await summary(page, 'ray')).not.toBe(summaryBefore);
    // The handle followed the finger.
    const o2 = await handlePoint(page, 'ray', 'O');
    expect(Math.hypot(o2.x - (o.x + move.x), o2.y - (o.y + move.y))).toBeLessThan(6);
    // The link holds the new scene once the page's debounce has passed.
    const hash = await waitForHashChange(page, before.hash);
    const url = await sceneFromUrl(page);
    expect(hash).not.toBe(before.hash);
    expect(url.error).toBeNull();
    expect(sameScene(url.scene, after)).toBe(true);
    expect(allProblems(problems)).toEqual([]);
  });

  test('the same finger drag on the text beside it scrolls the page (so "stays put" can fail)', async () => {
    const { page, context, problems } = phone;
    const prose = page.locator('#ray .prose p').first();
    await prose.scrollIntoViewIfNeeded();
    await settle(page);
    const box = await prose.boundingBox();
    if (!box) throw new Error('section 1 has no prose');
    const before = await page.evaluate(() => scrollY);
    const from = { x: box.x + box.width / 2, y: Math.min(box.y + box.height / 2, 800) };
    const cdp = await context.newCDPSession(page);
    try {
      await touchDrag(cdp, from, { x: from.x, y: from.y - 200 }, 12);
    } finally {
      await cdp.detach();
    }
    await page.waitForFunction((b) => scrollY > b + 50, before, { timeout: 5_000 });
    expect(allProblems(problems)).toEqual([]);
  });
});
