import { describe, expect, it } from 'vitest';
import { LabelLayer } from './labels';
import type { LabelSpec, RenderReport, ScreenPoint } from './SceneRenderer';

// A minimal stand-in for the DOM the layer touches: createElement, appendChild, textContent,
// className, hidden, dataset and style (CSSOM). No innerHTML exists on it, so a test passing
// here also shows the layer never needs it; no layout read (offsetWidth, clientWidth) exists on
// it either, so a passing test shows the layer reads none.
class FakeSpan {
  textContent: string | null = '';
  className = '';
  hidden = false;
  dataset: Record<string, string> = {};
  style: { color: string; transform: string; margin: string } = {
    color: '',
    transform: '',
    margin: '',
  };
  remove(): void {}
}
/** The fake text width: 7 px a character. */
const textWidth = (text: string | null): number => (text ?? '').length * 7;
function fakeRoot(width: number, height: number) {
  const children: FakeSpan[] = [];
  const measured: string[] = [];
  const root = {
    children,
    measured,
    ownerDocument: { createElement: () => new FakeSpan() },
    appendChild: (s: FakeSpan) => children.push(s),
    /** A layer on this root, sized like the view, measuring text with textWidth. */
    layer(): LabelLayer {
      const layer = new LabelLayer(root as unknown as HTMLElement, (text) => {
        measured.push(text);
        return textWidth(text);
      });
      layer.setSize(width, height);
      return layer;
    },
  };
  return root;
}
const at = (x: number, y: number): ScreenPoint => ({ x, y, visible: true });
const spec = (text: string, cls: LabelSpec['cls'] = 'marker', extra = {}): LabelSpec => ({
  text,
  anchor: { x: 0, y: 0, z: 0 },
  colour: '#222222',
  cls,
  ...extra,
});
const pos = (s: FakeSpan): [number, number] => {
  const m = /translate\(([-\d.]+)px, ([-\d.]+)px\)/.exec(s.style.transform);
  return m ? [Number(m[1]), Number(m[2])] : [NaN, NaN];
};

