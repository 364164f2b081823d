<script lang="ts">
  // The 3D view, loaded after the first render: three.js is the largest dependency, and the
  // derivations and numbers do not need it. Until it arrives a placeholder keeps the space.
  import { onMount, type Component } from 'svelte';
  import type { Propose, ViewModel } from '../views/types';

  type Props = { model: ViewModel; propose: Propose; label: string };
  let { model, propose, label }: Props = $props();

  let View: Component<Props> | null = $state.raw(null);
  let failed: string | null = $state(null);

  let shared: Promise<Component<Props>> | null = null;
  function load(): Promise<Component<Props>> {
    shared ??= import('../views/Scene3D.svelte').then((m) => m.default as Component<Props>);
    return shared;
  }

  onMount(() => {
    load().then(
      (c) => (View = c),
      (e: unknown) => (failed = e instanceof Error ? e.message : String(e)),
    );
  });
</script>

{#if View}
  <View {model} {propose} {label} />
{:else}
  <div class="placeholder">
    <p>{failed ? `The 3D view could not be loaded (${failed}).` : 'Loading the 3D view…'}</p>
  </div>
{/if}

<style>
  .placeholder {
    aspect-ratio: 16 / 10;
    display: grid;
    place-items: center;
    border: 1px dashed var(--border-strong);
    border-radius: 0.4rem;
    color: var(--muted);
    background: var(--panel);
  }
</style>
