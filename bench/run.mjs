// npm run bench: rayhit's throughput on one set of rays, in one run, against three.js, the same
// algorithm in C, the textbook formula and the C, Rust and Python ports. Prints ns/ray (median
// process CPU time of several passes), the ratios and a markdown table for the README.
//
//   node bench/run.mjs [--reps N] [--python-stride K]
//
// It builds what it needs from a fresh clone after `npm ci`: the library (npm run build -w
// rayhit), the C benchmark (gcc), the Rust benchmark (cargo); a missing toolchain is a row
// marked skipped. Build products and the rays file go to bench/build/ (ignored by git).

import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { cameraRays, PLANE, raysFileBytes, SIDE, SPHERE } from './lib/scene.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const build = `${root}bench/build/`;
const args = process.argv.slice(2);

/**
 * @param {string} flag
 * @param {number} fallback
 */
function intArg(flag, fallback) {
  const i = args.indexOf(flag);
  if (i < 0) return fallback;
  const v = Number(args[i + 1]);
  if (!Number.isInteger(v) || v < 1) throw new RangeError(`bench: ${flag} needs an integer ≥ 1`);
  return v;
}
const REPS = intArg('--reps', 15);
const PY_STRIDE = intArg('--python-stride', 8);
const PY_REPS = 5;

/**
 * Runs a command; its output is returned, its errors shown.
 * @param {string} cmd
 * @param {string[]} argv
 * @param {{ env?: NodeJS.ProcessEnv }} [opts]
 */
function run(cmd, argv, opts = {}) {
  const r = spawnSync(cmd, argv, {
    cwd: root,
    encoding: 'utf8',
    env: opts.env ?? process.env,
    maxBuffer: 1 << 24,
  });
  if (r.error) return { ok: false, out: '', err: String(r.error.message) };
  return { ok: r.status === 0, out: r.stdout, err: r.stderr };
}

/** @param {string} cmd */
function version(cmd, argv = ['--version']) {
  const r = run(cmd, argv);
  return r.ok ? (r.out || r.err).trim().split('\n')[0] : null;
}

/**
 * The JSON lines a native benchmark printed, by kernel name.
 * @param {string} out
 * @returns {Map<string, { kernel: string, rays: number, hits: number, nsPerRay: number }>}
 */
function parseLines(out) {
  const rows = out
    .split('\n')
    .filter((l) => l.startsWith('{'))
    .map((l) => JSON.parse(l));
  return new Map(rows.map((r) => [r.kernel, r]));
}

const sceneArgs = [
  SPHERE.center.x,
  SPHERE.center.y,
  SPHERE.center.z,
  SPHERE.radius,
  PLANE.point.x,
  PLANE.point.y,
  PLANE.point.z,
  PLANE.normal.x,
  PLANE.normal.y,
  PLANE.normal.z,
].map(String);

// --- build the library, write the rays ---------------------------------------------------
console.error('bench: building the library (npm run build -w rayhit)');
const lib = run('npm', ['run', '--silent', 'build', '-w', 'rayhit']);
if (!lib.ok) {
  console.error(lib.out, lib.err);
  throw new Error('bench: the library build failed');
}
mkdirSync(build, { recursive: true });
if (new Uint8Array(new Float64Array([1]).buffer)[7] !== 0x3f) {
  throw new Error('bench: the rays file is little-endian; this machine is not');
}
const soa = cameraRays();
const n = soa.ox.length;
const raysFile = `${build}rays.f64`;
writeFileSync(raysFile, raysFileBytes(soa));

const machine = {
  cpu: cpus()[0]?.model.trim() ?? 'unknown CPU',
  cores: cpus().length,
  load: loadavg()
    .map((l) => l.toFixed(1))
    .join(' '),
  node: process.version,
  v8: process.versions.v8,
  gcc: version('gcc', ['-dumpfullversion']),
  rustc: version('rustc'),
  python: version('python3'),
};
const lscpu = run('lscpu', []);
const model = lscpu.ok ? /Model name:\s*(.+)/.exec(lscpu.out)?.[1]?.trim() : undefined;
if (model) machine.cpu = model;

