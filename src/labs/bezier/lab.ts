// Lab 6's facts: the card, the "About this lab" panel, the keys and the page's loader.
import type { LabEntry } from '../types.ts';
import { poly } from '../../ui/thumbnail.ts';

export const lab: LabEntry = {
  id: 'bezier',
  lab: 6,
  title: 'Bezier curves',
  summary: 'Drag control points of a spatial Bezier curve and fly the camera along it around a body.',
  help: {
    asks: 'Draw a spatial Bezier curve from its control polygon (t from 0 to 1 in steps of 0.01) and use it as the path of the eye around the body of lab 4, drawn as a wireframe with the back faces removed (assignment 6.3).',
    formulas: [
      { tex: 'p(t) = \\sum_{i=0}^n r_i\\, b_{i,n}(t),\\quad b_{i,n}(t) = \\binom{n}{i} t^i (1-t)^{n-i}', note: 'Bernstein form (4), (5)' },
      {
        tex: 'p(t) = \\sum_{i=0}^n a_i f_{i,n}(t),\\quad f_{i,n} = (1-t)f_{i,n-1} + t f_{i-1,n-1}',
        note: 'Bezier weight functions (1), (3)',
      },
    ],
    tryThis: [
      'Switch between the three evaluation methods: the largest difference stays near 1e-15.',
      'Drag a control point while the camera flies.',
    ],
    controls: [
      'Click to add a control point, drag to move it, Delete / Backspace removes the selected one.',
      'The t slider takes the arrow keys.',
      '“Save points…” downloads the control points as a point-list file; open or drop one on the editor or the points panel (at most 100 points). An .obj dropped on the camera flight is kept in this browser (up to 16 MB).',
    ],
  },
  keys: {
    focus: 'Tab to a view (top or side); Space, Home and End work on the camera view too.',
    keys: [
      ['] / [', 'select the next / previous point'],
      ['Escape', 'select none'],
      [
        '← → ↑ ↓',
        'nudge the selected point by 0.1 (Shift: 1) in that view’s plane, or move the orange keyboard cursor of the top view when none is selected',
      ],
      ['Enter (or Insert, A)', 'add a point at the cursor'],
      ['Delete', 'remove the selected point'],
      ['Space', 'play / pause'],
      ['Home / End', 'put t at 0 / 1'],
    ],
  },
  thumbnail(c, s) {
    c.strokeStyle = '#55606e';
    c.lineWidth = 1.5;
    const p = [
      [0.1, 0.85],
      [0.25, 0.1],
      [0.75, 0.1],
      [0.9, 0.8],
    ].map(([x, y]) => [x * s, y * s]);
    poly(c, p, false);
    c.stroke();
    c.strokeStyle = '#ffb454';
    c.lineWidth = 3;
    c.beginPath();
    c.moveTo(p[0][0], p[0][1]);
    c.bezierCurveTo(p[1][0], p[1][1], p[2][0], p[2][1], p[3][0], p[3][1]);
    c.stroke();
    c.fillStyle = '#fff';
    for (const [x, y] of p) {
      c.beginPath();
      c.arc(x, y, 3.5, 0, 7);
      c.fill();
    }
  },
  load: () => import('./page.ts'),
};
