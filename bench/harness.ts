// A tiny benchmark harness: runs fn until `minMs` has passed (at least `minRuns` times) after a
// warm-up, and prints the median, with an optional throughput (`units` per run, e.g. pixels).
export interface BenchResult {
  name: string;
  medianMs: number;
  runs: number;
  perSecond?: number;
}

export function bench(
  name: string,
  fn: () => unknown,
  opts: { minMs?: number; minRuns?: number; units?: number; unitName?: string } = {},
): BenchResult {
  const minMs = opts.minMs ?? 500,
    minRuns = opts.minRuns ?? 5;
  for (let i = 0; i < 2; i++) fn();
  const times: number[] = [];
  const start = performance.now();
  while (times.length < minRuns || performance.now() - start < minMs) {
    const t0 = performance.now();
    fn();
    times.push(performance.now() - t0);
    if (times.length > 100000) break;
  }
  times.sort((a, b) => a - b);
  const medianMs = times[Math.floor(times.length / 2)];
  const r: BenchResult = { name, medianMs, runs: times.length };
  let line = `${name.padEnd(56)} median ${medianMs.toFixed(3).padStart(9)} ms  (${times.length} runs)`;
  if (opts.units) {
    r.perSecond = (opts.units / medianMs) * 1000;
    line += `  ${formatRate(r.perSecond)} ${opts.unitName ?? 'items'}/s`;
  }
  console.log(line);
  return r;
}

export function formatRate(x: number): string {
  if (x >= 1e9) return (x / 1e9).toFixed(2) + ' G';
  if (x >= 1e6) return (x / 1e6).toFixed(2) + ' M';
  if (x >= 1e3) return (x / 1e3).toFixed(2) + ' k';
  return x.toFixed(1) + ' ';
}
