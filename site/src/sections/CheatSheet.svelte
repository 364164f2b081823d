<script lang="ts">
  import { tick } from 'svelte';
  import { PRESETS, type Preset } from '../state/presets';
  import { store } from '../state/store.svelte';

  const SECTION_NAME: Record<Preset['section'], string> = {
    ray: 'ray',
    plane: 'ray–plane',
    transform: 'matrix',
    sphere: 'ray–sphere',
    geometric: 'geometric',
    precision: 'precision',
  };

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
  <h2 id="cheat-title">Cheat sheet: every case</h2>
  <p class="prose">
    Each row is a scene; choose it to load it and jump to its derivation. The reason is the name the
    library (and every port) returns.
  </p>
  <div class="wrap">
    <table>
      <thead>
        <tr>
          <th scope="col">case</th>
          <th scope="col">condition</th>
          <th scope="col">result</th>
          <th scope="col">reason</th>
          <th scope="col">section</th>
        </tr>
      </thead>
      <tbody>
        {#each PRESETS as p (p.id)}
          <tr class:current={store.presetId === p.id}>
            <th scope="row">
              <button type="button" data-cheat={p.id} onclick={() => load(p)}>{p.title}</button>
            </th>
            <td>{p.condition}</td>
            <td>{p.result}</td>
            <td><code>{p.reason}</code></td>
            <td>{SECTION_NAME[p.section]}</td>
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
  tr.current {
    background: var(--highlight);
  }
  button {
    font: inherit;
    font-weight: 600;
    color: var(--accent);
    background: none;
    border: none;
    padding: 0.2rem 0;
    min-height: 2rem;
    text-align: left;
    text-decoration: underline;
    cursor: pointer;
  }
</style>
