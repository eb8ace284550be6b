// worker_threads worker for bench/deep.bench.ts: renders the deep tiles it is sent (perturbation
// from the reference orbit that comes with each request) and posts the counts back, transferred.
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
  const counts = renderDeepTile(req.view, ref ?? req.ref, req.tile);
  parentPort!.postMessage({ id: req.id, tile: req.tile, counts }, [counts.buffer as ArrayBuffer]);
});
