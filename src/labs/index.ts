// The manifest of the eight lab pages: each lab's facts are in its labs/<id>/lab.ts; the router,
// the home page and the help panel read them from here.
import type { LabEntry } from './types.ts';
import { lab as vectors } from './vectors/lab.ts';
import { lab as line } from './line/lab.ts';
import { lab as polygon } from './polygon/lab.ts';
import { lab as body } from './body/lab.ts';
import { lab as projection } from './projection/lab.ts';
import { lab as bezier } from './bezier/lab.ts';
import { lab as shading } from './shading/lab.ts';
import { lab as fractals } from './fractals/lab.ts';

export const labs: LabEntry[] = [vectors, line, polygon, body, projection, bezier, shading, fractals];

export function findLab(id: string): LabEntry | undefined {
  return labs.find((l) => l.id === id);
}
