// Lab 4's facts: the card, the "About this lab" panel, the keys and the page's loader.
import type { LabEntry } from '../types.ts';
import { cube } from '../../ui/thumbnail.ts';

export const lab: LabEntry = {
  id: 'body',
  lab: 4,
  title: 'Body from an OBJ file',
  summary: 'Load a body, compute its plane equations and test whether a point is inside it.',
  help: {
    asks: 'Read a body from an OBJ file, compute the plane equation of every face and decide whether a point V is inside the body; draw it with z = 0 (assignment 4.10).',
    formulas: [
      {
        tex: 'A = (y_2-y_1)(z_3-z_1) - (z_2-z_1)(y_3-y_1),\\; \\dots,\\; D = -x_1A - y_1B - z_1C',
        note: 'plane coefficients (step 2 of 4.10)',
      },
      { tex: 'V R = Ax + By + Cz + D \\;\\{>0 \\text{ above},\\; =0 \\text{ in},\\; <0 \\text{ below}\\}', note: 'point and plane (4.9)' },
      {
        tex: '(\\forall i)(V R_i < 0) \\Rightarrow \\text{inside}; \\quad (\\exists i)(V R_i > 0) \\Rightarrow \\text{outside}',
        note: 'point in a convex body (4.12, 4.13)',
      },
    ],
    tryThis: [
      'Choose the torus and put V in its hole: it is outside, found by ray casting.',
      'Drop your own .obj file on the page; a broken line is named with its number.',
    ],
    controls: [
      'Choose a body, or drop / pick an .obj file (up to 64 MB and 1.5 million triangles; above 1 MB it is read in the background with a Cancel button). The last file is kept in this browser (up to 16 MB) and comes back after a reload.',
      'Type the test point V in the fields, or move it with the keys on the drawing.',
    ],
  },
  keys: {
    focus: 'Tab / Shift+Tab reach every control; Enter or Space opens the file picker. On the drawing (Tab to it):',
    keys: [
      ['← → ↑ ↓', 'move V in the drawn plane by 1/100 of the body (Shift: ten times)'],
      ['Page Up / Page Down', 'move V along the dropped axis'],
      ['Home or C', 'put V back at the centre'],
    ],
  },
  thumbnail: (c, s) => cube(c, s, false),
  load: () => import('./page.ts'),
};
