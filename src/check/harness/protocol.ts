// The line protocol of `icg check --exec` (docs/your-code.md, "Your own program"): a case goes to
// the student's program as one line of numbers, its answer comes back as lines ended by `end`.
// The table below is the one description of each function's arguments and answer: the encoder and
// decoder here and every language's harness generator (./python.ts, ./js.ts, …) are built from it.
import type { FunctionName, Json, Outcome } from '../types.ts';
import { OUTPUT_LIMIT } from '../sandbox-program.ts';

/**
 * How one parameter is written on the line: a number (int: always whole), a point of 2 or 3
 * coordinates, a 3 × 3 matrix by rows, or a list (its count, then its items) of points or faces.
 */
export type ParamKind = 'int' | 'double' | 'vec2' | 'vec3' | 'mat3' | 'points2' | 'ipoints2' | 'points3' | 'faces';

/**
 * The answer's lines: setPixel calls (one `x y` line each), one yes/no, one whole number, one
 * number, one line of numbers (or `null` where `nullable`), or one line per row.
 */
export type AnswerKind = 'pixels' | 'bool' | 'int' | 'number' | 'vec' | 'rows';

export interface FunctionProtocol {
  /** The parameters of the C++, Python and Java functions, in order. */
  params: { name: string; kind: ParamKind }[];
  answer: AnswerKind;
  /** vec: its length; rows: the length of a row. */
  size?: number;
  /** rows: how many rows there always are (viewMatrix: 4). */
  count?: number;
  /** vec: `null` is an answer (no solution, behind the eye). */
  nullable?: boolean;
  /** The parameters' values from the JavaScript arguments, when they are not the same list (intensity's object). */
  flatten?(args: Json[]): Json[];
}

const p = (spec: string): FunctionProtocol['params'] =>
  spec.split(' ').map((s) => {
    const [name, kind] = s.split(':');
    return { name, kind: kind as ParamKind };
  });

export const PROTOCOL: Record<FunctionName, FunctionProtocol> = {
  solve: { params: p('A:mat3 b:vec3'), answer: 'vec', size: 3, nullable: true },
  barycentric: { params: p('A:vec3 B:vec3 C:vec3 T:vec3'), answer: 'vec', size: 3 },
  line: { params: p('x1:int y1:int x2:int y2:int'), answer: 'pixels' },
  edges: { params: p('points:points2'), answer: 'rows', size: 3 },
  insidePolygon: { params: p('points:points2 x:double y:double'), answer: 'bool' },
  fillPolygon: { params: p('points:ipoints2'), answer: 'pixels' },
  planes: { params: p('vertices:points3 faces:faces'), answer: 'rows', size: 4 },
  insideBody: { params: p('vertices:points3 faces:faces point:vec3'), answer: 'bool' },
  viewMatrix: { params: p('eye:vec3 gaze:vec3'), answer: 'rows', size: 4, count: 4 },
  project: { params: p('eye:vec3 gaze:vec3 point:vec3'), answer: 'vec', size: 2, nullable: true },
  bezier: { params: p('points:points3 t:double'), answer: 'vec', size: 3 },
  backFacing: { params: p('a:vec3 b:vec3 c:vec3 eye:vec3'), answer: 'bool' },
  intensity: {
    params: p('N:vec3 L:vec3 Ia:double ka:double Ii:double kd:double'),
    answer: 'number',
    flatten: ([N, L, m]) => {
      const o = (m ?? {}) as Record<string, Json>;
      return [N, L, o.Ia, o.ka, o.Ii, o.kd];
    },
  },
  escape: { params: p('cRe:double cIm:double z0Re:double z0Im:double eps:double m:int'), answer: 'int' },
};

/** A number as the line carries it: the shortest text that reads back to the same double. */
function num(v: Json): string {
  if (typeof v !== 'number') throw new Error(`not a number: ${JSON.stringify(v)}`);
  if (Number.isNaN(v)) return 'nan';
  if (!Number.isFinite(v)) return v > 0 ? 'inf' : '-inf';
  return String(v);
}

const list = (v: Json): Json[] => {
  if (!Array.isArray(v)) throw new Error(`not a list: ${JSON.stringify(v)}`);
  return v;
};

function encodeParam(kind: ParamKind, v: Json): string[] {
  switch (kind) {
    case 'int':
    case 'double':
      return [num(v)];
    case 'vec2':
    case 'vec3':
      return list(v).map(num);
    case 'mat3':
      return list(v).flatMap((row) => list(row).map(num));
    default: // a list: its count, then its items
      return [String(list(v).length), ...list(v).flatMap((item) => list(item).map(num))];
  }
}

