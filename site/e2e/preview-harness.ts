// The preview's additions to the shared browser harness (harness.ts): reading a preview's or
// the precision pair's probe (a read-only handle kept on its DOM element).
import type { Page } from 'playwright-core';

/**
 * Waits until the n-th preview on the page has drawn an image on `path` ('gpu' | 'cpu'). The
 * page lays out a section only near the viewport (content-visibility) and the preview draws
 * only once it has a size, so the preview (or, before it exists, #pixels) is scrolled into
 * view first, as a reader would.
 */
export async function waitForPreview(
  page: Page,
  path: 'gpu' | 'cpu',
  index = 0,
  timeout = 60_000,
): Promise<void> {
  await page.evaluate((index) => {
    const el = document.querySelectorAll('[data-probe="preview"]')[index] ?? null;
    (el ?? document.querySelector('#pixels'))?.scrollIntoView({ block: 'center' });
  }, index);
  await page.waitForFunction(
    ({ path, index }) => {
      const el = document.querySelectorAll('[data-probe="preview"]')[index] as
        (HTMLElement & { rayhitProbe?: { path(): string; renders(): number } }) | undefined;
      return !!el?.rayhitProbe && el.rayhitProbe.path() === path && el.rayhitProbe.renders() > 0;
    },
    { path, index },
    { timeout, polling: 50 },
  );
}

/**
 * Waits until the precision pair has measured its first pair of images. Its section loads when
 * the reader comes near it, so the pair (or, before it exists, #precision) is scrolled into view
 * first, as a reader would.
 */
export async function waitForPair(page: Page, timeout = 60_000): Promise<void> {
  await page.evaluate(() => {
    const el = document.querySelector('[data-probe="precision-pair"]');
    (el ?? document.querySelector('#precision'))?.scrollIntoView({ block: 'center' });
  });
  await page.waitForFunction(
    () => {
      const el = document.querySelector('[data-probe="precision-pair"]') as
        (HTMLElement & { rayhitProbe?: { counts(): unknown } }) | null;
      return !!el?.rayhitProbe?.counts();
    },
    undefined,
    { timeout, polling: 50 },
  );
}

// tsx/esbuild name helpers leak into functions passed to page.evaluate; define a no-op.
export const NAME_SHIM = 'globalThis.__name = globalThis.__name || ((f) => f);';
