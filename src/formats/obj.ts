// Wavefront OBJ reader for the subset real files use (assignment 4.10, step 1): a first pass counts
// the vertices and the triangles, the typed arrays are allocated once, a second pass fills them.
//
// Accepted: `v x y z [w]` (w, and the r g b some tools append, are ignored), `f` with `i`, `i/j`,
// `i/j/k`, `i//k` and negative (relative) indices, `#` comments (also after a statement), blank
// lines, CRLF. `vn vt vp g o s usemtl mtllib` are ignored; the other statements of the OBJ
// specification (curves, surfaces, `l`, `p`, ...) are ignored with a warning. Anything else is an
// error with its line number: no partial mesh is ever returned.
//
// Polygons with n > 3 vertices are triangulated as a fan from their first vertex:
// (v0 v1 v2) (v0 v2 v3) ... (v0 v_{n-2} v_{n-1}), which keeps the winding; exact for convex
// polygons, which is what OBJ exporters write.

import { isDecimal } from './number.ts';
import { countObj, isBlank, IGNORED, UNSUPPORTED, HASH, LF } from './obj-lines.ts';
import type { Mesh } from '../geometry/body.ts';

export type ObjResult = { ok: true; mesh: Mesh; warnings: string[] } | { ok: false; line: number; error: string };

/** Files larger than this are refused (checked on the text length; a page checks File.size). */
export const MAX_OBJ_BYTES = 128 * 1024 * 1024;

// Exact powers of ten (10^0 .. 10^22 are exactly representable doubles).
const POW10 = Array.from({ length: 23 }, (_, i) => Number(`1e${i}`));

// Scanner state at module scope: the hot loop allocates nothing per number.
let src = '';
let pos = 0;
let end = 0;

/** Skips blanks on the current line. */
function skipBlanks(): void {
  while (pos < end && isBlank(src.charCodeAt(pos))) pos++;
}

/**
 * Reads a decimal number token at pos; NaN if the token is not one. Fast path (Clinger): an
 * integer mantissa below 2^53 scaled by an exact power of ten is rounded correctly by one
 * multiplication or division; everything else goes through Number().
 */
function readNumber(): number {
  const start = pos;
  let i = pos,
    neg = false;
  let c = src.charCodeAt(i);
  if (c === 45 || c === 43) {
    neg = c === 45;
    c = src.charCodeAt(++i);
  }
  let mant = 0,
    frac = 0,
    sawDigit = false;
  while (c >= 48 && c <= 57) {
    mant = mant * 10 + (c - 48);
    sawDigit = true;
    c = src.charCodeAt(++i);
  }
  if (c === 46) {
    c = src.charCodeAt(++i);
    while (c >= 48 && c <= 57) {
      mant = mant * 10 + (c - 48);
      frac++;
      sawDigit = true;
      c = src.charCodeAt(++i);
    }
  }
  let exp = 0;
  if (sawDigit && (c === 101 || c === 69)) {
    exp = readExponent(i);
    if (Number.isNaN(exp)) return NaN;
    i = scanned;
    c = src.charCodeAt(i);
  }
  // The token must end here.
  if (!sawDigit || (i < end && !isBlank(c) && c !== HASH)) return slowToken(start);
  pos = i;
  return scaled(mant, exp - frac, neg, start, i);
}

/** mant · 10^e10 (negated when neg): one exact operation when both are exact (Clinger), else Number() of the token start … i. */
function scaled(mant: number, e10: number, neg: boolean, start: number, i: number): number {
  if (mant <= 9007199254740991 && e10 >= -22 && e10 <= 22) {
    const v = e10 < 0 ? mant / POW10[-e10] : mant * POW10[e10];
    return neg ? -v : v;
  }
  const v = Number(src.slice(start, i)); // the slice has the sign
  return Number.isFinite(v) ? v : NaN;
}

let scanned = 0; // where readExponent stopped

/** The exponent after the `e` at i (a sign, digits), NaN when it has no digits; `scanned` is set to the index after it. */
function readExponent(i: number): number {
  let j = i + 1,
    eneg = false,
    ed = 0,
    exp = 0;
  let e = src.charCodeAt(j);
  if (e === 45 || e === 43) {
    eneg = e === 45;
    e = src.charCodeAt(++j);
  }
  while (e >= 48 && e <= 57) {
    exp = exp * 10 + (e - 48);
    ed++;
    e = src.charCodeAt(++j);
  }
  scanned = j;
  if (ed === 0) return NaN;
  return eneg ? -exp : exp;
}

/** The token at `start` (= pos) read by Number() when it is a decimal, pos moved to its end; NaN otherwise. */
function slowToken(start: number): number {
  while (pos < end && !isBlank(src.charCodeAt(pos)) && src.charCodeAt(pos) !== HASH) pos++;
  const tok = src.slice(start, pos);
  if (!isDecimal(tok)) return NaN; // Number() would take "0x10", "Infinity", "1_0" is NaN anyway
  const v = Number(tok);
  return Number.isFinite(v) ? v : NaN;
}

