<script lang="ts">
  import { store } from './state/store.svelte';
  import { ui } from './state/ui.svelte';
  import { onMount } from 'svelte';
  import RaySection from './sections/RaySection.svelte';
  import Deferred from './lazy/Deferred.svelte';
  import { LazySections } from './lazy/sections.svelte';
  import { whenFirstScreen } from './lazy/firstScreen';

  const TOC = [
    ['ray', 'Ray'],
    ['plane', 'Plane'],
    ['transform', 'Matrix'],
    ['sphere', 'Sphere'],
    ['geometric', 'Geometric'],
    ['precision', 'Precision'],
    ['pixels', 'Pixels'],
    ['code', 'Code'],
    ['cheat', 'Cheat sheet'],
  ] as const;

  const IDS = new Set<string>(TOC.map(([id]) => id));

  // The first screen is the introduction and section 1; every later section is its own chunk,
  // fetched once that screen is drawn and mounted top to bottom (lazy/sections.svelte.ts).
  const lazy = new LazySections([
    { id: 'plane', title: '2. Ray–plane', load: () => import('./sections/PlaneSection.svelte') },
    {
      id: 'transform',
      title: '3. Moving the plane with a matrix',
      load: () => import('./sections/TransformSection.svelte'),
    },
    { id: 'sphere', title: '4. Ray–sphere', load: () => import('./sections/SphereSection.svelte') },
    {
      id: 'geometric',
      title: '5. The geometric view',
      load: () => import('./sections/GeometricSection.svelte'),
    },
    {
      id: 'precision',
      title: '6. Precision',
      load: () => import('./sections/PrecisionSection.svelte'),
    },
    {
      id: 'pixels',
      title: '7. From formulas to pixels',
      load: () => import('./sections/Pixels.svelte'),
    },
    { id: 'code', title: '8. The code', load: () => import('./sections/CodeSection.svelte') },
    {
      id: 'cheat',
      title: '9. Cheat sheet: every case',
      load: () => import('./sections/CheatSheet.svelte'),
    },
  ]);

  /** A hash that names a section is a place on the page, not a scene. */
  const sectionOf = (hash: string): string | null => {
    const id = hash.startsWith('#') ? hash.slice(1) : hash;
    return IDS.has(id) ? id : null;
  };

  // Set by the reader's own scrolling, so a late re-scroll never takes them somewhere else.
  let readerMoved = false;

  /**
   * Brings `id` (and every section above it) in, then shows it where the browser's own jump to
   * the fragment would have put it had it been there from the start.
   */
  function goTo(id: string): void {
    if (!lazy.has(id)) return;
    readerMoved = false;
    void lazy.ensure(id).then(() => {
      if (!readerMoved && sectionOf(location.hash) === id)
        document.getElementById(id)?.scrollIntoView({ block: 'start' });
    });
  }

  const initial = sectionOf(location.hash);
  if (initial === null) store.loadFromHash(location.hash);

  onMount(() => {
    const moved = (): void => {
      readerMoved = true;
    };
    const input = ['wheel', 'touchstart', 'keydown', 'pointerdown'] as const;
    for (const type of input) window.addEventListener(type, moved, { passive: true });
    // A link pasted into the address bar of an open page (or Back/Forward) changes only the
    // hash: a scene is loaded, a section (the header's links) is scrolled to with the scene kept.
    const onhash = (): void => {
      const id = sectionOf(location.hash);
      if (id === null) store.loadFromHash(location.hash);
      else goTo(id);
    };
    window.addEventListener('hashchange', onhash);
    if (initial !== null) goTo(initial);
    const ray = document.getElementById('ray');
    const loaded = ray ? whenFirstScreen(ray).then(() => lazy.all()) : lazy.all();
    // Last, when idle: what the page fetches only on demand, so it works offline (lazy/offline.ts;
    // if even its chunk cannot be fetched, the page stays as it is: online only).
    const offline = (): Promise<void> => import('./lazy/offline').then((m) => m.warmForOffline());
    void loaded.then(offline).catch(() => undefined);
    return () => {
      for (const type of input) window.removeEventListener(type, moved);
      window.removeEventListener('hashchange', onhash);
    };
  });

  // The section the reader is in decides which summary is announced (see state/ui.svelte.ts).
  function track(e: Event): void {
    const el = e.target instanceof Element ? e.target.closest('section[id]') : null;
    const id = el?.id;
    if (id && IDS.has(id)) ui.active = id as typeof ui.active;
  }
</script>

