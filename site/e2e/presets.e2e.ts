// Every preset, loaded with one click (in its section and from the cheat sheet): the page then
// holds exactly the preset's scene, in its fields and its link, and every case label, t and
// reason it shows equals the library's answer for that scene.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { PRESETS } from '../src/state/presets';
import { allProblems, type Opened, settle, useSession } from './harness';
import { libraryCase, pageMismatches } from './expected';
import {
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

describe('the cheat sheet', () => {
  test('has one row per preset, and each row loads its scene and moves focus to its section', async () => {
    const { page, problems } = opened;
    const ids = await page
      .locator('#cheat button[data-cheat]')
      .evaluateAll((els) => els.map((e) => e.getAttribute('data-cheat')));
    expect(ids).toEqual(PRESETS.map((p) => p.id));
    for (const preset of PRESETS) {
      await page.locator(`#cheat button[data-cheat="${preset.id}"]`).click();
      await settle(page);
      expect(await page.evaluate(() => document.activeElement?.id)).toBe(`${preset.section}-title`);
      expect(sameScene(await sceneFromFields(page), preset.scene)).toBe(true);
      const reason = await page
        .locator(`#cheat tr:has(button[data-cheat="${preset.id}"]) td code`)
        .textContent();
      const mismatches = await pageMismatches(page, preset.scene);
      expect({ id: preset.id, mismatches }).toEqual({ id: preset.id, mismatches: [] });
      // The reason in the row is a claim about the preset's primitive; the library decides it.
      expect({ id: preset.id, reason }).toEqual({ id: preset.id, reason: libraryCase(preset) });
      await expect(
        page.locator('#cheat tr.current button').getAttribute('data-cheat'),
      ).resolves.toBe(preset.id);
    }
    expect(allProblems(problems)).toEqual([]);
  });
});
