// The JavaScript measurements: rayhit per call and batch, three.js per call, and the textbook
// sphere formula written inline. Each timed loop is its own function, so that V8 optimises it
// for the one call site it holds, and each returns a checksum that keeps the work alive.

import * as THREE from 'three';
import {
  intersectPlaneBatch,
  intersectRayPlane,
  intersectRaySphere,
  intersectSphereBatch,
} from 'rayhit';
import { PLANE, SPHERE } from './scene.mjs';

/**
 * @typedef {{ ox: Float64Array, oy: Float64Array, oz: Float64Array, dx: Float64Array, dy: Float64Array, dz: Float64Array }} Soa
 * @typedef {{ [K in keyof Soa]: Float64Array | Float32Array }} TypedSoa
 * @typedef {{ name: string, group: string, pass: (start: number, end: number) => number }} Case  group: a unique key; pass(start, end) runs rays[start…end) and returns the hits
 */

/**
 * @param {Soa} soa
 * @param {(n: number) => Float64Array | Float32Array} make
 */
function typed(soa, make) {
  /** @param {Float64Array} a */
  const copy = (a) => {
    const b = make(a.length);
    b.set(a);
    return b;
  };
  return {
    ox: copy(soa.ox),
    oy: copy(soa.oy),
    oz: copy(soa.oz),
    dx: copy(soa.dx),
    dy: copy(soa.dy),
    dz: copy(soa.dz),
  };
}

/**
 * The textbook ray–sphere formula (Δ = b² − 4ac, t = (−b ± √Δ)/2a, the smaller root in range),
 * written inline here: the library's sphereVariant('textbook', …) builds result objects for the
 * precision lab and is not a fair speed reference.
 * @param {TypedSoa} rays
 * @param {{ t: Float64Array, reason: Uint8Array }} out
 * @param {number} start
 * @param {number} end
 */
function textbookSphereBatch(rays, out, start, end) {
  const { ox, oy, oz, dx, dy, dz } = rays;
  const { t, reason } = out;
  const cx = SPHERE.center.x;
  const cy = SPHERE.center.y;
  const cz = SPHERE.center.z;
  const r = SPHERE.radius;
  let hits = 0;
  for (let i = start; i < end; i++) {
    const lx = ox[i] - cx;
    const ly = oy[i] - cy;
    const lz = oz[i] - cz;
    const ex = dx[i];
    const ey = dy[i];
    const ez = dz[i];
    const a = ex * ex + ey * ey + ez * ez;
    const b = 2 * (ex * lx + ey * ly + ez * lz);
    const c = lx * lx + ly * ly + lz * lz - r * r;
    const disc = b * b - 4 * a * c;
    if (disc < 0) {
      t[i] = NaN;
      reason[i] = 3;
      continue;
    }
    const sqrtDisc = Math.sqrt(disc);
    const t0 = (-b - sqrtDisc) / (2 * a);
    const t1 = (-b + sqrtDisc) / (2 * a);
    const hit = t0 >= 0 ? t0 : t1 >= 0 ? t1 : NaN;
    t[i] = hit;
    reason[i] = hit === hit ? 0 : 4;
    if (hit === hit) hits++;
  }
  return hits;
}

/**
 * All JavaScript cases on the same rays. The per-call loops use one ray object per library,
 * set from the typed arrays before each call, as a caller tracing pixels would (three.js's
 * Raycaster also reuses its Ray); building 262,144 ray objects would time memory traffic.
 * @param {Soa} soa the rays (directions not unit)
 * @param {Soa} unit the same rays with unit directions, for three.js
 * @returns {Case[]}
 */
