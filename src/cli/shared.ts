// Helpers several icg commands share (commands share them through this module, not through each
// other): reading a body argument, the coordinate and PNG limits, writing a PNG.
import { deflateSync } from 'node:zlib';
import { parseObj, MAX_OBJ_BYTES } from '../formats/obj.ts';
import { createBody, type Body } from '../geometry/body.ts';
import { BODY_NAMES, isBodyName } from '../geometry/bodies.ts';
import { loadBundledBody } from '../formats/obj-build.ts';
import { parseUpAxis, type UpAxis } from '../geometry/up-axis.ts';
import type { Framebuffer } from '../raster/framebuffer.ts';
import { encodePng } from '../raster/png.ts';
import { size, InputError } from './args.ts';
import { readTextFile as readText, shownName, writeOutput, type Io } from './io.ts';

/** Largest |coordinate| of a 2D command (a line has at most 2·LIMIT + 1 pixels). */
export const COORD_LIMIT = 100000;
/** Largest side of a PNG a 2D command sizes itself. */
const PNG_LIMIT = 8192;

const deflate = (raw: Uint8Array): Uint8Array => new Uint8Array(deflateSync(raw));

/** The framebuffer as a PNG at `path` (the path was checked by checkOutput before any work). */
export async function writePng(io: Io, path: string, fb: Framebuffer): Promise<void> {
  await writeOutput(io, path, encodePng(fb, deflate));
}

/** The PNG size: --size, or just large enough for pixels (0,0) … (maxX, maxY). */
export function pngSize(flag: string | true | undefined, maxX: number, maxY: number): [number, number] {
  if (typeof flag === 'string') return size(flag, PNG_LIMIT);
  const w = Math.ceil(maxX) + 1,
    h = Math.ceil(maxY) + 1;
  if (w < 1 || h < 1)
    throw new InputError('the drawing lies left of or below pixel (0,0): give --size WxH (the PNG shows pixels from (0,0))');
  if (w > PNG_LIMIT || h > PNG_LIMIT)
    throw new InputError(`a PNG of ${w}×${h} is too large: give --size WxH (each side up to ${PNG_LIMIT})`);
  return [w, h];
}

/** The text of FILE (an OBJ or scene file, at most MAX_OBJ_BYTES), or a one-line InputError. */
export function readTextFile(path: string, io: Io): Promise<string> {
  return readText(io, path, MAX_OBJ_BYTES);
}

/** A bundled body by name, or an OBJ file; a malformed file is "FILE:LINE: what is wrong". */
export async function loadBodyArg(arg: string, io: Io): Promise<Body> {
  if (isBodyName(arg)) return loadBundledBody(arg);
  let text: string;
  try {
    text = await readTextFile(arg, io);
  } catch (e) {
    if (e instanceof InputError && /no such file/.test(e.message))
      throw new InputError(`${e.message} (and not a bundled body: ${BODY_NAMES.join(', ')})`);
    throw e;
  }
  const r = parseObj(text);
  if (!r.ok) throw new InputError(`${shownName(arg)}:${r.line}: ${r.error}`);
  return createBody(r.mesh, arg);
}

/** The `--up y|z` flag of the commands that read bodies (default z, the assignment's axis). */
export function upFlag(flag: string | true | undefined): UpAxis {
  const up = parseUpAxis(String(flag ?? 'z'));
  if (!up) throw new InputError(`--up must be y or z, not "${String(flag).slice(0, 20)}"`);
  return up;
}
