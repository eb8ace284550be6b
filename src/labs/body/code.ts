// Lab 4's functions for the "Your code" panel: planes (4.10 step 2) of the shown body's faces and
// insideBody (4.12) of the test point V. "Show this case" opens the case's body as an OBJ file on
// the page (and puts V at the case's point once it is shown).
import type { Json } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import { withSpecs } from '../../app/your-code/hooks.ts';
import type { Body } from '../../geometry/body.ts';
import { meshToObj } from '../../formats/obj.ts';

/** Most faces of a body handed to the student's function on Run (each is a row of JSON both ways). */
const MAX_RUN_FACES = 5000;

/** What the hooks need of the page kit (page.ts's schema holds `test`; not imported, page.ts imports this file). */
interface BodyKit {
  readonly p: { test: number[] };
  refresh(force?: boolean): void;
  changed(): void;
  draw(fn: () => void): void;
  notice(key: string, text: string | null, kind?: 'info' | 'warn' | 'error'): void;
}

export interface BodyPageParts {
  /** The body as shown (oriented when the page orients it), or null while none is loaded. */
  body(): Body | null;
  /** The test point V as shown (the centre while the link says "centre"). */
  point(): number[] | null;
  /** Opens an OBJ text as the user's file (the page's body source). */
  open(name: string, text: string): void;
}

const rowsOf = (a: ArrayLike<number>, n: number): number[][] => {
  const out: number[][] = [];
  for (let i = 0; i + n <= a.length; i += n) out.push(Array.from({ length: n }, (_, k) => a[i + k]));
  return out;
};

/** Vertices and faces of a case as an OBJ text that the page, which opens files with up = y, turns back into the case exactly. */
function caseObj(vertices: Json, faces: Json): string | null {
  if (!Array.isArray(vertices) || !Array.isArray(faces) || !faces.length) return null;
  const v: number[] = [];
  for (const q of vertices) {
    if (!Array.isArray(q) || q.length !== 3 || !q.every((x) => typeof x === 'number' && Number.isFinite(x))) return null;
    const [x, y, z] = q as number[];
    v.push(x, z, -y + 0); // up = y turns (x, y, z) into (x, −z, y): this is its inverse
  }
  const f: number[] = [];
  for (const t of faces) {
    if (
      !Array.isArray(t) ||
      t.length !== 3 ||
      !t.every((i) => Number.isInteger(i) && (i as number) >= 0 && (i as number) < vertices.length)
    )
      return null;
    f.push(...(t as number[]));
  }
  return meshToObj({ vertices: new Float64Array(v), faces: new Uint32Array(f) }, 'a case of the check of "Your code"');
}

export function bodyCode(kit: BodyKit, page: BodyPageParts): CodeHooks[] {
  const p = kit.p;
  const shown = (): Body | string => {
    const b = page.body();
    if (!b) return 'The body is still loading.';
    if (b.faceCount > MAX_RUN_FACES)
      return `The body on the page has ${b.faceCount.toLocaleString('en')} faces; Run takes at most ${MAX_RUN_FACES.toLocaleString('en')}: choose a smaller one (Check needs none).`;
    return b;
  };
  /** A point waiting for the case's body to be shown (opening a file puts V at its centre). */
  let pending: { before: Body | null; point: number[] } | null = null;
  kit.draw(() => {
    if (!pending || page.body() === pending.before) return;
    p.test = pending.point;
    pending = null;
    kit.refresh(true);
    kit.changed();
  });
  const show = (vertices: Json, faces: Json, point?: Json) => {
    const text = caseObj(vertices, faces);
    kit.notice('code-case', text ? null : 'This case has no body the page can show.', 'warn');
    if (!text) return;
    const q = Array.isArray(point) && point.length === 3 && point.every((x) => typeof x === 'number') ? (point as number[]) : null;
    pending = q ? { before: page.body(), point: [...q] } : null;
    page.open('check-case.obj', text);
  };
  return withSpecs([
    [
      'planes',
      {
        current: () => {
          const b = shown();
          return typeof b === 'string' ? b : [rowsOf(b.vertices, 3), rowsOf(b.faces, 3)];
        },
        show: ([vertices, faces]) => show(vertices, faces),
      },
    ],
    [
      'insideBody',
      {
        current: () => {
          const b = shown();
          if (typeof b === 'string') return b;
          if (!b.convex)
            return 'The body on the page is not convex: insideBody takes a convex body (4.12). Choose the cube or the tetrahedron.';
          return [rowsOf(b.vertices, 3), rowsOf(b.faces, 3), page.point() ?? [...b.centre]];
        },
        show: ([vertices, faces, point]) => show(vertices, faces, point),
      },
    ],
  ]);
}
