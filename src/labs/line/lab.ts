// Lab 2's facts: the card, the "About this lab" panel, the keys and the page's loader.
import type { LabEntry } from '../types.ts';

export const lab: LabEntry = {
  id: 'line',
  lab: 2,
  title: 'Bresenham line',
  summary: 'Draw a line pixel by pixel with integer Bresenham and compare it with WebGL gl.LINES.',
  help: {
    asks: 'Draw the line from V1 to V2 with Bresenham’s procedure (integer arithmetic, every octant) and compare it with the line OpenGL draws between the same points, 20 pixels higher (assignment 2.5).',
    formulas: [
      { tex: 'y = ax + b, \\qquad a = \\frac{y_2-y_1}{x_2-x_1}', note: 'the line through V1 and V2 (2.2)' },
      {
        tex: 'd = 2\\,\\Delta y - \\Delta x,\\quad d \\mathrel{+}= 2\\,\\Delta y \\;(-\\,2\\,\\Delta x \\text{ when } y \\text{ steps})',
        note: 'Bresenham’s integer decision variable (2.7)',
      },
    ],
    tryThis: [
      'Switch to the floating-point version of 2.6.1 and draw a line steeper than 45°: it breaks.',
      'Zoom in and turn on the overlay: WebGL leaves out one end pixel.',
    ],
    controls: [
      'Mouse: press at V1, drag, release at V2; pressing on an end point drags just that end.',
      'The number fields set the end points exactly: whole numbers 0 … 399 for x and 0 … 249 for y (the canvas is 400 × 250); a value outside is refused with a message and the line keeps its last valid end points.',
      'Zoom 1× … 16× and the pixel grid (from 4×) show single pixels, with the ideal line drawn over them from 4×; a zoom change scrolls the page so that the line stays on screen (its middle, when the whole line no longer fits).',
      'Export state / Import state… (above the page) save and reload the end points as JSON.',
    ],
  },
  keys: {
    focus: 'Tab to the canvas: a blue ring shows the focus and an orange box the end point that moves.',
    keys: [
      ['1 / 2', 'pick V1 / V2'],
      ['Space', 'switch between V1 and V2'],
      ['← → ↑ ↓', 'move the end point by 1 pixel (↑ is +y, the window’s y points up)'],
      ['Shift + arrows', 'move it by 10 pixels'],
    ],
  },
  thumbnail(c, s) {
    c.fillStyle = '#6ea0ff';
    const n = 12,
      cell = s / n;
    const dx = 9,
      dy = -6;
    let x = 1,
      y = 10,
      e = 2 * -dy - dx;
    for (let i = 0; i <= dx; i++) {
      c.fillRect(x * cell + 1, y * cell + 1, cell - 2, cell - 2);
      if (e >= 0) {
        y -= 1;
        e -= 2 * dx;
      }
      x++;
      e += 2 * -dy;
    }
  },
  load: () => import('./page.ts'),
};
