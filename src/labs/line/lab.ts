// Lab 2's facts: its words in about.json (the card, the "About this lab" panel, the keys), its thumbnail and the page's loader.
import { labEntry } from '../types.ts';
import about from './about.json' with { type: 'json' };

function thumbnail(c: CanvasRenderingContext2D, s: number): void {
  c.fillStyle = '#6ea0ff';
  const n = 12,
    cell = s / n;
  const dx = 9,
    dy = -6;
  let x = 1,
    y = 10,
    e = 2 * -dy - dx;
  for (let i = 0; i <= dx; i++) {
    c.fillRect(x * cell + 1, y * cell + 1, cell - 2, cell - 2);
    if (e >= 0) {
      y -= 1;
      e -= 2 * dx;
    }
    x++;
    e += 2 * -dy;
  }
}

export const lab = labEntry(about, thumbnail, () => import('./page.ts'));
