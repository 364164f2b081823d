// A keyboard-only reader: Tab walks through every control of every section (and out of the
// 3D views, which use Tab for their handles) without getting stuck, every focused control shows
// where focus is, arrow keys step fields, and presets activate with Enter and Space.
import { afterAll, beforeEach, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { NUM_SPECS } from '../src/state/scene';
import { presetById } from '../src/state/presets';
import { allProblems, type Opened, settle, useSession } from './harness';
import { sameScene, sceneFromFields, showView } from './page';

const session = useSession();
let opened: Opened;

beforeEach(async () => {
  await opened?.close();
  opened = await session.open();
});

afterAll(async () => {
  await opened?.close();
});

const FOCUSABLE =
  'a[href], button:not([disabled]), input:not([disabled]), select:not([disabled]), textarea, [tabindex]:not([tabindex="-1"])';

/** Presses Tab until the focused element matches `selector`; returns the number of presses. */
async function tabTo(page: Page, selector: string, max = 600): Promise<number> {
  for (let i = 1; i <= max; i++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return i;
  }
  throw new Error(`Tab never reached ${selector} in ${max} presses`);
}

describe('a keyboard-only journey', () => {
  test('Tab reaches every control of every section and leaves the page at the end', async () => {
    const { page, problems } = opened;
    // Load every lazy view first, so its controls exist, then start from the top.
    for (const id of ['ray', 'plane', 'transform', 'sphere', 'geometric'] as const)
      await showView(page, id);
    await page.locator('#code').scrollIntoViewIfNeeded();
    await settle(page);
    await page.evaluate(() => {
      window.scrollTo(0, 0);
      (document.activeElement as HTMLElement | null)?.blur();
      const w = window as unknown as { __focused: Set<Element>; __noRing: string[] };
      w.__focused = new Set();
      w.__noRing = [];
      document.addEventListener(
        'focusin',
        (e) => {
          const el = e.target as HTMLElement;
          w.__focused.add(el);
          const cs = getComputedStyle(el);
          const ring =
            (cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) > 0) ||
            cs.boxShadow !== 'none';
          if (!ring)
            w.__noRing.push(
              `${el.tagName.toLowerCase()} ${el.getAttribute('aria-label') ?? el.textContent?.trim().slice(0, 40)}`,
            );
        },
        true,
      );
    });
    let presses = 0;
    let wrapped = false;
    for (; presses < 1500; presses++) {
      await page.keyboard.press('Tab');
      const atEnd = await page.evaluate(() => {
        const a = document.activeElement;
        const w = window as unknown as { __focused: Set<Element> };
        return (a === null || a === document.body) && w.__focused.size > 0;
      });
      if (atEnd) {
        wrapped = true;
        break;
      }
    }
    expect(wrapped).toBe(true);
    const report = await page.evaluate((sel) => {
      const w = window as unknown as { __focused: Set<Element>; __noRing: string[] };
      const visible = (el: Element) => {
        const r = el.getBoundingClientRect();
        const cs = getComputedStyle(el);
        return (
          r.width > 0 &&
          r.height > 0 &&
          cs.visibility !== 'hidden' &&
          !el.closest('[inert],[hidden]')
        );
      };
      // tabindex="-1" takes a control out of the Tab order on purpose (a roving-tabindex tab list).
      const all = [...document.querySelectorAll<HTMLElement>(sel)].filter(
        (el) => visible(el) && el.tabIndex >= 0,
      );
      const name = (el: Element) =>
        `#${el.closest('section[id]')?.id ?? el.closest('header,footer')?.tagName.toLowerCase() ?? '?'} ` +
        `${el.tagName.toLowerCase()} "${(el.getAttribute('aria-label') ?? el.textContent ?? '').trim().slice(0, 50)}"`;
      const sections = [...document.querySelectorAll('main section[id]')].map((s) => s.id);
      return {
        controls: all.length,
        missed: all.filter((el) => !w.__focused.has(el)).map(name),
        sectionsWithoutFocus: sections.filter(
          (id) => ![...w.__focused].some((el) => el.closest(`section#${id}`)),
        ),
        noRing: w.__noRing,
      };
    }, FOCUSABLE);
    expect(report.controls).toBeGreaterThan(50);
    expect(report.missed).toEqual([]);
    expect(report.sectionsWithoutFocus).toEqual([]);
    expect(report.noRing).toEqual([]);
    expect(allProblems(problems)).toEqual([]);
  });

  test('the skip link jumps to the first section', async () => {
    const { page } = opened;
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.textContent?.trim())).toMatch(/skip/i);
    await page.keyboard.press('Enter');
    await settle(page);
    expect(await page.evaluate(() => location.hash)).toBe('#ray');
    // The next Tab continues inside the first section, not back in the header.
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.closest('section')?.id)).toBe('ray');
  });

  test('arrow keys step a field reached with Tab, Shift for a tenth', async () => {
    const { page, problems } = opened;
    const before = await sceneFromFields(page);
    await tabTo(page, '#sphere input[aria-label="radius r"]');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Shift+ArrowUp');
    await settle(page);
    const after = await sceneFromFields(page);
    const step = NUM_SPECS['sphere.radius'].step;
    expect(after.sphere.radius).toBeCloseTo(before.sphere.radius + step + step / 10, 12);
    expect(sameScene({ ...after, sphere: before.sphere }, before)).toBe(true);
    expect(allProblems(problems)).toEqual([]);
  });

  test('presets activate with Enter and with Space', async () => {
    const { page, problems } = opened;
    for (const [id, key] of [
      ['sphere-miss', 'Enter'],
      ['sphere-inside', 'Space'],
      ['plane-parallel', 'Enter'],
    ] as const) {
      const preset = presetById(id);
      if (!preset) throw new Error(`no preset ${id}`);
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      await tabTo(page, `#${preset.section} button[data-preset="${id}"]`);
      await page.keyboard.press(key);
      await settle(page);
      await expect(
        page.locator(`button[data-preset="${id}"]`).getAttribute('aria-pressed'),
      ).resolves.toBe('true');
      expect(sameScene(await sceneFromFields(page), preset.scene)).toBe(true);
    }
    expect(allProblems(problems)).toEqual([]);
  });

  test('a cheat-sheet row activates with Enter and moves focus to its section', async () => {
    const { page, problems } = opened;
    const preset = presetById('sphere-tangent');
    if (!preset) throw new Error('no preset sphere-tangent');
    await page.locator('#cheat').scrollIntoViewIfNeeded();
    await page.locator('#cheat a[data-cheat]').first().focus();
    await tabTo(page, `#cheat a[data-cheat="${preset.id}"]`);
    await page.keyboard.press('Enter');
    await settle(page);
    expect(await page.evaluate(() => document.activeElement?.id)).toBe(`${preset.section}-title`);
    expect(sameScene(await sceneFromFields(page), preset.scene)).toBe(true);
    expect(allProblems(problems)).toEqual([]);
  });
});
