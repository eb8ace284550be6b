// The page's deep rendering path: TileScheduler with deep tiles (the reference orbit sent once to
// each worker, a coarse preview pass, then the tiles by perturbation) gives the counts of renderDeep.
import { describe, it, expect } from 'vitest';
import { TileScheduler, handleRequest, placeTile, type TileRequest, type TileResult, type TileWorker } from '../../../src/fractal/index.ts';
import { deepReference, renderDeep, type DeepView } from '../../../src/fractal/deep/index.ts';
import { approxFloat } from '../../../src/fractal/deep/approx.ts';

describe('deep tiles through the scheduler', () => {
  it('a coarse preview (one pixel per 8 × 8 block) comes first, then tiles that assemble to renderDeep, each worker getting the reference once', async () => {
    const v: DeepView = { kind: 'mandelbrot', centerRe: '0', centerIm: '1', width: '1e-25', pixelsX: 70, pixelsY: 40, eps: 2, m: 400 };
    const ref = deepReference(v);
    const sent: TileRequest[][] = [];
    const make = (): TileWorker => {
      const mine: TileRequest[] = [];
      sent.push(mine);
      let fn: (r: TileResult) => void = () => {};
      return {
        // each worker has its own copy of the reference, as a Web Worker would (structured clone)
        post: (req) => {
          mine.push(req);
          queueMicrotask(() => fn(handleRequest(structuredClone(req))));
        },
        onResult: (f) => (fn = f),
        terminate: () => {},
      };
    };
    const s = new TileScheduler(make, 3);
    const f = approxFloat(v);
    const counts = new Uint32Array(v.pixelsX * v.pixelsY);
    const steps = new Set<number>();
    const full = renderDeep(v, ref);
    let coarseFirst = true,
      fineSeen = false,
      blocksRight = true;
    await new Promise<void>((done) =>
      s.render(f, {
        tileW: 16,
        tileH: 16,
        deep: { view: v, ref },
        onTile: (r) => {
          steps.add(r.step);
          if (r.step === 1) fineSeen = true;
          else {
            if (fineSeen) coarseFirst = false;
            // the coarse tile's top-left pixel of each block (the block's first row and column) is that pixel's count
            const { x, y, w, h } = r.tile;
            for (let j = 0; j < h; j += 8)
              for (let i = 0; i < w; i += 8) {
                const row = v.pixelsY - 1 - (y + j); // frame row of y0 = y + j
                if (r.counts[(h - 1 - j) * w + i] !== full[row * v.pixelsX + x + i]) blocksRight = false;
              }
          }
          placeTile(counts, v.pixelsX, v.pixelsY, r.tile, r.counts);
        },
        onDone: () => done(),
      }),
    );
    expect([...steps]).toEqual([8, 1]); // the coarse preview, then every pixel
    expect(coarseFirst).toBe(true);
    expect(blocksRight).toBe(true);
    expect(Array.from(counts)).toEqual(Array.from(full));
    for (const mine of sent) expect(mine.filter((r) => r.deep?.ref).length).toBe(1);
  });
});
