// Lab 4's facts: its words in about.json (the card, the "About this lab" panel, the keys), its thumbnail and the page's loader.
import { labEntry } from '../types.ts';
import about from './about.json' with { type: 'json' };
import { cube } from '../../ui/thumbnail.ts';

export const lab = labEntry(
  about,
  (c, s) => cube(c, s, false),
  () => import('./page.ts'),
);