export function jsCases(soa, unit) {
  const n = soa.ox.length;
  const { ox, oy, oz, dx, dy, dz } = soa;
  const tSphere = new THREE.Sphere(
    new THREE.Vector3(SPHERE.center.x, SPHERE.center.y, SPHERE.center.z),
    SPHERE.radius,
  );
  const tPlane = new THREE.Plane().setFromNormalAndCoplanarPoint(
    new THREE.Vector3(PLANE.normal.x, PLANE.normal.y, PLANE.normal.z),
    new THREE.Vector3(PLANE.point.x, PLANE.point.y, PLANE.point.z),
  );
  const f64 = typed(soa, (k) => new Float64Array(k));
  const f32 = typed(soa, (k) => new Float32Array(k));
  const out64 = { t: new Float64Array(n), reason: new Uint8Array(n) };
  const out32 = { t: new Float32Array(n), reason: new Uint8Array(n) };
  const sphereRay = { origin: { x: 0, y: 0, z: 0 }, direction: { x: 0, y: 0, z: 1 } };
  const planeRay = { origin: { x: 0, y: 0, z: 0 }, direction: { x: 0, y: 0, z: 1 } };
  const tSphereRay = new THREE.Ray();
  const tPlaneRay = new THREE.Ray();
  const target = new THREE.Vector3();
  /** @type {{ hits: number, sum: number }} keeps every loop's result observable */
  const sink = { hits: 0, sum: 0 };

  return [
    {
      name: 'rayhit intersectRaySphere',
      group: 'call-sphere',
      pass(start, end) {
        const { origin: o, direction: d } = sphereRay;
        let hits = 0;
        let sum = 0;
        for (let i = start; i < end; i++) {
          o.x = ox[i];
          o.y = oy[i];
          o.z = oz[i];
          d.x = dx[i];
          d.y = dy[i];
          d.z = dz[i];
          const r = intersectRaySphere(sphereRay, SPHERE);
          if (r.hit) {
            hits++;
            sum += r.point.x;
          }
        }
        sink.sum += sum;
        return hits;
      },
    },
    {
      name: 'three.js Ray.intersectSphere',
      group: 'three-sphere',
      pass(start, end) {
        const { origin: o, direction: d } = tSphereRay;
        let hits = 0;
        let sum = 0;
        for (let i = start; i < end; i++) {
          o.set(unit.ox[i], unit.oy[i], unit.oz[i]);
          d.set(unit.dx[i], unit.dy[i], unit.dz[i]);
          if (tSphereRay.intersectSphere(tSphere, target) !== null) {
            hits++;
            sum += target.x;
          }
        }
        sink.sum += sum;
        return hits;
      },
    },
    {
      name: 'rayhit intersectRayPlane',
      group: 'call-plane',
      pass(start, end) {
        const { origin: o, direction: d } = planeRay;
        let hits = 0;
        let sum = 0;
        for (let i = start; i < end; i++) {
          o.x = ox[i];
          o.y = oy[i];
          o.z = oz[i];
          d.x = dx[i];
          d.y = dy[i];
          d.z = dz[i];
          const r = intersectRayPlane(planeRay, PLANE);
          if (r.hit) {
            hits++;
            sum += r.point.x;
          }
        }
        sink.sum += sum;
        return hits;
      },
    },
    {
      name: 'three.js Ray.intersectPlane',
      group: 'three-plane',
      pass(start, end) {
        const { origin: o, direction: d } = tPlaneRay;
        let hits = 0;
        let sum = 0;
        for (let i = start; i < end; i++) {
          o.set(unit.ox[i], unit.oy[i], unit.oz[i]);
          d.set(unit.dx[i], unit.dy[i], unit.dz[i]);
          if (tPlaneRay.intersectPlane(tPlane, target) !== null) {
            hits++;
            sum += target.x;
          }
        }
        sink.sum += sum;
        return hits;
      },
    },
    {
      name: 'rayhit intersectSphereBatch f64',
      group: 'batch-sphere-f64',
      pass: (start, end) => intersectSphereBatch(f64, SPHERE, undefined, out64, start, end),
    },
    {
      name: 'rayhit intersectSphereBatch f32',
      group: 'batch-sphere-f32',
      pass: (start, end) => intersectSphereBatch(f32, SPHERE, undefined, out32, start, end),
    },
    {
      name: 'textbook sphere loop (inline JS) f64',
      group: 'textbook-sphere-f64',
      pass: (start, end) => textbookSphereBatch(f64, out64, start, end),
    },
    {
      name: 'rayhit intersectPlaneBatch f64',
      group: 'batch-plane-f64',
      pass: (start, end) => intersectPlaneBatch(f64, PLANE, undefined, out64, start, end),
    },
    {
      name: 'rayhit intersectPlaneBatch f32',
      group: 'batch-plane-f32',
      pass: (start, end) => intersectPlaneBatch(f32, PLANE, undefined, out32, start, end),
    },
  ];
}

