// Each triangle into four through its edge midpoints (shared midpoints, so a closed mesh stays
// closed): the bunny subdivided twice is the ~60 000-triangle body of the lab 7 benchmarks.
import { createBody, type Body } from '../src/geometry/body.ts';

export function subdivide(b: Body): Body {
  const v: number[] = Array.from(b.vertices);
  const f: number[] = [];
  const mid = new Map<number, number>();
  const n0 = b.vertexCount + 3 * b.faceCount; // larger than any index made here
  const m = (a: number, c: number) => {
    const key = Math.min(a, c) * n0 + Math.max(a, c);
    let i = mid.get(key);
    if (i === undefined) {
      i = v.length / 3;
      v.push((v[3 * a] + v[3 * c]) / 2, (v[3 * a + 1] + v[3 * c + 1]) / 2, (v[3 * a + 2] + v[3 * c + 2]) / 2);
      mid.set(key, i);
    }
    return i;
  };
  for (let t = 0; t < b.faceCount; t++) {
    const a = b.faces[3 * t],
      c = b.faces[3 * t + 1],
      d = b.faces[3 * t + 2];
    const ac = m(a, c),
      cd = m(c, d),
      da = m(d, a);
    f.push(a, ac, da, ac, c, cd, da, cd, d, ac, cd, da);
  }
  return createBody({ vertices: Float64Array.from(v), faces: Uint32Array.from(f) }, `${b.name} subdivided`);
}
