// "Your code" on #/polygon (fillPolygon), #/projection (viewMatrix) and #/fractals (escape): a
// right solution passes the check, one short by one (a pixel, the T5 term, an iteration) fails
// with its shrunk case (which "Show this case" puts on the page), an endless loop is stopped while
// the page still answers, and a solution that throws shows its own message and line.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { check, openYourCode, putCode, run } from './your-code-helpers.ts';

// Tall enough that the panel below each page is in view.
test.use({ viewport: { width: 1280, height: 1400 } });

/** The check's cases (CHECK_CASES of src/app/your-code/panel.ts). */
const CASES = 300;

const FILL_RIGHT = `function fillPolygon(points, setPixel) {
  // 3.2: clockwise order (a negative signed area in y-up coordinates)
  let s = 0;
  for (let i = 0; i < points.length; i++) {
    const [x0, y0] = points[i], [x1, y1] = points[(i + 1) % points.length];
    s += x0 * y1 - x1 * y0;
  }
  const v = s > 0 ? [...points].reverse() : points;
  const n = v.length;
  const xs = v.map((p) => p[0]), ys = v.map((p) => p[1]);
  const xmin = Math.min(...xs), xmax = Math.max(...xs), ymin = Math.min(...ys), ymax = Math.max(...ys);
  const E = v.map((p, i) => {
    const q = v[(i + 1) % n];
    return { a: p[1] - q[1], b: q[0] - p[0], c: p[0] * q[1] - q[0] * p[1], left: p[1] < q[1] }; // 3.1
  });
  for (let y = Math.ceil(ymin); y <= Math.ceil(ymax) - 1; y++) {
    let L = xmin, D = xmax;
    for (const e of E) {
      if (e.a === 0) continue;
      const x = (-e.b * y - e.c) / e.a;
      if (e.left) { if (x > L) L = x; } else if (x < D) D = x;
    }
    for (let x = Math.ceil(L); x <= Math.ceil(D) - 1; x++) setPixel(x, y);
  }
}
`;
/** One pixel short: the last pixel of every run is left out. */
const FILL_SHORT = FILL_RIGHT.replace('x <= Math.ceil(D) - 1', 'x < Math.ceil(D) - 1');

const VIEW_RIGHT = `function viewMatrix(eye, gaze) {
  const [xo, yo, zo] = eye;
  const xg1 = gaze[0] - xo, yg1 = gaze[1] - yo, zg1 = gaze[2] - zo;
  const r1 = Math.hypot(xg1, yg1);
  const sa = r1 === 0 ? 0 : yg1 / r1, ca = r1 === 0 ? 1 : xg1 / r1; // 5.3, alpha = 0 straight above
  const r2 = Math.hypot(r1, zg1);
  const sb = r1 / r2, cb = zg1 / r2; // 5.4
  const mul = (A, B) => A.map((row) => B[0].map((_, j) => row.reduce((s, v, k) => s + v * B[k][j], 0)));
  const T1 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-xo, -yo, -zo, 1]];
  const T2 = [[ca, -sa, 0, 0], [sa, ca, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  const T3 = [[cb, 0, sb, 0], [0, 1, 0, 0], [-sb, 0, cb, 0], [0, 0, 0, 1]];
  const T4 = [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  const T5 = [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  return mul(mul(mul(mul(T1, T2), T3), T4), T5);
}
`;
/** The missing term: T5 (5.5) left out, x keeps its sign. */
const VIEW_NO_T5 = VIEW_RIGHT.replace('mul(mul(mul(mul(T1, T2), T3), T4), T5)', 'mul(mul(mul(T1, T2), T3), T4)');

const ESCAPE_RIGHT = `function escape(cRe, cIm, z0Re, z0Im, eps, m) {
  let k = -1, zr = z0Re, zi = z0Im, r;
  do {
    k = k + 1;
    const t = zr * zr - zi * zi + cRe;
    zi = 2 * zr * zi + cIm;
    zr = t;
    r = Math.sqrt(zr * zr + zi * zi);
  } while (r < eps && k < m);
  return k;
}
`;
/** Off by one iteration: it stops at m − 1. */
const ESCAPE_SHORT = ESCAPE_RIGHT.replace('k < m)', 'k < m - 1)');