// --- JavaScript ----------------------------------------------------------------------------
// Each group in its own process (bench/lib/js-child.mjs): type feedback from one storage type
// does not slow the other, and the per-call kernels do not share feedback with the batch ones.
const JS_GROUPS = [
  ['call-sphere', 'three-sphere'],
  ['call-plane', 'three-plane'],
  ['batch-sphere-f64', 'batch-plane-f64', 'textbook-sphere-f64'],
  ['batch-sphere-f32', 'batch-plane-f32'],
];
console.error(`bench: JavaScript, ${n} rays, ${REPS} passes each`);
/** @type {{ name: string, group: string, hits: number, nsPerRay: number }[]} */
const jsResults = [];
for (const groups of JS_GROUPS) {
  const r = run(process.execPath, ['bench/lib/js-child.mjs', String(REPS), groups.join(',')]);
  if (!r.ok) throw new Error(`bench: JavaScript cases ${groups.join(', ')} failed:\n${r.err}`);
  for (const line of r.out.split('\n').filter((l) => l.startsWith('{'))) {
    jsResults.push(JSON.parse(line));
  }
}
const js = new Map(jsResults.map((r) => [r.group, r]));

// --- C: the same algorithm, and the port -------------------------------------------------
/** @type {Map<string, { kernel: string, rays: number, hits: number, nsPerRay: number }>} */
let cRows = new Map();
let cNote = '';
if (machine.gcc) {
  const port = existsSync(`${root}ports/c/rayhit.h`);
  const flags = ['-std=c99', '-O2', '-ffp-contract=off', '-fno-math-errno', '-fno-trapping-math'];
  const exe = `${build}bench-c`;
  const cc = run('gcc', [
    ...flags,
    ...(port ? ['-DRAYHIT_PORT', '-Iports/c'] : []),
    '-o',
    exe,
    'bench/c/bench.c',
    '-lm',
  ]);
  if (!cc.ok) cNote = `gcc failed: ${cc.err.trim().split('\n')[0]}`;
  else {
    console.error(`bench: C (gcc ${flags.join(' ')})`);
    const r = run(exe, [raysFile, String(REPS), ...sceneArgs]);
    if (r.ok) cRows = parseLines(r.out);
    else cNote = `C benchmark failed: ${r.err.trim()}`;
  }
  if (!port) cNote ||= 'ports/c/rayhit.h not found';
} else cNote = 'gcc not found';

// --- Rust ----------------------------------------------------------------------------------
/** @type {Map<string, { kernel: string, rays: number, hits: number, nsPerRay: number }>} */
let rustRows = new Map();
let rustNote = '';
if (!existsSync(`${root}ports/rust/Cargo.toml`)) rustNote = 'ports/rust not found';
else if (!version('cargo')) rustNote = 'cargo not found';
else {
  console.error('bench: Rust (cargo build --release)');
  const env = { ...process.env, CARGO_TARGET_DIR: `${build}rust-target` };
  const cb = run('cargo', ['build', '--release', '--manifest-path', 'bench/rust/Cargo.toml'], {
    env,
  });
  if (!cb.ok) rustNote = `cargo build failed: ${cb.err.trim().split('\n').slice(-3).join(' ')}`;
  else {
    const r = run(`${build}rust-target/release/rayhit-bench`, [
      raysFile,
      String(REPS),
      ...sceneArgs,
    ]);
    if (r.ok) rustRows = parseLines(r.out);
    else rustNote = `Rust benchmark failed: ${r.err.trim()}`;
  }
}

// --- Python --------------------------------------------------------------------------------
/** @type {Map<string, { kernel: string, rays: number, hits: number, nsPerRay: number }>} */
let pyRows = new Map();
let pyNote = '';
if (!existsSync(`${root}ports/python/src/rayhit/__init__.py`)) pyNote = 'ports/python not found';
else if (!machine.python) pyNote = 'python3 not found';
else {
  console.error(`bench: Python (every ${PY_STRIDE}th ray, ${PY_REPS} passes)`);
  const r = run('python3', [
    'bench/python/bench.py',
    raysFile,
    String(PY_STRIDE),
    String(PY_REPS),
    ...sceneArgs,
  ]);
  if (r.ok) pyRows = parseLines(r.out);
  else pyNote = `Python benchmark failed: ${r.err.trim().split('\n').slice(-1)[0]}`;
}