/** Reads an optionally signed integer that ends at `/`, a blank or the line end; NaN otherwise. */
function readIndex(): number {
  let i = pos,
    neg = false;
  let c = src.charCodeAt(i);
  if (c === 45 || c === 43) {
    neg = c === 45;
    c = src.charCodeAt(++i);
  }
  let n = 0,
    d = 0;
  while (c >= 48 && c <= 57) {
    n = n * 10 + (c - 48);
    d++;
    c = src.charCodeAt(++i);
  }
  pos = i;
  if (d === 0 || d > 15) return NaN;
  return neg ? -n : n;
}

/** The keyword at pos (the text up to the next blank), for messages and dispatch of rare lines. */
function keywordAt(): string {
  const s = pos;
  while (pos < end && !isBlank(src.charCodeAt(pos)) && src.charCodeAt(pos) !== HASH) pos++;
  return src.slice(s, pos);
}

const atTokenEnd = () => pos >= end || isBlank(src.charCodeAt(pos)) || src.charCodeAt(pos) === HASH;
const restIsEmpty = () => {
  skipBlanks();
  return pos >= end || src.charCodeAt(pos) === HASH;
};

/** The message for a file over the limit (also used by pages that check File.size first). */
function tooLarge(bytes: number, maxBytes = MAX_OBJ_BYTES): string {
  const mb = (b: number) => (b >= 1048576 ? `${(b / 1048576).toFixed(1)} MB` : `${b} bytes`);
  return `the file is too large: ${mb(bytes)}, the limit is ${mb(maxBytes)}`;
}

function fail(line: number, error: string): ObjResult {
  src = '';
  return { ok: false, line, error };
}

/** Parses OBJ text into a triangle mesh, or says which line is wrong and why. Never throws. */
export function parseObj(text: string, maxBytes = MAX_OBJ_BYTES): ObjResult {
  if (typeof text !== 'string') return { ok: false, line: 0, error: 'not text' };
  if (text.length > maxBytes) return { ok: false, line: 0, error: tooLarge(text.length, maxBytes) };
  src = text;
  const n = text.length;

  // First pass: count `v` lines and the triangles of `f` lines, so the arrays are allocated once.
  const { vCount, triCount } = countObj(text);
  const st: Filling = {
    vertices: new Float64Array(vCount * 3),
    faces: new Uint32Array(triCount * 3),
    vCount,
    vi: 0,
    fi: 0,
    degenerate: 0,
    firstDegenerate: 0,
  };
  const unsupported = new Map<string, { count: number; first: number }>();
  let lineNo = 0;

  // Second pass: parse and check every line.
  for (let ls = 0; ls < n;) {
    lineNo++;
    let le = text.indexOf('\n', ls);
    if (le < 0) le = n;
    pos = ls;
    end = le;
    ls = le + 1;
    skipBlanks();
    if (pos >= end) continue;
    const c0 = src.charCodeAt(pos);
    if (c0 === HASH) continue;
    const c1 = pos + 1 < end ? src.charCodeAt(pos + 1) : LF;
    const statement = isBlank(c1) || c1 === LF;
    let error: string | null;
    if (c0 === 118 && statement) error = readVertex(st);
    else if (c0 === 102 && statement) error = readFace(st, lineNo);
    else error = otherStatement(unsupported, lineNo);
    if (error !== null) return fail(lineNo, error);
  }
  src = '';
  if (st.fi === 0) return { ok: false, line: Math.max(1, lineNo), error: 'the file has no faces' };
  return { ok: true, mesh: { vertices: st.vertices, faces: st.faces }, warnings: objWarnings(unsupported, st) };
}

/** The arrays being filled by the second pass, and what it has counted. */
interface Filling {
  vertices: Float64Array;
  faces: Uint32Array;
  /** The `v` lines of the file (the first pass's count). */
  vCount: number;
  /** Vertices and triangles read so far. */
  vi: number;
  fi: number;
  /** Triangles that repeat a vertex, and the line of the first. */
  degenerate: number;
  firstDegenerate: number;
}

/** A `v` line after its keyword: x y z (and w or r g b, ignored) into the vertices; an error, or null. */
function readVertex(st: Filling): string | null {
  pos++;
  let k = 0;
  while (!restIsEmpty()) {
    const v = readNumber();
    if (Number.isNaN(v)) return `vertex coordinate ${k + 1} is not a finite number`;
    if (k < 3) st.vertices[st.vi * 3 + k] = v;
    k++;
  }
  if (k < 3) return `a vertex needs x y z, this one has ${k} number${k === 1 ? '' : 's'}`;
  if (k > 7) return `a vertex has at most 7 numbers (x y z [w] or x y z r g b), this one has ${k}`;
  st.vi++;
  return null;
}

