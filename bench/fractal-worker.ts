// worker_threads worker for bench/fractal.bench.ts: renders the tiles it is sent (as src/fractal/worker.ts does in the browser).
import { parentPort } from 'node:worker_threads';
import { handleRequest, type TileRequest } from '../src/fractal/tiles.ts';

parentPort!.on('message', (req: TileRequest) => {
  const res = handleRequest(req);
  parentPort!.postMessage(res, [res.counts.buffer as ArrayBuffer]);
});
