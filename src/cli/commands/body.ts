// icg body FILE|NAME (lab 4): counts, plane equations in face order (outward), convexity and the
// verdict of the point-in-body test for --test (default: the body's centre).
import { MAX_OBJ_BYTES } from '../../formats/obj.ts';
import { bodyProblem } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { withUpAxis } from '../../geometry/up-axis.ts';
import { formatNumber } from '../../math/common.ts';
import { parseArgs, tuple, toJson, InputError, UsageError } from '../args.ts';
import { shownName } from '../io.ts';
import { loadBodyArg, upFlag } from '../shared.ts';
import type { Command } from '../command.ts';

/** x with 8 significant digits; 0 when it is float noise next to `scale` (|x| ≤ 1e-12 · scale). */
function readable(x: number, scale: number): string {
  if (!(scale > 0) || !(scale < Infinity)) return formatNumber(x, 8);
  if (Math.abs(x) <= 1e-12 * scale) return '0';
  const r = Math.round(x); // noise next to a whole number (not next to 0: that is the scale's test)
  if (r !== 0 && Math.abs(x - r) < 1e-9 * Math.abs(x)) return String(r);
  return String(Number(x.toPrecision(8)) + 0);
}

export const bodyCommand: Command = {
  name: 'body',
  usage: `body FILE|NAME [--test x,y,z] [--up y|z] [--json]    planes and point-in-body test (NAME: ${BODY_NAMES.join(', ')}; FILE: a regular file up to ${MAX_OBJ_BYTES / 1048576} MB; --up y: the file is y-up, turned to z-up by +90° about x, default z)`,
  async run(argv, io) {
    const { positionals, flags } = parseArgs(argv, ['test', 'up']);
    if (positionals.length !== 1)
      throw new UsageError(positionals.length ? `body takes one FILE or NAME, got ${positionals.length}` : 'body needs a FILE or a NAME');
    const t = flags.get('test');
    const test = typeof t === 'string' ? tuple(t, 3, '--test') : null;
    const up = upFlag(flags.get('up'));
    const b = withUpAxis(await loadBodyArg(positionals[0], io), up);
    const problem = bodyProblem(b); // overflowing or underflowing planes: refused, in text and JSON alike
    if (problem) throw new InputError(`${shownName(b.name)}: ${problem}`);
    const point = test ?? [...b.centre];
    const r = pointInBody(b, point);
    const planes: number[][] = [];
    // Full precision in the JSON (JSON.stringify writes the shortest text that parses back to the same double).
    for (let f = 0; f < b.faceCount; f++) planes.push(Array.from(b.planes.subarray(f * 4, f * 4 + 4), (x) => x + 0));
    if (flags.has('json')) {
      io.out(
        toJson({
          vertices: b.vertexCount,
          faces: b.faceCount,
          planes,
          convex: b.convex,
          test: r.verdict,
          testPoint: point,
          method: r.method,
          consistent: b.consistent,
          closed: b.closed,
          flipped: b.flipped,
          min: b.min,
          max: b.max,
          centre: b.centre,
          size: b.size,
        }),
      );
      return;
    }
    // Rounded for reading relative to the body's own scale (a 1e-12 model is not printed as zeros).
    const coordScale = Math.max(...b.min.map(Math.abs), ...b.max.map(Math.abs), ...point.map(Math.abs));
    const v3 = (v: readonly number[]) => `(${v.map((x) => readable(x, coordScale)).join(', ')})`;
    const plane = (pl: number[]) => {
      const n = Math.max(Math.abs(pl[0]), Math.abs(pl[1]), Math.abs(pl[2]));
      return pl.map((x, i) => readable(x, i < 3 ? n : n * coordScale).padStart(12)).join(' ');
    };
    const lines = [
      `${shownName(b.name)}: ${b.vertexCount} vertices, ${b.faceCount} faces, ${b.edges.length / 2} edges`,
      `bounding box ${v3(b.min)} .. ${v3(b.max)}, centre ${v3(b.centre)}, size ${v3(b.size)}`,
      `winding: ${!b.consistent ? 'not consistent (normals not oriented)' : b.flipped ? 'was inward, reversed: normals outward' : 'outward'}; ${b.closed ? 'closed' : 'not closed (holes)'}; ${b.convex ? 'convex' : 'not convex'}`,
      'planes (face: A B C D):',
      ...planes.map((pl, i) => `  ${String(i + 1).padStart(6)}: ${plane(pl)}`),
      `V = ${v3(point)} is ${r.verdict === 'surface' ? 'on the surface of' : r.verdict} the body (${r.method === 'convex' ? 'test 4.12/4.13' : 'ray casting'})`,
    ];
    io.out(lines.join('\n'));
  },
};
