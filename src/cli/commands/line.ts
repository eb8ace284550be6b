// icg line (lab 2): the pixels of Bresenham's line, as text, JSON or a PNG.
import { bresenham } from '../../raster/line.ts';
import { bresenhamFloat, floatProcedureLimit } from '../../raster/line-float.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { BLACK, WHITE } from '../../raster/color.ts';
import { parseArgs, numbers, toJson, InputError } from '../args.ts';
import { checkOutput } from '../io.ts';
import { COORD_LIMIT, pngSize, writePng } from '../shared.ts';
import type { Command } from '../command.ts';

/** Whole-number coordinates within ±COORD_LIMIT. */
export function pixelCoordinates(texts: string[], count: number, what: string): number[] {
  const v = numbers(texts, count, what);
  v.forEach((x, i) => {
    if (!Number.isInteger(x))
      throw new InputError(`${what}: coordinate #${i + 1} (${x}) must be a whole number (integer coordinates name pixels)`);
    if (Math.abs(x) > COORD_LIMIT) throw new InputError(`${what}: coordinate #${i + 1} (${x}) is out of range ±${COORD_LIMIT}`);
  });
  return v;
}

export const lineCommand: Command = {
  name: 'line',
  usage: 'line x1 y1 x2 y2 [--float] [--json] [--out FILE.png] [--size WxH]   Bresenham line (lab 2)',
  async run(argv, io) {
    const { positionals, flags } = parseArgs(argv, ['out', 'size'], ['json', 'float']);
    const [x1, y1, x2, y2] = pixelCoordinates(positionals, 4, 'line');
    const out = flags.get('out');
    if (typeof out === 'string') await checkOutput(io, out); // before any work
    const useFloat = flags.has('float');
    const pixels: [number, number][] = [];
    (useFloat ? bresenhamFloat : bresenham)(x1, y1, x2, y2, (x, y) => pixels.push([x, y]));
    let note = '';
    if (typeof out === 'string') {
      const [w, h] = pngSize(flags.get('size'), Math.max(x1, x2), Math.max(y1, y2));
      const fb = new Framebuffer(w, h).clear(WHITE);
      for (const [x, y] of pixels) fb.setPixel(x, y, BLACK);
      await writePng(io, out, fb);
      note = `wrote ${out} (${w}×${h})`;
    }
    if (flags.has('json')) {
      io.out(toJson({ pixels }));
      return;
    }
    const lines = [`line (${x1},${y1}) → (${x2},${y2}): ${pixels.length} pixels${useFloat ? ' (floating-point procedure of 2.6.1)' : ''}`];
    const limit = useFloat ? floatProcedureLimit(x1, y1, x2, y2) : null;
    if (limit) lines.push(`note: ${limit}`);
    if (note) lines.push(note);
    else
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
