import type { Term } from './colors';

/** One derivation step: the same line symbolically and with the reader's numbers. */
export interface Step {
  readonly id: string;
  /** What the step does, e.g. "Substitute the ray" (plain text). */
  readonly title: string;
  /** Symbolic TeX. */
  readonly sym: string;
  /** The same line with the current numbers (TeX built only from fmt output). */
  readonly num: string;
  /** One sentence: why this step is allowed or what it shows (plain text). */
  readonly why: string;
  /** Terms whose colours appear in the step (for its legend). */
  readonly terms: readonly Term[];
  /** True for the step that decides the current case (highlighted). */
  readonly decides?: boolean;
}
