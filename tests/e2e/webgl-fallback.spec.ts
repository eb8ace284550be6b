// Without WebGL2, or with a shader the driver refuses, every page with a WebGL comparison says
// so in the page and keeps drawing its own view: renderers are created as a value or an error
// (src/gl/program.ts createRenderer), so nothing throws and nothing reaches the console.
import { test, expect } from './fixtures.ts';
import type { Page } from '@playwright/test';

const PAGES: [string, string][] = [
  ['#/line', '#line-canvas'],
  ['#/polygon', '#poly-canvas'],
  ['#/projection', '#proj-canvas'],
  ['#/shading', '#shading-ours'],
];

/** No WebGL2: getContext('webgl2') answers null, as in a browser without it. */
const noWebGl2 = (page: Page) =>
  page.addInitScript(() => {
    const get = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      return type === 'webgl2' ? null : (get as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof get;
  });

/** A driver that refuses every shader, with the log "forced failure". */
const shadersFail = (page: Page) =>
  page.addInitScript(() => {
    const P = WebGL2RenderingContext.prototype;
    const param = P.getShaderParameter;
    P.getShaderParameter = function (this: WebGL2RenderingContext, s: WebGLShader, pname: number) {
      return pname === this.COMPILE_STATUS ? false : param.call(this, s, pname);
    };
    P.getShaderInfoLog = () => 'forced failure';
  });

for (const [route, ours] of PAGES) {
  test(`${route} without WebGL2: the page says so and draws its own view`, async ({ page }) => {
    await noWebGl2(page);
    await page.goto(route);
    await expect(page.locator(ours)).toBeVisible();
    await expect(page.getByText('WebGL2 is not available in this browser').first()).toBeVisible();
    await expect(page.locator('canvas.gl')).toHaveCount(0);
  });

  test(`${route} with a shader that does not compile: the compiler's message is shown, no throw`, async ({ page }) => {
    await shadersFail(page);
    await page.goto(route);
    await expect(page.locator(ours)).toBeVisible();
    await expect(page.getByText('The WebGL comparison is off: shader does not compile: forced failure').first()).toBeVisible();
    await expect(page.locator('canvas.gl')).toHaveCount(0);
  });
}

test('#/fractals with a shader that does not compile: the comparison says why, the views are drawn', async ({ page }) => {
  await shadersFail(page);
  await page.goto('#/fractals');
  await expect(page.locator('#gl-compare')).toContainText('The WebGL comparison is off: shader does not compile: forced failure', {
    timeout: 30_000,
  });
});
