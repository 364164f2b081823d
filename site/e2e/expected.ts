// What the page must show for a scene, computed with the library (and, for the precision table,
// the exact oracle), compared with what the page shows. Returns a list of mismatches, so one
// assertion reports every wrong number at once.
import type { Page } from 'playwright-core';
import {
  intersectRayPlane,
  intersectRaySphere,
  intersectRayTransformedPlane,
  intersectRayTransformedSphere,
  mat4Compose,
  sphereSteps,
  sphereVariant,
  SPHERE_VARIANTS,
  type Intersection,
} from 'rayhit';
import * as oracle from '../../vectors/oracle';
import type { Scene } from '../src/state/scene';
import type { Preset } from '../src/state/presets';
import { precisionScene } from '../src/state/precision';
import { CORRECT_ULPS, VARIANT_LABEL } from '../src/derivation/precision';
import { derivationCases, parsePlain, showView, showsRounded, summary, viewCase } from './page';

const caseOf = (r: Intersection): string => (r.hit ? 'hit' : r.reason);

/** A derivation may highlight more than one deciding step; each must name the same case. */
const allAre = (labels: readonly string[], c: string): boolean =>
  labels.length > 0 && labels.every((l) => l === c);

function checkHit(
  out: string[],
  what: string,
  shown: { t: string; point?: readonly string[]; face?: string },
  r: Intersection,
): void {
  if (!r.hit) {
    out.push(`${what}: the page shows a hit at t = ${shown.t}, the library says ${r.reason}`);
    return;
  }
  if (!showsRounded(parsePlain(shown.t), r.t))
    out.push(`${what}: t shown ${shown.t}, library t = ${r.t}`);
  if (shown.point) {
    const p = [r.point.x, r.point.y, r.point.z];
    shown.point.forEach((s, i) => {
      if (!showsRounded(parsePlain(s), p[i]!))
        out.push(`${what}: point[${i}] shown ${s}, library ${p[i]}`);
    });
  }
  if (shown.face !== undefined && (shown.face === 'front') !== r.frontFace)
    out.push(`${what}: ${shown.face} face shown, library frontFace = ${r.frontFace}`);
}

/** Section 2 (ray–plane): summary, case caption and derivation case label. */
export async function planeMismatches(page: Page, scene: Scene, webgl = true): Promise<string[]> {
  const out: string[] = [];
  await showView(page, 'plane', { webgl });
  const r = intersectRayPlane(scene.ray, scene.plane, scene.range);
  const text = await summary(page, 'plane');
  const hit = /^Plane: hit at t = (\S+), point \((\S+), (\S+), (\S+)\), (front|back) face\.$/.exec(
    text,
  );
  const miss = /^Plane: miss, reason (\S+)\.$/.exec(text);
  if (hit)
    checkHit(out, 'plane', { t: hit[1]!, point: [hit[2]!, hit[3]!, hit[4]!], face: hit[5]! }, r);
  else if (miss) {
    if (r.hit || miss[1] !== r.reason)
      out.push(`plane: page says miss (${miss[1]}), library ${caseOf(r)}`);
  } else out.push(`plane: unreadable summary "${text}"`);
  const caption = await viewCase(page, 'plane');
  if (caption !== caseOf(r).replace(/-/g, ' '))
    out.push(`plane: 3D caption "${caption}", library case ${caseOf(r)}`);
  const cases = await derivationCases(page, 'plane');
  if (!allAre(cases, caseOf(r)))
    out.push(`plane: derivation case [${cases}], library ${caseOf(r)}`);
  return out;
}

