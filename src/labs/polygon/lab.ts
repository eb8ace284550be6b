// Lab 3's facts: its words in about.json (the card, the "About this lab" panel, the keys), its thumbnail and the page's loader.
import { labEntry } from '../types.ts';
import about from './about.json' with { type: 'json' };
import { poly } from '../../ui/thumbnail.ts';

function thumbnail(c: CanvasRenderingContext2D, s: number): void {
  c.fillStyle = '#2f7d4f';
  c.strokeStyle = '#7be0a0';
  c.lineWidth = 2;
  poly(
    c,
    [
      [0.17, 0.45],
      [0.45, 0.1],
      [0.85, 0.5],
      [0.3, 0.9],
    ].map(([x, y]) => [x * s, y * s]),
  );
  c.fill();
  c.stroke();
}

export const lab = labEntry(about, thumbnail, () => import('./page.ts'));
