// #/vectors' step-through: how the barycentric coordinates of 1.4.3 are computed, step by
// step (the system, det, the row replacement when [A B C] is singular, Gauss–Jordan pivot by pivot,
// t = inverse · T, the check): Step, Back, Play (pausing at the end), the keys, the live region, the
// numbers against ones recomputed here by another method (Cramer's rule), the link's `bstep`.
// The same for the elimination walk of 1.4.2 (the link's `estep`).
// ICG_SHOTS=1 also writes docs/screenshots/vectors-steps.png.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';
import { hashQuery, stepPos, stepLive, expectBadStepLinks } from './helpers.ts';

const ID = 'bary-step';
const pos = (page: Page) => stepPos(page, ID);
const live = (page: Page) => stepLive(page, ID);
const body = (page: Page) => page.locator('#bary-step-body');
const P = [
  [1, 2, 0.5],
  [-1, 3, 2],
  [2, -1, 4],
  [0.9, 0.8, 2.7],
];
const TRI = `#/vectors?tri=${P.flat().join(',')}`;

const det3 = (m: number[][]) =>
  m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
  m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
  m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
/** [A B C] (A, B, C its columns), t by Cramer's rule and the inverse by cofactors: not the page's method. */
function expected(pts: number[][]) {
  const M = [0, 1, 2].map((i) => [pts[0][i], pts[1][i], pts[2][i]]);
  const d = det3(M);
  const t = [0, 1, 2].map((j) => det3(M.map((row, i) => row.map((x, k) => (k === j ? pts[3][i] : x)))) / d);
  const minor = (r: number, c: number) => {
    const m = M.filter((_, i) => i !== r).map((row) => row.filter((_, j) => j !== c));
    return m[0][0] * m[1][1] - m[0][1] * m[1][0];
  };
  const inv = [0, 1, 2].map((i) => [0, 1, 2].map((j) => ((i + j) % 2 ? -1 : 1) * (minor(j, i) / d)));
  return { M, d, t, inv };
}
const near = (shown: number, want: number) => expect(Math.abs(shown - want)).toBeLessThanOrEqual(1e-4 * Math.max(1, Math.abs(want)));
const cells = async (page: Page, fig: number) =>
  (await page.locator('#bary-step-mats figure').nth(fig).locator('td').allTextContents()).map(Number);

