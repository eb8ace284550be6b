// worker_threads worker for bench/deep.bench.ts: renders the deep tiles it is sent (perturbation
// from the reference orbit that comes with each request) and posts the counts back, transferred,
// with the iterations BLA jumped.
import { parentPort } from 'node:worker_threads';
import { renderDeepTile, type DeepView, type DeepReference } from '../src/fractal/deep/index.ts';
import type { Tile } from '../src/fractal/index.ts';

export interface DeepTileRequest {
  id: number;
  view: DeepView;
  ref: DeepReference;
  tile: Tile;
}

let ref: DeepReference | null = null;
parentPort!.on('message', (req: DeepTileRequest | { ref: DeepReference }) => {
  if (!('tile' in req)) {
    ref = req.ref; // the reference once per frame, then tiles
    return;
  }
  const stats = { skipped: 0 }; // iterations jumped by linear approximation
  const counts = renderDeepTile(req.view, ref ?? req.ref, req.tile, undefined, stats);
  parentPort!.postMessage({ id: req.id, tile: req.tile, counts, skipped: stats.skipped }, [counts.buffer as ArrayBuffer]);
});
