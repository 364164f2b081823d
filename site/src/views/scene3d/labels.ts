// HTML text labels over the canvas, positioned from projected coordinates. Text goes in with
// textContent and positions through the CSSOM (element.style), so a strict CSP (no inline
// styles, no innerHTML) holds.

import type { LabelSpec, RenderReport } from './SceneRenderer';

type LabelClass = LabelSpec['cls'];

/**
 * The width (px, border box) a label of class `cls` showing `text` takes; `sample` is a span of
 * that class in the overlay. Called only for a text not measured before.
 */
export type TextMeasure = (text: string, cls: LabelClass, sample: HTMLElement) => number;

/**
 * Label widths from canvas 2D text metrics in each class's computed font, cached per string.
 * Reading a span's offsetWidth after the frame's DOM writes forced a whole-page layout on every
 * input (the hit labels change text each time); measureText lays nothing out.
 */
export function canvasTextMeasure(doc: Document): TextMeasure {
  const ctx = doc.createElement('canvas').getContext('2d');
  const looks = new Map<LabelClass, { font: string; extra: number }>();
  const widths = new Map<string, number>();
  return (text, cls, sample) => {
    // No 2D canvas (very rare): the layout read, as before.
    if (!ctx) return sample.offsetWidth;
    const key = `${cls}|${text}`;
    const known = widths.get(key);
    if (known !== undefined) return known;
    let look = looks.get(cls);
    if (!look) {
      // Once per class: a style read (no layout) of a span that already has the class.
      const cs = getComputedStyle(sample);
      const px = (v: string): number => parseFloat(v) || 0;
      look = {
        font: `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`,
        extra:
          px(cs.paddingLeft) +
          px(cs.paddingRight) +
          px(cs.borderLeftWidth) +
          px(cs.borderRightWidth),
      };
      looks.set(cls, look);
    }
    ctx.font = look.font;
    // The labels' white-space: nowrap collapses runs of spaces ('hit  t = 2'); measureText does not.
    const shown = text.replace(/\s+/g, ' ').trim();
    const w = Math.ceil(ctx.measureText(shown).width + look.extra);
    // Every new t makes new strings: keep the cache from growing without bound.
    if (widths.size >= 2000) widths.clear();
    widths.set(key, w);
    return w;
  };
}

/** Line height (px): a label covering an earlier one moves a line down or up. */
const CROWD_Y = 16;
/** Box heights (px) of each kind of label (font size × 1.2 + padding), for overlap tests. */
const HEIGHT = { handle: 19, marker: 16, tick: 15, note: 16 } as const;
/** Vertical steps tried for a crowded label, nearest first: 0, +1, −1, +2, −2 … ±5 lines. */
const STEPS = [0, 1, -1, 2, -2, 3, -3, 4, -4, 5, -5];

/** Where each kind of label sits relative to its anchor (px): boxes and drawing agree. */
const OFFSET = {
  handle: { x: 9, y: -24 },
  marker: { x: 8, y: 8 },
  tick: { x: -14, y: 2 },
  note: { x: 6, y: -8 },
} as const;

/** What was last written to a label's span: a frame writes only what changed, reads nothing. */
interface Written {
  text: string;
  cls: string;
  colour: string;
  hidden: boolean;
  handle: string;
  x: string;
  y: string;
  margin: string;
  transform: string;
}

export class LabelLayer {
  private spans: HTMLSpanElement[] = [];
  private written: Written[] = [];
  private readonly measure: TextMeasure;
  /** The overlay's size (px), from the view's ResizeObserver: no layout read per frame. */
  private width = 0;
  private height = 0;

  constructor(
    private readonly root: HTMLElement,
    measure?: TextMeasure,
  ) {
    this.measure = measure ?? canvasTextMeasure(root.ownerDocument);
  }

  /** The overlay's size in CSS pixels (0 until known: labels are then not clamped). */
  setSize(width: number, height: number): void {
    this.width = width;
    this.height = height;
  }

