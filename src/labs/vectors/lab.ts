// Lab 1's facts: its words in about.json (the card, the "About this lab" panel, the keys), its thumbnail and the page's loader.
import { labEntry } from '../types.ts';
import about from './about.json' with { type: 'json' };
import { arrow } from '../../ui/thumbnail.ts';

function thumbnail(c: CanvasRenderingContext2D, s: number): void {
  c.strokeStyle = '#6ea0ff';
  c.lineWidth = 3;
  arrow(c, s * 0.2, s * 0.8, s * 0.8, s * 0.55);
  c.strokeStyle = '#ffb454';
  arrow(c, s * 0.2, s * 0.8, s * 0.45, s * 0.2);
  c.strokeStyle = '#7be0a0';
  arrow(c, s * 0.2, s * 0.8, s * 0.85, s * 0.15);
}

export const lab = labEntry(about, thumbnail, () => import('./page.ts'));
