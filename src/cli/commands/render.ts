// icg render FILE|NAME (lab 7): the body placed into [−1, 1] (7.2), seen from the eye through T and
// P of lab 5, rear faces removed, drawn as a wireframe or shaded (constant, Gouraud, Phong) with
// a z-buffer by our rasterizer, written as a PNG.
import { normalizeBody } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { withUpAxis } from '../../geometry/up-axis.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import {
  shadeBody,
  renderScene,
  defaultLight,
  SHADING_MODES,
  DEFAULT_HALF_EXTENT,
  type ShadingMode,
  type SceneOptions,
} from '../../shading/render.ts';
import { defaultLighting } from '../../shading/illumination.ts';
import { parseArgs, tuple, size, num, toJson, InputError, UsageError } from '../args.ts';
import { formatNumber } from '../../math/common.ts';
import { loadBodyArg, upFlag, writePng } from '../shared.ts';
import { checkOutput } from '../io.ts';
import type { Command } from '../command.ts';

const BACK = ['angle', 'plane', 'projection', 'off'] as const;
const MAX_FRAMES = 10000;
const fmt = (v: readonly number[]) => v.map((x) => formatNumber(x, 6)).join(', ');

export const renderCommand: Command = {
  name: 'render',
  usage:
    'render FILE|NAME [--eye x,y,z] [--gaze x,y,z] [--light x,y,z] [--shading wire|flat|gouraud|phong] [--size WxH] [--backfaces angle|plane|projection|off] [--extent E] [--up y|z] [--specular] [--no-zbuffer] [--linear] [--frames N] [--json] --out FILE.png   lab 7 (--out optional with --frames)',
  async run(argv, io) {
    const { positionals, flags } = parseArgs(
      argv,
      ['eye', 'gaze', 'light', 'shading', 'size', 'out', 'backfaces', 'extent', 'up', 'frames'],
      ['json', 'specular', 'no-zbuffer', 'linear'],
    );
    if (positionals.length > 1) throw new UsageError(`render takes one body, got ${positionals.length}`);
    const { out, frames } = outputFlags(flags);
    const r = sceneFlags(flags);
    const { eye, gaze, light, mode } = r;
    if (out !== null) await checkOutput(io, out); // before any work
    const body = normalizeBody(withUpAxis(await loadBodyArg(positionals[0] ?? 'cube', io), r.up)); // section 7.2 (--up y: turned z-up first)
    const where = pointInBody(body, eye);
    if (where.verdict !== 'outside')
      throw new InputError(
        `the eye (${fmt(eye)}) is ${where.verdict === 'inside' ? 'inside' : 'on the surface of'} the body (placed into [-1, 1]); put it outside`,
      );
    const lighting = defaultLighting(light, eye);
    lighting.specular = flags.has('specular');
    const o: SceneOptions = {
      eye,
      gaze,
      mode,
      lighting,
      backFaces: r.back,
      zBuffer: !flags.has('no-zbuffer'),
      perspectiveCorrect: !flags.has('linear'),
      halfExtent: r.extent,
      background: rgba(0, 0, 0),
      wireColor: rgba(255, 255, 255),
    };
    const [w, h] = r.size;
    const fb = new Framebuffer(w, h, { depth: true });
    const { st, frameMs } = renderTimed(fb, shadeBody(body), o, frames);
    if (out !== null) await writePng(io, out, fb);
    if (flags.has('json'))
      io.out(
        toJson({
          ...(out !== null ? { out } : {}),
          width: w,
          height: h,
          shading: mode,
          eye,
          gaze,
          light,
          faces: st.faces,
          drawn: st.drawn,
          rear: { angle: st.rear.angle, plane: st.rear.plane, projection: st.rear.projection },
          pixels: st.pixels,
          minimax: st.minimax,
          ...(frameMs !== null ? { frames, frameMs } : {}),
        }),
      );
    else
      io.out(
        `${out !== null ? `wrote ${out}` : 'rendered'} (${w}×${h}): ${mode}, ${st.drawn} of ${st.faces} faces drawn; rear faces by angle ${st.rear.angle}, by plane ${st.rear.plane}, by projection ${st.rear.projection}; eye (${fmt(eye)}), light (${fmt(light)})` +
          (frameMs !== null ? `; median frame ${frameMs.toFixed(2)} ms over ${frames} frames` : ''),
      );
  },
};

