// Lab 6 in the browser: frames per second of the camera flight for the cube and the bunny, over a
// fixed number of animation frames, in headless Chromium (the system one, SwiftShader).
//   npx tsx bench/bezier-fps.ts [--frames 600] [--url http://127.0.0.1:4173/]
// Without --url it builds the app into a temporary directory and serves it with vite preview.
// It measures and prints; it never fails on time. The page counts the frames it rendered
// (data-frames on #camera-view) and keeps the mean render time of the last 60 (data-ms).
import { spawn, execFileSync, type ChildProcess } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { chromiumPath, chromiumArgs } from '../scripts/chromium.js';

const arg = (name: string) => {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : undefined;
};
const FRAMES = Number(arg('frames') ?? 600);
let url = arg('url');
let server: ChildProcess | null = null;

if (!url) {
  const out = mkdtempSync(join(tmpdir(), 'icg-bezier-fps-'));
  const port = Number(process.env.BENCH_PORT ?? 4359);
  execFileSync('npx', ['vite', 'build', '--outDir', out, '--emptyOutDir', '--logLevel', 'warn'], { stdio: 'inherit' });
  server = spawn(
    'npx',
    ['vite', 'preview', '--bypass-lock', '--outDir', out, '--port', String(port), '--strictPort', '--host', '127.0.0.1'],
    { stdio: 'ignore', detached: true },
  );
  url = `http://127.0.0.1:${port}/`;
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(url)).ok) break;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 200));
  }
}

const browser = await chromium.launch({ executablePath: chromiumPath() ?? undefined, args: chromiumArgs });
try {
  {
    // The reference: how often this browser runs requestAnimationFrame with nothing to do.
    const page = await browser.newPage();
    await page.goto(`${url}`);
    // A string, not a function: tsx would wrap a function in helpers the page does not have.
    const fps = (await page.evaluate(`new Promise((done) => {
      let k = 0, t0 = 0;
      const step = (now) => {
        if (k === 0) t0 = now;
        if (k++ === ${FRAMES}) return done((${FRAMES} / (now - t0)) * 1000);
        requestAnimationFrame(step);
      };
      requestAnimationFrame(step);
    })`)) as number;
    console.log(`empty requestAnimationFrame loop: ${fps.toFixed(1)} fps (the browser's own cap here)`);
    await page.close();
  }
  for (const body of ['cube', 'bunny']) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    await page.goto(`${url}#/bezier?body=${body}&play=1&speed=0.05`);
    const frames = () => page.locator('#camera-view').evaluate((c) => Number((c as HTMLElement).dataset.frames ?? 0));
    await page.waitForFunction(() => Number(document.querySelector<HTMLElement>('#camera-view')?.dataset.frames ?? 0) >= 30, null, {
      timeout: 30_000,
    });
    const f0 = await frames();
    const t0 = await page.evaluate(() => performance.now());
    await page.waitForFunction((n) => Number(document.querySelector<HTMLElement>('#camera-view')?.dataset.frames ?? 0) >= n, f0 + FRAMES, {
      timeout: 120_000,
      polling: 250,
    });
    const t1 = await page.evaluate(() => performance.now());
    const f1 = await frames();
    const ms = await page.locator('#camera-view').getAttribute('data-ms');
    const tick = await page.locator('#camera-view').getAttribute('data-tick-ms');
    const status = await page.locator('#camera-status').textContent();
    const fps = ((f1 - f0) / (t1 - t0)) * 1000;
    const faces = /of (\d+)/.exec(status ?? '')?.[1] ?? '?';
    console.log(
      `flight ${body.padEnd(6)} (${faces} faces): ${fps.toFixed(1)} fps over ${f1 - f0} frames; camera render ${ms} ms, whole frame ${tick} ms (means of the last 60) → ${(1000 / Number(tick)).toFixed(0)} frames/s possible`,
    );
    await page.close();
  }
} finally {
  await browser.close();
  if (server?.pid) process.kill(-server.pid);
}
