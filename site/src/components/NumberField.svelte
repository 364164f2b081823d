<script lang="ts">
  // One labelled number. Typing valid text updates the scene through the validated setter;
  // invalid text (empty, 1,5, 0x10, NaN, out of range) shows why, sets aria-invalid and leaves
  // the scene — and the URL — as they were. Arrow keys step (Shift: a tenth of the step).
  import { untrack } from 'svelte';
  import { store } from '../state/store.svelte';
  import { parseFieldText, type Path, type Spec } from '../state/scene';

  let {
    path,
    spec,
    label,
    value,
    labelTex,
  }: {
    path: Path;
    spec: Spec;
    /** Visible label text, e.g. "x" or "radius r". */
    label: string;
    value: number;
    /** Accessible name override, e.g. "O.x". */
    labelTex?: string;
  } = $props();

  const uid = $props.id();
  const shown = (x: number) => (x === Infinity ? '∞' : Object.is(x, -0) ? '-0' : String(x));

  let text = $state('');
  let error: string | null = $state(null);
  let lastValue: number | null = null;

  // The value as this field writes it: a change elsewhere in the scene (every field's value is
  // read from the one scene) leaves it equal, so the effect below does not run for it.
  const valueText = $derived(shown(value));

  // Follow the scene when it changes from elsewhere (a drag, a preset, a step key).
  $effect(() => {
    void valueText;
    const v = untrack(() => value);
    untrack(() => {
      if (lastValue !== null && Object.is(v, lastValue)) return;
      lastValue = v;
      const parsed = parseFieldText(text, spec);
      if (!(parsed.ok && Object.is(parsed.value, v))) text = shown(v);
      error = null;
    });
  });

  const name = $derived(labelTex ?? `${spec.name}.${label}`);

  function commit(next: number): void {
    const err = store.set(path, next);
    error = err;
  }

  function oninput(e: Event & { currentTarget: HTMLInputElement }): void {
    text = e.currentTarget.value;
    const parsed = parseFieldText(text, spec, name);
    if (!parsed.ok) {
      error = parsed.error;
      return;
    }
    lastValue = parsed.value;
    commit(parsed.value);
  }

  function decimals(step: number): number {
    const s = String(step);
    const i = s.indexOf('.');
    return i < 0 ? 0 : s.length - i - 1;
  }

  function onkeydown(e: KeyboardEvent): void {
    if (e.key === 'Escape' && error !== null) {
      // Back to the value the scene still has.
      text = shown(value);
      error = null;
      return;
    }
    if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
    e.preventDefault();
    if (!Number.isFinite(value)) return;
    const step = e.shiftKey ? spec.step / 10 : spec.step;
    const raw = value + (e.key === 'ArrowUp' ? step : -step);
    // Round to the step's decimals so 0.1 + 0.2 shows as 0.3; tiny values keep their digits.
    const d = decimals(step);
    const next = Math.abs(raw) >= 10 ** -d ? Number(raw.toFixed(d)) : raw;
    const clamped = Math.min(spec.max, Math.max(spec.min, next));
    commit(clamped);
    if (error !== null) return;
    // Write the field now, while layout is clean: setting a focused input's value later, after
    // the formulas changed, makes the browser lay out the whole page to place the caret.
    text = shown(clamped);
    lastValue = clamped;
    (e.currentTarget as HTMLInputElement).value = text;
  }
</script>

<span class="field" class:invalid={error !== null}>
  <label for="{uid}-input">{label}</label>
  <input
    id="{uid}-input"
    type="text"
    inputmode="decimal"
    autocomplete="off"
    spellcheck="false"
    aria-label={name}
    aria-invalid={error !== null}
    aria-describedby={error !== null ? `${uid}-err` : undefined}
    value={text}
    {oninput}
    {onkeydown}
  />
  {#if error !== null}
    <span class="err" id="{uid}-err" role="alert">{error}</span>
  {/if}
</span>

<style>
  .field {
    display: inline-flex;
    flex-direction: column;
    gap: 0.1rem;
    min-width: 0;
  }
  label {
    font-size: 0.8rem;
    color: var(--muted);
  }
  input {
    font: inherit;
    font-variant-numeric: tabular-nums;
    width: 100%;
    min-width: 4.5rem;
    min-height: 2.25rem;
    padding: 0.25rem 0.4rem;
    border: 1px solid var(--border-strong);
    border-radius: 0.3rem;
    background: #fff;
    color: var(--text);
  }
  input:focus-visible {
    outline: 3px solid var(--focus);
    outline-offset: 1px;
  }
  .invalid input {
    border-color: var(--error);
    border-width: 2px;
  }
  .err {
    font-size: 0.8rem;
    color: var(--error);
    max-width: 16rem;
  }
</style>
