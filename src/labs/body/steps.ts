// #/body's step-through on the kit's control set. A convex body: one step per plane,
// VR_i = A x + B y + C z + D at V (4.12), its sign coloured, the face outlined on the drawing and
// its row of the planes table highlighted (the table turns to its page). Any other body: the ray
// of the parity test (4.8) drawn from V, then one step per crossing along it, counted, the last
// step saying the parity and the verdict. The link's `step` is the index (0: the first plane, or
// the ray before its first crossing; -1: not walking).
import type { Body } from '../../geometry/body.ts';
import { parityRay, planeSide, type ParityRay } from '../../geometry/inside.ts';
import { formatNumber } from '../../math/common.ts';
import { orthoPixel, type OrthoProjection } from '../../view/ortho.ts';
import type { CanvasView } from '../../ui/canvas-view.ts';
import { h } from '../../ui/dom.ts';
import { dashedLine } from '../../ui/overlay-marks.ts';
import { stepThrough, towardsResult, type StepThrough } from '../../app/step-through.ts';
import { stepLink, type StepLinkKit } from '../../app/step-link.ts';
import './steps.css';

const num = (v: number) => formatNumber(v, 4);
const pt = (v: ArrayLike<number>) => `(${num(v[0])}, ${num(v[1])}, ${num(v[2])})`;

const verdictWord = (v: string) => (v === 'surface' ? 'ON THE SURFACE' : v.toUpperCase());

/** Step i's sentence for a convex body (one plane per step). */
function planeSentence(b: Body, v: readonly number[], i: number): string {
  const { vr, sign } = planeSide(b, i, v);
  const F = b.faces;
  const head = `Plane ${i + 1} of ${b.faceCount} (face ${F[i * 3] + 1} ${F[i * 3 + 1] + 1} ${F[i * 3 + 2] + 1}): VR_${i + 1} = ${num(vr)}`;
  const where =
    sign < 0 ? ' < 0, V is below this plane' : sign > 0 ? ' > 0, V is above this plane: outside (4.13)' : ' = 0, V is in this plane';
  if (i < b.faceCount - 1) return `${head}${where}.`;
  let worst = -1;
  for (let f = 0; f < b.faceCount; f++) worst = Math.max(worst, planeSide(b, f, v).sign);
  const end =
    worst < 0
      ? 'every VR_i < 0: V is INSIDE (4.12)'
      : worst > 0
        ? 'some VR_i > 0: V is OUTSIDE (4.13)'
        : 'no VR_i > 0, some = 0: V is ON THE SURFACE';
  return `${head}${where}; the last plane: ${end}.`;
}

/** Step i's sentence for the parity test (step 0: the ray, step k: its k-th crossing). */
function raySentence(r: ParityRay, i: number): string {
  const n = r.crossings.length;
  if (!r.direction) return `V is on the surface: no ray is cast; V is ${verdictWord(r.verdict)} the body.`;
  const parity = (k: number) => (k % 2 ? 'odd' : 'even');
  const end = i === n ? ` That is all: ${n} crossing${n === 1 ? '' : 's'}, ${parity(n)}, so V is ${verdictWord(r.verdict)} the body.` : '';
  if (i === 0) {
    const thrown = r.grazed
      ? ` (${r.grazed} direction${r.grazed > 1 ? 's' : ''} before it grazed an edge or a vertex and ${r.grazed > 1 ? 'were' : 'was'} thrown away)`
      : '';
    return `The ray from V along d = ${pt(r.direction)}${thrown}; crossings counted: 0.${end}`;
  }
  const c = r.crossings[i - 1];
  return `Crossing ${i} of ${n}: face ${c.face + 1} at t = ${num(c.t)}, the point ${pt(c.point)}; count ${i} (${parity(i)}).${end}`;
}

export interface BodyStepsKit extends StepLinkKit<'step'> {
  redraw(): void;
}

export interface BodySteps {
  readonly el: HTMLElement;
  /** The current step's sentence (hidden while not stepping). */
  readonly now: HTMLElement;
  readonly st: StepThrough;
  /**
   * The page's drawing calls this first with what it shows; returns the face whose row to highlight (convex, stepping), else -1.
   * `settled`: false while a link's body is still on its way (the link's step then waits for it).
   */
  update(body: Body, v: readonly number[], proj: OrthoProjection, settled?: boolean): number;
  /** The face index of the current step's row (or -1), to turn the table's page to. */
  readonly face: number;
}

