<script lang="ts">
  // Which colour is which term: symbol, colour and words together (never colour alone).
  import Tex from './Tex.svelte';
  import { TERM_NAME, sym, type Term } from '../derivation/colors';

  let { terms }: { terms: readonly Term[] } = $props();
</script>

<ul class="legend" aria-label="Colour key">
  {#each terms as term (term)}
    <li><Tex tex={sym(term)} /> <span>{TERM_NAME[term]}</span></li>
  {/each}
</ul>

<style>
  .legend {
    list-style: none;
    display: flex;
    flex-wrap: wrap;
    gap: 0.25rem 0.9rem;
    padding: 0;
    margin: 0.25rem 0 0.75rem;
    font-size: 0.85rem;
    color: var(--text-2);
  }
</style>
