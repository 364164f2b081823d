<script lang="ts">
  import Later from '../components/Later.svelte';
  import { SectionScene } from '../components/sectionScene.svelte';
  import NumberField from '../components/NumberField.svelte';
  import PresetButtons from '../components/PresetButtons.svelte';
  import Summary from '../components/Summary.svelte';
  import { precisionTable, VARIANT_LABEL, CORRECT_ULPS } from '../derivation/precision';
  // The exact BigInt oracle, only needed here: this section loads after the first screen, so it
  // comes in the same chunk and the table is complete when it first shows.
  import * as oracle from '../../../vectors/oracle';
  import { plain } from '../derivation/fmt';
  import { precisionScene } from '../state/precision';
  import { NUM_SPECS } from '../state/scene';
  import { store } from '../state/store.svelte';

  const view = new SectionScene(['ray', 'sphere', 'precision']);

  const loadPair = () => import('../views/PrecisionPair.svelte');

  const ps = $derived(precisionScene(view.scene));
  const rows = $derived(precisionTable(ps, oracle));
  /**
   * One distance for the table and the pair of images: the pair's slider (the section's one
   * slider; the field above is its number path) sets it, rounded as a slider step shows it.
   */
  function setDistance(d: number): void {
    store.set('precision.distance', Math.min(1e8, Math.max(1, Number(d.toPrecision(3)))));
  }

  const VERDICT: Record<string, string> = {
    correct: 'correct',
    'wrong-t': 'wrong t',
    'false-miss': 'false miss',
    'false-hit': 'false hit',
    unknown: '…',
  };

  const summary = $derived.by(() => {
    const bad = rows.filter((r) => r.verdict !== 'correct' && r.verdict !== 'unknown');
    if (rows.length === 0) return 'The direction is zero: there is no scene to measure.';
    return bad.length === 0
      ? `At ${plain(view.scene.precision.distance)} radii every variant is within ${CORRECT_ULPS} ulps of the exact t.`
      : `At ${plain(view.scene.precision.distance)} radii: ${bad.map((r) => `${r.variant} ${r.precision} ${VERDICT[r.verdict]}`).join(', ')}.`;
  });
</script>

