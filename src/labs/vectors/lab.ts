// Lab 1's facts: the card, the "About this lab" panel, the keys and the page's loader.
import type { LabEntry } from '../types.ts';
import { arrow } from '../../ui/thumbnail.ts';

export const lab: LabEntry = {
  id: 'vectors',
  lab: 1,
  title: 'Vectors, matrices, linear systems',
  summary: 'Vector and matrix operations, a 3×3 linear system and barycentric coordinates, checked against gl-matrix.',
  help: {
    asks: 'Compute with vectors and matrices (assignment 1.4.1), solve three linear equations (1.4.2) and find the barycentric coordinates of a point T in triangle ABC (1.4.3). Every result of 1.4.1 is computed twice: by our own math module and by gl-matrix.',
    formulas: [
      { tex: 'v_1 \\cdot v_2 = x_1x_2 + y_1y_2 + z_1z_2', note: 'dot product (1.2)' },
      { tex: 'v_1 \\times v_2 = (y_1z_2 - y_2z_1,\\; -x_1z_2 + x_2z_1,\\; x_1y_2 - x_2y_1)', note: 'cross product (1.6)' },
      {
        tex: '\\begin{bmatrix}t_1\\\\t_2\\\\t_3\\end{bmatrix} = \\begin{bmatrix}A_x & B_x & C_x\\\\A_y & B_y & C_y\\\\A_z & B_z & C_z\\end{bmatrix}^{-1}\\begin{bmatrix}T_x\\\\T_y\\\\T_z\\end{bmatrix},\\quad t_1+t_2+t_3=1',
        note: 'barycentric coordinates (1.3); a singular row is replaced by t1 + t2 + t3 = 1',
      },
    ],
    tryThis: [
      'Make B singular (two equal rows): M3 has no inverse and the page says so.',
      'Make the second equation a multiple of the first: no solution, or infinitely many.',
      'Put vertex A at the origin: the matrix is singular and the row-replacement fallback is used.',
    ],
    controls: [
      'Type in any field; a value that is not a number is marked red (the reason is in its tooltip) and ignored, the last valid value stays in use.',
      'Export state / Import state… (above the page) save and reload every operand as one JSON file.',
    ],
  },
  keys: {
    focus: 'Every field is reached with Tab; the focused field has a blue ring.',
    keys: [['Tab / Shift+Tab', 'move through every field in reading order: a, b, c, then A and B row by row, the equations, the triangle']],
  },
  thumbnail(c, s) {
    c.strokeStyle = '#6ea0ff';
    c.lineWidth = 3;
    arrow(c, s * 0.2, s * 0.8, s * 0.8, s * 0.55);
    c.strokeStyle = '#ffb454';
    arrow(c, s * 0.2, s * 0.8, s * 0.45, s * 0.2);
    c.strokeStyle = '#7be0a0';
    arrow(c, s * 0.2, s * 0.8, s * 0.85, s * 0.15);
  },
  load: () => import('./page.ts'),
};
