// The student's answer beside ours, for Run, paste mode and a failing case: for pixel functions a
// small canvas with both sets of pixels, those only theirs and only ours in two colours, ringed and
// counted (as #/line shows WebGL's differing pixels); for values a table, ours against theirs, the
// differing entries marked.
import { h } from '../../ui/dom.ts';
import type { Json } from '../../check/types.ts';
import { keyX, keyY, PIXEL_RANGE, pixelsOf } from '../../check/compare.ts';

const COLOURS = { both: '#4a4a4a', oursOnly: '#d71e1e', theirsOnly: '#246eeb', ring: '#d0009a' };
/** Larger spans are not drawn (a stray pixel far away would shrink the rest to nothing). */
const MAX_SPAN = 1200;

/** Integer [x, y] pairs of a pixel list (anything else is left out: the verdict names it). */
export function pixelPairs(v: Json | undefined): [number, number][] | null {
  if (!Array.isArray(v)) return null;
  const out: [number, number][] = [];
  for (const p of v)
    if (Array.isArray(p) && p.length === 2 && Number.isInteger(p[0]) && Number.isInteger(p[1])) out.push([p[0] as number, p[1] as number]);
  return out;
}

export interface PixelDiff {
  both: [number, number][];
  oursOnly: [number, number][];
  theirsOnly: [number, number][];
}

/** Ours against theirs, each list bottom row first (a pixel set twice counts once); one merge of two sorted key arrays. */
export function diffPixels(ours: [number, number][], theirs: [number, number][]): PixelDiff {
  const far = theirs.filter((p) => !inRange(p)); // far off: only theirs, whatever ours are
  const a = pixelsOf(ours.every(inRange) ? ours : ours.filter(inRange)),
    b = pixelsOf(far.length ? theirs.filter(inRange) : theirs);
  const both: [number, number][] = [],
    oursOnly: [number, number][] = [],
    theirsOnly: [number, number][] = [];
  const xy = (k: number): [number, number] => [keyX(k), keyY(k)];
  let i = 0,
    j = 0;
  while (i < a.length || j < b.length) {
    if (j >= b.length || (i < a.length && a[i] < b[j])) oursOnly.push(xy(a[i++]));
    else if (i >= a.length || b[j] < a[i]) theirsOnly.push(xy(b[j++]));
    else {
      both.push(xy(a[i]));
      i++;
      j++;
    }
  }
  theirsOnly.push(...far);
  return { both, oursOnly, theirsOnly };
}

const inRange = ([x, y]: readonly [number, number]) => Math.abs(x) <= PIXEL_RANGE && Math.abs(y) <= PIXEL_RANGE;

const plural = (n: number, what: string) => `${n} ${what}${n === 1 ? '' : 's'}`;

const swatch = (colour: string, text: string) =>
  h('span', { class: 'yc-legend-item' }, h('span', { class: 'yc-swatch', style: `background:${colour}` }), text);

/** The pixel comparison: the counts, a legend and the canvas (window coordinates, y up). */
export function pixelView(ours: [number, number][], theirs: [number, number][], label: string, theirCalls = theirs.length): HTMLElement {
  const d = diffPixels(ours, theirs);
  const counts = h(
    'p',
    { class: 'yc-counts', 'data-testid': 'yc-pixel-counts' },
    `Ours ${plural(ours.length, 'pixel')}, yours ${theirs.length}` +
      (theirCalls > theirs.length ? ` (and ${theirCalls - theirs.length} calls that are not two integers)` : '') +
      ': ',
    h('strong', { text: `${d.oursOnly.length} only ours, ${d.theirsOnly.length} only yours` }),
  );
  const legend = h(
    'div',
    { class: 'yc-legend' },
    swatch(COLOURS.both, 'both'),
    swatch(COLOURS.oursOnly, 'only ours (missing in yours)'),
    swatch(COLOURS.theirsOnly, 'only yours'),
    h('span', { class: 'yc-legend-item', text: '○ a differing pixel' }),
  );
  const all = [...ours, ...theirs];
  if (!all.length) return h('div', { class: 'yc-compare' }, counts, h('p', { class: 'muted', text: 'No pixels on either side.' }));
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  for (const [x, y] of all) {
    x0 = Math.min(x0, x);
    y0 = Math.min(y0, y);
    x1 = Math.max(x1, x);
    y1 = Math.max(y1, y);
  }
  const w = x1 - x0 + 1,
    ht = y1 - y0 + 1;
  if (w > MAX_SPAN || ht > MAX_SPAN)
    return h('div', { class: 'yc-compare' }, counts, h('p', { class: 'muted', text: `The pixels span ${w} × ${ht}: too wide to draw.` }));
  const z = Math.max(1, Math.min(16, Math.floor(Math.min(420 / w, 240 / ht))));
  const pad = Math.max(8, Math.ceil(z * 0.8) + 5); // room for the rings at the edges
  const c = h('canvas', {
    class: 'yc-canvas',
    width: String(w * z + 2 * pad),
    height: String(ht * z + 2 * pad),
    role: 'img',
    'aria-label': label,
  });
  const g = c.getContext('2d');
  if (g) paintDiff(g, d, { x0, y1, z, pad });
  const list = [
    ...d.oursOnly.slice(0, 5).map(([x, y]) => `(${x}, ${y}) only ours`),
    ...d.theirsOnly.slice(0, 5).map(([x, y]) => `(${x}, ${y}) only yours`),
  ];
  const more = d.oursOnly.length + d.theirsOnly.length - list.length;
  if (more > 0) list.push(`… and ${more} more`);
  return h(
    'div',
    { class: 'yc-compare' },
    counts,
    legend,
    h('div', { class: 'yc-canvas-wrap' }, c),
    list.length ? h('p', { class: 'yc-pixel-list mono', text: list.join(' · ') }) : '',
  );
}

