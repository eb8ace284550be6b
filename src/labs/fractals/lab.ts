// Lab 8's facts: its words in about.json (the card, the "About this lab" panel, the keys), its thumbnail and the page's loader.
import { labEntry } from '../types.ts';
import about from './about.json' with { type: 'json' };

function thumbnail(c: CanvasRenderingContext2D, s: number): void {
  // drawn at the screen's resolution: one escape count per device pixel
  const d = c.getTransform().a;
  c.setTransform(1, 0, 0, 1, 0, 0);
  const n = Math.round(s * d);
  const img = c.createImageData(n, n);
  for (let py = 0; py < n; py++)
    for (let px = 0; px < n; px++) {
      const u = -2.1 + (px / n) * 2.7,
        v = -1.35 + (py / n) * 2.7;
      let x = 0,
        y = 0,
        k = 0;
      while (k < 40 && x * x + y * y < 4) {
        const t = x * x - y * y + u;
        y = 2 * x * y + v;
        x = t;
        k++;
      }
      const i = (py * n + px) * 4,
        w = k >= 40 ? 0 : Math.min(255, k * 14);
      img.data[i] = w * 0.5;
      img.data[i + 1] = w * 0.7;
      img.data[i + 2] = w;
      img.data[i + 3] = 255;
    }
  c.putImageData(img, 0, 0);
}

export const lab = labEntry(about, thumbnail, () => import('./page.ts'));
