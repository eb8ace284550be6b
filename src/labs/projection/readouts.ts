// What lab 5 prints under its views: the largest distance between our projected vertices and
// WebGL's, the table of projected vertices (scene → eye system → plane → pixels), T1 … T5, T, P and
// H, and the notes on the eye (straight above or below the gaze; inside the body).
import type { Body } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { formatNumber } from '../../math/common.ts';
import { h, clear } from '../../ui/dom.ts';
import { scrollRegion } from '../../ui/scroll-region.ts';
import { glPixel } from '../../view/gl-matrices.ts';
import { toEyeAt, projectPoint, notProjected } from '../../view/project.ts';
import { viewUp, perspective, matrixRows } from '../../view/transform.ts';
import { toPixel } from '../../view/viewport.ts';
import { FIRST_SHAPE_VERTEX, type Drawn } from './picture.ts';

const MAX_ROWS = 30;
/** Shown instead of a number beyond any double: a vertex with z_o a hair above 0, level with the eye. */
const TOO_LARGE = 'too large (z_o ≈ 0)';
const HEAD = ['#', 'scene x, y, z', 'eye x_o, y_o, z_o', 'plane x_p, y_p', 'our pixel', 'WebGL pixel', 'distance'];
const f = (x: number) => (Number.isFinite(x) ? formatNumber(x, 5) : TOO_LARGE);
const px = (x: number) => (Number.isFinite(x) ? x.toFixed(2) : TOO_LARGE);
/** A distance in pixels: 4 decimals, or the exponent when it is below a thousandth. */
const dist4 = (d: number) => (d > 0 && d < 1e-3 ? d.toExponential(1) : d.toFixed(4));

export class ProjectionReadout {
  readonly compare = h('p', { class: 'result', id: 'gl-distance' });
  readonly mats = h('div', { class: 'mats', id: 'matrices' });
  readonly table = h('div', { id: 'projected' });
  readonly eyeWarning = h('div', { id: 'eye-warning' });
  readonly alphaNote = h('div', { id: 'alpha-note' });

  show(d: Drawn, eye: readonly number[], gaze: readonly number[], body: Body | null): void {
    for (const el of [this.mats, this.table, this.eyeWarning, this.alphaNote]) clear(el);
    if (!d.ok) {
      this.compare.textContent = '—';
      return;
    }
    if (d.view.vertical) this.alphaNote.append(verticalNote(eye[2] > gaze[2], d.view.T));
    this.vertices(d, eye);
    this.matrices(d);
    if (body) {
      const r = pointInBody(body, eye);
      if (r.verdict !== 'outside')
        this.eyeWarning.append(
          h('div', {
            class: 'notice warn',
            text: `The eye is ${r.verdict === 'inside' ? 'inside' : 'on the surface of'} the body (5.3: "the eye must not be specified inside of the object"). What is behind the eye is clipped at the near plane.`,
          }),
        );
    }
  }

