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

  let ro: ResizeObserver | null = null;
  let check: (() => void) | null = null;

  /** Re-measures when the line resizes and when fonts arrive (they widen the formula, not the line). */
  function watch(target: HTMLElement): void {
    if (!check) {
      const measure = () => (scrolls = target.scrollWidth > target.clientWidth + 1);
      check = measure;
      ro = new ResizeObserver(measure);
      ro.observe(target);
      document.fonts?.addEventListener('loadingdone', measure);
    }
    check();
  }

  $effect(() => () => {
    ro?.disconnect();
    if (check) document.fonts?.removeEventListener('loadingdone', check);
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
      if (block || display) watch(target);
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
