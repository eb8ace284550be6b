// The page's parameters, as the URL hash stores them: each view's eps, m, area and resolution,
// Julia's c, the palette and smooth colouring. Defaults are the assignment's two examples.
import { example, type FractalKind, type FractalView, PALETTES } from '../../fractal/index.ts';
import type { Schema, Values } from '../../formats/params.ts';
import { parseNumberList, formatNumberList } from '../../formats/numlist.ts';
import { deepViewProblem, deepWidthProblem, deepCoordinateProblem, type DeepView } from '../../fractal/deep/index.ts';

/** Page resolution limits (the PNG export goes further, up to EXPORT_MAX_SIDE). */
export const PAGE_MAX_SIDE = 2048;
export const EXPORT_MAX_SIDE = 8192;
/** Largest |u|, |v| and |c| a link may give: the sets lie within |z| ≤ 2, and beyond ±1e6 a span could overflow to Infinity. */
export const MAX_COORD = 1e6;
/** Largest eps: above about 1e154 the squared bound |z|² < eps² overflows. */
export const MAX_EPS = 1e100;

const pair = (def: [number, number], ordered: boolean) => ({
  type: 'custom' as const,
  default: def,
  parse: (t: string) => {
    const v = parseNumberList(t, 2);
    return v && Math.abs(v[0]) <= MAX_COORD && Math.abs(v[1]) <= MAX_COORD && (!ordered || v[0] < v[1]) ? (v as [number, number]) : null;
  },
  format: (v: [number, number]) => formatNumberList(v),
});
const sizeParam = (def: [number, number]) => ({
  type: 'custom' as const,
  default: def,
  parse: (t: string) => {
    const m = /^(\d+)x(\d+)$/.exec(t.trim());
    if (!m) return null;
    const w = Number(m[1]),
      h = Number(m[2]);
    return w >= 1 && h >= 1 && w <= PAGE_MAX_SIDE && h <= PAGE_MAX_SIDE ? ([w, h] as [number, number]) : null;
  },
  format: (v: [number, number]) => `${v[0]}x${v[1]}`,
});

/**
 * A decimal string of a deep view, empty when the view is a float one. A link's bad value (not a
 * decimal, a width beyond 1e-10000 … 1e100, a coordinate beyond 1e90) gets the kit's notice and
 * falls back to empty (the float area of mu/mv rules); the whole view is checked again when it is made.
 */
const deepText = (problem: (t: string) => string | null) => ({
  type: 'custom' as const,
  default: '' as string,
  parse: (t: string) => (t === '' || problem(t) === null ? t : null),
  explain: (t: string) => `is refused: ${problem(t)}`,
  format: (v: string) => v,
});
const width = deepText((t) => deepWidthProblem(t));
const coordinate = (what: string) => deepText((t) => deepCoordinateProblem(t, what));

const M = example('mandelbrot'),
  J = example('julia');
/** The views' default on-screen resolutions: the height shared, the width from the area's aspect. */
const DEFAULT_SIZE = { mandelbrot: [480, 480] as [number, number], julia: [400, 480] as [number, number] };

export const schema = {
  meps: { type: 'number', default: M.eps, min: 1e-300, max: MAX_EPS },
  mm: { type: 'number', default: M.m, min: 1, max: 100000, int: true },
  mu: pair([M.uMin, M.uMax], true),
  mv: pair([M.vMin, M.vMax], true),
  msize: sizeParam(DEFAULT_SIZE.mandelbrot),
  jeps: { type: 'number', default: J.eps, min: 1e-300, max: MAX_EPS },
  jm: { type: 'number', default: J.m, min: 1, max: 100000, int: true },
  ju: pair([J.uMin, J.uMax], true),
  jv: pair([J.vMin, J.vMax], true),
  jsize: sizeParam(DEFAULT_SIZE.julia),
  c: pair([J.cRe, J.cIm], false),
  palette: { type: 'enum', default: 'assignment', options: PALETTES },
  smooth: { type: 'bool', default: false },
  // deep views: the centre and width as exact decimal strings (mre=-0.74364…&mw=3.2e-87),
  // set while a view is past float64 (then mu/mv hold only the nearest doubles); empty: mu/mv rule
  mre: coordinate('the centre’s real part'),
  mim: coordinate('the centre’s imaginary part'),
  mw: width,
  jre: coordinate('the centre’s real part'),
  jim: coordinate('the centre’s imaginary part'),
  jw: width,
  /** Julia's c exactly, when it was picked on a deep Mandelbrot view (c holds the nearest doubles). */
  cre: coordinate('c’s real part'),
  cim: coordinate('c’s imaginary part'),
  /** Raise m as the zoom deepens. */
  autom: { type: 'bool', default: false },
  /** The pixel the orbit step-through traces: "m:x0,y0" or "j:x0,y0"; empty: none (src/fractal/orbit-trace.ts). */
  orbit: {
    type: 'custom',
    default: '' as string,
    parse: (t: string) => (t === '' || parseOrbitParam(t) ? t : null),
    explain: () => 'is not a pixel to trace (m:x0,y0 or j:x0,y0)',
    format: (v: string) => v,
  },
  /** The orbit walk's step, 0 = z_0 (-1: not walking, the whole orbit); past the orbit's end it clamps. */
  ostep: { type: 'number', default: -1, min: -1, max: 100001, int: true },
} satisfies Schema;
export type Params = Values<typeof schema>;