export function bodySteps(kit: BodyStepsKit, view: CanvasView): BodySteps {
  let body: Body | null = null,
    v: readonly number[] = [0, 0, 0],
    proj: OrthoProjection | null = null,
    ray: ParityRay | null = null,
    key = '',
    inDraw = false;
  const convex = () => !!body?.convex;
  const now = h('p', { id: 'body-step-now', class: 'body-step-now', hidden: true });
  const st = stepThrough(
    kit,
    towardsResult('verdict', {
      id: 'body-step',
      label: 'step through',
      titles: { next: 'next step (convex: the next plane; otherwise: the next crossing of the ray)' },
      count: () => (!body ? 0 : convex() ? body.faceCount : (ray?.crossings.length ?? 0) + 1),
      show: (i) => {
        const s = sentence(i);
        now.textContent = i < 0 ? idle() : s;
        now.hidden = i < 0; // the layout at rest stays as it was
        now.dataset.sign = i >= 0 && body && convex() ? String(planeSide(body, i, v).sign) : '';
        if (!inDraw) kit.redraw(); // the table's row and the overlay
        link.moved(i);
        return { sentence: s };
      },
    }),
  );
  const link = stepLink(kit, 'step', () => st.playing); // the link's `step`: a shared link reopens the walk there
  const idle = () =>
    !body
      ? ''
      : convex()
        ? `The body is convex: Step walks its ${body.faceCount} planes, VR_i at V for each (4.12).`
        : `The body is not convex: Step casts the ray of the parity test from V and counts its crossings (4.8).`;
  const sentence = (i: number) => (!body || i < 0 ? 'the verdict' : convex() ? planeSentence(body, v, i) : raySentence(ray!, i));
  const el = h('div', { class: 'body-steps', id: 'body-steps' }, st.el, now);

  const toCss = (q: ArrayLike<number>): [number, number] => {
    const [x, y] = orthoPixel(proj!, q); // the drawing's own map (an axis drawing or the eye view)
    return view.toCss(x + 0.5, y + 0.5);
  };
  view.addOverlay((o) => {
    const i = st.index;
    if (!body || i < 0) return;
    o.save();
    if (convex()) drawPlane(o, body, i, v, toCss);
    else if (ray?.direction) drawRay(o, body, ray, i, v, toCss);
    o.restore();
  });

  return {
    el,
    now,
    st,
    get face() {
      return body && convex() && st.index >= 0 ? st.index : -1;
    },
    update(b, point, m, settled = true) {
      proj = m;
      const k = point.join(',');
      const wanted = settled ? link.take() : null; // a link's step (at the start, Back / Forward), clamped to the walk's last
      const fresh = b !== body || k !== key;
      if (fresh) {
        body = b;
        v = [...point];
        key = k;
        ray = b.convex ? null : parityRay(b, point);
      }
      inDraw = true;
      if (wanted !== null && wanted >= 0 && (fresh || wanted !== st.index)) st.set(wanted);
      else if (fresh || (wanted === -1 && st.index >= 0)) st.reset(); // a new body or V (or a link without a step): leave the walk
      inDraw = false;
      return this.face;
    },
  };
}

type ToCss = (q: ArrayLike<number>) => [number, number];

/** The convex walk's step i: face i filled in its plane's sign colour (green: V inside, red: outside, orange: on it). */
function drawPlane(o: CanvasRenderingContext2D, body: Body, i: number, v: readonly number[], toCss: ToCss): void {
  const F = body.faces,
    V = body.vertices;
  const sign = planeSide(body, i, v).sign;
  const colour = sign < 0 ? '27,127,59' : sign > 0 ? '179,38,30' : '214,120,0';
  o.beginPath();
  for (let k = 0; k < 3; k++) {
    const [x, y] = toCss(V.subarray(F[i * 3 + k] * 3, F[i * 3 + k] * 3 + 3));
    if (k) o.lineTo(x, y);
    else o.moveTo(x, y);
  }
  o.closePath();
  o.fillStyle = `rgba(${colour},0.25)`;
  o.fill();
  o.strokeStyle = `rgb(${colour})`;
  o.lineWidth = 3;
  o.stroke();
}

/** The parity walk's step i: the ray from V, and its first i crossings numbered (the last one current). */
function drawRay(o: CanvasRenderingContext2D, body: Body, ray: ParityRay, i: number, v: readonly number[], toCss: ToCss): void {
  const d = ray.direction!;
  const far = 4 * Math.max(...body.size, 1e-9);
  dashedLine(o, toCss(v), toCss([v[0] + far * d[0], v[1] + far * d[1], v[2] + far * d[2]]), {
    color: '#e06a00',
    width: 2,
    dash: [6, 4],
  });
  o.font = '12px system-ui, sans-serif';
  for (let k = 0; k < i && k < ray.crossings.length; k++) {
    const [x, y] = toCss(ray.crossings[k].point);
    const current = k === i - 1;
    o.fillStyle = current ? '#c01870' : '#7a4fc4';
    o.beginPath();
    o.arc(x, y, current ? 6 : 4, 0, Math.PI * 2);
    o.fill();
    o.fillStyle = 'rgba(255,255,255,0.85)';
    o.fillRect(x + 6, y - 17, o.measureText(String(k + 1)).width + 4, 14);
    o.fillStyle = current ? '#c01870' : '#7a4fc4';
    o.fillText(String(k + 1), x + 8, y - 6);
  }
}
