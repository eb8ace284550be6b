// An OBJ text into a Body with the limits the 3D pages accept (no DOM: runs in the page and in
// obj-worker.ts). The limits keep a page responsive on a 2-core machine: reading is done off the
// main thread (the pages read every file in a Web Worker), and drawing a wireframe of MAX_OBJ_FACES triangles while
// orbiting still takes well under a second a frame.
import { parseObj } from './obj.ts';
import { createBody, type Body } from '../geometry/body.ts';
import { bundledObjText, type BodyName } from '../geometry/bodies.ts';

/** Largest OBJ file a page reads (checked on File.size before reading, and on the text). */
export const MAX_PAGE_OBJ_BYTES = 64 * 1024 * 1024;
/** Most triangles (after fans are split) a page accepts. */
export const MAX_OBJ_FACES = 1_500_000;
/** Texts longer than this show their reading notice with a Cancel button at once (every text is read in a Web Worker). */
export const WORKER_ABOVE_CHARS = 1024 * 1024;

export type ObjBuild = { ok: true; body: Body; warnings: string[] } | { ok: false; line: number; error: string };

const mb = (n: number) => `${(n / 1048576).toFixed(0)} MB`;

export function buildObjBody(name: string, text: string, limits = { maxChars: MAX_PAGE_OBJ_BYTES, maxFaces: MAX_OBJ_FACES }): ObjBuild {
  if (text.length > limits.maxChars)
    return { ok: false, line: 0, error: `the file is larger than ${mb(limits.maxChars)}, the most this page reads` };
  const r = parseObj(text);
  if (!r.ok) return r;
  const faces = r.mesh.faces.length / 3;
  if (faces > limits.maxFaces)
    return {
      ok: false,
      line: 0,
      error: `it has ${faces.toLocaleString('en')} triangles; this page accepts at most ${limits.maxFaces.toLocaleString('en')} so that it stays responsive`,
    };
  return { ok: true, body: createBody(r.mesh, name), warnings: r.warnings };
}

/** "name: line 5: what is wrong" (line 0: the file as a whole). */
export function objErrorText(name: string, r: { line: number; error: string }): string {
  return r.line > 0 ? `${name}: line ${r.line}: ${r.error}` : `${name}: ${r.error}`;
}

const bundled = new Map<BodyName, Promise<Body>>();

/** A bundled body, read by parseObj as a user's file is (cached: treat it as read-only). */
export function loadBundledBody(name: BodyName): Promise<Body> {
  let b = bundled.get(name);
  if (!b) {
    b = bundledObjText(name).then((text) => {
      const r = parseObj(text);
      if (!r.ok) throw new Error(`bundled body ${name}: line ${r.line}: ${r.error}`);
      return createBody(r.mesh, name);
    });
    bundled.set(name, b);
  }
  return b;
}
