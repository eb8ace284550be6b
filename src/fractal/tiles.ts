// Tiled, progressive, cancellable rendering. The frame is cut into tiles; a coarse pass (one point
// per block) goes first so a view appears at once, then the full-resolution tiles. Each request
// carries a job number: when the view changes a new job starts, queued tiles of the old one are
// dropped and results of old tiles that were already running are ignored when they come back.
//
// Deep views (src/fractal/deep) go through the same scheduler: a request then carries the deep view,
// and the first request of a job that each worker gets carries the reference orbit too (computed
// once per view, elsewhere); the worker keeps it for the job's other tiles.
import { renderTile, type Tile } from './escape.ts';
import type { FractalView } from './view.ts';
import { renderDeepTile, type DeepView, type DeepReference } from './deep/view.ts';
import { rowStartOf } from '../raster/framebuffer.ts';

export interface TileRequest {
  type: 'render';
  job: number;
  id: number;
  view: FractalView;
  tile: Tile;
  step: number;
  smooth: boolean;
  /** A deep view: its tiles by perturbation (`view` then only gives the kind and the size). */
  deep?: { view: DeepView; ref?: DeepReference };
}

export interface TileResult {
  type: 'tile';
  job: number;
  id: number;
  tile: Tile;
  step: number;
  /** w·h counts, top row first. */
  counts: Uint32Array;
  smooth: Float32Array | null;
  /** Iterations of the procedure for this tile (Σ (k + 1) over the computed points). */
  iterations: number;
  /** Deep tiles: how many of those iterations were jumped by linear approximation (not done one by one). */
  skipped?: number;
}

/** What a worker does with a request (also used directly by Node benchmarks and tests). */
export function handleRequest(req: TileRequest): TileResult {
  if (req.deep) return handleDeep(req, req.deep.view, req.deep.ref);
  const n = req.tile.w * req.tile.h;
  const counts = new Uint32Array(n);
  const smooth = req.smooth ? new Float32Array(n) : null;
  const iterations = renderTile(req.view, req.tile, counts, req.step, smooth);
  return { type: 'tile', job: req.job, id: req.id, tile: req.tile, step: req.step, counts, smooth, iterations };
}

/** The reference orbit of the deep job this worker is on (sent once per job with its first tile). */
let deepRef: { job: number; ref: DeepReference } | null = null;

function handleDeep(req: TileRequest, view: DeepView, ref: DeepReference | undefined): TileResult {
  if (ref) deepRef = { job: req.job, ref };
  if (!deepRef || deepRef.job !== req.job) throw new Error(`no reference orbit for job ${req.job}`);
  const stats = { skipped: 0 };
  const n = req.tile.w * req.tile.h;
  const smooth = req.smooth ? new Float32Array(n) : null;
  const counts = renderDeepTile(view, deepRef.ref, req.tile, new Uint32Array(n), stats, req.step, smooth);
  let iterations = 0;
  for (let i = 0; i < counts.length; i++) iterations += counts[i] + 1;
  const { job, id, tile, step } = req;
  return { type: 'tile', job, id, tile, step, counts, smooth, iterations, skipped: stats.skipped };
}

/** Tiles covering width × height, the top rows first (they appear where the eye starts). */
export function planTiles(width: number, height: number, tileW = 128, tileH = 32): Tile[] {
  const tiles: Tile[] = [];
  for (let top = height; top > 0; top -= tileH) {
    const y = Math.max(0, top - tileH),
      h = top - y;
    for (let x = 0; x < width; x += tileW) tiles.push({ x, y, w: Math.min(tileW, width - x), h });
  }
  return tiles;
}

/**
 * Mandelbrot tiles are full-height strips, so that the rows mirrored about the real axis are in the
 * same tile (the kernel copies them instead of iterating); Julia tiles are 128 × 32 bands.
 */
export function defaultTileShape(view: { kind: string; height: number }, tileW?: number, tileH?: number): [number, number] {
  if (tileW && tileH) return [tileW, tileH];
  return view.kind === 'mandelbrot' ? [tileW ?? 32, tileH ?? view.height] : [tileW ?? 128, tileH ?? 32];
}

/** Copies a tile's values into a full frame (row-major, top row first). */
export function placeTile<T extends Uint32Array | Float32Array>(frame: T, frameW: number, frameH: number, tile: Tile, data: T): void {
  for (let j = 0; j < tile.h; j++) {
    const y0 = tile.y + tile.h - 1 - j; // tile row j (top first) is window row y0
    const dst = rowStartOf(frameW, frameH, y0) + tile.x;
    frame.set(data.subarray(j * tile.w, (j + 1) * tile.w), dst);
  }
}

