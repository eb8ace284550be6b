// Warming the fast kernel before a big render (the CLI's threads call it).
import { handleRequest } from './tiles.ts';
import { example } from './view.ts';

/**
 * A tiny render of both sets through every path of the kernel (the skip, mirrored rows, cycles,
 * escapes): V8 then compiles the kernel with complete type feedback, instead of compiling it early
 * in the big render and throwing the code away each time a path runs for the first time (a third
 * of a cold 1920×1080 frame at eps = 2). Costs well under a millisecond; the counts are not used.
 */
export function warmUpKernel(): void {
  for (const kind of ['mandelbrot', 'julia'] as const) {
    const v = { ...example(kind), eps: 2, m: 200, width: 48, height: 27 };
    handleRequest({ type: 'render', job: 0, id: 0, view: v, tile: { x: 0, y: 0, w: v.width, h: v.height }, step: 1, smooth: false });
  }
}