/** Section 4 (ray–sphere) and the geometric view's case. */
export async function sphereMismatches(page: Page, scene: Scene, webgl = true): Promise<string[]> {
  const out: string[] = [];
  const r = intersectRaySphere(scene.ray, scene.sphere, scene.range);
  const steps = sphereSteps(scene.ray, scene.sphere, scene.range);
  const text = await summary(page, 'sphere');
  const hit =
    /^Sphere: hit at t = (\S+) \((entry t0|exit t1)\), point \((\S+), (\S+), (\S+)\), (front|back) face\.$/.exec(
      text,
    );
  const miss = /^Sphere: miss, reason (\S+)\.$/.exec(text);
  if (hit) {
    checkHit(out, 'sphere', { t: hit[1]!, point: [hit[3]!, hit[4]!, hit[5]!], face: hit[6]! }, r);
    const root = hit[2] === 'exit t1' ? 't1' : 't0';
    if (root !== steps.chosen)
      out.push(`sphere: page says ${hit[2]}, library chose ${steps.chosen}`);
  } else if (miss) {
    if (r.hit || miss[1] !== r.reason)
      out.push(`sphere: page says miss (${miss[1]}), library ${caseOf(r)}`);
  } else out.push(`sphere: unreadable summary "${text}"`);
  for (const section of ['sphere', 'geometric'] as const) {
    await showView(page, section, { webgl });
    const caption = await viewCase(page, section);
    if (caption !== caseOf(r).replace(/-/g, ' '))
      out.push(`${section}: 3D caption "${caption}", library case ${caseOf(r)}`);
    const cases = await derivationCases(page, section);
    if (!allAre(cases, caseOf(r)))
      out.push(`${section}: derivation case [${cases}], library ${caseOf(r)}`);
  }
  return out;
}

const UNIT_SPHERE = { center: { x: 0, y: 0, z: 0 }, radius: 1 };

/** Section 3 (matrix): the transformed plane and the ellipsoid. */
export async function transformMismatches(
  page: Page,
  scene: Scene,
  webgl = true,
): Promise<string[]> {
  const out: string[] = [];
  await showView(page, 'transform', { webgl });
  const m = mat4Compose(scene.transform.translate, scene.transform.rotate, scene.transform.scale);
  const rp = intersectRayTransformedPlane(scene.ray, scene.plane, m, scene.range);
  const rs = intersectRayTransformedSphere(scene.ray, UNIT_SPHERE, m, scene.range);
  const text = await summary(page, 'transform');
  const mm =
    /^Transformed plane: (?:hit at t = (\S+)|miss \((\S+)\)); ellipsoid: (?:hit at t = (\S+)|miss \((\S+)\))\.$/.exec(
      text,
    );
  if (!mm) return [`transform: unreadable summary "${text}"`];
  for (const [what, t, reason, r] of [
    ['transformed plane', mm[1], mm[2], rp],
    ['ellipsoid', mm[3], mm[4], rs],
  ] as const) {
    if (t !== undefined) checkHit(out, what, { t }, r);
    else if (r.hit || reason !== r.reason)
      out.push(`${what}: page says miss (${reason}), library ${caseOf(r)}`);
  }
  const caption = await viewCase(page, 'transform');
  if (caption !== caseOf(rp).replace(/-/g, ' '))
    out.push(`transform: 3D caption "${caption}", library case ${caseOf(rp)}`);
  const cases = await derivationCases(page, 'transform');
  if (cases.join() !== [caseOf(rp), caseOf(rs)].join())
    out.push(`transform: derivation cases [${cases}], library [${caseOf(rp)}, ${caseOf(rs)}]`);
  return out;
}

interface ShownRow {
  label: string;
  precision: string;
  reason: string;
  t: string;
  exact: string;
  verdict: string;
}

