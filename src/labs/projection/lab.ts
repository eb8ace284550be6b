// Lab 5's facts: the card, the "About this lab" panel, the keys and the page's loader.
import type { LabEntry } from '../types.ts';
import { cube } from '../../ui/thumbnail.ts';

export const lab: LabEntry = {
  id: 'projection',
  lab: 5,
  title: 'View transformation and projection',
  summary: 'Build T = T1…T5 and P from the eye and the gaze, project a polygon or a body, orbit the eye.',
  help: {
    asks: 'From the eye O and the gaze point G build the view transformation T = T1 T2 T3 T4 T5 and the perspective projection P, then project a polygon and a body (assignment 5.3).',
    formulas: [
      { tex: 'T = T_1T_2T_3T_4T_5', note: 'view transformation (5.6): translate O to the origin, two rotations, swap and mirror the axes' },
      { tex: 'H = |O - G|', note: 'distance to the projection plane (5.8)' },
      { tex: 'x_p = \\frac{x_0}{z_0}H,\\quad y_p = \\frac{y_0}{z_0}H', note: 'perspective projection (5.9)' },
    ],
    tryThis: [
      'Put the eye straight above the gaze: α is undefined and the page says which α it uses.',
      'Orbit the eye by dragging and compare our projected vertices with WebGL’s.',
    ],
    controls: [
      'Drag on either view to orbit the eye around the gaze; the wheel moves it closer or farther.',
      'Eye and gaze fields; “Save scene…” downloads the scene as a text file (eye, gaze, v lines or body NAME); open or drop a scene file or an .obj (the last .obj is kept in this browser up to 16 MB).',
    ],
  },
  keys: {
    focus: 'Tab to a view (ours or WebGL’s); both take the same keys.',
    keys: [
      ['← / →', 'turn the eye around the gaze by 5° (Shift: 15°)'],
      ['↑ / ↓', 'raise / lower the eye by 5° (Shift: 15°)'],
      ['+ or Page Up', 'move the eye closer'],
      ['− or Page Down', 'move the eye farther'],
    ],
  },
  thumbnail: (c, s) => cube(c, s, true),
  load: () => import('./page.ts'),
};
