// PNG export at a chosen resolution, larger than the screen: the view's area is rendered again
// at that size in tiles on the workers (the page stays responsive), assembled, and saved.
import {
  TileScheduler,
  placeTile,
  defaultTileShape,
  palette,
  colorize,
  colorizeSmooth,
  viewProblem,
  type FractalView,
  type PaletteName,
} from '../../fractal/index.ts';
import { webWorker, workerCount } from './workers.ts';
import { EXPORT_MAX_SIDE } from './params.ts';

export interface ExportJob {
  cancel(): void;
}

/**
 * Renders `v` at width × height and hands the PNG blob to `done` (or an error message).
 * `progress` gets the share of tiles done.
 */
export function exportPng(
  v: FractalView,
  palName: PaletteName,
  smooth: boolean,
  progress: (share: number) => void,
  done: (r: { blob: Blob } | { error: string }) => void,
): ExportJob {
  const problem = viewProblem(v, { maxSide: EXPORT_MAX_SIDE, maxPixels: EXPORT_MAX_SIDE * EXPORT_MAX_SIDE });
  if (problem) {
    done({ error: problem });
    return { cancel() {} };
  }
  const { width, height } = v;
  let pixels: Uint32Array;
  try {
    pixels = new Uint32Array(width * height);
  } catch {
    done({ error: `not enough memory for ${width}×${height}` });
    return { cancel() {} };
  }
  const pal = palette(palName, v.m);
  const scheduler = new TileScheduler(webWorker, workerCount());
  let tilesDone = 0,
    total = 0,
    cancelled = false;
  let scratch = new Uint32Array(0);
  const [tw, th] = defaultTileShape(v);
  const finish = () => scheduler.dispose();
  scheduler.render(v, {
    smooth,
    coarseStep: 1,
    tileW: tw,
    tileH: th,
    onTile: (res) => {
      const n = res.tile.w * res.tile.h;
      if (scratch.length < n) scratch = new Uint32Array(n);
      const col = scratch.subarray(0, n);
      if (smooth && res.smooth) colorizeSmooth(res.smooth, pal, col);
      else colorize(res.counts, pal, col);
      placeTile(pixels, width, height, res.tile, col);
      tilesDone++;
      if (total === 0) total = Math.ceil(width / tw) * Math.ceil(height / th);
      progress(tilesDone / total);
    },
    onDone: () => {
      finish();
      if (cancelled) return;
      const canvas = document.createElement('canvas');
      canvas.width = width;
      canvas.height = height;
      const ctx = canvas.getContext('2d');
      if (!ctx) return done({ error: 'the browser would not give a canvas of that size' });
      const img = ctx.createImageData(width, height);
      img.data.set(new Uint8ClampedArray(pixels.buffer, 0, width * height * 4));
      ctx.putImageData(img, 0, 0);
      canvas.toBlob((blob) => (blob ? done({ blob }) : done({ error: 'the browser could not encode a PNG of that size' })), 'image/png');
    },
  });
  return {
    cancel() {
      cancelled = true;
      finish();
    },
  };
}
