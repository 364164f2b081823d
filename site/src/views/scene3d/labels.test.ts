import { describe, expect, it } from 'vitest';
import { LabelLayer } from './labels';
import type { LabelSpec, RenderReport, ScreenPoint } from './SceneRenderer';

// A minimal stand-in for the DOM the layer touches: createElement, appendChild, textContent,
// className, hidden, dataset, style (CSSOM) and offsetWidth. No innerHTML exists on it, so a
// test passing here also shows the layer never needs it.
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
  measured = 0;
  get offsetWidth(): number {
    this.measured++;
    return (this.textContent ?? '').length * 7;
  }
  remove(): void {}
}
function fakeRoot(width: number, height: number) {
  const children: FakeSpan[] = [];
  const root = {
    clientWidth: width,
    clientHeight: height,
    children,
    ownerDocument: { createElement: () => new FakeSpan() },
    appendChild: (s: FakeSpan) => children.push(s),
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
    const layer = new LabelLayer(root as unknown as HTMLElement);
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
    const layer = new LabelLayer(root as unknown as HTMLElement);
    layer.place({ labels: [spec('exit t = 3.6')], labelPoints: [at(195, 149)] });
    const [x, y] = pos(root.children[0]!);
    expect(x + 8 + 12 * 7).toBeLessThanOrEqual(200);
    expect(y + 8).toBeLessThanOrEqual(150 - 18);
  });

  it('steps a covering label down a line, and a covering handle label to the right', () => {
    const root = fakeRoot(600, 400);
    const layer = new LabelLayer(root as unknown as HTMLElement);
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
    const layer = new LabelLayer(root as unknown as HTMLElement);
    layer.place({
      labels: [spec('C', 'handle', { handle: 'C' }), spec('hit (entry) t = 2')],
      labelPoints: [at(200, 100), at(150, 98)],
    });
    const [c, hitLabel] = root.children as [FakeSpan, FakeSpan];
    expect(pos(c)).toEqual([200, 100]); // a handle label's transform is the handle itself
    expect(pos(hitLabel)[1]).toBeGreaterThanOrEqual(98 + 15);
  });

  it('drops a tick label that would cover a marker label', () => {
    const root = fakeRoot(600, 400);
    const layer = new LabelLayer(root as unknown as HTMLElement);
    layer.place({
      labels: [spec('exit t = 3.6'), spec('t=4', 'tick'), spec('t=1', 'tick')],
      labelPoints: [at(300, 200), at(310, 205), at(100, 300)],
    });
    const [, near, far] = root.children as [FakeSpan, FakeSpan, FakeSpan];
    expect(near.hidden).toBe(true);
    expect(far.hidden).toBe(false);
  });

  it('hides labels behind the camera and measures a label again only when its text changes', () => {
    const root = fakeRoot(600, 400);
    const layer = new LabelLayer(root as unknown as HTMLElement);
    const labels = [spec('a'), spec('b')];
    layer.place({ labels, labelPoints: [at(10, 50), { x: 0, y: 0, visible: false }] });
    const [a, b] = root.children as [FakeSpan, FakeSpan];
    expect(b.hidden).toBe(true);
    layer.place({ labels, labelPoints: [at(20, 60), at(5, 5)] });
    expect(a.measured).toBe(1);
    layer.place({ labels: [spec('changed'), spec('b')], labelPoints: [at(20, 60), at(5, 5)] });
    expect(a.measured).toBe(2);
    expect(b.hidden).toBe(false);
  });
});
