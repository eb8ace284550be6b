// The keyboard on our view of lab 7 (it is focusable): the pointer's gestures (keyAction in
// interaction.ts) and the main switches, 1–4 for the mode, B for the rear faces, Z for the z-buffer.
import type { CanvasView } from '../../ui/canvas-view.ts';
import type { ShadingMode } from '../../shading/render.ts';
import '../../ui/canvas-keys.css';
import type { Params } from './params.ts';
import { keyAction } from './interaction.ts';
import { MODE_LABEL } from './controls.ts';
import { round3 } from './eye-note.ts';

const MODE_KEYS: Record<string, ShadingMode> = { 1: 'wire', 2: 'flat', 3: 'gouraud', 4: 'phong' };

/** Hooks the keys on `ours`; `onKey` follows each change of p (`moved`: the eye, light or extent). */
export function attachKeys(
  ours: CanvasView,
  diffView: CanvasView,
  p: Params,
  onKey: (moved: boolean) => void,
  signal: AbortSignal,
  say: (text: string) => void, // the page's live region (kit.say)
): void {
  ours.canvas.parentElement?.classList.add('kb-canvas'); // the focus ring goes on the stack (canvas-keys.css)
  diffView.canvas.parentElement?.classList.add('kb-canvas');
  ours.canvas.setAttribute(
    'aria-keyshortcuts',
    'ArrowLeft ArrowRight ArrowUp ArrowDown Shift+ArrowLeft Shift+ArrowRight Shift+ArrowUp Shift+ArrowDown + - 1 2 3 4 B Z',
  );
  let lastBackfaces: Params['backfaces'] = p.backfaces === 'off' ? 'angle' : p.backfaces;
  ours.canvas.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      let said = '';
      const k = keyAction(p, e.key, e.shiftKey);
      if (k) {
        if (k.what !== 'extent') p[k.what] = p[k.what].map(round3);
        said = k.said;
      } else if (MODE_KEYS[e.key]) {
        p.mode = MODE_KEYS[e.key];
        said = `mode ${MODE_LABEL[p.mode]}`;
      } else if (e.key === 'b' || e.key === 'B') {
        if (p.backfaces !== 'off') lastBackfaces = p.backfaces;
        p.backfaces = p.backfaces === 'off' ? lastBackfaces : 'off';
        said = p.backfaces === 'off' ? 'rear faces drawn' : `rear faces removed (${p.backfaces})`;
      } else if (e.key === 'z' || e.key === 'Z') {
        p.zbuffer = !p.zbuffer;
        said = `z-buffer ${p.zbuffer ? 'on' : 'off'}`;
      } else return;
      e.preventDefault();
      say(said);
      ours.coords.textContent = said;
      onKey(!!k);
    },
    { signal },
  );
}