  /** Ours against WebGL's placement of every vertex (in front of the eye), and the first rows of the table. */
  private vertices(d: Extract<Drawn, { ok: true }>, eye: readonly number[]): void {
    const { T, H } = d.view,
      { verts } = d.scene;
    const e = [0, 0, 0],
      ours = [0, 0];
    let worst = 0,
      compared = 0,
      behind = 0;
    const rows: HTMLElement[] = [];
    const n = verts.length / 3;
    for (let i = FIRST_SHAPE_VERTEX; i < n; i++) {
      const [x, y, z] = [verts[i * 3], verts[i * 3 + 1], verts[i * 3 + 2]];
      toEyeAt(e, T, eye, x, y, z);
      const pp = projectPoint(e, H);
      const gp = glPixel(d.glm, d.vp, x, y, z);
      let dist = NaN;
      if (pp) toPixel(d.vp, pp[0], pp[1], ours);
      if (pp && gp && e[2] >= H * 0.01) dist = Math.hypot(ours[0] - gp[0], ours[1] - gp[1]);
      // a vertex a hair in front of the eye can land beyond any double on the plane: not compared
      if (Number.isFinite(dist)) {
        worst = Math.max(worst, dist);
        compared++;
      } else dist = NaN;
      if (!pp) behind++;
      if (rows.length < MAX_ROWS)
        rows.push(
          h(
            'tr',
            {},
            ...[
              String(i - 3),
              `${f(x)}, ${f(y)}, ${f(z)}`,
              `${f(e[0])}, ${f(e[1])}, ${f(e[2])}`,
              pp ? `${f(pp[0])}, ${f(pp[1])}` : (notProjected(e) ?? 'behind the eye'), // at the eye, in its plane or behind it
              pp ? `${px(ours[0])}, ${px(ours[1])}` : '—',
              gp ? `${px(gp[0])}, ${px(gp[1])}` : '—',
              Number.isNaN(dist) ? '—' : dist4(dist),
            ].map((text) => h('td', { text })),
          ),
        );
    }
    const c = this.compare;
    c.textContent = compared
      ? `Largest distance between our projected vertices and WebGL's: ${dist4(worst)} px over ${compared} vertices${worst < 0.5 ? ' (under half a pixel)' : ''}${behind ? `; ${behind} not in front of the eye` : ''}.`
      : 'No vertex is in front of the eye.';
    c.dataset.worst = String(worst);
    c.classList.toggle('bad', worst >= 0.5);
    const shapes = n - FIRST_SHAPE_VERTEX;
    this.table.append(
      h('p', {
        class: 'muted',
        text: `Scene → eye system (x_o, y_o, z_o) = [x y z 1] T → plane (x_p, y_p) by 5.9 → pixels by the shared viewport (y up, integer = pixel centre; ${formatNumber(d.vp.scale, 5)} px per plane unit). ${shapes > MAX_ROWS ? `First ${MAX_ROWS} of ${shapes} vertices.` : ''}`,
      }),
      scrollRegion(
        h('table', { class: 'data pv' }, h('tr', {}, ...HEAD.map((t) => h('th', { text: t }))), ...rows),
        'the projected vertices',
      ),
    );
  }

  /** T1 … T5, T, P and H. */
  private matrices(d: Extract<Drawn, { ok: true }>): void {
    const v = d.view;
    const mt = (name: string, m: ArrayLike<number>) =>
      h(
        'div',
        { 'data-matrix': name },
        h('div', { class: 'mono', text: `${name} =` }),
        h('table', { class: 'm' }, ...matrixRows(m).map((r) => h('tr', {}, ...r.map((x) => h('td', { text: formatNumber(x, 5) }))))),
      );
    this.mats.append(
      ...(['T1', 'T2', 'T3', 'T4', 'T5', 'T'] as const).map((k) => mt(k, v[k])),
      mt('P', perspective(v.H)),
      // 8 digits at any size: H may be 1e-12 (formatNumber shows what is below 1e-12 as 0)
      h('div', { class: 'mono', id: 'H-value', text: `H = |O − G| = ${Number(v.H.toPrecision(8))}` }),
    );
  }
}

/** The eye straight above or below the gaze: which α the page takes, and WebGL's up vector. */
function verticalNote(above: boolean, T: ArrayLike<number>): HTMLElement {
  const up = viewUp(T)
    .map((c) => formatNumber(c, 5))
    .join(' ');
  return h('div', {
    class: 'notice info',
    text: `The eye is straight ${above ? 'above' : 'below'} the gaze (x_g1 = y_g1 = 0), so 5.3 gives no α (sin α and cos α are 0/0): this page takes α = 0 (T2 = I, β = ${above ? '180' : '0'}°), and scene ${above ? '+x' : '−x'} is up on the screen. WebGL's lookAt gets that up vector, (${up}), since (0 0 1) is parallel to the view.`,
  });
}