  place(r: RenderReport): void {
    const doc = this.root.ownerDocument;
    while (this.spans.length < r.labels.length) {
      const s = doc.createElement('span');
      this.root.appendChild(s);
      this.spans.push(s);
      this.written.push({
        text: '',
        cls: '',
        colour: '',
        hidden: false,
        handle: '',
        x: '',
        y: '',
        margin: '',
        transform: '',
      });
    }
    const written = this.written;
    // Decided below, written once at the end (a span is not shown and hidden in one frame).
    const hidden = this.spans.map(() => true);
    // Nothing here reads layout: widths come from text metrics, the size from a ResizeObserver.
    const shown: Array<{
      i: number;
      s: HTMLSpanElement;
      text: string;
      o: { readonly x: number; readonly y: number };
      /** The anchor, in canvas pixels. */
      ax: number;
      ay: number;
      cls: keyof typeof OFFSET;
    }> = [];
    this.spans.forEach((s, i) => {
      const l = r.labels[i];
      const p = r.labelPoints[i];
      const w = written[i]!;
      if (!l || !p || !p.visible) return;
      if (w.text !== l.text) s.textContent = w.text = l.text;
      const cls = `label label-${l.cls}`;
      if (w.cls !== cls) s.className = w.cls = cls;
      if (w.colour !== l.colour) s.style.color = w.colour = l.colour;
      // Where the handle itself is, in canvas pixels: lets a browser test aim a drag at it.
      if (l.handle) {
        const x = p.x.toFixed(1); // the anchor, not the label's offset position
        const y = p.y.toFixed(1);
        if (w.handle !== l.handle) s.dataset.handle = w.handle = l.handle;
        if (w.x !== x) s.dataset.x = w.x = x;
        if (w.y !== y) s.dataset.y = w.y = y;
      } else if (w.handle) {
        delete s.dataset.handle;
        delete s.dataset.x;
        delete s.dataset.y;
        w.handle = w.x = w.y = '';
      }
      const o = OFFSET[l.cls];
      // The offset goes in the margin, so the transform stays the anchor (plus any nudge).
      const margin = `${o.y}px 0 0 ${o.x}px`;
      if (w.margin !== margin) s.style.margin = w.margin = margin;
      shown.push({ i, s, text: l.text, o, ax: p.x, ay: p.y, cls: l.cls });
    });
    const W = this.width;
    const H = this.height;
    const widths = shown.map(({ s, text, cls }) => this.measure(text, cls, s));
    type Box = { x: number; y: number; w: number; h: number };
    const placed: Box[] = [];
    // Handle dots are obstacles too: a label over a handle would hide what to grab.
    const dots: Box[] = shown
      .filter((l) => l.cls === 'handle')
      .map(({ ax, ay }) => ({ x: ax - 9, y: ay - 9, w: 18, h: 18 }));
    const hit = (a: Box, q: Box): boolean =>
      a.x < q.x + q.w + 4 && q.x < a.x + a.w + 4 && a.y < q.y + q.h && q.y < a.y + a.h;
    const covers = (a: Box, handle: boolean): boolean =>
      placed.some((q) => hit(a, q)) || (!handle && dots.some((q) => hit(a, q)));
    // Keep the text inside the view.
    const clampX = (x: number, w: number): number =>
      W > 0 ? Math.max(2, Math.min(x, W - w - 2)) : x;
    const clampY = (y: number, h: number): number =>
      H > 0 ? Math.max(2, Math.min(y, H - h - 2)) : y;
    shown.forEach(({ i: span, s, o, ax, ay, cls }, i) => {
      const w = widths[i] ?? 0;
      const h = HEIGHT[cls];
      const at = (x: number, y: number): Box => ({ x: clampX(x, w), y: clampY(y, h), w, h });
      let box = at(ax + o.x, ay + o.y);
      // A tick label that would cover anything is dropped: it is the least needed text.
      if (cls === 'tick' && covers(box, false)) return;
      if (cls === 'handle') {
        // Handle labels step right past one another (two handles can share a point).
        for (let k = 0; k < 6 && covers(box, true); k++) box = at(box.x + w + 6, box.y);
        // Pushed back over a dot by the view's right edge: to the left of the handle instead.
        const flip = at(ax - o.x - w - 6, box.y);
        if (box.x < ax + o.x && dots.some((q) => hit(box, q)) && !covers(flip, false)) box = flip;
      } else if (covers(box, false)) {
        // Other labels try lines below and above their anchor, then the same on its left.
        const left = ax - o.x - w;
        let free: Box | undefined;
        // The first free place, nearest line first (tried one by one, none built beyond it).
        search: for (const x of [ax + o.x, left])
          for (const k of STEPS) {
            const b = at(x, ay + o.y + k * CROWD_Y);
            if (!covers(b, false)) {
              free = b;
              break search;
            }
          }
        // With no free place a note goes (overlapping text reads as neither); a marker stays.
        if (!free && cls === 'note') return;
        box = free ?? box;
      }
      placed.push(box);
      hidden[span] = false;
      const transform = `translate(${(box.x - o.x).toFixed(1)}px, ${(box.y - o.y).toFixed(1)}px)`;
      const written = this.written[span]!;
      if (written.transform !== transform) s.style.transform = written.transform = transform;
    });
    this.spans.forEach((s, i) => {
      const w = written[i]!;
      if (w.hidden !== hidden[i]) s.hidden = w.hidden = hidden[i]!;
    });
  }

  clear(): void {
    for (const s of this.spans) s.remove();
    this.spans = [];
    this.written = [];
  }
}
