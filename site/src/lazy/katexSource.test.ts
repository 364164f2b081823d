// The page builds KaTeX from the TypeScript sources it ships (site/vite.config.ts: a smaller first
// chunk); the unit tests use the package's prebuilt bundle. Both must typeset every formula the
// page can show identically: every TeX line of every derivation, for the default scene and for
// every preset, inline and in display mode, with the page's KaTeX options. And the commands the
// build leaves out (trust-only) must appear in none of them, nor in any TeX the page's sources
// write.
import { expect, test } from 'vitest';
import katexDist from 'katex';
import { readFileSync, readdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { KATEX_TRUST_ONLY } from '../../vite.config';
import { texLines } from '../test-support/derivationSteps';

type Katex = typeof katexDist;

/** KaTeX's own entry module, with the version its build would have written in. */
async function katexFromSource(): Promise<Katex> {
  const pkg = (await import('katex/package.json')) as { version: string };
  (globalThis as { __VERSION__?: string }).__VERSION__ = pkg.version;
  // A variable specifier: the type checker must not follow it into KaTeX's sources.
  const entry = 'katex/katex.ts';
  return ((await import(/* @vite-ignore */ entry)) as { default: Katex }).default;
}

test('KaTeX built from its sources renders every derivation line as the prebuilt bundle does', async () => {
  const katexSrc = await katexFromSource();
  expect(katexSrc.version).toBe(katexDist.version);
  const lines = texLines();
  expect(lines.length).toBeGreaterThan(100);
  for (const tex of lines) {
    for (const displayMode of [false, true]) {
      const options = {
        displayMode,
        trust: false,
        strict: 'error',
        throwOnError: true,
        output: 'htmlAndMathml',
      } as const;
      const source = `\\displaystyle ${tex}`;
      expect(katexSrc.renderToString(source, options), tex).toBe(
        katexDist.renderToString(source, options),
      );
    }
  }
});

/** The command names (`\\href`, …) a KaTeX function module defines. */
function commandsOf(module: string): string[] {
  const katexDir = dirname(createRequire(import.meta.url).resolve('katex/package.json'));
  const source = readFileSync(join(katexDir, 'src', 'functions', `${module}.ts`), 'utf8');
  return [...source.matchAll(/names: \[([^\]]*)\]/g)].flatMap((m) =>
    [...(m[1] ?? '').matchAll(/"\\\\(\w+)"/g)].map((n) => `\\${n[1] ?? ''}`),
  );
}

/** Every .ts and .svelte source of the page (its static TeX lives there too). */
function pageSources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory()
      ? pageSources(join(dir, e.name))
      : /\.(ts|svelte)$/.test(e.name) && !e.name.endsWith('.test.ts')
        ? [join(dir, e.name)]
        : [],
  );
}

test('no formula of the page uses a command the build leaves out of KaTeX', () => {
  const left = KATEX_TRUST_ONLY.flatMap(commandsOf);
  // \href and \url, the four \html… commands, \includegraphics: the names were found.
  expect(left.length).toBe(7);
  const uses = (text: string, command: string): boolean =>
    new RegExp(`\\${command}(?![A-Za-z])`).test(text);
  for (const line of texLines()) {
    for (const command of left) expect(uses(line, command), `${command} in ${line}`).toBe(false);
  }
  const src = fileURLToPath(new URL('..', import.meta.url));
  for (const file of pageSources(src)) {
    // In a TS or Svelte string a TeX backslash is written twice.
    const text = readFileSync(file, 'utf8').replaceAll('\\\\', '\\');
    for (const command of left) expect(uses(text, command), `${command} in ${file}`).toBe(false);
  }
});
