import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import katex from 'katex';
import { typesetInto, type TexNode } from './texDom';
import { stepSequences } from '../test-support/derivationSteps';

// A small DOM with what KaTeX's toNode and texDom use. It counts the nodes it creates and the
// texts it changes, so a test can tell a patch that kept the unchanged nodes from one that
// rebuilt the formula.
let created = 0;
let textsChanged = 0;
class FakeNode {
  parentNode: FakeNode | null = null;
  childNodes: FakeNode[] = [];
  attrs = new Map<string, string>();
  style: Record<string, string> = {};
  className = '';
  constructor(
    readonly nodeType: number,
    readonly nodeName: string,
    readonly namespaceURI: string | null,
    public nodeValue: string | null = null,
  ) {
    created++;
  }
  get data(): string {
    return this.nodeValue ?? '';
  }
  set data(v: string) {
    if (this.nodeType !== 3) throw new Error('data: not a text node');
    textsChanged++;
    this.nodeValue = v;
  }
  get firstChild(): FakeNode | null {
    return this.childNodes[0] ?? null;
  }
  get lastChild(): FakeNode | null {
    return this.childNodes[this.childNodes.length - 1] ?? null;
  }
  get nextSibling(): FakeNode | null {
    const p = this.parentNode;
    return p ? (p.childNodes[p.childNodes.indexOf(this) + 1] ?? null) : null;
  }
  setAttribute(name: string, value: string): void {
    this.attrs.set(name, String(value));
  }
  appendChild(c: FakeNode): FakeNode {
    // A fragment moves its children, as in the DOM.
    const moved = c.nodeType === 11 ? [...c.childNodes] : [c];
    for (const m of moved) {
      m.parentNode?.childNodes.splice(m.parentNode.childNodes.indexOf(m), 1);
      m.parentNode = this;
      this.childNodes.push(m);
    }
    return c;
  }
  replaceChild(fresh: FakeNode, old: FakeNode): FakeNode {
    const i = this.childNodes.indexOf(old);
    if (i < 0) throw new Error('replaceChild: not a child');
    if (fresh.nodeType === 11) throw new Error('replaceChild with a fragment: not expected here');
    fresh.parentNode?.childNodes.splice(fresh.parentNode.childNodes.indexOf(fresh), 1);
    old.parentNode = null;
    fresh.parentNode = this;
    this.childNodes[i] = fresh;
    return old;
  }
  replaceChildren(...nodes: FakeNode[]): void {
    for (const c of this.childNodes) c.parentNode = null;
    this.childNodes = [];
    for (const n of nodes) this.appendChild(n);
  }
  /** Everything toNode sets, as one string. */
  serialize(): string {
    if (this.nodeType === 3) return JSON.stringify(this.nodeValue);
    const style = Object.entries(this.style)
      .filter(([, v]) => v !== undefined)
      .map(([k, v]) => `${k}:${v}`)
      .join(';');
    const attrs = [...this.attrs].map(([k, v]) => `${k}=${v}`).join(' ');
    const kids = this.childNodes.map((c) => c.serialize()).join('');
    return `<${this.namespaceURI ?? ''}|${this.nodeName} class="${this.className}" style="${style}" ${attrs}>${kids}</>`;
  }
}

const HTML = 'http://www.w3.org/1999/xhtml';
const fakeDocument = {
  createElement: (tag: string) => new FakeNode(1, tag.toUpperCase(), HTML),
  createElementNS: (ns: string, tag: string) => new FakeNode(1, tag, ns),
  createTextNode: (text: string) => new FakeNode(3, '#text', null, text),
  createDocumentFragment: () => new FakeNode(11, '#document-fragment', null),
};

const OPTIONS = {
  displayMode: false,
  trust: false,
  strict: 'error',
  throwOnError: true,
  output: 'htmlAndMathml',
} as const;

const had = (globalThis as { document?: unknown }).document;
beforeAll(() => {
  (globalThis as { document?: unknown }).document = fakeDocument;
});
afterAll(() => {
  (globalThis as { document?: unknown }).document = had;
});

/** What a fresh typeset of `tex` builds. */
function fresh(tex: string): string {
  const el = new FakeNode(1, 'SPAN', HTML);
  typesetInto(el as unknown as Element, tex, OPTIONS, null);
  return el.serialize();
}

/** Each step's numeric TeX line, one sequence per step, over the default scene and presets. */
function lineSequences(): string[][] {
  return [...stepSequences().values()].map((seq) =>
    seq.map((step) => `\\displaystyle ${step.num}`),
  );
}

