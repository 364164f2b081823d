// The whole test suite, in the order a failure is cheapest to find: lint, types, generated
// files, unit and property tests, the ports, then the built page in Chromium.
//
//   npm test                  everything
//   npm test -- lint ports    only the steps whose names start with these words
//
// A port whose toolchain is missing is reported loudly as skipped on a developer's machine;
// under CI (CI=true) a missing toolchain is a failure.

import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const ci = process.env.CI === 'true' || process.env.CI === '1';

function has(command, args = ['--version']) {
  const r = spawnSync(command, args, { stdio: 'ignore' });
  return r.status === 0;
}

const python = process.env.PYTHON ?? 'python3';
const pythonTools = () => has(python, ['-c', 'import pytest, hypothesis, mypy, ruff, numpy']);
const chromium = () => existsSync(process.env.CHROMIUM_PATH ?? '/usr/bin/chromium');

/** name, command, and what it needs (a check that returns false when a toolchain is missing). */
const steps = [
  ['lint: eslint', 'npx', ['eslint', '.', '--max-warnings=0']],
  ['lint: prettier', 'npx', ['prettier', '--check', '.']],
  ['types: library, vectors, bench', 'npm', ['run', '--silent', 'typecheck']],
  [
    'types: site (svelte-check)',
    'npx',
    ['svelte-check', '--tsconfig', 'site/tsconfig.json', '--fail-on-warnings'],
  ],
  [
    'vectors: checked-in files equal a fresh generation',
    'npx',
    ['tsx', 'vectors/generate.ts', '--check'],
  ],
  ['unit and property tests (vitest)', 'npx', ['vitest', 'run']],
  ['ports: C', 'bash', ['ports/c/test.sh'], () => has('gcc')],
  ['ports: Rust', 'bash', ['ports/rust/test.sh'], () => has('cargo')],
  ['ports: Python', 'bash', ['ports/python/test.sh'], pythonTools],
  ['build: site', 'npm', ['run', '--silent', 'build']],
  ['ports: GLSL in Chromium', 'bash', ['ports/glsl/test.sh'], chromium],
  [
    'browser tests (Chromium)',
    'npx',
    ['vitest', 'run', '--config', 'site/e2e/vitest.config.ts'],
    chromium,
  ],
];

const only = process.argv.slice(2);
const selected = only.length
  ? steps.filter(([name]) => only.some((w) => name.startsWith(w)))
  : steps;
const results = [];

for (const [name, command, args, needs] of selected) {
  if (needs && !needs()) {
    const msg = `MISSING TOOLCHAIN for "${name}"`;
    if (ci) {
      console.error(`\n✗ ${msg}: a failure under CI (.ci/run installs it)`);
      results.push([name, 'failed (toolchain missing)']);
    } else {
      console.error(`\n!!! ${msg}: SKIPPED. Install it to run this step (see README).`);
      results.push([name, 'SKIPPED (toolchain missing)']);
    }
    continue;
  }
  console.log(`\n▶ ${name}: ${command} ${args.join(' ')}`);
  const started = Date.now();
  const r = spawnSync(command, args, { cwd: root, stdio: 'inherit', env: process.env });
  const seconds = ((Date.now() - started) / 1000).toFixed(1);
  results.push([
    name,
    r.status === 0
      ? `passed (${seconds} s)`
      : `failed (exit ${r.status ?? r.signal}, ${seconds} s)`,
  ]);
}

console.log('\nSummary');
for (const [name, status] of results)
  console.log(`  ${status.startsWith('passed') ? '✓' : '✗'} ${name}: ${status}`);
const passed = results.filter(([, s]) => s.startsWith('passed')).length;
const failed = results.filter(([, s]) => s.startsWith('failed')).length;
const skipped = results.length - passed - failed;
console.log(`steps: ${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ''}`);
process.exit(failed ? 1 : 0);
