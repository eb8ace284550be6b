// Lab 8, #/fractals: the Mandelbrot and Julia sets of assignment 8 side by side, explorable
// (wheel zoom, drag pan, shift-drag rectangle, Reset, Back/Forward), c picked on the Mandelbrot
// view, a WebGL (float32) rendering compared pixel by pixel, and PNG export at any resolution.
import './fractals.css';
import { PALETTES, PALETTE_LABELS, type FractalKind, type PaletteName } from '../../fractal/index.ts';
import { h, button } from '../../ui/dom.ts';
import { defaults } from '../../formats/params.ts';
import { definePage, type Kit } from '../../app/page-kit.ts';
import { schema, viewOf, setView, deepOf, setDeep, type Params } from './params.ts';
import { isDeep, approxFloat, toFloatView, autoM, type DeepView } from '../../fractal/deep/approx.ts';
import { pixelCenter } from '../../fractal/deep/index.ts';
import { FractalPanel, type ViewChange } from './panel.ts';
import { shortestInPixel } from '../../fractal/pick.ts';
import { viewFields } from './view-fields.ts';
import { showVerdict, drawCMarker } from './verdict.ts';
import { compareSection } from './compare.ts';
import { exportSection } from './export-section.ts';
import { yourCode } from '../../app/your-code/panel.ts';
import { fractalsCode } from './code.ts';
import { orbitSteps } from './steps.ts';

export { schema }; // tests/e2e/garbage.spec.ts feeds garbage to each of its keys

const KINDS: FractalKind[] = ['mandelbrot', 'julia'];
const TITLES = {
  mandelbrot: 'Mandelbrot set: c = u0 + i·v0, z0 = 0',
  julia: 'Julia set: z0 = u0 + i·v0, c entered',
};

const page = definePage(schema, (kit) => {
  const p = kit.p;
  const pal = () => p.palette as PaletteName;
  kit.root.append(toolbar(kit));

  const panels = {} as Record<FractalKind, FractalPanel>;
  const compare = compareSection(panels, pal);
  const verdict = h('p', { class: 'fractal-verdict', id: 'julia-verdict' });
  const orbit = orbitSteps(kit, panels); // the step-through of one pixel's orbit (orbit.ts)

  // what each panel shows: it renders again only when its view or the colouring changed
  const shown: Record<FractalKind, string> = { mandelbrot: '', julia: '' };
  const resolve = (kind: FractalKind) => resolveView(p, kind);
  const show = (kind: FractalKind) => {
    const { v, deep } = resolve(kind);
    const key = shownKey(p, kind, v, deep);
    if (key === shown[kind] && panels[kind].state !== 'invalid') return;
    shown[kind] = key;
    panels[kind].setPaletteQuiet(pal(), p.smooth);
    panels[kind].render(v, deep);
  };
  /** A view given by its exact centre and width (a link): the area's fields show its nearest doubles. */
  const syncFields = (kind: FractalKind) => {
    if (!deepOf(p, kind)) return;
    const f = viewOf(p, kind),
      { v } = resolve(kind);
    if (f.uMin === v.uMin && f.uMax === v.uMax && f.vMin === v.vMin && f.vMax === v.vMax) return;
    setView(p, { ...f, uMin: v.uMin, uMax: v.uMax, vMin: v.vMin, vMax: v.vMax });
    kit.refresh();
  };
  const drawAll = () => {
    for (const k of KINDS) syncFields(k);
    for (const k of KINDS) show(k);
    panels.mandelbrot.refreshOverlay();
    showVerdict(verdict, p);
    orbit.sync();
  };

  // a gesture renders its view at once; the fields follow, the link is written on the next frame
  const onView = (kind: FractalKind) => (v: ReturnType<typeof viewOf>, deep: DeepView | null, how: ViewChange, commit: boolean) => {
    if (p.autom && how !== 'live-pan') ({ v, deep } = withAutoM(v, deep));
    setView(p, v);
    setDeep(p, kind, deep);
    kit.refresh();
    show(kind);
    if (how === 'live-pan') kit.redraw();
    else kit.changed({ push: commit });
  };
  const pickC = (x0: number, y0: number, live: boolean) => {
    setC(p, panels.mandelbrot, x0, y0);
    if (!live) orbit.trace('mandelbrot', x0, y0);
    kit.refresh();
    show('julia');
    kit.changed(live ? { live } : { push: true }); // Alt-hover: saved at the live rate; a click: a history entry
  };

  const row = h('div', { class: 'fractal-row' });
  for (const kind of KINDS) {
    const mandelbrot = kind === 'mandelbrot';
    const panel = new FractalPanel(viewOf(p, kind), pal(), p.smooth, {
      label: mandelbrot ? 'Mandelbrot set' : 'Julia set',
      onView: onView(kind),
      onPick: mandelbrot ? pickC : (x0, y0, live) => !live && orbit.trace('julia', x0, y0),
      onRendered: () => compare.onRendered(kind),
      home: () => ({ ...viewOf(defaults(schema) as Params, kind), cRe: p.c[0], cIm: p.c[1] }),
      overlay: mandelbrot ? (o, cv, v) => drawCMarker(o, cv, v, p.c) : undefined,
    });
    panels[kind] = panel;
    row.append(viewSection(kit, kind, panel, mandelbrot ? null : verdict));
  }
  orbit.attach();
  const exporter = exportSection(panels, () => ({ palette: pal(), smooth: p.smooth }), p.msize);
  kit.root.append(row, orbit.el, compare.el, exporter.el);
  yourCode(kit, fractalsCode(kit));

  kit.draw(drawAll);
  kit.onLink(drawAll); // Back/Forward and pasted links render at once, as a gesture does
  kit.onCleanup(() => {
    compare.dispose();
    exporter.dispose();
    for (const k of KINDS) panels[k].dispose();
  });
});
export const mount = page.mount;

