// Lab 5's scene files (formats/scene.ts): a dropped or opened text is an OBJ body (handed to the
// body source) or a scene, whose eye, gaze and polygon (or bundled body) replace the page's; "Save
// scene…" downloads the page's scene as such a file.
import { parseScene, formatScene, pointsOf, MAX_SCENE_POINTS } from '../../formats/scene.ts';
import { BODY_NAMES, isBodyName } from '../../geometry/bodies.ts';
import { download } from '../../ui/download.ts';
import type { BodySource } from '../../ui/body-source.ts';

/** The parameters a scene file sets. */
export interface ScenePage {
  eye: number[];
  gaze: number[];
  poly: number[];
  show: string;
  up: string;
}

/** An OBJ text (by its name, or by its v and f lines without an eye line) or a scene file. */
export function isObjText(name: string, text: string): boolean {
  const looksObj = /^\s*(v|f)\s/m.test(text) && /^\s*f\s/m.test(text);
  return /\.obj$/i.test(name) || (looksObj && !/^\s*eye\s/m.test(text));
}

/**
 * Reads a scene file into p; the result is the file's notice (kind error: nothing was changed).
 * A scene names a bundled body (up z, the orientation it has) or none (the polygon).
 */
export function readSceneFile(p: ScenePage, name: string, text: string): { text: string; kind: 'error' | 'info' } {
  const s = parseScene(text);
  const refuse = (why: string) => ({ text: `${name}: ${why}`, kind: 'error' as const });
  if (!s.ok) return refuse(`line ${s.line}: ${s.error}. Nothing was changed.`);
  if (s.body !== undefined && !isBodyName(s.body))
    return refuse(`unknown body "${s.body.slice(0, 20)}": use one of ${BODY_NAMES.join(', ')}.`);
  if (s.points.length > MAX_SCENE_POINTS)
    return refuse(`the polygon has ${s.points.length} vertices; this page accepts at most ${MAX_SCENE_POINTS}. Nothing was changed.`);
  if (s.points.length > 0 && s.points.length < 3) return refuse(`a polygon needs at least 3 vertices, the file has ${s.points.length}.`);
  p.eye = [...s.eye];
  p.gaze = [...s.gaze];
  if (s.points.length >= 3) p.poly = s.points.flat();
  p.show = s.body ?? 'polygon';
  p.up = 'z';
  return { text: `${name} loaded.`, kind: 'info' };
}

/** The scene as a text file: eye, gaze and the polygon, or `body NAME` for a bundled body. */
export function saveScene(p: ScenePage, source: BodySource): void {
  const bundled = isBodyName(p.show) ? p.show : undefined;
  const note =
    p.show === 'file'
      ? `the page showed the dropped body ${source.fileName}; a scene file names only bundled bodies, so the polygon is saved`
      : undefined;
  download('icg-scene.txt', formatScene(p.eye, p.gaze, pointsOf(p.poly), bundled, note));
}
