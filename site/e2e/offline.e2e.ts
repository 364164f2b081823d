// "Works offline once loaded": after the page says it is ready for offline use
// (<html data-offline="ready">, set by site/src/lazy/offline.ts once everything it may still
// need is loaded), the network is cut and everything the page only loads on demand is used —
// every section, every file of every Code tab (highlighted), every preset and some cheat-sheet
// rows, and the preview's CPU fallback (a WebGL context lost for good starts its Worker). Not
// one request may fail, and nothing may be logged or thrown.
import { describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { PRESETS } from '../src/state/presets';
import { allProblems, settle, useSession } from './harness';
import { showView, type SectionId } from './page';
import { waitForPreview } from './preview-harness';

const session = useSession();

/** Waits until the page has loaded everything it may still need (its offline signal). */
async function waitForOfflineReady(page: Page): Promise<void> {
  await page.waitForFunction(
    () => document.documentElement.dataset.offline === 'ready',
    undefined,
    {
      timeout: 60_000,
      polling: 100,
    },
  );
}

/** Waits until the Code section shows `path`'s source, highlighted; returns its text. */
async function shownSource(page: Page, path: string): Promise<string> {
  await page.waitForFunction(
    (p) => {
      const pre = document.querySelector('#code pre');
      return (
        pre?.getAttribute('aria-label') === `Source of ${p}` &&
        !pre.classList.contains('waiting') &&
        pre.querySelector('.token') !== null
      );
    },
    path,
    { timeout: 20_000, polling: 50 },
  );
  return (await page.locator('#code pre').textContent()) ?? '';
}

/** Makes the preview's WebGL context lost for good, so its CPU fallback (a Worker) takes over. */
async function loseGpuForGood(page: Page): Promise<void> {
  await page.evaluate(() => {
    const canvas = document.querySelector('#pixels [data-probe="preview"] canvas.gl');
    const gl = canvas instanceof HTMLCanvasElement ? canvas.getContext('webgl2') : null;
    const ext = gl?.getExtension('WEBGL_lose_context');
    if (!ext) throw new Error('the preview has no WebGL2 context to lose');
    ext.loseContext();
  });
}

describe('once it is ready for offline use', () => {
  test('the page needs no network: no request fails, nothing is logged or thrown', async () => {
    const o = await session.open();
    const { context, page, problems } = o;
    const failed: { url: string; error: string }[] = [];
    // On the context, so a Worker's own script request is seen as well as the page's.
    context.on('requestfailed', (r) =>
      failed.push({ url: r.url(), error: r.failure()?.errorText ?? '?' }),
    );
    try {
      await waitForOfflineReady(page);
      expect(failed).toEqual([]);
      await context.setOffline(true);
      // Offline for real: a request the page did not make before fails now. (Its failure, and
      // the console line Chromium logs for it, are the test's own: dropped.)
      const logged = problems.consoleErrors.length;
      const probe = await page.evaluate(() =>
        fetch('/offline-probe').then(
          () => 'fetched',
          () => 'refused',
        ),
      );
      expect(probe).toBe('refused');
      await settle(page);
      expect(failed.splice(0).map((f) => new URL(f.url).pathname)).toEqual(['/offline-probe']);
      problems.consoleErrors.splice(logged);

      // Every section, and every 3D view drawn.
      const sections = await page.$$eval('main section[id]', (els) => els.map((e) => e.id));
      expect(sections.length).toBeGreaterThanOrEqual(9);
      for (const id of sections) {
        await page.locator(`#${id}`).scrollIntoViewIfNeeded();
        if (await page.locator(`#${id} .view3d`).count()) await showView(page, id as SectionId);
        await settle(page);
      }
      await expect(page.locator('main section.later').count()).resolves.toBe(0);

      // Every tab of the Code section, and every file of each: its source, highlighted.
      const tabs = page.locator('#code [role="tab"]');
      const tabCount = await tabs.count();
      expect(tabCount).toBeGreaterThanOrEqual(5);
      let files = 0;
      for (let i = 0; i < tabCount; i++) {
        await tabs.nth(i).click();
        const select = page.locator('#code-panel select');
        const paths =
          (await select.count()) > 0
            ? await select.locator('option').allTextContents()
            : [(await page.locator('#code-panel code.path').textContent()) ?? ''];
        for (const [j, path] of paths.entries()) {
          if (j > 0) await select.selectOption(String(j));
          const text = await shownSource(page, path.trim());
          expect(text.length, path).toBeGreaterThan(200);
          files++;
        }
      }
      expect(files).toBeGreaterThanOrEqual(10);

      // Every preset from its section's buttons, and a few rows of the cheat sheet.
      for (const p of PRESETS) {
        await page.locator(`#${p.section} button[data-preset="${p.id}"]`).click();
        await settle(page);
      }
      for (const id of ['sphere-tangent', 'plane-overflow', 'float64-false-miss']) {
        await page.locator(`#cheat a[data-cheat="${id}"]`).click();
        await settle(page);
      }

      // The preview's CPU fallback: on the GPU path until now, so its Worker is first started here.
      await waitForPreview(page, 'gpu');
      await loseGpuForGood(page);
      await waitForPreview(page, 'cpu', 0, 30_000);
      await expect
        .poll(() => page.locator('#pixels [data-testid="preview-notice"]').textContent(), {
          timeout: 30_000,
        })
        .toMatch(/CPU fallback \(the WebGL context was lost and not restored\).*\d+×\d+ px/);

      await page.waitForTimeout(1000); // anything still in flight fails now, not after the test
      expect(failed).toEqual([]);
      // Chromium's own warning for the context the test lost on purpose is the only one allowed.
      expect(allProblems(problems).filter((p) => !/context lost|CONTEXT_LOST/i.test(p))).toEqual(
        [],
      );
    } finally {
      await o.close();
    }
  });
});