const endless = (signature: string) => `function ${signature} {\n  while (true) {}\n}\n`;
const throwing = (signature: string) => `function ${signature} {\n  throw new Error('my own message');\n}\n`;

/** Opens the page's "Your code" panel (on `fn` when the page has several functions) and puts `code` in the editor. */
async function openWith(page: Page, route: string, code: string, fn?: string): Promise<void> {
  await page.goto(`/#/${route}`);
  await openYourCode(page, fn);
  await putCode(page, code);
}
const verdict = (page: Page) => page.getByTestId('yc-verdict');
/** A parameter of the page's link. */
const param = (page: Page, key: string) => new URLSearchParams(new URL(page.url()).hash.split('?')[1] ?? '').get(key);

/** The four behaviours on one function: right, short by one, endless, throwing. */
interface Lab {
  route: string;
  fn?: string;
  signature: string;
  right: string;
  short: string;
  /** The shrunk case the short solution fails on, as the verdict writes it (the call), and a word of its why. */
  shrunk: RegExp;
  why: RegExp;
  /** The case's arguments (the JSON inside the call) are small: shrunk, not the first failing case met. */
  small: (args: unknown[]) => void;
  /** After "Show this case": the page's link shows the case. */
  shown: (page: Page, args: unknown[]) => Promise<void>;
  /** After the endless loop: a field of the page still takes a value, and the link follows. */
  answers: (page: Page) => Promise<void>;
}

const LABS: Lab[] = [
  {
    route: 'polygon',
    fn: 'fillPolygon',
    signature: 'fillPolygon(points, setPixel)',
    right: FILL_RIGHT,
    short: FILL_SHORT,
    shrunk: /^fillPolygon\((.*), setPixel\)$/,
    why: /missing/,
    small: ([pts]) => {
      expect(pts).toHaveLength(3); // a triangle, the smallest polygon
      expect((pts as number[][]).flat().every((c) => Math.abs(c) <= 3)).toBe(true);
    },
    shown: async (page, [pts]) => {
      await expect.poll(() => param(page, 'pts')).toBe((pts as number[][]).flat().join(','));
    },
    answers: async (page) => {
      await page.locator('#poly-tx').fill('123');
      await page.locator('#poly-tx').press('Enter');
      await expect.poll(() => param(page, 'tx')).toBe('123');
    },
  },
  {
    route: 'projection',
    signature: 'viewMatrix(eye, gaze)',
    right: VIEW_RIGHT,
    short: VIEW_NO_T5,
    shrunk: /^viewMatrix\((.*)\)$/,
    why: /T5/,
    small: (args) => expect((args as number[][]).flat().every((c) => Number.isInteger(c) && Math.abs(c) <= 1)).toBe(true),
    shown: async (page, [eye, gaze]) => {
      await expect.poll(() => [param(page, 'eye'), param(page, 'gaze')]).toEqual([String(eye), String(gaze)]);
      await expect(page.locator('#eyez')).toHaveValue(String((eye as number[])[2]));
    },
    answers: async (page) => {
      await page.locator('#eyex').fill('7');
      await page.locator('#eyex').press('Enter');
      await expect.poll(() => param(page, 'eye')?.split(',')[0]).toBe('7');
    },
  },
  {
    route: 'fractals',
    signature: 'escape(cRe, cIm, z0Re, z0Im, eps, m)',
    right: ESCAPE_RIGHT,
    short: ESCAPE_SHORT,
    shrunk: /^escape\((.*)\)$/,
    why: /one less than ours/,
    small: ([cRe, cIm, z0Re, z0Im, , m]) => {
      expect([cRe, cIm, z0Re, z0Im]).toEqual([0, 0, 0, 0]); // a point of the set: the short loop is one short on every such point
      expect(m).toBe(1);
    },
    shown: async (page, [cRe, cIm, , , eps, m]) => {
      // c at the Mandelbrot view's centre, with the case's eps and m
      await expect
        .poll(() => [param(page, 'c'), param(page, 'meps'), param(page, 'mm')])
        .toEqual([`${cRe},${cIm}`, String(eps), String(m)]);
      const [u, v] = [param(page, 'mu')!.split(',').map(Number), param(page, 'mv')!.split(',').map(Number)];
      expect((u[0] + u[1]) / 2).toBeCloseTo(cRe as number, 12);
      expect((v[0] + v[1]) / 2).toBeCloseTo(cIm as number, 12);
    },
    answers: async (page) => {
      await page.locator('#m-m').fill('20');
      await page.locator('#m-m').press('Enter');
      await expect.poll(() => param(page, 'mm')).toBe('20');
    },
  },
];

