// In-browser part of bench/fractal-browser.ts, the heavy view: the page's two fractal
// panels at 2048 × 2048 with m = 20 000 rendering on Web Workers while the main thread is watched:
// the longest main-thread task (PerformanceObserver 'longtask'), their number and total, the
// presents per second of each panel, and how late a 0 ms timer fires (the page answering input).
import { example } from '../src/fractal/index.ts';
import { FractalPanel } from '../src/labs/fractals/panel.ts';
import { log, finish } from './browser-kit.ts';

const SIDE = 2048,
  M = 20000,
  WATCH_MS = Number(new URLSearchParams(location.search).get('ms') ?? 8000);

const long: number[] = [];
const observer = new PerformanceObserver((l) => {
  for (const e of l.getEntries()) if (e.startTime >= t0) long.push(e.duration);
});
observer.observe({ type: 'longtask', buffered: false });

// the panels' construction (framebuffers, canvases: once per page) is not counted, the renders are
const panels = (['mandelbrot', 'julia'] as const).map((kind) => {
  const p = new FractalPanel({ ...example(kind), width: SIDE, height: SIDE, m: M }, 'assignment', false, { label: kind, onView: () => {} });
  document.body.append(p.element);
  return p;
});
const t0 = performance.now();
for (const p of panels) p.render(p.current);
const setup = performance.now() - t0;

// how late a 0 ms timer fires, every 100 ms: the delay an input event would see
const late: number[] = [];
while (performance.now() - t0 < WATCH_MS) {
  const t = performance.now();
  await new Promise((r) => setTimeout(r, 0));
  late.push(performance.now() - t);
  await new Promise((r) => setTimeout(r, 100));
}
const secs = (performance.now() - t0) / 1000;
observer.disconnect();
const longest = Math.max(0, ...long);
const busy = long.reduce((a, b) => a + b, 0);
const sorted = [...late].sort((a, b) => a - b);
log(
  `heavy view: both panels ${SIDE}×${SIDE}, m = ${M}, watched ${secs.toFixed(1)} s (${navigator.hardwareConcurrency} cores; render ${panels.map((p) => p.state).join(', ')})`,
);
log(`  setting up both renders (main thread)      ${setup.toFixed(0).padStart(6)} ms`);
log(
  `  longest main-thread task                   ${longest.toFixed(0).padStart(6)} ms  (${long.length} tasks over 50 ms, ${(busy / 1000).toFixed(1)} s in them)`,
);
log(`  presents per second                        ${panels.map((p) => (p.presents / secs).toFixed(1)).join(' / ')} (Mandelbrot / Julia)`);
log(
  `  a 0 ms timer fires after                   ${sorted[sorted.length >> 1].toFixed(0).padStart(6)} ms median, ${sorted[sorted.length - 1].toFixed(0)} ms at most`,
);
for (const p of panels) p.dispose();
finish({ results: { longestTaskMs: longest, longTasks: long.length, presentsPerSecond: panels.map((p) => p.presents / secs) } });
