// Lab 3's facts: the card, the "About this lab" panel, the keys and the page's loader.
import type { LabEntry } from '../types.ts';
import { poly } from '../../ui/thumbnail.ts';

export const lab: LabEntry = {
  id: 'polygon',
  lab: 3,
  title: 'Convex polygon',
  summary: 'Click a polygon, get its edge equations, test a point and fill it scanline by scanline.',
  help: {
    asks: 'Enter a convex polygon, compute the equations of its edges, test whether a point is inside and fill it scanline by scanline (assignment 3.5).',
    formulas: [
      {
        tex: 'b_i = V_i \\times V_{i+1}:\\; a_i = y_i - y_{i+1},\\; b_i = -x_i + x_{i+1},\\; c_i = x_iy_{i+1} - x_{i+1}y_i',
        note: 'edge equations (3.1)',
      },
      { tex: '(\\forall i)\\,(V_j\\, b_i < 0),\\; j = i+2', note: 'clockwise criterion (3.2)' },
      {
        tex: '(\\forall i)\\,(V b_i < 0) \\Rightarrow V \\text{ inside};\\quad (\\exists i)\\,(V b_i > 0) \\Rightarrow V \\text{ outside}',
        note: 'point test (3.3, 3.4)',
      },
    ],
    tryThis: [
      'Enter the vertices counter-clockwise: the list is reversed.',
      'Put the test point exactly on an edge.',
      'Step through the fill scanline by scanline and watch L and D.',
    ],
    controls: [
      'Mouse: click to add a vertex; click the first vertex, double-click or press Enter to close. Drag a vertex to move it; Backspace removes the last one. Shift+click (or click adds: the test point) places the test point.',
      'Save vertices downloads polygon.txt (one “x y” per line, “T x y” is V); Open vertices… or dropping a file on the canvas loads one. A bad line is named by its number and nothing changes.',
      'Limits: at most 64 vertices, whole-number coordinates on the 360 × 380 canvas; more is refused with a message.',
    ],
  },
  keys: {
    focus: 'Tab to the canvas; an orange cursor appears.',
    keys: [
      ['← → ↑ ↓', 'move the cursor by 1 pixel (Shift: 10)'],
      ['Enter or Space', 'add a vertex at the cursor (on V0 it closes the polygon; in test-point mode it places V)'],
      ['Enter or Space on a vertex', 'pick it up: the arrows carry it, Enter, Space or Escape puts it down'],
      ['Home', 'jump to V0'],
      ['C', 'close the polygon'],
      ['T', 'place the test point V at the cursor'],
      ['Backspace', 'remove the last vertex (and reopen the polygon)'],
      ['Delete', 'clear the polygon'],
      ['] / [', 'step the scanline walk up / down from y_min'],
      ['\\', 'fill every scanline again'],
    ],
  },
  thumbnail(c, s) {
    c.fillStyle = '#2f7d4f';
    c.strokeStyle = '#7be0a0';
    c.lineWidth = 2;
    poly(
      c,
      [
        [0.17, 0.45],
        [0.45, 0.1],
        [0.85, 0.5],
        [0.3, 0.9],
      ].map(([x, y]) => [x * s, y * s]),
    );
    c.fill();
    c.stroke();
  },
  load: () => import('./page.ts'),
};