test('#/vectors: Step and Back walk the barycentric computation; its numbers are the system’s', async ({ page }) => {
  await page.goto(TRI);
  const e = expected(P);
  await expect(pos(page)).toHaveText('the result');
  await expect(body(page)).toBeHidden();
  await page.locator(`#${ID}-next`).click();
  await expect(pos(page)).toHaveText('step 1 of 7');
  await expect(body(page)).toHaveAttribute('data-step', 'system');
  await expect(live(page)).toContainText('Step 1 of 7, the system T = t1·A + t2·B + t3·C');
  expect(await cells(page, 0)).toEqual(e.M.flatMap((row, i) => [...row, P[3][i]])); // [A B C | T]
  const said = [await live(page).textContent()];
  await page.locator(`#${ID}-next`).click();
  await expect(body(page)).toHaveAttribute('data-step', 'det');
  const det = Number((await page.locator('#bary-step-lines li').first().textContent())!.match(/= (\S+) ≠ 0/)![1]);
  near(det, e.d);
  said.push(await live(page).textContent());
  for (const k of [1, 2, 3]) {
    await page.locator(`#${ID}-next`).click();
    await expect(body(page)).toHaveAttribute('data-step', `pivot${k}`);
    await expect(live(page)).toContainText(`Step ${k + 2} of 7, [A B C]⁻¹ by Gauss–Jordan, column ${k}`);
    await expect(page.locator('#bary-step-mats tr.hi-row td.hi-col')).toHaveCount(1); // the pivot
    said.push(await live(page).textContent());
  }
  const right = (await cells(page, 0)).filter((_, i) => i % 6 >= 3); // [I | inverse] after the last pivot
  right.forEach((x, i) => near(x, e.inv[Math.floor(i / 3)][i % 3]));
  await page.locator(`#${ID}-next`).click();
  await expect(body(page)).toHaveAttribute('data-step', 'solve');
  (await cells(page, 0)).forEach((x, i) => near(x, e.inv[Math.floor(i / 3)][i % 3]));
  const sums = await page.locator('#bary-step-lines li').allTextContents();
  sums.forEach((s, i) => near(Number(s.split(' = ').at(-1)), e.t[i]));
  said.push(await live(page).textContent());
  const before = await page.locator('canvas.triangle-view').screenshot();
  await page.locator(`#${ID}-next`).click();
  await expect(pos(page)).toHaveText('step 7 of 7');
  await expect(body(page)).toHaveAttribute('data-step', 'check');
  await expect(live(page)).toContainText('t1 + t2 + t3 = 1');
  await expect(live(page)).toContainText((await page.locator('#bary-verdict').textContent())!); // the page's verdict
  said.push(await live(page).textContent());
  expect(new Set(said).size).toBe(7);
  // the last step marks T's sub-triangles with their weights on the triangle view
  expect((await page.locator('canvas.triangle-view').screenshot()).equals(before)).toBe(false);
  await page.locator(`#${ID}-prev`).click();
  await expect(pos(page)).toHaveText('step 6 of 7');
  await expect(body(page)).toHaveAttribute('data-step', 'solve');
  await expect.poll(async () => (await page.locator('canvas.triangle-view').screenshot()).equals(before)).toBe(true);
  // a new T leaves the walk
  await page.locator('#triT0').fill('0.5');
  await page.locator('#triT0').press('Enter');
  await expect(pos(page)).toHaveText('the result');
  await expect(body(page)).toBeHidden();
});

test('#/vectors: a singular [A B C] shows the row replaced by t1 + t2 + t3 = 1', async ({ page }) => {
  await page.goto('#/vectors?tri=0,0,0,1,0,0,0,1,0,0.2,0.3,0'); // A at the origin, all in z = 0
  await page.locator(`#${ID}-next`).click();
  await page.locator(`#${ID}-next`).click();
  await expect(pos(page)).toHaveText('step 2 of 8');
  await expect(live(page)).toContainText('det [A B C] = 0: singular');
  await page.locator(`#${ID}-next`).click();
  await expect(body(page)).toHaveAttribute('data-step', 'replace');
  await expect(live(page)).toContainText('the z row gives the largest |det|, so it becomes t1 + t2 + t3 = 1');
  expect(await cells(page, 0)).toEqual([0, 1, 0, 0.2, 0, 0, 1, 0.3, 1, 1, 1, 1]);
  await expect(page.locator('#bary-step-mats tr.hi-row td')).toHaveText(['1', '1', '1', '1']);
  await page.locator(`#${ID}-next`).focus();
  await page.keyboard.press('End');
  await expect(pos(page)).toHaveText('step 8 of 8');
  await expect(live(page)).toContainText('T lies in the plane of the triangle, inside the triangle.');
  await expect(page.locator('#bary-t')).toHaveText('t1 = 0.5, t2 = 0.2, t3 = 0.3');
  // a degenerate triangle (its vertices on one line) has nothing to walk: the controls are disabled
  await page.goto('#/vectors?tri=0,0,0,1,1,1,2,2,2,1,1,1&bstep=2');
  await expect(page.locator(`#${ID}-next`)).toBeDisabled();
  await expect(pos(page)).toHaveText('the result');
  await expect(body(page)).toBeHidden();
});

