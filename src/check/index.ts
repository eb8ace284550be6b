// Every checked function, in the order of the labs (the table of "Your code, checked").
import type { CheckSpec, FunctionName } from './types.ts';
import { specs as vectors } from './specs/vectors.ts';
import { specs as line } from './specs/line.ts';
import { specs as polygon } from './specs/polygon.ts';
import { specs as body } from './specs/body.ts';
import { specs as projection } from './specs/projection.ts';
import { specs as bezier } from './specs/bezier.ts';
import { specs as shading } from './specs/shading.ts';
import { specs as fractals } from './specs/fractals.ts';

export const SPECS: readonly CheckSpec[] = [...vectors, ...line, ...polygon, ...body, ...projection, ...bezier, ...shading, ...fractals];

export function specByName(name: string): CheckSpec | undefined {
  return SPECS.find((s) => s.name === name);
}

/** The checks of one lab page (its route). */
export function specsOf(route: string): CheckSpec[] {
  return SPECS.filter((s) => s.route === route);
}

export type { FunctionName };
