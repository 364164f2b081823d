<script module lang="ts">
  // three.js is the largest dependency: its fetch starts when the first view is created, in
  // parallel with the page's first typesetting, not after the first layout has found a view on
  // screen. Every view shares the one import.
  type Scene3DModule = typeof import('../views/Scene3D.svelte');
  let scene3d: Promise<Scene3DModule> | null = null;
  function loadScene3D(): Promise<Scene3DModule> {
    scene3d ??= import('../views/Scene3D.svelte');
    return scene3d;
  }
</script>

<script lang="ts">
  // The 3D view, a separate chunk (three.js is the largest dependency, and the derivations do
  // not need it), mounted when it first comes near the viewport. While it is off screen it keeps
  // its last model, so a change elsewhere costs it no WebGL frame; it catches up as soon as it
  // is visible again.
  import { onMount, type Component } from 'svelte';
  import type { Propose, ViewModel } from '../views/types';
  import { store } from '../state/store.svelte';

  type Props = { model: ViewModel; propose: Propose; label: string };
  let { model, propose, label }: Props = $props();

  // A drag the store refused (out of range) is said next to the view it came from.
  let refusal: string | null = $state(null);
  const proposeHere: Propose = (path, value) => {
    propose(path, value);
    refusal = store.refusal;
  };

  let View: Component<Props> | null = $state.raw(null);
  let failed: string | null = $state(null);
  let visible = $state(false);
  let box: HTMLDivElement | undefined = $state();
  let last: ViewModel | null = null;

  const shown = $derived.by(() => {
    if (visible || last === null) last = model;
    return last;
  });

  // Fetch from the start, mount when near; a failed fetch is reported once the view is wanted.
  loadScene3D().catch(() => undefined);

  onMount(() => {
    if (!box) return;
    let started = false;
    const io = new IntersectionObserver(
      (entries) => {
        visible = entries.some((e) => e.isIntersecting);
        if (visible && !started) {
          started = true;
          loadScene3D().then(
            (m) => (View = m.default as Component<Props>),
            (e: unknown) => (failed = e instanceof Error ? e.message : String(e)),
          );
        }
      },
      { rootMargin: '200px 0px' },
    );
    io.observe(box);
    return () => io.disconnect();
  });
</script>

<div class="view3d" bind:this={box}>
  {#if View}
    <View model={shown} propose={proposeHere} {label} />
  {:else}
    <div class="placeholder">
      <p>{failed ? `The 3D view could not be loaded (${failed}).` : 'Loading the 3D view…'}</p>
    </div>
  {/if}
  {#if refusal}<p class="refusal" role="status">Not moved: {refusal}</p>{/if}
</div>

<style>
  .refusal {
    margin: 0.25rem 0 0;
    color: var(--error);
    font-size: 0.9rem;
  }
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
