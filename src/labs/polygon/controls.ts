// The controls above the canvas, bound to the page's parameters: the vertex list, Close and
// Clear, the test point V, the click mode, the view, the fill, and the scanline walk
// (the kit's step-through controls, steps.ts).
import { h, button } from '../../ui/dom.ts';
import type { Widget } from '../../ui/widgets.ts';
import { WIDTH, HEIGHT, VERTEX_BOUNDS, parseVertexList, formatVertices, type PolyKit } from './params.ts';
import type { Edits } from './model.ts';
import { scanlineWalk, type Walk } from './steps.ts';

export interface Controls {
  el: HTMLElement[];
  list: Widget<HTMLInputElement, string>;
  /** A short line beside the walk (why a click did nothing); cleared by the next drawing. */
  hint: HTMLElement;
  /** The scanline walk on the kit's step-through controls. */
  walk: Walk;
}

/** The vertex list as text, bound to `pts`: typing a valid list sets it, a bad one is marked and kept. */
function vertexList(kit: PolyKit, edit: Edits): Widget<HTMLInputElement, string> & { error: HTMLElement } {
  const input = h('input', {
    type: 'text',
    id: 'poly-vertices',
    'aria-label': 'vertices x,y x,y …',
    spellcheck: 'false',
    style: 'width:28em',
  });
  const error = h('span', { class: 'disagree', id: 'poly-vertices-error', style: 'font-size:13px' });
  const mark = (ok: boolean) => {
    input.classList.toggle('invalid', !ok);
    error.textContent = ok ? '' : `Write whole-number pairs x,y separated by spaces, with ${VERTEX_BOUNDS}.`;
  };
  input.addEventListener('input', () => {
    const t = input.value.trim();
    const v = t === '' ? [] : parseVertexList(t.replace(/\s+/g, ' '));
    mark(!!v);
    if (v) edit.setPolygon(v);
  });
  const w = {
    el: h('label', { class: 'field' }, h('span', { text: 'vertices' }), input),
    input,
    error,
    set(text: string, force = false) {
      if (!force && document.activeElement === input) return; // what is being typed stays
      input.value = text;
      mark(true);
    },
  };
  kit.onRefresh((force) => w.set(formatVertices(kit.p.pts, ' '), force));
  return w;
}

export function controls(kit: PolyKit, edit: Edits, stepLine: HTMLElement): Controls {
  const list = vertexList(kit, edit);
  const limit = h('p', { id: 'poly-limit', class: 'result bad', role: 'status', style: 'font-size:13px;margin:4px 0;display:none' });
  const refused: Record<'tx' | 'ty', string | null> = { tx: null, ty: null }; // each field's refusal, until it is fixed
  const point = (k: 'tx' | 'ty') => {
    const name = k === 'tx' ? 'x' : 'y';
    return kit.number(k, name, {
      id: `poly-${k}`,
      int: true,
      min: 0,
      max: k === 'tx' ? WIDTH - 1 : HEIGHT - 1,
      width: '4.5em',
      onInvalid: (why) => {
        refused[k] = why === null ? null : `Test point ${name}: ${why} (the canvas is ${WIDTH} × ${HEIGHT} pixels); V stays where it was.`;
        const text = refused[k] ?? refused[k === 'tx' ? 'ty' : 'tx'];
        limit.textContent = text ?? '';
        limit.style.display = text ? '' : 'none';
      },
    });
  };
  const mode = kit.select(
    'mode',
    'click adds',
    [
      ['vertex', 'vertices'],
      ['test', 'the test point'],
    ],
    { id: 'poly-mode' },
  );
  const view = kit.select(
    'view',
    'view',
    [
      ['ours', 'our scanline fill'],
      ['overlay', 'overlay with WebGL, differences marked'],
    ],
    { id: 'poly-view' },
  );
  const close = button('Close polygon', () => edit.close(), { id: 'poly-close' });
  kit.onRefresh(() => (close.disabled = !edit.canClose()));
  const hint = h('span', { id: 'poly-hint', class: 'muted', style: 'font-size:13px;margin-left:8px' });
  const walk = scanlineWalk(kit, edit, stepLine, hint);
  const polygonRow = h(
    'div',
    {},
    list.el,
    close,
    ' ',
    button('Clear', () => edit.clear(), { id: 'poly-clear' }),
    ' ',
    list.error,
  );
  const pointRow = h(
    'div',
    {},
    h('span', { class: 'muted', text: 'test point V ' }),
    point('tx').el,
    point('ty').el,
    mode.el,
    view.el,
    kit.check('fill', 'fill').el,
  );
  return { el: [polygonRow, pointRow, h('div', { style: 'margin-top:6px' }, walk.st.el, walk.edges), limit], list, hint, walk };
}
