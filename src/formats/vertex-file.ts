// The polygon page's own text file, so a student can hand in (and reload) the input of lab 3:
//
//   # comments start with '#', blank lines are ignored
//   50 200          one vertex "x y" per line (a comma works too: "50,200"), whole numbers
//   150 350
//   T 150 200       the test point V (optional, at most one)
//   open            optional: the polygon is not closed yet (otherwise ≥ 3 vertices are closed)
//
// It also reads the layout the assignment's programs read (3.6, steps 1, 2 and 6): the vertex
// count n alone on the first line, then n lines "x y", then optionally one more "x y", the test
// point V. Comments, "T x y" and "open" work there too.
//
// Pure (no DOM): the page, the tests and anything else can read and write it. A malformed file is
// refused as a whole with the number of the first bad line; nothing half-read reaches the page.
import type { Point } from '../raster/polygon.ts';
import { isDecimal } from './number.ts';

export interface VertexFileLimits {
  width: number;
  height: number;
  maxVertices: number;
}
export interface VertexFile {
  pts: Point[];
  closed: boolean;
  test: Point | null;
}
export type VertexFileResult = ({ ok: true } & VertexFile) | { ok: false; line: number; message: string };

/** Longest line we look at; longer ones are refused (a vertex line is a dozen characters). */
export const MAX_LINE_LENGTH = 200;
/** Largest file the page opens: far above 64 commented vertices, far below a slow read. */
export const MAX_FILE_BYTES = 256 * 1024;

const show = (s: string) => (s.length > 24 ? `"${s.slice(0, 21)}…"` : `"${s}"`);

/** Appended to a message about a line that fits neither layout. */
const LAYOUTS_UNDERSTOOD =
  'understood: one vertex "x y" per line (with "T x y" for the test point V and "open" if it is not closed), or the assignment\'s: the vertex count n on the first line, then n lines "x y" and optionally the "x y" of V';

export function parseVertexFile(text: string, lim: VertexFileLimits): VertexFileResult {
  const lines = text.replace(/^\uFEFF/, '').split(/\r\n|\r|\n/);
  const st: Reading = { pts: [], test: null, open: false, count: -1, countLine: 0, testLine: 0, first: true };
  const fail = (line: number, message: string): VertexFileResult => ({ ok: false, line, message });
  for (let i = 0; i < lines.length; i++) {
    const why = readLine(st, lines[i], i + 1, lim);
    if (why !== null) return fail(i + 1, why);
  }
  const { pts, test, count, countLine } = st;
  if (count >= 0 && pts.length < count)
    return fail(
      lines.length,
      `the vertex count on line ${countLine} is ${count}, but only ${pts.length} vert${pts.length === 1 ? 'ex follows' : 'ices follow'}`,
    );
  if (pts.length === 0 && !test) return fail(lines.length, `the file has no vertices; ${LAYOUTS_UNDERSTOOD}`);
  return { ok: true, pts, closed: !st.open && pts.length >= 3, test };
}

/** What the lines read so far gave. */
interface Reading {
  pts: Point[];
  test: Point | null;
  open: boolean;
  /** The assignment layout: n (-1: not that layout), from line countLine; the test point's line. */
  count: number;
  countLine: number;
  testLine: number;
  /** No data line read yet. */
  first: boolean;
}

