// A whole reading of the page — every section scrolled into view (so every lazy part loads),
// every preset clicked, every code tab opened — logs no console error, throws nothing, asks no
// other origin for anything, and violates nothing in its Content-Security-Policy. The recorder
// itself is proven able to see a violation.
import { describe, expect, test } from 'vitest';
import { PRESETS } from '../src/state/presets';
import { allProblems, cspViolations, settle, useSession } from './harness';
import { showView } from './page';

const session = useSession();

describe('a full reading of the page', () => {
  test('has zero console errors, uncaught errors, foreign requests and CSP violations', async () => {
    const o = await session.open();
    const { page, problems } = o;
    try {
      const sections = await page.$$eval('main section[id]', (els) => els.map((e) => e.id));
      expect(sections.length).toBeGreaterThanOrEqual(9);
      for (const id of sections) {
        await page.locator(`#${id}`).scrollIntoViewIfNeeded();
        if (await page.locator(`#${id} .view3d`).count()) await showView(page, id as 'ray');
        await settle(page);
      }
      for (const p of PRESETS) {
        await page.locator(`#${p.section} button[data-preset="${p.id}"]`).click();
        await settle(page);
      }
      const tabs = page.locator('#code [role="tab"]');
      for (let i = 0; i < (await tabs.count()); i++) {
        await tabs.nth(i).click();
        await settle(page);
      }
      await page.waitForTimeout(1500); // let lazy chunks, workers and the oracle finish
      expect(await cspViolations(page)).toEqual([]);
      expect(allProblems(problems)).toEqual([]);
    } finally {
      await o.close();
    }
  });

  test('declares a CSP without unsafe-inline or unsafe-eval, and every asset is local', async () => {
    const o = await session.open();
    try {
      const csp = await o.page.$eval('meta[http-equiv="Content-Security-Policy"]', (m) =>
        m.getAttribute('content'),
      );
      expect(csp).toMatch(/default-src 'self'/);
      expect(csp).toMatch(/script-src 'self'(;|$)/);
      expect(csp).not.toMatch(/unsafe-inline|unsafe-eval|\*|https?:/);
      const urls = await o.page.evaluate(() =>
        performance.getEntriesByType('resource').map((e) => e.name),
      );
      expect(urls.length).toBeGreaterThan(0);
      expect(urls.filter((u) => !u.startsWith(`${session.server.origin}/`))).toEqual([]);
    } finally {
      await o.close();
    }
  });
});

describe('the recorder', () => {
  // (eval is not tried here: code run through the DevTools protocol is exempt from the page's
  // CSP, so it would prove nothing; the meta test above checks that unsafe-eval is absent.)
  test('sees an inline script, an inline style and a foreign fetch being refused', async () => {
    const o = await session.open();
    try {
      const outcome = await o.page.evaluate(async () => {
        const s = document.createElement('script');
        s.textContent = 'window.__inlineRan = true';
        document.body.appendChild(s);
        const d = document.createElement('div');
        d.setAttribute('style', 'color: red');
        document.body.appendChild(d);
        let fetched = false;
        try {
          await fetch('http://example.com/');
          fetched = true;
        } catch {
          /* refused, as it must be */
        }
        await new Promise((r) => setTimeout(r, 300));
        return {
          inlineRan: (window as unknown as { __inlineRan?: boolean }).__inlineRan === true,
          fetched,
        };
      });
      expect(outcome).toEqual({ inlineRan: false, fetched: false });
      const seen = await cspViolations(o.page);
      expect(seen.some((v) => v.startsWith('script-src'))).toBe(true);
      expect(seen.some((v) => v.startsWith('style-src'))).toBe(true);
      expect(seen.some((v) => v.startsWith('connect-src'))).toBe(true);
      expect(o.problems.cspViolations.length).toBeGreaterThanOrEqual(3);
    } finally {
      await o.close();
    }
  });
});
