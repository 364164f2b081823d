<script lang="ts">
  import NumberField from './NumberField.svelte';
  import { NUM_SPECS } from '../state/scene';
  import { store } from '../state/store.svelte';
</script>

<fieldset class="range">
  <legend>Range [tMin, tMax]</legend>
  <div class="two">
    <NumberField
      path="range.tMin"
      spec={NUM_SPECS['range.tMin']}
      label="tMin"
      labelTex="tMin"
      value={store.current.range.tMin}
    />
    <NumberField
      path="range.tMax"
      spec={NUM_SPECS['range.tMax']}
      label="tMax (∞ allowed)"
      labelTex="tMax"
      value={store.current.range.tMax}
    />
  </div>
</fieldset>

<style>
  .range {
    border: 1px solid var(--border);
    border-radius: 0.4rem;
    padding: 0.3rem 0.5rem 0.5rem;
    margin: 0;
    min-width: 0;
  }
  legend {
    font-size: 0.9rem;
    padding: 0 0.25rem;
  }
  .two {
    display: grid;
    grid-template-columns: repeat(2, minmax(0, 1fr));
    gap: 0.35rem;
  }
</style>