// --- the tables ----------------------------------------------------------------------------
/** @param {number | undefined} ns */
const fmtNs = (ns) => (ns === undefined ? '—' : ns < 100 ? ns.toFixed(1) : ns.toFixed(0));
/**
 * How many times as fast as the reference: reference time ÷ this time.
 * @param {number | undefined} ref
 * @param {number | undefined} self
 */
const speed = (ref, self) =>
  ref === undefined || self === undefined
    ? '—'
    : `${(ref / self).toFixed(ref / self < 0.1 ? 3 : 2)}×`;
/** @param {string} group */
const jsNs = (group) => js.get(group)?.nsPerRay;

const lines = [];
lines.push(`### Benchmarks (\`npm run bench\`)`);
lines.push('');
lines.push(
  `${machine.cpu}, ${machine.cores} cores shared with other work (load average ${machine.load} at the start); ` +
    `Node ${machine.node} (V8 ${machine.v8}), gcc ${machine.gcc ?? 'missing'}, ${machine.rustc ?? 'rustc missing'}, ${machine.python ?? 'python3 missing'}. ` +
    `${n.toLocaleString('en-US')} rays from a ${SIDE}×${SIDE} pinhole camera at a unit sphere (${js.get('call-sphere')?.hits ?? '?'} hits) ` +
    `and a floor plane (${js.get('call-plane')?.hits ?? '?'} hits); directions are not unit length. ` +
    `ns/ray is the median of ${REPS} passes in process CPU time; speed is reference time ÷ this time (higher is faster).`,
);
lines.push('');
lines.push(
  '**Per call** — one reused ray object per library, set from the same arrays before each call. ',
);
lines.push(
  'three.js gets the same rays with unit directions (its `Ray` assumes them), normalised once before timing; it returns only the point, into a target vector. rayhit returns a new `{ hit, t, point, normal, frontFace }` or a miss with its reason.',
);
lines.push('');
lines.push('| call | rayhit ns/ray | three.js ns/ray | rayhit speed vs three.js (goal ≥ 1.0×) |');
lines.push('|---|---:|---:|---:|');
for (const [label, ours, three] of [
  ['ray–sphere', 'call-sphere', 'three-sphere'],
  ['ray–plane', 'call-plane', 'three-plane'],
]) {
  lines.push(
    `| ${label} | ${fmtNs(jsNs(ours))} | ${fmtNs(jsNs(three))} | ${speed(jsNs(three), jsNs(ours))} |`,
  );
}
lines.push('');
lines.push(
  '**Batch** — `intersectSphereBatch` / `intersectPlaneBatch` over typed arrays (computed in float64 whatever the storage) vs the same algorithm transcribed to C (`bench/c/kernel.h`, `gcc -O2 -ffp-contract=off -fno-math-errno -fno-trapping-math`, a scalar loop over the same arrays).',
);
lines.push('');
lines.push('| batch | TypeScript ns/ray | C ns/ray | TypeScript speed vs C (goal ≥ 0.9×) |');
lines.push('|---|---:|---:|---:|');
for (const [label, group, ck] of [
  ['sphere, Float64Array', 'batch-sphere-f64', 'mirror-sphere-f64'],
  ['sphere, Float32Array', 'batch-sphere-f32', 'mirror-sphere-f32'],
  ['plane, Float64Array', 'batch-plane-f64', 'mirror-plane-f64'],
  ['plane, Float32Array', 'batch-plane-f32', 'mirror-plane-f32'],
]) {
  const c = cRows.get(ck)?.nsPerRay;
  lines.push(
    `| ${label} | ${fmtNs(jsNs(group))} | ${c === undefined ? `skipped (${cNote})` : fmtNs(c)} | ${speed(c, jsNs(group))} |`,
  );
}
lines.push(
  `| textbook sphere, Float64Array (b² − 4ac, written inline in the bench; not the slow lab function) | ${fmtNs(jsNs('textbook-sphere-f64'))} | — | rayhit batch speed vs textbook: ${speed(jsNs('textbook-sphere-f64'), jsNs('batch-sphere-f64'))} |`,
);
lines.push('');
lines.push(
  `**Ports** — each port's own kernels on the same rays; speed vs the TypeScript batch kernel of the same storage type. The ports' float32 kernels compute in float32; Python (pure, one call per ray) uses every ${PY_STRIDE}th ray, ${PY_REPS} passes.`,
);
lines.push('');
lines.push('| port | sphere ns/ray | speed vs TS | plane ns/ray | speed vs TS |');
lines.push('|---|---:|---:|---:|---:|');
/**
 * @param {string} label
 * @param {Map<string, { nsPerRay: number }>} rows
 * @param {string} note
 * @param {string} prec
 */
