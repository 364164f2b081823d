<script lang="ts">
  import { tick } from 'svelte';
  import { PRESETS, type Preset } from '../state/presets';
  import { store } from '../state/store.svelte';
  import { sceneLink } from '../state/url';

  const SECTION_NAME: Record<Preset['section'], string> = {
    ray: 'ray',
    plane: 'ray–plane',
    transform: 'matrix',
    sphere: 'ray–sphere',
    geometric: 'geometric',
    precision: 'precision',
  };

  /** A plain click loads the scene in place; any other (new tab, window, download) is the link's. */
  function follow(e: MouseEvent, p: Preset): void {
    if (e.defaultPrevented || e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey || e.altKey)
      return;
    e.preventDefault();
    void load(p);
  }

  async function load(p: Preset): Promise<void> {
    store.load(p);
    await tick();
    const heading = document.getElementById(`${p.section}-title`);
    if (heading) {
      heading.setAttribute('tabindex', '-1');
      heading.focus({ preventScroll: true });
      heading.scrollIntoView({ block: 'start' });
    }
  }
</script>

<section id="cheat" class="section" aria-labelledby="cheat-title">
  <h2 id="cheat-title">9. Cheat sheet: every case</h2>
  <p class="prose">
    Each row is a scene and a link to it: choose it to load it and jump to its derivation, or open,
    copy or share it like any link. The reason is the name the library (and every port) returns.
  </p>
  <div class="wrap">
    <!-- svelte-ignore a11y_no_redundant_roles (display: block on a phone drops implicit table roles) -->
    <table role="table">
      <!-- svelte-ignore a11y_no_redundant_roles (display: block on a phone drops implicit table roles) -->
      <thead role="rowgroup">
        <!-- svelte-ignore a11y_no_redundant_roles (display: block on a phone drops implicit table roles) -->
        <tr role="row">
          <th role="columnheader" scope="col">case</th>
          <th role="columnheader" scope="col">condition</th>
          <th role="columnheader" scope="col">result</th>
          <th role="columnheader" scope="col">reason</th>
          <th role="columnheader" scope="col">section</th>
        </tr>
      </thead>
      <!-- svelte-ignore a11y_no_redundant_roles (display: block on a phone drops implicit table roles) -->
      <tbody role="rowgroup">
        {#each PRESETS as p (p.id)}
          <!-- svelte-ignore a11y_no_redundant_roles (display: block on a phone drops implicit table roles) -->
          <tr role="row" class:current={store.presetId === p.id}>
            <th role="rowheader" scope="row">
              <a
                href={sceneLink(p.scene, location)}
                data-cheat={p.id}
                aria-current={store.presetId === p.id ? 'true' : undefined}
                onclick={(e) => follow(e, p)}
              >
                {p.title}
              </a>
            </th>
            <td role="cell" data-label="condition">{p.condition}</td>
            <td role="cell" data-label="result">{p.result}</td>
            <td role="cell" class="name" data-label="reason"><code>{p.reason}</code></td>
            <td role="cell" class="name" data-label="section">{SECTION_NAME[p.section]}</td>
          </tr>
        {/each}
      </tbody>
    </table>
  </div>
</section>

<style>
  .wrap {
    overflow-x: auto;
  }
  table {
    border-collapse: collapse;
    font-size: 0.92rem;
    min-width: 40rem;
    width: 100%;
  }
  th,
  td {
    text-align: left;
    vertical-align: top;
    border-bottom: 1px solid var(--border);
    padding: 0.35rem 0.5rem;
  }
  /* A name (no-real-roots, ray–sphere) broke at its hyphen or dash: keep each on one line. */
  td.name {
    white-space: nowrap;
  }
  /* A phone gets one card per case; the explicit roles keep it a table for assistive tech. */
  @media (max-width: 640px) {
    table {
      min-width: 0;
    }
    thead {
      position: absolute;
      width: 1px;
      height: 1px;
      overflow: hidden;
      clip-path: inset(50%);
    }
    tbody,
    tr,
    th,
    td {
      display: block;
    }
    tr {
      border: 1px solid var(--border);
      border-radius: 0.4rem;
      margin: 0 0 0.5rem;
      padding: 0.25rem 0.5rem;
    }
    th,
    td {
      border: none;
      padding: 0.1rem 0;
    }
    td::before {
      content: attr(data-label) ': ';
      color: var(--muted);
      font-size: 0.85rem;
    }
  }
  tr.current {
    background: var(--highlight);
  }
  /* A link (underlined, the page's focus ring), tall enough to tap on a phone. */
  a {
    display: inline-block;
    font-weight: 600;
    color: var(--accent);
    padding: 0.35rem 0;
    text-decoration: underline;
    text-underline-offset: 0.15em;
  }
  a:hover {
    text-decoration-thickness: 2px;
  }
</style>