const key = (kind: FractalKind) => (kind === 'mandelbrot' ? 'm' : 'j');

/** The view of one set from the parameters. */
export function viewOf(p: Params, kind: FractalKind): FractalView {
  const k = key(kind);
  const [uMin, uMax] = p[`${k}u`],
    [vMin, vMax] = p[`${k}v`],
    [width, height] = p[`${k}size`];
  return { kind, eps: p[`${k}eps`], m: p[`${k}m`], uMin, uMax, vMin, vMax, width, height, cRe: p.c[0], cIm: p.c[1] };
}

/** Writes a view back into the parameters (the fields and the URL follow the view). */
export function setView(p: Params, v: FractalView): void {
  const k = key(v.kind);
  p[`${k}eps`] = v.eps;
  p[`${k}m`] = v.m;
  p[`${k}u`] = [v.uMin, v.uMax];
  p[`${k}v`] = [v.vMin, v.vMax];
  p[`${k}size`] = [v.width, v.height];
  if (v.kind === 'julia') p.c = [v.cRe, v.cIm];
}

const deepKeys = (kind: FractalKind) => (kind === 'mandelbrot' ? (['mre', 'mim', 'mw'] as const) : (['jre', 'jim', 'jw'] as const));

/** The deep view of one set when the link or a gesture gave one (a valid centre and width), else null. */
export function deepOf(p: Params, kind: FractalKind): DeepView | null {
  const [re, im, w] = deepKeys(kind).map((k) => p[k]);
  if (!re || !im || !w) return null;
  const f = viewOf(p, kind);
  const exactC = p.cre && p.cim;
  const v: DeepView = {
    kind,
    centerRe: re,
    centerIm: im,
    width: w,
    pixelsX: f.width,
    pixelsY: f.height,
    eps: f.eps,
    m: f.m,
    ...(kind === 'julia' ? { cRe: exactC ? p.cre : String(p.c[0]), cIm: exactC ? p.cim : String(p.c[1]) } : {}),
  };
  return deepViewProblem(v, { maxSide: PAGE_MAX_SIDE, maxPixels: PAGE_MAX_SIDE * PAGE_MAX_SIDE }) === null ? v : null;
}

/** Writes a deep view's strings (null: clears them, the float area rules). */
export function setDeep(p: Params, kind: FractalKind, v: DeepView | null): void {
  const [re, im, w] = deepKeys(kind);
  p[re] = v?.centerRe ?? '';
  p[im] = v?.centerIm ?? '';
  p[w] = v?.width ?? '';
}

/** The `orbit` link parameter: "m:x0,y0" or "j:x0,y0" (empty: no trace). */
export function parseOrbitParam(text: string): { kind: FractalKind; x0: number; y0: number } | null {
  const r = /^([mj]):(\d{1,4}),(\d{1,4})$/.exec(text.trim());
  if (!r) return null;
  return { kind: r[1] === 'm' ? 'mandelbrot' : 'julia', x0: Number(r[2]), y0: Number(r[3]) };
}
export const formatOrbitParam = (kind: FractalKind, x0: number, y0: number): string => `${kind === 'mandelbrot' ? 'm' : 'j'}:${x0},${y0}`;
