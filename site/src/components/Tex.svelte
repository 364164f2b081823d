<script module lang="ts">
  import { afterPaint } from './afterPaint';
  import { watchNear } from './nearness';

  // One ResizeObserver for every formula. It reports after the browser's own layout, so reading
  // scrollWidth there forces none; reading it right after each katex.render forced one layout
  // per formula, dozens per edit.
  // eslint-disable-next-line svelte/prefer-svelte-reactivity -- bookkeeping, read by no template
  const checks = new Map<Element, () => void>();
  let sizes: ResizeObserver | null = null;

  function sizeWatcher(): ResizeObserver {
    if (!sizes) {
      sizes = new ResizeObserver((entries) => {
        for (const e of entries) checks.get(e.target)?.();
      });
      // Fonts arriving widen formulas, not their lines: measure every formula again.
      document.fonts?.addEventListener('loadingdone', () => {
        for (const [el, check] of checks) remeasure(el, check);
      });
    }
    return sizes;
  }

  /** Measures `el` after the next layout (a newly observed element is always reported once). */
  function remeasure(el: Element, check: () => void): void {
    const o = sizeWatcher();
    checks.set(el, check);
    o.unobserve(el);
    o.observe(el);
  }

  // Formulas off the viewport (nearness.ts): an edit re-typesets them after the paint (a frame
  // later, one task for all). Until the observer first reports, a formula counts as near.
  const far = new WeakSet<Element>();

  function watch(el: Element): () => void {
    const stop = watchNear(el, (near) => {
      if (near) far.delete(el);
      else far.add(el);
    });
    return () => {
      stop();
      far.delete(el);
      checks.delete(el);
      sizes?.unobserve(el);
    };
  }
</script>

<script lang="ts">
  // Renders one TeX string with KaTeX into this element (DOM nodes from KaTeX's tree; no
  // innerHTML). Re-renders only when the string changes, replacing only the nodes whose part of
  // the formula changed (texDom.ts); off screen, after the paint.
  import { typesetInto, type TexNode } from './texDom';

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
  /** The KaTeX tree the element's content was built from (null: not built from one). */
  let built: TexNode | null = null;
  let failed = $state(false);
  // A formula wider than its line scrolls; a scrollable region must be reachable by keyboard.
  let scrolls = $state(false);

  const measure = (): void => {
    if (el) scrolls = el.scrollWidth > el.clientWidth + 1;
  };

  function typeset(target: HTMLElement): void {
    if (tex === rendered) return;
    rendered = tex;
    try {
      built = typesetInto(
        target,
        block ? `\\displaystyle ${tex}` : tex,
        {
          displayMode: display,
          trust: false,
          strict: 'error',
          throwOnError: true,
          output: 'htmlAndMathml',
        },
        built,
      );
      failed = false;
      if (block || display) remeasure(target, measure);
    } catch (err) {
      if (import.meta.env.DEV) throw err;
      // Production: show the source as plain text rather than a broken formula.
      target.textContent = tex;
      built = null;
      failed = true;
    }
  }

  const catchUp = (): void => {
    if (el) typeset(el);
  };

  $effect(() => {
    const target = el;
    if (!target) return;
    return watch(target);
  });

  $effect(() => {
    const target = el;
    if (!target || tex === rendered) return;
    void block;
    void display;
    // One job per formula, so the after-paint slices can stop between any two of them.
    if (far.has(target)) afterPaint(catchUp);
    else typeset(target);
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
