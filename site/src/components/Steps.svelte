<script lang="ts">
  // A derivation: each step's symbolic line, the same line with the reader's numbers, and why.
  import Tex from './Tex.svelte';
  import { Held } from './held.svelte';
  import type { Step } from '../derivation/types';

  let { steps, caseLabel }: { steps: readonly Step[]; caseLabel?: string } = $props();

  // A list off screen shows its last steps until the after-paint catch-up: an input then runs
  // none of its items' updates (a section's lists below the fold change with every input).
  const held = new Held(() => ({ steps, caseLabel }));
  const shown = $derived(held.value);
  const label = $derived(shown.caseLabel);
</script>

<ol class="steps" {@attach held.track}>
  {#each shown.steps as step (step.id)}
    <li class:decides={step.decides}>
      <h4>
        {step.title}
        {#if step.decides && label}<span class="case">current case: {label}</span>{/if}
      </h4>
      <div class="line sym"><Tex tex={step.sym} block /></div>
      <div class="line num"><span class="tag">your numbers</span><Tex tex={step.num} block /></div>
      <p class="why">{step.why}</p>
    </li>
  {/each}
</ol>

<style>
  .steps {
    list-style: none;
    padding: 0;
    margin: 0;
    display: grid;
    gap: 0.6rem;
  }
  li {
    border: 1px solid var(--border);
    border-radius: 0.5rem;
    padding: 0.5rem 0.75rem;
    background: #fff;
    min-width: 0;
    /* Each step its own paint and layout island: a formula changing in one step repaints that
       step, not every step of the page (the page's one paint layer re-walked 9000 px each edit). */
    contain: content;
  }
  li.decides {
    background: var(--highlight);
    border-color: var(--highlight-border);
    border-left-width: 5px;
  }
  h4 {
    margin: 0 0 0.2rem;
    font-size: 0.95rem;
    display: flex;
    flex-wrap: wrap;
    gap: 0.5rem;
    align-items: baseline;
  }
  .case {
    font-size: 0.8rem;
    font-weight: 600;
    border: 1px solid var(--highlight-border);
    border-radius: 1rem;
    padding: 0 0.5rem;
  }
  .line {
    min-width: 0;
  }
  .line {
    text-align: center;
    padding: 0.15rem 0;
  }
  .num {
    display: grid;
    grid-template-columns: minmax(0, 1fr);
    gap: 0;
  }
  .tag {
    text-align: left;
  }
  @media (min-width: 560px) {
    .num {
      grid-template-columns: 6.5rem minmax(0, 1fr) 6.5rem;
      align-items: center;
      gap: 0.5rem;
    }
  }
  .tag {
    font-size: 0.7rem;
    text-transform: uppercase;
    letter-spacing: 0.04em;
    color: var(--muted);
  }
  .why {
    margin: 0.2rem 0 0;
    font-size: 0.92rem;
    color: var(--text-2);
  }
</style>