test('#/vectors: the keys and Play (pausing at the last step)', async ({ page }) => {
  await page.goto(TRI);
  await page.locator(`#${ID}-next`).focus();
  await page.keyboard.press('ArrowRight');
  await expect(pos(page)).toHaveText('step 1 of 7');
  await page.keyboard.press('.');
  await page.keyboard.press('.');
  await expect(pos(page)).toHaveText('step 3 of 7');
  const third = await live(page).textContent();
  await page.keyboard.press(',');
  await expect(pos(page)).toHaveText('step 2 of 7');
  await expect(live(page)).not.toHaveText(third!);
  await page.keyboard.press('ArrowLeft');
  await expect(pos(page)).toHaveText('step 1 of 7');
  await page.keyboard.press('End');
  await expect(pos(page)).toHaveText('step 7 of 7');
  await page.keyboard.press('Home');
  await expect(pos(page)).toHaveText('step 1 of 7');
  await page.keyboard.press('Escape');
  await expect(pos(page)).toHaveText('the result');
  await expect(body(page)).toBeHidden();
  // Space plays from step 5, one step a second, and pauses at step 7
  await page.locator(`#${ID}-speed`).fill('1');
  await page.locator(`#${ID}-prev`).focus();
  await page.keyboard.press('End');
  await page.keyboard.press(',');
  await page.keyboard.press(',');
  await expect(pos(page)).toHaveText('step 5 of 7');
  await page.keyboard.press(' ');
  await expect(page.locator(`#${ID}-play`)).toHaveAttribute('aria-pressed', 'true');
  await expect(pos(page)).toHaveText('step 6 of 7');
  await expect(pos(page)).toHaveText('step 7 of 7');
  await expect(page.locator(`#${ID}-play`)).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator(`#${ID}-play`)).toHaveText('Play');
  await expect(live(page)).toContainText('Step 7 of 7');
  if (process.env.ICG_SHOTS) await page.locator('#part3').screenshot({ path: 'docs/screenshots/vectors-steps.png' });
});

test('#/vectors: the link keeps the step (bstep): it reopens there, Step and Back update it, past the end it clamps', async ({ page }) => {
  await page.goto(`${TRI}&bstep=3`);
  await expect(pos(page)).toHaveText('step 4 of 7');
  await expect(body(page)).toHaveAttribute('data-step', 'pivot2');
  await page.locator(`#${ID}-next`).click();
  await expect.poll(async () => (await hashQuery(page)).get('bstep')).toBe('4');
  await page.locator(`#${ID}-prev`).click();
  await page.locator(`#${ID}-prev`).click();
  await expect.poll(async () => (await hashQuery(page)).get('bstep')).toBe('2');
  await page.reload();
  await expect(pos(page)).toHaveText('step 3 of 7');
  // an invertible [A B C] has 7 steps: bstep=7 (the singular walk's last) clamps to 6 and the link follows
  await page.goto(`${TRI}&bstep=7`);
  await expect(pos(page)).toHaveText('step 7 of 7');
  await expect.poll(async () => (await hashQuery(page)).get('bstep')).toBe('6');
  await page.locator(`#${ID}-all`).click();
  await expect.poll(async () => (await hashQuery(page)).get('bstep')).toBe('-1');
  await page.evaluate((u) => (location.hash = `${u}&bstep=1`), TRI);
  await expect(body(page)).toHaveAttribute('data-step', 'det');
});

test('#/vectors: a bad bstep in the link is named in a notice and ignored', async ({ page }) => {
  await expectBadStepLinks(
    page,
    (bad) => `${TRI}&bstep=${bad}`,
    [
      ['8', 'bstep: 8 is above 7; using the default'],
      ['det', 'bstep: "det" is not a number; using the default'],
      ['1.5', 'bstep'],
    ],
    async () => {
      await expect(pos(page)).toHaveText('the result');
      await expect(body(page)).toBeHidden();
    },
  );
});

