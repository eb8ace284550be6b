// The page's deep rendering path: TileScheduler with deep tiles (the reference orbit sent once to
// each worker, the tiles by perturbation, no coarse pass) gives the counts of renderDeep.
import { describe, it, expect } from 'vitest';
import { TileScheduler, handleRequest, placeTile, type TileRequest, type TileResult, type TileWorker } from '../../../src/fractal/index.ts';
import { deepReference, renderDeep, type DeepView } from '../../../src/fractal/deep/index.ts';
import { approxFloat } from '../../../src/fractal/deep/approx.ts';

describe('deep tiles through the scheduler', () => {
  it('assemble to renderDeep, each worker getting the reference once', async () => {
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
    await new Promise<void>((done) =>
      s.render(f, {
        tileW: 16,
        tileH: 16,
        deep: { view: v, ref },
        onTile: (r) => {
          steps.add(r.step);
          placeTile(counts, v.pixelsX, v.pixelsY, r.tile, r.counts);
        },
        onDone: () => done(),
      }),
    );
    expect([...steps]).toEqual([1]); // no coarse pass
    expect(Array.from(counts)).toEqual(Array.from(renderDeep(v, ref)));
    for (const mine of sent) expect(mine.filter((r) => r.deep?.ref).length).toBe(1);
  });
});
