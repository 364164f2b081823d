import { describe, expect, it } from 'vitest';
import { patchChildren } from './patchDom';

// A small DOM stand-in with the calls patchChildren uses. It counts every mutation, and like
// the page under its CSP it refuses inline style set as an attribute (the CSSOM is allowed).
let mutations = 0;
class FakeNode {
  parentNode: FakeNode | null = null;
  childNodes: FakeNode[] = [];
  attrs = new Map<string, string>();
  readonly style: { cssText: string };
  constructor(
    readonly nodeType: number,
    readonly nodeName: string,
    public nodeValue: string | null = null,
    readonly namespaceURI: string | null = 'http://www.w3.org/1999/xhtml',
  ) {
    const attrs = this.attrs;
    this.style = {
      get cssText() {
        return attrs.get('style') ?? '';
      },
      set cssText(v: string) {
        mutations++;
        attrs.set('style', v);
      },
    };
  }
  get firstChild(): FakeNode | null {
    return this.childNodes[0] ?? null;
  }
  get nextSibling(): FakeNode | null {
    const p = this.parentNode;
    return p ? (p.childNodes[p.childNodes.indexOf(this) + 1] ?? null) : null;
  }
  get attributes(): Array<{ name: string; value: string }> {
    return [...this.attrs].map(([name, value]) => ({ name, value }));
  }
  hasAttribute(n: string): boolean {
    return this.attrs.has(n);
  }
  getAttribute(n: string): string | null {
    return this.attrs.get(n) ?? null;
  }
  setAttribute(n: string, v: string): void {
    if (n === 'style') throw new Error('CSP: inline style attribute refused');
    mutations++;
    this.attrs.set(n, v);
  }
  removeAttribute(n: string): void {
    mutations++;
    this.attrs.delete(n);
  }
  private detach(c: FakeNode): void {
    if (c.parentNode) c.parentNode.childNodes.splice(c.parentNode.childNodes.indexOf(c), 1);
  }
  appendChild(c: FakeNode): FakeNode {
    mutations++;
    this.detach(c);
    c.parentNode = this;
    this.childNodes.push(c);
    return c;
  }
  removeChild(c: FakeNode): FakeNode {
    mutations++;
    this.detach(c);
    c.parentNode = null;
    return c;
  }
  replaceChild(c: FakeNode, old: FakeNode): FakeNode {
    mutations++;
    this.detach(c);
    const i = this.childNodes.indexOf(old);
    this.childNodes[i] = c;
    c.parentNode = this;
    old.parentNode = null;
    return old;
  }
  isEqualNode(o: FakeNode): boolean {
    return serialize(this) === serialize(o);
  }
}
const text = (v: string): FakeNode => new FakeNode(3, '#text', v, null);
const el = (
  name: string,
  attrs: Record<string, string> = {},
  kids: FakeNode[] = [],
  ns?: string,
): FakeNode => {
  const e = new FakeNode(1, name, null, ns);
  for (const [k, v] of Object.entries(attrs)) e.attrs.set(k, v);
  for (const k of kids) {
    k.parentNode = e;
    e.childNodes.push(k);
  }
  return e;
};
function serialize(n: FakeNode): string {
  if (n.nodeType !== 1) return `${n.nodeType}:${n.nodeValue}`;
  const a = [...n.attrs].sort().map(([k, v]) => `${k}="${v}"`);
  return `<${n.namespaceURI}|${n.nodeName} ${a.join(' ')}>${n.childNodes.map(serialize).join('')}</>`;
}
/** A formula-like tree: a row of glyph spans with the given texts. */
const formula = (digits: string[], height = '0.64em'): FakeNode =>
  el('span', { class: 'katex' }, [
    el('span', { class: 'strut', style: `height: ${height};` }),
    ...digits.map((d) => el('span', { class: 'mord' }, [text(d)])),
    el('math', {}, [el('mn', {}, [text(digits.join(''))], 'mathml')], 'mathml'),
  ]);
const patched = (before: FakeNode, after: FakeNode) => {
  const target = el('span', {}, [before]);
  const fresh = el('span', {}, [after]);
  const kept = before;
  mutations = 0;
  patchChildren(target as unknown as Node, fresh as unknown as Node);
  return { target, kept, mutations };
};

describe('patchChildren', () => {
  it('changes only the text that differs, keeping every other node', () => {
    const { target, kept, mutations: m } = patched(formula(['1.0', '2']), formula(['1.0', '3']));
    expect(serialize(target)).toBe(serialize(el('span', {}, [formula(['1.0', '3'])])));
    expect(target.childNodes[0]).toBe(kept);
    expect(m).toBe(0); // text is set through nodeValue: no structural mutation at all
    expect(kept.childNodes[2]!.childNodes[0]!.nodeValue).toBe('3');
  });

  it('adds and removes trailing children when the count changes', () => {
    const grow = patched(formula(['1']), formula(['1', '2', '5']));
    expect(serialize(grow.target)).toBe(serialize(el('span', {}, [formula(['1', '2', '5'])])));
    const shrink = patched(formula(['1', '2', '5']), formula(['7']));
    expect(serialize(shrink.target)).toBe(serialize(el('span', {}, [formula(['7'])])));
  });

  it('sets a changed style through the CSSOM, never as an attribute', () => {
    const { target, kept } = patched(formula(['1'], '0.64em'), formula(['1'], '0.89em'));
    expect(target.childNodes[0]).toBe(kept);
    expect(kept.childNodes[0]!.getAttribute('style')).toBe('height: 0.89em;');
  });

  it('replaces a node whose tag or namespace differs, and removes attributes gone from it', () => {
    const before = el('span', { class: 'a', title: 'x' }, [el('b'), el('mi', {}, [], 'svg')]);
    const after = el('span', { class: 'b' }, [el('i'), el('mi', {}, [], 'mathml')]);
    // Taken before the patch: it moves the replacing nodes out of `after`.
    const want = serialize(el('span', {}, [after]));
    const { target, kept } = patched(before, after);
    expect(serialize(target)).toBe(want);
    expect(target.childNodes[0]).toBe(kept);
    expect(kept.hasAttribute('title')).toBe(false);
  });

  it('turns plain text (a formula that failed) back into a typeset tree', () => {
    const target = el('span', {}, [text('\\frac{1}{')]);
    const fresh = el('span', {}, [formula(['4'])]);
    patchChildren(target as unknown as Node, fresh as unknown as Node);
    expect(serialize(target)).toBe(serialize(el('span', {}, [formula(['4'])])));
  });
});
