// Every preset, loaded with one click (in its section and from the cheat sheet): the page then
// holds exactly the preset's scene, in its fields and its link, and every case label, t and
// reason it shows equals the library's answer for that scene.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { PRESETS, presetById } from '../src/state/presets';
import { precisionScene } from '../src/state/precision';
import { decodeScene, encodeScene } from '../src/state/url';
import { allProblems, type Opened, settle, useSession, waitForReady } from './harness';
import {
  libraryCase,
  pageMismatches,
  planeMismatches,
  precisionMismatches,
  sphereMismatches,
  transformMismatches,
} from './expected';
import {
  derivationCases,
  sameScene,
  sceneFromFields,
  sceneFromUrl,
  duplicateFieldsAgree,
  waitForHashChange,
} from './page';

const session = useSession();
let opened: Opened;

beforeAll(async () => {
  opened = await session.open();
});

afterAll(async () => {
  await opened?.close();
});

describe('the default scene', () => {
  test('shows the library result in every section', async () => {
    const { page } = opened;
    const fields = await sceneFromFields(page);
    const url = await sceneFromUrl(page);
    expect(url.error).toBeNull();
    expect(sameScene(fields, url.scene)).toBe(true);
    expect(await pageMismatches(page, fields)).toEqual([]);
  });
});

describe('each preset button', () => {
  test.each(PRESETS.map((p) => [p.id, p] as const))(
    '%s shows the library result',
    async (_id, preset) => {
      const { page, problems } = opened;
      const before = await page.evaluate(() => location.hash);
      const button = page.locator(`#${preset.section} button[data-preset="${preset.id}"]`);
      await expect(button.count()).resolves.toBe(1);
      await button.click();
      await settle(page);
      await expect(button.getAttribute('aria-pressed')).resolves.toBe('true');
      // The fields hold the preset's scene, every copy of a field agrees, and so does the link.
      expect(sameScene(await sceneFromFields(page), preset.scene)).toBe(true);
      expect(await duplicateFieldsAgree(page)).toEqual([]);
      if (!sameScene((await sceneFromUrl(page)).scene, preset.scene))
        await waitForHashChange(page, before);
      const url = await sceneFromUrl(page);
      expect(url.error).toBeNull();
      expect(sameScene(url.scene, preset.scene)).toBe(true);
      expect(await pageMismatches(page, preset.scene)).toEqual([]);
      expect(allProblems(problems)).toEqual([]);
    },
  );
});

/** Waits until a page opened with D = 0 has typeset every derivation and says why section 6 is empty. */
async function waitForZeroDirection(page: Page): Promise<void> {
  await page.waitForFunction(
    () =>
      ['ray', 'plane', 'transform', 'sphere', 'geometric'].every((id) =>
        document.querySelector(`#${id} .steps .katex`),
      ) &&
      (document.querySelector('#precision p.summary')?.textContent ?? '').includes(
        'The direction is zero',
      ),
    undefined,
    { timeout: 60_000 },
  );
  await settle(page);
}

