// HTML text labels over the canvas, positioned from projected coordinates. Text goes in with
// textContent and positions through the CSSOM (element.style), so a strict CSP (no inline
// styles, no innerHTML) holds.

import type { RenderReport } from './SceneRenderer';

/** How close (px) two labels may sit before the later one is pushed down a line. */
const CROWD_X = 56;
const CROWD_Y = 15;

export class LabelLayer {
  private spans: HTMLSpanElement[] = [];

  constructor(private readonly root: HTMLElement) {}

  place(r: RenderReport): void {
    const doc = this.root.ownerDocument;
    while (this.spans.length < r.labels.length) {
      const s = doc.createElement('span');
      this.root.appendChild(s);
      this.spans.push(s);
    }
    const placed: Array<{ x: number; y: number }> = [];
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
      let y = p.y;
      // Handles keep their spot; other labels step down past any label they would cover.
      if (l.cls !== 'handle')
        for (
          let k = 0;
          k < 6 && placed.some((q) => Math.abs(q.x - p.x) < CROWD_X && Math.abs(q.y - y) < CROWD_Y);
          k++
        )
          y += CROWD_Y;
      placed.push({ x: p.x, y });
      s.style.transform = `translate(${p.x.toFixed(1)}px, ${y.toFixed(1)}px)`;
    });
  }

  clear(): void {
    for (const s of this.spans) s.remove();
    this.spans = [];
  }
}
