// The memory cap of `icg check`'s child: the whole process, not only the V8 heap. ArrayBuffers and
// typed arrays live outside the heap (--max-old-space-size does not see them: 16 buffers of 256 MB
// took a child to 4.2 GB), so the CLI reads the child's resident memory while a case runs and kills
// the child past the cap. An address-space limit (prlimit --as, ulimit -v) was measured instead:
// Node 20 reserves about 0.7 GB of address space idle and 1.25 GB with a full 256 MB heap, so the
// limit would have to follow each Node version's reservations; resident memory is what costs.
import { execFile } from 'node:child_process';
import { readFile } from 'node:fs/promises';

/** The child's whole resident memory (MB): the 256 MB heap, Node itself (~45 MB) and room for buffers. */
export const MEMORY_MB = 512;
/** How often the resident memory is read while a case runs (ms); between two reads a bomb gains at most a few tens of MB. */
const MEMORY_POLL_MS = 20;

/** The resident memory of process `pid` in MB, or null when it cannot be read. */
async function residentMb(pid: number): Promise<number | null> {
  if (process.platform === 'linux') {
    try {
      const m = /^VmRSS:\s*(\d+)\s*kB/m.exec(await readFile(`/proc/${pid}/status`, 'utf8'));
      return m ? Number(m[1]) / 1024 : null;
    } catch {
      return null; // the child has ended
    }
  }
  if (process.platform === 'win32') return null; // no cheap reading: the heap cap only
  return new Promise((resolve) => {
    execFile('ps', ['-o', 'rss=', '-p', String(pid)], { timeout: 1000 }, (err, out) => {
      const kb = err ? NaN : Number(String(out).trim());
      resolve(Number.isFinite(kb) ? kb / 1024 : null);
    });
  });
}

export interface MemoryWatch {
  /** How much the resident memory grew from the first reading to the largest (MB). */
  grownMb(): number;
  stop(): void;
}

/** Reads the resident memory of `pid` until stop(), calling `over` once when it passes `limitMb`. */
export function watchMemory(pid: number, limitMb: number, over: () => void): MemoryWatch {
  let first: number | null = null;
  let peak = 0;
  let reading = false;
  let stopped = false;
  const every = process.platform === 'linux' ? MEMORY_POLL_MS : 10 * MEMORY_POLL_MS; // ps is a process of its own
  const tick = async () => {
    if (reading || stopped) return;
    reading = true;
    const mb = await residentMb(pid);
    reading = false;
    if (mb === null || stopped) return;
    first ??= mb;
    peak = Math.max(peak, mb);
    if (mb > limitMb) {
      stopped = true;
      clearInterval(timer);
      over();
    }
  };
  void tick(); // the first reading at once: what the case grows from
  const timer = setInterval(tick, every);
  return {
    grownMb: () => (first === null ? 0 : peak - first),
    stop() {
      stopped = true;
      clearInterval(timer);
    },
  };
}
