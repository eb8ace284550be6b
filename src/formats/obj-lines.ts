// The line-level facts of the OBJ reader (formats/obj.ts): which statements are ignored, which are
// OBJ's but not read here (ignored with a warning), the blank characters, and the first pass that
// counts vertices and triangles so that the typed arrays are allocated once.

export const IGNORED = new Set(['vn', 'vt', 'vp', 'g', 'o', 's', 'usemtl', 'mtllib']);
export const UNSUPPORTED = new Set([
  'l',
  'p',
  'cstype',
  'deg',
  'bmat',
  'step',
  'curv',
  'curv2',
  'surf',
  'parm',
  'trim',
  'hole',
  'scrv',
  'sp',
  'end',
  'con',
  'mg',
  'bevel',
  'c_interp',
  'd_interp',
  'lod',
  'usemap',
  'maplib',
  'shadow_obj',
  'trace_obj',
  'ctech',
  'stech',
  'call',
  'csh',
]);

const SPACE = 32,
  TAB = 9,
  CR = 13;
export const LF = 10,
  HASH = 35;
export const isBlank = (c: number) => c === SPACE || c === TAB || c === CR || c === 11 || c === 12;

/** The number of `v` lines and of triangles in `f` lines (a polygon of k vertices gives k - 2). */
export function countObj(text: string): { vCount: number; triCount: number } {
  const n = text.length;
  let vCount = 0,
    triCount = 0;
  for (let ls = 0; ls < n;) {
    let le = text.indexOf('\n', ls);
    if (le < 0) le = n;
    let i = ls;
    while (i < le && isBlank(text.charCodeAt(i))) i++;
    const c0 = text.charCodeAt(i),
      c1 = i + 1 < le ? text.charCodeAt(i + 1) : LF;
    if (isBlank(c1) || c1 === LF) {
      if (c0 === 118)
        vCount++; // 'v'
      else if (c0 === 102) {
        // 'f': count the vertex tokens
        let k = 0,
          inTok = false;
        for (let j = i + 1; j < le; j++) {
          const c = text.charCodeAt(j);
          if (c === HASH) break;
          if (isBlank(c)) inTok = false;
          else if (!inTok) {
            inTok = true;
            k++;
          }
        }
        if (k >= 3) triCount += k - 2;
      }
    }
    ls = le + 1;
  }
  return { vCount, triCount };
}
