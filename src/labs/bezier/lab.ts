// Lab 6's facts: its words in about.json (the card, the "About this lab" panel, the keys), its thumbnail and the page's loader.
import { labEntry } from '../types.ts';
import about from './about.json' with { type: 'json' };
import { poly } from '../../ui/thumbnail.ts';

function thumbnail(c: CanvasRenderingContext2D, s: number): void {
  c.strokeStyle = '#55606e';
  c.lineWidth = 1.5;
  const p = [
    [0.1, 0.85],
    [0.25, 0.1],
    [0.75, 0.1],
    [0.9, 0.8],
  ].map(([x, y]) => [x * s, y * s]);
  poly(c, p, false);
  c.stroke();
  c.strokeStyle = '#ffb454';
  c.lineWidth = 3;
  c.beginPath();
  c.moveTo(p[0][0], p[0][1]);
  c.bezierCurveTo(p[1][0], p[1][1], p[2][0], p[2][1], p[3][0], p[3][1]);
  c.stroke();
  c.fillStyle = '#fff';
  for (const [x, y] of p) {
    c.beginPath();
    c.arc(x, y, 3.5, 0, 7);
    c.fill();
  }
}

export const lab = labEntry(about, thumbnail, () => import('./page.ts'));