describe('LabelLayer', () => {
  it('writes text as textContent and positions through the CSSOM', () => {
    const root = fakeRoot(400, 300);
    const layer = root.layer();
    const r: RenderReport = { labels: [spec('<b>hit</b>')], labelPoints: [at(100, 100)] };
    layer.place(r);
    const s = root.children[0]!;
    expect(s.textContent).toBe('<b>hit</b>');
    expect(s.className).toBe('label label-marker');
    // The transform is the anchor; the margin puts a marker's label 8 px right of and below it.
    expect(pos(s)).toEqual([100, 100]);
    expect(s.style.margin).toBe('8px 0 0 8px');
  });

  it('keeps labels inside the view', () => {
    const root = fakeRoot(200, 150);
    const layer = root.layer();
    layer.place({ labels: [spec('exit t = 3.6')], labelPoints: [at(195, 149)] });
    const [x, y] = pos(root.children[0]!);
    expect(x + 8 + 12 * 7).toBeLessThanOrEqual(200);
    expect(y + 8).toBeLessThanOrEqual(150 - 18);
  });

  it('steps a covering label down a line, and a covering handle label to the right', () => {
    const root = fakeRoot(600, 400);
    const layer = root.layer();
    layer.place({
      labels: [
        spec('O', 'handle', { handle: 'O' }),
        spec('P₀', 'handle', { handle: 'P0' }),
        spec('entry'),
        spec('exit'),
      ],
      labelPoints: [at(100, 100), at(100, 100), at(300, 200), at(310, 202)],
    });
    const [o, p, entry, exit] = root.children as [FakeSpan, FakeSpan, FakeSpan, FakeSpan];
    expect(pos(p)[0]).toBeGreaterThan(pos(o)[0]);
    expect(pos(p)[1]).toBe(pos(o)[1]);
    expect(pos(exit)[1]).toBeGreaterThanOrEqual(pos(entry)[1] + 15);
    // Handles report where they are (not where their label was nudged to).
    expect(p.dataset.handle).toBe('P0');
    expect(p.dataset.x).toBe('100.0');
  });

  it('keeps a marker label off a handle dot', () => {
    const root = fakeRoot(600, 400);
    const layer = root.layer();
    layer.place({
      labels: [spec('C', 'handle', { handle: 'C' }), spec('hit (entry) t = 2')],
      labelPoints: [at(200, 100), at(150, 98)],
    });
    const [c, hitLabel] = root.children as [FakeSpan, FakeSpan];
    expect(pos(c)).toEqual([200, 100]); // a handle label's transform is the handle itself
    expect(pos(hitLabel)[1]).toBeGreaterThanOrEqual(98 + 15);
  });

  it('spreads a crowd at one anchor over free lines below, above and to the left', () => {
    // Seen on a phone in the transform preset: hit, normal, window and M·n (wrong) near one point.
    const root = fakeRoot(360, 360);
    const layer = root.layer();
    const texts = ['ellipsoid hit t = 3.08', 'plane hit t = 3.87', 'normal', 'M·n (wrong)'];
    const labels = [
      spec('P₀', 'handle', { handle: 'P0' }),
      ...texts.map((t, i) => spec(t, i < 2 ? 'marker' : 'note')),
      ...Array.from({ length: 14 }, (_, i) => spec(`note ${i}`, 'note')),
    ];
    layer.place({ labels, labelPoints: labels.map(() => at(250, 340)) });
    const boxes = root.children
      .filter((c) => !c.hidden)
      .map((c) => {
        const [x, y] = pos(c);
        const m = /^(-?\d+)px 0 0 (-?\d+)px$/.exec(c.style.margin)!;
        const h = c.className.includes('handle') ? 19 : 16;
        return {
          t: c.textContent,
          x: x + Number(m[2]),
          y: y + Number(m[1]),
          w: textWidth(c.textContent),
          h,
        };
      });
    // Every marker is shown, and no two shown boxes overlap; the view keeps them all inside.
    for (const t of texts.slice(0, 2)) expect(boxes.map((b) => b.t)).toContain(t);
    for (const [i, a] of boxes.entries())
      for (const b of boxes.slice(i + 1)) {
        const apart = a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y;
        expect(apart, `"${a.t}" and "${b.t}"`).toBe(true);
      }
    for (const b of boxes) {
      expect(b.x).toBeGreaterThanOrEqual(2);
      expect(b.x + b.w).toBeLessThanOrEqual(358);
      expect(b.y + b.h).toBeLessThanOrEqual(358);
    }
    // Some notes found no free line near the anchor and were dropped rather than stacked.
    expect(root.children.filter((c) => c.hidden).length).toBeGreaterThan(0);
    expect(boxes.some((b) => b.x + b.w <= 250)).toBe(true); // one went to the left
  });

  it('puts a handle label that the right edge pushes onto its dot left of the handle', () => {
    const root = fakeRoot(300, 200);
    const layer = root.layer();
    layer.place({ labels: [spec('P₀', 'handle', { handle: 'P0' })], labelPoints: [at(295, 100)] });
    const s = root.children[0]!;
    const x = pos(s)[0] + 9; // the box's left edge (the margin adds 9 px)
    expect(x + textWidth(s.textContent)).toBeLessThanOrEqual(295 - 9 - 4);
  });

  it('drops a tick label that would cover a marker label', () => {
    const root = fakeRoot(600, 400);
    const layer = root.layer();
    layer.place({
      labels: [spec('exit t = 3.6'), spec('t=4', 'tick'), spec('t=1', 'tick')],
      labelPoints: [at(300, 200), at(310, 205), at(100, 300)],
    });
    const [, near, far] = root.children as [FakeSpan, FakeSpan, FakeSpan];
    expect(near.hidden).toBe(true);
    expect(far.hidden).toBe(false);
  });

  it('hides labels behind the camera and measures the text each shown label has now', () => {
    const root = fakeRoot(600, 400);
    const layer = root.layer();
    const labels = [spec('a'), spec('b')];
    layer.place({ labels, labelPoints: [at(10, 50), { x: 0, y: 0, visible: false }] });
    const [, b] = root.children as [FakeSpan, FakeSpan];
    expect(b.hidden).toBe(true);
    expect(root.measured).toEqual(['a']);
    layer.place({ labels, labelPoints: [at(20, 60), at(5, 5)] });
    expect(root.measured).toEqual(['a', 'a', 'b']);
    layer.place({ labels: [spec('changed'), spec('b')], labelPoints: [at(20, 60), at(5, 5)] });
    expect(root.measured).toEqual(['a', 'a', 'b', 'changed', 'b']);
    expect(b.hidden).toBe(false);
  });

  it('writes to a span only what changed since the last frame', () => {
    const root = fakeRoot(600, 400);
    const layer = root.layer();
    // Every write to a span or its style and dataset is counted.
    const writes: string[] = [];
    const counted = (target: object, name: string): object =>
      new Proxy(target, {
        set(t, k, v) {
          writes.push(`${name}${String(k)}`);
          return Reflect.set(t, k, v);
        },
        deleteProperty(t, k) {
          writes.push(`delete ${name}${String(k)}`);
          return Reflect.deleteProperty(t, k);
        },
      });
    root.ownerDocument.createElement = () => {
      const s = new FakeSpan();
      s.style = counted(s.style, 'style.') as FakeSpan['style'];
      s.dataset = counted(s.dataset, 'dataset.') as FakeSpan['dataset'];
      return counted(s, '') as FakeSpan;
    };
    const r = (hx: number): RenderReport => ({
      labels: [spec('O', 'handle', { handle: 'O' }), spec('hit  t = 2'), spec('t=1', 'tick')],
      labelPoints: [at(hx, 40), at(200, 200), at(300, 300)],
    });
    layer.place(r(40));
    expect(writes.length).toBeGreaterThan(10);
    writes.length = 0;
    layer.place(r(40));
    expect(writes).toEqual([]);
    // The handle moved: its anchor and its transform, nothing else.
    layer.place(r(52));
    expect(writes.sort()).toEqual(['dataset.x', 'style.transform']);
  });

  it('clamps to the size it was given, and does not clamp before it knows one', () => {
    const root = fakeRoot(200, 150);
    const unsized = new LabelLayer(root as unknown as HTMLElement, (t) => textWidth(t));
    unsized.place({ labels: [spec('exit t = 3.6')], labelPoints: [at(195, 149)] });
    expect(pos(root.children[0]!)).toEqual([195, 149]);
    unsized.setSize(200, 150);
    unsized.place({ labels: [spec('exit t = 3.6')], labelPoints: [at(195, 149)] });
    const [x, y] = pos(root.children[0]!);
    expect(x).toBeLessThan(195);
    expect(y).toBeLessThan(149);
  });
});