/** What a panel shows, as a key: it renders again only when this changed (Mandelbrot's ignores c). */
function shownKey(p: Params, kind: FractalKind, v: ReturnType<typeof viewOf>, deep: DeepView | null): string {
  const julia = kind === 'julia';
  return JSON.stringify({ ...v, cRe: julia ? v.cRe : 0, cIm: julia ? v.cIm : 0, deep, pal: p.palette, s: p.smooth });
}

/** A set's section: its title, its area's fields, (Julia's) verdict and the panel. */
function viewSection(kit: Kit<typeof schema>, kind: FractalKind, panel: FractalPanel, verdict: HTMLElement | null): HTMLElement {
  return h(
    'section',
    { class: 'panel fractal-view', id: `${kind}-section` },
    h('h2', { text: TITLES[kind] }),
    viewFields(kit, kind),
    verdict,
    panel.element,
  );
}

/** The view of one set: the float area, or past float64 the exact centre and width of the link. */
function resolveView(p: Params, kind: FractalKind): { v: ReturnType<typeof viewOf>; deep: DeepView | null } {
  const d = deepOf(p, kind);
  if (!d) return { v: viewOf(p, kind), deep: null };
  return isDeep(d) ? { v: approxFloat(d), deep: d } : { v: toFloatView(d), deep: null };
}

/** Auto m: m grows with the zoom's depth (never lowered). */
function withAutoM(v: ReturnType<typeof viewOf>, deep: DeepView | null): { v: ReturnType<typeof viewOf>; deep: DeepView | null } {
  const m = autoM(v.m, deep ? deep.width : String(v.uMax - v.uMin));
  return { v: { ...v, m }, deep: deep ? { ...deep, m } : null };
}

/** Julia's c from pixel (x0, y0) of the Mandelbrot panel. */
function setC(p: Params, panel: FractalPanel, x0: number, y0: number): void {
  const mv = panel.current;
  const deep = panel.exact;
  if (deep) {
    // past float64: the pixel's exact point (formula (1) in decimals), c holds its nearest doubles
    const c = pixelCenter(deep, x0, y0);
    p.cre = c.re;
    p.cim = c.im;
    p.c = [Number(c.re), Number(c.im)];
  } else {
    // formula (1): c is the point of that pixel, written as the shortest decimal that maps back to it
    p.c = [shortestInPixel(mv.uMin, mv.uMax, mv.width, x0), shortestInPixel(mv.vMin, mv.vMax, mv.height, y0)];
    p.cre = p.cim = '';
  }
}

/** The palette, smooth colouring and Reset (back to the assignment's two examples, one history entry). */
function toolbar(kit: Kit<typeof schema>): HTMLElement {
  const reset = () => {
    Object.assign(kit.p, defaults(schema));
    kit.refresh();
    kit.changed({ push: true });
  };
  return h(
    'div',
    { class: 'panel fractal-toolbar' },
    kit.select(
      'palette',
      'palette',
      PALETTES.map((n) => [n, PALETTE_LABELS[n]] as const),
    ).el,
    kit.check('smooth', 'smooth colouring (continuous escape value)').el,
    kit.check('autom', 'auto m (raise m as you zoom in)', { id: 'auto-m' }).el,
    button('Reset', reset, { id: 'fractal-reset', title: 'back to the assignment’s two examples' }),
  );
}