for (const lab of LABS) {
  test.describe(`#/${lab.route}: ${lab.signature}`, () => {
    test('a right solution passes every case, and Run draws it the same as ours', async ({ page }) => {
      await openWith(page, lab.route, lab.right, lab.fn);
      await check(page);
      await expect(verdict(page)).toHaveText(`${CASES} of ${CASES} cases passed.`);
      await run(page);
      await expect(page.getByTestId('yc-run')).toContainText('the same as ours');
    });

    test('a solution short by one fails with the shrunk case, which Show this case puts on the page', async ({ page }) => {
      await openWith(page, lab.route, lab.short, lab.fn);
      await check(page);
      await expect(verdict(page)).toHaveText(new RegExp(`^\\d+ of ${CASES} cases passed; \\d+ failed\\.$`));
      await expect(page.getByTestId('yc-case')).toHaveText(lab.shrunk);
      const call = (await page.getByTestId('yc-case').textContent())!;
      const args = JSON.parse(`[${lab.shrunk.exec(call)![1]}]`) as unknown[];
      lab.small(args);
      await expect(page.getByTestId('yc-why')).toHaveText(lab.why);
      await page.locator('[data-action="show-case"]').click();
      await lab.shown(page, args);
      // Run on the case now on the page fails the same way
      await run(page);
      await expect(page.getByTestId('yc-run')).toHaveText(lab.why);
    });

    test('an endless loop is stopped, said, and the page still answers', async ({ page }) => {
      await openWith(page, lab.route, endless(lab.signature), lab.fn);
      await check(page);
      await expect(verdict(page)).toContainText('Out of time');
      await expect(page.getByTestId('yc-problem')).toContainText('ran out of time');
      await expect(page.locator('[data-action="yc-check"]')).toBeEnabled();
      await lab.answers(page);
      // and the next run is a fresh one: a right solution passes
      await putCode(page, lab.right);
      await run(page);
      await expect(page.getByTestId('yc-run')).toContainText('the same as ours');
    });

    test('a solution that throws shows its own message and line', async ({ page }) => {
      await openWith(page, lab.route, throwing(lab.signature), lab.fn);
      await run(page);
      await expect(page.getByTestId('yc-problem')).toHaveText('Your code threw: Error: my own message (line 2)');
      await check(page);
      await expect(page.getByTestId('yc-why')).toHaveText('threw Error: my own message (line 2)');
    });
  });
}

test('#/projection: the pasted console output of a program is read as T and compared with ours', async ({ page }) => {
  await page.goto('/#/projection?eye=1,1,3&gaze=0,0,0');
  await openYourCode(page);
  // what a C++ program prints: T1 … T5 first, then T, row by row
  const T = new Function(`${VIEW_RIGHT}; return viewMatrix;`)()([1, 1, 3], [0, 0, 0]) as number[][];
  const print = (name: string, M: number[][]) => `${name} =\n${M.map((r) => r.map((x) => x.toFixed(12)).join('  ')).join('\n')}\n`;
  const identity = [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => (i === j ? 1 : 0)));
  await page.locator('details.yc-paste summary').click();
  await page.getByTestId('yc-paste').fill(print('T1', identity) + print('T', T));
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('the same as ours');
  // printed the usual way, six decimals (printf("%f"), Python "%.6f"): within the precision printed, and said so
  await expect(page.locator('details.yc-paste')).toContainText('within the precision it was printed with');
  const six = (name: string, M: number[][]) => `${name} =\n${M.map((r) => r.map((x) => x.toFixed(6)).join('  ')).join('\n')}\n`;
  await page.getByTestId('yc-paste').fill(six('T', T));
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('the same as ours');
  await expect(page.locator('.yc-out .yc-counts')).toHaveText('All 16 entries agree');
  // a program without T5: the first column has the wrong sign
  await page.getByTestId('yc-paste').fill(
    print(
      'T',
      T.map((r) => [-r[0], ...r.slice(1)]),
    ),
  );
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('T5');
  // too few numbers: said, nothing compared
  await page.getByTestId('yc-paste').fill('T = 1 2 3');
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.locator('.yc-paste .yc-problem')).toHaveText(/Found 3 numbers/);
});

