// Lab 7's facts: its words in about.json (the card, the "About this lab" panel, the keys), its thumbnail and the page's loader.
import { labEntry } from '../types.ts';
import about from './about.json' with { type: 'json' };

function thumbnail(c: CanvasRenderingContext2D, s: number): void {
  const g = c.createRadialGradient(s * 0.38, s * 0.35, s * 0.05, s * 0.5, s * 0.5, s * 0.42);
  g.addColorStop(0, '#ffffff');
  g.addColorStop(1, '#2a3340');
  c.fillStyle = g;
  c.beginPath();
  c.arc(s * 0.5, s * 0.5, s * 0.38, 0, 7);
  c.fill();
}

export const lab = labEntry(about, thumbnail, () => import('./page.ts'));