type Flags = ReturnType<typeof parseArgs>['flags'];

/** --out (null: none) and --frames N: the scene rendered N times and the median frame time reported (no PNG unless --out). */
function outputFlags(flags: Flags): { out: string | null; frames: number } {
  const outFlag = flags.get('out');
  if (flags.has('out') && typeof outFlag !== 'string') throw new UsageError('--out needs a FILE.png');
  const out = typeof outFlag === 'string' ? outFlag : null;
  let frames = 0;
  if (flags.has('frames')) {
    const t = String(flags.get('frames'));
    if (!/^\d+$/.test(t) || !(Number(t) >= 1 && Number(t) <= MAX_FRAMES))
      throw new InputError(`--frames must be a whole number from 1 to ${MAX_FRAMES}, not "${t}"`);
    frames = Number(t);
  }
  if (out === null && frames === 0) throw new UsageError('--out FILE.png is required (or --frames N to time the frame)');
  return { out, frames };
}

/** The scene's flags, checked: the eye, the gaze and the light, the shading, rear faces, the size, the extent, the up axis. */
function sceneFlags(flags: Flags) {
  const eye = flags.has('eye') ? tuple(String(flags.get('eye')), 3, '--eye') : [1, 1, 3]; // the assignment's O (5.3)
  const gaze = flags.has('gaze') ? tuple(String(flags.get('gaze')), 3, '--gaze') : [0, 0, 0];
  const lightFlag = flags.has('light') ? tuple(String(flags.get('light')), 3, '--light') : null;
  const mode = String(flags.get('shading') ?? 'gouraud');
  if (!(SHADING_MODES as readonly string[]).includes(mode))
    throw new InputError(`--shading must be one of ${SHADING_MODES.join(', ')}, not "${mode}"`);
  const back = String(flags.get('backfaces') ?? 'angle');
  if (!(BACK as readonly string[]).includes(back)) throw new InputError(`--backfaces must be one of ${BACK.join(', ')}, not "${back}"`);
  const wh = flags.has('size') ? size(String(flags.get('size')), 4096) : [512, 512];
  const extent = flags.has('extent') ? num(String(flags.get('extent')), '--extent') : DEFAULT_HALF_EXTENT;
  if (!(extent > 0 && extent <= 1000)) throw new InputError(`--extent must be in (0, 1000], not ${extent}`);
  // Only what was given is checked against the limit: the default light (the eye moved by H/2)
  // may lie a little beyond ±1e6 when the eye is near it.
  for (const [v, what] of [
    [eye, '--eye'],
    [gaze, '--gaze'],
    [lightFlag, '--light'],
  ] as const)
    if (v?.some((c) => Math.abs(c) > 1e6)) throw new InputError(`${what}: coordinates must be within ±1e6`);
  const light = lightFlag ?? defaultLight(eye, gaze);
  const backFaces = back as SceneOptions['backFaces'];
  return { eye, gaze, light, mode: mode as ShadingMode, back: backFaces, size: wh, extent, up: upFlag(flags.get('up')) };
}

/** The scene rendered once, then `frames` times more with the median frame time (the first frame warms up the code and is not timed). */
function renderTimed(fb: Framebuffer, scene: ReturnType<typeof shadeBody>, o: SceneOptions, frames: number) {
  let st = renderScene(fb, scene, o);
  if (!st.ok) throw new InputError(st.error);
  if (frames === 0) return { st, frameMs: null };
  // each timed frame is the whole renderScene
  const times: number[] = [];
  for (let i = 0; i < frames; i++) {
    const t0 = performance.now();
    st = renderScene(fb, scene, o);
    times.push(performance.now() - t0);
  }
  if (!st.ok) throw new InputError(st.error);
  times.sort((a, b) => a - b);
  return { st, frameMs: frames % 2 ? times[(frames - 1) / 2] : (times[frames / 2 - 1] + times[frames / 2]) / 2 };
}
