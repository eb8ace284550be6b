// Writing the scene of #/projection in the scene format read by parseScene (src/geometry/scene.ts):
// `eye x y z`, `gaze x y z`, `v x y z` per polygon vertex, `body NAME` for a bundled body. Numbers
// are written with String(), which reads back to the same double, so save → open is exact.
/** Most polygon vertices a scene may bring (the link keeps at most 1000 × 3 numbers). */
export const MAX_SCENE_POINTS = 1000;

const num = (x: number) => String(x + 0); // -0 → 0

export function formatScene(
  eye: readonly number[],
  gaze: readonly number[],
  points: readonly (readonly number[])[],
  body?: string,
  comment?: string,
): string {
  const lines = ['# ICG Lab, lab 5 scene (#/projection): eye, gaze, polygon vertices v x y z' + (body ? ', body' : '')];
  if (comment) lines.push(`# ${comment.replace(/[\r\n]+/g, ' ')}`);
  lines.push(`eye ${eye.map(num).join(' ')}`, `gaze ${gaze.map(num).join(' ')}`);
  for (const p of points) lines.push(`v ${p.map(num).join(' ')}`);
  if (body) lines.push(`body ${body}`);
  return lines.join('\n') + '\n';
}

/** The flat [x y z x y z …] of the page's polygon as points. */
export function pointsOf(flat: readonly number[]): number[][] {
  const out: number[][] = [];
  for (let i = 0; i + 2 < flat.length; i += 3) out.push([flat[i], flat[i + 1], flat[i + 2]]);
  return out;
}
