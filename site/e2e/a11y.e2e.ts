// axe-core finds no WCAG 2.0/2.1/2.2 A or AA violation on the page: in the default scene with
// every section's view loaded, in every preset's state, and with a field showing its error.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { AxeBuilder } from '@axe-core/playwright';
import type { Page } from 'playwright-core';
import { PRESETS } from '../src/state/presets';
import { type Opened, settle, useSession } from './harness';
import { field, showView } from './page';

const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'];

const session = useSession();
let opened: Opened;

beforeAll(async () => {
  opened = await session.open();
  for (const id of ['ray', 'plane', 'transform', 'sphere', 'geometric'] as const)
    await showView(opened.page, id);
});

afterAll(async () => {
  await opened?.close();
});

/** Each violation as "rule (impact): selectors — help", so a failure says what to fix. */
async function violations(page: Page): Promise<string[]> {
  const r = await new AxeBuilder({ page }).withTags(TAGS).analyze();
  return r.violations.map(
    (v) =>
      `${v.id} (${v.impact}): ${v.nodes
        .slice(0, 5)
        .map((n) => n.target.join(' '))
        .join(', ')}${v.nodes.length > 5 ? ` and ${v.nodes.length - 5} more` : ''} — ${v.help}`,
  );
}

describe('axe-core, WCAG 2.2 A/AA', () => {
  test('the default scene, every view loaded', async () => {
    expect(await violations(opened.page)).toEqual([]);
  });

  test.each(PRESETS.map((p) => [p.id, p] as const))('the preset %s', async (_id, preset) => {
    const { page } = opened;
    await page.locator(`#${preset.section} button[data-preset="${preset.id}"]`).click();
    await settle(page);
    expect(await violations(page)).toEqual([]);
  });

  test('a field showing its error message', async () => {
    const { page } = opened;
    await field(page, 'sphere.center.x').fill('1,5');
    await settle(page);
    await expect(field(page, 'sphere.center.x').getAttribute('aria-invalid')).resolves.toBe('true');
    expect(await violations(page)).toEqual([]);
    await field(page, 'sphere.center.x').fill('0');
  });

  test('a rejected link showing its notice', async () => {
    const o = await session.open({ hash: 'o=not-a-number' });
    try {
      await expect(o.page.locator('.intro .notice').count()).resolves.toBe(1);
      expect(await violations(o.page)).toEqual([]);
    } finally {
      await o.close();
    }
  });
});
