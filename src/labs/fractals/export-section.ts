// The "Export as PNG" section: a view, a resolution (4× the view by default), rendered again in
// tiles on the workers (export.ts), with progress and Cancel.
import type { FractalKind, PaletteName } from '../../fractal/index.ts';
import { h, numberField, button } from '../../ui/dom.ts';
import { EXPORT_MAX_SIDE } from './params.ts';
import { exportPng, type ExportJob } from './export.ts';
import { download } from '../../ui/download.ts';
import { section, viewSelect } from './compare.ts';
import type { FractalPanel } from './panel.ts';

export function exportSection(
  panels: Record<FractalKind, FractalPanel>,
  colouring: () => { palette: PaletteName; smooth: boolean },
  initial: readonly number[],
): { el: HTMLElement; dispose(): void } {
  let kind: FractalKind = 'mandelbrot';
  let size: [number, number] = [initial[0] * 4, initial[1] * 4];
  let job: ExportJob | null = null;
  const status = h('span', { class: 'muted', id: 'export-status' });
  const side = (id: string) => ({ id, min: 1, max: EXPORT_MAX_SIDE, int: true, width: '5em' });
  const ew = numberField('width', size[0], (x) => (size = [x, size[1]]), side('export-w'));
  const eh = numberField('height', size[1], (x) => (size = [size[0], x]), side('export-h'));
  const scale = () => {
    const v = panels[kind].current;
    size = [Math.min(EXPORT_MAX_SIDE, v.width * 4), Math.min(EXPORT_MAX_SIDE, v.height * 4)];
    ew.set(size[0]);
    eh.set(size[1]);
  };
  const cancel = () => {
    job?.cancel();
    job = null;
    status.textContent = 'cancelled';
  };
  function start(): void {
    job?.cancel();
    if (panels[kind].exact) {
      status.textContent = 'Cannot export this view yet: it is past float64 (drawn by perturbation), and the export renders in float64.';
      return;
    }
    const v = { ...panels[kind].current, width: size[0], height: size[1] };
    const { palette, smooth } = colouring();
    const t0 = performance.now();
    status.textContent = 'rendering… 0 %';
    job = exportPng(
      v,
      palette,
      smooth,
      (s) => (status.textContent = `rendering… ${Math.round(s * 100)} %`),
      (r) => {
        job = null;
        if ('error' in r) {
          status.textContent = `Cannot export: ${r.error}.`;
          return;
        }
        status.textContent = `saved ${v.width}×${v.height} (${(r.blob.size / 1e6).toFixed(1)} MB) in ${((performance.now() - t0) / 1000).toFixed(1)} s`;
        download(`${v.kind}-${v.width}x${v.height}.png`, r.blob);
      },
    );
  }
  const el = section(
    'export-section',
    'Export as PNG',
    h(
      'div',
      {},
      viewSelect('view', (k) => ((kind = k), scale())),
      ew.el,
      eh.el,
      button('4× the view', scale, { class: 'small' }),
      ' ',
      button('Render and save PNG', start, { id: 'export-png', class: 'primary' }),
      ' ',
      button('Cancel', cancel, { class: 'small' }),
      ' ',
      status,
    ),
    h('p', {
      class: 'muted',
      text: `The same area rendered again at this resolution (up to ${EXPORT_MAX_SIDE}×${EXPORT_MAX_SIDE}) in tiles on the workers, so the page keeps responding.`,
    }),
  );
  return { el, dispose: () => job?.cancel() };
}
