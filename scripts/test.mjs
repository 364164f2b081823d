// The whole test suite, in the order a failure is cheapest to find: lint, types, generated
// files, unit and property tests, the ports, then the built page in Chromium.
//
//   npm test                  everything
//   npm test -- lint ports    only the steps whose names start with these words
//
// A port whose toolchain is missing is reported loudly as skipped on a developer's machine;
// under CI (CI=true) a missing toolchain is a failure.

import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { stripVTControlCharacters } from 'node:util';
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
  ['types: library, vectors, bench, browser tests', 'npm', ['run', '--silent', 'typecheck']],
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
  ['unit and property tests (vitest)', 'npx', ['vitest', 'run'], undefined, 'typescript'],
  ['ports: C', 'bash', ['ports/c/test.sh'], () => has('gcc'), 'c'],
  ['ports: Rust', 'bash', ['ports/rust/test.sh'], () => has('cargo'), 'rust'],
  ['ports: Python', 'bash', ['ports/python/test.sh'], pythonTools, 'python'],
  ['ports: GLSL in Chromium', 'bash', ['ports/glsl/test.sh'], chromium, 'glsl'],
  ['build: site', 'npm', ['run', '--silent', 'build']],
  [
    'browser tests (Chromium)',
    'npx',
    ['vitest', 'run', '--config', 'site/e2e/vitest.config.ts'],
    chromium,
  ],
];

// Each port's vector runner prints "vectors: N passed, M failed"; the Code section of the page
// shows the last run's counts (read at build time from .test-results/vectors.json).
const VECTOR_LINE = /^(?:\S+ )?vectors: (\d+) passed, (\d+) failed/m;
const vectorResults = {};

/** Runs a command, echoing its output, and resolves with its exit code and stdout. */
function run(command, args) {
  return new Promise((resolve) => {
    const child = spawn(command, args, {
      cwd: root,
      env: process.env,
      stdio: ['ignore', 'pipe', 'inherit'],
    });
    let out = '';
    child.stdout.on('data', (chunk) => {
      process.stdout.write(chunk);
      out += chunk;
    });
    child.on('close', (code, signal) => resolve({ status: code, signal, out }));
  });
}

const only = process.argv.slice(2);
const selected = only.length
  ? steps.filter(([name]) => only.some((w) => name.startsWith(w)))
  : steps;
const results = [];

for (const [name, command, args, needs, vectorsKey] of selected) {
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
  const r = await run(command, args);
  const m = vectorsKey ? VECTOR_LINE.exec(stripVTControlCharacters(r.out)) : null;
  if (m) {
    vectorResults[vectorsKey] = {
      passed: Number(m[1]),
      failed: Number(m[2]),
      at: new Date().toISOString(),
    };
    mkdirSync(`${root}.test-results`, { recursive: true });
    writeFileSync(
      `${root}.test-results/vectors.json`,
      JSON.stringify(vectorResults, null, 2) + '\n',
    );
  }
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
