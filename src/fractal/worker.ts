// Web Worker entry: renders the tiles it is sent with the fast kernel and posts them back
// (the buffers are transferred, not copied).
import { handleRequest, type TileRequest } from './tiles.ts';

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<TileRequest>) => void) | null;
  postMessage(msg: unknown, transfer: Transferable[]): void;
};

scope.onmessage = (e) => {
  const res = handleRequest(e.data);
  const transfer: Transferable[] = [res.counts.buffer];
  if (res.smooth) transfer.push(res.smooth.buffer);
  scope.postMessage(res, transfer);
};
