// Progress of long fractal work on stderr: nothing for work that ends within a couple of seconds,
// then one line every few seconds ("icg: reference orbit: 51200 of up to 1000000 steps at 33284
// bits, 12 s"), so a long deep view is never a silent wait. Lines, not carriage returns: stderr is
// often a file or a pipe.
import type { Io } from './io.ts';

export interface ProgressTiming {
  /** No line before this much time has passed (ms). */
  afterMs: number;
  /** At most one line this often (ms). */
  everyMs: number;
  now: () => number;
}

const DEFAULT: ProgressTiming = { afterMs: 2000, everyMs: 2000, now: () => performance.now() };

/** A reporter: call it as often as you like with the text (made only when a line is due). */
export function progressLines(io: Pick<Io, 'err'>, timing: Partial<ProgressTiming> = {}): (text: () => string) => void {
  const { afterMs, everyMs, now } = { ...DEFAULT, ...timing };
  const t0 = now();
  let last = -Infinity;
  return (text) => {
    const t = now();
    if (t - t0 < afterMs || t - last < everyMs) return;
    last = t;
    io.err(`icg: ${text()}, ${Math.round((t - t0) / 1000)} s`);
  };
}