/** The pixels on the canvas: both, only ours and only yours in their colours, each differing pixel ringed (the first 500). */
function paintDiff(
  g: CanvasRenderingContext2D,
  d: ReturnType<typeof diffPixels>,
  o: { x0: number; y1: number; z: number; pad: number },
): void {
  const { x0, y1, z, pad } = o;
  const c = g.canvas;
  g.fillStyle = '#fff';
  g.fillRect(0, 0, c.width, c.height);
  const at = (x: number, y: number): [number, number] => [pad + (x - x0) * z, pad + (y1 - y) * z];
  const cells = (list: [number, number][], colour: string) => {
    g.fillStyle = colour;
    const gap = z >= 4 ? 1 : 0;
    for (const [x, y] of list) {
      const [px, py] = at(x, y);
      g.fillRect(px + gap / 2, py + gap / 2, z - gap, z - gap);
    }
  };
  cells(d.both, COLOURS.both);
  cells(d.oursOnly, COLOURS.oursOnly);
  cells(d.theirsOnly, COLOURS.theirsOnly);
  g.strokeStyle = COLOURS.ring;
  g.lineWidth = 2;
  for (const [x, y] of [...d.oursOnly, ...d.theirsOnly].slice(0, 500)) {
    const [px, py] = at(x, y);
    g.beginPath();
    g.arc(px + z / 2, py + z / 2, Math.max(5, z * 0.8 + 2), 0, Math.PI * 2);
    g.stroke();
  }
}

/** A leaf of a returned value: numbers, text, true/false, null and the sandbox's markers. */
function isLeaf(v: Json): boolean {
  return v === null || typeof v !== 'object' || (!Array.isArray(v) && Object.keys(v).length === 1 && !Array.isArray(Object.values(v)[0]));
}

/** The value's leaves by path: "[1][2]" → 0.5. */
export function leaves(v: Json, path = '', out = new Map<string, Json>()): Map<string, Json> {
  if (out.size > 400) return out;
  if (isLeaf(v)) out.set(path || 'value', v);
  else if (Array.isArray(v)) v.forEach((x, i) => leaves(x, `${path}[${i}]`, out));
  else for (const [k, x] of Object.entries(v as Record<string, Json>)) leaves(x, path ? `${path}.${k}` : k, out);
  return out;
}

/** Whether two leaves agree: numbers within a relative 1e-9, or within `printed` more (the precision a pasted number was printed with). */
export function sameLeaf(a: Json | undefined, b: Json | undefined, printed = 0): boolean {
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b) <= printed + 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));
  return JSON.stringify(a) === JSON.stringify(b);
}

export function showLeaf(v: Json | undefined): string {
  if (v === undefined) return '—';
  if (typeof v === 'number') return Number.isInteger(v) ? String(v) : String(Number(v.toPrecision(12)));
  if (v && typeof v === 'object' && !Array.isArray(v)) {
    if ('nonFinite' in v) return String(v.nonFinite);
    if ('undefined' in v) return 'undefined';
    if ('function' in v) return 'a function';
  }
  return JSON.stringify(v);
}

/** Ours against theirs, entry by entry, the differing ones marked; `within`: per entry of theirs, the precision it was printed with (paste mode). */
export function valueView(ours: Json, theirs: Json, within?: Json): HTMLElement {
  const a = leaves(ours),
    b = leaves(theirs),
    w = within === undefined ? null : leaves(within);
  const paths = [...new Set([...a.keys(), ...b.keys()])].slice(0, 200);
  let differ = 0;
  const rows = paths.map((p) => {
    const printed = w?.get(p);
    const same = sameLeaf(a.get(p), b.get(p), typeof printed === 'number' ? printed : 0);
    if (!same) differ++;
    return h(
      'tr',
      { class: same ? '' : 'yc-differs' },
      h('th', { scope: 'row', class: 'mono', text: p }),
      h('td', { class: 'mono', text: showLeaf(a.get(p)) }),
      h('td', { class: 'mono', text: showLeaf(b.get(p)) + (same ? '' : ' ≠') }),
    );
  });
  return h(
    'div',
    { class: 'yc-compare' },
    h(
      'p',
      { class: 'yc-counts' },
      differ ? h('strong', { text: `${differ} of ${paths.length} entries differ` }) : `All ${paths.length} entries agree`,
    ),
    h(
      'table',
      { class: 'yc-table' },
      h('thead', {}, h('tr', {}, h('th', { text: '' }), h('th', { scope: 'col', text: 'ours' }), h('th', { scope: 'col', text: 'yours' }))),
      h('tbody', {}, ...rows),
    ),
  );
}
