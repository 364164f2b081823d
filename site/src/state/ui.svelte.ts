// Page state that is not the scene: which section the reader is working in (its summary is the
// one announced to screen readers, so editing the ray does not read out every section at once).
import type { SectionId } from './presets';

class Ui {
  active: SectionId | 'code' | 'cheat' | 'pixels' | null = $state(null);
}

export const ui = new Ui();
