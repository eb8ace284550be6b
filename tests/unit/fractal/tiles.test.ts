import { describe, it, expect } from 'vitest';
import {
  TileScheduler,
  handleRequest,
  planTiles,
  placeTile,
  renderPlain,
  example,
  palette,
  colorize,
  PALETTES,
  type TileRequest,
  type TileResult,
  type TileWorker,
} from '../../../src/fractal/index.ts';

/** Fake workers that hold requests until the test lets them finish (in any order). */
function fakePool() {
  const inbox: { req: TileRequest; reply: (r: TileResult) => void }[] = [];
  const make = (): TileWorker => {
    let fn: (r: TileResult) => void = () => {};
    return { post: (req) => inbox.push({ req, reply: (r) => fn(r) }), onResult: (f) => (fn = f), terminate: () => {} };
  };
  const finishOne = () => {
    const job = inbox.shift()!;
    job.reply(handleRequest(job.req));
  };
  const finishAll = () => {
    while (inbox.length) finishOne();
  };
  return { make, inbox, finishOne, finishAll };
}

describe('tiles', () => {
  it('plan covers every pixel once', () => {
    const tiles = planTiles(300, 70, 128, 32);
    const seen = new Uint8Array(300 * 70);
    for (const t of tiles) for (let y = t.y; y < t.y + t.h; y++) for (let x = t.x; x < t.x + t.w; x++) seen[y * 300 + x]++;
    expect(seen.every((s) => s === 1)).toBe(true);
  });

  it('tiles from workers assemble into the plain frame', () => {
    const pool = fakePool();
    const s = new TileScheduler(pool.make, 2);
    const v = { ...example('mandelbrot'), width: 90, height: 70 };
    const frame = new Uint32Array(90 * 70);
    let done = 0;
    s.render(v, { tileW: 32, tileH: 16, coarseStep: 4, onTile: (r) => placeTile(frame, 90, 70, r.tile, r.counts), onDone: () => done++ });
    expect(pool.inbox.length).toBe(4); // two requests in flight per worker, not the whole queue
    pool.finishAll();
    expect(done).toBe(1);
    expect(Array.from(frame)).toEqual(Array.from(renderPlain(v)));
  });

  it('the default tiles (full-height strips for Mandelbrot) assemble into the plain frame', () => {
    const pool = fakePool();
    const s = new TileScheduler(pool.make, 2);
    const v = { ...example('mandelbrot'), width: 100, height: 80 };
    const frame = new Uint32Array(100 * 80);
    s.render(v, { onTile: (r) => placeTile(frame, 100, 80, r.tile, r.counts) });
    pool.finishAll();
    expect(Array.from(frame)).toEqual(Array.from(renderPlain(v)));
  });

  it('cancellation: a new view drops the queued tiles and ignores stale ones that come back', () => {
    const pool = fakePool();
    const s = new TileScheduler(pool.make, 2);
    const a = { ...example('mandelbrot'), width: 64, height: 64 };
    const b = { ...example('julia'), width: 64, height: 64 };
    const seenJobs: number[] = [];
    const jobA = s.render(a, { tileW: 16, tileH: 16, onTile: (r) => seenJobs.push(r.job) });
    pool.finishOne(); // one tile of A arrives while A is current
    expect(seenJobs).toEqual([jobA]);
    const frame = new Uint32Array(64 * 64);
    let finished = 0;
    const jobB = s.render(b, {
      tileW: 16,
      tileH: 16,
      onTile: (r) => {
        seenJobs.push(r.job);
        placeTile(frame, 64, 64, r.tile, r.counts);
      },
      onDone: () => finished++,
    });
    expect(jobB).toBeGreaterThan(jobA);
    pool.finishAll();
    expect(s.dropped).toBeGreaterThanOrEqual(1); // the A tiles that were running when B started
    expect(seenJobs.slice(1).every((j) => j === jobB)).toBe(true);
    expect(finished).toBe(1);
    expect(Array.from(frame)).toEqual(Array.from(renderPlain(b)));
  });

  it('a coarse tile arriving after its fine tile does not overwrite it', () => {
    const pool = fakePool();
    const s = new TileScheduler(pool.make, 2);
    const v = { ...example('mandelbrot'), width: 16, height: 16 };
    const got: number[] = [];
    s.render(v, { tileW: 16, tileH: 16, coarseStep: 8, onTile: (r) => got.push(r.step) });
    // worker 0 holds the coarse request, worker 1 the fine one; the fine one finishes first
    const [coarse, fine] = [pool.inbox[0], pool.inbox[1]];
    pool.inbox.length = 0;
    fine.reply(handleRequest(fine.req));
    coarse.reply(handleRequest(coarse.req));
    expect(got).toEqual([1]);
  });
});

describe('palettes', () => {
  it('have m + 1 colours; the set (k = m) differs from k = 0', () => {
    for (const name of PALETTES) {
      const p = palette(name, 16);
      expect(p.length).toBe(17);
      expect(p[16]).not.toBe(p[0]);
    }
    const out = colorize(new Uint32Array([0, 16, 99]), palette('grey', 16), new Uint32Array(3));
    expect(out[1]).toBe(out[2]); // counts above m are clamped to the last colour
  });
});
