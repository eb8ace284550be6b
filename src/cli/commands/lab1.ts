// icg vectors | solve | barycentric (lab 1).
import { assignment1 } from '../../math/assignment1.ts';
import { solveThreeEquations } from '../../math/solve.ts';
import { barycentric } from '../../math/barycentric.ts';
import { formatNumber } from '../../math/common.ts';
import { parseArgs, numbers, toJson, InputError } from '../args.ts';
import type { Command } from '../command.ts';

const vec = (v: number[]) => `(${v.map((x) => formatNumber(x, 10)).join(', ')})`;
const matLines = (m: number[][]) => m.map((r) => '  [' + r.map((x) => formatNumber(x, 10).padStart(12)).join(' ') + ' ]').join('\n');

export const vectorsCommand: Command = {
  name: 'vectors',
  usage: 'vectors [--json]                          the results of assignment 1.4.1',
  run(argv, io) {
    const { positionals, flags } = parseArgs(argv, []);
    if (positionals.length) throw new InputError(`vectors takes no arguments, got "${positionals[0]}"`);
    const r = assignment1();
    if (flags.has('json')) {
      io.out(toJson({ ...r, M3: r.M3 }));
      return;
    }
    io.out(
      [
        `v1 = ${vec(r.v1)}`,
        `s  = ${formatNumber(r.s, 10)}`,
        `v2 = ${vec(r.v2)}`,
        `v3 = ${vec(r.v3)}`,
        `v4 = ${vec(r.v4)}`,
        `M1 =\n${matLines(r.M1)}`,
        `M2 =\n${matLines(r.M2)}`,
        r.M3 ? `M3 =\n${matLines(r.M3)}` : 'M3: the second matrix is singular',
      ].join('\n'),
    );
  },
};

export const solveCommand: Command = {
  name: 'solve',
  usage: 'solve a1 b1 c1 d1 a2 b2 c2 d2 a3 b3 c3 d3 [--json]   a_i x + b_i y + c_i z = d_i',
  run(argv, io) {
    const { positionals, flags } = parseArgs(argv, []);
    const k = numbers(positionals, 12, 'solve');
    const r = solveThreeEquations(k);
    if (r.kind === 'none') throw new InputError('the system is singular and has no solution');
    if (r.kind === 'infinite') throw new InputError('the system is singular and has infinitely many solutions');
    const x = r.solution; // unrounded in the JSON; formatNumber rounds the plain line for reading
    io.out(flags.has('json') ? toJson({ solution: x }) : `[x y z] = [${x.map((v) => formatNumber(v, 10)).join(' ')}]`);
  },
};

export const barycentricCommand: Command = {
  name: 'barycentric',
  usage: 'barycentric Ax Ay Az Bx By Bz Cx Cy Cz Tx Ty Tz [--json]',
  run(argv, io) {
    const { positionals, flags } = parseArgs(argv, []);
    const k = numbers(positionals, 12, 'barycentric');
    const P = [0, 1, 2, 3].map((i) => k.slice(i * 3, i * 3 + 3));
    const r = barycentric(P[0], P[1], P[2], P[3]);
    if (!r.ok) throw new InputError(r.error);
    const t = r.t; // unrounded in the JSON, as solve's
    if (flags.has('json')) io.out(toJson({ t, inPlane: r.inPlane, inside: r.inside }));
    else
      io.out(
        `t1 = ${formatNumber(t[0], 10)}, t2 = ${formatNumber(t[1], 10)}, t3 = ${formatNumber(t[2], 10)}\n` +
          (r.inPlane
            ? r.inside
              ? 'T lies inside the triangle.'
              : 'T lies in the plane of the triangle, outside it.'
            : 'T does not lie in the plane of the triangle.'),
      );
  },
};
