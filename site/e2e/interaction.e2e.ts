// The three ways to move a value — dragging its handle with the mouse, stepping the handle with
// the keyboard, and a number field's arrow keys — each change the scene, every number in the
// derivation, the results, and the link; and invalid text in a field changes none of them.
import { afterAll, beforeEach, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { NUM_SPECS, VEC_SPECS, type Scene } from '../src/state/scene';
import { sphereDerivation } from '../src/derivation/sphere';
import { planeDerivation } from '../src/derivation/plane';
import { allProblems, type Opened, settle, useSession } from './harness';
import { pageMismatches } from './expected';
import {
  allFieldTexts,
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
let opened: Opened;

beforeEach(async () => {
  await opened?.close();
  opened = await session.open();
});

afterAll(async () => {
  await opened?.close();
});

/** The "your numbers" TeX of the sphere and plane derivations the page must show for a scene. */
function expectedTex(scene: Scene): { sphere: string[]; plane: string[] } {
  const s = sphereDerivation(scene);
  const p = planeDerivation(scene);
  return {
    sphere: [...s.origin, ...s.steps, s.minTrap, ...s.halfB].map((step) => step.num),
    plane: [...p.origin, ...p.steps].map((step) => step.num),
  };
}

/** Only the listed top-level parts of the scene differ. */
function changedParts(a: Scene, b: Scene): string[] {
  const parts: string[] = [];
  for (const k of Object.keys(a) as Array<keyof Scene>) {
    const va = a[k] as unknown;
    const vb = b[k] as unknown;
    if (typeof va === 'object' && va !== null) {
      for (const j of Object.keys(va)) {
        const x = (va as Record<string, unknown>)[j];
        const y = (vb as Record<string, unknown>)[j];
        if (!sameScene(x, y)) parts.push(`${k}.${j}`);
      }
    } else if (!sameScene(va, vb)) parts.push(k);
  }
  return parts;
}

/**
 * After a change: the fields agree everywhere, the derivation's numbers are those of the new
 * scene, every result matches the library, and the link (after its debounce) holds the scene.
 */
async function expectEverywhere(page: Page, before: { hash: string }, scene: Scene): Promise<void> {
  expect(await duplicateFieldsAgree(page)).toEqual([]);
  const tex = expectedTex(scene);
  await showView(page, 'sphere');
  expect(await derivationTex(page, 'sphere')).toEqual(tex.sphere);
  expect(await derivationTex(page, 'plane')).toEqual(tex.plane);
  expect(await pageMismatches(page, scene)).toEqual([]);
  const hash = await waitForHashChange(page, before.hash);
  const url = await sceneFromUrl(page);
  expect(url.error).toBeNull();
  expect(sameScene(url.scene, scene)).toBe(true);
  expect(hash).not.toBe(before.hash);
}

describe('dragging a handle with the mouse', () => {
  test('moving O in the sphere view changes O, the derivation, the results and the link', async () => {
    const { page, problems } = opened;
    await showView(page, 'sphere');
    const before = { scene: await sceneFromFields(page), hash: (await sceneFromUrl(page)).hash };
    const texBefore = await derivationTex(page, 'sphere');
    const summaryBefore = await summary(page, 'sphere');
    const start = await handlePoint(page, 'sphere', 'O');
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(start.x + 6 * i, start.y + 4 * i);
    await page.mouse.up();
    await settle(page);
    const after = await sceneFromFields(page);
    expect(changedParts(before.scene, after)).toEqual(['ray.origin']);
    expect(await derivationTex(page, 'sphere')).not.toEqual(texBefore);
    expect(await summary(page, 'sphere')).not.toBe(summaryBefore);
    // The handle follows the pointer: it is drawn where the drag ended.
    const end = await handlePoint(page, 'sphere', 'O');
    expect(Math.hypot(end.x - (start.x + 60), end.y - (start.y + 40))).toBeLessThan(6);
    await expectEverywhere(page, before, after);
    expect(allProblems(problems)).toEqual([]);
  });

  test('moving C in the sphere view changes C only', async () => {
    const { page, problems } = opened;
    await showView(page, 'sphere');
    const before = { scene: await sceneFromFields(page), hash: (await sceneFromUrl(page)).hash };
    const start = await handlePoint(page, 'sphere', 'C');
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(start.x - 5 * i, start.y + 5 * i);
    await page.mouse.up();
    await settle(page);
    const after = await sceneFromFields(page);
    expect(changedParts(before.scene, after)).toEqual(['sphere.center']);
    await expectEverywhere(page, before, after);
    expect(allProblems(problems)).toEqual([]);
  });
});

describe('stepping a handle with the keyboard', () => {
  test('Tab selects O in the sphere view, arrows and Page Up move it, Shift steps finer', async () => {
    const { page, problems } = opened;
    await showView(page, 'sphere');
    const before = { scene: await sceneFromFields(page), hash: (await sceneFromUrl(page)).hash };
    const view = page.locator('#sphere .scene3d .view');
    await view.focus();
    await page.keyboard.press('Tab'); // the view's first handle: O
    await expect(view.evaluate((el) => el === document.activeElement)).resolves.toBe(true);
    await page.keyboard.press('ArrowRight');
    await settle(page);
    const right = await sceneFromFields(page);
    expect(changedParts(before.scene, right)).toEqual(['ray.origin']);
    const coarse = right.ray.origin.x - before.scene.ray.origin.x;
    expect(coarse).toBeGreaterThan(0);
    expect(right.ray.origin.y).toBe(before.scene.ray.origin.y);
    expect(right.ray.origin.z).toBe(before.scene.ray.origin.z);
    await page.keyboard.press('Shift+ArrowRight');
    await settle(page);
    const fine = (await sceneFromFields(page)).ray.origin.x - right.ray.origin.x;
    expect(fine).toBeGreaterThan(0);
    expect(fine).toBeLessThan(coarse);
    await page.keyboard.press('PageUp');
    await page.keyboard.press('ArrowDown');
    await settle(page);
    const after = await sceneFromFields(page);
    expect(after.ray.origin.z).toBeGreaterThan(before.scene.ray.origin.z);
    expect(after.ray.origin.y).toBeLessThan(before.scene.ray.origin.y);
    expect(changedParts(before.scene, after)).toEqual(['ray.origin']);
    await expectEverywhere(page, before, after);
    expect(allProblems(problems)).toEqual([]);
  });

  test('the radius handle steps r with the arrow keys', async () => {
    const { page, problems } = opened;
    await showView(page, 'sphere');
    const before = { scene: await sceneFromFields(page), hash: (await sceneFromUrl(page)).hash };
    const view = page.locator('#sphere .scene3d .view');
    await view.focus();
    // Tab walks O, D, C, r: the fourth Tab selects r.
    for (let i = 0; i < 4; i++) await page.keyboard.press('Tab');
    await page.keyboard.press('ArrowUp');
    await settle(page);
    const after = await sceneFromFields(page);
    expect(changedParts(before.scene, after)).toEqual(['sphere.radius']);
    expect(after.sphere.radius).toBeGreaterThan(before.scene.sphere.radius);
    await expectEverywhere(page, before, after);
    expect(allProblems(problems)).toEqual([]);
  });
});

describe('number fields', () => {
  test('arrow keys step by the field step, Shift by a tenth, and everything follows', async () => {
    const { page, problems } = opened;
    const before = { scene: await sceneFromFields(page), hash: (await sceneFromUrl(page)).hash };
    const r = field(page, 'sphere.radius');
    await r.focus();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Shift+ArrowDown');
    await settle(page);
    const step = NUM_SPECS['sphere.radius'].step;
    const expected = before.scene.sphere.radius + 2 * step - step / 10;
    const after = await sceneFromFields(page);
    expect(changedParts(before.scene, after)).toEqual(['sphere.radius']);
    expect(after.sphere.radius).toBeCloseTo(expected, 12);
    await expectEverywhere(page, before, after);
    expect(allProblems(problems)).toEqual([]);
  });

  test('typing a valid number changes the scene; the copy of O in every section follows', async () => {
    const { page, problems } = opened;
    const before = { scene: await sceneFromFields(page), hash: (await sceneFromUrl(page)).hash };
    await field(page, 'ray.origin.y', 'plane').fill('2.75');
    await settle(page);
    const after = await sceneFromFields(page);
    expect(after.ray.origin.y).toBe(2.75);
    expect(changedParts(before.scene, after)).toEqual(['ray.origin']);
    await expectEverywhere(page, before, after);
    expect(allProblems(problems)).toEqual([]);
  });

  const INVALID: ReadonlyArray<readonly [string, Parameters<typeof field>[1], string]> = [
    ['empty', 'sphere.center.x', ''],
    ['a decimal comma', 'sphere.center.x', '1,5'],
    ['hex', 'sphere.center.x', '0x10'],
    ['NaN', 'sphere.center.x', 'NaN'],
    ['a word', 'ray.direction.z', 'abc'],
    ['out of range', 'sphere.center.x', String(VEC_SPECS['sphere.center'].max * 2)],
    ['a negative radius', 'sphere.radius', '-1'],
    ['an overflowing number', 'range.tMin', '1e400'],
    ['∞ where it is not allowed', 'range.tMin', '∞'],
    ['−∞ for tMax', 'range.tMax', '-inf'],
    ['script', 'plane.normal.y', '<img src=x onerror=alert(1)>'],
  ];

  test.each(INVALID)(
    '%s keeps the last valid scene, says why, and leaves the link',
    async (_what, path, text) => {
      const { page, problems } = opened;
      // Start from a changed scene so "the last valid scene" is not just the default.
      await field(page, 'sphere.radius').fill('1.25');
      await settle(page);
      const hash = await waitForHashChange(page, '');
      const valid = await sceneFromFields(page);
      const textsBefore = await allFieldTexts(page);
      const resultBefore = [await summary(page, 'plane'), await summary(page, 'sphere')];
      const input = field(page, path);
      const name = (await input.getAttribute('aria-label')) ?? '';
      await input.fill(text);
      await settle(page);
      await expect(input.getAttribute('aria-invalid')).resolves.toBe('true');
      const describedBy = await input.getAttribute('aria-describedby');
      expect(describedBy).toBeTruthy();
      const message = page.locator(`[id="${describedBy}"]`);
      await expect(message.isVisible()).resolves.toBe(true);
      const said = (await message.textContent()) ?? '';
      expect(said).toContain(name);
      // The field keeps what was typed; every other field, the results and the link do not move.
      await expect(input.inputValue()).resolves.toBe(text);
      const key = `${await input.evaluate((e) => e.closest('section')?.id)}|${name}`;
      const textsAfter = await allFieldTexts(page);
      expect(textsAfter[key]).toBe(text);
      expect({ ...textsAfter, [key]: textsBefore[key] }).toEqual(textsBefore);
      for (const other of ['plane', 'sphere'] as const) {
        const s = await summary(page, other);
        expect(s).toBe(resultBefore[other === 'plane' ? 0 : 1]);
      }
      await page.waitForTimeout(600); // well past the link's debounce
      expect(await page.evaluate(() => location.hash)).toBe(hash);
      expect(sameScene((await sceneFromUrl(page)).scene, valid)).toBe(true);
      expect(await page.locator('img').count()).toBe(0);
      // A valid value afterwards clears the message and is applied.
      await input.fill('0.5');
      await settle(page);
      await expect(input.getAttribute('aria-invalid')).resolves.toBe('false');
      await expect(page.locator(`[id="${describedBy}"]`).count()).resolves.toBe(0);
      expect(await waitForHashChange(page, hash)).not.toBe(hash);
      expect(allProblems(problems)).toEqual([]);
    },
  );
});