/** Section 6: every row of the precision table against sphereVariant and the exact oracle. */
export async function precisionMismatches(page: Page, scene: Scene): Promise<string[]> {
  // Columns by their headers, so the table may gain columns without breaking the test.
  const read = () =>
    page.$$eval('#precision table', (tables) => {
      const table = tables.find((t) =>
        [...t.querySelectorAll('thead th')].some((h) => h.textContent?.trim() === 'computed t'),
      );
      if (!table) return null;
      const heads = [...table.querySelectorAll('thead th')].map((h) =>
        (h.textContent ?? '').trim(),
      );
      const col = (name: string) => heads.indexOf(name);
      const idx = {
        label: col('formula'),
        precision: col('precision'),
        reason: col('result'),
        t: col('computed t'),
        exact: col('exact t'),
        verdict: col('verdict'),
      };
      if (Object.values(idx).some((i) => i < 0)) return null;
      const rows = [...table.querySelectorAll('tbody tr')].map((tr) => {
        const c = [...tr.children].map((e) => (e.textContent ?? '').trim());
        return {
          label: c[idx.label] ?? '',
          precision: c[idx.precision] ?? '',
          reason: c[idx.reason] ?? '',
          t: c[idx.t] ?? '',
          exact: c[idx.exact] ?? '',
          verdict: c[idx.verdict] ?? '',
        };
      });
      return { heads, rows };
    });
  // The section (with the oracle) loads after the first screen; wait until every exact t is in.
  let table = await read();
  for (let i = 0; i < 300 && table && table.rows.some((r) => r.exact === '…'); i++) {
    await page.waitForTimeout(100);
    table = await read();
  }
  if (!table) return ['precision: no table with a "computed t" column'];
  const rows: ShownRow[] = table.rows;
  const out: string[] = [];
  const ps = precisionScene(scene);
  if (!ps) return rows.length === 0 ? [] : [`precision: ${rows.length} rows for a zero direction`];
  const expected = SPHERE_VARIANTS.length * 2;
  if (rows.length !== expected) out.push(`precision: ${rows.length} rows, expected ${expected}`);
  for (const precision of ['f64', 'f32'] as const) {
    const fmt = precision === 'f32' ? oracle.F32 : oracle.F64;
    const v3 = (p: { x: number; y: number; z: number }) => [p.x, p.y, p.z] as const;
    const exact = oracle.solveSphere(
      {
        origin: v3(ps.ray.origin),
        direction: v3(ps.ray.direction),
        center: v3(ps.sphere.center),
        radius: ps.sphere.radius,
        tMin: ps.range.tMin,
        tMax: ps.range.tMax,
      },
      fmt,
    ).result;
    for (const variant of SPHERE_VARIANTS) {
      const what = `precision ${variant} ${precision}`;
      const row = rows.find(
        (r) =>
          r.label === VARIANT_LABEL[variant] &&
          r.precision === (precision === 'f64' ? 'float64' : 'float32'),
      );
      if (!row) {
        out.push(`${what}: no row`);
        continue;
      }
      const r = sphereVariant(variant, precision, ps.ray, ps.sphere, ps.range);
      if (row.reason !== r.reason)
        out.push(`${what}: reason shown ${row.reason}, library ${r.reason}`);
      // The table shows the shortest round-trip decimal: it must be the library's double exactly.
      if (r.hit && !Object.is(parsePlain(row.t), r.t))
        out.push(`${what}: t shown ${row.t}, library ${r.t}`);
      if (!r.hit && row.t !== '—') out.push(`${what}: t shown ${row.t} for a miss`);
      if (exact.hit && !Object.is(parsePlain(row.exact), exact.t))
        out.push(`${what}: exact t shown ${row.exact}, oracle ${exact.t}`);
      if (!exact.hit && row.exact !== exact.reason)
        out.push(`${what}: exact shown ${row.exact}, oracle ${exact.reason}`);
      let verdict: string;
      if (r.hit && exact.hit)
        verdict =
          Math.abs(r.t - exact.t) / oracle.ulp(exact.t, fmt) <= CORRECT_ULPS
            ? 'correct'
            : 'wrong t';
      else if (!r.hit && exact.hit) verdict = 'false miss';
      else if (r.hit && !exact.hit) verdict = 'false hit';
      else verdict = 'correct';
      if (row.verdict !== verdict)
        out.push(`${what}: verdict shown "${row.verdict}", expected "${verdict}"`);
    }
  }
  return out;
}

/** Every section's result against the library for this scene. */
export async function pageMismatches(page: Page, scene: Scene, webgl = true): Promise<string[]> {
  return [
    ...(await planeMismatches(page, scene, webgl)),
    ...(await transformMismatches(page, scene, webgl)),
    ...(await sphereMismatches(page, scene, webgl)),
    ...(await precisionMismatches(page, scene)),
  ];
}

/** The case the library gives for a preset's own primitive (what its cheat-sheet row claims). */
export function libraryCase(preset: Preset): string {
  const s = preset.scene;
  switch (preset.primitive) {
    case 'plane':
      return caseOf(intersectRayPlane(s.ray, s.plane, s.range));
    case 'sphere':
      return caseOf(intersectRaySphere(s.ray, s.sphere, s.range));
    case 'transformed-plane':
    case 'transformed-sphere': {
      const m = mat4Compose(s.transform.translate, s.transform.rotate, s.transform.scale);
      return caseOf(
        preset.primitive === 'transformed-plane'
          ? intersectRayTransformedPlane(s.ray, s.plane, m, s.range)
          : intersectRayTransformedSphere(s.ray, UNIT_SPHERE, m, s.range),
      );
    }
    case 'precision': {
      const ps = precisionScene(s);
      return ps ? caseOf(intersectRaySphere(ps.ray, ps.sphere, ps.range)) : 'invalid-input';
    }
  }
}
