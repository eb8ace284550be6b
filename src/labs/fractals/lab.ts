// Lab 8's facts: the card, the "About this lab" panel, the keys and the page's loader.
import type { LabEntry } from '../types.ts';

export const lab: LabEntry = {
  id: 'fractals',
  lab: 8,
  title: 'Fractals',
  summary: 'Explore the Mandelbrot and Julia sets: zoom, pan and pick c, rendered across Web Workers.',
  help: {
    asks: 'Colour each pixel by how fast z → z² + c escapes: the Mandelbrot set (z0 = 0, c from the pixel) and the Julia set (z0 from the pixel, c fixed), as in assignment 8.',
    formulas: [
      {
        tex: 'u_0 = \\frac{u_{max} - u_{min}}{x_{max}}\\,x_0 + u_{min},\\quad v_0 = \\frac{v_{max} - v_{min}}{y_{max}}\\,y_0 + v_{min}',
        note: 'pixel to complex plane (1)',
      },
      {
        tex: 'z_{n+1} = z_n^2 + c,\\quad \\text{while } |z_n| < \\varepsilon \\text{ and } k < m',
        note: 'the escape-time procedure (8.3)',
      },
    ],
    tryThis: [
      'Click on the Mandelbrot set to pick c for the Julia set: inside it the Julia set is connected.',
      'Raise m to 256 and zoom into the seahorse valley near −0.75 + 0.1i.',
      'Zoom in until float64 runs out: the page stops and says so.',
    ],
    controls: [
      'Mouse: the wheel zooms about the cursor, drag pans, Shift-drag zooms into a rectangle, a click on the Mandelbrot view picks c (Alt + hover picks it live).',
      'Back / Forward walk the views you visited. Limits: resolution up to 2048 × 2048 on the page (8192 for the PNG export), m up to 100 000, all rendered in background workers.',
    ],
  },
  keys: {
    focus: 'Tab to a view (a ring and a cursor at the centre show the focus).',
    keys: [
      ['+ / −', 'zoom about the centre'],
      ['← → ↑ ↓', 'pan a tenth of the view (Shift: half)'],
      ['Enter', 'pick the centre as c'],
      ['R or Home', 'back to the example view'],
    ],
  },
  thumbnail(c, s) {
    // drawn at the screen's resolution: one escape count per device pixel
    const d = c.getTransform().a;
    c.setTransform(1, 0, 0, 1, 0, 0);
    const n = Math.round(s * d);
    const img = c.createImageData(n, n);
    for (let py = 0; py < n; py++)
      for (let px = 0; px < n; px++) {
        const u = -2.1 + (px / n) * 2.7,
          v = -1.35 + (py / n) * 2.7;
        let x = 0,
          y = 0,
          k = 0;
        while (k < 40 && x * x + y * y < 4) {
          const t = x * x - y * y + u;
          y = 2 * x * y + v;
          x = t;
          k++;
        }
        const i = (py * n + px) * 4,
          w = k >= 40 ? 0 : Math.min(255, k * 14);
        img.data[i] = w * 0.5;
        img.data[i + 1] = w * 0.7;
        img.data[i + 2] = w;
        img.data[i + 3] = 255;
      }
    c.putImageData(img, 0, 0);
  },
  load: () => import('./page.ts'),
};
