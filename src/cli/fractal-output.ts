// What `icg fractal` writes, for a float view (commands/fractal.ts) and a deep one (fractal-deep.ts)
// alike: the PNG (--out, coloured by k with --palette), the counts as JSON (--json), or a summary
// (the view, the pixels that reached k = m, the count of every k).
import { palette, colorize, PALETTES, type PaletteName } from '../fractal/index.ts';
import { Framebuffer } from '../raster/framebuffer.ts';
import { toJson, InputError, UsageError } from './args.ts';
import { checkOutput, type Io } from './io.ts';
import { writePng } from './shared.ts';

export interface FractalOutput {
  out: string | undefined;
  palette: PaletteName;
  json: boolean;
}

/** --out, --palette and --json, checked (and the output file's folder) before any work is done. */
export async function fractalOutputFlags(flags: Map<string, string | true>, io: Io): Promise<FractalOutput> {
  const out = flags.get('out'),
    pal = flags.get('palette');
  if (out === true || pal === true) throw new UsageError(`--${out === true ? 'out' : 'palette'} needs a value`);
  if (pal !== undefined && !(PALETTES as readonly string[]).includes(pal))
    throw new InputError(`--palette must be one of ${PALETTES.join(', ')}, not "${pal}"`);
  if (out !== undefined && !/\.png$/i.test(out)) throw new InputError(`--out must name a .png file, not "${out}"`);
  if (out !== undefined) await checkOutput(io, out);
  return { out, palette: (pal ?? 'assignment') as PaletteName, json: flags.has('json') };
}

/** Writes the counts (row-major, top row first) as the flags ask; `header` opens the summary. */
export async function writeFractalOutput(
  io: Io,
  o: FractalOutput,
  size: { width: number; height: number; m: number },
  counts: Uint32Array,
  extra: Record<string, unknown>,
  header: string[],
): Promise<void> {
  const { width, height, m } = size;
  if (o.out !== undefined) {
    const fb = new Framebuffer(width, height);
    colorize(counts, palette(o.palette, m), fb.color);
    await writePng(io, o.out, fb);
  }
  if (o.json) {
    io.out(toJson({ width, height, ...extra, counts }));
    return;
  }
  // k ranges over 0..m: a counting array (a Map costs more than the render at 1920×1080, eps = 2)
  const hist = new Uint32Array(m + 1);
  for (let i = 0; i < counts.length; i++) hist[counts[i]]++;
  const lines = [
    ...header,
    `${hist[m]} of ${counts.length} pixels reached k = m (did not escape)`,
    'k: ' +
      Array.from(hist.keys())
        .filter((k) => hist[k] > 0)
        .map((k) => `${k}×${hist[k]}`)
        .join(' '),
  ];
  if (o.out !== undefined) lines.push(`wrote ${o.out}`);
  io.out(lines.join('\n'));
}
