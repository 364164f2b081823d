<script lang="ts">
  // A section's one-line summary; only the section the reader is working in announces it, so
  // editing the ray does not read out every section at once. `hit` colours it, when given.
  import type { SectionId } from '../state/presets';
  import { ui } from '../state/ui.svelte';

  let { section, text, hit }: { section: SectionId; text: string; hit?: boolean } = $props();
</script>

<p
  class="summary"
  class:hit={hit === true}
  class:miss={hit === false}
  aria-live={ui.active === section ? 'polite' : 'off'}
>
  {text}
</p>