/** A worker as the scheduler sees it (a Web Worker, a worker_threads Worker or a fake in tests). */
export interface TileWorker {
  post(req: TileRequest): void;
  onResult(fn: (res: TileResult) => void): void;
  terminate(): void;
}

export interface RenderOptions {
  smooth?: boolean;
  /** Block size of the coarse pass; 1 or less skips it. */
  coarseStep?: number;
  tileW?: number;
  tileH?: number;
  /** A finished tile of the current job (coarse tiles only while their fine tile has not come). */
  onTile(res: TileResult): void;
  /** All fine tiles of the job are in. */
  onDone?(stats: { job: number; ms: number; iterations: number; tiles: number }): void;
  /** A deep view and its reference orbit: every tile by perturbation (the coarse pass too). */
  deep?: { view: DeepView; ref: DeepReference };
}

export class TileScheduler {
  private workers: TileWorker[] = [];
  /** Requests each worker holds (up to `depth`: the next tile is already there when one ends). */
  private busy: number[] = [];
  private queue: TileRequest[] = [];
  private job = 0;
  private opts: RenderOptions | null = null;
  private fineLeft = 0;
  private fineDone = new Set<number>();
  private started = 0;
  private iterations = 0;
  private tileCount = 0;
  /** The deep job's reference orbit, until each worker has had it once. */
  private deep: { view: DeepView; ref: DeepReference } | null = null;
  private refSent: boolean[] = [];
  /** Results that arrived for an older job and were thrown away (for tests and the page's stats). */
  dropped = 0;

  constructor(
    makeWorker: () => TileWorker,
    count: number,
    private depth = 2,
    private now: () => number = () => performance.now(),
  ) {
    for (let i = 0; i < Math.max(1, count); i++) {
      const w = makeWorker();
      const index = i;
      w.onResult((res) => this.receive(index, res));
      this.workers.push(w);
      this.busy.push(0);
    }
  }

  get size(): number {
    return this.workers.length;
  }
  get currentJob(): number {
    return this.job;
  }
  get pending(): number {
    return this.queue.length;
  }

  /** Starts rendering a view; any previous job is cancelled. Returns the new job number. */
  render(view: FractalView, opts: RenderOptions): number {
    const job = ++this.job;
    this.opts = opts;
    const [tw, th] = defaultTileShape(view, opts.tileW, opts.tileH);
    const tiles = planTiles(view.width, view.height, tw, th);
    const step = opts.coarseStep ?? 8;
    const smooth = opts.smooth ?? false;
    const v = { ...view };
    this.queue = [];
    this.deep = opts.deep ?? null;
    this.refSent = this.workers.map(() => false);
    const deep = opts.deep ? { view: opts.deep.view } : undefined;
    if (step > 1) tiles.forEach((tile, id) => this.queue.push({ type: 'render', job, id, view: v, tile, step, smooth, deep }));
    tiles.forEach((tile, id) => this.queue.push({ type: 'render', job, id, view: v, tile, step: 1, smooth, deep }));
    this.fineLeft = tiles.length;
    this.fineDone = new Set();
    this.started = this.now();
    this.iterations = 0;
    this.tileCount = tiles.length;
    this.pump();
    return job;
  }

  /** Drops the queued tiles of the current job; running ones are ignored when they return. */
  cancel(): void {
    this.job++;
    this.queue = [];
    this.opts = null;
  }

  dispose(): void {
    this.cancel();
    for (const w of this.workers) w.terminate();
    this.workers = [];
  }

  private pump(): void {
    // round robin, one request per worker per round, so the tiles spread evenly
    for (let round = 0; round < this.depth; round++)
      for (let i = 0; i < this.workers.length && this.queue.length > 0; i++) {
        if (this.busy[i] > round) continue;
        this.busy[i]++;
        let req = this.queue.shift()!;
        if (req.deep && this.deep && !this.refSent[i]) {
          req = { ...req, deep: { view: req.deep.view, ref: this.deep.ref } }; // once per worker and job
          this.refSent[i] = true;
        }
        this.workers[i].post(req);
      }
  }

  private receive(index: number, res: TileResult): void {
    this.busy[index]--;
    const opts = this.opts;
    if (res.job !== this.job || !opts) {
      this.dropped++;
    } else if (res.step > 1) {
      if (!this.fineDone.has(res.id)) opts.onTile(res);
    } else {
      this.fineDone.add(res.id);
      this.iterations += res.iterations;
      opts.onTile(res);
      if (--this.fineLeft === 0) {
        this.opts = null;
        opts.onDone?.({ job: res.job, ms: this.now() - this.started, iterations: this.iterations, tiles: this.tileCount });
      }
    }
    this.pump();
  }
}
