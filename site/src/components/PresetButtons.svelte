<script lang="ts">
  // One button per case of this section; loading a preset is one validated scene change.
  import { PRESETS, type SectionId } from '../state/presets';
  import { store } from '../state/store.svelte';

  let { section, label = 'Try a case' }: { section: SectionId; label?: string } = $props();
  const presets = $derived(PRESETS.filter((p) => p.section === section));
</script>

<div class="presets" role="group" aria-label={label}>
  <span class="label">{label}:</span>
  {#each presets as p (p.id)}
    <button
      type="button"
      aria-pressed={store.presetId === p.id}
      data-preset={p.id}
      title={p.condition}
      onclick={() => store.load(p)}
    >
      {p.title}
    </button>
  {/each}
</div>

<style>
  .presets {
    display: flex;
    flex-wrap: wrap;
    gap: 0.35rem;
    align-items: center;
    margin: 0.5rem 0;
  }
  .label {
    font-size: 0.85rem;
    color: var(--muted);
  }
  button {
    font: inherit;
    font-size: 0.85rem;
    min-height: 2.25rem;
    padding: 0.2rem 0.6rem;
    border: 1px solid var(--border-strong);
    border-radius: 1rem;
    background: #fff;
    color: var(--text);
    cursor: pointer;
  }
  button[aria-pressed='true'] {
    background: var(--accent);
    border-color: var(--accent);
    color: #fff;
  }
  button:focus-visible {
    outline: 3px solid var(--focus);
    outline-offset: 2px;
  }
</style>