function portRow(label, rows, note, prec) {
  const s = rows.get(`port-sphere-${prec}`)?.nsPerRay;
  const p = rows.get(`port-plane-${prec}`)?.nsPerRay;
  if (s === undefined && p === undefined) {
    lines.push(`| ${label} | skipped (${note || 'no result'}) | — | — | — |`);
    return;
  }
  lines.push(
    `| ${label} | ${fmtNs(s)} | ${speed(jsNs(`batch-sphere-${prec}`), s)} | ${fmtNs(p)} | ${speed(jsNs(`batch-plane-${prec}`), p)} |`,
  );
}
portRow('C `ports/c/rayhit.h`, double', cRows, cNote, 'f64');
portRow('C `ports/c/rayhit.h`, float', cRows, cNote, 'f32');
portRow('Rust `ports/rust`, f64', rustRows, rustNote, 'f64');
portRow('Rust `ports/rust`, f32', rustRows, rustNote, 'f32');
portRow('Python `ports/python`', pyRows, pyNote, 'f64');

// Every implementation must agree on the number of hits, or the comparison is not fair.
const mismatches = [];
const expect = {
  sphere: js.get('batch-sphere-f64')?.hits,
  plane: js.get('batch-plane-f64')?.hits,
};
for (const [who, rows] of [
  ['C', cRows],
  ['Rust', rustRows],
]) {
  for (const [k, r] of /** @type {Map<string, { hits: number }>} */ (rows)) {
    const want = k.includes('sphere') ? expect.sphere : expect.plane;
    if (r.hits !== want) mismatches.push(`${who} ${k}: ${r.hits} hits, TypeScript ${want}`);
  }
}
for (const r of jsResults) {
  if (r.group.startsWith('textbook')) continue;
  const want = r.group.includes('sphere') ? expect.sphere : expect.plane;
  if (r.hits !== want) mismatches.push(`${r.name}: ${r.hits} hits, batch ${want}`);
}
lines.push('');
lines.push(
  mismatches.length
    ? `**Hit counts differ:** ${mismatches.join('; ')}.`
    : 'Every implementation found the same number of hits on the same rays.',
);

const table = lines.join('\n');
writeFileSync(`${build}results.md`, `${table}\n`);
console.log('');
for (const r of jsResults) {
  console.log(`${r.name.padEnd(40)} ${fmtNs(r.nsPerRay).padStart(8)} ns/ray  hits ${r.hits}`);
}
for (const [who, rows] of [
  ['C', cRows],
  ['Rust', rustRows],
  ['Python', pyRows],
]) {
  for (const [k, r] of /** @type {Map<string, { nsPerRay: number, hits: number }>} */ (rows)) {
    console.log(
      `${`${who} ${k}`.padEnd(40)} ${fmtNs(r.nsPerRay).padStart(8)} ns/ray  hits ${r.hits}`,
    );
  }
}
console.log('');
console.log(table);
console.error(`\nbench: table written to bench/build/results.md`);
if (mismatches.length) process.exitCode = 1;
