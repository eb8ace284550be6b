// The control points as numbers: fields for the selected point (its z is the third coordinate
// the top view cannot show), and all points as text in the point-list format (`v x y z` per line,
// `#` comments), editable, loadable from a file.
import { h, numberField, button } from '../../ui/dom.ts';
import { attachFileDrop } from '../../ui/file-drop.ts';
import { downloadText } from '../../ui/download.ts';
import { formatPointFile, type PointListResult } from '../../formats/scene.ts';
import { fmt, MIN_POINTS, MAX_POINTS, MAX_COORD } from './params.ts';

export interface PointsPanelHooks {
  getPoints(): number[][];
  setPoints(points: number[][]): void;
  setCoord(i: number, c: number, v: number): void;
  remove(i: number): void;
  notice(text: string, kind?: 'info' | 'warn' | 'error'): void;
  parse(text: string): PointListResult;
  signal: AbortSignal;
}

export function pointsPanel(hooks: PointsPanelHooks) {
  let selected: number | null = null;
  const title = h('span', { id: 'selected-title', text: 'no point selected' });
  const fields = [0, 1, 2].map((c) =>
    numberField(
      'xyz'[c],
      0,
      (v) => {
        if (selected !== null) hooks.setCoord(selected, c, v);
      },
      { id: `p${'xyz'[c]}`, width: '5em', min: -MAX_COORD, max: MAX_COORD },
    ),
  );
  const removeBtn = button(
    'Remove point',
    () => {
      if (selected !== null) hooks.remove(selected);
    },
    { id: 'remove-point', class: 'small' },
  );
  const text = h('textarea', { id: 'points-text', rows: 10, cols: 36, spellcheck: 'false', 'aria-label': 'control points, one a line' });

  const apply = (source: string, what: string) => {
    const r = hooks.parse(source);
    if (!r.ok) return hooks.notice(`${what}: line ${r.line}: ${r.error}.`, 'error');
    if (r.points.length < MIN_POINTS)
      return hooks.notice(`${what}: a Bezier curve needs at least ${MIN_POINTS} control points, this has ${r.points.length}.`, 'error');
    if (r.points.length > MAX_POINTS)
      return hooks.notice(`${what}: at most ${MAX_POINTS} control points, this has ${r.points.length}.`, 'error');
    const far = r.points.findIndex((q) => q.some((x) => Math.abs(x) > MAX_COORD));
    if (far >= 0)
      return hooks.notice(
        `${what}: point ${far} has a coordinate beyond ±${MAX_COORD.toExponential(0)}; keep the control points within ±${MAX_COORD}.`,
        'error',
      );
    hooks.setPoints(r.points);
  };
  const element = h('section', { class: 'panel', id: 'points' });
  const drop = attachFileDrop(element, (name, t) => apply(t, `“${name}”`), {
    accept: '.txt,.pts,text/plain',
    label: 'Open a point list…',
    maxBytes: 4 * 1024 * 1024,
    onError: (m) => hooks.notice(m, 'error'),
    signal: hooks.signal,
  });
  element.append(
    h('h2', { text: 'Control points' }),
    h(
      'div',
      { class: 'row' },
      h(
        'div',
        {},
        h('h3', {}, title),
        h('div', {}, ...fields.map((f) => f.el)),
        h('p', {}, removeBtn, ' ', h('span', { class: 'muted', text: 'or press Delete / Backspace over the views' })),
      ),
      h(
        'div',
        {},
        h('h3', { text: 'All points (one a line: v x y z, # comments)' }),
        text,
        h(
          'div',
          {},
          button('Apply', () => apply(text.value, 'The point list'), { id: 'apply-points', class: 'small' }),
          ' ',
          drop.picker,
          ' ',
          button('Save points…', () => downloadText('icg-control-points.txt', formatPointFile(hooks.getPoints())), {
            id: 'save-points',
            class: 'small',
            title: 'download the control points as a point-list text file',
          }),
          h('span', { class: 'muted', text: ' or drop a file here' }),
        ),
      ),
    ),
  );

  function setSelected(i: number | null) {
    selected = i;
    refresh(i);
  }
  function refresh(i: number | null) {
    const pts = hooks.getPoints();
    if (i !== null && i >= pts.length) i = selected = null;
    title.textContent = i === null ? 'no point selected (click one)' : `point ${i}`;
    for (let c = 0; c < 3; c++) {
      fields[c].input.disabled = i === null;
      fields[c].set(i === null ? 0 : Number(fmt(pts[i][c])));
      if (i === null) fields[c].input.value = '';
    }
    removeBtn.disabled = i === null;
    if (document.activeElement !== text) text.value = pts.map((q) => `v ${q.map(fmt).join(' ')}`).join('\n') + '\n';
  }
  return { element, setSelected, refresh, applyText: apply };
}
