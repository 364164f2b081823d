// The README's example is examples/quickstart.mjs, verbatim; running it prints what its
// comments say.
import { readFileSync } from 'node:fs';
import { afterEach, describe, expect, it, vi } from 'vitest';

const example = readFileSync(new URL('../../../examples/quickstart.mjs', import.meta.url), 'utf8');
const readme = readFileSync(new URL('../../../README.md', import.meta.url), 'utf8');

describe('README example', () => {
  afterEach(() => vi.restoreAllMocks());

  it('is shown in the README exactly as the file that runs', () => {
    expect(readme).toContain(example.trim());
  });

  it('prints what its comments promise', async () => {
    const logged: unknown[] = [];
    vi.spyOn(console, 'log').mockImplementation((x: unknown) => void logged.push(x));
    await import('../../../examples/quickstart.mjs');
    const promised = [...example.matchAll(/console\.log\(.*\); \/\/ (.*)$/gm)].map(
      // The comments are JavaScript literals written by us, not input: evaluating them is safe.
      (m) => new Function(`return (${m[1]});`)() as unknown,
    );
    expect(promised.length).toBe(3);
    expect(logged).toEqual(promised);
  });
});