describe('the cheat sheet', () => {
  test('has one row per preset, and each row loads its scene and moves focus to its section', async () => {
    const { page, problems } = opened;
    const ids = await page
      .locator('#cheat a[data-cheat]')
      .evaluateAll((els) => els.map((e) => e.getAttribute('data-cheat')));
    expect(ids).toEqual(PRESETS.map((p) => p.id));
    // A plain click stays on this document: no navigation, no hashchange (so no second load).
    await page.evaluate(() => {
      const w = window as unknown as { __sameDocument: boolean; __hashchanges: number };
      w.__sameDocument = true;
      w.__hashchanges = 0;
      window.addEventListener('hashchange', () => w.__hashchanges++);
    });
    for (const preset of PRESETS) {
      const link = page.locator(`#cheat a[data-cheat="${preset.id}"]`);
      const href = await link.evaluate((a) => (a as HTMLAnchorElement).href);
      await link.click();
      await settle(page);
      expect(await page.evaluate(() => document.activeElement?.id)).toBe(`${preset.section}-title`);
      expect(sameScene(await sceneFromFields(page), preset.scene)).toBe(true);
      const reason = await page
        .locator(`#cheat tr:has(a[data-cheat="${preset.id}"]) td code`)
        .textContent();
      const mismatches = await pageMismatches(page, preset.scene);
      expect({ id: preset.id, mismatches }).toEqual({ id: preset.id, mismatches: [] });
      // The reason in the row is a claim about the preset's primitive; the library decides it.
      expect({ id: preset.id, reason }).toEqual({ id: preset.id, reason: libraryCase(preset) });
      await expect(page.locator('#cheat tr.current a').getAttribute('data-cheat')).resolves.toBe(
        preset.id,
      );
      await expect(link.getAttribute('aria-current')).resolves.toBe('true');
      // The address bar ends up holding the link the row points to (after the page's debounce).
      await page.waitForFunction((h) => location.href === h, href, { timeout: 10_000 });
    }
    await expect(page.locator('#cheat a[aria-current]').count()).resolves.toBe(1);
    await expect(page.locator('.intro .notice').count()).resolves.toBe(0);
    expect(
      await page.evaluate(() => {
        const w = window as unknown as { __sameDocument?: boolean; __hashchanges?: number };
        return { same: w.__sameDocument, hashchanges: w.__hashchanges };
      }),
    ).toEqual({ same: true, hashchanges: 0 });
    expect(allProblems(problems)).toEqual([]);
  });

  test("each row links to this page with exactly its preset's scene in the hash", async () => {
    const { page } = opened;
    const links = await page
      .locator('#cheat a[data-cheat]')
      .evaluateAll((els) =>
        els.map((a) => ({ id: a.getAttribute('data-cheat'), href: (a as HTMLAnchorElement).href })),
      );
    expect(links.map((l) => l.id)).toEqual(PRESETS.map((p) => p.id));
    for (const [i, preset] of PRESETS.entries()) {
      const url = new URL(links[i]!.href);
      expect(`${url.origin}${url.pathname}${url.search}`).toBe(session.server.url);
      const d = decodeScene(url.hash);
      expect({ id: preset.id, error: d.error }).toEqual({ id: preset.id, error: null });
      expect({ id: preset.id, same: sameScene(d.scene, preset.scene) }).toEqual({
        id: preset.id,
        same: true,
      });
      // The same text the page writes to the address bar for that scene.
      expect(url.hash).toBe(encodeScene(preset.scene) ? `#${encodeScene(preset.scene)}` : '');
    }
  });

  test.each(PRESETS.map((p) => [p.id, p] as const))(
    "%s: its row's link, opened in a fresh context, shows that scene and case",
    async (_id, preset) => {
      const href = await opened.page
        .locator(`#cheat a[data-cheat="${preset.id}"]`)
        .evaluate((a) => (a as HTMLAnchorElement).href);
      // With D = 0 the precision table is rightly empty, which the harness's "ready" waits for
      // in vain: such a page counts as up once every derivation is typeset and section 6 says so.
      const measurable = precisionScene(preset.scene) !== null;
      const fresh = await session.open({ hash: new URL(href).hash, ready: measurable });
      try {
        const { page, problems } = fresh;
        if (!measurable) await waitForZeroDirection(page);
        expect(page.url()).toBe(href);
        await expect(page.locator('.intro .notice').count()).resolves.toBe(0);
        expect(sameScene(await sceneFromFields(page), preset.scene)).toBe(true);
        expect(sameScene((await sceneFromUrl(page)).scene, preset.scene)).toBe(true);
        // The case its row names, shown in its own section: the derivation's case labels (the
        // matrix section has two, plane then ellipsoid), and every result there is the library's.
        const want = libraryCase(preset);
        if (preset.section === 'precision') {
          expect(await precisionMismatches(page, preset.scene)).toEqual([]);
        } else {
          const cases = await derivationCases(page, preset.section);
          const shown =
            preset.primitive === 'transformed-plane'
              ? cases.slice(0, 1)
              : preset.primitive === 'transformed-sphere'
                ? cases.slice(1, 2)
                : cases;
          expect({ id: preset.id, shown }).toEqual({
            id: preset.id,
            shown: shown.length > 0 ? shown.map(() => want) : [want],
          });
          const mismatches =
            preset.section === 'plane'
              ? planeMismatches
              : preset.section === 'transform'
                ? transformMismatches
                : sphereMismatches;
          expect(await mismatches(page, preset.scene)).toEqual([]);
        }
        expect(allProblems(problems)).toEqual([]);
      } finally {
        await fresh.close();
      }
    },
  );

  test('a Ctrl-click leaves this page as it is and opens the link in a new tab', async () => {
    const { page, context, problems } = opened;
    const preset = PRESETS.find((p) => encodeScene(p.scene) !== '' && p.id !== 'plane-hit');
    if (!preset) throw new Error('no preset with a hash');
    await page.locator('#cheat a[data-cheat="plane-hit"]').click();
    await page.waitForFunction(() => location.hash === '', undefined, { timeout: 10_000 });
    const link = page.locator(`#cheat a[data-cheat="${preset.id}"]`);
    const href = await link.evaluate((a) => (a as HTMLAnchorElement).href);
    const [tab] = await Promise.all([
      context.waitForEvent('page'),
      link.click({ modifiers: ['ControlOrMeta'] }),
    ]);
    const tabErrors: string[] = [];
    tab.on('pageerror', (e) => tabErrors.push(e.message));
    tab.on('console', (m) => {
      if (m.type() === 'error') tabErrors.push(m.text());
    });
    await tab.waitForLoadState('load');
    await waitForReady(tab);
    expect(tab.url()).toBe(href);
    expect(sameScene(await sceneFromFields(tab), preset.scene)).toBe(true);
    await expect(tab.locator('.intro .notice').count()).resolves.toBe(0);
    await tab.close();
    // This page kept its scene and its link.
    await settle(page);
    expect(sameScene(await sceneFromFields(page), presetById('plane-hit')!.scene)).toBe(true);
    expect(await page.evaluate(() => location.hash)).toBe('');
    expect([...allProblems(problems), ...tabErrors]).toEqual([]);
  });
});