test('#/polygon: pasted pixels "x y" are compared with our fill of the page’s polygon', async ({ page }) => {
  await page.goto('/#/polygon?pts=0,0,0,4,4,4,4,0');
  await openYourCode(page, 'fillPolygon');
  await page.locator('details.yc-paste summary').click();
  const square = [0, 1, 2, 3].flatMap((y) => [0, 1, 2, 3].map((x) => `${x} ${y}`));
  await page.getByTestId('yc-paste').fill(square.join('\n'));
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('the same as ours');
  await page.getByTestId('yc-paste').fill(square.slice(0, -1).join('\n'));
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('missing');
});

test('#/vectors: the console output "[x y z] = [1 2 3]" is read as the solution, and words for no solution as null', async ({ page }) => {
  await page.goto('/#/vectors?eq=1,1,1,6,-1,-2,1,-2,2,1,3,13');
  await openYourCode(page, 'solve');
  await page.locator('details.yc-paste summary').click();
  await page.getByTestId('yc-paste').fill('Enter the equations: 1 1 1 6 -1 -2 1 -2 2 1 3 13\n[x y z] = [1 2 3]\n');
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('the same as ours');
  await page.getByTestId('yc-paste').fill('The system has no solution.');
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).not.toContainText('the same as ours');
  await expect(page.getByTestId('yc-run')).toContainText('null');
});

test('#/bezier: a pasted curve "x y z" a line is compared point by point at the page’s step; Run calls bezier inside (0, 1)', async ({
  page,
}) => {
  // a quadratic curve at step 0.5: the points for t = 0, 0.5, 1
  await page.goto('/#/bezier?pts=0,0,0;2,4,0;4,0,2&t=0&step=0.5');
  await openYourCode(page);
  await page.locator('details.yc-paste summary').click();
  const r = [
    [0, 0, 0],
    [2, 4, 0],
    [4, 0, 2],
  ];
  const mid = [0, 1, 2].map((i) => 0.25 * r[0][i] + 0.5 * r[1][i] + 0.25 * r[2][i]); // (5): b = (1/4, 1/2, 1/4)
  await page.getByTestId('yc-paste').fill(`0 0 0\n${mid.join(' ')}\n4 0 2\n`);
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('the same as ours');
  // without the binomial coefficient of (5): b = (1/4, 1/4, 1/4) at t = 0.5; right at t = 0 and 1
  const wrong = [0, 1, 2].map((i) => 0.25 * (r[0][i] + r[1][i] + r[2][i]));
  await page
    .getByTestId('yc-paste')
    .fill(`0.000000 0.000000 0.000000\n${wrong.map((x) => x.toFixed(6)).join(' ')}\n4.000000 0.000000 2.000000\n`);
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('the point for t = 0.5 (line 2)');
  // one point is not the curve
  await page.getByTestId('yc-paste').fill(`${mid.join(' ')}\n`);
  await page.locator('[data-action="yc-compare"]').click();
  await expect(page.getByTestId('yc-run')).toContainText('1 point printed, expected the 3');
  // Run: the page's t is 0, where the curve is its first control point; Run calls bezier at 0.3, and the starter fails
  await page.locator('button[data-action="yc-run"]').click();
  await expect(page.getByTestId('yc-run')).toHaveText(/^Your result for bezier\(.*, 0\.3\): x is 0, expected/);
});

test('#/fractals: a returned { timeout: 1 } is a wrong answer, not a time-out', async ({ page }) => {
  await page.goto('/#/fractals');
  await openYourCode(page);
  await putCode(page, 'function escape() {\n  return { timeout: 1 };\n}\n');
  await expect(run(page)).resolves.toContain('returned an object, expected a number');
  await expect(page.locator('.yc-out')).not.toContainText('ran out of time');
  await expect(page.locator('.yc-out table')).toContainText('timeout');
});