<a class="skip" href="#ray">Skip to the first section</a>
<header class="top">
  <a class="brand" href="#ray" aria-label="rayhit, back to the start">rayhit</a>
  <nav class="fade-x" aria-label="Sections">
    <ul>
      {#each TOC as [id, name] (id)}
        <li><a href="#{id}">{name}</a></li>
      {/each}
    </ul>
  </nav>
</header>

<main onfocusin={track} onpointerdown={track}>
  <div class="intro">
    <h1>Where a ray meets a plane or a sphere</h1>
    <p class="lede">
      Two of the oldest formulas in graphics, derived step by step with your numbers, every edge
      case one click away — and the same formulas as tested code in TypeScript, GLSL, C, Rust and
      Python. Drag the handles in the 3D views, or type into any field; the derivations, plots and
      the link in the address bar follow.
    </p>
    <p class="reset">
      <button type="button" onclick={() => store.reset()}>Reset the scene</button>
      <span>The link in the address bar always holds the current scene: share it.</span>
    </p>
    {#if store.notice}
      <div class="notice" role="alert">
        <p>{store.notice}</p>
        <button type="button" onclick={() => store.dismissNotice()}>Dismiss</button>
      </div>
    {/if}
  </div>
  <RaySection />
  {#each lazy.sections as section (section.id)}
    <Deferred {section} near={(id) => void lazy.ensure(id)} />
  {/each}
</main>
<footer class="foot">
  <p>
    rayhit — every number on this page comes from the library in <code>packages/rayhit</code>; the
    page only draws it. Numerics after Haines, Günther and Akenine-Möller, “Precision Improvements
    for Ray/Sphere Intersection”, <cite>Ray Tracing Gems</cite>, ch. 7.
  </p>
</footer>

<style>
  .skip {
    position: absolute;
    left: 0.5rem;
    top: -3rem;
    background: #fff;
    padding: 0.4rem 0.6rem;
    z-index: 20;
  }
  .skip:focus {
    top: 0.5rem;
  }
  .top {
    position: sticky;
    top: 0;
    z-index: 10;
    display: flex;
    gap: 1rem;
    align-items: center;
    padding: 0.4rem 1rem;
    background: rgba(255, 255, 255, 0.96);
    border-bottom: 1px solid var(--border);
  }
  .brand {
    font-weight: 700;
    color: var(--text);
    text-decoration: none;
    font-size: 1.05rem;
  }
  nav {
    overflow-x: auto;
    min-width: 0;
  }
  nav ul {
    list-style: none;
    display: flex;
    gap: 0.1rem;
    margin: 0;
    padding: 0;
    white-space: nowrap;
  }
  nav a {
    display: inline-block;
    padding: 0.45rem 0.5rem;
    color: var(--text-2);
    text-decoration: none;
    font-size: 0.92rem;
    border-radius: 0.3rem;
  }
  nav a:hover {
    background: var(--panel);
    text-decoration: underline;
  }
  main {
    max-width: 88rem;
    margin: 0 auto;
  }
  .intro {
    padding: 1.5rem 1rem 1rem;
  }
  h1 {
    font-size: clamp(1.6rem, 4vw, 2.4rem);
    margin: 0 0 0.5rem;
  }
  .lede {
    max-width: 44rem;
    font-size: 1.08rem;
    color: var(--text-2);
    margin: 0;
  }
  .reset {
    display: flex;
    flex-wrap: wrap;
    gap: 0.5rem 1rem;
    align-items: center;
    margin: 1rem 0 0;
    color: var(--muted);
    font-size: 0.92rem;
  }
  .reset button {
    font: inherit;
    min-height: 2.25rem;
    padding: 0.2rem 0.75rem;
    border: 1px solid var(--border-strong);
    border-radius: 0.3rem;
    background: #fff;
    color: var(--text);
    cursor: pointer;
  }
  .notice {
    margin-top: 1rem;
    display: flex;
    gap: 1rem;
    align-items: center;
    justify-content: space-between;
    border: 2px solid var(--error);
    border-radius: 0.4rem;
    padding: 0.5rem 0.75rem;
    background: #fff5f5;
    max-width: 44rem;
  }
  .notice p {
    margin: 0;
  }
  .notice button {
    font: inherit;
    min-height: 2.25rem;
    padding: 0.2rem 0.75rem;
    border: 1px solid var(--border-strong);
    border-radius: 0.3rem;
    background: #fff;
    cursor: pointer;
  }
  .foot {
    border-top: 1px solid var(--border);
    padding: 1rem;
    color: var(--muted);
    font-size: 0.9rem;
    max-width: 88rem;
    margin: 0 auto;
  }
  @media (min-width: 1000px) {
    .intro {
      padding: 2.5rem 2rem 1rem;
    }
  }
</style>
