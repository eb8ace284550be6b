// icg line (lab 2): the pixels of Bresenham's line, as text, JSON or a PNG.
import { bresenham } from '../../raster/line.ts';
import { bresenhamFloat, floatProcedureLimit } from '../../raster/line-float.ts';
import { bresenhamTrace, bresenhamFloatTrace, type LineStep } from '../../raster/line-trace.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { BLACK, WHITE } from '../../raster/color.ts';
import { formatNumber } from '../../math/common.ts';
import { parseArgs, numbers, toJson, InputError } from '../args.ts';
import { checkOutput } from '../io.ts';
import { COORD_LIMIT, pngSize, writePng } from '../shared.ts';
import type { Command } from '../command.ts';

/** Whole-number coordinates within ±COORD_LIMIT. */
function pixelCoordinates(texts: string[], count: number, what: string): number[] {
  const v = numbers(texts, count, what);
  v.forEach((x, i) => {
    if (!Number.isInteger(x))
      throw new InputError(`${what}: coordinate #${i + 1} (${x}) must be a whole number (integer coordinates name pixels)`);
    if (Math.abs(x) > COORD_LIMIT) throw new InputError(`${what}: coordinate #${i + 1} (${x}) is out of range ±${COORD_LIMIT}`);
  });
  return v;
}

/** Most steps the plain --trace table lists (--json has them all). */
const TRACE_TABLE_ROWS = 40;

const fmt = (v: number | null) => (v === null ? '—' : formatNumber(v, 6));

/** The plain --trace table: one row per pixel, the first TRACE_TABLE_ROWS of them. */
function traceTable(steps: LineStep[], major: 'x' | 'y', useFloat: boolean): string[] {
  const minor = major === 'x' ? 'y' : 'x';
  const name = useFloat ? 'D' : 'e';
  const rows = [
    `steps (${name}: the decision variable when the pixel is drawn; ${minor} steps when ${useFloat ? 'D > 0' : 'the next pixel is the diagonal one'}; d1, d2: distances of the line from the two candidates, 2.4.1):`,
    `${'i'.padStart(5)} ${'x'.padStart(6)} ${'y'.padStart(6)} ${name.padStart(10)} ${(minor + ' steps').padStart(8)} ${'d1'.padStart(9)} ${'d2'.padStart(9)}`,
  ];
  steps
    .slice(0, TRACE_TABLE_ROWS)
    .forEach((s, i) =>
      rows.push(
        `${String(i).padStart(5)} ${String(s.x).padStart(6)} ${String(s.y).padStart(6)} ${fmt(s.d).padStart(10)} ${(s.stepped ? 'yes' : 'no').padStart(8)} ${fmt(s.d1).padStart(9)} ${fmt(s.d2).padStart(9)}`,
      ),
    );
  if (steps.length > TRACE_TABLE_ROWS) rows.push(`… ${steps.length - TRACE_TABLE_ROWS} more steps (--trace --json lists them all)`);
  return rows;
}

export const lineCommand: Command = {
  name: 'line',
  usage:
    "line x1 y1 x2 y2 [--float] [--trace] [--json] [--out FILE.png] [--size WxH]   Bresenham line (lab 2); --trace: each pixel's decision variable d (--float: D of 2.6.1), whether the minor coordinate stepped, d1 and d2",
  async run(argv, io) {
    const { positionals, flags } = parseArgs(argv, ['out', 'size'], ['json', 'float', 'trace']);
    const [x1, y1, x2, y2] = pixelCoordinates(positionals, 4, 'line');
    const out = flags.get('out');
    if (typeof out === 'string') await checkOutput(io, out); // before any work
    const useFloat = flags.has('float');
    const trace = flags.has('trace') ? (useFloat ? bresenhamFloatTrace : bresenhamTrace)(x1, y1, x2, y2) : null;
    const pixels: [number, number][] = trace ? trace.pixels : [];
    if (!trace) (useFloat ? bresenhamFloat : bresenham)(x1, y1, x2, y2, (x, y) => pixels.push([x, y]));
    let note = '';
    if (typeof out === 'string') {
      const [w, h] = pngSize(flags.get('size'), Math.max(x1, x2), Math.max(y1, y2));
      const fb = new Framebuffer(w, h).clear(WHITE);
      for (const [x, y] of pixels) fb.setPixel(x, y, BLACK);
      await writePng(io, out, fb);
      note = `wrote ${out} (${w}×${h})`;
    }
    if (flags.has('json')) {
      // the four fields of the issue first, then what the page shows beside them
      const steps = trace?.steps.map(({ x, y, d, stepped, dAfter, d1, d2, straight, diagonal }) => ({
        x,
        y,
        d,
        stepped,
        dAfter,
        d1,
        d2,
        straight,
        diagonal,
      }));
      io.out(toJson(trace ? { pixels, steps } : { pixels }));
      return;
    }
    const lines = [`line (${x1},${y1}) → (${x2},${y2}): ${pixels.length} pixels${useFloat ? ' (floating-point procedure of 2.6.1)' : ''}`];
    const limit = useFloat ? floatProcedureLimit(x1, y1, x2, y2) : null;
    if (limit) lines.push(`note: ${limit}`);
    if (trace) lines.push(...traceTable(trace.steps, trace.major, useFloat));
    if (note) lines.push(note);
    else if (!trace)
      for (let i = 0; i < pixels.length; i += 10)
        lines.push(
          pixels
            .slice(i, i + 10)
            .map(([x, y]) => `${x},${y}`)
            .join(' '),
        );
    io.out(lines.join('\n'));
  },
};
