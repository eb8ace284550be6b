// "Your code" on #/line: the student's line(x1, y1, x2, y2, setPixel) against ours, on the page's
// end points; a failing case is put on the canvas, and a C++/Python/Java program's output (one
// pixel "x y" a line) can be pasted instead.
import { specByName } from '../../check/index.ts';
import type { CheckSpec } from '../../check/types.ts';
import type { CodeHooks } from '../../app/your-code/types.ts';
import { parsePixels } from '../../check/printed.ts';
import { WIDTH, HEIGHT } from './params.ts';

type LineCase = [number, number, number, number];

/** What the hooks need of the page kit. */
export interface LineCodeKit {
  p: { x1: number; y1: number; x2: number; y2: number; zoom: number };
  refresh(force?: boolean): void;
  changed(options?: { push?: boolean }): void;
  notice(key: string, text: string | null, kind?: 'info' | 'warn' | 'error'): void;
}

/** A case moved onto the 400 × 250 canvas (the same pixels, shifted: the procedure works on differences), or null when it is too long. */
export function onCanvas([x1, y1, x2, y2]: LineCase): { ends: LineCase; shift: [number, number] } | null {
  if (Math.abs(x2 - x1) > WIDTH - 1 || Math.abs(y2 - y1) > HEIGHT - 1) return null;
  const sx = Math.min(x1, x2) < 0 ? -Math.min(x1, x2) : Math.max(x1, x2) > WIDTH - 1 ? WIDTH - 1 - Math.max(x1, x2) : 0;
  const sy = Math.min(y1, y2) < 0 ? -Math.min(y1, y2) : Math.max(y1, y2) > HEIGHT - 1 ? HEIGHT - 1 - Math.max(y1, y2) : 0;
  return { ends: [x1 + sx, y1 + sy, x2 + sx, y2 + sy], shift: [sx, sy] };
}

export function lineCodeHooks(kit: LineCodeKit): CodeHooks[] {
  const spec = specByName('line') as CheckSpec<LineCase> | undefined;
  if (!spec) return [];
  const hooks: CodeHooks<LineCase> = {
    spec,
    current: () => [kit.p.x1, kit.p.y1, kit.p.x2, kit.p.y2],
    show(input) {
      const placed = onCanvas(input);
      if (!placed) {
        kit.notice('your-code-case', `The case line(${input.join(', ')}) is longer than the canvas; it cannot be shown.`, 'warn');
        return;
      }
      [kit.p.x1, kit.p.y1, kit.p.x2, kit.p.y2] = placed.ends;
      const span = Math.max(Math.abs(input[2] - input[0]), Math.abs(input[3] - input[1]));
      if (span < 24) kit.p.zoom = Math.max(kit.p.zoom, 8); // a short case: zoom in so its pixels show
      const [sx, sy] = placed.shift;
      kit.notice(
        'your-code-case',
        sx || sy
          ? `Showing the case line(${input.join(', ')}) moved by (${sx}, ${sy}) onto the canvas: V1 (${placed.ends[0]}, ${placed.ends[1]}), V2 (${placed.ends[2]}, ${placed.ends[3]}); the procedure works on differences, so its pixels are the same, shifted.`
          : `Showing the case line(${input.join(', ')}).`,
        'info',
      );
      kit.refresh(true);
      kit.changed({ push: true });
    },
    paste: {
      hint: 'Run your program on the page’s end points (V1 and V2 above) and paste what it prints: one pixel a line, “x y”.',
      parse: parsePixels,
    },
  };
  return [hooks as unknown as CodeHooks];
}
