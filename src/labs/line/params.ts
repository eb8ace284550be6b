// Lab 2's link parameters: the canvas size, the two end points, the algorithm, the view, the zoom
// and its grid, and the step-through's pixel.
import type { Schema } from '../../formats/params.ts';

export const WIDTH = 400,
  HEIGHT = 250;
/** Step 3 of 2.5: WebGL draws from (x1, y1 + 20) to (x2, y2 + 20). */
export const GL_OFFSET = 20;

export const schema = {
  x1: { type: 'number', default: 10, min: 0, max: WIDTH - 1, int: true },
  y1: { type: 'number', default: 10, min: 0, max: HEIGHT - 1, int: true },
  x2: { type: 'number', default: 200, min: 0, max: WIDTH - 1, int: true },
  y2: { type: 'number', default: 100, min: 0, max: HEIGHT - 1, int: true },
  algo: { type: 'enum', default: 'integer', options: ['integer', 'float'] },
  view: { type: 'enum', default: 'offset', options: ['offset', 'overlay'] },
  zoom: { type: 'number', default: 2, min: 1, max: 16, int: true },
  grid: { type: 'bool', default: false },
  /** The step-through's pixel, 0 = V1 (-1: not walking); a line has at most max(W, H) pixels, a longer walk clamps. */
  step: { type: 'number', default: -1, min: -1, max: Math.max(WIDTH, HEIGHT) - 1, int: true },
} satisfies Schema;
