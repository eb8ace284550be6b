// The control points as numbers: fields for the selected point (its z is the third coordinate
// the top view cannot show), and all points as text in the point-list format (`v x y z` per line,
// `#` comments), editable, loadable from a file. A list that is refused says why in the notice
// 'points', which the next list that is taken removes.
import { h, numberField, button } from '../../ui/dom.ts';
import { attachFileDrop } from '../../ui/file-drop.ts';
import { formatPointFile, parsePointList } from '../../formats/scene.ts';
import { fmt, MIN_POINTS, MAX_POINTS, MAX_COORD, type BezierKit } from './params.ts';
import type { Editing } from './editing.ts';

/** Why a point list cannot be the control polygon, or null when it can. */
function refusal(r: ReturnType<typeof parsePointList>): string | null {
  if (!r.ok) return `line ${r.line}: ${r.error}`;
  const n = r.points.length;
  if (n < MIN_POINTS) return `a Bezier curve needs at least ${MIN_POINTS} control points, this has ${n}`;
  if (n > MAX_POINTS) return `at most ${MAX_POINTS} control points, this has ${n}`;
  const far = r.points.findIndex((q) => q.some((x) => Math.abs(x) > MAX_COORD));
  if (far >= 0) return `point ${far} has a coordinate beyond ±${MAX_COORD.toExponential(0)}; keep the control points within ±${MAX_COORD}`;
  return null;
}

export interface PointsPanel {
  element: HTMLElement;
  /** Shows the points and the selection again (`force`: also in a focused field). */
  refresh(force?: boolean): void;
  /** A point list's text from `what` (a file's name, in quotes): the new control polygon, or a notice. */
  applyText(text: string, what: string): void;
}

/** The selected point's x, y and z fields. */
function coordFields(ed: Editing) {
  return [0, 1, 2].map((c) =>
    numberField(
      'xyz'[c],
      0,
      (v) => {
        if (ed.selected !== null) ed.setCoord(ed.selected, c, v);
      },
      { id: `p${'xyz'[c]}`, width: '5em', min: -MAX_COORD, max: MAX_COORD },
    ),
  );
}

export function pointsPanel(kit: BezierKit, ed: Editing): PointsPanel {
  const title = h('span', { id: 'selected-title', text: 'no point selected' });
  const fields = coordFields(ed);
  const removeBtn = button('Remove point', () => ed.selected !== null && ed.remove(ed.selected), { id: 'remove-point', class: 'small' });
  const text = h('textarea', { id: 'points-text', rows: 10, cols: 36, spellcheck: 'false', 'aria-label': 'control points, one a line' });

  const applyText = (source: string, what: string) => {
    const r = parsePointList(source);
    const why = refusal(r);
    kit.notice('points', why && `${what}: ${why}.`, 'error');
    if (!why && r.ok) ed.replace(r.points);
  };
  const element = h('section', { class: 'panel', id: 'points' });
  const drop = attachFileDrop(element, (name, t) => applyText(t, `“${name}”`), {
    accept: '.txt,.pts,text/plain',
    label: 'Open a point list…',
    maxBytes: 4 * 1024 * 1024,
    onError: (m) => kit.notice('points', m, 'error'),
    signal: kit.signal,
  });
  const save = button('Save points…', () => kit.download('icg-control-points.txt', formatPointFile(kit.p.pts)), {
    id: 'save-points',
    class: 'small',
    title: 'download the control points as a point-list text file',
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
          button('Apply', () => applyText(text.value, 'The point list'), { id: 'apply-points', class: 'small' }),
          ' ',
          drop.picker,
          ' ',
          save,
          h('span', { class: 'muted', text: ' or drop a file here' }),
        ),
      ),
    ),
  );

  function refresh(force = false) {
    const pts = kit.p.pts;
    const i = ed.selected !== null && ed.selected < pts.length ? ed.selected : null;
    title.textContent = i === null ? 'no point selected (click one)' : `point ${i}`;
    for (let c = 0; c < 3; c++) {
      const f = fields[c];
      f.input.disabled = i === null;
      if (force || document.activeElement !== f.input) {
        f.input.value = i === null ? '' : fmt(pts[i][c]);
        f.input.classList.remove('invalid');
      }
    }
    removeBtn.disabled = i === null;
    if (force || document.activeElement !== text) text.value = pts.map((q) => `v ${q.map(fmt).join(' ')}`).join('\n') + '\n';
  }
  kit.onRefresh(refresh);
  return { element, refresh, applyText };
}
