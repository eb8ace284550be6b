// worker_threads entry of `icg fractal`: renders the tiles it is sent with the fast kernel and posts
// them back (the buffers are transferred). Built to dist-cli/fractal-worker.mjs for the compiled CLI.
import { parentPort } from 'node:worker_threads';
import { handleRequest, type TileRequest } from '../fractal/tiles.ts';
import { warmUpKernel } from '../fractal/warm-up.ts';

warmUpKernel(); // before the first tile comes (see fractal/warm-up.ts)
parentPort!.on('message', (req: TileRequest) => {
  const res = handleRequest(req);
  const transfer: ArrayBuffer[] = [res.counts.buffer as ArrayBuffer];
  if (res.smooth) transfer.push(res.smooth.buffer as ArrayBuffer);
  parentPort!.postMessage(res, transfer);
});
