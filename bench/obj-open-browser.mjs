// Opening a course-sized model on the 3D pages: the longest main-thread task from choosing the file
// until the body is shown and drawn, as the page sees it (PerformanceObserver 'longtask', wall
// time) and as Chrome's trace counts its CPU time on the page's thread (the trace's RunTask tdur:
// on a machine shared with other work the wall time of a task is mostly waiting for a core). The course's bull.obj is
// 455 kB and not in the repo; a closed, bumpy torus of the same size stands in for it (6 900
// vertices, 13 800 triangles, six decimals as the course's files), given to the page's file
// input as a user's pick (the File is made in the page beforehand, outside the measurement). Each page is measured RUNS times (fresh page each time).
// Run against a served build:  npx vite build --outDir /tmp/d && npx vite preview --outDir /tmp/d --port 4391 &
//   ICG_URL=http://127.0.0.1:4391/ node bench/obj-open-browser.mjs
import { chromium } from '@playwright/test';
import { readFileSync, rmSync } from 'node:fs';

const RUNS = Number(process.env.RUNS ?? 3);
const base = process.env.ICG_URL ?? 'http://127.0.0.1:4391/';

/** A closed torus of nu × nv vertices with bumps, as OBJ text (about 66 bytes per vertex). */
function bullSized(nu = 115, nv = 60) {
  const lines = ['# a stand-in of the course bull.obj size'];
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const u = (2 * Math.PI * i) / nu,
        v = (2 * Math.PI * j) / nv;
      const r = 0.35 + 0.04 * Math.sin(5 * u) * Math.cos(3 * v);
      const x = (1 + r * Math.cos(v)) * Math.cos(u),
        y = r * Math.sin(v),
        z = (1 + r * Math.cos(v)) * Math.sin(u);
      lines.push(`v ${x.toFixed(6)} ${y.toFixed(6)} ${z.toFixed(6)}`);
    }
  const id = (i, j) => (i % nu) * nv + (j % nv) + 1;
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      lines.push(`f ${id(i, j)} ${id(i + 1, j)} ${id(i + 1, j + 1)}`, `f ${id(i, j)} ${id(i + 1, j + 1)} ${id(i, j + 1)}`);
    }
  return lines.join('\n') + '\n';
}

const PAGES = [
  { route: 'projection', input: '#scene-file' },
  { route: 'shading', input: '#shading-file' },
  { route: 'body', input: '#obj-file' },
];

const text = bullSized();
const b = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: [
    '--no-sandbox',
    '--enable-unsafe-swiftshader',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    '--no-first-run',
  ],
});
console.log(`model: ${(text.length / 1024).toFixed(0)} kB; longest main-thread task from the pick to the body shown + 1 s (ms)`);
const TRACE = `/tmp/icg-obj-open-${process.pid}.json`;
/** The longest RunTask on the page's main thread in a trace, and the most CPU time one took: [wall ms, CPU ms]. */
function longestInTrace() {
  const ev = JSON.parse(readFileSync(TRACE, 'utf8')).traceEvents;
  rmSync(TRACE);
  const main = new Set(ev.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
  let wall = 0,
    cpu = 0;
  for (const e of ev)
    if (e.name === 'RunTask' && main.has(`${e.pid}:${e.tid}`)) {
      wall = Math.max(wall, (e.dur ?? 0) / 1000);
      cpu = Math.max(cpu, (e.tdur ?? 0) / 1000);
    }
  return [Math.round(wall), Math.round(cpu)];
}
for (const pg of PAGES.filter((x) => !process.env.PAGES || process.env.PAGES.split(',').includes(x.route))) {
  const longest = [],
    cpus = [];
  for (let r = 0; r < RUNS; r++) {
    const ctx = await b.newContext({ viewport: { width: 1280, height: 900 } });
    const p = await ctx.newPage();
    await p.goto(`${base}#/${pg.route}`);
    await p.waitForLoadState('networkidle');
    await p.waitForTimeout(1500); // the page's own first frames are done
    // the file is made in the page first (as the browser hands a picked file over), then given to the input
    await p.evaluate((t) => {
      const d = new DataTransfer();
      d.items.add(new File([t], 'bull-size.obj', { type: 'text/plain' }));
      window.__files = d.files;
    }, text);
    await p.waitForTimeout(500);
    await p.evaluate(() => {
      window.__long = [];
      new PerformanceObserver((l) => {
        for (const e of l.getEntries()) window.__long.push(Math.round(e.duration));
      }).observe({ type: 'longtask' });
    });
    await b.startTracing(p, { path: TRACE, categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline'] });
    await p.evaluate((sel) => {
      const input = document.querySelector(sel);
      input.files = window.__files;
      input.dispatchEvent(new Event('change', { bubbles: true }));
    }, pg.input);
    await p.waitForFunction(() => document.body.innerText.includes('bull-size.obj loaded'), null, { timeout: 60_000 });
    await p.waitForTimeout(1000);
    await b.stopTracing();
    const tasks = await p.evaluate(() => window.__long);
    const [, cpu] = longestInTrace();
    longest.push(Math.max(0, ...tasks));
    cpus.push(cpu);
    console.log(`#/${pg.route} run ${r + 1}: tasks over 50 ms [${tasks.join(', ')}]; the most CPU time of one task ${cpu} ms`);
    await ctx.close();
  }
  console.log(`#/${pg.route}: longest task ${longest.join(', ')} ms (wall); the most CPU time of one task ${cpus.join(', ')} ms`);
}
await b.close();