/** Line n into the reading: a comment, "open" / "closed", the vertex count, a vertex or the test point; why not, or null. */
function readLine(st: Reading, raw: string, n: number, lim: VertexFileLimits): string | null {
  if (raw.length > MAX_LINE_LENGTH) return `the line is longer than ${MAX_LINE_LENGTH} characters`;
  const body = raw.replace(/#.*$/, '').trim();
  if (body === '') return null;
  const words = body.split(/[\s,;]+/).filter((w) => w !== '');
  if (words.length === 0) return `expected two numbers "x y", found only separators`;
  const wasFirst = st.first;
  st.first = false;
  const head = words[0].toLowerCase();
  if (head === 'open' || head === 'closed') {
    if (words.length > 1) return `"${words[0]}" stands alone on its line`;
    st.open = head === 'open';
    return null;
  }
  if (wasFirst && words.length === 1 && isDecimal(words[0])) return readCount(st, words[0], n, lim);
  const isTest = head === 't' || head === 'v' || head === 'test';
  const nums = isTest ? words.slice(1) : words;
  if (nums.length !== 2) return pairProblem(words[0], nums.length, isTest);
  const xy: number[] = [];
  for (const [k, w] of nums.entries()) {
    const v = readCoordinate(w, k, lim);
    if (typeof v === 'string') return v;
    xy.push(v);
  }
  return placePoint(st, [xy[0], xy[1]], isTest, n, lim);
}

/** Why a data line is not one pair "x y" (`count` items after the T, if it is a T line). */
function pairProblem(first: string, count: number, isTest: boolean): string {
  return count === 0 && isTest
    ? `"${first}" needs the test point's x y`
    : `expected two numbers "x y"${isTest ? ' after T' : ''}, found ${count} item${count === 1 ? '' : 's'}${count === 1 && !isTest ? ' (a vertex count is read only on the first line)' : ''}; ${LAYOUTS_UNDERSTOOD}`;
}

/** The vertex count n of the assignment layout, alone on the first data line. */
function readCount(st: Reading, word: string, n: number, lim: VertexFileLimits): string | null {
  const v = Number(word);
  if (!Number.isInteger(v)) return `the vertex count ${word} is not a whole number`;
  if (v < 1 || v > lim.maxVertices) return `the vertex count ${word} is not 1 … ${lim.maxVertices}`;
  st.count = v;
  st.countLine = n;
  return null;
}

/** Coordinate k (0: x, 1: y) of a pair: a whole number on the canvas, or why not. */
function readCoordinate(w: string, k: number, lim: VertexFileLimits): number | string {
  const axis = k === 0 ? 'x' : 'y';
  if (!isDecimal(w)) return `${axis} = ${show(w)} is not a number`;
  const v = Number(w);
  if (!Number.isFinite(v)) return `${axis} = ${show(w)} is too large`;
  if (!Number.isInteger(v)) return `${axis} = ${w} is not a whole number (vertices are pixel centres)`;
  const max = (k === 0 ? lim.width : lim.height) - 1;
  if (v < 0 || v > max) return `${axis} = ${w} is outside the canvas (0 … ${max})`;
  return v;
}

/** A pair read on line n: the test point (a T line, or the pair after the n vertices of the assignment layout, step 6 of 3.6) or a vertex. */
function placePoint(st: Reading, xy: Point, isTest: boolean, n: number, lim: VertexFileLimits): string | null {
  const afterCount = st.count >= 0 && !isTest && st.pts.length === st.count;
  if (afterCount && st.testLine)
    return `line ${st.countLine} counts ${st.count} vertices; after them one "x y" is the test point V (line ${st.testLine}), so this line is one too many`;
  if (isTest || afterCount) {
    if (st.test) return 'a second test point (only one T line is allowed)';
    st.test = xy;
    st.testLine = n;
  } else {
    if (st.pts.length >= lim.maxVertices) return `more than ${lim.maxVertices} vertices; the page takes at most ${lim.maxVertices}`;
    st.pts.push(xy);
  }
  return null;
}

export function formatVertexFile(f: VertexFile): string {
  const out = [
    '# ICG Lab, lab 3 (#/polygon): one vertex "x y" per line in window coordinates (y up);',
    '# "T x y" is the test point V; a line "open" keeps the polygon open.',
    ...f.pts.map(([x, y]) => `${x} ${y}`),
  ];
  if (f.test) out.push(`T ${f.test[0]} ${f.test[1]}`);
  if (!f.closed && f.pts.length > 0) out.push('open');
  return out.join('\n') + '\n';
}