describe('typesetInto', () => {
  it('builds what KaTeX builds on a first typeset', () => {
    const tex = 'a t^2 + b t + c = 0';
    const el = new FakeNode(1, 'SPAN', HTML);
    typesetInto(el as unknown as Element, tex, OPTIONS, null);
    const ref = new FakeNode(1, 'SPAN', HTML);
    katex.render(tex, ref as unknown as HTMLElement, OPTIONS);
    expect(el.serialize()).toBe(ref.serialize());
  });

  it('patches every derivation line, preset after preset, into what a fresh typeset builds', () => {
    let checked = 0;
    for (const seq of lineSequences()) {
      const el = new FakeNode(1, 'SPAN', HTML);
      let tree: TexNode | null = null;
      for (const tex of seq) {
        tree = typesetInto(el as unknown as Element, tex, OPTIONS, tree);
        expect(el.serialize()).toBe(fresh(tex));
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(300);
  });

  it('rebuilds only the changed part when one number changes', () => {
    const el = new FakeNode(1, 'SPAN', HTML);
    const a = 'c = |\\mathbf{L}|^2 - r^2 = 14 - 1.21 = 12.79';
    const b = 'c = |\\mathbf{L}|^2 - r^2 = 14 - 1.44 = 12.56';
    const tree = typesetInto(el as unknown as Element, a, OPTIONS, null);
    const html = el.firstChild!.childNodes[1]!;
    created = 0;
    textsChanged = 0;
    typesetInto(el as unknown as Element, b, OPTIONS, tree);
    const patched = created + textsChanged;
    created = 0;
    const ref = fresh(b);
    const whole = created - 1; // less the container fresh() makes
    expect(el.serialize()).toBe(ref);
    expect(patched).toBeGreaterThan(0);
    // The digits' glyphs keep their nodes: only their text changes.
    expect(textsChanged).toBeGreaterThan(0);
    expect(patched).toBeLessThan(whole / 3);
    // The HTML half's root node is the same node, patched in place.
    expect(el.firstChild!.childNodes[1]).toBe(html);
  });

  it('edits a number with more digits in place, in the HTML and in the MathML', () => {
    const el = new FakeNode(1, 'SPAN', HTML);
    const tree = typesetInto(el as unknown as Element, 'c = 1.2 - r^2', OPTIONS, null);
    created = 0;
    textsChanged = 0;
    typesetInto(el as unknown as Element, 'c = 1.25 - r^2', OPTIONS, tree);
    // No node built: the glyph run's text, the <mn>'s one text node and the TeX annotation change.
    expect(created).toBe(0);
    expect(textsChanged).toBe(3);
    expect(el.serialize()).toBe(fresh('c = 1.25 - r^2'));
  });

  it('reuses the tree of a line shown before, and patches back to it', () => {
    const el = new FakeNode(1, 'SPAN', HTML);
    const a = 't_0 = 2.4825,\\quad t_1 = 3.7575';
    const b = 't_0 = 2.5125,\\quad t_1 = 3.7275';
    const ta = typesetInto(el as unknown as Element, a, OPTIONS, null);
    const tb = typesetInto(el as unknown as Element, b, OPTIONS, ta);
    expect(typesetInto(el as unknown as Element, a, OPTIONS, tb)).toBe(ta);
    expect(el.serialize()).toBe(fresh(a));
    // Other options are another tree.
    expect(
      typesetInto(el as unknown as Element, a, { ...OPTIONS, displayMode: true }, ta),
    ).not.toBe(ta);
  });

  it('replaces the content when the structure changes, and after content it did not build', () => {
    const el = new FakeNode(1, 'SPAN', HTML);
    el.appendChild(fakeDocument.createTextNode('raw source shown after an error'));
    let tree = typesetInto(el as unknown as Element, 'x = 1', OPTIONS, null);
    expect(el.serialize()).toBe(fresh('x = 1'));
    tree = typesetInto(
      el as unknown as Element,
      '\\frac{-b \\pm \\sqrt{\\Delta}}{2a}',
      OPTIONS,
      tree,
    );
    expect(el.serialize()).toBe(fresh('\\frac{-b \\pm \\sqrt{\\Delta}}{2a}'));
    typesetInto(el as unknown as Element, 'x', OPTIONS, tree);
    expect(el.serialize()).toBe(fresh('x'));
  });

  it('throws KaTeX’s error for TeX it rejects, leaving the element as it was', () => {
    const el = new FakeNode(1, 'SPAN', HTML);
    const tree = typesetInto(el as unknown as Element, 'x = 1', OPTIONS, null);
    const before = el.serialize();
    expect(() => typesetInto(el as unknown as Element, 'x^2^2', OPTIONS, tree)).toThrow(
      katex.ParseError,
    );
    expect(el.serialize()).toBe(before);
  });
});
