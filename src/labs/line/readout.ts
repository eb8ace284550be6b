// The words beside #/line's canvas: the legend, the pixel count, where the float procedure does not
// apply, and each pixel where WebGL differs from ours with the reason.
import { floatProcedureLimit } from '../../raster/line-float.ts';
import type { LineComparison } from '../../raster/diff.ts';
import { h, clear } from '../../ui/dom.ts';
import { INK, GL_INK, BOTH, OURS_ONLY, type LineParams } from './picture.ts';
import { GL_OFFSET } from './params.ts';

const css = (c: number) => `rgb(${c & 255},${(c >>> 8) & 255},${(c >>> 16) & 255})`;
const swatch = (c: number, text: string) =>
  h(
    'span',
    { class: 'legend-item', style: 'margin-right:14px;white-space:nowrap' },
    h('span', { style: `display:inline-block;width:12px;height:12px;margin-right:5px;vertical-align:-1px;background:${css(c)}` }),
    text,
  );

const WHY_WEBGL =
  'WebGL rasterizes a 1-pixel line from centre to centre as a thin parallelogram that owns the pixel centres on its left edges (and its bottom edge) only, so it leaves out the end with the larger x (a flat line) or the larger y (a steep one). Our line keeps both end points, as 2.4 asks ("correctness of the end of line"), and breaks ties like WebGL: where the ideal line passes half-way between two pixels it takes the one on the left of the line.';

export class LineReadout {
  readonly legend = h('div', { class: 'legend muted', style: 'margin-top:6px;font-size:13px' });
  readonly count = h('p', { id: 'line-count', class: 'result' });
  readonly diff = h('div', { id: 'line-diff' });
  readonly warning = h('p', { id: 'line-warning', class: 'result bad', style: 'display:none' });
  readonly pixels = h('p', { class: 'mono', style: 'font-size:12px;max-width:70em;word-break:break-word' });

  show(p: LineParams, px: [number, number][], cmp: LineComparison | 'waiting' | null): void {
    clear(this.legend);
    if (p.view === 'offset')
      this.legend.append(
        swatch(INK, `our line V1 → V2`),
        swatch(GL_INK, `WebGL gl.LINES (x1, y1 + ${GL_OFFSET}) → (x2, y2 + ${GL_OFFSET})`),
      );
    else
      this.legend.append(
        swatch(BOTH, 'both'),
        swatch(OURS_ONLY, 'only ours'),
        swatch(GL_INK, 'only WebGL'),
        h('span', { text: '○ differing pixel' }),
      );
    const major = Math.max(Math.abs(p.x2 - p.x1), Math.abs(p.y2 - p.y1));
    this.count.textContent = `Our line: ${px.length} pixels (max(|dx|, |dy|) + 1 = ${major + 1})`;
    const limit = p.algo === 'float' ? floatProcedureLimit(p.x1, p.y1, p.x2, p.y2) : null;
    this.warning.style.display = limit ? '' : 'none';
    this.warning.textContent = limit ? `The procedure of 2.6.1 does not apply: ${limit}.` : '';
    this.showDiff(p, cmp);
    this.pixels.textContent = px.map(([x, y]) => `(${x},${y})`).join(' ');
  }

  private showDiff(p: LineParams, cmp: LineComparison | 'waiting' | null): void {
    const out = this.diff;
    clear(out);
    if (!cmp) {
      out.append(h('p', { class: 'muted', text: 'WebGL2 is not available, so there is no comparison.' }));
      return;
    }
    if (cmp === 'waiting') {
      out.append(h('p', { class: 'muted', text: 'Pixels where WebGL differs: counted when the pointer rests.' }));
      return;
    }
    out.append(h('p', {}, 'Pixels where WebGL differs: ', h('strong', { id: 'line-diff-count', text: String(cmp.count) })));
    const item = (xy: [number, number], ourSide: boolean) =>
      h('li', { text: `(${xy[0]}, ${xy[1]}) ${ourSide ? 'only ours' : 'only WebGL'}: ${explain(p, xy, ourSide)}` });
    const items = [...cmp.oursOnly.map((xy) => item(xy, true)), ...cmp.glOnly.map((xy) => item(xy, false))];
    if (items.length) out.append(h('ul', { style: 'margin:4px 0;padding-left:18px;font-size:14px' }, ...items.slice(0, 12)));
    if (items.length > 12) out.append(h('p', { class: 'muted', text: `… and ${items.length - 12} more` }));
    out.append(h('p', { class: 'muted', style: 'font-size:13px', text: WHY_WEBGL }));
  }
}

function explain(p: LineParams, [x, y]: [number, number], ourSide: boolean): string {
  const isEnd = (x === p.x1 && y === p.y1) || (x === p.x2 && y === p.y2);
  if (ourSide && isEnd) return `the end pixel ${x === p.x1 && y === p.y1 ? 'V1' : 'V2'}, which WebGL's line rule leaves out`;
  if (p.algo === 'float') return 'the floating-point procedure chose another pixel';
  return 'a different choice where the ideal line passes half-way between two pixels';
}
