<script module lang="ts">
  // The real source files — the very ones the tests run — imported at build time (?raw),
  // fetched when this section is first shown (or ahead, by lazy/offline.ts), highlighted by a
  // lazily loaded Prism.
  import { loadHighlighter } from '../components/highlight';

  type Loader = () => Promise<string>;
  // Only files that exist are matched, so a port that is not there yet simply has no tab.
  const files = import.meta.glob<string>(
    [
      '../../../packages/rayhit/src/kernel/plane.ts',
      '../../../packages/rayhit/src/kernel/sphere.ts',
      '../../../packages/rayhit/src/plane.ts',
      '../../../packages/rayhit/src/sphere.ts',
      '../../../ports/glsl/rayhit.glsl',
      '../../../ports/c/rayhit.h',
      '../../../ports/rust/src/plane.rs',
      '../../../ports/rust/src/sphere.rs',
      '../../../ports/python/src/rayhit/*.py',
    ],
    { query: '?raw', import: 'default' },
  ) as Record<string, Loader>;

  /** Every listing and the highlighter, loaded now, so the page works offline (lazy/offline.ts). */
  export function preloadCode(): Promise<unknown> {
    return Promise.all([...Object.values(files).map((load) => load()), loadHighlighter()]);
  }
</script>

<script lang="ts">
  import { onMount } from 'svelte';
  import { tokenize, type Lang, type Tok } from '../components/highlight';
  import vectorStats from 'virtual:vector-stats';

  // Tab ids → keys of the last test run's results (written by `npm test`, read at build time).
  const RUN_KEYS: Record<string, 'typescript' | 'glsl' | 'c' | 'rust' | 'python'> = {
    ts: 'typescript',
    glsl: 'glsl',
    c: 'c',
    rust: 'rust',
    python: 'python',
  };

  function runLine(id: string | undefined): string {
    const key = id ? RUN_KEYS[id] : undefined;
    const run = key ? vectorStats?.runs[key] : undefined;
    if (!run) return 'Vector run: no `npm test` ran before this build, so no count is shown.';
    const verdict = run.failed === 0 ? 'all passed' : `${run.failed} failed`;
    return `Vector run before this build (${run.at}): ${run.passed} checks passed, ${verdict}.`;
  }

  interface Tab {
    id: string;
    name: string;
    lang: Lang;
    files: { path: string; load: Loader }[];
  }

  const LANGS: { id: string; name: string; lang: Lang; match: RegExp }[] = [
    { id: 'ts', name: 'TypeScript', lang: 'typescript', match: /packages\/rayhit\/src\/.*\.ts$/ },
    { id: 'glsl', name: 'GLSL', lang: 'glsl', match: /ports\/glsl\/.*\.glsl$/ },
    { id: 'c', name: 'C', lang: 'c', match: /ports\/c\/.*\.h$/ },
    { id: 'rust', name: 'Rust', lang: 'rust', match: /ports\/rust\/.*\.rs$/ },
    { id: 'python', name: 'Python', lang: 'python', match: /ports\/python\/.*\.py$/ },
  ];

  const tabs: Tab[] = LANGS.map((l) => ({
    id: l.id,
    name: l.name,
    lang: l.lang,
    files: Object.entries(files)
      .filter(([p]) => l.match.test(p))
      .map(([p, load]) => ({ path: p.replace(/^(\.\.\/)+/, ''), load }))
      // The kernels first (…/kernel/…), then the wrappers built on them.
      .sort(
        (a, b) =>
          Number(!a.path.includes('/kernel/')) - Number(!b.path.includes('/kernel/')) ||
          a.path.localeCompare(b.path),
      ),
  })).filter((t) => t.files.length > 0);

  let selected = $state(0);
  let fileIndex = $state(0);
  let code = $state('');
  let tokens: Tok[] = $state.raw([]);
  let status = $state('');
  let visible = $state(false);
  let root: HTMLElement | undefined = $state();

  const tab = $derived(tabs[selected]);
  const file = $derived(tab?.files[Math.min(fileIndex, (tab?.files.length ?? 1) - 1)]);

  onMount(() => {
    if (!root) return;
    // Load sources and Prism only when the section comes near the viewport.
    const io = new IntersectionObserver(
      (entries) => {
        if (entries.some((e) => e.isIntersecting)) {
          visible = true;
          io.disconnect();
        }
      },
      { rootMargin: '400px' },
    );
    io.observe(root);
    return () => io.disconnect();
  });

  $effect(() => {
    const f = file;
    const t = tab;
    if (!visible || !f || !t) return;
    let cancelled = false;
    f.load().then(async (text) => {
      if (cancelled) return;
      code = text;
      tokens = [text];
      const toks = await tokenize(text, t.lang);
      if (!cancelled) tokens = toks;
    });
    return () => {
      cancelled = true;
    };
  });

  function select(i: number): void {
    selected = (i + tabs.length) % tabs.length;
    fileIndex = 0;
  }

  function onTabKey(e: KeyboardEvent): void {
    const keys: Record<string, number> = { ArrowRight: 1, ArrowLeft: -1 };
    if (e.key in keys) select(selected + (keys[e.key] ?? 0));
    else if (e.key === 'Home') select(0);
    else if (e.key === 'End') select(tabs.length - 1);
    else return;
    e.preventDefault();
    document.getElementById(`code-tab-${tabs[selected]?.id}`)?.focus();
  }

  async function copy(): Promise<void> {
    try {
      await navigator.clipboard.writeText(code);
      status = `Copied ${file?.path ?? ''}.`;
    } catch {
      status = 'Copying is not allowed here; select the code and copy it by hand.';
    }
  }

  const lines = $derived(code === '' ? 0 : code.split('\n').length);
