// Judging a pixel answer of "Your code" (labs 2 and 3): the page judges on its own thread, so one
// judge call is one task. A 300,000-pixel answer, right and wrong, for fillPolygon and line, and the
// page's picture of ours against theirs (diffPixels) for the same pixels.
import { bench } from './harness.ts';
import { specByName } from '../src/check/index.ts';
import { judgeOutcome } from '../src/check/runner.ts';
import type { CheckSpec, Json, Outcome } from '../src/check/types.ts';
import { diffPixels } from '../src/app/your-code/compare.ts';

const spec = (name: string) => specByName(name) as CheckSpec;
const fill = spec('fillPolygon'),
  line = spec('line');

// a right fill of a large polygon (about 300,000 pixels), as the student's setPixel calls
const big: Json[] = [
  [
    [0, 0],
    [0, 550],
    [560, 550],
    [560, 0],
  ],
];
const right = fill.expected(big as never) as [number, number][];
const rightOutcome: Outcome = { kind: 'pixels', pixels: right };
// a wrong one: the same pixels for a small triangle
const small: Json[] = [
  [
    [0, 0],
    [6, 0],
    [0, 6],
  ],
];
// a line answered by 300,000 pixels
const lineCase: Json[] = [0, 0, 200, 100];

console.log(`fillPolygon answer of ${right.length} pixels`);
bench('fillPolygon, a right 300k-pixel answer', () => judgeOutcome(fill, big as never, rightOutcome), { minRuns: 5 });
bench('fillPolygon, 300k pixels for a small triangle', () => judgeOutcome(fill, small as never, rightOutcome), { minRuns: 5 });
bench('line, 300k pixels for line(0, 0, 200, 100)', () => judgeOutcome(line, lineCase as never, rightOutcome), { minRuns: 5 });
bench('the page\u2019s picture: diffPixels of 300k against 300k', () => diffPixels(right, right), { minRuns: 5 });
