// The first screen first: the introduction and section 1 come with the first chunk and three.js;
// sections 2–9 are fetched only once that screen is drawn, then mounted top to bottom. A reader
// must never see the difference: a link to a section lands on it with its content, the header's
// links keep the scene, and nothing in view moves while the sections above it arrive.
import { describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { DEFAULT_SCENE } from '../src/state/scene';
import { allProblems, useSession, waitForReady } from './harness';
import { field, sameScene, sceneFromFields, waitForHashChange } from './page';

const session = useSession();

const LATER = ['plane', 'transform', 'sphere', 'geometric', 'precision', 'pixels', 'code', 'cheat'];
const CHUNK =
  /\/assets\/(PlaneSection|TransformSection|SphereSection|GeometricSection|PrecisionSection|Pixels|CodeSection|CheatSheet)-[\w-]+\.js$/;

/** Top of an element in CSS px from the viewport's top. */
async function topOf(page: Page, selector: string): Promise<number> {
  return page.evaluate(
    (sel) => document.querySelector(sel)?.getBoundingClientRect().top ?? NaN,
    selector,
  );
}

/** Where the browser's jump to a fragment puts a section: its scroll-margin below the top. */
async function margin(page: Page, id: string): Promise<number> {
  return page.evaluate((i) => {
    const el = document.getElementById(i);
    return el ? parseFloat(getComputedStyle(el).scrollMarginTop) : NaN;
  }, id);
}

// Marks the frame where the first screen is up (as bench/page.mjs does), before any page script.
const FIRST_SCREEN = `(() => {
  window.__firstScreen = null;
  const look = () => {
    if (document.querySelector('#ray .steps .katex') &&
        document.querySelector('#ray .scene3d .overlay .label-handle'))
      window.__firstScreen = performance.now();
    else requestAnimationFrame(look);
  };
  requestAnimationFrame(look);
})();`;

describe('the first screen', () => {
  test('is drawn before any later section is fetched; then every section loads unscrolled', async () => {
    const o = await session.open({ ready: false });
    try {
      // A second navigation, so the init script runs before the page's own scripts.
      await o.context.addInitScript(FIRST_SCREEN);
      await o.page.goto(`${session.server.url}?first`, { waitUntil: 'load' });
      await waitForReady(o.page);
      const r = await o.page.evaluate(() => ({
        first: (window as unknown as { __firstScreen: number | null }).__firstScreen,
        js: performance
          .getEntriesByType('resource')
          .map((e) => ({ name: e.name, start: e.startTime })),
        scrollY,
      }));
      expect(r.first).not.toBeNull();
      const later = r.js.filter((e) => CHUNK.test(e.name));
      // Every later section's own chunk was fetched, and none before the first screen.
      expect(later.length).toBe(LATER.length);
      expect(later.filter((e) => e.start < (r.first ?? 0)).map((e) => e.name)).toEqual([]);
      expect(r.scrollY).toBe(0);
      await expect(o.page.locator('main section.later').count()).resolves.toBe(0);
      expect(allProblems(o.problems)).toEqual([]);
    } finally {
      await o.close();
    }
  });
});

describe('a link to a section', () => {
  test.each(['sphere', 'precision', 'cheat'])(
    '#%s opened in a fresh page lands on it, with its content and the default scene',
    async (id) => {
      const o = await session.open({ hash: id });
      try {
        await expect(o.page.locator(`#${id}.later`).count()).resolves.toBe(0);
        const top = await topOf(o.page, `#${id}`);
        const want = await margin(o.page, id);
        const max = await o.page.evaluate(
          () => document.documentElement.scrollHeight - innerHeight,
        );
        const y = await o.page.evaluate(() => scrollY);
        // At the top below the header (scroll-margin), unless the page ends first (the last one).
        if (y < max - 1) expect(Math.abs(top - want)).toBeLessThanOrEqual(2);
        else expect(top).toBeGreaterThanOrEqual(want - 2);
        await expect(o.page.locator('.intro .notice').count()).resolves.toBe(0);
        expect(sameScene(await sceneFromFields(o.page), DEFAULT_SCENE)).toBe(true);
        expect(allProblems(o.problems)).toEqual([]);
      } finally {
        await o.close();
      }
    },
  );

  test('in the header keeps the edited scene and scrolls to the section', async () => {
    const o = await session.open();
    try {
      await field(o.page, 'sphere.radius').fill('2.5');
      await waitForHashChange(o.page, '');
      const edited = await sceneFromFields(o.page);
      expect(edited.sphere.radius).toBe(2.5);
      await o.page.locator('header nav a[href="#transform"]').click();
      await o.page.waitForFunction(() => location.hash === '#transform');
      await o.page.waitForTimeout(300);
      expect(sameScene(await sceneFromFields(o.page), edited)).toBe(true);
      await expect(o.page.locator('.intro .notice').count()).resolves.toBe(0);
      const want = await margin(o.page, 'transform');
      expect(Math.abs((await topOf(o.page, '#transform')) - want)).toBeLessThanOrEqual(2);
      expect(allProblems(o.problems)).toEqual([]);
    } finally {
      await o.close();
    }
  });
});

describe('scrolling before the later sections have arrived', () => {
  test('the heading in view does not move while the sections above it mount', async () => {
    const o = await session.open({ ready: false });
    try {
      await o.page.goto(`${session.server.url}?scroll`, { waitUntil: 'commit' });
      await o.page.waitForSelector('#sphere-title');
      const y = await o.page.evaluate(() => {
        const h = document.getElementById('sphere-title');
        return h ? h.getBoundingClientRect().top + scrollY - 300 : NaN;
      });
      await o.page.mouse.wheel(0, y);
      await o.page.waitForFunction((want) => Math.abs(scrollY - want) < 2, y);
      const seen = new Set<number>();
      const pending = () => o.page.locator('main section.later').count();
      for (let i = 0; i < 200 && ((await pending()) > 0 || seen.size === 0); i++) {
        seen.add(Math.round(await topOf(o.page, '#sphere-title')));
        await o.page.waitForTimeout(25);
      }
      seen.add(Math.round(await topOf(o.page, '#sphere-title')));
      await expect(pending()).resolves.toBe(0);
      // Scroll anchoring and the reserved heights keep it within a pixel or two.
      expect(Math.max(...seen) - Math.min(...seen)).toBeLessThanOrEqual(2);
      await waitForReady(o.page);
      expect(allProblems(o.problems)).toEqual([]);
    } finally {
      await o.close();
    }
  });
});