/** The line of one case (without its newline): the function's name, then its arguments' numbers. */
export function encodeCase(name: FunctionName, args: Json[]): string {
  const proto = PROTOCOL[name];
  const values = proto.flatten ? proto.flatten(args) : args;
  return [name, ...proto.params.flatMap((param, i) => encodeParam(param.kind, values[i]))].join(' ');
}

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/** One token of an answer line as the JSON a JavaScript function's value becomes, or undefined when it is no value. */
function token(t: string): Json | undefined {
  if (NUMBER.test(t)) return Number(t);
  const l = t.toLowerCase();
  if (l === 'true') return true;
  if (l === 'false') return false;
  if (l === 'null' || l === 'none') return null;
  if (/^[+-]?nan$/.test(l)) return { nonFinite: 'NaN' };
  if (/^[+-]?inf(inity)?$/.test(l)) return { nonFinite: l.startsWith('-') ? '-Infinity' : 'Infinity' };
  return undefined;
}

/** A short quote of what the program printed, for messages. */
export function quote(text: string, max = 80): string {
  // eslint-disable-next-line no-control-regex -- control characters are what it escapes
  const t = text.replace(/[\u0000-\u001f\u007f-\u009f]/g, (c) => `\\x${c.charCodeAt(0).toString(16).padStart(2, '0')}`);
  return JSON.stringify(t.length > max ? `${t.slice(0, max)}…` : t);
}

/** What the decoder makes of the lines of one answer: the outcome, or what could not be read. */
export type Decoded = { ok: true; outcome: Outcome } | { ok: false; why: string };

const ERROR_LINE = /^error(?:\s+(.*))?$/;

/** The thrown error of an answer's first `error` line (its message and the line it names), or null. */
function errorOutcome(lines: string[]): Decoded | null {
  for (const l of lines) {
    const m = ERROR_LINE.exec(l.trim());
    if (m) {
      const text = (m[1] ?? '').trim() || 'an error';
      const at = /\s*\(line (\d+)\)$/.exec(text);
      return {
        ok: true,
        outcome: { kind: 'error', message: at ? text.slice(0, at.index) : text, line: at ? Number(at[1]) : null },
      };
    }
  }
  return null;
}

/** The answer's lines as rows of values, or which token is not a number. */
function readRows(lines: string[]): Json[][] | string {
  const rows: Json[][] = [];
  for (const l of lines) {
    const tokens = l.trim() === '' ? [] : l.trim().split(/\s+/);
    const values = tokens.map(token);
    const bad = values.findIndex((v) => v === undefined);
    if (bad >= 0) return `${quote(tokens[bad])} is not a number (in the line ${quote(l)})`;
    rows.push(values as Json[]);
  }
  return rows;
}

/**
 * The outcome of one answer's lines (without the `end`): the same value a JavaScript function would
 * have returned, so the spec judges it unchanged; an `error` line is a thrown error.
 */
export function decodeAnswer(name: FunctionName, lines: string[]): Decoded {
  const proto = PROTOCOL[name];
  if (proto.answer === 'pixels' && lines.some((l) => l.trim() === 'overflow'))
    return { ok: true, outcome: { kind: 'output', limit: OUTPUT_LIMIT } };
  const thrown = errorOutcome(lines);
  if (thrown) return thrown;
  const rows = readRows(lines);
  if (typeof rows === 'string') return { ok: false, why: rows };
  const one = (what: string): Decoded =>
    rows.length === 1 && rows[0].length === 1
      ? { ok: true, outcome: { kind: 'value', value: rows[0][0] } }
      : { ok: false, why: `${shape(rows)} where ${what} was due` };
  switch (proto.answer) {
    case 'pixels': {
      const bad = rows.findIndex((r) => r.length !== 2);
      if (bad >= 0) return { ok: false, why: `the line ${quote(lines[bad])} is not a pixel "x y"` };
      return { ok: true, outcome: { kind: 'pixels', pixels: rows } };
    }
    case 'bool':
      return one('one line true or false');
    case 'int':
    case 'number':
      return one('one number');
    case 'vec':
      if (rows.length !== 1) return { ok: false, why: `${shape(rows)} where one line of numbers was due` };
      return { ok: true, outcome: { kind: 'value', value: isNull(rows[0]) ? null : rows[0] } };
    case 'rows':
      if (rows.length === 1 && isNull(rows[0])) return { ok: true, outcome: { kind: 'value', value: null } };
      return { ok: true, outcome: { kind: 'value', value: rows } };
  }
}

const isNull = (row: Json[]) => row.length === 1 && row[0] === null;

function shape(rows: Json[][]): string {
  if (rows.length === 0) return 'nothing before end';
  if (rows.length === 1) return `one line of ${rows[0].length} values`;
  return `${rows.length} lines`;
}
