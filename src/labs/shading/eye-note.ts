// Lab 7's note under the controls: the view cannot be built, or the eye is inside the body (5.3).
import type { Body } from '../../geometry/body.ts';
import { pointInBody } from '../../geometry/inside.ts';
import { h, clear } from '../../ui/dom.ts';

export const round3 = (x: number): number => Math.round(x * 1000) / 1000 + 0;

export class EyeNote {
  readonly element = h('div', { id: 'shading-eye-note' });
  private lastText = '';
  private lastKey = '';

  /** Says when the view is undefined or the eye is inside the body (checked each frame; cheap). `gen` counts the bodies shown. */
  check(viewError: string | null, eye: number[], body: Body | null, gen: number): void {
    let text = viewError ? `The view cannot be built: ${viewError}.` : '';
    const key = `${eye.join(',')}|${gen}`;
    if (!text && key === this.lastKey) return; // the eye has not moved
    this.lastKey = text ? '' : key;
    // outside the bounding box is outside the body: the ray casting (ms for the bunny) only inside it
    const inBox = body && eye.every((c, i) => c >= body.min[i] && c <= body.max[i]);
    if (!text && body && inBox) {
      const r = pointInBody(body, eye);
      if (r.verdict !== 'outside')
        text = `The eye (${eye.map(round3).join(', ')}) is ${r.verdict === 'inside' ? 'inside the body' : 'on its surface'}: the eye must not be inside the body (5.3), what you see is its inside.`;
    }
    if (text === this.lastText) return;
    this.lastText = text;
    clear(this.element);
    if (text) this.element.append(h('div', { class: 'notice warn', text }));
  }
}
