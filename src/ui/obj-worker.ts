// Web Worker entry: parses an OBJ text and builds its Body off the main thread (obj-load.ts uses
// it for large files). The Body's typed arrays are transferred back, not copied.
import { buildObjBody, type ObjBuild } from '../formats/obj-build.ts';

const scope = self as unknown as {
  onmessage: ((e: MessageEvent<{ name: string; text: string }>) => void) | null;
  postMessage(msg: unknown, transfer?: Transferable[]): void;
};

scope.onmessage = (e) => {
  let r: ObjBuild;
  try {
    r = buildObjBody(e.data.name, e.data.text);
  } catch (err) {
    r = { ok: false, line: 0, error: `the file could not be read (${(err as Error).message})` };
  }
  if (!r.ok) {
    scope.postMessage(r);
    return;
  }
  const b = r.body;
  const buffers = new Set([b.vertices, b.faces, b.planes, b.edges, b.faceEdges].map((a) => a.buffer as ArrayBuffer));
  scope.postMessage(r, [...buffers]);
};
