import type { SphereSteps } from 'rayhit';

/**
 * Said when the kernel scaled the problem first: squaring the numbers as given would overflow or
 * underflow, so some values written out at this scale show 0 or ∞ where the kernel's did not.
 */
export function scaledNote(s: SphereSteps): string {
  if (s.scaleD === 0 && s.scaleL === 0) return '';
  return ` (The library first multiplies D by 2^${s.scaleD} and L and r by 2^${s.scaleL} — exact, so every sign and root is kept — because squaring your numbers as given would overflow or underflow; the values written out here are divided back, and may show 0 or ∞ where the kernel's did not. The sign of Δ is the kernel's.)`;
}