/** An `f` line after its keyword: its vertices as a fan of triangles into the faces; an error, or null. */
function readFace(st: Filling, lineNo: number): string | null {
  pos++;
  let k = 0,
    first = 0,
    prev = 0;
  while (!restIsEmpty()) {
    const idx = faceVertex(st, k);
    if (idx < 0) return faceError;
    if (k === 0) first = idx;
    else if (k >= 2) {
      const f = st.faces,
        fi = st.fi;
      f[fi * 3] = first;
      f[fi * 3 + 1] = prev;
      f[fi * 3 + 2] = idx; // fan from the first vertex
      if (first === prev || prev === idx || first === idx) {
        if (!st.degenerate++) st.firstDegenerate = lineNo;
      }
      st.fi++;
    }
    prev = idx;
    k++;
  }
  if (k < 3) return `a face needs at least 3 vertices, this one has ${k}`;
  return null;
}

let faceError = ''; // why faceVertex gave -1

/** Face vertex k at pos (i, i/j, i/j/k or i//k): its vertex's 0-based index, or -1 with the error in `faceError`. */
function faceVertex(st: Filling, k: number): number {
  const idx = readIndex();
  if (Number.isNaN(idx)) return ((faceError = `face vertex ${k + 1} is not an index like 3, 3/1, 3/1/2 or 3//2`), -1);
  // Optional /vt and /vn parts: checked for form, otherwise ignored.
  for (let part = 0; part < 2 && pos < end && src.charCodeAt(pos) === 47; part++) {
    pos++;
    if (pos < end && src.charCodeAt(pos) === 47) continue; // i//k: empty texture index
    const s = pos;
    const t = readIndex();
    if (Number.isNaN(t) && !(part === 1 && pos === s && atTokenEnd()))
      return ((faceError = `face vertex ${k + 1} has a malformed texture or normal index`), -1);
  }
  if (!atTokenEnd()) return ((faceError = `face vertex ${k + 1} is not an index like 3, 3/1, 3/1/2 or 3//2`), -1);
  if (idx === 0) return ((faceError = 'vertex index 0: OBJ indices start at 1 (or are negative, counting back)'), -1);
  if (idx < 0) {
    if (-idx > st.vi) return ((faceError = `relative vertex index ${idx} points before the first vertex (${st.vi} read so far)`), -1);
    return st.vi + idx;
  }
  if (idx > st.vCount) return ((faceError = `vertex index ${idx} is out of range: the file has ${st.vCount} vertices`), -1);
  return idx - 1;
}

/** A line that is neither `v` nor `f`: ignored, counted for a warning, or the error of an unknown statement. */
function otherStatement(unsupported: Map<string, { count: number; first: number }>, lineNo: number): string | null {
  const kw = keywordAt();
  if (IGNORED.has(kw)) return null;
  if (UNSUPPORTED.has(kw)) {
    const u = unsupported.get(kw);
    if (u) u.count++;
    else unsupported.set(kw, { count: 1, first: lineNo });
    return null;
  }
  const shown = kw.length > 20 ? kw.slice(0, 20) + '…' : kw;
  return `unknown statement "${shown}" (expected v, f, a comment, or one of vn vt g o s usemtl mtllib)`;
}

/** The warnings of a file read: the statements ignored, the triangles that repeat a vertex. */
function objWarnings(unsupported: Map<string, { count: number; first: number }>, st: Filling): string[] {
  const warnings: string[] = [];
  for (const [kw, u] of unsupported)
    warnings.push(`${u.count} "${kw}" statement${u.count > 1 ? 's' : ''} ignored (first on line ${u.first})`);
  const { degenerate, firstDegenerate } = st;
  if (degenerate) warnings.push(`${degenerate} triangle${degenerate > 1 ? 's' : ''} repeat a vertex (first on line ${firstDegenerate})`);
  return warnings;
}

/** A mesh as OBJ text (one `v` per vertex, one `f` per triangle), e.g. to save or re-read it. */
export function meshToObj(mesh: Mesh, header = ''): string {
  const out: string[] = [];
  if (header) for (const l of header.split('\n')) out.push('# ' + l);
  const v = mesh.vertices,
    f = mesh.faces;
  const num = (x: number) => (Object.is(x, -0) ? '-0' : String(x)); // String(-0) is "0"
  for (let i = 0; i < v.length; i += 3) out.push(`v ${num(v[i])} ${num(v[i + 1])} ${num(v[i + 2])}`);
  for (let i = 0; i < f.length; i += 3) out.push(`f ${f[i] + 1} ${f[i + 1] + 1} ${f[i + 2] + 1}`);
  return out.join('\n') + '\n';
}
