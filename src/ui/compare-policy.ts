// The DOM-free half of the comparison view: how ours and WebGL's read-back are compared (the diff
// policies), what the difference image shows, and when a comparison runs during a drag (RestGate).
import type { Framebuffer } from '../raster/framebuffer.ts';
import { rgba, WHITE } from '../raster/color.ts';
import { compareLines, diffFramebuffers } from '../raster/diff.ts';

/**
 * How two pictures are compared: `exact` (any RGB difference), `tolerance` (an RGB channel differs by
 * more than `perChannel` of 255), `coverage` (two drawings white on transparent, a pixel drawn where
 * its alpha is over half: which pixels only one of them owns, the line and fill rules).
 */
export type DiffPolicy = { kind: 'exact' } | { kind: 'tolerance'; perChannel: number } | { kind: 'coverage' };

export interface Difference {
  /** Pixels that differ under the policy. */
  count: number;
  /** count / (width·height). */
  share: number;
  /** Largest channel difference seen (0–255). */
  maxDelta: number;
  /** Window coordinates of differing pixels (up to the list limit). */
  pixels: [number, number][];
  /** With `coverage`: the differing pixels only ours drew, and those only WebGL drew. */
  oursOnly: [number, number][];
  glOnly: [number, number][];
}

/** Colours of the difference image: a differing pixel (exact, tolerance), and coverage's three kinds. */
export const MARK = rgba(255, 0, 255),
  BOTH = rgba(70, 70, 70),
  OURS_ONLY = rgba(215, 30, 30),
  GL_ONLY = rgba(36, 110, 235);

/** What the difference image's colours mean under a policy (the caption says it). */
export function policyLegend(policy: DiffPolicy): string {
  if (policy.kind === 'coverage') return 'grey: both, red: only ours, blue: only WebGL';
  return policy.kind === 'exact' ? 'magenta: any channel differs' : `magenta: a channel differs by > ${policy.perChannel}/255`;
}

const drawn = (c: number) => c >>> 24 > 127;

/** Compares ours with WebGL's by the policy; writes the difference image into `out` when given. */
export function diffByPolicy(ours: Framebuffer, gl: Framebuffer, policy: DiffPolicy, out?: Framebuffer, listLimit = 10000): Difference {
  if (policy.kind !== 'coverage') {
    const tolerance = policy.kind === 'exact' ? 0 : policy.perChannel;
    const d = diffFramebuffers(ours, gl, { tolerance, out, mark: MARK, listLimit });
    return { ...d, oursOnly: [], glOnly: [] };
  }
  const c = compareLines(ours, gl);
  if (out) {
    const oc = ours.color,
      gc = gl.color,
      dc = out.color;
    for (let i = 0; i < dc.length; i++) {
      const o = drawn(oc[i]),
        w = drawn(gc[i]);
      dc[i] = o && w ? BOTH : o ? OURS_ONLY : w ? GL_ONLY : WHITE;
    }
  }
  const pixels = [...c.oursOnly, ...c.glOnly];
  return {
    count: c.count,
    share: c.count / (ours.width * ours.height),
    maxDelta: c.count ? 255 : 0,
    pixels: pixels.slice(0, listLimit),
    oursOnly: c.oursOnly.slice(0, listLimit),
    glOnly: c.glOnly.slice(0, listLimit),
  };
}

/** How long the pointer must rest before WebGL's picture is read back and compared. */
export const REST_MS = 150;

export interface Timers {
  set(fn: () => void, ms: number): unknown;
  clear(id: unknown): void;
}
const realTimers: Timers = {
  set: (fn, ms) => setTimeout(fn, ms),
  clear: (id) => clearTimeout(id as ReturnType<typeof setTimeout>),
};

/**
 * Runs the comparison at once, or, while the pointer drags (moved within the last REST_MS), once
 * it rests: REST_MS after its last move, or at its release. A read-back (gl.readPixels) stalls the
 * page, so a drag draws ours live and compares once.
 */
export class RestGate {
  private timer: unknown = null;
  private pending = false;

  constructor(
    private readonly run: () => void,
    private readonly ms = REST_MS,
    private readonly timers: Timers = realTimers,
  ) {}

  /** A drag is in progress: the pointer moved within the last `ms`. */
  get live(): boolean {
    return this.timer !== null;
  }
  /** Whether a comparison waits for the pointer to rest. */
  get waiting(): boolean {
    return this.pending;
  }

  /** The pointer was pressed, moved while pressed, or the wheel turned: the drag goes on. */
  moved(): void {
    if (this.timer !== null) this.timers.clear(this.timer);
    this.timer = this.timers.set(() => {
      this.timer = null;
      this.flush();
    }, this.ms);
  }

  /** The pointer was released (or the drag cancelled): compare now if a comparison waits. */
  released(): void {
    this.stop();
    this.flush();
  }

  /** A new picture to compare: at once when no drag goes on (true), else once the pointer rests (false). */
  request(): boolean {
    if (this.live) {
      this.pending = true;
      return false;
    }
    this.pending = false;
    this.run();
    return true;
  }

  /** Drops a waiting comparison (the page is left). */
  stop(): void {
    if (this.timer !== null) this.timers.clear(this.timer);
    this.timer = null;
  }

  private flush(): void {
    if (!this.pending) return;
    this.pending = false;
    this.run();
  }
}
