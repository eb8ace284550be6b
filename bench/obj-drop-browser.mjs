// Lab 4 in the browser: a 33 MB OBJ dropped on #/body (made in the page, dropped as a File, as a
// user's drop), timed to the body shown, with the longest main-thread stall seen by a rAF loop.
// Run against a served build:  npx vite build --outDir /tmp/d && npx vite preview --outDir /tmp/d --port 4391 &
//   ICG_URL=http://127.0.0.1:4391/ node bench/obj-drop-browser.mjs
import { chromium } from '@playwright/test';
const n = 700; // a 700 × 700 grid: 490 000 vertices, 976 802 triangles, 32.9 MB
const b = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: [
    '--no-sandbox',
    '--enable-unsafe-swiftshader',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    '--no-first-run',
  ],
});
const p = await b.newPage({ viewport: { width: 1280, height: 900 } });
const base = process.env.ICG_URL ?? 'http://127.0.0.1:4391/';
await p.goto(`${base}#/body`);
await p.waitForSelector('text=8 vertices');
// longest main-thread stall while the worker reads: a rAF loop records the largest frame gap
await p.evaluate(() => {
  window.__ev = [];
  const t00 = performance.now();
  new MutationObserver(() => {
    const busy = !!document.querySelector('.obj-busy');
    const st = document.getElementById('body-status')?.textContent ?? '';
    const k = `${busy}|${st.slice(0, 30)}`;
    if (window.__last !== k) {
      window.__last = k;
      window.__ev.push([Math.round(performance.now() - t00), k]);
    }
  }).observe(document.body, { subtree: true, childList: true, characterData: true });
  window.__gaps = [];
  window.__gap = 0;
  let last = performance.now();
  const f = (t) => {
    window.__gap = Math.max(window.__gap, t - last);
    if (t - last > 300) window.__gaps.push([Math.round(last - t00), Math.round(t - last)]);
    last = t;
    requestAnimationFrame(f);
  };
  requestAnimationFrame(f);
});
const dt = await p.evaluateHandle((n) => {
  const lines = [];
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) lines.push(`v ${(i / n).toFixed(6)} ${(j / n).toFixed(6)} 0.${(i * j) % 997}`);
  for (let i = 0; i < n - 1; i++)
    for (let j = 0; j < n - 1; j++) {
      const a = i * n + j + 1;
      lines.push(`f ${a} ${a + 1} ${a + n}`, `f ${a + 1} ${a + n + 1} ${a + n}`);
    }
  const d = new DataTransfer();
  d.items.add(new File([lines.join('\n') + '\n'], 'big.obj', { type: 'text/plain' }));
  return d;
}, n);
await p.evaluate(() => {
  window.__gaps = [];
  window.__gap = 0;
});
const t1 = Date.now();
await p.dispatchEvent('.drop-zone', 'drop', { dataTransfer: dt });
await p.waitForSelector('#body-status:has-text("big.obj:")', { timeout: 120000 });
console.log(`dropped → body shown ${Date.now() - t1} ms, largest frame gap ${(await p.evaluate(() => window.__gap)).toFixed(0)} ms`);
console.log(JSON.stringify(await p.evaluate(() => [window.__ev, window.__gaps])));
await b.close();
