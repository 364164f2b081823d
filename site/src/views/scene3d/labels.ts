// HTML text labels over the canvas, positioned from projected coordinates. Text goes in with
// textContent and positions through the CSSOM (element.style), so a strict CSP (no inline
// styles, no innerHTML) holds.

import type { RenderReport } from './SceneRenderer';

/** Line height (px): a label covering an earlier one moves down by this much. */
const CROWD_Y = 15;

/** Where each kind of label sits relative to its anchor (px): boxes and drawing agree. */
const OFFSET = {
  handle: { x: 9, y: -24 },
  marker: { x: 8, y: 8 },
  tick: { x: -14, y: 2 },
  note: { x: 6, y: -8 },
} as const;

export class LabelLayer {
  private spans: HTMLSpanElement[] = [];
  private measured = new WeakMap<HTMLSpanElement, { key: string; w: number }>();

  constructor(private readonly root: HTMLElement) {}

  place(r: RenderReport): void {
    const doc = this.root.ownerDocument;
    while (this.spans.length < r.labels.length) {
      const s = doc.createElement('span');
      this.root.appendChild(s);
      this.spans.push(s);
    }
    // Writes first, then one round of reads (widths), then the positions: a single layout.
    const shown: Array<{
      s: HTMLSpanElement;
      o: { readonly x: number; readonly y: number };
      x: number;
      y: number;
      handle: boolean;
      tick: boolean;
    }> = [];
    this.spans.forEach((s, i) => {
      const l = r.labels[i];
      const p = r.labelPoints[i];
      if (!l || !p || !p.visible) {
        s.hidden = true;
        return;
      }
      s.hidden = false;
      if (s.textContent !== l.text) s.textContent = l.text;
      const cls = `label label-${l.cls}`;
      if (s.className !== cls) s.className = cls;
      s.style.color = l.colour;
      // Where the handle itself is, in canvas pixels: lets a browser test aim a drag at it.
      if (l.handle) {
        s.dataset.handle = l.handle;
        s.dataset.x = p.x.toFixed(1); // the anchor, not the label's offset position
        s.dataset.y = p.y.toFixed(1);
      } else if (s.dataset.handle) {
        delete s.dataset.handle;
        delete s.dataset.x;
        delete s.dataset.y;
      }
      const o = OFFSET[l.cls];
      // The offset goes in the margin, so the transform stays the anchor (plus any nudge).
      const margin = `${o.y}px 0 0 ${o.x}px`;
      if (s.style.margin !== margin) s.style.margin = margin;
      shown.push({
        s,
        o,
        x: p.x + o.x,
        y: p.y + o.y,
        handle: l.cls === 'handle',
        tick: l.cls === 'tick',
      });
    });
    const W = this.root.clientWidth;
    const H = this.root.clientHeight;
    // Measure only labels whose text or class changed (a read forces layout; orbiting doesn't).
    const widths = shown.map(({ s }) => {
      const key = `${s.className}|${s.textContent ?? ''}`;
      const known = this.measured.get(s);
      if (known && known.key === key) return known.w;
      const w = s.offsetWidth;
      this.measured.set(s, { key, w });
      return w;
    });
    const placed: Array<{ x: number; y: number; w: number }> = [];
    // Handle dots are obstacles too: a label over a handle would hide what to grab.
    const dots = shown
      .filter((l) => l.handle)
      .map(({ x, y }) => ({ x: x - OFFSET.handle.x - 9, y: y - OFFSET.handle.y - 8, w: 18 }));
    const hit = (x: number, y: number, w: number, q: { x: number; y: number; w: number }) =>
      x < q.x + q.w + 4 && q.x < x + w + 4 && Math.abs(q.y - y) < CROWD_Y;
    const covers = (x: number, y: number, w: number, handle: boolean): boolean =>
      placed.some((q) => hit(x, y, w, q)) || (!handle && dots.some((q) => hit(x, y, w, q)));
    // Keep the text inside the view.
    const clampX = (x: number, w: number): number =>
      W > 0 ? Math.max(2, Math.min(x, W - w - 2)) : x;
    const clampY = (y: number): number => (H > 0 ? Math.max(2, Math.min(y, H - 18)) : y);
    shown.forEach(({ s, o, x: x0, y: y0, handle, tick }, i) => {
      const w = widths[i] ?? 0;
      let x = clampX(x0, w);
      let y = clampY(y0);
      // A tick label that would cover anything is dropped: it is the least needed text.
      if (tick && covers(x, y, w, false)) {
        s.hidden = true;
        return;
      }
      // Handle labels step right past one another (two handles can share a point); other
      // labels step down past any label they would cover.
      for (let k = 0; k < 6 && covers(x, y, w, handle); k++) {
        if (handle) x = clampX(x + w + 6, w);
        else y = clampY(y + CROWD_Y);
      }
      placed.push({ x, y, w });
      s.style.transform = `translate(${(x - o.x).toFixed(1)}px, ${(y - o.y).toFixed(1)}px)`;
    });
  }

  clear(): void {
    for (const s of this.spans) s.remove();
    this.spans = [];
  }
}