const WARMUP_CHUNK = 4096;

/**
 * Times every case round-robin (one pass of each per repetition, so that load from other
 * processes falls on all of them alike) in process CPU time (the machine is shared: wall-clock
 * time would count other processes) and returns the median ns/ray of each.
 * @param {Case[]} cases
 * @param {number} n rays per pass
 * @param {{ reps: number, warmup: number }} opts
 */
export function timeCases(cases, n, { reps, warmup }) {
  /** @type {Map<string, { hits: number, samples: number[] }>} */
  const res = new Map();
  const order = scattered(Math.ceil(n / WARMUP_CHUNK));
  for (const c of cases) {
    // Warm up in short chunks first, so that every line of the pass (the code after its loop
    // too) has run before V8 optimises it; an on-stack-replaced loop compiled without that
    // feedback deoptimises at every exit and times the interpreter. The chunks go in a scattered
    // order: in image order the first rows all miss, V8 optimises without feedback for the hit
    // branch, deoptimises when rows that hit arrive, and the function may then stay unoptimised
    // with only its loop on-stack-replaced (slower: loop invariants arrive boxed) for the run.
    // Before any long pass, a few very short ones: V8 allocates a function's feedback vector
    // lazily, and a first call long enough to optimise the function from inside its loop leaves
    // the code before the loop without feedback; the next call then deoptimises there, and V8
    // 11.3 keeps running that function unoptimised, only its loop on-stack-replaced.
    // They start at pseudo-random rays (a fixed sequence), so that they include hits and misses.
    for (let j = 1; j <= 32; j++) {
      const at = ((j * 40503 * 65537) % (n - 8)) | 0; // a small integer, as callers pass
      c.pass(at, at + 8);
    }
    for (let sweep = 0; sweep < 2; sweep++) {
      for (const k of order) c.pass(k * WARMUP_CHUNK, Math.min(n, (k + 1) * WARMUP_CHUNK));
    }
    let hits = 0;
    for (let w = 0; w < warmup; w++) hits = c.pass(0, n);
    res.set(c.name, { hits, samples: [] });
  }
  for (let r = 0; r < reps; r++) {
    for (const c of cases) {
      const start = process.cpuUsage();
      c.pass(0, n);
      const used = process.cpuUsage(start);
      res.get(c.name)?.samples.push(((used.user + used.system) * 1000) / n);
    }
  }
  return cases.map((c) => {
    const { hits, samples } = /** @type {{ hits: number, samples: number[] }} */ (res.get(c.name));
    return { name: c.name, group: c.group, hits, nsPerRay: median(samples), samples };
  });
}

/**
 * 0…count−1 in bit-reversed order (0, count/2, count/4, 3count/4, …): each prefix spreads over
 * the whole range.
 * @param {number} count
 */
export function scattered(count) {
  let bits = 0;
  while (1 << bits < count) bits++;
  /** @type {number[]} */
  const out = [];
  for (let i = 0; i < 1 << bits; i++) {
    let r = 0;
    for (let b = 0; b < bits; b++) if (i & (1 << b)) r |= 1 << (bits - 1 - b);
    if (r < count) out.push(r);
  }
  return out;
}

/** @param {number[]} xs */
export function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : ((s[m - 1] ?? 0) + (s[m] ?? 0)) / 2;
}
