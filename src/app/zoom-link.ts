// The comparison's zoom and grid live in the link (`zoom`, `grid`) on every page that compares
// with WebGL: the view's toolbar writes them back without a redraw (the view redraws itself), and
// a link read from outside (Back / Forward, Import state) sets the view again.
import type { CanvasViewOptions } from '../ui/canvas-view.ts';

interface ZoomKit {
  readonly p: { zoom: number; grid: boolean };
  changed(options?: { redraw?: boolean }): void;
  onLink(fn: () => void): void;
}
interface ZoomTarget {
  setZoom(z: number): void;
  setGrid(on: boolean): void;
}

/** The CanvasView options that bind its zoom and grid to the link; `target` is the view they set after a link change. */
export function zoomInLink(
  kit: ZoomKit,
  target: () => ZoomTarget,
): Required<Pick<CanvasViewOptions, 'zoom' | 'grid' | 'onZoom' | 'onGrid'>> {
  const { p } = kit;
  kit.onLink(() => {
    const v = target();
    v.setZoom(p.zoom);
    v.setGrid(p.grid);
  });
  return {
    zoom: p.zoom,
    grid: p.grid,
    onZoom: (z) => ((p.zoom = z), kit.changed({ redraw: false })),
    onGrid: (on) => ((p.grid = on), kit.changed({ redraw: false })),
  };
}