const EQ = [1, 1, 1, 6, -1, -2, 1, -2, 2, 1, 3, 13];
test('#/vectors 1.4.2: the elimination walk, column by column, ends on the page’s solution; the keys; Play', async ({ page }) => {
  await page.goto('#/vectors');
  const S = 'solve-step';
  await expect(stepPos(page, S)).toHaveText('the result');
  await page.locator(`#${S}-next`).click();
  await expect(stepPos(page, S)).toHaveText('step 1 of 5');
  expect(await page.locator(`#${S}-mats td`).allTextContents()).toEqual(EQ.map(String));
  await page.locator(`#${S}-next`).focus();
  for (const k of [1, 2, 3]) {
    await page.keyboard.press('.');
    await expect(page.locator(`#${S}-body`)).toHaveAttribute('data-step', `col${k}`);
    await expect(stepLive(page, S)).toContainText(`Step ${k + 1} of 5, column ${k}`);
    await expect(page.locator(`#${S}-mats tr.hi-row td.hi-col`)).toHaveCount(1);
  }
  await page.keyboard.press('ArrowRight');
  await expect(stepPos(page, S)).toHaveText('step 5 of 5');
  // x, y, z against Cramer's rule on the inputs
  const M = [0, 1, 2].map((i) => EQ.slice(4 * i, 4 * i + 3));
  const d = det3(M);
  const lines = await page.locator(`#${S}-lines li`).allTextContents();
  for (const [j, name] of ['x', 'y', 'z'].entries()) {
    const line = lines.find((l) => l.startsWith(`${name} = `))!;
    near(Number(line.split(' = ').at(-1)), det3(M.map((row, i) => row.map((x, k) => (k === j ? EQ[4 * i + 3] : x)))) / d);
  }
  await expect(stepLive(page, S)).toContainText((await page.locator('#solve-result').textContent())!);
  await page.keyboard.press('Home');
  await expect(stepPos(page, S)).toHaveText('step 1 of 5');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press(',');
  await expect(stepPos(page, S)).toHaveText('step 1 of 5');
  await page.keyboard.press('End');
  await page.keyboard.press('Escape');
  await expect(stepPos(page, S)).toHaveText('the result');
  await expect(page.locator(`#${S}-body`)).toBeHidden();
  await page.locator(`#${S}-speed`).fill('2');
  await page.locator(`#${S}-play`).focus();
  await page.keyboard.press(' ');
  await expect(page.locator(`#${S}-play`)).toHaveAttribute('aria-pressed', 'true');
  await expect(stepPos(page, S)).toHaveText('step 5 of 5');
  await expect(page.locator(`#${S}-play`)).toHaveAttribute('aria-pressed', 'false');
  // the barycentric walk is not moved by this one
  await expect(pos(page)).toHaveText('the result');
});

test('#/vectors 1.4.2: a singular system skips the column without a pivot; the link keeps estep; a bad estep gives a notice', async ({
  page,
}) => {
  await page.goto('#/vectors?eq=1,1,1,6,2,2,2,1,1,2,3,4&estep=4');
  const S = 'solve-step';
  await expect(stepPos(page, S)).toHaveText('step 5 of 5');
  await expect(stepLive(page, S)).toContainText('The system is singular and inconsistent: it has no solution.');
  await page.locator(`#${S}-prev`).click(); // column 3 (z): its row 3 has 0 there after columns 1 and 2
  await expect(stepLive(page, S)).toContainText('Step 4 of 5, column 3 (z): no usable pivot');
  await expect.poll(async () => (await hashQuery(page)).get('estep')).toBe('3');
  await page.locator(`#${S}-prev`).click();
  await expect.poll(async () => (await hashQuery(page)).get('estep')).toBe('2');
  await page.reload();
  await expect(stepPos(page, S)).toHaveText('step 3 of 5');
  await expectBadStepLinks(
    page,
    (bad) => `#/vectors?estep=${bad}`,
    [
      ['5', 'estep: 5 is above 4; using the default'],
      ['x', 'estep: "x" is not a number; using the default'],
    ],
    async () => {
      await expect(stepPos(page, S)).toHaveText('the result');
      await expect(page.locator(`#${S}-body`)).toBeHidden();
    },
  );
});