</script>

{#snippet render(list: Tok[])}{#each list as t, i (i)}{#if typeof t === 'string'}{t}{:else}<span
        class="token {t.type} {t.alias}"
      >
        {@render render(t.content)}
      </span>{/if}{/each}{/snippet}

<section id="code" class="section" aria-labelledby="code-title" bind:this={root}>
  <h2 id="code-title">8. The code</h2>
  <p class="prose">
    These are the files the tests run, imported into this page when it was built — not copies. The
    names match the derivation: <code>denom</code>, <code>numer</code>, <code>halfB</code>,
    <code>disc</code>, <code>t0</code>, <code>t1</code>.
  </p>
  {#if vectorStats}
    <p class="prose vectors">
      Every implementation here is run against the same {vectorStats.cases} shared test vectors ({vectorStats.sphere}
      sphere, {vectorStats.plane} plane cases in <code>vectors/rayhit-vectors.json</code>, generated
      by an exact oracle) by <code>npm test</code>.
    </p>
  {/if}
  {#if tabs.length === 0}
    <p>No source files were found at build time.</p>
  {:else}
    <div class="tabs" role="tablist" aria-label="Language" tabindex="-1" onkeydown={onTabKey}>
      {#each tabs as t, i (t.id)}
        <button
          type="button"
          role="tab"
          id="code-tab-{t.id}"
          aria-selected={i === selected}
          aria-controls="code-panel"
          tabindex={i === selected ? 0 : -1}
          onclick={() => select(i)}
        >
          {t.name}
        </button>
      {/each}
    </div>
    <div id="code-panel" role="tabpanel" aria-labelledby="code-tab-{tab?.id}">
      <div class="bar">
        {#if tab && tab.files.length > 1}
          <label>
            file
            <select bind:value={fileIndex}>
              {#each tab.files as f, i (f.path)}
                <option value={i}>{f.path}</option>
              {/each}
            </select>
          </label>
        {:else}
          <code class="path">{file?.path}</code>
        {/if}
        <span class="lines">{lines} lines</span>
        <button type="button" class="copy" onclick={copy} disabled={code === ''}>Copy</button>
        <span class="status" aria-live="polite">{status}</span>
      </div>
      <p class="run">{runLine(tab?.id)}</p>
      <!-- svelte-ignore a11y_no_noninteractive_tabindex -->
      <pre
        tabindex="0"
        role="region"
        aria-label="Source of {file?.path}"
        class:waiting={code === ''}><code>{@render render(tokens)}</code></pre>
    </div>
  {/if}
</section>

<style>
  .run {
    margin: 0.4rem 0;
    font-size: 0.9rem;
    color: var(--muted, inherit);
  }
  .tabs {
    display: flex;
    flex-wrap: wrap;
    gap: 0.25rem;
    border-bottom: 1px solid var(--border);
  }
  [role='tab'] {
    font: inherit;
    min-height: 2.5rem;
    padding: 0.3rem 0.9rem;
    border: 1px solid var(--border);
    border-bottom: none;
    border-radius: 0.4rem 0.4rem 0 0;
    background: var(--panel);
    color: var(--text);
    cursor: pointer;
  }
  [role='tab'][aria-selected='true'] {
    background: #fff;
    font-weight: 700;
    border-color: var(--border-strong);
  }
  .bar {
    display: flex;
    flex-wrap: wrap;
    gap: 0.75rem;
    align-items: center;
    padding: 0.5rem 0;
  }
  .lines,
  .status {
    color: var(--muted);
    font-size: 0.85rem;
  }
  .copy,
  select {
    font: inherit;
    min-height: 2.25rem;
    padding: 0.2rem 0.75rem;
    border: 1px solid var(--border-strong);
    border-radius: 0.3rem;
    background: #fff;
    color: var(--text);
  }
  .copy {
    cursor: pointer;
  }
  /* The listing's box is there before its source arrives, so nothing below it moves then. */
  pre.waiting {
    min-height: 36rem;
  }
  pre {
    margin: 0;
    max-height: 36rem;
    overflow: auto;
    padding: 0.75rem;
    background: #fafbfc;
    border: 1px solid var(--border);
    border-radius: 0.4rem;
    font-size: 0.85rem;
    line-height: 1.45;
    color: #1f2328;
    tab-size: 2;
  }
  /* Token colours, each ≥ 4.5:1 on the code background. */
  pre :global(.token.comment),
  pre :global(.token.prolog),
  pre :global(.token.doc-comment) {
    color: #57606a;
    font-style: italic;
  }
  pre :global(.token.keyword),
  pre :global(.token.directive),
  pre :global(.token.macro) {
    color: #a40e26;
  }
  pre :global(.token.string),
  pre :global(.token.char) {
    color: #0a3069;
  }
  pre :global(.token.number),
  pre :global(.token.boolean),
  pre :global(.token.constant) {
    color: #0550ae;
  }
  pre :global(.token.function),
  pre :global(.token.class-name) {
    color: #6639ba;
  }
  pre :global(.token.operator),
  pre :global(.token.punctuation) {
    color: #3b4048;
  }
  pre :global(.token.builtin),
  pre :global(.token.type),
  pre :global(.token.attribute) {
    color: #116329;
  }
</style>
