import { bench } from './harness.ts';
import * as mat from '../src/math/mat.ts';
import { solveThreeEquations } from '../src/math/solve.ts';
import { mat4 as glm4 } from 'gl-matrix';

const a = mat.fromRows([
  [1, 2, 3, 4],
  [0, 1, 2, 3],
  [5, 0, 1, 2],
  [1, 1, 0, 1],
]);
const out = mat.create(4);
bench(
  'mat4 multiply (ours, Float64)',
  () => {
    for (let i = 0; i < 1000; i++) mat.multiply(out, a, a);
  },
  { units: 1000, unitName: 'products' },
);
const g = glm4.fromValues(1, 2, 3, 4, 0, 1, 2, 3, 5, 0, 1, 2, 1, 1, 0, 1),
  go = glm4.create();
bench(
  'mat4 multiply (gl-matrix, Float32)',
  () => {
    for (let i = 0; i < 1000; i++) glm4.multiply(go, g, g);
  },
  { units: 1000, unitName: 'products' },
);
bench(
  'mat4 invert (ours)',
  () => {
    for (let i = 0; i < 1000; i++) mat.invert(out, a);
  },
  { units: 1000, unitName: 'inverses' },
);
bench(
  'solve 3x3 (assignment 1.4.2)',
  () => {
    for (let i = 0; i < 1000; i++) solveThreeEquations([1, 1, 1, 6, -1, -2, 1, -2, 2, 1, 3, 13]);
  },
  { units: 1000, unitName: 'systems' },
);
