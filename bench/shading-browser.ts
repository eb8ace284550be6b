// Browser benchmark for lab 7: `npx tsx bench/shading-browser.ts`. In the system Chromium
// (Playwright, SwiftShader WebGL):
//   1. bench/browser.html?bench=shading: Gouraud and Phong frame times at 1024×768 for the bunny and
//      the bunny subdivided twice, ours and WebGL's;
//   2. the #/shading page itself: frames per second while the eye is orbited by a continuous
//      mouse drag over the bunny (ours every frame; the WebGL comparison and difference once the
//      pointer rests), and the difference share against WebGL for every bundled body and mode.
// It measures and prints; it never fails on time.
import { spawn, execFileSync, type ChildProcess } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type Page } from '@playwright/test';
import { chromiumPath, chromiumArgs } from '../scripts/chromium.js';
import { serveBenchPage, runBenchPage } from './browser-page.ts';

const server = await serveBenchPage(process.env.ICG_BENCH_OUT ?? '/tmp/icg-shading-browser-bench');

// the app, for the page measurements
const appOut = mkdtempSync(join(tmpdir(), 'icg-shading-app-'));
const port = Number(process.env.BENCH_PORT ?? 4362);
execFileSync('npx', ['vite', 'build', '--outDir', appOut, '--emptyOutDir', '--logLevel', 'warn'], { stdio: 'inherit' });
const preview: ChildProcess = spawn(
  'npx',
  ['vite', 'preview', '--bypass-lock', '--outDir', appOut, '--port', String(port), '--strictPort', '--host', '127.0.0.1'],
  { stdio: 'ignore', detached: true },
);
const app = `http://127.0.0.1:${port}/`;
for (let i = 0; i < 100; i++) {
  try {
    if ((await fetch(app)).ok) break;
  } catch {
    /* not up yet */
  }
  await new Promise((r) => setTimeout(r, 200));
}

const data = async (page: Page, key: string) => Number((await page.locator('#shading-stats').getAttribute(`data-${key}`)) ?? 0);

const browser = await chromium.launch({ executablePath: chromiumPath() ?? undefined, args: chromiumArgs });
try {
  console.log(`## shading (Chromium ${browser.version()})`);
  {
    const page = await browser.newPage();
    for (const l of await runBenchPage(page, server.url, 'shading')) console.log(l);
    await page.close();
  }
  {
    // the reference: how often this browser runs requestAnimationFrame with nothing to do
    const page = await browser.newPage();
    await page.goto(app);
    const fps = (await page.evaluate(
      `new Promise((done) => { let k = 0, t0 = 0; const step = (now) => { if (k === 0) t0 = now; if (k++ === 180) return done(180000 / (now - t0)); requestAnimationFrame(step); }; requestAnimationFrame(step); })`,
    )) as number;
    console.log(`empty requestAnimationFrame loop: ${fps.toFixed(1)} fps (the browser's own cap here)`);
    await page.close();
  }
  for (const [size, mode] of [
    [400, 'gouraud'],
    [512, 'gouraud'],
    [512, 'phong'],
  ] as const) {
    const page = await browser.newPage({ viewport: { width: 1700, height: 1000 } });
    await page.goto(`${app}#/shading?body=bunny&mode=${mode}&size=${size}`);
    await page.waitForFunction(() => Number(document.querySelector<HTMLElement>('#shading-stats')?.dataset.compared ?? 0) > 0, null, {
      timeout: 30_000,
    });
    const box = (await page.locator('#shading-ours').boundingBox())!;
    await page.mouse.move(box.x + 40, box.y + size - 40);
    await page.mouse.down(); // a real press: the page captures the mouse pointer (id 1)
    // then one pointermove per animation frame for 3 s, dispatched in the page (Playwright's own
    // mouse moves are round trips, too slow to find the page's limit); a string, not a function,
    // so that tsx adds no helpers the page does not have
    const r = (await page.evaluate(`new Promise((done) => {
      const c = document.querySelector('#shading-ours'), st = document.querySelector('#shading-stats');
      const b = c.getBoundingClientRect();
      const f0 = Number(st.dataset.frames);
      let k = 0, t0 = 0;
      const step = (now) => {
        if (k === 0) t0 = now;
        if (now - t0 > 3000) return done({ frames: Number(st.dataset.frames) - f0, ms: now - t0, ticks: k });
        k++;
        c.dispatchEvent(new PointerEvent('pointermove', { pointerId: 1, pointerType: 'mouse', isPrimary: true, buttons: 1, clientX: b.left + 40 + (k % 200), clientY: b.top + ${size} - 40 - ((k >> 1) % 100), bubbles: true }));
        requestAnimationFrame(step);
      };
      requestAnimationFrame(step);
    })`)) as { frames: number; ms: number; ticks: number };
    const ms = await data(page, 'ms');
    await page.mouse.up();
    const own = (await page.locator('#stat-ms').textContent()) ?? '';
    console.log(
      `page #/shading bunny ${mode} ${size}×${size}, orbiting by drag: ${((r.frames / r.ms) * 1000).toFixed(1)} frames/s rendered (${r.ticks} animation frames in ${(r.ms / 1000).toFixed(1)} s, one pointer move each); whole frame ${ms} ms (running mean), our render alone ${own}`,
    );
    await page.close();
  }
  {
    const page = await browser.newPage({ viewport: { width: 1700, height: 1000 } });
    const rows: string[] = [];
    for (const body of ['cube', 'tetrahedron', 'icosphere', 'torus', 'bunny']) {
      await page.goto('about:blank');
      await page.goto(`${app}#/shading?body=${body}&mode=wire&size=512`);
      const cells: string[] = [];
      for (const mode of ['wire', 'flat', 'gouraud', 'phong']) {
        const n = await data(page, 'compared');
        if (mode !== 'wire') await page.locator('#shading-mode').selectOption(mode);
        await page.waitForFunction(
          (m) => Number(document.querySelector<HTMLElement>('#shading-stats')?.dataset.compared ?? 0) > m,
          mode === 'wire' ? 0 : n,
          { timeout: 30_000 },
        );
        const share = Number(await page.locator('#diff-share').getAttribute('data-share'));
        cells.push(`${mode} ${(100 * share).toFixed(3)} %`);
      }
      rows.push(`${body.padEnd(12)} ${cells.join('   ')}`);
    }
    console.log('difference share against WebGL at 512×512 (pixels differing by more than 2/255):');
    for (const r of rows) console.log(`  ${r}`);
    await page.close();
  }
} finally {
  await browser.close();
  server.close();
  if (preview.pid) process.kill(-preview.pid);
}
