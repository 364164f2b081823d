<script lang="ts">
  // A vector as three labelled number fields under one legend (the term's symbol and colour).
  import NumberField from './NumberField.svelte';
  import Tex from './Tex.svelte';
  import { AXES, VEC_SPECS, type VecPath, type Vec } from '../state/scene';

  let { path, value, legend, tex }: { path: VecPath; value: Vec; legend: string; tex?: string } =
    $props();
  const spec = $derived(VEC_SPECS[path]);
</script>

<fieldset class="vec">
  <legend>
    {#if tex}<Tex {tex} />{/if}
    <span>{legend}</span>
  </legend>
  <div class="xyz">
    {#each AXES as axis (axis)}
      <NumberField
        path={`${path}.${axis}`}
        {spec}
        label={axis}
        labelTex={`${legend} ${spec.name}.${axis}`}
        value={value[axis]}
      />
    {/each}
  </div>
</fieldset>

<style>
  .vec {
    border: 1px solid var(--border);
    border-radius: 0.4rem;
    padding: 0.3rem 0.5rem 0.5rem;
    margin: 0;
    min-width: 0;
  }
  legend {
    padding: 0 0.25rem;
    font-size: 0.9rem;
    display: flex;
    gap: 0.35rem;
    align-items: baseline;
  }
  .xyz {
    display: grid;
    grid-template-columns: repeat(3, minmax(0, 1fr));
    gap: 0.35rem;
  }
</style>
