<script lang="ts" generics="P extends Record<string, unknown>">
  // A component loaded when it is wanted (see later.ts). Until then the placeholder snippet is
  // shown; it receives the attachment that marks the element whose nearness starts the load.
  import { onMount, type Component, type Snippet } from 'svelte';
  import { wanted } from './later';

  let {
    load,
    props,
    placeholder,
  }: {
    load: () => Promise<{ default: Component<P> }>;
    props: P;
    placeholder: Snippet<[(el: Element) => void, string | null]>;
  } = $props();

  let Loaded: Component<P> | null = $state.raw(null);
  let failed: string | null = $state(null);
  let target: Element | null = null;

  const mark = (el: Element): void => {
    target = el;
  };

  onMount(() => {
    let alive = true;
    const start = target ? wanted(target) : Promise.resolve();
    start
      .then(() => load())
      .then(
        (m) => {
          if (alive) Loaded = m.default;
        },
        (e: unknown) => {
          if (alive) failed = e instanceof Error ? e.message : String(e);
        },
      );
    return () => {
      alive = false;
    };
  });
</script>

{#if Loaded}
  <Loaded {...props} />
{:else}
  {@render placeholder(mark, failed)}
{/if}
