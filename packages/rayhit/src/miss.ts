import { REASONS, type Miss, type MissReason } from './types.js';

// One frozen miss object per reason: a miss carries no per-call data, so sharing is safe.
const MISSES: readonly Miss[] = REASONS.map((reason) =>
  Object.freeze({
    hit: false as const,
    reason: (reason === 'hit' ? 'invalid-input' : reason) as MissReason,
  }),
);

/** The miss result for a reason code (1…6). */
export function miss(code: number): Miss {
  return MISSES[code] ?? (MISSES[6] as Miss);
}
