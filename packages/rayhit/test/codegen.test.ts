import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { generate } from '../scripts/gen-f32.js';

describe('generated float32 kernels', () => {
  for (const [file, solver] of [
    ['sphere', 'solveSphere'],
    ['plane', 'solvePlane'],
  ] as const) {
    it(`${file}.f32.ts equals a fresh generation from ${file}.ts`, async () => {
      const checkedIn = readFileSync(
        new URL(`../src/kernel/${file}.f32.ts`, import.meta.url),
        'utf8',
      );
      expect(checkedIn).toBe(await generate(file, solver));
    });
  }
});
