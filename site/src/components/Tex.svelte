<script module lang="ts">
  // One ResizeObserver for every formula. It reports after the browser's own layout, so reading
  // scrollWidth there forces none; reading it right after each katex.render forced one layout
  // per formula, dozens per edit.
  // eslint-disable-next-line svelte/prefer-svelte-reactivity -- bookkeeping, read by no template
  const checks = new Map<Element, () => void>();
  let observer: ResizeObserver | null = null;

  function watcher(): ResizeObserver {
    if (!observer) {
      observer = new ResizeObserver((entries) => {
        for (const e of entries) checks.get(e.target)?.();
      });
      // Fonts arriving widen formulas, not their lines: measure every formula again.
      document.fonts?.addEventListener('loadingdone', () => {
        for (const [el, check] of checks) remeasure(el, check);
      });
    }
    return observer;
  }

  /** Measures `el` after the next layout (a newly observed element is always reported once). */
  function remeasure(el: Element, check: () => void): void {
    const o = watcher();
    checks.set(el, check);
    o.unobserve(el);
    o.observe(el);
  }

  function forget(el: Element): void {
    checks.delete(el);
    observer?.unobserve(el);
  }
</script>

<script lang="ts">
  // Renders one TeX string with KaTeX into this element (katex.render builds DOM nodes; no
  // innerHTML). Re-renders only when the string changes.
  import katex from 'katex';

  let {
    tex,
    display = false,
    block = false,
    label,
  }: {
    tex: string;
    /** KaTeX display mode: centred, never wraps (scrolls when too wide). */
    display?: boolean;
    /** A display-style formula in inline mode, so a narrow screen wraps it at = and +. */
    block?: boolean;
    label?: string;
  } = $props();

  let el: HTMLElement | undefined = $state();
  let rendered: string | null = null;
  let failed = $state(false);
  // A formula wider than its line scrolls; a scrollable region must be reachable by keyboard.
  let scrolls = $state(false);

  // The element handed to the shared observer, so the teardown can let it go.
  let watched: HTMLElement | null = null;
  const measure = (): void => {
    if (watched) scrolls = watched.scrollWidth > watched.clientWidth + 1;
  };

  $effect(() => () => {
    if (watched) forget(watched);
  });

  $effect(() => {
    const target = el;
    if (!target || tex === rendered) return;
    rendered = tex;
    try {
      katex.render(block ? `\\displaystyle ${tex}` : tex, target, {
        displayMode: display,
        trust: false,
        strict: 'error',
        throwOnError: true,
        output: 'htmlAndMathml',
      });
      failed = false;
      if (block || display) {
        watched = target;
        remeasure(target, measure);
      }
    } catch (err) {
      if (import.meta.env.DEV) throw err;
      // Production: show the source as plain text rather than a broken formula.
      target.textContent = tex;
      failed = true;
    }
  });
</script>

<!-- svelte-ignore a11y_no_noninteractive_tabindex (only when it scrolls: keyboard users must reach the overflow) -->
<span
  bind:this={el}
  tabindex={scrolls ? 0 : undefined}
  class="tex"
  class:display
  class:block
  class:tex-error={failed}
  aria-label={label}
  role={label ? 'math' : undefined}
></span>

<style>
  .tex {
    max-width: 100%;
  }
  .display {
    display: block;
    overflow-x: auto;
    overflow-y: hidden;
    padding: 0.15rem 0;
  }
  .block {
    display: block;
    max-width: 100%;
    overflow-x: auto;
    overflow-y: hidden;
    line-height: 2;
  }
  .tex-error {
    font-family: ui-monospace, monospace;
    color: #8a1c1c;
  }
</style>