<section id="precision" class="section" {@attach view.track} aria-labelledby="precision-title">
  <h2 id="precision-title">6. Precision</h2>
  <div class="prose">
    <p>
      Every formula above is exact on paper. In floating point, b² − 4ac subtracts two numbers that
      are both about |L|²: for a small sphere far away they agree in almost every digit, and the
      difference — the only part that matters — is made of rounding errors. Here is your ray with a
      sphere of your radius pushed along it, computed four ways, in float64 and in float32 (as a GPU
      does), against the exact answer (BigInt rationals, from <code>vectors/oracle.ts</code>). Set
      how far away in the field below, or with the slider above the pair of images: they are one
      distance, for the table and the images.
    </p>
  </div>
  <div class="precision-controls">
    <NumberField
      path="precision.distance"
      spec={NUM_SPECS['precision.distance']}
      label="distance (radii, 1 … 1e8)"
      labelTex="distance in radii"
      value={store.current.precision.distance}
    />
    <NumberField
      path="precision.offset"
      spec={NUM_SPECS['precision.offset']}
      label="sideways offset h/r"
      labelTex="offset h over r"
      value={store.current.precision.offset}
    />
  </div>
  <PresetButtons section="precision" />
  <Summary section="precision" text={summary} />
  <p class="caption" id="precision-caption">
    Your ray and a sphere of radius {plain(view.scene.sphere.radius)} at {plain(
      view.scene.precision.distance,
      4,
    )} radii: computed t against the exact t; error in t units and in ulps of the exact t in that precision
  </p>
  <!-- svelte-ignore a11y_no_noninteractive_tabindex (a scrolling region must be reachable by keyboard) -->
  <div
    class="table-wrap fade-x"
    role="region"
    aria-label="Precision results, scrolls sideways"
    tabindex="0"
  >
    <table aria-describedby="precision-caption">
      <thead>
        <tr>
          <th scope="col">formula</th>
          <th scope="col">precision</th>
          <th scope="col">result</th>
          <th scope="col">computed t</th>
          <th scope="col">exact t</th>
          <th scope="col">|error|</th>
          <th scope="col">error (ulps)</th>
          <th scope="col">verdict</th>
        </tr>
      </thead>
      <tbody>
        {#each rows as row (row.variant + row.precision)}
          <tr class={row.verdict}>
            <th scope="row">{VARIANT_LABEL[row.variant]}</th>
            <td>{row.precision === 'f64' ? 'float64' : 'float32'}</td>
            <td>{row.reason}</td>
            <td class="n">{row.reason === 'hit' ? plain(row.t, 'exact') : '—'}</td>
            <td class="n">
              {row.exact === null
                ? '…'
                : Number.isNaN(row.exact)
                  ? row.exactReason
                  : plain(row.exact, 'exact')}
            </td>
            <td class="n">
              {row.ulps === null || row.exact === null
                ? '—'
                : plain(Math.abs(row.t - row.exact), 3)}
            </td>
            <td class="n">{row.ulps === null ? '—' : plain(row.ulps, 3)}</td>
            <td><span class="verdict">{VERDICT[row.verdict]}</span></td>
          </tr>
        {/each}
      </tbody>
    </table>
  </div>
  <h3 class="sub">Seen: the textbook and the RTG formula in float32, one ray per pixel</h3>
  <Later
    load={loadPair}
    props={{ distance: store.current.precision.distance, onDistance: setDistance }}
  >
    {#snippet placeholder(mark, failed)}
      <p class="pair-wait" {@attach mark}>
        {failed ? `The pair could not be loaded (${failed}).` : 'Loading the pair of images…'}
      </p>
    {/snippet}
  </Later>
  <div class="prose">
    <p>
      The stable roots fix the subtraction −b ± √Δ (the smaller root no longer cancels), but the
      discriminant still cancels. The RTG form computes it as a·(r² − |L − (b′/a)D|²): the
      subtraction that matters is now between numbers the size of r², not of |L|², and in float64 it
      stays correct all the way to 1e8 radii. Float32 runs out of digits much sooner: at 4096 radii
      the textbook discriminant has nothing left (the "float32 failure" case). RTG is not magic
      there either — L − (b′/a)D still subtracts two numbers the size of the distance, so once a
      float32 ulp at that distance nears r (around 10⁶–10⁷ radii) it fails too; that is where you
      need float64 or a camera-relative scene.
    </p>
  </div>
</section>

<style>
  .precision-controls {
    display: grid;
    grid-template-columns: minmax(0, 1fr);
    gap: 0.5rem;
    max-width: 48rem;
  }
  @media (min-width: 700px) {
    .precision-controls {
      grid-template-columns: 11rem 11rem;
      align-items: end;
    }
  }
  /* The pair's own box (two squares side by side, controls, captions and note), so the page
     does not move when it arrives; measured at 320–1440 px wide. */
  .pair-wait {
    box-sizing: content-box;
    max-width: 48rem;
    aspect-ratio: 2 / 1;
    margin: 0;
    padding-bottom: 24rem;
    color: var(--muted);
  }
  @media (min-width: 480px) {
    .pair-wait {
      padding-bottom: 17rem;
    }
  }
  @media (min-width: 700px) {
    .pair-wait {
      padding-bottom: 14rem;
    }
  }
  .table-wrap {
    overflow-x: auto;
    margin: 0.5rem 0 1rem;
  }
  table {
    border-collapse: collapse;
    font-size: 0.9rem;
    min-width: 44rem;
  }
  .caption {
    color: var(--muted);
    margin: 0.5rem 0 0;
    font-size: 0.9rem;
  }
  th,
  td {
    text-align: left;
    border-bottom: 1px solid var(--border);
    padding: 0.3rem 0.5rem;
  }
  td.n {
    font-variant-numeric: tabular-nums;
    font-family: ui-monospace, monospace;
    font-size: 0.85rem;
  }
  .verdict {
    font-weight: 600;
  }
  tr.wrong-t .verdict,
  tr.false-miss .verdict,
  tr.false-hit .verdict {
    color: var(--miss);
  }
  tr.correct .verdict {
    color: var(--hit);
  }
  tr.wrong-t,
  tr.false-miss,
  tr.false-hit {
    background: var(--highlight);
  }
</style>
