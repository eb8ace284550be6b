// icg polygon (lab 3): edge coefficients, orientation, point test and the scanline fill's spans.
import { analysePolygon, testPoint, pointMessage, orientationMessage, type Point, type PointRelation } from '../../raster/polygon.ts';
import { polygonSpans, fillConvexPolygon } from '../../raster/polygon-fill.ts';
import { drawLine } from '../../raster/line.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba, BLACK, WHITE } from '../../raster/color.ts';
import { formatNumber } from '../../math/common.ts';
import { parseArgs, pointList, tuple, toJson, InputError, UsageError } from '../args.ts';
import { COORD_LIMIT, pngSize, writePng } from '../shared.ts';
import { checkOutput, type Io } from '../io.ts';
import type { Command } from '../command.ts';

const FILL = rgba(120, 170, 240);
/** Most vertices accepted: the convexity test is O(n²) (85 ms at 2000 on the build machine; the page allows 64). */
const MAX_POLYGON_VERTICES = 2000;

type Analysis = ReturnType<typeof analysePolygon>;

/** Writes the polygon's PNG (filled when convex, its edges drawn) to `out`; the note that says so. */
async function polygonPng(io: Io, out: string, a: Analysis, sizeFlag: string | true | undefined): Promise<string> {
  const xs = a.vertices.map((p) => p[0]),
    ys = a.vertices.map((p) => p[1]);
  const [w, h] = pngSize(sizeFlag, xs.length ? Math.max(...xs) : 0, ys.length ? Math.max(...ys) : 0);
  const fb = new Framebuffer(w, h).clear(WHITE);
  if (a.convex) fillConvexPolygon(fb, a.vertices, FILL);
  const n = a.vertices.length;
  for (let i = 0; i < n; i++) {
    const p = a.vertices[i],
      q = a.vertices[(i + 1) % n];
    drawLine(fb, p[0], p[1], q[0], q[1], BLACK);
  }
  await writePng(io, out, fb);
  return `wrote ${out} (${w}×${h})`;
}

/** The plain-text answer: dropped vertices, orientation or why it is not filled, the edges, the test, the fill. */
function polygonText(a: Analysis, test: PointRelation | null, spans: ReturnType<typeof polygonSpans>, note: string): string {
  const f = (v: number) => formatNumber(v, 10);
  const lines: string[] = [];
  if (a.dropped) lines.push(`${a.dropped} repeated vertex${a.dropped > 1 ? 'es' : ''} dropped`);
  if (a.shape === 'too-few' || a.shape === 'collinear') lines.push(`The polygon is degenerate: ${a.reason}; it is not filled.`);
  else {
    lines.push(orientationMessage(a)); // the page's words: which edges break criterion 3.2, if any
    if (!a.convex) lines.push(`The polygon is ${a.reason}; it is not filled and no point is tested.`);
  }
  if (a.edges.length) {
    lines.push('edge          a          b          c');
    a.edges.forEach((e, i) => lines.push(`b${String(i).padEnd(3)} ${e.map((v) => f(v).padStart(10)).join(' ')}`));
  }
  if (test) lines.push(pointMessage(test));
  if (a.convex) lines.push(`${spans.length} scanlines filled, ${spans.reduce((s, [, x0, x1]) => s + x1 - x0 + 1, 0)} pixels`);
  if (note) lines.push(note);
  return lines.join('\n');
}

export const polygonCommand: Command = {
  name: 'polygon',
  usage: `polygon --points "x,y x,y ..." [--test x,y] [--json] [--out FILE.png] [--size WxH]   convex polygon (lab 3); at most ${MAX_POLYGON_VERTICES} vertices, |coordinates| ≤ ${COORD_LIMIT}`,
  async run(argv, io) {
    const { positionals, flags } = parseArgs(argv, ['points', 'test', 'out', 'size']);
    if (positionals.length) throw new UsageError(`unexpected argument "${positionals[0]}" (give the vertices with --points)`);
    const pointsText = flags.get('points');
    if (typeof pointsText !== 'string') throw new UsageError('--points is required');
    const count = pointsText.trim().split(/\s+/).filter(Boolean).length; // refused before any parsing or work
    if (count > MAX_POLYGON_VERTICES) throw new InputError(`--points: at most ${MAX_POLYGON_VERTICES} vertices, got ${count}`);
    const pts = pointList(pointsText, 2) as unknown as Point[];
    const check = (v: number, what: string) => {
      if (Math.abs(v) > COORD_LIMIT) throw new InputError(`${what} ${v} is out of range ±${COORD_LIMIT}`);
    };
    pts.forEach((p, i) => p.forEach((v) => check(v, `--points: point ${i + 1} coordinate`)));
    const testText = flags.get('test');
    const tp = typeof testText === 'string' ? tuple(testText, 2, '--test') : null;
    tp?.forEach((v) => check(v, '--test coordinate'));
    const out = flags.get('out');
    if (typeof out === 'string') await checkOutput(io, out); // before any work

    const a = analysePolygon(pts);
    const test: PointRelation | null = tp && a.convex ? testPoint(a.edges, tp[0], tp[1]) : null;
    const spans = a.convex ? polygonSpans(a.vertices) : [];

    const note = typeof out === 'string' ? await polygonPng(io, out, a, flags.get('size')) : '';

    if (flags.has('json')) {
      io.out(toJson({ clockwise: a.clockwise, reversed: a.reversed, convex: a.convex, edges: a.edges, test, spans }));
      return;
    }
    io.out(polygonText(a, test, spans, note));
  },
};
