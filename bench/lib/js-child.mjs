// One group of JavaScript cases in a fresh process, so that each kernel's type feedback comes
// only from its own storage type (a program normally uses one), printed as JSON lines.
//
//   node bench/lib/js-child.mjs REPS GROUP[,GROUP…]

import { cameraRays, unitRays } from './scene.mjs';
import { jsCases, timeCases } from './js.mjs';

const reps = Number(process.argv[2]);
const groups = new Set((process.argv[3] ?? '').split(','));
if (!Number.isInteger(reps) || reps < 1) throw new RangeError('js-child: REPS must be ≥ 1');
const soa = cameraRays();
const cases = jsCases(soa, unitRays(soa)).filter((c) => groups.has(c.group));
const missing = [...groups].filter((g) => !cases.some((c) => c.group === g));
if (missing.length) throw new RangeError(`js-child: no case in group ${missing.join(', ')}`);
for (const r of timeCases(cases, soa.ox.length, { reps, warmup: 5 })) {
  const { samples: _samples, ...row } = r;
  console.log(JSON.stringify(row));
}
